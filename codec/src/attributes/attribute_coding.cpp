#include "attributes/attribute_coding.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "attributes/octahedral.h"
#include "prepare/quantization.h"

namespace wfc {
namespace {

int64_t integerAt(const VertexAttribute& a, size_t i) {
  const uint8_t* p = a.data.data() + i * attributeTypeSize(a.type);
  switch (a.type) {
    case AttributeType::kInt8: { int8_t v; std::memcpy(&v, p, 1); return v; }
    case AttributeType::kUint8: return *p;
    case AttributeType::kInt16: { int16_t v; std::memcpy(&v, p, 2); return v; }
    case AttributeType::kUint16: { uint16_t v; std::memcpy(&v, p, 2); return v; }
    case AttributeType::kInt32: { int32_t v; std::memcpy(&v, p, 4); return v; }
    case AttributeType::kUint32: { uint32_t v; std::memcpy(&v, p, 4); return v; }
    case AttributeType::kFloat32: break;
  }
  return 0;
}

void setInteger(VertexAttribute& a, size_t i, int64_t value) {
  uint8_t* p = a.data.data() + i * attributeTypeSize(a.type);
  switch (a.type) {
    case AttributeType::kInt8: { int8_t v = int8_t(value); std::memcpy(p, &v, 1); return; }
    case AttributeType::kUint8: *p = uint8_t(value); return;
    case AttributeType::kInt16: { int16_t v = int16_t(value); std::memcpy(p, &v, 2); return; }
    case AttributeType::kUint16: { uint16_t v = uint16_t(value); std::memcpy(p, &v, 2); return; }
    case AttributeType::kInt32: { int32_t v = int32_t(value); std::memcpy(p, &v, 4); return; }
    case AttributeType::kUint32: { uint32_t v = uint32_t(value); std::memcpy(p, &v, 4); return; }
    case AttributeType::kFloat32: return;
  }
}

float floatAt(const VertexAttribute& a, size_t i) {
  float v;
  std::memcpy(&v, a.data.data() + 4 * i, 4);
  return v;
}

int bitsOfKind(const EncodeOptions& options, AttributeKind kind) {
  switch (kind) {
    case AttributeKind::kNormal: return options.normal_bits;
    case AttributeKind::kTexCoord: return options.texcoord_bits;
    case AttributeKind::kColor: return options.color_bits;
    case AttributeKind::kGeneric: return options.generic_bits;
  }
  return 0;
}

}  // namespace

Status validateAttribute(const VertexAttribute& a, size_t vertex_count, size_t index) {
  const std::string which = "attribute " + std::to_string(index) + " ('" + a.name + "')";
  if (uint8_t(a.kind) > uint8_t(AttributeKind::kGeneric))
    return Status::failure(Error::kInvalidArgument, which + ": unknown kind");
  if (uint8_t(a.type) > uint8_t(AttributeType::kUint32))
    return Status::failure(Error::kInvalidArgument, which + ": unknown type");
  if (a.components < 1 || a.components > 4)
    return Status::failure(Error::kInvalidArgument, which + ": components must be 1..4, got " + std::to_string(a.components));
  if (a.name.size() > kMaxAttributeNameBytes)
    return Status::failure(Error::kInvalidArgument, which + ": name longer than 255 bytes");
  if (a.kind == AttributeKind::kNormal && (a.components != 3 || a.type != AttributeType::kFloat32))
    return Status::failure(Error::kInvalidArgument, which + ": normals are 3 float32 components");
  const size_t want = vertex_count * a.components * attributeTypeSize(a.type);
  if (a.data.size() != want)
    return Status::failure(Error::kInvalidMesh, which + ": " + std::to_string(a.data.size()) + " bytes for " +
                                                    std::to_string(vertex_count) + " vertices (needs " +
                                                    std::to_string(want) + ")");
  return Status::success();
}

Status chooseAttributeCoding(const VertexAttribute& a, const EncodeOptions& options, AttributeHeader& out) {
  out = AttributeHeader{};
  out.name = a.name;
  out.kind = a.kind;
  out.type = a.type;
  out.components = uint8_t(a.components);
  const size_t count = a.data.size() / attributeTypeSize(a.type);
  if (a.type != AttributeType::kFloat32) {
    int64_t lo = 0, hi = 0;
    for (size_t i = 0; i < count; ++i) {
      const int64_t v = integerAt(a, i);
      if (i == 0 || v < lo) lo = v;
      if (i == 0 || v > hi) hi = v;
    }
    out.coding = hi - lo <= std::numeric_limits<int32_t>::max() ? kCodingInteger : kCodingRaw;
    out.min_value = lo;
    out.value_range = uint32_t(hi - lo);
    return Status::success();
  }
  const int bits = bitsOfKind(options, a.kind);
  const bool normal = a.kind == AttributeKind::kNormal;
  if (normal ? (bits != 0 && (bits < 2 || bits > 16)) : (bits < 0 || bits > 30))
    return Status::failure(Error::kInvalidArgument, std::string(attributeKindName(a.kind)) + " bits must be 0 or " +
                                                        (normal ? "2..16" : "1..30") + ", got " + std::to_string(bits));
  bool finite = true;
  for (size_t i = 0; i < count && finite; ++i) finite = std::isfinite(floatAt(a, i));
  if (bits == 0 || !finite) {
    out.coding = kCodingRaw;
    return Status::success();
  }
  // Normals are directions (16.2): any finite normal goes on the octahedral
  // grid, whatever its length (exporters write area-weighted sums too),
  // and decodes at length 1, as Draco's normals do.
  if (normal) {
    out.coding = kCodingOctahedral;
    out.bits = uint8_t(bits);
    return Status::success();
  }
  // A grid as for positions (prepare/quantization.cpp): per-component
  // minimum, the largest extent over 2^bits - 1 steps.
  out.coding = kCodingGrid;
  out.bits = uint8_t(bits);
  float lo[4], hi[4];
  for (uint32_t c = 0; c < a.components; ++c) lo[c] = hi[c] = count ? floatAt(a, c) : 0.0f;
  for (size_t i = 0; i < count; ++i) {
    const float v = floatAt(a, i);
    const uint32_t c = uint32_t(i % a.components);
    lo[c] = std::min(lo[c], v);
    hi[c] = std::max(hi[c], v);
  }
  double extent = 0;
  for (uint32_t c = 0; c < a.components; ++c) {
    out.origin[c] = lo[c] + 0.0f;  // -0.0 -> +0.0, as for positions
    extent = std::max(extent, double(hi[c]) - double(lo[c]));
  }
  out.step = extent > 0 ? extent / double((uint32_t(1) << bits) - 1) : 1.0;
  return Status::success();
}

void attributeCells(const VertexAttribute& a, const AttributeHeader& coding, const std::vector<uint32_t>& order,
                    std::vector<int32_t>& cells) {
  const uint32_t k = a.components;
  cells.resize(order.size() * k);
  for (size_t i = 0; i < order.size(); ++i)
    for (uint32_t c = 0; c < k; ++c) {
      const size_t from = size_t(order[i]) * k + c;
      if (coding.coding == kCodingInteger) {
        cells[i * k + c] = int32_t(integerAt(a, from) - coding.min_value);
      } else {
        const double cell = std::floor((double(floatAt(a, from)) - double(coding.origin[c])) / coding.step + 0.5);
        cells[i * k + c] = int32_t(std::min(std::max(cell, 0.0), double((int64_t(1) << coding.bits) - 1)));
      }
    }
}

VertexAttribute emptyAttribute(const AttributeHeader& coding) {
  VertexAttribute a;
  a.name = coding.name;
  a.kind = coding.kind;
  a.type = coding.type;
  a.components = coding.components;
  return a;
}

Status attributeFromCells(const AttributeHeader& coding, const std::vector<int32_t>& cells, VertexAttribute& out) {
  out = emptyAttribute(coding);
  out.data.resize(cells.size() * attributeTypeSize(coding.type));
  for (size_t i = 0; i < cells.size(); ++i) {
    if (coding.coding == kCodingInteger) {
      setInteger(out, i, coding.min_value + cells[i]);
      continue;
    }
    const float v = dequantize(coding.origin[i % coding.components], coding.step, cells[i]);
    if (!std::isfinite(v))
      return Status::failure(Error::kCorruptStream, "attribute stream '" + coding.name + "': vertex " +
                                                        std::to_string(i / coding.components) +
                                                        " decodes outside the float range");
    std::memcpy(out.data.data() + 4 * i, &v, 4);
  }
  return Status::success();
}

void normalCells(const VertexAttribute& a, int bits, const std::vector<uint32_t>& order, std::vector<int32_t>& cells) {
  cells.resize(order.size() * 2);
  for (size_t i = 0; i < order.size(); ++i) {
    const double n[3] = {floatAt(a, 3 * size_t(order[i])), floatAt(a, 3 * size_t(order[i]) + 1),
                         floatAt(a, 3 * size_t(order[i]) + 2)};
    octahedralCell(n, bits, &cells[2 * i]);
  }
}

void normalsFromCells(const std::vector<int32_t>& cells, int bits, VertexAttribute& out) {
  const size_t n = cells.size() / 2;
  out.data.resize(n * 12);
  for (size_t v = 0; v < n; ++v) {
    float normal[3];
    octahedralNormal(&cells[2 * v], bits, normal);
    std::memcpy(out.data.data() + 12 * v, normal, 12);
  }
}

void rawBytes(const VertexAttribute& a, const std::vector<uint32_t>& order, std::vector<uint8_t>& out) {
  const size_t value_bytes = attributeTypeSize(a.type) * a.components;
  out.resize(order.size() * value_bytes);
  // Little-endian in the stream (format-spec 2.1); the values are in the
  // machine's order, which every supported platform has little-endian.
  for (size_t i = 0; i < order.size(); ++i)
    std::memcpy(out.data() + i * value_bytes, a.data.data() + size_t(order[i]) * value_bytes, value_bytes);
}

Status attributeFromRaw(const AttributeHeader& coding, const uint8_t* data, size_t size, uint32_t vertex_count,
                        VertexAttribute& out) {
  out = emptyAttribute(coding);
  const uint64_t want = uint64_t(vertex_count) * coding.components * attributeTypeSize(coding.type);
  if (size != want)
    return Status::failure(Error::kCorruptStream, "attribute stream '" + coding.name + "': " + std::to_string(size) +
                                                      " bytes for " + std::to_string(vertex_count) +
                                                      " raw values (needs " + std::to_string(want) + ")");
  out.data.assign(data, data + size);
  return Status::success();
}

double attributeErrorBound(const AttributeHeader& coding) {
  switch (coding.coding) {
    case kCodingGrid: return coding.step / 2;
    case kCodingOctahedral: return octahedralAngleBound(coding.bits);
    default: return 0;
  }
}

}  // namespace wfc

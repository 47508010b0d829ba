// Writing glTF 2.0: one scene, one node, one mesh, one TRIANGLES primitive
// with uint16 indices when every index fits (below 65535, glTF's primitive
// restart value) and uint32 otherwise, POSITION with min and max, and each
// attribute planGltf places. Every attribute has a bufferView of its own
// whose byteStride is the element size rounded up to 4 bytes (section
// 3.6.2.4: vertex elements are 4-byte aligned); the BIN data is a whole
// number of 4-byte words. Written by hand rather than through tinygltf so
// that the layout is this file's, and checked by Khronos' glTF validator
// (tests/cli_gltf.sh).
#include <charconv>
#include <cmath>
#include <cstdint>
#include <algorithm>
#include <cctype>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "gltf_accessors.h"
#include "gltf_container.h"
#include "readers.h"
#include "text_numbers.h"

namespace wfc::detail {
namespace {

using gltf::componentTypeOf;

constexpr int kUnsignedByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int kUnsignedShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
constexpr int kUnsignedInt = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;

const char* accessorType(uint32_t components) {
  switch (components) {
    case 1: return "SCALAR";
    case 2: return "VEC2";
    case 3: return "VEC3";
  }
  return "VEC4";
}

// A JSON string (RFC 8259 section 7): quotes, backslashes and control
// characters escaped; other bytes as they are (names are UTF-8 or opaque).
void appendJsonString(std::string& out, const std::string& s) {
  out += '"';
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += char(c);
    } else if (c < 0x20) {
      static const char kHex[] = "0123456789abcdef";
      out += "\\u00";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += char(c);
    }
  }
  out += '"';
}

size_t align4(size_t n) { return (n + 3) & ~size_t(3); }

// glTF's validator refuses a NORMAL that is not a unit vector (its
// tolerance: 0.0005 on the length).
bool allUnit(const VertexAttribute& a, size_t& bad) {
  const size_t n = a.data.size() / 12;
  for (size_t i = 0; i < n; ++i) {
    float v[3];
    std::memcpy(v, a.data.data() + 12 * i, 12);
    const double length = std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
    if (!(std::fabs(length - 1) <= 0.0005)) {
      bad = i;
      return false;
    }
  }
  return true;
}

// glTF float accessors hold finite values only (the validator's
// ACCESSOR_INVALID_FLOAT), where wfc keeps NaN and infinity as they are.
bool allFinite(const VertexAttribute& a, size_t& bad) {
  if (a.type != AttributeType::kFloat32) return true;
  const size_t n = a.data.size() / 4;
  for (size_t i = 0; i < n; ++i) {
    float v;
    std::memcpy(&v, a.data.data() + 4 * i, 4);
    if (!std::isfinite(v)) {
      bad = i / a.components;
      return false;
    }
  }
  return true;
}

bool refuse(std::string& why, const std::string& reason) {
  why = reason;
  return false;
}

}  // namespace

// The mapping (wfc/mesh_io.h, writeMesh): a normal -> NORMAL, texture sets
// -> TEXCOORD_0, _1, ... by their names' set numbers, colours -> COLOR_0, ...,
// generic values -> "_" + name (glTF's application-specific attributes),
// which the reader reads back under the name.
// The set number a texture set or colour takes: its name's ("texcoord" 0,
// "texcoord2" 2: as the reader names glTF's sets), or, for names that say
// none, the next after them, in the mesh's order.
static int setNumber(const std::string& name, const char* base) {
  const size_t n = std::strlen(base);
  if (name.compare(0, n, base) != 0) return -1;
  const std::string rest = name.substr(n);
  if (rest.empty()) return 0;
  if (rest.size() > 4 || rest[0] == '0' || !std::all_of(rest.begin(), rest.end(), ::isdigit)) return -1;
  return std::stoi(rest);
}

bool planGltf(const Mesh& mesh, const std::vector<bool>& refused, AttributePlan& plan, size_t& culprit,
              std::string& why) {
  plan.written.clear();
  plan.gltf_names.clear();
  // TEXCOORD_n and COLOR_n by set number, numbered 0, 1, ... without gaps
  // (glTF 3.7.2.1): the named sets first in their numbers' order, then the
  // others in the mesh's order.
  std::vector<int> set_of(mesh.attributes.size(), -1);
  for (AttributeKind kind : {AttributeKind::kTexCoord, AttributeKind::kColor}) {
    const char* base = kind == AttributeKind::kTexCoord ? "texcoord" : "color";
    std::vector<std::pair<long, size_t>> order;  // (named number or a large one + position, attribute)
    for (size_t i = 0; i < mesh.attributes.size(); ++i) {
      if (refused[i] || mesh.attributes[i].kind != kind) continue;
      const int named = setNumber(mesh.attributes[i].name, base);
      order.emplace_back(named >= 0 ? long(named) : 100000 + long(i), i);
    }
    std::sort(order.begin(), order.end());
    for (size_t r = 0; r < order.size(); ++r) set_of[order[r].second] = int(r);
  }
  // glTF stores no set names: the reader names TEXCOORD_n and COLOR_n by
  // their number ("texcoord", "texcoord1", ...). A set numbered down past
  // one left out ("texcoord1" after a "texcoord" with a NaN) would read back
  // under the name of the one left out, as if it were that one.
  std::string back;
  auto backAsLeftOut = [&](size_t i, const char* base) {
    back = std::string(base) + (set_of[i] == 0 ? "" : std::to_string(set_of[i]));
    for (size_t j = 0; j < mesh.attributes.size(); ++j)
      if (refused[j] && mesh.attributes[j].name == back && back != mesh.attributes[i].name) return true;
    return false;
  };
  auto leftOutsName = [&](const std::string& semantic) {
    return "it would be written as " + semantic + ", which reads back as '" + back +
           "', the name of an attribute left out";
  };
  bool normal = false;
  for (size_t i = 0; i < mesh.attributes.size(); ++i) {
    if (refused[i]) continue;
    const VertexAttribute& a = mesh.attributes[i];
    culprit = i;
    std::string semantic;
    size_t bad = 0;
    if (!allFinite(a, bad))
      return refuse(why, "glTF float values are finite, and value " + std::to_string(bad) + " is NaN or infinite");
    switch (a.kind) {
      case AttributeKind::kNormal: {
        if (normal) return refuse(why, "glTF has one NORMAL per primitive");
        if (!allUnit(a, bad))
          return refuse(why, "glTF NORMALs are unit vectors, and normal " + std::to_string(bad) + " is not");
        normal = true;
        semantic = "NORMAL";
        break;
      }
      case AttributeKind::kTexCoord:
        if (a.components != 2 || (a.type != AttributeType::kFloat32 && a.type != AttributeType::kUint8 &&
                                  a.type != AttributeType::kUint16))
          return refuse(why, "glTF texture coordinates are 2 components of float32, uint8 or uint16");
        semantic = "TEXCOORD_" + std::to_string(set_of[i]);
        if (backAsLeftOut(i, "texcoord")) return refuse(why, leftOutsName(semantic));
        break;
      case AttributeKind::kColor:
        if (a.components < 3 || (a.type != AttributeType::kFloat32 && a.type != AttributeType::kUint8 &&
                                 a.type != AttributeType::kUint16))
          return refuse(why, "glTF colours are 3 or 4 components of float32, uint8 or uint16");
        semantic = "COLOR_" + std::to_string(set_of[i]);
        if (backAsLeftOut(i, "color")) return refuse(why, leftOutsName(semantic));
        break;
      case AttributeKind::kGeneric:
        if (componentTypeOf(a.type) == 0)
          return refuse(why, "glTF vertex attributes hold no 32-bit integers (only indices do)");
        semantic = "_" + a.name;
        for (const std::string& taken : plan.gltf_names)
          if (taken == semantic) return refuse(why, "another attribute is written as '" + semantic + "'");
        break;
    }
    plan.written.push_back(i);
    plan.gltf_names.push_back(semantic);
  }
  return true;
}

void writeGltf(const Mesh& mesh, const AttributePlan& plan, bool binary, std::string& bytes) {
  bytes.clear();
  const size_t vertices = mesh.vertexCount();
  std::string bin;
  std::string views, accessors, attributes;
  int view_count = 0;
  auto addView = [&](size_t offset, size_t length, size_t stride, int target) {
    if (view_count++) views += ',';
    views += "{\"buffer\":0,\"byteOffset\":";
    appendDecimal<uint64_t>(views, offset);
    views += ",\"byteLength\":";
    appendDecimal<uint64_t>(views, length);
    if (stride) {
      views += ",\"byteStride\":";
      appendDecimal<uint64_t>(views, stride);
    }
    views += ",\"target\":";
    appendDecimal<uint64_t>(views, uint64_t(target));
    views += '}';
    return view_count - 1;
  };
  int accessor_count = 0;
  auto addAccessor = [&](int view, int component_type, bool normalized, size_t count, const char* type,
                         const std::string& extra) {
    if (accessor_count++) accessors += ',';
    accessors += "{\"bufferView\":";
    appendDecimal<uint64_t>(accessors, uint64_t(view));
    accessors += ",\"componentType\":";
    appendDecimal<uint64_t>(accessors, uint64_t(component_type));
    if (normalized) accessors += ",\"normalized\":true";
    accessors += ",\"count\":";
    appendDecimal<uint64_t>(accessors, count);
    accessors += ",\"type\":\"";
    accessors += type;
    accessors += '"';
    accessors += extra;
    accessors += '}';
    return accessor_count - 1;
  };

  std::string primitive;
  if (vertices > 0 && !mesh.triangles.empty()) {
    // Indices.
    const bool narrow = vertices <= 65535;  // so no index is 65535, the restart value
    const size_t index_bytes = mesh.triangles.size() * (narrow ? 2 : 4);
    for (uint32_t v : mesh.triangles) {
      if (narrow) {
        const uint16_t s = uint16_t(v);
        bin.append(reinterpret_cast<const char*>(&s), 2);
      } else {
        bin.append(reinterpret_cast<const char*>(&v), 4);
      }
    }
    bin.resize(align4(bin.size()), '\0');
    const int index_view = addView(0, index_bytes, 0, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    const int index_accessor = addAccessor(index_view, narrow ? kUnsignedShort : kUnsignedInt, false,
                                           mesh.triangles.size(), "SCALAR", "");
    // Positions, with the min and max glTF requires (as the doubles the
    // float32 values are, so that they compare equal).
    float lo[3], hi[3];
    for (int c = 0; c < 3; ++c) lo[c] = hi[c] = mesh.positions[size_t(c)];
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
      lo[i % 3] = std::min(lo[i % 3], mesh.positions[i]);
      hi[i % 3] = std::max(hi[i % 3], mesh.positions[i]);
    }
    std::string bounds = ",\"min\":[";
    for (int c = 0; c < 3; ++c) {
      if (c) bounds += ',';
      appendDecimal<double>(bounds, double(lo[c]));
    }
    bounds += "],\"max\":[";
    for (int c = 0; c < 3; ++c) {
      if (c) bounds += ',';
      appendDecimal<double>(bounds, double(hi[c]));
    }
    bounds += ']';
    const size_t position_offset = bin.size();
    bin.append(reinterpret_cast<const char*>(mesh.positions.data()), mesh.positions.size() * 4);
    const int position_view = addView(position_offset, mesh.positions.size() * 4, 0, TINYGLTF_TARGET_ARRAY_BUFFER);
    const int position_accessor = addAccessor(position_view, kFloat, false, vertices, "VEC3", bounds);
    attributes = "\"POSITION\":";
    appendDecimal<uint64_t>(attributes, uint64_t(position_accessor));
    // Attributes, each element padded to 4 bytes.
    for (size_t k = 0; k < plan.written.size(); ++k) {
      const VertexAttribute& a = mesh.attributes[plan.written[k]];
      const size_t element = a.components * attributeTypeSize(a.type);
      const size_t stride = align4(element);
      const size_t offset = bin.size();
      for (size_t v = 0; v < vertices; ++v) {
        bin.append(reinterpret_cast<const char*>(a.data.data() + v * element), element);
        bin.append(stride - element, '\0');
      }
      const int view = addView(offset, stride * vertices, stride == element ? 0 : stride, TINYGLTF_TARGET_ARRAY_BUFFER);
      // Integer colours and texture coordinates are normalized (their glTF
      // meaning); generic integers are the integers they are.
      const bool normalized = a.type != AttributeType::kFloat32 && a.kind != AttributeKind::kGeneric;
      const int accessor = addAccessor(view, componentTypeOf(a.type), normalized, vertices,
                                       accessorType(a.components), "");
      attributes += ',';
      appendJsonString(attributes, plan.gltf_names[k]);
      attributes += ':';
      appendDecimal<uint64_t>(attributes, uint64_t(accessor));
    }
    primitive = "{\"attributes\":{" + attributes + "},\"indices\":";
    appendDecimal<uint64_t>(primitive, uint64_t(index_accessor));
    primitive += ",\"mode\":4}";
  }

  std::string json = "{\"asset\":{\"version\":\"2.0\",\"generator\":\"wfc\"},\"scene\":0,";
  if (primitive.empty()) {
    // An empty mesh: a scene that draws nothing.
    json += "\"scenes\":[{}]}";
  } else {
    json += "\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0}],\"meshes\":[{\"primitives\":[" + primitive +
            "]}],\"accessors\":[" + accessors + "],\"bufferViews\":[" + views + "],\"buffers\":[{\"byteLength\":";
    appendDecimal<uint64_t>(json, bin.size());
    if (!binary) json += ",\"uri\":\"data:application/octet-stream;base64," + base64(bin) + "\"";
    json += "}]}";
  }
  if (!binary) {
    bytes = std::move(json);
    bytes += '\n';
    return;
  }
  bytes = glbContainer(std::move(json), bin);
}

}  // namespace wfc::detail

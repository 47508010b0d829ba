#include "streams/attribute_stream.h"

#include <algorithm>
#include <string>

#include "attributes/attribute_coding.h"
#include "attributes/octahedral.h"
#include "common/rans_coder.h"
#include "streams/residual_model.h"
#include "streams/vertex_stream.h"

namespace wfc {
namespace {

// Octahedral normals (16.4): the residuals of u and v against the cell of
// the predicted direction, each under one of kNormalBuckets models chosen
// by residual sizes just coded (u: the previous vertex's, v: this vertex's
// u), which separate smooth regions from creases.
constexpr int kNormalBuckets = 6;

class NormalModels {
 public:
  explicit NormalModels(int bits)
      : models_(2 * kNormalBuckets, ResidualModel(sizeClasses(0, (int64_t(1) << bits) - 1))) {}
  ResidualModel& u(int previous_u_bits, int previous_v_bits) {
    return models_[std::min(kNormalBuckets - 1, (previous_u_bits + previous_v_bits + 1) / 2)];
  }
  ResidualModel& v(int u_bits) { return models_[kNormalBuckets + std::min(kNormalBuckets - 1, u_bits)]; }

 private:
  std::vector<ResidualModel> models_;
};

// The predicted cells of every vertex: its face normals' sum, negated when
// the stream's flip bit is set.
std::vector<int32_t> predictedNormalCells(const AttributeContext& c, int bits, bool flip) {
  std::vector<double> sums;
  faceNormalSums(c.vertex_count, c.positions, c.triangles, c.triangle_count, sums);
  std::vector<int32_t> cells(size_t(c.vertex_count) * 2);
  for (uint32_t v = 0; v < c.vertex_count; ++v) {
    double n[3] = {sums[3 * size_t(v)], sums[3 * size_t(v) + 1], sums[3 * size_t(v) + 2]};
    if (flip) n[0] = -n[0], n[1] = -n[1], n[2] = -n[2];
    // A vertex without faces (or on zero-area faces only) is predicted as +z.
    if (n[0] == 0 && n[1] == 0 && n[2] == 0) n[2] = 1;
    octahedralCell(n, bits, &cells[2 * size_t(v)]);
  }
  return cells;
}

void writeNormals(const std::vector<int32_t>& cells, int bits, const AttributeContext& c, bool flip,
                  std::vector<uint8_t>& out) {
  const std::vector<int32_t> predicted = predictedNormalCells(c, bits, flip);
  NormalModels models(bits);
  RansEncoder rc;
  RawBitWriter raw;
  rc.putBits(flip, 1);
  int previous_u = 0, previous_v = 0;
  for (uint32_t v = 0; v < c.vertex_count; ++v) {
    const int64_t ru = int64_t(cells[2 * size_t(v)]) - predicted[2 * size_t(v)];
    const int64_t rv = int64_t(cells[2 * size_t(v) + 1]) - predicted[2 * size_t(v) + 1];
    models.u(previous_u, previous_v).encode(rc, raw, ru);
    const int u_bits = bitLength(uint64_t(ru < 0 ? -ru : ru));
    models.v(u_bits).encode(rc, raw, rv);
    previous_u = u_bits;
    previous_v = bitLength(uint64_t(rv < 0 ? -rv : rv));
  }
  writeRansWithRawBits(rc, raw, out);
}

Status readNormals(const AttributeHeader& coding, const AttributeContext& c, std::vector<int32_t>& cells) {
  const std::string what = "attribute stream '" + coding.name + "'";
  RansAndRawParts parts;
  Status st = splitRansAndRawBits(coding.stream.data, coding.stream.size, what.c_str(), parts);
  if (!st.ok()) return st;
  RansDecoder rc(parts.rans, parts.rans_size);
  RawBitReader raw(parts.raw, parts.raw_size);
  const bool flip = rc.bits(1) != 0;
  const std::vector<int32_t> predicted = predictedNormalCells(c, coding.bits, flip);
  const int64_t max_cell = (int64_t(1) << coding.bits) - 1;
  NormalModels models(coding.bits);
  cells.resize(size_t(c.vertex_count) * 2);
  int previous_u = 0, previous_v = 0;
  for (uint32_t v = 0; v < c.vertex_count && !rc.overrun() && !raw.overrun(); ++v) {
    const int64_t ru = models.u(previous_u, previous_v).decode(rc, raw);
    const int u_bits = bitLength(uint64_t(ru < 0 ? -ru : ru));
    const int64_t rv = models.v(u_bits).decode(rc, raw);
    previous_u = u_bits;
    previous_v = bitLength(uint64_t(rv < 0 ? -rv : rv));
    const int64_t u = predicted[2 * size_t(v)] + ru, w = predicted[2 * size_t(v) + 1] + rv;
    if (u < 0 || u > max_cell || w < 0 || w > max_cell)
      return Status::failure(Error::kCorruptStream, what + ": normal of vertex " + std::to_string(v) + " outside the grid");
    cells[2 * size_t(v)] = int32_t(u);
    cells[2 * size_t(v) + 1] = int32_t(w);
  }
  if (!rc.finishedExactly() || !raw.finishedExactly())
    return Status::failure(Error::kCorruptStream,
                           what + (rc.overrun() || raw.overrun()
                                       ? ": its bytes end before its last symbol"
                                       : ": bytes left after the last vertex, or a bad coder state"));
  return Status::success();
}

// The flip bit the encoder writes: set when most normals point away from
// their vertex's face normals (a mesh whose normals are inward).
bool mostNormalsInward(const VertexAttribute& a, const std::vector<uint32_t>& vertex_of_canonical,
                       const AttributeContext& c) {
  std::vector<double> sums;
  faceNormalSums(c.vertex_count, c.positions, c.triangles, c.triangle_count, sums);
  const float* normals = a.values<float>();
  int64_t balance = 0;
  for (uint32_t v = 0; v < c.vertex_count; ++v) {
    const float* n = normals + 3 * size_t(vertex_of_canonical[v]);
    const double dot = n[0] * sums[3 * size_t(v)] + n[1] * sums[3 * size_t(v) + 1] + n[2] * sums[3 * size_t(v) + 2];
    balance += dot < 0 ? 1 : dot > 0 ? -1 : 0;
  }
  return balance > 0;
}

}  // namespace

void writeAttributeStream(const VertexAttribute& a, const AttributeHeader& coding,
                          const std::vector<uint32_t>& vertex_of_canonical, const AttributeContext& c,
                          bool try_snapping, std::vector<uint8_t>& out) {
  out.clear();
  if (c.vertex_count == 0) return;  // no vertex, no stream (16.5)
  std::vector<int32_t> cells;
  switch (coding.coding) {
    case kCodingRaw:
      rawBytes(a, vertex_of_canonical, out);
      return;
    case kCodingOctahedral:
      normalCells(a, coding.bits, vertex_of_canonical, cells);
      writeNormals(cells, coding.bits, c, mostNormalsInward(a, vertex_of_canonical, c), out);
      return;
    default: {
      attributeCells(a, coding, vertex_of_canonical, cells);
      VertexStreamOptions options;
      options.try_snapping = try_snapping;
      options.min_cell = 0;
      options.max_cell = coding.coding == kCodingInteger ? int64_t(coding.value_range) : (int64_t(1) << coding.bits) - 1;
      writePredictedComponents(cells, coding.components, c.faces, *c.edges, options, out);
      return;
    }
  }
}

Status readAttributeStream(const AttributeHeader& coding, const AttributeContext& c, VertexAttribute& out) {
  out = emptyAttribute(coding);
  const std::string what = "attribute stream '" + coding.name + "'";
  if (c.vertex_count == 0) {
    if (coding.stream.size != 0) return Status::failure(Error::kCorruptStream, what + ": bytes for a mesh without vertices");
    return Status::success();
  }
  if (coding.coding == kCodingRaw)
    return attributeFromRaw(coding, coding.stream.data, coding.stream.size, c.vertex_count, out);
  std::vector<int32_t> cells;
  if (coding.coding == kCodingOctahedral) {
    Status st = readNormals(coding, c, cells);
    if (!st.ok()) return st;
    normalsFromCells(cells, coding.bits, out);
    return Status::success();
  }
  const int64_t max_cell = coding.coding == kCodingInteger ? int64_t(coding.value_range) : (int64_t(1) << coding.bits) - 1;
  Status st = readPredictedComponents(coding.stream.data, coding.stream.size, c.vertex_count, coding.components,
                                      c.faces, *c.edges, 0, max_cell, what.c_str(), cells);
  if (!st.ok()) return st;
  return attributeFromCells(coding, cells, out);
}

}  // namespace wfc

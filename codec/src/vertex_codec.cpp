#include "vertex_codec.h"

#include <cmath>

#include "byte_io.h"

namespace wfc {
namespace {

inline uint64_t zigzag(int64_t v) { return (uint64_t(v) << 1) ^ uint64_t(v >> 63); }
inline int64_t unzigzag(uint64_t u) { return int64_t(u >> 1) ^ -int64_t(u & 1); }

}  // namespace

void writeQuantizedVertices(const std::vector<int32_t>& cells, std::vector<uint8_t>& out) {
  out.clear();
  ByteWriter w(out);
  int64_t previous[3] = {0, 0, 0};
  for (size_t i = 0; i < cells.size(); ++i) {
    int64_t c = cells[i];
    w.varint(zigzag(c - previous[i % 3]));
    previous[i % 3] = c;
  }
}

Status readQuantizedVertices(const uint8_t* data, size_t size, uint32_t vertex_count, int64_t min_cell,
                             int64_t max_cell, std::vector<int32_t>& cells) {
  cells.clear();
  ByteReader r(data, size, "vertex stream");
  // Three varints of at least one byte per vertex.
  if (uint64_t(vertex_count) * 3 > size)
    return Status::failure(Error::kCorruptStream, "vertex stream: " + std::to_string(size) + " bytes cannot hold " +
                                                      std::to_string(vertex_count) + " vertices");
  cells.resize(size_t(vertex_count) * 3);
  int64_t previous[3] = {0, 0, 0};
  for (size_t i = 0; i < cells.size() && r.ok(); ++i) {
    // |delta| <= 2^32 keeps the sum exact; the range check below does the rest.
    uint64_t u = r.varintAtMost(uint64_t(1) << 33, "coordinate delta");
    int64_t c = previous[i % 3] + unzigzag(u);
    if (r.ok() && (c < min_cell || c > max_cell))
      r.fail(Error::kCorruptStream, "cell " + std::to_string(c) + " of vertex " + std::to_string(i / 3) +
                                        " outside the grid");
    cells[i] = int32_t(c);
    previous[i % 3] = c;
  }
  r.expectEnd();
  if (!r.ok()) {
    cells.clear();
    return r.status();
  }
  return Status::success();
}

void writeFloatVertices(const std::vector<float>& positions, std::vector<uint8_t>& out) {
  out.clear();
  ByteWriter w(out);
  for (float v : positions) w.f32(v);
}

Status readFloatVertices(const uint8_t* data, size_t size, uint32_t vertex_count, std::vector<float>& positions) {
  positions.clear();
  if (uint64_t(vertex_count) * 12 != size)
    return Status::failure(Error::kCorruptStream, "vertex stream: " + std::to_string(size) + " bytes for " +
                                                      std::to_string(vertex_count) + " float vertices (needs 12 each)");
  ByteReader r(data, size, "vertex stream");
  positions.resize(size_t(vertex_count) * 3);
  for (size_t i = 0; i < positions.size() && r.ok(); ++i) {
    positions[i] = r.f32();
    if (!std::isfinite(positions[i])) r.fail(Error::kCorruptStream, "non-finite coordinate");
  }
  if (!r.ok()) {
    positions.clear();
    return r.status();
  }
  return Status::success();
}

}  // namespace wfc

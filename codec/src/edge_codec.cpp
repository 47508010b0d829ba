#include "edge_codec.h"

#include "byte_io.h"

namespace wfc {

Status readEdges(const uint8_t* data, size_t size, uint32_t vertex_count, uint32_t edge_count,
                 std::vector<std::pair<uint32_t, uint32_t>>& edges) {
  edges.clear();
  // One degree varint per vertex and one gap varint per edge, a byte each at least.
  if (uint64_t(vertex_count) + edge_count > size)
    return Status::failure(Error::kCorruptStream, "edge stream: " + std::to_string(size) + " bytes cannot hold " +
                                                      std::to_string(edge_count) + " edges of " +
                                                      std::to_string(vertex_count) + " vertices");
  ByteReader r(data, size, "edge stream");
  edges.reserve(edge_count);
  for (uint32_t a = 0; a < vertex_count && r.ok(); ++a) {
    uint64_t degree = r.varintAtMost(uint64_t(vertex_count) - 1 - a, "forward degree");
    if (r.ok() && edges.size() + degree > edge_count) {
      r.fail(Error::kCorruptStream, "more edges than the header's edge_count");
      break;
    }
    uint64_t previous = a;
    for (uint64_t j = 0; j < degree && r.ok(); ++j) {
      uint64_t b = previous + 1 + r.varintAtMost(vertex_count, "neighbour gap");
      if (r.ok() && b >= vertex_count) r.fail(Error::kCorruptStream, "neighbour index out of range");
      if (r.ok()) edges.emplace_back(a, uint32_t(b));
      previous = b;
    }
  }
  if (r.ok() && edges.size() != edge_count)
    r.fail(Error::kCorruptStream, std::to_string(edges.size()) + " edges, header says " + std::to_string(edge_count));
  r.expectEnd();
  if (!r.ok()) {
    edges.clear();
    return r.status();
  }
  return Status::success();
}

}  // namespace wfc

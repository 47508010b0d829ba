// The undirected edge graph in compressed sparse rows (format-spec section 6.1).
// Edge ids number the edges (a, b), a < b, in lexicographic order: the order
// in which the edge stream lists them.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace wfc {

struct EdgeGraph {
  static constexpr uint32_t kNoEdge = UINT32_MAX;

  uint32_t vertex_count = 0;
  uint32_t edge_count = 0;
  std::vector<uint32_t> offsets;    // vertex_count + 1 entries into neighbors
  std::vector<uint32_t> neighbors;  // ascending per vertex, both directions
  std::vector<uint32_t> edge_ids;   // parallel to neighbors

  uint32_t degree(uint32_t v) const { return offsets[v + 1] - offsets[v]; }
  // Edge id of {a, b}, or kNoEdge.
  uint32_t edgeId(uint32_t a, uint32_t b) const;
};

// Edges given as (a, b) with a < b, sorted and unique.
EdgeGraph buildEdgeGraph(uint32_t vertex_count, const std::vector<std::pair<uint32_t, uint32_t>>& edges);

}  // namespace wfc

// The edge graph as the reconstructions read it (format-spec 6.1): the edge
// list (a, b), a < b, ordered by b then a, so that each vertex's edges to
// lower vertices are one contiguous, ascending run of edge ids, plus every
// vertex's degree.
#pragma once

#include <cstdint>
#include <vector>

#include "common/ids.h"

namespace wfc {

struct EdgeGraph {
  uint32_t vertex_count = 0;
  uint32_t edge_count = 0;
  std::vector<uint32_t> degree;       // per vertex
  std::vector<uint32_t> lower_begin;  // vertex_count + 1: v's edges to lower vertices are ids [lower_begin[v], lower_begin[v + 1])
};

// Edges in the edge list's order (edgeOrderLess), unique, ids < vertex_count.
EdgeGraph buildEdgeGraph(uint32_t vertex_count, const EdgeList& edges);

}  // namespace wfc

// The undirected edge graph (format-spec section 6.1). Edge ids number the
// edges (a, b), a < b, in lexicographic order: the order in which the edge
// stream lists them. Each edge is stored once, at its lower-ranked endpoint,
// where rank orders vertices by (degree, index): every vertex then keeps
// O(sqrt E) out-neighbours, which bounds 3-cycle listing (6.2) by
// O(E * arboricity) whatever the vertex order.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "common/ids.h"
#include "common/uninitialized_vector.h"

namespace wfc {

struct EdgeGraph {
  uint32_t vertex_count = 0;
  uint32_t edge_count = 0;
  std::vector<uint32_t> degree;                // per vertex
  std::vector<uint32_t> out_offsets;           // vertex_count + 1 entries into out_vertex / out_edge
  UninitializedVector<uint32_t> out_vertex;    // out-neighbours, ascending per vertex
  UninitializedVector<uint32_t> out_edge;      // their edge ids
};

// Edges given as (a, b) with a < b, sorted and unique.
EdgeGraph buildEdgeGraph(uint32_t vertex_count, const EdgeList& edges);

}  // namespace wfc

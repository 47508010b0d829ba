#include "edge_graph.h"

#include <algorithm>

namespace wfc {

uint32_t EdgeGraph::edgeId(uint32_t a, uint32_t b) const {
  auto first = neighbors.begin() + offsets[a], last = neighbors.begin() + offsets[a + 1];
  auto it = std::lower_bound(first, last, b);
  if (it == last || *it != b) return kNoEdge;
  return edge_ids[size_t(it - neighbors.begin())];
}

EdgeGraph buildEdgeGraph(uint32_t vertex_count, const std::vector<std::pair<uint32_t, uint32_t>>& edges) {
  EdgeGraph g;
  g.vertex_count = vertex_count;
  g.edge_count = uint32_t(edges.size());
  g.offsets.assign(size_t(vertex_count) + 1, 0);
  for (const auto& e : edges) {
    ++g.offsets[e.first + 1];
    ++g.offsets[e.second + 1];
  }
  for (uint32_t v = 0; v < vertex_count; ++v) g.offsets[v + 1] += g.offsets[v];
  g.neighbors.resize(2 * edges.size());
  g.edge_ids.resize(2 * edges.size());
  std::vector<uint32_t> fill(g.offsets.begin(), g.offsets.end() - 1);
  // Edges arrive sorted by (a, b): a vertex's lower neighbours are all placed
  // (as second endpoints of earlier edges) before its higher ones, so every
  // row comes out ascending without a sort.
  for (uint32_t id = 0; id < g.edge_count; ++id) {
    uint32_t a = edges[id].first, b = edges[id].second;
    g.neighbors[fill[a]] = b;
    g.edge_ids[fill[a]++] = id;
    g.neighbors[fill[b]] = a;
    g.edge_ids[fill[b]++] = id;
  }
  return g;
}

}  // namespace wfc

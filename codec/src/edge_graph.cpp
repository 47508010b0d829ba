#include "edge_graph.h"

#include <cstddef>

namespace wfc {

EdgeGraph buildEdgeGraph(uint32_t vertex_count, const std::vector<std::pair<uint32_t, uint32_t>>& edges) {
  EdgeGraph g;
  g.vertex_count = vertex_count;
  g.edge_count = uint32_t(edges.size());
  g.degree.assign(vertex_count, 0);
  for (const auto& e : edges) {
    ++g.degree[e.first];
    ++g.degree[e.second];
  }
  auto ranksBelow = [&](uint32_t a, uint32_t b) {
    return g.degree[a] < g.degree[b] || (g.degree[a] == g.degree[b] && a < b);
  };
  g.out_offsets.assign(size_t(vertex_count) + 1, 0);
  for (const auto& e : edges) ++g.out_offsets[(ranksBelow(e.first, e.second) ? e.first : e.second) + 1];
  for (uint32_t v = 0; v < vertex_count; ++v) g.out_offsets[v + 1] += g.out_offsets[v];
  g.out_vertex.resize(edges.size());
  g.out_edge.resize(edges.size());
  std::vector<uint32_t> fill(g.out_offsets.begin(), g.out_offsets.end() - 1);
  // Edges arrive sorted by (a, b): an owner receives its lower neighbours
  // (as second endpoints of earlier edges) before its higher ones, so every
  // out-list comes out ascending without a sort.
  for (uint32_t id = 0; id < g.edge_count; ++id) {
    uint32_t a = edges[id].first, b = edges[id].second;
    bool a_owns = ranksBelow(a, b);
    uint32_t owner = a_owns ? a : b;
    g.out_vertex[fill[owner]] = a_owns ? b : a;
    g.out_edge[fill[owner]++] = id;
  }
  return g;
}

}  // namespace wfc

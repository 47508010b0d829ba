#include "reconstruction/edge_graph.h"

#include <algorithm>
#include <cstddef>

namespace wfc {

EdgeGraph buildEdgeGraph(uint32_t vertex_count, const EdgeList& edges) {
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
  // Counting sort by owner. out_offsets[v + 1] first counts v's out-edges,
  // then becomes the end of v's range; the fill below runs over the edges
  // backwards, decrementing each owner's end until it is the owner's start
  // (no separate fill array: one vertex-sized array less on large meshes).
  g.out_offsets.assign(size_t(vertex_count) + 1, 0);
  for (const auto& e : edges) ++g.out_offsets[(ranksBelow(e.first, e.second) ? e.first : e.second) + 1];
  for (uint32_t v = 0; v < vertex_count; ++v) g.out_offsets[v + 1] += g.out_offsets[v];
  g.out_vertex.resize(edges.size());
  g.out_edge.resize(edges.size());
  uint32_t* end = g.out_offsets.data() + 1;  // end[v]: one past v's next free slot, from the top
  // Edges arrive sorted by (a, b) and are placed from the last one down, so
  // each owner's list is filled from its top: it comes out ascending (lower
  // neighbours, as second endpoints of earlier edges, before higher ones)
  // without a sort.
  for (uint32_t id = g.edge_count; id-- > 0;) {
    const uint32_t a = edges[id].first, b = edges[id].second;
    const bool a_owns = ranksBelow(a, b);
    const uint32_t slot = --end[a_owns ? a : b];
    g.out_vertex[slot] = a_owns ? b : a;
    g.out_edge[slot] = id;
  }
  // end[v] = out_offsets[v + 1] is now v's start: shift the starts down one
  // place and close the last range.
  std::copy(g.out_offsets.begin() + 1, g.out_offsets.end(), g.out_offsets.begin());
  g.out_offsets[vertex_count] = g.edge_count;
  return g;
}

}  // namespace wfc

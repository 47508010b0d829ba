#include "reconstruction/edge_graph.h"

#include <cstddef>

namespace wfc {

EdgeGraph buildEdgeGraph(uint32_t vertex_count, const EdgeList& edges) {
  EdgeGraph g;
  g.vertex_count = vertex_count;
  g.edge_count = uint32_t(edges.size());
  g.degree.assign(vertex_count, 0);
  g.lower_begin.assign(size_t(vertex_count) + 1, 0);
  for (const Edge& e : edges) {
    ++g.degree[e.first];
    ++g.degree[e.second];
    ++g.lower_begin[e.second + 1];
  }
  for (uint32_t v = 0; v < vertex_count; ++v) g.lower_begin[v + 1] += g.lower_begin[v];
  return g;
}

}  // namespace wfc

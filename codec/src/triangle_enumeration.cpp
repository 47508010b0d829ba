#include "triangle_enumeration.h"

#include <algorithm>

namespace wfc {

Status enumerateTriangles(const EdgeGraph& g, uint64_t max_candidates, std::vector<Candidate>& out) {
  out.clear();
  const uint32_t n = g.vertex_count;
  // Orient each edge from lower to higher (degree, index) rank: every vertex
  // then has at most O(sqrt E) out-neighbours and each triangle is found once.
  auto ranksBelow = [&](uint32_t a, uint32_t b) {
    uint32_t da = g.degree(a), db = g.degree(b);
    return da < db || (da == db && a < b);
  };
  std::vector<uint32_t> out_offsets(size_t(n) + 1, 0);
  for (uint32_t a = 0; a < n; ++a) {
    uint32_t count = 0;
    for (uint32_t k = g.offsets[a]; k < g.offsets[a + 1]; ++k) count += ranksBelow(a, g.neighbors[k]);
    out_offsets[a + 1] = out_offsets[a] + count;
  }
  std::vector<uint32_t> out_vertex(out_offsets[n]), out_edge(out_offsets[n]);
  for (uint32_t a = 0; a < n; ++a) {
    uint32_t slot = out_offsets[a];
    for (uint32_t k = g.offsets[a]; k < g.offsets[a + 1]; ++k)
      if (ranksBelow(a, g.neighbors[k])) {
        out_vertex[slot] = g.neighbors[k];
        out_edge[slot++] = g.edge_ids[k];
      }
  }
  // mark[w] = 1 + id of edge {u, w} while u is being processed.
  std::vector<uint32_t> mark(n, 0);
  for (uint32_t u = 0; u < n; ++u) {
    for (uint32_t k = out_offsets[u]; k < out_offsets[u + 1]; ++k) mark[out_vertex[k]] = out_edge[k] + 1;
    for (uint32_t k = out_offsets[u]; k < out_offsets[u + 1]; ++k) {
      uint32_t v = out_vertex[k], e_uv = out_edge[k];
      for (uint32_t j = out_offsets[v]; j < out_offsets[v + 1]; ++j) {
        uint32_t w = out_vertex[j];
        if (!mark[w]) continue;
        if (out.size() >= max_candidates)
          return Status::failure(Error::kLimitExceeded, "edge graph has more than " + std::to_string(max_candidates) +
                                                            " 3-cycles (decode limit)");
        // Sort the three vertices, carrying the opposite edge of each.
        uint32_t vs[3] = {u, v, w};
        uint32_t opposite[3] = {out_edge[j], mark[w] - 1, e_uv};  // edge not touching vs[i]
        for (int x = 0; x < 2; ++x)
          for (int y = 0; y < 2 - x; ++y)
            if (vs[y] > vs[y + 1]) {
              std::swap(vs[y], vs[y + 1]);
              std::swap(opposite[y], opposite[y + 1]);
            }
        Candidate c;
        c.v[0] = vs[0], c.v[1] = vs[1], c.v[2] = vs[2];
        c.e[0] = opposite[2];  // {v0, v1}
        c.e[1] = opposite[0];  // {v1, v2}
        c.e[2] = opposite[1];  // {v0, v2}
        out.push_back(c);
      }
    }
    for (uint32_t k = out_offsets[u]; k < out_offsets[u + 1]; ++k) mark[out_vertex[k]] = 0;
  }
  std::sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) {
    if (a.v[0] != b.v[0]) return a.v[0] < b.v[0];
    if (a.v[1] != b.v[1]) return a.v[1] < b.v[1];
    return a.v[2] < b.v[2];
  });
  return Status::success();
}

}  // namespace wfc

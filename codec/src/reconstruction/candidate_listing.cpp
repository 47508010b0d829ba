#include "reconstruction/candidate_listing.h"

#include <algorithm>

namespace wfc {

Status listThreeCycles(const EdgeGraph& g, uint64_t max_candidates, std::vector<Candidate>& out,
                          uint64_t max_work, std::vector<uint32_t>* edge_share) {
  out.clear();
  uint32_t* share_of = nullptr;
  if (edge_share) {
    edge_share->assign(g.edge_count, 0);
    share_of = edge_share->data();
  }
  const uint32_t n = g.vertex_count;
  // A mesh has about as many triangles as 2/3 of its edges.
  out.reserve(std::min<uint64_t>(max_candidates, g.edge_count));
  // mark[w] = 1 + id of edge {u, w} while u is being processed.
  std::vector<uint32_t> mark(n, 0);
  uint64_t work = 0;
  const uint32_t* offsets = g.out_offsets.data();
  const uint32_t* out_vertex = g.out_vertex.data();
  const uint32_t* out_edge = g.out_edge.data();
  for (uint32_t u = 0; u < n; ++u) {
    const uint32_t begin = offsets[u], end = offsets[u + 1];
    if (end - begin < 2) continue;  // a 3-cycle's lowest-ranked vertex has two out-edges in it
    for (uint32_t k = begin; k < end; ++k) mark[out_vertex[k]] = out_edge[k] + 1;
    uint64_t steps = 0;
    for (uint32_t k = begin; k < end; ++k) steps += offsets[out_vertex[k] + 1] - offsets[out_vertex[k]];
    if (steps > max_work - std::min(max_work, work))
      return Status::failure(Error::kLimitExceeded, "listing the 3-cycles takes more than " +
                                                        std::to_string(max_work) + " steps (decode limit)");
    work += steps;
    for (uint32_t k = begin; k < end; ++k) {
      const uint32_t v = out_vertex[k], e_uv = out_edge[k];
      for (uint32_t j = offsets[v]; j < offsets[v + 1]; ++j) {
        const uint32_t w = out_vertex[j];
        const uint32_t e_uw_plus_one = mark[w];
        if (!e_uw_plus_one) continue;
        if (out.size() >= max_candidates)
          return Status::failure(Error::kLimitExceeded, "edge graph has more than " + std::to_string(max_candidates) +
                                                            " 3-cycles (decode limit)");
        // Sort the three vertices, carrying the edge opposite each.
        uint32_t vs[3] = {u, v, w};
        uint32_t opposite[3] = {out_edge[j], e_uw_plus_one - 1, e_uv};
        if (vs[0] > vs[1]) std::swap(vs[0], vs[1]), std::swap(opposite[0], opposite[1]);
        if (vs[1] > vs[2]) std::swap(vs[1], vs[2]), std::swap(opposite[1], opposite[2]);
        if (vs[0] > vs[1]) std::swap(vs[0], vs[1]), std::swap(opposite[0], opposite[1]);
        out.push_back(Candidate{{vs[0], vs[1], vs[2]}, {opposite[2], opposite[0], opposite[1]}});
        if (share_of) {
          ++share_of[out_edge[j]];
          ++share_of[e_uw_plus_one - 1];
          ++share_of[e_uv];
        }
      }
    }
    for (uint32_t k = begin; k < end; ++k) mark[out_vertex[k]] = 0;
  }
  return Status::success();
}

}  // namespace wfc

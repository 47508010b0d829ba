#include "reconstruction/candidate_listing.h"

#include <algorithm>
#include <string>

namespace wfc {
namespace {

// Where b has more than this many times the lower edges that c has below b,
// c's are searched in b's instead of b's scanned against c's marks.
constexpr uint32_t kSearchRatio = 8;

}  // namespace

Status listThreeCycles(const EdgeGraph& g, const EdgeList& edges, uint64_t max_candidates,
                       std::vector<Candidate>& out, uint64_t max_work, std::vector<uint32_t>* edge_share) {
  out.clear();
  uint32_t* share_of = nullptr;
  if (edge_share) {
    edge_share->assign(g.edge_count, 0);
    share_of = edge_share->data();
  }
  const uint32_t n = g.vertex_count;
  // A closed mesh has 2/3 as many triangles as edges; a few false 3-cycles
  // come on top. Reserving for that (rather than one per edge) keeps the
  // list, alive through the whole decode, a third smaller; a graph with
  // more 3-cycles (inner faces, tetrahedra) grows it.
  const uint64_t expected = uint64_t(g.edge_count) * 2 / 3;
  out.reserve(std::min<uint64_t>(max_candidates, expected + expected / 16 + 16));
  // mark[a] = 1 + id of edge {a, c} while c is being processed.
  std::vector<uint32_t> mark(n, 0);
  uint64_t work = 0;
  const uint32_t* lower = g.lower_begin.data();
  auto emit = [&](uint32_t a, uint32_t b, uint32_t c, uint32_t e_ab, uint32_t e_bc, uint32_t e_ac) -> bool {
    if (out.size() >= max_candidates) return false;
    out.push_back(Candidate{{a, b, c}, {e_ab, e_bc, e_ac}});
    if (share_of) ++share_of[e_ab], ++share_of[e_bc], ++share_of[e_ac];
    return true;
  };
  auto tooMany = [&] {
    return Status::failure(Error::kLimitExceeded, "edge graph has more than " + std::to_string(max_candidates) +
                                                      " 3-cycles (decode limit)");
  };
  for (uint32_t c = 0; c < n; ++c) {
    const uint32_t begin = lower[c], end = lower[c + 1];
    if (end - begin < 2) continue;  // a 3-cycle's largest vertex has two lower edges in it
    for (uint32_t k = begin; k < end; ++k) mark[edges[k].first] = k + 1;
    for (uint32_t k = begin + 1; k < end; ++k) {
      const uint32_t b = edges[k].first, below = k - begin;
      const uint32_t b_begin = lower[b], b_end = lower[b + 1];
      if (b_end - b_begin <= kSearchRatio * below) {
        work += b_end - b_begin;
        for (uint32_t j = b_begin; j < b_end; ++j) {
          const uint32_t mark_a = mark[edges[j].first];
          if (mark_a && !emit(edges[j].first, b, c, j, k, mark_a - 1)) return tooMany();
        }
      } else {
        for (uint32_t i = begin; i < k; ++i) {
          const uint32_t a = edges[i].first;
          // b's lower edges ascend by their smaller end.
          uint32_t lo = b_begin, hi = b_end;
          while (lo < hi) {
            const uint32_t mid = lo + (hi - lo) / 2;
            if (edges[mid].first < a) lo = mid + 1;
            else hi = mid;
            ++work;
          }
          if (lo < b_end && edges[lo].first == a && !emit(a, b, c, lo, k, i)) return tooMany();
        }
      }
      if (work > max_work)
        return Status::failure(Error::kLimitExceeded, "listing the 3-cycles takes more than " +
                                                          std::to_string(max_work) + " steps (decode limit)");
    }
    for (uint32_t k = begin; k < end; ++k) mark[edges[k].first] = 0;
  }
  // A list that outgrew the reserve (volume meshes: more 3-cycles than 2/3
  // of the edges) holds up to as much again unused through the
  // reconstruction, whose peak it then is; format-spec 13 charges a 3-cycle
  // 40 bytes, the candidate's 24 among them, not a doubled 48. So it is cut
  // to size (tests/decode_memory_test.cpp, cube_40k-like grids: peak 13.4
  // -> 11.7 MB at 20^3 cubes, 29.0 -> 25.4 MB at 26^3; within B + 40 C + M2
  // either way since phase 2's own check, 0.99 -> 0.87 of B + 40 C).
  if (out.capacity() - out.size() > out.size() / 8) std::vector<Candidate>(out).swap(out);
  return Status::success();
}

}  // namespace wfc

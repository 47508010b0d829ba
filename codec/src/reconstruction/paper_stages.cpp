// Skala's staged reconstruction (seed paper, section 5), as normative in
// format-spec section 6.3. Candidates are in one of three states; share[e]
// counts the candidates still alive (pending or accepted) on edge e.
//
//   Stage 1: accept pending triangles whose edges are each shared by at most
//            two candidates ("sharing common edge twice only"; an edge in one
//            candidate is a border edge of an open surface).
//   Stage 2: ... exactly one edge shared three times, the others at most twice.
//   Stage 3: ... exactly two edges shared three times.
//   Stage 4: reject triangles whose three edges are all shared three times:
//            the virtual triangles (glued tetrahedra, ring cross-sections).
//
// Each stage decides on the counts as they stand when it starts, so its result
// does not depend on candidate order. After each stage the paper's "update
// data structures": an edge with two accepted faces is closed, and every
// pending candidate on it is rejected. What is still pending after stage 4
// (edges in four or more candidates, which the paper does not treat) is
// rejected; the encoder's corrections add back whatever of it is a face.
#include "reconstruction/reconstruction.h"

#include <algorithm>

namespace wfc {
namespace {

enum : uint8_t { kPending = 0, kAccepted = 1, kRejected = 2 };

}  // namespace

void reconstructPaper(const std::vector<Candidate>& candidates, const std::vector<uint32_t>& edge_share,
                      std::vector<uint8_t>& accepted, ReconstructionStats& stats) {
  const size_t n = candidates.size();
  std::vector<uint8_t> state(n, kPending);
  // share falls as candidates are rejected: a copy of the listing's counts.
  std::vector<uint32_t> share = edge_share, faces_on_edge(edge_share.size(), 0);

  auto reject = [&](size_t i) {
    state[i] = kRejected;
    for (uint32_t e : candidates[i].e) --share[e];
  };
  // Reject pending candidates on edges that already carry two faces.
  auto closeSaturatedEdges = [&]() {
    for (size_t i = 0; i < n; ++i) {
      if (state[i] != kPending) continue;
      const Candidate& c = candidates[i];
      if (faces_on_edge[c.e[0]] >= 2 || faces_on_edge[c.e[1]] >= 2 || faces_on_edge[c.e[2]] >= 2) reject(i);
    }
  };
  auto edgesSharedThrice = [&](const Candidate& c, bool& above_three) {
    int thrice = 0;
    above_three = false;
    for (uint32_t e : c.e) {
      thrice += share[e] == 3;
      above_three |= share[e] > 3;
    }
    return thrice;
  };

  std::vector<size_t> decided;
  for (int stage = 1; stage <= 4; ++stage) {
    decided.clear();
    for (size_t i = 0; i < n; ++i) {
      if (state[i] != kPending) continue;
      bool above_three;
      int thrice = edgesSharedThrice(candidates[i], above_three);
      if (!above_three && thrice == stage - 1) decided.push_back(i);
    }
    if (stage < 4) {
      for (size_t i : decided) {
        state[i] = kAccepted;
        for (uint32_t e : candidates[i].e) ++faces_on_edge[e];
      }
      stats.accepted_per_stage[stage - 1] += decided.size();
    } else {
      for (size_t i : decided) reject(i);
      stats.rejected_stage4 += decided.size();
    }
    closeSaturatedEdges();
  }

  accepted.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    if (state[i] == kAccepted) accepted[i] = 1;
    if (state[i] == kPending) ++stats.left_undecided;
  }

  // Border check (section 5, open surfaces): the border edges, those with one
  // accepted face, must form closed curves, i.e. meet each vertex an even
  // number of times. A diagnostic: the corrections repair what it finds.
  std::vector<uint8_t> border_parity;
  uint32_t max_vertex = 0;
  for (const Candidate& c : candidates) max_vertex = std::max(max_vertex, c.v[2] + 1);
  border_parity.assign(max_vertex, 0);
  for (size_t i = 0; i < n; ++i) {
    if (!accepted[i]) continue;
    const Candidate& c = candidates[i];
    const uint32_t ends[3][2] = {{c.v[0], c.v[1]}, {c.v[1], c.v[2]}, {c.v[0], c.v[2]}};
    for (int k = 0; k < 3; ++k) {
      if (faces_on_edge[c.e[k]] != 1) continue;  // each border edge has one accepted face
      border_parity[ends[k][0]] ^= 1;
      border_parity[ends[k][1]] ^= 1;
    }
  }
  for (uint8_t p : border_parity) stats.open_border_vertices += p;
}

}  // namespace wfc

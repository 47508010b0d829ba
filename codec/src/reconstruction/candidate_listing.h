// The 3-cycles of the edge graph: the candidate triangles (format-spec 6.2).
#pragma once

#include <cstdint>
#include <vector>

#include "reconstruction/edge_graph.h"
#include "wfc/wfc.h"

namespace wfc {

// A 3-cycle with v[0] < v[1] < v[2]; e[0] = {v0,v1}, e[1] = {v1,v2}, e[2] = {v0,v2}.
struct Candidate {
  uint32_t v[3];
  uint32_t e[3];
};

// All 3-cycles, in listing order (format-spec 6.2): for each vertex u in
// index order, for each out-neighbour v of u, for each out-neighbour w of v
// that is also an out-neighbour of u, the cycle (u, v, w). That order is the
// candidates' canonical order; no sort. Stops with kLimitExceeded past
// max_candidates, or past max_work steps of the inner loop (a graph with
// few triangles can still cost O(E^1.5) to list: a real mesh takes a few
// steps per edge, a hostile stream is cut off).
// edge_share, when given, receives per edge id the number of candidates on
// that edge: the reconstructions' first count, taken here while each
// candidate's edges are at hand rather than in one more pass over them all.
Status listThreeCycles(const EdgeGraph& graph, uint64_t max_candidates, std::vector<Candidate>& out,
                          uint64_t max_work = UINT64_MAX, std::vector<uint32_t>* edge_share = nullptr);

}  // namespace wfc

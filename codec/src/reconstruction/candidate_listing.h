// The 3-cycles of the edge graph: the candidate triangles (format-spec 6.2).
#pragma once

#include <cstdint>
#include <vector>

#include "common/ids.h"
#include "reconstruction/edge_graph.h"
#include "wfc/wfc.h"

namespace wfc {

// A 3-cycle with v[0] < v[1] < v[2]; e[0] = {v0,v1}, e[1] = {v1,v2}, e[2] = {v0,v2}.
struct Candidate {
  uint32_t v[3];
  uint32_t e[3];
};

// All 3-cycles, in listing order (format-spec 6.2): by their largest vertex
// c ascending, then their middle vertex b ascending (a lower neighbour of
// c), then their smallest a ascending (a lower neighbour of both). So the
// listing walks each vertex's lower edges, which the edge list keeps
// together, in one pass over the vertices; a common lower neighbour of b and
// c is found by scanning b's lower edges against marks on c's, or, where b
// has many more lower edges than c has below b, by searching b's for each
// of c's (bounded work at a fan's centre). Stops with kLimitExceeded past
// max_candidates, or past max_work steps (a graph with few triangles can
// still cost much to list: a real mesh takes a few steps per edge, a
// hostile stream is cut off).
// edge_share, when given, receives per edge id the number of candidates on
// that edge: the reconstructions' first count, taken here while each
// candidate's edges are at hand rather than in one more pass over them all.
Status listThreeCycles(const EdgeGraph& graph, const EdgeList& edges, uint64_t max_candidates,
                       std::vector<Candidate>& out, uint64_t max_work = UINT64_MAX,
                       std::vector<uint32_t>* edge_share = nullptr);

}  // namespace wfc

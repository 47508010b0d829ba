// The index kinds that meet in the codec. They are all 32-bit, and mixing
// them up compiles; the aliases say at every interface which one is meant.
//
//   VertexId   a vertex's canonical index (format-spec 5.1): its position in
//              the stream's vertex order
//   EdgeId     an edge's index in the edge list (6.1): edges (a, b), a < b,
//              ordered by b, then a (the order the edge stream creates them)
//   Place      a vertex's index in the vertex stream's prediction order
//              (9.1.2); equal to its VertexId in vertex id order
//   CandidateId a 3-cycle's index in listing order (6.2)
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace wfc {

using VertexId = uint32_t;
using EdgeId = uint32_t;
using Place = uint32_t;
using CandidateId = uint32_t;

// An undirected edge (a, b) with a < b.
using Edge = std::pair<VertexId, VertexId>;
// Edges unique and sorted by (b, a): the edge list of format-spec 6.1. Each
// vertex's edges to lower vertices are contiguous, ascending.
using EdgeList = std::vector<Edge>;

// The edge list's order: by the larger end, then the smaller.
inline bool edgeOrderLess(const Edge& x, const Edge& y) {
  return x.second != y.second ? x.second < y.second : x.first < y.first;
}

}  // namespace wfc

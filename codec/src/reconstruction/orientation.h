// Face orientation (format-spec section 8). Two faces on a manifold edge
// (an edge of exactly two faces) are predicted to run it in opposite
// directions. The decoder joins faces across every manifold edge (in edge
// id order, with a union-find that carries the relative orientation) except
// the "twisted" edges the stream lists, where the two faces run the edge the
// same way; each resulting component then takes one orientation bit for its
// first face, listed when it is 1. A consistently oriented mesh costs at
// most one listed component per connected piece, and a linear pass.
#pragma once

#include <cstdint>
#include <vector>

#include "reconstruction/candidate_listing.h"
#include "streams/winding_stream.h"
#include "wfc/wfc.h"

namespace wfc {

// The first two faces on each edge as corners 3 * face + slot (the edge's
// slot in that face's candidate); second is kManyFaces once a third face
// arrives, first and second are kNoFace while absent.
constexpr uint32_t kNoFace = UINT32_MAX, kManyFaces = UINT32_MAX - 1;
struct EdgeFaces {
  uint32_t first = kNoFace, second = kNoFace;
  bool manifold() const { return second < kManyFaces; }
};
std::vector<EdgeFaces> facesOnEdges(const std::vector<Candidate>& candidates, const std::vector<uint32_t>& instances,
                                    uint32_t edge_count);

// orientation[i] of face instance i (candidate c = candidates[instances[i]]):
// 0 = (c.v0, c.v1, c.v2), 1 = (c.v0, c.v2, c.v1).
WindingHints windingHints(const std::vector<Candidate>& candidates, const std::vector<uint32_t>& instances,
                          uint32_t edge_count, const std::vector<uint8_t>& orientation);

// kCorruptStream when a twisted edge is not a manifold edge or a flipped
// component does not exist.
Status applyWinding(const std::vector<Candidate>& candidates, const std::vector<uint32_t>& instances,
                    uint32_t edge_count, const WindingHints& hints, std::vector<uint8_t>& orientation);

}  // namespace wfc

// What encoder and decoder share about a mesh's faces once its vertices are
// in canonical order: the edge set, the candidates, the reconstruction and
// the decoded face instances (format-spec sections 5 to 8). The encoder
// builds it from the input faces, the decoder from the streams; both then
// run the same reconstruction on it.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "corrections.h"
#include "edge_graph.h"
#include "reconstruction.h"
#include "triangle_enumeration.h"
#include "wfc/wfc.h"

namespace wfc {

struct FaceModel {
  std::vector<std::pair<uint32_t, uint32_t>> edges;  // (a, b), a < b, sorted unique
  EdgeGraph graph;
  std::vector<Candidate> candidates;
  std::vector<uint32_t> edge_share;  // candidates per edge id, counted by the listing
  std::vector<uint8_t> accepted;
  ReconstructionStats stats;
  double reconstruction_seconds = 0;  // listing + reconstruction
};

// The decoder's default candidate limit for an edge count (DecodeLimits).
uint64_t defaultCandidateLimit(uint64_t edge_count);
// The decoder's default work limit (DecodeLimits::max_work): steps of the
// 3-cycle listing, and separately of the link rule. Real meshes take a few
// per edge; hostile dense graphs are cut off with kLimitExceeded instead of
// running for hours.
uint64_t defaultWorkLimit(uint64_t edge_count);

// Builds the graph of model.edges and lists its 3-cycles.
Status listCandidates(uint32_t vertex_count, uint64_t max_candidates, uint64_t max_work, FaceModel& model);

// Runs the reconstruction on the listed candidates (fills accepted, stats).
Status reconstructModel(Reconstruction method, const std::vector<uint32_t>& edge_faces, DecisionSource& decisions,
                        uint64_t max_work, FaceModel& model);

// The decoded faces, canonical order (format-spec 5.2): the face instances
// with their orientation, then the explicit faces.
// Written straight into triangles (3 corners per face): the decoder's
// output array, with no intermediate copy.
void canonicalFaces(const std::vector<Candidate>& candidates, const std::vector<uint32_t>& instances,
                    const std::vector<uint8_t>& orientation, const Corrections& corrections,
                    std::vector<uint32_t>& triangles);

}  // namespace wfc

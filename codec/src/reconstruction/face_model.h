// What encoder and decoder share about a mesh's faces once its vertices are
// in canonical order: the edge set, the candidates, the reconstruction and
// the decoded face instances (format-spec sections 5 to 8). The encoder
// builds it from the input faces, the decoder from the streams; both then
// run the same reconstruction on it.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "common/default_limits.h"
#include "common/ids.h"
#include "reconstruction/candidate_listing.h"
#include "reconstruction/corrections.h"
#include "reconstruction/edge_graph.h"
#include "reconstruction/reconstruction.h"
#include "wfc/wfc.h"

namespace wfc {

struct FaceModel {
  EdgeList edges;  // (a, b), a < b, unique, by b then a (format-spec 6.1)
  EdgeGraph graph;
  std::vector<Candidate> candidates;
  std::vector<uint32_t> edge_share;  // candidates per edge id, counted by the listing
  std::vector<uint8_t> accepted;
  ReconstructionStats stats;
};

// Builds the graph of model.edges and lists its 3-cycles.
Status listCandidates(uint32_t vertex_count, uint64_t max_candidates, uint64_t max_work, FaceModel& model);

// Runs the reconstruction on the listed candidates (fills accepted, stats);
// max_bytes bounds the propagation's phase-2 state (format-spec 13).
Status reconstructModel(Reconstruction method, const std::vector<uint32_t>& edge_faces, DecisionSource& decisions,
                        uint64_t max_work, uint64_t max_bytes, FaceModel& model);

// The decoded faces, canonical order (format-spec 5.2): the face instances
// with their orientation, then the explicit faces.
// Written straight into triangles (3 corners per face): the decoder's
// output array, with no intermediate copy.
void canonicalFaces(const std::vector<Candidate>& candidates, const std::vector<uint32_t>& instances,
                    const std::vector<uint8_t>& orientation, const Corrections& corrections,
                    std::vector<uint32_t>& triangles);

}  // namespace wfc

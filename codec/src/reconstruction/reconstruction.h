// Face reconstruction: which candidate triangles (3-cycles) are faces
// (format-spec section 6: 6.3 the paper's stages, 6.4 propagation). The
// encoder runs the same function as the decoder, so the corrections it
// writes are exactly what the decoder needs.
#pragma once

#include <cstdint>
#include <vector>

#include "reconstruction/candidate_listing.h"
#include "reconstruction/decisions.h"
#include "reconstruction/edge_graph.h"
#include "wfc/wfc.h"

namespace wfc {

struct ReconstructionStats {
  // Paper (format-spec 6.3).
  uint64_t accepted_per_stage[3] = {0, 0, 0};  // paper stages 1, 2, 3
  uint64_t rejected_stage4 = 0;                // paper stage 4 (all edges shared three times)
  uint64_t left_undecided = 0;                 // pending after stage 4 (no stage matched): rejected
  uint64_t open_border_vertices = 0;           // border check: vertices with an odd border degree
};

// accepted[i] = 1 when candidates[i] is reconstructed as a face.
// edge_share[e]: candidates on edge e, as the listing counted them
// (listThreeCycles); when it is not one count per edge they are counted
// here.
// edge_faces[e]: faces the propagation assumes on edge e (hint stream;
// 2 unless the encoder listed e; empty: all 2); the paper's stages ignore it.
// max_work bounds the link rule's steps, max_bytes the propagation's phase-2
// state (format-spec 13; kLimitExceeded past either).
Status reconstructFaces(Reconstruction method, const EdgeGraph& graph, const std::vector<Candidate>& candidates,
                        const std::vector<uint32_t>& edge_share, const std::vector<uint32_t>& edge_faces,
                        DecisionSource& decisions, std::vector<uint8_t>& accepted, ReconstructionStats& stats,
                        uint64_t max_work = UINT64_MAX, uint64_t max_bytes = UINT64_MAX);

// Seed paper section 5, stages 1 to 4 and the border check (paper_stages.cpp).
// edge_share as for reconstructFaces, one count per edge.
void reconstructPaper(const std::vector<Candidate>& candidates, const std::vector<uint32_t>& edge_share,
                      std::vector<uint8_t>& accepted, ReconstructionStats& stats);

// Constraint propagation with decisions (propagation.cpp);
// edge_share as for reconstructPaper.
Status reconstructPropagate(const EdgeGraph& graph, const std::vector<Candidate>& candidates,
                            const std::vector<uint32_t>& edge_share, const std::vector<uint32_t>& edge_faces,
                            DecisionSource& decisions, std::vector<uint8_t>& accepted, uint64_t max_work,
                            uint64_t max_bytes = UINT64_MAX);

}  // namespace wfc

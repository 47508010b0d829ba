// Face reconstruction: which candidate triangles (3-cycles) are faces
// (format-spec section 6.3). The encoder runs the same function as the
// decoder, so the corrections it writes are exactly what the decoder needs.
#pragma once

#include <cstdint>
#include <vector>

#include "triangle_enumeration.h"
#include "wfc/wfc.h"

namespace wfc {

struct ReconstructionStats {
  uint64_t accepted_per_stage[3] = {0, 0, 0};  // paper stages 1, 2, 3
  uint64_t rejected_stage4 = 0;                // paper stage 4 (all edges shared three times)
  uint64_t rejected_saturated = 0;             // an edge already had two accepted faces
  uint64_t left_undecided = 0;                 // edges in four or more candidates: rejected
  uint64_t open_border_vertices = 0;           // border check: vertices with an odd border degree
};

// accepted[i] = 1 when candidates[i] is reconstructed as a face.
void reconstructFaces(Reconstruction method, const std::vector<Candidate>& candidates, uint32_t edge_count,
                      std::vector<uint8_t>& accepted, ReconstructionStats& stats);

// Seed paper section 5, stages 1 to 4 and the border check.
void reconstructPaper(const std::vector<Candidate>& candidates, uint32_t edge_count, std::vector<uint8_t>& accepted,
                      ReconstructionStats& stats);

}  // namespace wfc

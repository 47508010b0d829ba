// The hint stream (format-spec section 12): side information for the
// propagating reconstruction. Edge face counts, for the edges the encoder
// chose to list, replace the two-faces-per-edge prior; decision bits answer,
// in the order it asks, for each candidate the propagation could not settle.
#pragma once

#include <cstdint>
#include <vector>

#include "wfc/wfc.h"

namespace wfc {

struct EdgeFaceCount {
  uint32_t edge;   // edge id
  uint32_t faces;  // distinct faces on the edge, never 2 (the default)
};

struct Hints {
  std::vector<EdgeFaceCount> edge_face_counts;  // ascending edge ids
  std::vector<uint8_t> decisions;               // one per asked candidate, 0 or 1
};

// Per-edge face counts the reconstruction assumes: 2 unless listed. Empty
// when nothing is listed (every count is 2).
std::vector<uint32_t> edgeFaceNeeds(uint32_t edge_count, const std::vector<EdgeFaceCount>& listed);

void writeHints(const Hints& hints, std::vector<uint8_t>& out);
// At most one decision per candidate; listed edges below edge_count.
Status readHints(const uint8_t* data, size_t size, uint32_t edge_count, uint64_t candidate_count, Hints& hints);

}  // namespace wfc

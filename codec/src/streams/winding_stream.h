// The winding stream (format-spec 8.2): the manifold edges whose two faces
// run the edge the same way ("twisted"), and the orientation components
// whose first face has orientation 1 ("flipped"). The orientation solver
// that produces and applies them is reconstruction/orientation.h.
#pragma once

#include <cstdint>
#include <vector>

#include "wfc/wfc.h"

namespace wfc {

struct WindingHints {
  std::vector<uint32_t> twisted_edges;        // ascending manifold edge ids
  std::vector<uint32_t> flipped_components;   // ascending component ranks (components by first face)
  uint64_t count() const { return twisted_edges.size() + flipped_components.size(); }
};

void writeWinding(const WindingHints& hints, std::vector<uint8_t>& out);
// Lists are strictly increasing, edges below edge_count, ranks below face_count.
Status readWinding(const uint8_t* data, size_t size, uint32_t edge_count, uint64_t face_count, WindingHints& hints);

}  // namespace wfc

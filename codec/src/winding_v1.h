// Face orientation of format version 1 streams (format-spec 8.3): a
// breadth-first propagation across manifold edges whose exceptions are
// faces in propagation order. Decode only; the encoder writes version 2.
#pragma once

#include <cstdint>
#include <vector>

#include "triangle_enumeration.h"
#include "wfc/wfc.h"

namespace wfc {

std::vector<uint8_t> applyWindingV1(const std::vector<Candidate>& candidates, const std::vector<uint32_t>& instances,
                                    uint32_t edge_count, const std::vector<uint32_t>& exceptions);
// Exceptions are strictly increasing propagation ranks below face_count.
Status readWindingV1(const uint8_t* data, size_t size, uint64_t face_count, std::vector<uint32_t>& exceptions);

}  // namespace wfc

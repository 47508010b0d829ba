// Face orientation (format-spec section 8). Orientation is propagated from
// face to face across manifold edges (edges of exactly two faces): the
// neighbour is predicted to run the shared edge the other way. The winding
// stream lists the faces, in propagation order, whose orientation differs
// from the prediction; for a consistently oriented mesh that is at most the
// first face of each component.
#pragma once

#include <cstdint>
#include <vector>

#include "triangle_enumeration.h"
#include "wfc/wfc.h"

namespace wfc {

// orientation[i] of face instance i (candidate c = candidates[instances[i]]):
// 0 = (c.v0, c.v1, c.v2), 1 = (c.v0, c.v2, c.v1).
std::vector<uint32_t> windingExceptions(const std::vector<Candidate>& candidates, const std::vector<uint32_t>& instances,
                                        uint32_t edge_count, const std::vector<uint8_t>& orientation);

std::vector<uint8_t> applyWindingExceptions(const std::vector<Candidate>& candidates,
                                            const std::vector<uint32_t>& instances, uint32_t edge_count,
                                            const std::vector<uint32_t>& exceptions);

void writeWinding(const std::vector<uint32_t>& exceptions, std::vector<uint8_t>& out);
// Exceptions are strictly increasing propagation ranks below face_count.
Status readWinding(const uint8_t* data, size_t size, uint64_t face_count, std::vector<uint32_t>& exceptions);

}  // namespace wfc

// The order stream (format-spec section 11), present only with KEEP_ORDER:
// how to go from the canonical mesh back to the input's vertex order, face
// order and first corners.
#pragma once

#include <cstdint>
#include <vector>

#include "wfc/wfc.h"

namespace wfc {

// vertex_of_canonical[i]: input index of canonical vertex i (a permutation).
// face_codes[k] = 3 * canonical face index + rotation, for input face k (a
// permutation of the canonical faces; rotation 0..2 picks the first corner).
void writeOrder(const std::vector<uint32_t>& vertex_of_canonical, const std::vector<uint64_t>& face_codes,
                std::vector<uint8_t>& out);
Status readOrder(const uint8_t* data, size_t size, uint32_t vertex_count, uint64_t face_count,
                 std::vector<uint32_t>& vertex_of_canonical, std::vector<uint64_t>& face_codes);

}  // namespace wfc

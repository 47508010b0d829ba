// Canonical vertex and face order (format-spec section 5).
#pragma once

#include <cstdint>
#include <vector>

namespace wfc {

// Vertices sorted by the Morton (z-order) interleaving of their three order
// keys (x most significant at each bit), ties by input index. Returns, for
// each canonical position, the input vertex index.
std::vector<uint32_t> canonicalVertexOrder(const std::vector<uint32_t>& keys);

// The rotation (0, 1 or 2) of a corner triple that is lexicographically
// smallest; rotate(t, r) = (t[r], t[r+1], t[r+2]).
int smallestRotation(const uint32_t t[3]);

}  // namespace wfc

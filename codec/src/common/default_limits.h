// The decoder's default limits that depend on the stream (DecodeLimits
// fields left 0), shared by the container's raw-size bounds, the 3-cycle
// listing and the encoder, which writes only streams that decode under
// them (format-spec 13).
#pragma once

#include <cstdint>

namespace wfc {

// Candidates (3-cycles) the decoder may list: far above any real mesh
// (false triangles are rare), far below what a hostile dense graph asks for.
inline uint64_t defaultCandidateLimit(uint64_t edge_count) { return 4 * edge_count + 1024; }

// Steps of the 3-cycle listing, and separately of the link rule. Real
// meshes take a few per edge; hostile dense graphs are cut off with
// kLimitExceeded instead of running for hours.
inline uint64_t defaultWorkLimit(uint64_t edge_count) { return 1024 * edge_count + (uint64_t(1) << 22); }

}  // namespace wfc

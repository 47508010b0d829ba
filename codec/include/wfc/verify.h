// Checks that a decoded mesh is exactly the encoded one: the same vertex
// count, positions within half a grid step (bit for bit when lossless),
// every attribute within the error of its coding (format-spec 16), and
// the same face multiset with the same winding, under the canonical vertex
// order of format-spec 5.1 (or the identity with keep_order, where face order
// and first corners must match too). Used by `wfc demo`, the benchmark and
// the tests.
#pragma once

#include "wfc/wfc.h"

namespace wfc {

// options: those the stream was encoded with. kInvalidMesh with the first
// difference found when the meshes differ.
WFC_API Status verifyDecoded(const Mesh& input, const EncodeOptions& options, const Mesh& decoded);

// The largest |decoded - input| coordinate difference under the same vertex
// correspondence (0 when counts differ).
WFC_API double maxPositionError(const Mesh& input, const EncodeOptions& options, const Mesh& decoded);

// The grid step the encoder uses for this mesh and options (0 when lossless).
WFC_API double gridStep(const Mesh& input, const EncodeOptions& options);

}  // namespace wfc

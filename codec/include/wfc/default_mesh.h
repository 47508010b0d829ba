// The built-in default mesh `wfc demo` runs on when given no input.
#pragma once

#include "wfc/wfc.h"

namespace wfc {

// A trefoil knot tube: a closed, consistently oriented genus-1 surface of
// segments * sides vertices and 2 * segments * sides triangles (defaults:
// 9216 vertices, 18432 triangles).
WFC_API Mesh defaultMesh(int segments = 576, int sides = 16);

}  // namespace wfc

// Position grids (format-spec section 4). The default grid is Draco's: the
// origin is the per-axis minimum, the step is the largest bounding-box extent
// divided by 2^bits - 1, so wfc and Draco at the same bits quantize alike.
#pragma once

#include <cstdint>
#include <vector>

#include "wfc/wfc.h"

namespace wfc {

struct Grid {
  float origin[3] = {0, 0, 0};
  double step = 1.0;
  int bits = 0;            // 0 with lossless positions
  bool explicit_grid = false;
};

// The grid the options ask for. Fails on bits outside 1..30 or a bad explicit grid.
Status chooseGrid(const Mesh& mesh, const EncodeOptions& options, Grid& grid);

// Integer cell per coordinate: floor((v - origin) / step + 0.5), in double.
// kUnrepresentable if a value leaves int32 (explicit grids only).
Status quantizePositions(const std::vector<float>& positions, const Grid& grid, std::vector<int32_t>& cells);

// The decoded coordinate of a cell: float(double(origin) + double(cell) * step).
inline float dequantize(float origin, double step, int32_t cell) {
  return float(double(origin) + double(cell) * step);
}

// Order-preserving unsigned keys, used only to sort vertices (canonical_order).
inline uint32_t orderKeyOfCell(int32_t cell) { return uint32_t(cell) ^ 0x80000000u; }
uint32_t orderKeyOfFloat(float v);

}  // namespace wfc

// Quantization grids in which a peer's output is compared with the input.
//
// Every codec here puts positions on the same cube (origin = per-axis
// minimum, side = largest extent, 2^q - 1 steps), but Draco rounds in float
// and wfc in double, so a coordinate near a half step can land in
// neighbouring cells. Each peer is therefore judged in its own grid: the
// input cell is computed the way that codec computes it, the decoded cell is
// read back from the decoded float, which lies within rounding of a cell
// centre.
#pragma once

#include <cstdint>

#include "wfc/wfc.h"

namespace wfc_bench {

class CellGrid {
 public:
  // wfc's grid (codec/src/quantization.cpp): cell = floor((v - origin) / step + 0.5)
  // in double, step = wfc::gridStep. Also used by the meshopt and naive peers.
  static CellGrid wfcGrid(const wfc::Mesh& mesh, int bits);
  // Draco 1.5.5's AttributeQuantizationTransform: value = float(v - min),
  // cell = floor(value * inverse_delta + 0.5f) in float, decoded
  // value = float(cell) * delta + min, with inverse_delta = max_q / range and
  // delta = range / max_q in float.
  static CellGrid dracoGrid(const wfc::Mesh& mesh, int bits);

  int bits() const { return bits_; }
  // The grid step in input units (for error / step ratios).
  double step() const { return step_; }
  const float* origin() const { return origin_; }

  // The cell the codec puts an input coordinate in.
  int64_t inputCell(float v, int axis) const;
  // The cell a decoded coordinate stands for (nearest cell centre).
  int64_t decodedCell(float v, int axis) const;
  // Three cells packed into one key (21 bits each; bits <= 21). Cells outside
  // the grid get kOffGrid.
  static constexpr uint64_t kOffGrid = ~uint64_t(0);
  uint64_t key(int64_t cx, int64_t cy, int64_t cz) const;

 private:
  enum class Rounding { kDouble, kDracoFloat };
  Rounding rounding_ = Rounding::kDouble;
  int bits_ = 0;
  float origin_[3] = {0, 0, 0};
  double step_ = 1;
  float draco_inverse_delta_ = 1;
  float draco_delta_ = 1;
};

}  // namespace wfc_bench

#include "cell_grid.h"

#include <algorithm>
#include <cmath>

#include "wfc/verify.h"

namespace wfc_bench {
namespace {

void minMax(const wfc::Mesh& mesh, float lo[3], float hi[3]) {
  for (int d = 0; d < 3; ++d) lo[d] = hi[d] = mesh.vertexCount() ? mesh.positions[d] : 0.0f;
  for (size_t i = 0; i < mesh.vertexCount(); ++i)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], mesh.positions[3 * i + d]);
      hi[d] = std::max(hi[d], mesh.positions[3 * i + d]);
    }
}

}  // namespace

CellGrid CellGrid::wfcGrid(const wfc::Mesh& mesh, int bits) {
  CellGrid g;
  g.rounding_ = Rounding::kDouble;
  g.bits_ = bits;
  float hi[3];
  minMax(mesh, g.origin_, hi);
  wfc::EncodeOptions options;
  options.quantization_bits = bits;
  g.step_ = wfc::gridStep(mesh, options);
  if (!(g.step_ > 0)) g.step_ = 1;
  return g;
}

CellGrid CellGrid::dracoGrid(const wfc::Mesh& mesh, int bits) {
  CellGrid g;
  g.rounding_ = Rounding::kDracoFloat;
  g.bits_ = bits;
  float hi[3];
  minMax(mesh, g.origin_, hi);
  float range = 0;
  for (int d = 0; d < 3; ++d) range = std::max(range, hi[d] - g.origin_[d]);
  if (range == 0.f) range = 1.f;  // Draco's rule for a single point
  const int32_t max_quantized = int32_t((1u << bits) - 1);
  g.draco_inverse_delta_ = static_cast<float>(max_quantized) / range;
  g.draco_delta_ = range / static_cast<float>(max_quantized);
  g.step_ = double(g.draco_delta_);
  return g;
}

int64_t CellGrid::inputCell(float v, int axis) const {
  if (rounding_ == Rounding::kDracoFloat) {
    float value = v - origin_[axis];
    value *= draco_inverse_delta_;
    return int64_t(std::floor(value + 0.5f));
  }
  return int64_t(std::floor((double(v) - double(origin_[axis])) / step_ + 0.5));
}

int64_t CellGrid::decodedCell(float v, int axis) const {
  return int64_t(std::llround((double(v) - double(origin_[axis])) / step_));
}

uint64_t CellGrid::key(int64_t cx, int64_t cy, int64_t cz) const {
  const int64_t limit = int64_t(1) << 21;
  if (cx < 0 || cy < 0 || cz < 0 || cx >= limit || cy >= limit || cz >= limit) return kOffGrid;
  return (uint64_t(cx) << 42) | (uint64_t(cy) << 21) | uint64_t(cz);
}

}  // namespace wfc_bench

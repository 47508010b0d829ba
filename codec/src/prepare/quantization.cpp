#include "prepare/quantization.h"

#include <cmath>
#include <cstring>
#include <limits>

namespace wfc {

Status chooseGrid(const Mesh& mesh, const EncodeOptions& options, Grid& grid) {
  grid = Grid{};
  if (options.lossless_positions) return Status::success();
  if (options.quantization_bits < 1 || options.quantization_bits > 30)
    return Status::failure(Error::kInvalidArgument,
                           "quantization bits must be 1..30, got " + std::to_string(options.quantization_bits));
  grid.bits = options.quantization_bits;
  if (options.explicit_grid) {
    for (int d = 0; d < 3; ++d) {
      if (!std::isfinite(options.grid_origin[d]))
        return Status::failure(Error::kInvalidArgument, "explicit grid origin is not finite");
      grid.origin[d] = options.grid_origin[d];
    }
    if (!std::isfinite(options.grid_step) || !(options.grid_step > 0))
      return Status::failure(Error::kInvalidArgument, "explicit grid step must be finite and positive");
    grid.step = options.grid_step;
    grid.explicit_grid = true;
    return Status::success();
  }
  size_t n = mesh.vertexCount();
  if (n == 0) return Status::success();
  float lo[3], hi[3];
  for (int d = 0; d < 3; ++d) lo[d] = hi[d] = mesh.positions[d];
  for (size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) {
      float v = mesh.positions[3 * i + d];
      if (v < lo[d]) lo[d] = v;
      if (v > hi[d]) hi[d] = v;
    }
  // Extent in double: on the axis of the largest extent the decoded maximum,
  // origin + (2^bits - 1) * step, then rounds back to the input's float, so
  // decode -> encode usually finds the same grid. Not always: another axis's
  // decoded maximum can round up past it (format-spec 4.6).
  double extent = 0;
  for (int d = 0; d < 3; ++d) {
    // + 0.0f turns a -0.0 minimum into +0.0: cell 0 decodes to +0.0, and the
    // origin must not depend on which zero the scan met first.
    grid.origin[d] = lo[d] + 0.0f;
    extent = std::max(extent, double(hi[d]) - double(lo[d]));
  }
  double cells = double((uint32_t(1) << grid.bits) - 1);
  grid.step = extent > 0 ? extent / cells : 1.0;
  return Status::success();
}

Status quantizePositions(const std::vector<float>& positions, const Grid& grid, std::vector<int32_t>& cells) {
  cells.resize(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) {
    double c = std::floor((double(positions[i]) - double(grid.origin[i % 3])) / grid.step + 0.5);
    if (!(c >= double(std::numeric_limits<int32_t>::min()) && c <= double(std::numeric_limits<int32_t>::max())))
      return Status::failure(Error::kUnrepresentable,
                             "vertex " + std::to_string(i / 3) + " lies outside the explicit grid's int32 range");
    cells[i] = int32_t(c);
    // An explicit grid can put a cell where no float lives; the decoder
    // would refuse such a stream, so the encoder refuses the mesh.
    if (!std::isfinite(dequantize(grid.origin[i % 3], grid.step, cells[i])))
      return Status::failure(Error::kUnrepresentable,
                             "vertex " + std::to_string(i / 3) + " decodes outside the float range on this grid");
  }
  return Status::success();
}

uint32_t orderKeyOfFloat(float v) {
  uint32_t bits;
  std::memcpy(&bits, &v, 4);
  // Negative floats sort reversed by their bits; flip them all.
  return (bits & 0x80000000u) ? ~bits : bits | 0x80000000u;
}

}  // namespace wfc

#include "attributes/octahedral.h"

#include <cmath>

namespace wfc {
namespace {

inline double signNotZero(double v) { return v < 0 ? -1.0 : 1.0; }

}  // namespace

void octahedralCell(const double n[3], int bits, int32_t cell[2]) {
  const double max_cell = double((int32_t(1) << bits) - 1);
  const double l1 = std::fabs(n[0]) + std::fabs(n[1]) + std::fabs(n[2]);
  double x = 0, y = 0;
  if (l1 > 0 && std::isfinite(l1)) {
    x = n[0] / l1;
    y = n[1] / l1;
    if (n[2] < 0) {  // fold the lower half over the upper
      const double fx = (1 - std::fabs(y)) * signNotZero(x);
      const double fy = (1 - std::fabs(x)) * signNotZero(y);
      x = fx;
      y = fy;
    }
  }
  const double u = std::floor((x + 1) * 0.5 * max_cell + 0.5);
  const double v = std::floor((y + 1) * 0.5 * max_cell + 0.5);
  cell[0] = int32_t(std::fmin(std::fmax(u, 0.0), max_cell));
  cell[1] = int32_t(std::fmin(std::fmax(v, 0.0), max_cell));
}

void octahedralNormal(const int32_t cell[2], int bits, float out[3]) {
  const double max_cell = double((int32_t(1) << bits) - 1);
  double x = (2.0 * cell[0] - max_cell) / max_cell;
  double y = (2.0 * cell[1] - max_cell) / max_cell;
  const double z = 1 - std::fabs(x) - std::fabs(y);
  if (z < 0) {
    const double fx = (1 - std::fabs(y)) * signNotZero(x);
    const double fy = (1 - std::fabs(x)) * signNotZero(y);
    x = fx;
    y = fy;
  }
  const double length = std::sqrt(x * x + y * y + z * z);  // >= 1/sqrt(3): never 0
  out[0] = float(x / length);
  out[1] = float(y / length);
  out[2] = float(z / length);
}

void faceNormalSums(uint32_t vertex_count, const float* positions, const uint32_t* triangles, uint64_t triangle_count,
                    std::vector<double>& sums) {
  sums.assign(size_t(vertex_count) * 3, 0.0);
  for (uint64_t f = 0; f < triangle_count; ++f) {
    const uint32_t* t = triangles + 3 * f;
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    const float* a = positions + 3 * size_t(t[0]);
    const float* b = positions + 3 * size_t(t[1]);
    const float* c = positions + 3 * size_t(t[2]);
    const double e1[3] = {double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
    const double e2[3] = {double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
    const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    for (int j = 0; j < 3; ++j)
      for (int d = 0; d < 3; ++d) sums[3 * size_t(t[j]) + d] += n[d];
  }
}

}  // namespace wfc

#include "canonical_order.h"

#include <algorithm>
#include <numeric>

namespace wfc {
namespace {

// True when the highest set bit of a is below that of b (Chan's trick).
inline bool msbBelow(uint32_t a, uint32_t b) { return a < b && a < (a ^ b); }

inline bool mortonLess(const uint32_t* a, const uint32_t* b) {
  int dim = 0;
  uint32_t highest = 0;
  for (int d = 0; d < 3; ++d) {
    uint32_t diff = a[d] ^ b[d];
    if (msbBelow(highest, diff)) {
      highest = diff;
      dim = d;
    }
  }
  return a[dim] < b[dim];
}

}  // namespace

std::vector<uint32_t> canonicalVertexOrder(const std::vector<uint32_t>& keys) {
  std::vector<uint32_t> order(keys.size() / 3);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](uint32_t a, uint32_t b) { return mortonLess(&keys[3 * size_t(a)], &keys[3 * size_t(b)]); });
  return order;
}

int smallestRotation(const uint32_t t[3]) {
  int best = 0;
  for (int r = 1; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) {
      uint32_t x = t[(r + k) % 3], y = t[(best + k) % 3];
      if (x != y) {
        if (x < y) best = r;
        break;
      }
    }
  }
  return best;
}

}  // namespace wfc

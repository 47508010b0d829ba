#include "reconstruction/corrections.h"

#include <algorithm>

#include "prepare/canonical_order.h"

namespace wfc {

Corrections computeCorrections(const std::vector<uint8_t>& accepted, const std::vector<uint32_t>& want,
                               std::vector<CornerTriple> explicit_faces) {
  Corrections c;
  for (uint32_t i = 0; i < uint32_t(accepted.size()); ++i) {
    if (accepted[i] && want[i] == 0) c.removed.push_back(i);
    for (uint32_t k = accepted[i]; k < want[i]; ++k) c.added.push_back(i);
  }
  std::sort(explicit_faces.begin(), explicit_faces.end());
  c.explicit_faces = std::move(explicit_faces);
  return c;
}

std::vector<uint32_t> faceInstances(const std::vector<uint8_t>& accepted, const Corrections& corrections) {
  std::vector<uint32_t> faces;
  // At most the accepted ones and the added ones: reserved so that the
  // array, alive through the decode, has no doubling slack.
  faces.reserve(size_t(std::count_if(accepted.begin(), accepted.end(), [](uint8_t x) { return x != 0; })) +
                corrections.added.size());
  size_t r = 0, a = 0;
  for (uint32_t i = 0; i < uint32_t(accepted.size()); ++i) {
    bool keep = accepted[i];
    if (r < corrections.removed.size() && corrections.removed[r] == i) {
      keep = false;
      ++r;
    }
    if (keep) faces.push_back(i);
    for (; a < corrections.added.size() && corrections.added[a] == i; ++a) faces.push_back(i);
  }
  return faces;
}

}  // namespace wfc

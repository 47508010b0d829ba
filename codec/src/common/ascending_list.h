// Ascending lists of indices (format-spec 2.5): a count, then the first
// value and the gaps between values, each an adaptive Elias-gamma code
// under the stream's rANS coder, the gap's model chosen by the previous
// gap's bit length (0, 1, 2, 3 or more): runs of neighbouring indices and
// short periodic patterns are common (the flipped components of a triangle
// soup, the twisted edges of a mesh whose faces alternate their winding).
// Used by the correction, winding and hint streams.
#pragma once

#include <cstdint>
#include <vector>

#include "common/rans_coder.h"

namespace wfc {

struct AscendingListModels {
  GammaModel count;
  GammaModel gap[4];  // [bit length of the previous gap, capped at 3]
};

inline int gapContext(uint32_t previous_gap) { return previous_gap == 0 ? 0 : previous_gap < 2 ? 1 : previous_gap < 4 ? 2 : 3; }

// strict: each value above the one before (gaps - 1 are coded), else at
// least the one before.
inline void encodeAscending(RansEncoder& e, AscendingListModels& m, const std::vector<uint32_t>& list, bool strict) {
  encodeGamma(e, m.count, uint32_t(list.size()));
  uint32_t previous_gap = 1;
  for (size_t k = 0; k < list.size(); ++k) {
    const uint32_t gap = k == 0 ? list[0] : list[k] - list[k - 1] - (strict ? 1 : 0);
    encodeGamma(e, m.gap[gapContext(previous_gap)], gap);
    previous_gap = gap;
  }
}

// Appends to out; false (out left partly filled) when the count exceeds
// max_count, a value reaches bound, or the coder runs past its bytes.
inline bool decodeAscending(RansDecoder& d, AscendingListModels& m, uint64_t max_count, uint64_t bound, bool strict,
                            std::vector<uint32_t>& out) {
  const uint64_t count = decodeGamma(d, m.count);
  if (count > max_count) return false;
  uint64_t value = 0;
  uint32_t previous_gap = 1;
  for (uint64_t k = 0; k < count; ++k) {
    const uint32_t gap = decodeGamma(d, m.gap[gapContext(previous_gap)]);
    value = k == 0 ? gap : value + gap + (strict ? 1 : 0);
    if (value >= bound || d.overrun()) return false;
    out.push_back(uint32_t(value));
    previous_gap = gap;
  }
  return true;
}

}  // namespace wfc

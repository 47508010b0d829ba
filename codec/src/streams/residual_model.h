// A signed residual under adaptive models (format-spec 9.1.6): whether it
// is zero, its size class (the bit length of its magnitude), its sign, the
// bit below the top one (modelled per class) and the rest raw. The vertex
// stream codes positions with it (one model per context, between the zero
// flag and the class it may name a snap value instead), and the attribute
// streams their cells (16.3, 16.4).
#pragma once

#include <algorithm>
#include <cstdint>

#include "common/rans_coder.h"

namespace wfc {

inline int bitLength(uint64_t v) { return v == 0 ? 0 : 64 - __builtin_clzll(v); }

// Size classes a residual can have when |residual| <= 2 (max_cell - min_cell).
inline int sizeClasses(int64_t min_cell, int64_t max_cell) {
  return std::min(33, bitLength(uint64_t(2 * (max_cell - min_cell))) + 1);
}

struct ResidualModel {
  explicit ResidualModel(int classes) : size_class(classes - 1) {}
  BitModel nonzero;
  SymbolModel size_class;  // class - 1
  BitModel sign;
  BitModel below_top[34];

  // The part after the zero flag: class, sign, the bits below the top one.
  void encodeMagnitude(RansEncoder& rc, uint64_t magnitude, bool negative) {
    const int size_class = bitLength(magnitude);
    this->size_class.encode(rc, uint32_t(size_class - 1));
    sign.encode(rc, negative);
    if (size_class > 1) {
      below_top[size_class].encode(rc, uint32_t(magnitude >> (size_class - 2)) & 1);
      rc.putWideBits(uint32_t(magnitude) & ((uint32_t(1) << (size_class - 2)) - 1), size_class - 2);
    }
  }
  // Returns the magnitude (>= 1, < 2^33) and sets negative.
  uint64_t decodeMagnitude(RansDecoder& rc, bool& negative) {
    const int size_class = int(this->size_class.decode(rc)) + 1;
    negative = sign.decode(rc) != 0;
    uint64_t magnitude = uint64_t(1) << (size_class - 1);  // the top bit is implied by the class
    if (size_class > 1) {
      magnitude |= uint64_t(below_top[size_class].decode(rc)) << (size_class - 2);
      magnitude |= rc.wideBits(size_class - 2);
    }
    return magnitude;
  }
  // The whole residual, zero flag first.
  void encode(RansEncoder& rc, int64_t r) {
    nonzero.encode(rc, r != 0);
    if (r != 0) encodeMagnitude(rc, uint64_t(r < 0 ? -r : r), r < 0);
  }
  int64_t decode(RansDecoder& rc) {
    if (!nonzero.decode(rc)) return 0;
    bool negative = false;
    const uint64_t magnitude = decodeMagnitude(rc, negative);
    return negative ? -int64_t(magnitude) : int64_t(magnitude);
  }
};

}  // namespace wfc

// A signed residual under adaptive models (format-spec 9.1.6): whether it
// is zero, its size class (the bit length of its magnitude), its sign, the
// bit below the top one (modelled per class) and the bits below those two,
// raw (2.6). The vertex stream codes positions with it (one model per
// context, between the zero flag and the class it may name a snap value
// instead), and the attribute streams their cells (16.3, 16.4).
//
// Why the bits below the top two are raw, outside the coder: a decode waits
// for the coder state the one before it left, so the coder steps per
// coordinate set the decoder's pace, and a raw bit read from its own part
// is not one. Measured (bench/DECODE_SPEED.md): against format 8's merged
// symbol for class and bit below the top, the generated families' size
// within 0.07% of format 7's (format 8: 0.4-0.5% larger) for about 1.3%
// of decode time.
#pragma once

#include <algorithm>
#include <cstdint>

#include "common/rans_coder.h"
#include "common/raw_bits.h"

namespace wfc {

inline int bitLength(uint64_t v) { return v == 0 ? 0 : 64 - __builtin_clzll(v); }

// Size classes a residual can have when |residual| <= 2 (max_cell - min_cell):
// at most kMaxSizeClasses, 0 (zero) to 32 bits.
constexpr int kMaxSizeClasses = 33;
inline int sizeClasses(int64_t min_cell, int64_t max_cell) {
  return std::min(kMaxSizeClasses, bitLength(uint64_t(2 * (max_cell - min_cell))) + 1);
}

struct ResidualModel {
  explicit ResidualModel(int classes) : size_class(classes - 1) {}
  BitModel nonzero;
  SymbolModel size_class;  // class - 1
  BitModel sign;
  BitModel below_top[kMaxSizeClasses + 1];  // by class; classes 2 and up have one

  // The part after the zero flag: class, sign, the bit below the top one,
  // the rest raw.
  void encodeMagnitude(RansEncoder& rc, RawBitWriter& raw, uint64_t magnitude, bool negative) {
    const int c = bitLength(magnitude);
    size_class.encode(rc, uint32_t(c - 1));
    sign.encode(rc, negative);
    if (c > 1) {
      below_top[c].encode(rc, uint32_t(magnitude >> (c - 2)) & 1);
      raw.put(magnitude & ((uint64_t(1) << (c - 2)) - 1), c - 2);
    }
  }
  // Returns the magnitude (>= 1, < 2^32) and sets negative.
  WFC_INLINE uint64_t decodeMagnitude(RansDecoder& rc, RawBitReader& raw, bool& negative) {
    const int c = int(size_class.decode(rc)) + 1;
    negative = sign.decode(rc) != 0;
    uint64_t magnitude = uint64_t(1) << (c - 1);  // the top bit is implied by the class
    if (c > 1) {
      magnitude |= uint64_t(below_top[c].decode(rc)) << (c - 2);
      magnitude |= raw.get(c - 2);
    }
    return magnitude;
  }
  // The whole residual, zero flag first.
  void encode(RansEncoder& rc, RawBitWriter& raw, int64_t r) {
    nonzero.encode(rc, r != 0);
    if (r != 0) encodeMagnitude(rc, raw, uint64_t(r < 0 ? -r : r), r < 0);
  }
  int64_t decode(RansDecoder& rc, RawBitReader& raw) {
    if (!nonzero.decode(rc)) return 0;
    bool negative = false;
    const uint64_t magnitude = decodeMagnitude(rc, raw, negative);
    return negative ? -int64_t(magnitude) : int64_t(magnitude);
  }
};

}  // namespace wfc

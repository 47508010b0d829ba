// A signed residual under adaptive models (format-spec 9.1.6): whether it
// is zero; its magnitude symbol, which names the magnitude's size class
// (its bit length) and, from class 2 on, the bit below the top one; its
// sign; and the bits below those two, raw (2.6). The vertex stream codes
// positions with it (one model per context, between the zero flag and the
// magnitude it may name a snap value instead), and the attribute streams
// their cells (16.3, 16.4).
//
// Why one symbol for class and bit below the top, and the rest raw: a
// decode waits for the coder state the one before it left, so the number
// of coder steps per coordinate sets the decoder's pace. Three steps (zero
// flag, magnitude, sign) replace five (the bit below the top had a model
// of its own, the raw bits went through the coder 12 at a time); measured:
// 3.5-5% faster decoding of 6 corpus streams, 0.16% more bytes summed over
// 22, but 0.5-0.6% more vertex-stream bytes per mesh (geometric mean of the
// full benchmark) and 2-3% on meshes under 900 vertices: the twice larger
// alphabet learns slower (bench/DECODE_SPEED.md). The
// sign keeps its model: on smooth meshes a parallelogram's residual leans
// to one side (1.5% of camelhead's stream at q 11).
#pragma once

#include <algorithm>
#include <cstdint>

#include "common/rans_coder.h"
#include "common/raw_bits.h"

namespace wfc {

inline int bitLength(uint64_t v) { return v == 0 ? 0 : 64 - __builtin_clzll(v); }

// Size classes a residual can have when |residual| <= 2 (max_cell - min_cell).
inline int sizeClasses(int64_t min_cell, int64_t max_cell) {
  return std::min(33, bitLength(uint64_t(2 * (max_cell - min_cell))) + 1);
}

// Magnitude symbols: 0 is the magnitude 1; class c >= 2 has the two
// symbols 2c - 3 + (the bit below the top one).
inline int magnitudeSymbols(int classes) { return std::max(1, 2 * classes - 3); }
inline uint32_t magnitudeSymbolOf(uint64_t magnitude) {
  const int c = bitLength(magnitude);
  return c == 1 ? 0 : uint32_t(2 * c - 3) + uint32_t((magnitude >> (c - 2)) & 1);
}
// The raw bits below a magnitude symbol's top two.
inline int lowBitsOf(uint32_t symbol) { return symbol == 0 ? 0 : int(symbol + 1) / 2 - 1; }
inline uint64_t magnitudeOf(uint32_t symbol, uint64_t low_bits) {
  if (symbol == 0) return 1;
  return ((uint64_t(2) | ((symbol + 1) & 1)) << lowBitsOf(symbol)) | low_bits;
}

struct ResidualModel {
  explicit ResidualModel(int classes) : magnitude(magnitudeSymbols(classes)) {}
  BitModel nonzero;
  SymbolModel magnitude;
  BitModel sign;

  // The part after the zero flag: magnitude symbol, sign, low bits.
  void encodeMagnitude(RansEncoder& rc, RawBitWriter& raw, uint64_t value, bool negative) {
    const uint32_t symbol = magnitudeSymbolOf(value);
    magnitude.encode(rc, symbol);
    sign.encode(rc, negative);
    const int low = lowBitsOf(symbol);
    raw.put(value & ((uint64_t(1) << low) - 1), low);
  }
  // Returns the magnitude (>= 1, < 2^32) and sets negative.
  WFC_INLINE uint64_t decodeMagnitude(RansDecoder& rc, RawBitReader& raw, bool& negative) {
    const uint32_t symbol = magnitude.decode(rc);
    negative = sign.decode(rc) != 0;
    return magnitudeOf(symbol, raw.get(lowBitsOf(symbol)));
  }
  // The whole residual, zero flag first.
  void encode(RansEncoder& rc, RawBitWriter& raw, int64_t r) {
    nonzero.encode(rc, r != 0);
    if (r != 0) encodeMagnitude(rc, raw, uint64_t(r < 0 ? -r : r), r < 0);
  }
  int64_t decode(RansDecoder& rc, RawBitReader& raw) {
    if (!nonzero.decode(rc)) return 0;
    bool negative = false;
    const uint64_t value = decodeMagnitude(rc, raw, negative);
    return negative ? -int64_t(value) : int64_t(value);
  }
};

}  // namespace wfc

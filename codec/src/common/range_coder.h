// The adaptive binary range coder (format-spec section 2.4). Every symbol is a sequence of binary decisions, each coded with a
// 12-bit probability that adapts after use (shift 5), or with probability
// 1/2 ("direct" bits). Encoder and decoder sit in this one file so that
// their state updates stay in lockstep.
//
// Why our own coder and not zstd: zstd sees bytes and repeats; the edge and
// vertex symbols are small integers whose distribution depends on context
// (a vertex's known degree, the size of its neighbours' residuals), which
// an adaptive binary model captures and a byte-oriented LZ cannot. The
// coder is the LZMA-style carry-propagating range coder, ~60 lines.
//
// Decoding untrusted bytes: reads past the end return 0 and latch
// overrun(); a decoder that reaches the end of its symbols must also have
// consumed exactly every byte (the encoder's output length is 5 plus the
// number of renormalisations, which the decoder repeats exactly), so
// finish() rejects truncated and padded streams alike.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wfc {

constexpr int kProbabilityBits = 12;
constexpr uint16_t kProbabilityOne = 1 << kProbabilityBits;
constexpr int kAdaptShift = 5;
constexpr uint32_t kRangeTop = 1u << 24;

// P(bit = 0) in units of 2^-12, starting at 1/2.
struct BitModel {
  uint16_t p = kProbabilityOne / 2;
};

class RangeEncoder {
 public:
  explicit RangeEncoder(std::vector<uint8_t>& out) : out_(out) {}

  void bit(BitModel& m, uint32_t b) {
    const uint32_t bound = (range_ >> kProbabilityBits) * m.p;
    if (b == 0) {
      range_ = bound;
      m.p = uint16_t(m.p + ((kProbabilityOne - m.p) >> kAdaptShift));
    } else {
      low_ += bound;
      range_ -= bound;
      m.p = uint16_t(m.p - (m.p >> kAdaptShift));
    }
    while (range_ < kRangeTop) {
      range_ <<= 8;
      shiftLow();
    }
  }

  // count (<= 32) bits of value, most significant first, probability 1/2.
  void directBits(uint32_t value, int count) {
    for (int i = count - 1; i >= 0; --i) {
      range_ >>= 1;
      if ((value >> i) & 1) low_ += range_;
      while (range_ < kRangeTop) {
        range_ <<= 8;
        shiftLow();
      }
    }
  }

  // Writes the last bytes; the coder must not be used afterwards.
  void finish() {
    for (int i = 0; i < 5; ++i) shiftLow();
  }

 private:
  void shiftLow() {
    if (uint32_t(low_) < 0xFF000000u || (low_ >> 32) != 0) {
      const uint8_t carry = uint8_t(low_ >> 32);
      uint8_t pending = cache_;
      do {
        out_.push_back(uint8_t(pending + carry));
        pending = 0xFF;
      } while (--cache_size_ != 0);
      cache_ = uint8_t(low_ >> 24);
    }
    ++cache_size_;
    low_ = (low_ & 0x00FFFFFFu) << 8;
  }

  std::vector<uint8_t>& out_;
  uint64_t low_ = 0;
  uint32_t range_ = 0xFFFFFFFFu;
  uint8_t cache_ = 0;
  uint64_t cache_size_ = 1;
};

class RangeDecoder {
 public:
  RangeDecoder(const uint8_t* data, size_t size) : p_(data), end_(data + size) {
    // The encoder's first byte is always 0 (its initial cache).
    first_byte_ok_ = nextByte() == 0;
    for (int i = 0; i < 4; ++i) code_ = (code_ << 8) | nextByte();
  }

  uint32_t bit(BitModel& m) {
    const uint32_t bound = (range_ >> kProbabilityBits) * m.p;
    uint32_t b;
    if (code_ < bound) {
      range_ = bound;
      m.p = uint16_t(m.p + ((kProbabilityOne - m.p) >> kAdaptShift));
      b = 0;
    } else {
      code_ -= bound;
      range_ -= bound;
      m.p = uint16_t(m.p - (m.p >> kAdaptShift));
      b = 1;
    }
    while (range_ < kRangeTop) {
      range_ <<= 8;
      code_ = (code_ << 8) | nextByte();
    }
    return b;
  }

  uint32_t directBits(int count) {
    uint32_t value = 0;
    for (int i = 0; i < count; ++i) {
      range_ >>= 1;
      uint32_t b = code_ >= range_;
      if (b) code_ -= range_;
      value = (value << 1) | b;
      while (range_ < kRangeTop) {
        range_ <<= 8;
        code_ = (code_ << 8) | nextByte();
      }
    }
    return value;
  }

  // True when the stream was read past its end.
  bool overrun() const { return overrun_; }
  // After the last symbol: the first byte was 0, no read ran past the end,
  // and no byte is left over.
  bool finishedExactly() const { return first_byte_ok_ && !overrun_ && p_ == end_; }
  size_t unread() const { return size_t(end_ - p_); }

 private:
  uint8_t nextByte() {
    if (p_ == end_) {
      overrun_ = true;
      return 0;
    }
    return *p_++;
  }

  const uint8_t* p_;
  const uint8_t* end_;
  uint32_t code_ = 0;
  uint32_t range_ = 0xFFFFFFFFu;
  bool overrun_ = false;
  bool first_byte_ok_ = true;
};

// Integer binarisations shared by the range-coded streams (format-spec 2.4).
//
// Adaptive Elias-gamma: n + 1 = 2^k + m (0 <= m < 2^k, k <= 31). k is sent
// in unary with one model per position (no terminating 0 after 31 ones),
// then the k bits of m: the top one with a model per k, the second with a
// model per k and top bit (0.2% smaller vertex streams than a direct
// second bit on the corpus), the rest direct.
// Values 0 .. 2^32 - 2.
constexpr int kGammaMaxExponent = 31;
struct GammaModel {
  BitModel unary[kGammaMaxExponent];
  BitModel top[kGammaMaxExponent + 1];
  BitModel second[kGammaMaxExponent + 1][2];
};

inline void encodeGamma(RangeEncoder& rc, GammaModel& m, uint32_t n) {
  const uint64_t v = uint64_t(n) + 1;
  int k = 0;
  while ((v >> (k + 1)) != 0) ++k;
  for (int i = 0; i < k; ++i) rc.bit(m.unary[i], 1);
  if (k < kGammaMaxExponent) rc.bit(m.unary[k], 0);
  if (k == 0) return;
  const uint32_t mantissa = uint32_t(v - (uint64_t(1) << k));
  const uint32_t top = (mantissa >> (k - 1)) & 1;
  rc.bit(m.top[k], top);
  if (k > 1) rc.bit(m.second[k][top], (mantissa >> (k - 2)) & 1);
  if (k > 2) rc.directBits(mantissa & ((1u << (k - 2)) - 1), k - 2);
}

// At most 31 unary steps and 31 mantissa bits, whatever the bytes say.
inline uint32_t decodeGamma(RangeDecoder& rc, GammaModel& m) {
  int k = 0;
  while (k < kGammaMaxExponent && rc.bit(m.unary[k]) == 1) ++k;
  if (k == 0) return 0;
  uint64_t mantissa = rc.bit(m.top[k]);
  if (k > 1) mantissa = (mantissa << 1) | rc.bit(m.second[k][mantissa]);
  if (k > 2) mantissa = (mantissa << (k - 2)) | rc.directBits(k - 2);
  return uint32_t((uint64_t(1) << k) + mantissa - 1);
}

}  // namespace wfc

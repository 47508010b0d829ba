// The entropy coder of the coded streams (format-spec 2.4): rANS with a
// 32-bit state, renormalised 16 bits at a time, 12-bit probabilities, and
// adaptive models whose state both sides update after every symbol.
//
// Why rANS: decoding a symbol is a mask, a table search and one multiply,
// with no division, whatever the alphabet. So a residual's size class (one
// of up to 34) costs one decode instead of the dozen binary decisions of a
// unary code, which is most of what the decoder spends on positions. Binary
// decisions cost about what they cost under a binary range coder.
//
// rANS decodes in the reverse order of encoding. The encoder therefore runs
// its models forward exactly as the decoder will, records each symbol's
// (start, frequency) in decode order, and encodes the records backwards in
// finish(): the models adapt as freely as a range coder's.
//
// With 12-bit probabilities a decode takes the state from [2^16, 2^32) down
// to at least 2^4, so one 16-bit read always restores it: renormalisation is
// a single conditional step, without a loop.
//
// Decoding untrusted bytes: reads past the end return 0 and latch
// overrun(); the stream must start with a valid state, and after the last
// symbol the state must be back at kRansLow (where the encoder started) with
// every byte consumed, so finishedExactly() rejects truncated, padded and
// most damaged streams. A stream is an even number of bytes.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace wfc {

// The decoders' per-symbol steps are inlined into their loops: measured,
// GCC otherwise keeps BitModel::decode a call (7% of a decode's time).
#if defined(__GNUC__)
#define WFC_INLINE inline __attribute__((always_inline))
#else
#define WFC_INLINE inline
#endif

constexpr int kRansPrecisionBits = 12;
constexpr uint32_t kRansTotal = 1u << kRansPrecisionBits;  // frequencies sum to this
constexpr uint32_t kRansLow = 1u << 16;                     // state in [kRansLow, 2^32)

class RansEncoder {
 public:
  // A symbol of probability freq / 4096 at [start, start + freq).
  void put(uint32_t start, uint32_t freq) { records_.push_back(start | (freq << 13)); }
  // count (0..12) raw bits: a uniform symbol.
  void putBits(uint32_t value, int count) {
    const int shift = kRansPrecisionBits - count;
    put(value << shift, 1u << shift);
  }
  // count (0..32) raw bits, most significant first, in chunks of at most 12.
  void putWideBits(uint32_t value, int count) {
    while (count > kRansPrecisionBits) {
      count -= kRansPrecisionBits;
      putBits((value >> count) & (kRansTotal - 1), kRansPrecisionBits);
    }
    putBits(value & ((1u << count) - 1), count);
  }

  // Appends the stream to out: the final state (4 bytes, little-endian),
  // then the renormalisation words (2 bytes each, little-endian) in the
  // order the decoder reads them.
  void finish(std::vector<uint8_t>& out) const {
    // At most one word per symbol, written from the top down so that the
    // words end up in reading order without a reversal.
    std::vector<uint16_t> words(records_.size());
    size_t first = words.size();
    const uint64_t* reciprocal = reciprocals();
    uint32_t x = kRansLow;
    for (size_t i = records_.size(); i-- > 0;) {
      const uint32_t start = records_[i] & 0x1FFF, freq = records_[i] >> 13;
      const uint64_t x_max = uint64_t((kRansLow >> kRansPrecisionBits) << 16) * freq;
      if (x >= x_max) {
        words[--first] = uint16_t(x);
        x >>= 16;
      }
      const uint32_t q = quotient(x, freq, reciprocal);
      x = (q << kRansPrecisionBits) + (x - q * freq) + start;
    }
    const size_t at = out.size();
    out.resize(at + 4 + 2 * (words.size() - first));
    uint8_t* p = out.data() + at;
    for (int i = 0; i < 4; ++i) *p++ = uint8_t(x >> (8 * i));
    for (size_t k = first; k < words.size(); ++k) {
      *p++ = uint8_t(words[k]);
      *p++ = uint8_t(words[k] >> 8);
    }
  }

  size_t symbols() const { return records_.size(); }

 private:
  // floor(x / freq) for freq in [1, 4096]: a multiplication by 2^64 / freq
  // rounded up, exact for every 32-bit x (the rounding adds less than
  // 2^-32 to x / freq, whose fraction is at most 1 - 1/4096). With a
  // division per symbol finish() was 18% of an encode (perf on bun_zipper,
  // horse and counter_unitsmm). reciprocal: reciprocals(), fetched once per
  // stream, not behind a static's guard per symbol.
  static uint32_t quotient(uint32_t x, uint32_t freq, const uint64_t* reciprocal) {
#if defined(__SIZEOF_INT128__)
    if (freq == 1) return x;
    return uint32_t((static_cast<unsigned __int128>(x) * reciprocal[freq]) >> 64);
#else
    (void)reciprocal;
    return x / freq;
#endif
  }
  // ceil(2^64 / f) for f in [2, 4096] (2^64 / f for a power of two; f = 1 is
  // quotient()'s own case).
  static const uint64_t* reciprocals() {
    static const std::vector<uint64_t> table = [] {
      std::vector<uint64_t> r(kRansTotal + 1, 0);
      for (uint32_t f = 2; f <= kRansTotal; ++f) r[f] = ~uint64_t(0) / f + 1;
      return r;
    }();
    return table.data();
  }

  std::vector<uint32_t> records_;  // start (13 bits) | freq << 13, in decode order
};

class RansDecoder {
 public:
  RansDecoder(const uint8_t* data, size_t size) : p_(data), end_(data + size) {
    valid_start_ = size >= 4 && size % 2 == 0;
    if (valid_start_) {
      for (int i = 0; i < 4; ++i) x_ |= uint32_t(p_[i]) << (8 * i);
      p_ += 4;
      valid_start_ = x_ >= kRansLow;
    } else {
      overrun_ = size < 4;
      p_ = end_;
    }
    if (!valid_start_) x_ = kRansLow;  // keeps the arithmetic in range; finishedExactly() fails
  }

  // The slot of the next symbol: which [start, start + freq) it lies in.
  uint32_t slot() const { return x_ & (kRansTotal - 1); }
  // Consumes the symbol at [start, start + freq) that slot() lies in.
  WFC_INLINE void advance(uint32_t start, uint32_t freq) {
    x_ = freq * (x_ >> kRansPrecisionBits) + slot() - start;
    if (x_ < kRansLow) x_ = (x_ << 16) | nextWord();
  }
  WFC_INLINE uint32_t bits(int count) {
    const int shift = kRansPrecisionBits - count;
    const uint32_t value = slot() >> shift;
    advance(value << shift, 1u << shift);
    return value;
  }
  uint32_t wideBits(int count) {
    uint32_t value = 0;
    while (count > kRansPrecisionBits) {
      count -= kRansPrecisionBits;
      value = (value << kRansPrecisionBits) | bits(kRansPrecisionBits);
    }
    return (value << count) | bits(count);
  }

  bool overrun() const { return overrun_; }
  // After the last symbol: a valid first state, no read past the end, no
  // byte left over, and the state the encoder started from.
  bool finishedExactly() const { return valid_start_ && !overrun_ && p_ == end_ && x_ == kRansLow; }

 private:
  uint32_t nextWord() {
    if (p_ == end_) {  // the size is even: a word is whole or absent
      overrun_ = true;
      return 0;
    }
    const uint32_t word = uint32_t(p_[0]) | uint32_t(p_[1]) << 8;
    p_ += 2;
    return word;
  }

  const uint8_t* p_;
  const uint8_t* end_;
  uint32_t x_ = 0;
  bool overrun_ = false;
  bool valid_start_ = true;
};

// An adaptive binary decision: P(0) in units of 2^-12, starting at 1/2,
// moving 1/32 of the way to the coded value after each use; it stays within
// [31, 4065], so neither value ever has probability 0.
struct BitModel {
  uint16_t p = kRansTotal / 2;

  void encode(RansEncoder& e, uint32_t bit) {
    e.put(bit ? p : 0, bit ? kRansTotal - p : p);
    update(bit);
  }
  // Written so that the compiler selects rather than branches: a sign bit
  // is a coin toss, and a mispredicted branch costs more than the decode.
  WFC_INLINE uint32_t decode(RansDecoder& d) {
    const uint32_t bit = d.slot() >= p;
    d.advance(bit ? p : 0, bit ? kRansTotal - p : p);
    update(bit);
    return bit;
  }

 private:
  void update(uint32_t bit) {
    const uint32_t toward_zero = p + ((kRansTotal - p) >> 5), toward_one = p - (p >> 5);
    p = uint16_t(bit ? toward_one : toward_zero);
  }
};

// An adaptive model of symbols 0 .. size - 1 (size <= kMaxSymbols): counts
// that start at 1 and grow by 16 per use, turned into 12-bit frequencies
// (each at least 1) after 2, 6, 14, 30 uses and then every 32 uses
// (format-spec 2.4). Counts are halved when they sum past 2^12, so the model
// follows a drifting distribution: measured on the corpus, a longer memory
// (halving past 2^13 or 2^17, rebuilding every 64 to 256 uses) is 0.1-3%
// larger, most on CAD meshes whose statistics change from part to part.
class SymbolModel {
 public:
  static constexpr int kMaxSymbols = 40;

  explicit SymbolModel(int size = 1) { reset(size); }

  void reset(int size) {
    size_ = std::clamp(size, 1, kMaxSymbols);
    for (int s = 0; s < kMaxSymbols; ++s) count_[s] = s < size_ ? 1 : 0;
    total_ = uint32_t(size_);
    uses_ = 0;
    period_ = kFirstPeriod;
    next_rebuild_ = period_;
    // Past the last symbol the cumulative frequencies stay at the total, so
    // the search never lands there.
    for (int k = size_ + 1; k < int(kCumSlots); ++k) cum_[k] = uint16_t(kRansTotal);
    rebuild();
  }
  int size() const { return size_; }

  void encode(RansEncoder& e, uint32_t s) {
    e.put(cum_[s], cum_[s + 1] - cum_[s]);
    update(s);
  }
  WFC_INLINE uint32_t decode(RansDecoder& d) {
    const uint32_t slot = d.slot();
    // The last s with cum_[s] <= slot: the symbol at the start of slot's
    // bucket, then forward. A frequent symbol spans whole buckets, so the
    // scan rarely takes a step; cum_ is padded with kRansTotal.
    uint32_t s = bucket_first_[slot >> kBucketShift];
    s += cum_[s + 1] <= slot;  // one step without a branch, the rare rest in a loop
    while (cum_[s + 1] <= slot) ++s;
    d.advance(cum_[s], cum_[s + 1] - cum_[s]);
    update(s);
    return s;
  }

 private:
  static constexpr uint32_t kIncrement = 16, kFirstPeriod = 2, kMaxPeriod = 32, kHalveAbove = 1u << 12;

  void update(uint32_t s) {
    count_[s] += kIncrement;
    total_ += kIncrement;
    if (++uses_ == next_rebuild_) {
      if (period_ < kMaxPeriod) period_ *= 2;
      next_rebuild_ = uses_ + period_;
      if (total_ > kHalveAbove) {
        total_ = 0;
        for (int k = 0; k < size_; ++k) total_ += count_[k] = (count_[k] + 1) / 2;
      }
      rebuild();
    }
  }

  // freq[s] = 1 + (count[s] * scale) >> 16 with scale = (4096 - size) *
  // 2^16 / total (one division per rebuild, not one per symbol), the
  // remainder to the most used symbol (the first one on a tie).
  void rebuild() {
    const uint32_t spare = kRansTotal - uint32_t(size_);
    const uint64_t scale = (uint64_t(spare) << 16) / total_;
    uint32_t sum = 0;
    int most = 0;
    uint16_t freq[kMaxSymbols];
    for (int s = 0; s < size_; ++s) {
      freq[s] = uint16_t(1 + ((count_[s] * scale) >> 16));
      sum += freq[s];
      if (count_[s] > count_[most]) most = s;
    }
    freq[most] = uint16_t(freq[most] + (kRansTotal - sum));
    cum_[0] = 0;
    for (int s = 0; s < size_; ++s) cum_[s + 1] = uint16_t(cum_[s] + freq[s]);
    // Symbol s owns the buckets whose first slot lies in [cum_[s], cum_[s+1]).
    for (int s = 0; s < size_; ++s) {
      const uint32_t first = (cum_[s] + kBucketSlots - 1) >> kBucketShift;
      const uint32_t end = (cum_[s + 1] + kBucketSlots - 1) >> kBucketShift;
      for (uint32_t b = first; b < end; ++b) bucket_first_[b] = uint8_t(s);
    }
  }

  static constexpr uint32_t kCumSlots = kMaxSymbols + 1;
  // The decoder's symbol search starts at the symbol of the slot's bucket.
  static constexpr uint32_t kBucketShift = 6, kBucketSlots = 1u << kBucketShift, kBuckets = kRansTotal >> kBucketShift;
  uint8_t bucket_first_[kBuckets];
  int size_ = 1;
  uint32_t count_[kMaxSymbols];
  uint32_t total_ = 1;
  uint32_t uses_ = 0, period_ = kFirstPeriod, next_rebuild_ = kFirstPeriod;
  uint16_t cum_[kCumSlots];
};

// Integer binarisations shared by the coded streams (format-spec 2.4).

// Truncated unary over [0, max]: value ones, then a zero unless value == max;
// one model per position, the last model for every later position.
inline void encodeUnary(RansEncoder& e, BitModel* models, uint32_t model_count, uint32_t value, uint32_t max) {
  for (uint32_t i = 0; i < value; ++i) models[std::min(i, model_count - 1)].encode(e, 1);
  if (value < max) models[std::min(value, model_count - 1)].encode(e, 0);
}
inline uint32_t decodeUnary(RansDecoder& d, BitModel* models, uint32_t model_count, uint32_t max) {
  uint32_t value = 0;
  while (value < max && models[std::min(value, model_count - 1)].decode(d) == 1) ++value;
  return value;
}

// Adaptive Elias-gamma: n + 1 = 2^k + m (0 <= m < 2^k, k <= 31). k in unary
// with one model per position (no terminating 0 after 31 ones), then the top
// bit of m with a model per k, the second with a model per k and top bit, the
// rest raw. Values 0 .. 2^32 - 2.
constexpr int kGammaMaxExponent = 31;
struct GammaModel {
  BitModel unary[kGammaMaxExponent];
  BitModel top[kGammaMaxExponent + 1];
  BitModel second[kGammaMaxExponent + 1][2];
};

inline void encodeGamma(RansEncoder& e, GammaModel& m, uint32_t n) {
  const uint64_t v = uint64_t(n) + 1;
  int k = 0;
  while ((v >> (k + 1)) != 0) ++k;
  for (int i = 0; i < k; ++i) m.unary[i].encode(e, 1);
  if (k < kGammaMaxExponent) m.unary[k].encode(e, 0);
  if (k == 0) return;
  const uint32_t mantissa = uint32_t(v - (uint64_t(1) << k));
  const uint32_t top = (mantissa >> (k - 1)) & 1;
  m.top[k].encode(e, top);
  if (k > 1) m.second[k][top].encode(e, (mantissa >> (k - 2)) & 1);
  if (k > 2) e.putWideBits(mantissa & ((1u << (k - 2)) - 1), k - 2);
}

// At most 31 unary steps and 31 mantissa bits, whatever the bytes say.
inline uint32_t decodeGamma(RansDecoder& d, GammaModel& m) {
  int k = 0;
  while (k < kGammaMaxExponent && m.unary[k].decode(d) == 1) ++k;
  if (k == 0) return 0;
  uint64_t mantissa = m.top[k].decode(d);
  if (k > 1) mantissa = (mantissa << 1) | m.second[k][mantissa].decode(d);
  if (k > 2) mantissa = (mantissa << (k - 2)) | d.wideBits(k - 2);
  return uint32_t((uint64_t(1) << k) + mantissa - 1);
}

}  // namespace wfc

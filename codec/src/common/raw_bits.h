// Raw bits beside a rANS stream (format-spec 2.6): bits no model can
// predict (the bits below a residual's top two) packed least significant
// first into bytes, so that reading them is a shift of a 64-bit word and not
// a step of the coder's state: the decoder's next symbol does not wait for
// them (measured: 1.5-2% of a decode against the same bits through the coder).
// A stream with both parts is a varint, the byte size of its rANS part,
// that part, then the raw bytes to the stream's end.
//
// Decoding untrusted bytes: reads past the end return 0 and latch
// overrun(); finishedExactly() asks that every byte was read and that the
// bits after the last one read are 0, so padding and truncation are both
// rejected.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "common/rans_coder.h"
#include "wfc/wfc.h"

namespace wfc {

class RawBitWriter {
 public:
  // count (0..32) bits of value, least significant first.
  void put(uint64_t value, int count) {
    pending_ |= (value & ((uint64_t(1) << count) - 1)) << filled_;
    filled_ += count;
    while (filled_ >= 8) {
      bytes_.push_back(uint8_t(pending_));
      pending_ >>= 8;
      filled_ -= 8;
    }
  }
  // Appends the bytes, the last one padded with zero bits.
  void finish(std::vector<uint8_t>& out) const {
    out.insert(out.end(), bytes_.begin(), bytes_.end());
    if (filled_ > 0) out.push_back(uint8_t(pending_));
  }

 private:
  std::vector<uint8_t> bytes_;
  uint64_t pending_ = 0;
  int filled_ = 0;
};

class RawBitReader {
 public:
  RawBitReader(const uint8_t* data, size_t size) : data_(data), size_(size) {}

  // count (0..32) bits, least significant first.
  inline uint64_t get(int count) {
    const size_t byte = size_t(position_ >> 3);
    uint64_t word;
    if (byte + 8 <= size_) {
      std::memcpy(&word, data_ + byte, 8);  // the fast path: one unaligned load
    } else {
      word = 0;
      for (size_t k = byte; k < size_ && k < byte + 8; ++k) word |= uint64_t(data_[k]) << (8 * (k - byte));
    }
    // count + the bit offset (< 8) never exceeds 40: the word holds them.
    const uint64_t value = (word >> (position_ & 7)) & ((uint64_t(1) << count) - 1);
    position_ += uint64_t(count);
    return value;
  }

  bool overrun() const { return position_ > 8 * uint64_t(size_); }
  // Every byte read, the unread rest of the last one zero.
  bool finishedExactly() const {
    if (overrun() || (position_ + 7) / 8 != size_) return false;
    const int used = int(position_ & 7);
    return used == 0 || (data_[size_ - 1] >> used) == 0;
  }

 private:
  const uint8_t* data_;
  size_t size_;
  uint64_t position_ = 0;  // in bits
};

// The whole stream: the varint, rc's bytes, raw's. out is replaced.
void writeRansWithRawBits(const RansEncoder& rc, const RawBitWriter& raw, std::vector<uint8_t>& out);

// Splits a stream of both parts; kCorruptStream when the varint is bad or
// names more bytes than follow it. what names the stream in messages.
struct RansAndRawParts {
  const uint8_t* rans = nullptr;
  size_t rans_size = 0;
  const uint8_t* raw = nullptr;
  size_t raw_size = 0;
};
Status splitRansAndRawBits(const uint8_t* data, size_t size, const char* what, RansAndRawParts& parts);

}  // namespace wfc

#include "common/byte_io.h"

#include <cstring>

namespace wfc {

void ByteWriter::u32(uint32_t v) {
  for (int i = 0; i < 4; ++i) out_.push_back(uint8_t(v >> (8 * i)));
}

void ByteWriter::f32(float v) {
  uint32_t bits;
  std::memcpy(&bits, &v, 4);
  u32(bits);
}

void ByteWriter::f64(double v) {
  uint64_t bits;
  std::memcpy(&bits, &v, 8);
  for (int i = 0; i < 8; ++i) out_.push_back(uint8_t(bits >> (8 * i)));
}

void ByteWriter::varint(uint64_t v) {
  while (v >= 0x80) {
    out_.push_back(uint8_t(v) | 0x80);
    v >>= 7;
  }
  out_.push_back(uint8_t(v));
}

void ByteReader::fail(Error code, const std::string& why) {
  if (!status_.ok()) return;
  status_ = Status::failure(code, std::string(what_) + ": " + why + " at byte " + std::to_string(offset()));
  p_ = end_;  // later reads fail fast and return 0
}

bool ByteReader::need(size_t n) {
  if (!status_.ok()) return false;
  if (size_t(end_ - p_) < n) {
    fail(Error::kTruncated, "field runs past end");
    return false;
  }
  return true;
}

uint8_t ByteReader::u8() {
  if (!need(1)) return 0;
  return *p_++;
}

uint32_t ByteReader::u32() {
  if (!need(4)) return 0;
  uint32_t v = uint32_t(p_[0]) | uint32_t(p_[1]) << 8 | uint32_t(p_[2]) << 16 | uint32_t(p_[3]) << 24;
  p_ += 4;
  return v;
}

float ByteReader::f32() {
  uint32_t bits = u32();
  float v;
  std::memcpy(&v, &bits, 4);
  return v;
}

double ByteReader::f64() {
  if (!need(8)) return 0;
  uint64_t bits = 0;
  for (int i = 0; i < 8; ++i) bits |= uint64_t(p_[i]) << (8 * i);
  p_ += 8;
  double v;
  std::memcpy(&v, &bits, 8);
  return v;
}

uint64_t ByteReader::varint() {
  uint64_t v = 0;
  for (int shift = 0; shift < 64; shift += 7) {
    if (!status_.ok()) return 0;
    if (p_ == end_) {
      fail(Error::kTruncated, "varint runs past end");
      return 0;
    }
    uint8_t b = *p_++;
    // The 10th byte may only carry the single remaining bit.
    if (shift == 63 && b > 1) {
      fail(Error::kCorruptStream, "varint overflows 64 bits");
      return 0;
    }
    v |= uint64_t(b & 0x7f) << shift;
    if (!(b & 0x80)) {
      // Canonical encoding: no trailing zero groups (format-spec 2.2).
      if (b == 0 && shift != 0) {
        fail(Error::kCorruptStream, "varint has a redundant zero byte");
        return 0;
      }
      return v;
    }
  }
  fail(Error::kCorruptStream, "varint longer than 10 bytes");
  return 0;
}

uint64_t ByteReader::varintAtMost(uint64_t max, const char* field) {
  uint64_t v = varint();
  if (ok() && v > max) {
    fail(Error::kCorruptStream, std::string(field) + " " + std::to_string(v) + " exceeds " + std::to_string(max));
    return 0;
  }
  return v;
}

void ByteReader::expectEnd() {
  if (ok() && p_ != end_) fail(Error::kCorruptStream, std::to_string(end_ - p_) + " unread bytes at end");
}

}  // namespace wfc

// Little-endian fixed-width fields and LEB128 varints (format-spec section 2).
// ByteReader checks every read against the bytes that remain; a failed read
// latches an error so callers can test once after a group of reads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "wfc/wfc.h"

namespace wfc {

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<uint8_t>& out) : out_(out) {}
  void u8(uint8_t v) { out_.push_back(v); }
  void u32(uint32_t v);
  void f32(float v);
  void f64(double v);
  void varint(uint64_t v);
  void bytes(const uint8_t* p, size_t n) { out_.insert(out_.end(), p, p + n); }
  size_t size() const { return out_.size(); }

 private:
  std::vector<uint8_t>& out_;
};

class ByteReader {
 public:
  // what names the stream in error messages ("edge stream").
  ByteReader(const uint8_t* data, size_t size, const char* what)
      : begin_(data), p_(data), end_(data + size), what_(what) {}

  uint8_t u8();
  uint32_t u32();
  float f32();
  double f64();
  // A varint of at most 10 bytes whose value fits in 64 bits.
  uint64_t varint();
  // A varint that must be <= max (values above are kCorruptStream).
  uint64_t varintAtMost(uint64_t max, const char* field);

  size_t remaining() const { return size_t(end_ - p_); }
  size_t offset() const { return size_t(p_ - begin_); }
  bool ok() const { return status_.ok(); }
  const Status& status() const { return status_; }
  // Records the first error only; later reads return 0.
  void fail(Error code, const std::string& why);
  // Fails with kCorruptStream unless every byte was consumed.
  void expectEnd();

 private:
  bool need(size_t n);

  const uint8_t* begin_;
  const uint8_t* p_;
  const uint8_t* end_;
  const char* what_;
  Status status_;
};

}  // namespace wfc

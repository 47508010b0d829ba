#include "raw_container.h"

#include <cstring>

#include "common/crc32.h"

namespace wfc_test {
namespace {

constexpr uint8_t kFlagFloatPositions = 1 << 1;  // format-spec 3.2

uint32_t readU32(const uint8_t* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

void putU32(std::vector<uint8_t>& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
}

void putVarint(std::vector<uint8_t>& out, uint64_t v) {
  while (v >= 0x80) {
    out.push_back(uint8_t(v) | 0x80);
    v >>= 7;
  }
  out.push_back(uint8_t(v));
}

// A varint at p (at most 5 bytes, as the container's counts are); false at the end.
bool getVarint(const uint8_t*& p, const uint8_t* end, uint32_t& v) {
  uint64_t value = 0;
  for (int shift = 0; shift < 35; shift += 7) {
    if (p == end) return false;
    const uint8_t b = *p++;
    value |= uint64_t(b & 0x7f) << shift;
    if (!(b & 0x80)) {
      if (value > UINT32_MAX) return false;
      v = uint32_t(value);
      return true;
    }
  }
  return false;
}

constexpr uint8_t kMagic[4] = {'W', 'F', 'C', 0x1A};

}  // namespace

bool unpackStream(const uint8_t* data, size_t size, RawContainer& out) {
  out = RawContainer{};
  if (size < 8 + 4) return false;
  std::memcpy(out.fixed, data, 8);
  const uint8_t* p = data + 8;
  const uint8_t* end = data + size - 4;
  for (int k = 0; k < 4; ++k) {
    uint32_t count = 0;
    if (!getVarint(p, end, count)) return false;
    for (int i = 0; i < 4; ++i) out.fixed[8 + 4 * k + i] = uint8_t(count >> (8 * i));
  }
  if (!(out.fixed[5] & kFlagFloatPositions)) {
    if (size_t(end - p) < 20) return false;
    std::memcpy(out.fixed + 24, p, 20);
    p += 20;
  }
  uint32_t sizes[kStreams];
  for (uint32_t& s : sizes)
    if (!getVarint(p, end, s)) return false;
  for (int s = 0; s < kStreams; ++s) {
    if (size_t(end - p) < sizes[s]) return false;
    out.raw[s].assign(p, p + sizes[s]);
    p += sizes[s];
  }
  return p == end;
}

bool packStream(const RawContainer& c, std::vector<uint8_t>& out) {
  out.assign(c.fixed, c.fixed + 8);
  std::memcpy(out.data(), kMagic, 4);
  for (int k = 0; k < 4; ++k) putVarint(out, readU32(c.fixed + 8 + 4 * k));
  if (!(c.fixed[5] & kFlagFloatPositions)) out.insert(out.end(), c.fixed + 24, c.fixed + 44);
  for (const std::vector<uint8_t>& s : c.raw) putVarint(out, s.size());
  for (const std::vector<uint8_t>& s : c.raw) out.insert(out.end(), s.begin(), s.end());
  putU32(out, wfc::crc32(out.data(), out.size()));
  return true;
}

void serializeRaw(const RawContainer& c, std::vector<uint8_t>& out) {
  out.assign(c.fixed, c.fixed + kFixedHeaderBytes);
  for (int s = 0; s < kStreams; ++s) {
    putU32(out, uint32_t(c.raw[s].size()));
    out.insert(out.end(), c.raw[s].begin(), c.raw[s].end());
  }
}

bool parseRaw(const uint8_t* data, size_t size, RawContainer& out) {
  out = RawContainer{};
  if (size < kFixedHeaderBytes) return false;
  std::memcpy(out.fixed, data, kFixedHeaderBytes);
  size_t offset = kFixedHeaderBytes;
  for (int s = 0; s < kStreams; ++s) {
    if (size - offset < 4) break;  // the remaining streams are empty
    size_t n = readU32(data + offset);
    offset += 4;
    if (n > size - offset) n = size - offset;
    out.raw[s].assign(data + offset, data + offset + n);
    offset += n;
  }
  return true;
}

}  // namespace wfc_test

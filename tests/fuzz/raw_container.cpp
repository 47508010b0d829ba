#include "raw_container.h"

#include <algorithm>
#include <cstring>

#include "common/crc32.h"

namespace wfc_test {
namespace {

constexpr uint8_t kFlagFloatPositions = 1 << 1;  // format-spec 3.2
constexpr uint8_t kFlagAttributes = 1 << 3;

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
  std::vector<uint32_t> attribute_sizes;
  if (out.fixed[5] & kFlagAttributes) {
    // The descriptors (format-spec 16.2), taken apart by their layout:
    // kind, type, components, coding, name, the coding's fields, size.
    uint32_t count = 0;
    if (!getVarint(p, end, count) || count > 255) return false;
    for (uint32_t a = 0; a < count; ++a) {
      const uint8_t* begin = p;
      if (end - p < 4) return false;
      const uint8_t components = p[2], coding = p[3];
      p += 4;
      uint32_t name = 0;
      if (!getVarint(p, end, name) || uint32_t(end - p) < name) return false;
      p += name;
      size_t fields = coding == 1 ? 1 + 4 * size_t(components < 4 ? components : 4) + 8 : coding == 3 ? 1 : 0;
      if (coding == 2) {
        uint32_t skip = 0;
        for (int k = 0; k < 2; ++k) {
          const uint8_t* q = p;
          uint64_t value = 0;  // zigzag minimum: up to 10 bytes
          int shift = 0;
          do {
            if (q == end || shift > 63) return false;
            value |= uint64_t(*q & 0x7f) << shift;
            shift += 7;
          } while (*q++ & 0x80);
          skip += uint32_t(q - p);
          p = q;
        }
        p -= skip;
        fields = skip;
      }
      if (size_t(end - p) < fields) return false;
      p += fields;
      out.attribute_fields.emplace_back(begin, p);
      uint32_t stream_size = 0;
      if (!getVarint(p, end, stream_size)) return false;
      attribute_sizes.push_back(stream_size);
    }
  }
  for (int s = 0; s < kStreams; ++s) {
    if (size_t(end - p) < sizes[s]) return false;
    out.raw[s].assign(p, p + sizes[s]);
    p += sizes[s];
  }
  for (uint32_t n : attribute_sizes) {
    if (size_t(end - p) < n) return false;
    out.attribute_raw.emplace_back(p, p + n);
    p += n;
  }
  return p == end;
}

bool packStream(const RawContainer& c, std::vector<uint8_t>& out) {
  out.assign(c.fixed, c.fixed + 8);
  std::memcpy(out.data(), kMagic, 4);
  for (int k = 0; k < 4; ++k) putVarint(out, readU32(c.fixed + 8 + 4 * k));
  if (!(c.fixed[5] & kFlagFloatPositions)) out.insert(out.end(), c.fixed + 24, c.fixed + 44);
  for (const std::vector<uint8_t>& s : c.raw) putVarint(out, s.size());
  const size_t attributes = std::min(c.attribute_fields.size(), c.attribute_raw.size());
  if (attributes > 0) {
    putVarint(out, attributes);
    for (size_t a = 0; a < attributes; ++a) {
      out.insert(out.end(), c.attribute_fields[a].begin(), c.attribute_fields[a].end());
      putVarint(out, c.attribute_raw[a].size());
    }
  }
  for (const std::vector<uint8_t>& s : c.raw) out.insert(out.end(), s.begin(), s.end());
  for (size_t a = 0; a < attributes; ++a) out.insert(out.end(), c.attribute_raw[a].begin(), c.attribute_raw[a].end());
  putU32(out, wfc::crc32(out.data(), out.size()));
  return true;
}

void serializeRaw(const RawContainer& c, std::vector<uint8_t>& out) {
  out.assign(c.fixed, c.fixed + kFixedHeaderBytes);
  for (int s = 0; s < kStreams; ++s) {
    putU32(out, uint32_t(c.raw[s].size()));
    out.insert(out.end(), c.raw[s].begin(), c.raw[s].end());
  }
  for (size_t a = 0; a < std::min(c.attribute_fields.size(), c.attribute_raw.size()); ++a) {
    putU32(out, uint32_t(c.attribute_fields[a].size()));
    out.insert(out.end(), c.attribute_fields[a].begin(), c.attribute_fields[a].end());
    putU32(out, uint32_t(c.attribute_raw[a].size()));
    out.insert(out.end(), c.attribute_raw[a].begin(), c.attribute_raw[a].end());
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
  // Attributes: complete (descriptor, stream) pairs only.
  while (out.attribute_fields.size() < 255 && size - offset >= 4) {
    size_t n = readU32(data + offset);
    if (n > size - offset - 4) break;
    const uint8_t* fields = data + offset + 4;
    size_t after = offset + 4 + n;
    if (size - after < 4) break;
    size_t m = readU32(data + after);
    if (m > size - after - 4) m = size - after - 4;
    out.attribute_fields.emplace_back(fields, fields + n);
    out.attribute_raw.emplace_back(data + after + 4, data + after + 4 + m);
    offset = after + 4 + m;
  }
  return true;
}

}  // namespace wfc_test

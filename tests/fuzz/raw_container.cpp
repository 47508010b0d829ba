#include "raw_container.h"

#include <zstd.h>

#include <cstring>

#include "common/crc32.h"

namespace wfc_test {
namespace {

uint32_t readU32(const uint8_t* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

void putU32(std::vector<uint8_t>& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
}

constexpr uint8_t kMagic[4] = {'W', 'F', 'C', 0x1A};

}  // namespace

bool unpackStream(const uint8_t* data, size_t size, RawContainer& out) {
  out = RawContainer{};
  if (size < kFixedHeaderBytes) return false;
  std::memcpy(out.fixed, data, kFixedHeaderBytes);
  const int streams = kStreams;
  const size_t header_bytes = kFixedHeaderBytes + 12 * size_t(streams) + 4;
  if (size < header_bytes) return false;
  size_t offset = header_bytes;
  for (int s = 0; s < streams; ++s) {
    const uint8_t* entry = data + kFixedHeaderBytes + 12 * size_t(s);
    const uint32_t stored = readU32(entry), raw = readU32(entry + 4);
    if (size - offset < stored) return false;
    if (stored != 0) {
      out.raw[s].resize(raw);
      size_t got = ZSTD_decompress(out.raw[s].data(), raw, data + offset, stored);
      if (ZSTD_isError(got) || got != raw) return false;
    } else if (raw != 0) {
      return false;
    }
    offset += stored;
  }
  return offset == size;
}

bool packStream(const RawContainer& c, std::vector<uint8_t>& out) {
  out.clear();
  const int streams = kStreams;
  std::array<std::vector<uint8_t>, kStreams> stored;
  for (int s = 0; s < streams; ++s) {
    if (c.raw[s].empty()) continue;
    stored[s].resize(ZSTD_compressBound(c.raw[s].size()));
    size_t n = ZSTD_compress(stored[s].data(), stored[s].size(), c.raw[s].data(), c.raw[s].size(), 1);
    if (ZSTD_isError(n)) return false;
    stored[s].resize(n);
  }
  out.assign(c.fixed, c.fixed + kFixedHeaderBytes);
  std::memcpy(out.data(), kMagic, 4);
  for (int s = 0; s < streams; ++s) {
    putU32(out, uint32_t(stored[s].size()));
    putU32(out, uint32_t(c.raw[s].size()));
    putU32(out, wfc::crc32(stored[s].data(), stored[s].size()));
  }
  putU32(out, wfc::crc32(out.data(), out.size()));
  for (int s = 0; s < streams; ++s) out.insert(out.end(), stored[s].begin(), stored[s].end());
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

// The container (format-spec 3, container/container.h): six streams and the
// header's fields survive writeContainer -> readContainer; every field the
// header check covers is rejected with its own error; the caller's limits
// and memory budget are checked before anything is decoded; the checksum is
// CRC-32 as zlib computes it.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "common/crc32.h"
#include "container/container.h"

namespace {

using wfc::Error;
using wfc::Header;
using wfc::RawStreams;

// A tetrahedron's header with quantized positions and plausible raw streams
// (their contents are not parsed here).
Header tetrahedronHeader() {
  Header h;
  h.quantization_bits = 14;
  h.reconstruction = 1;
  h.vertex_count = 4;
  h.triangle_count = 4;
  h.edge_count = 6;
  h.grid_step = 0.5;
  return h;
}

RawStreams someStreams() {
  RawStreams raw;
  raw[wfc::kVertexStream] = std::vector<uint8_t>(40, 7);
  raw[wfc::kEdgeStream] = {0, 1, 2, 3, 4};
  raw[wfc::kWindingStream] = {0, 1, 0};
  return raw;  // correction, order and hint streams empty
}

std::vector<uint8_t> written(const Header& h = tetrahedronHeader(), const RawStreams& raw = someStreams()) {
  std::vector<uint8_t> out;
  EXPECT_TRUE(wfc::writeContainer(h, raw, out).ok());
  return out;
}

// Rewrites a byte of the fixed header fields and the checksum, so that the
// field check itself is what fires.
std::vector<uint8_t> withByte(std::vector<uint8_t> s, size_t at, uint8_t value) {
  s[at] = value;
  const uint32_t crc = wfc::crc32(s.data(), s.size() - 4);
  for (int i = 0; i < 4; ++i) s[s.size() - 4 + i] = uint8_t(crc >> (8 * i));
  return s;
}

Error readError(const std::vector<uint8_t>& s, const wfc::DecodeLimits& limits = {}) {
  Header h;
  wfc::Streams streams;
  return wfc::readContainer(s.data(), s.size(), limits, h, streams).code;
}

TEST(Container, roundtripKeepsTheHeaderAndEveryStream) {
  const std::vector<uint8_t> s = written();
  Header h;
  wfc::Streams streams;
  ASSERT_TRUE(wfc::readContainer(s.data(), s.size(), wfc::DecodeLimits{}, h, streams).ok());
  EXPECT_EQ(h.version, wfc::kFormatVersion);
  EXPECT_EQ(h.vertex_count, 4u);
  EXPECT_EQ(h.edge_count, 6u);
  EXPECT_EQ(h.grid_step, 0.5);
  const RawStreams expected = someStreams();
  for (int k = 0; k < wfc::kStreamCount; ++k) {
    ASSERT_EQ(streams[k].size, expected[k].size()) << "stream " << k;
    if (streams[k].size) {
      EXPECT_TRUE(std::equal(expected[k].begin(), expected[k].end(), streams[k].data)) << "stream " << k;
    }
  }
}

TEST(Container, anEmptyStreamTakesNoByte) {
  const std::vector<uint8_t> s = written();
  wfc::StreamInfo info = {};
  Header h;
  ASSERT_TRUE(wfc::readHeader(s.data(), s.size(), h).ok());
  info = wfc::streamInfoOf(h);
  EXPECT_EQ(info.stored_bytes[wfc::kCorrectionStream], 0u);
  EXPECT_EQ(info.stored_bytes[wfc::kHintStream], 0u);
  uint64_t total = info.header_bytes;
  for (int k = 0; k < wfc::kStreamCount; ++k) total += info.stored_bytes[k];
  EXPECT_EQ(total, s.size());
  EXPECT_EQ(info.total_bytes, s.size());
}

TEST(Container, everyHeaderPrefixIsTruncatedAndAnyOtherMagicIsNotOurs) {
  const std::vector<uint8_t> s = written();
  Header h;
  for (size_t n = 0; n < s.size(); ++n)
    ASSERT_EQ(wfc::readHeader(s.data(), n, h).code, Error::kTruncated) << n;
  std::vector<uint8_t> other = s;
  other[1] = 'X';
  EXPECT_EQ(wfc::readHeader(other.data(), other.size(), h).code, Error::kBadMagic);
}

TEST(Container, onlyTheFormatVersionIsRead) {
  for (int version = 0; version < 256; ++version) {
    if (version == wfc::kFormatVersion) continue;
    ASSERT_EQ(readError(withByte(written(), 4, uint8_t(version))), Error::kUnsupportedVersion) << version;
  }
}

TEST(Container, headerFieldChecksHaveTheirOwnErrors) {
  const std::vector<uint8_t> s = written();
  EXPECT_EQ(readError(withByte(s, 5, 0x20)), Error::kReservedBitsSet);      // a reserved flag bit
  EXPECT_EQ(readError(withByte(s, 6, 31)), Error::kCorruptStream);          // quantization_bits
  EXPECT_EQ(readError(withByte(s, 7, 2)), Error::kUnsupportedVersion);      // unknown reconstruction
  std::vector<uint8_t> damaged = s;
  damaged[8] ^= 1;  // vertex_count 4 -> 5, checksum not rewritten
  EXPECT_EQ(readError(damaged), Error::kChecksumMismatch);
  std::vector<uint8_t> longer = s;
  longer.push_back(0);
  EXPECT_EQ(readError(longer), Error::kTrailingBytes);
  damaged = s;
  damaged[damaged.size() - 6] ^= 0x40;  // inside the last stream
  EXPECT_EQ(readError(damaged), Error::kChecksumMismatch);
  damaged = s;
  damaged.back() ^= 0x40;  // the checksum itself
  EXPECT_EQ(readError(damaged), Error::kChecksumMismatch);
}

TEST(Container, theChecksumIsZlibsCrc32) {
  const char* check = "123456789";  // the CRC-32 check value
  EXPECT_EQ(wfc::crc32(reinterpret_cast<const uint8_t*>(check), 9), 0xCBF43926u);
  // The eight-bytes-at-a-time loop against the classic byte-at-a-time one,
  // on every length and alignment of a random buffer.
  std::vector<uint8_t> bytes(300);
  uint32_t x = 12345;
  for (uint8_t& b : bytes) b = uint8_t(x = x * 1103515245u + 12345u);
  auto bytewise = [](const uint8_t* p, size_t n) {
    uint32_t c = 0xFFFFFFFFu;
    for (size_t i = 0; i < n; ++i) {
      c ^= p[i];
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    }
    return c ^ 0xFFFFFFFFu;
  };
  for (size_t start = 0; start < 9; ++start)
    for (size_t n = 0; start + n <= bytes.size(); n += 7)
      ASSERT_EQ(wfc::crc32(bytes.data() + start, n), bytewise(bytes.data() + start, n)) << start << " " << n;
}

TEST(Container, streamsTheFlagsRuleOutAreRejected) {
  RawStreams raw = someStreams();
  raw[wfc::kOrderStream] = {1, 2, 3};  // an order stream without KEEP_ORDER
  EXPECT_EQ(readError(written(tetrahedronHeader(), raw)), Error::kCorruptStream);
  Header paper = tetrahedronHeader();
  paper.reconstruction = 0;
  raw = someStreams();
  raw[wfc::kHintStream] = {0, 1, 1};  // hints for a reconstruction that takes none
  EXPECT_EQ(readError(written(paper, raw)), Error::kCorruptStream);
}

TEST(Container, countsAboveTheCallersLimitsAreRejected) {
  wfc::DecodeLimits limits;
  limits.max_vertices = 3;
  EXPECT_EQ(readError(written(), limits), Error::kLimitExceeded);
  limits = {};
  limits.max_edges = 5;
  EXPECT_EQ(readError(written(), limits), Error::kLimitExceeded);
  limits = {};
  limits.max_memory_bytes = 1u << 20;  // the bound of any stream is at least 1 MiB (format-spec 13)
  EXPECT_EQ(readError(written(), limits), Error::kLimitExceeded);
}

TEST(Container, theDefaultMemoryBudgetRefusesStreamsThatAskForMoreThan2GiB) {
  Header big = tetrahedronHeader();
  big.vertex_count = 1u << 24;  // within max_vertices, but 16M vertices, 25M edges and 33M triangles
  big.edge_count = 3u << 23;    // need more than 2 GiB of working memory
  big.triangle_count = 1u << 25;
  EXPECT_EQ(readError(written(big)), Error::kLimitExceeded);
  wfc::DecodeLimits more;
  more.max_memory_bytes = uint64_t(64) << 30;  // a caller that allows it gets past the check
  EXPECT_EQ(readError(written(big), more), Error::kOk);
}

}  // namespace

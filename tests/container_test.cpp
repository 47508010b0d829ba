// The container (format-spec 3, container/container.h): six raw streams and
// the header's fields survive writeContainer -> readContainer; every field
// the header check covers is rejected with its own error; raw sizes are
// bounded by the header's counts before anything is decompressed.
#include <gtest/gtest.h>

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
  EXPECT_TRUE(wfc::writeContainer(h, raw, 3, out).ok());
  return out;
}

// Rewrites a header byte and the header checksum, so that the field check
// itself is what fires.
std::vector<uint8_t> withByte(std::vector<uint8_t> s, size_t at, uint8_t value) {
  s[at] = value;
  const uint32_t crc = wfc::crc32(s.data(), wfc::kHeaderBytes - 4);
  for (int i = 0; i < 4; ++i) s[wfc::kHeaderBytes - 4 + i] = uint8_t(crc >> (8 * i));
  return s;
}

Error readError(const std::vector<uint8_t>& s, const wfc::DecodeLimits& limits = {}) {
  Header h;
  RawStreams raw;
  return wfc::readContainer(s.data(), s.size(), limits, h, raw).code;
}

TEST(Container, roundtripKeepsTheHeaderAndEveryStream) {
  const std::vector<uint8_t> s = written();
  Header h;
  RawStreams raw;
  ASSERT_TRUE(wfc::readContainer(s.data(), s.size(), wfc::DecodeLimits{}, h, raw).ok());
  EXPECT_EQ(h.version, wfc::kFormatVersion);
  EXPECT_EQ(h.vertex_count, 4u);
  EXPECT_EQ(h.edge_count, 6u);
  EXPECT_EQ(h.grid_step, 0.5);
  const RawStreams expected = someStreams();
  for (int k = 0; k < wfc::kStreamCount; ++k) EXPECT_EQ(raw[k], expected[k]) << "stream " << k;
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
  EXPECT_EQ(readError(withByte(s, 5, 0x08)), Error::kReservedBitsSet);      // a reserved flag bit
  EXPECT_EQ(readError(withByte(s, 6, 31)), Error::kCorruptStream);          // quantization_bits
  EXPECT_EQ(readError(withByte(s, 7, 2)), Error::kUnsupportedVersion);      // unknown reconstruction
  std::vector<uint8_t> damaged = s;
  damaged[8] ^= 1;  // vertex_count, checksum not rewritten
  EXPECT_EQ(readError(damaged), Error::kChecksumMismatch);
  std::vector<uint8_t> longer = s;
  longer.push_back(0);
  EXPECT_EQ(readError(longer), Error::kTrailingBytes);
  damaged = s;
  damaged.back() ^= 0x40;  // inside the last stored frame
  EXPECT_EQ(readError(damaged), Error::kChecksumMismatch);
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

TEST(Container, rawSizesBeyondWhatTheCountsAllowAreRejected) {
  RawStreams raw = someStreams();
  raw[wfc::kWindingStream].assign(1000, 0);  // a tetrahedron's winding stream holds at most 20 + 10 (E + T)
  EXPECT_EQ(readError(written(tetrahedronHeader(), raw)), Error::kCorruptStream);
  raw = someStreams();
  raw[wfc::kVertexStream].assign(8 + 195 * 4 + 1, 0);  // 8 + 195 V
  EXPECT_EQ(readError(written(tetrahedronHeader(), raw)), Error::kCorruptStream);
}

TEST(Container, countsAboveTheCallersLimitsAreRejected) {
  wfc::DecodeLimits limits;
  limits.max_vertices = 3;
  EXPECT_EQ(readError(written(), limits), Error::kLimitExceeded);
  limits = {};
  limits.max_edges = 5;
  EXPECT_EQ(readError(written(), limits), Error::kLimitExceeded);
  limits = {};
  limits.max_stream_bytes = 47;  // the streams hold 48 raw bytes
  EXPECT_EQ(readError(written(), limits), Error::kLimitExceeded);
}

}  // namespace

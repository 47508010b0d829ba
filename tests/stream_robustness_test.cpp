// The decoder against damaged and hostile streams (format-spec sections 13 and 14):
// each kind of damage gets its own error, and no damage crashes the decoder or
// makes it return a mesh that breaks the rules. Run under ASan/UBSan
// (-DWFC_SANITIZE=ON) these also check memory safety: every prefix is copied
// into its own exact-size heap buffer so an over-read is caught.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <vector>

#include "common/crc32.h"
#include "container/container.h"
#include "wfc/default_mesh.h"
#include "wfc/wfc.h"

namespace {

using wfc::Error;

// The format version the encoder writes (container/container.h).
constexpr uint8_t kEncoderVersion = wfc::kFormatVersion;

std::vector<uint8_t> encodeOrDie(const wfc::Mesh& mesh, const wfc::EncodeOptions& options = {}) {
  std::vector<uint8_t> stream;
  wfc::Status st = wfc::encode(mesh, options, stream);
  EXPECT_TRUE(st.ok()) << st.message;
  return stream;
}

// A small mesh with every stream in use: a non-manifold book of three
// triangles (corrections), a flipped face (winding), a repeated-vertex face
// (explicit correction), an isolated vertex.
wfc::Mesh awkwardMesh() {
  wfc::Mesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0.5f, 2, 2, 2, 1, 1, 1};
  m.triangles = {0, 1, 2, 1, 0, 3, 0, 1, 4, 2, 1, 3, 5, 5, 6};
  return m;
}

Error decodeCopy(const uint8_t* data, size_t size, wfc::Mesh& out) {
  // Exact-size allocation: reading one byte past the end is an ASan error.
  std::unique_ptr<uint8_t[]> copy(new uint8_t[size ? size : 1]);
  if (size) std::memcpy(copy.get(), data, size);
  return wfc::decode(copy.get(), size, wfc::DecodeLimits{}, out).code;
}

void expectValidMesh(const wfc::Mesh& m) {
  ASSERT_EQ(m.positions.size() % 3, 0u);
  ASSERT_EQ(m.triangles.size() % 3, 0u);
  for (uint32_t v : m.triangles) ASSERT_LT(v, m.vertexCount());
}

// Rewrites header byte `offset` and fixes the checksum (the last four
// bytes, over everything before them), so the check under test is the one
// that fires, not the checksum.
std::vector<uint8_t> withHeaderByte(std::vector<uint8_t> s, size_t offset, uint8_t value) {
  s[offset] = value;
  uint32_t crc = wfc::crc32(s.data(), s.size() - 4);
  for (int i = 0; i < 4; ++i) s[s.size() - 4 + i] = uint8_t(crc >> (8 * i));
  return s;
}

TEST(StreamRobustness, everyPrefixIsRejectedAsTruncated) {
  for (const wfc::Mesh& mesh : {awkwardMesh(), wfc::defaultMesh(24, 6)}) {
    std::vector<uint8_t> s = encodeOrDie(mesh);
    for (size_t n = 0; n < s.size(); ++n) {
      wfc::Mesh out;
      Error e = decodeCopy(s.data(), n, out);
      EXPECT_EQ(e, Error::kTruncated) << "prefix " << n;
      EXPECT_EQ(out.vertexCount(), 0u);
    }
    wfc::Mesh out;
    EXPECT_EQ(decodeCopy(s.data(), s.size(), out), Error::kOk);
  }
}

TEST(StreamRobustness, everyBitFlipGivesAnErrorOrAValidMesh) {
  std::vector<uint8_t> s = encodeOrDie(awkwardMesh());
  size_t decoded_ok = 0;
  for (size_t bit = 0; bit < 8 * s.size(); ++bit) {
    std::vector<uint8_t> damaged = s;
    damaged[bit / 8] ^= uint8_t(1u << (bit % 8));
    wfc::Mesh out;
    Error e = decodeCopy(damaged.data(), damaged.size(), out);
    if (e == Error::kOk) {
      ++decoded_ok;
      expectValidMesh(out);
    } else {
      EXPECT_EQ(out.vertexCount(), 0u);
    }
  }
  // Every byte is covered by a CRC-32, which catches all single-bit errors.
  EXPECT_EQ(decoded_ok, 0u);
}

TEST(StreamRobustness, decodeRejectsTrailingBytes) {
  std::vector<uint8_t> s = encodeOrDie(awkwardMesh());
  s.push_back(0);
  wfc::Mesh out;
  EXPECT_EQ(decodeCopy(s.data(), s.size(), out), Error::kTrailingBytes);
}

TEST(StreamRobustness, decodeRejectsBadMagic) {
  std::vector<uint8_t> s = encodeOrDie(awkwardMesh());
  s[0] = 'X';
  wfc::Mesh out;
  EXPECT_EQ(decodeCopy(s.data(), s.size(), out), Error::kBadMagic);
}

TEST(StreamRobustness, encoderWritesTheFormatVersion) {
  std::vector<uint8_t> s = encodeOrDie(awkwardMesh());
  ASSERT_GT(s.size(), 8u);
  EXPECT_EQ(s[4], kEncoderVersion);
  wfc::StreamInfo info;
  ASSERT_TRUE(wfc::readInfo(s.data(), s.size(), info).ok());
  EXPECT_EQ(info.format_version, kEncoderVersion);
  uint64_t streams = 0;
  for (uint64_t b : info.stored_bytes) streams += b;
  EXPECT_EQ(info.header_bytes + streams, s.size());  // header (with the checksum) and streams, nothing else
}

TEST(StreamRobustness, decodeRejectsUnknownVersion) {
  const std::vector<uint8_t> base = encodeOrDie(awkwardMesh());
  // Every other version, older ones included: one format version until a
  // release (format-spec 1.3).
  for (int version : {0, 1, 2, 3, 4, 5, 6, 7, 8, 10, 255}) {
    std::vector<uint8_t> s = withHeaderByte(base, 4, uint8_t(version));
    wfc::Mesh out;
    EXPECT_EQ(decodeCopy(s.data(), s.size(), out), Error::kUnsupportedVersion) << "version " << version;
  }
}

TEST(StreamRobustness, decodeRejectsReservedFlagBits) {
  std::vector<uint8_t> base = encodeOrDie(awkwardMesh());
  for (int bit = 5; bit < 8; ++bit) {  // bit 3 is ATTRIBUTES, bit 4 COPIES (format-spec 3.2)
    std::vector<uint8_t> s = withHeaderByte(base, 5, uint8_t(base[5] | (1u << bit)));
    wfc::Mesh out;
    EXPECT_EQ(decodeCopy(s.data(), s.size(), out), Error::kReservedBitsSet) << "bit " << bit;
  }
}

TEST(StreamRobustness, decodeRejectsHeaderChecksumMismatch) {
  std::vector<uint8_t> s = encodeOrDie(awkwardMesh());
  s[8] ^= 2;  // vertex_count 7 -> 5, without fixing the checksum
  wfc::Mesh out;
  EXPECT_EQ(decodeCopy(s.data(), s.size(), out), Error::kChecksumMismatch);
}

TEST(StreamRobustness, decodeRejectsStreamChecksumMismatch) {
  std::vector<uint8_t> s = encodeOrDie(awkwardMesh());
  s[s.size() - 6] ^= 0x80;  // inside the last stream
  wfc::Mesh out;
  EXPECT_EQ(decodeCopy(s.data(), s.size(), out), Error::kChecksumMismatch);
}

TEST(StreamRobustness, decodeRejectsCountsAboveCallerLimits) {
  std::vector<uint8_t> s = encodeOrDie(wfc::defaultMesh(24, 6));
  wfc::DecodeLimits limits;
  limits.max_vertices = 24 * 6 - 1;
  wfc::Mesh out;
  EXPECT_EQ(wfc::decode(s.data(), s.size(), limits, out).code, Error::kLimitExceeded);
  limits = wfc::DecodeLimits{};
  limits.max_candidates = 10;
  EXPECT_EQ(wfc::decode(s.data(), s.size(), limits, out).code, Error::kLimitExceeded);
}

TEST(StreamRobustness, decodeRejectsACountTheStreamCannotHold) {
  // vertex_count raised with a valid checksum: the edge stream does not
  // create that many vertices.
  std::vector<uint8_t> base = encodeOrDie(awkwardMesh());
  ASSERT_EQ(base[8], 7);  // vertex_count, a one-byte varint
  std::vector<uint8_t> s = withHeaderByte(base, 8, 0x7f);  // 127 vertices
  wfc::Mesh out;
  EXPECT_EQ(wfc::decode(s.data(), s.size(), wfc::DecodeLimits{}, out).code, Error::kCorruptStream);
}

TEST(StreamRobustness, readInfoChecksTheWholeStreamButDecodesNothing) {
  std::vector<uint8_t> s = encodeOrDie(awkwardMesh());
  wfc::StreamInfo info;
  ASSERT_TRUE(wfc::readInfo(s.data(), s.size(), info).ok());
  EXPECT_EQ(info.vertex_count, 7u);
  EXPECT_EQ(info.triangle_count, 5u);
  // One checksum covers header and streams (format-spec 3.1): a damaged
  // stream is a damaged header's business too.
  s[s.size() - 6] ^= 0x80;
  EXPECT_EQ(wfc::readInfo(s.data(), s.size(), info).code, Error::kChecksumMismatch);
  // A stream whose body no decoder accepts still has a header to show.
  std::vector<uint8_t> nonsense = withHeaderByte(encodeOrDie(awkwardMesh()), 8, 0x7f);
  EXPECT_TRUE(wfc::readInfo(nonsense.data(), nonsense.size(), info).ok());
  EXPECT_EQ(info.vertex_count, 127u);
}

TEST(StreamRobustness, errorNamesAreStable) {
  EXPECT_STREQ(wfc::errorName(Error::kOk), "ok");
  EXPECT_STREQ(wfc::errorName(Error::kTruncated), "truncated");
  EXPECT_STREQ(wfc::errorName(Error::kChecksumMismatch), "checksum_mismatch");
  EXPECT_STREQ(wfc::errorName(Error::kMalformedFile), "malformed_file");
  EXPECT_EQ(int(Error::kCorruptStream), 9);
  EXPECT_EQ(int(Error::kMalformedFile), 15);
  EXPECT_STREQ(wfc::errorName(Error::kStrictViolation), "strict_violation");
  EXPECT_EQ(int(Error::kStrictViolation), 16);  // exit code 26
}

}  // namespace

// Memory safety and strictness against damage that gets past the checksums.
// stream_robustness_test.cpp flips bits of stored bytes, which the CRC-32
// always catches; here the damage is done to the raw streams (decompressed,
// damaged, recompressed, with the stream table and both kinds of CRC
// recomputed: raw_container.h), so the stream parsers, the reconstruction
// and the winding see it. Every damaged stream must give an error and an
// empty mesh, or a valid mesh: the declared counts, indices in range,
// finite coordinates. Every input is decoded from an exact-size heap copy;
// run under -DWFC_SANITIZE=ON these are the ASan/UBSan memory-safety tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/crc32.h"
#include "container/container.h"
#include "raw_container.h"
#include "test_meshes.h"
#include "wfc/wfc.h"

namespace {

namespace fs = std::filesystem;
using wfc::Error;
using wfc_test::RawContainer;
const fs::path kGolden = WFC_GOLDEN_DIR;

std::vector<uint8_t> readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::vector<fs::path> goldenStreams() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(kGolden / "must-decode"))
    if (e.path().extension() == ".wfc") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// A spread of small valid streams: every stream kind in use (corrections,
// winding, order, hint decisions and listed edges), both position kinds,
// both prediction orders of the vertex stream and both reconstructions.
std::vector<std::pair<std::string, std::vector<uint8_t>>> sampleStreams() {
  std::vector<std::pair<std::string, std::vector<uint8_t>>> out;
  for (const char* name : {"corrections-q14-keep-order", "corrections-lossless", "csaszar-torus-q14",
                           "csaszar-torus-q14-level9", "crafted-listed-edge-face-counts", "crafted-unused-edge",
                           "two-tetrahedra-q14-paper", "pages-on-a-strip-q3-explicit-grid",
                           "pages-on-a-strip-q14-level9", "csaszar-torus-lossless-keep-order"}) {
    out.emplace_back(name, readBytes(kGolden / "must-decode" / (std::string(name) + ".wfc")));
    EXPECT_FALSE(out.back().second.empty()) << name << ": missing golden stream";
  }
  // Generated here too: a Moebius strip (twisted
  // edges), faces with a repeated vertex, duplicate faces.
  for (const char* name : {"mobius_strip", "repeated_vertex_faces", "duplicate_faces", "ring_triangular_profile"}) {
    wfc::EncodeOptions options;
    options.keep_order = true;
    std::vector<uint8_t> s;
    EXPECT_TRUE(wfc::encode(wfc_test::testMesh(name).mesh, options, s).ok());
    out.emplace_back(name, s);
  }
  return out;
}

struct Outcome {
  Error code = Error::kOk;
  std::string message;
};

// Decode an exact-size copy and check the rules for either outcome.
Outcome decodeAndCheck(const std::vector<uint8_t>& bytes, const std::string& what) {
  std::unique_ptr<uint8_t[]> copy(new uint8_t[bytes.empty() ? 1 : bytes.size()]);
  if (!bytes.empty()) std::memcpy(copy.get(), bytes.data(), bytes.size());
  wfc::Mesh mesh;
  wfc::Status st = wfc::decode(copy.get(), bytes.size(), wfc::DecodeLimits{}, mesh);
  if (!st.ok()) {
    EXPECT_TRUE(mesh.positions.empty() && mesh.triangles.empty()) << what << ": partial mesh after " << st.message;
    EXPECT_FALSE(st.message.empty()) << what;
    return {st.code, st.message};
  }
  wfc::StreamInfo info;
  EXPECT_TRUE(wfc::readInfo(bytes.data(), bytes.size(), info).ok()) << what;
  EXPECT_EQ(mesh.vertexCount(), info.vertex_count) << what;
  EXPECT_EQ(mesh.triangleCount(), info.triangle_count) << what;
  EXPECT_EQ(mesh.positions.size() % 3, 0u) << what;
  EXPECT_EQ(mesh.triangles.size() % 3, 0u) << what;
  for (uint32_t v : mesh.triangles)
    if (v >= mesh.vertexCount()) {
      ADD_FAILURE() << what << ": index " << v << " of " << mesh.vertexCount() << " vertices";
      break;
    }
  for (float x : mesh.positions)
    if (!std::isfinite(x)) {
      ADD_FAILURE() << what << ": non-finite coordinate";
      break;
    }
  return {};
}

RawContainer unpackOrFail(const std::vector<uint8_t>& s) {
  RawContainer c;
  EXPECT_TRUE(wfc_test::unpackStream(s.data(), s.size(), c));
  return c;
}

std::vector<uint8_t> pack(const RawContainer& c) {
  std::vector<uint8_t> s;
  EXPECT_TRUE(wfc_test::packStream(c, s));
  return s;
}

// Errors a forged container must never produce: the forging is right, so
// the damage has to be found by the stream parsers (or be harmless).
void expectPastTheContainer(const Outcome& o, const std::string& what) {
  EXPECT_NE(o.code, Error::kChecksumMismatch) << what << ": " << o.message;
  EXPECT_NE(o.code, Error::kDecompressionFailed) << what << ": " << o.message;
}

TEST(StreamForgery, sampleStreamsAreOfTheFormatVersion) {
  for (const auto& [name, stream] : sampleStreams()) {
    ASSERT_GT(stream.size(), 4u) << name;
    EXPECT_EQ(stream[4], wfc::kFormatVersion) << name;
  }
}

TEST(StreamForgery, packingAnUnpackedStreamDecodesToTheSameMesh) {
  for (const auto& [name, stream] : sampleStreams()) {
    std::vector<uint8_t> repacked = pack(unpackOrFail(stream));
    wfc::Mesh a, b;
    ASSERT_TRUE(wfc::decode(stream.data(), stream.size(), wfc::DecodeLimits{}, a).ok()) << name;
    ASSERT_TRUE(wfc::decode(repacked.data(), repacked.size(), wfc::DecodeLimits{}, b).ok()) << name;
    EXPECT_EQ(a.positions, b.positions) << name;
    EXPECT_EQ(a.triangles, b.triangles) << name;
  }
}

TEST(StreamForgery, everyPrefixOfEveryGoldenStreamIsTruncated) {
  const std::vector<fs::path> files = goldenStreams();
  ASSERT_GE(files.size(), 40u);
  for (const fs::path& f : files) {
    const std::vector<uint8_t> s = readBytes(f);
    for (size_t n = 0; n < s.size(); ++n) {
      Outcome o = decodeAndCheck(std::vector<uint8_t>(s.begin(), s.begin() + long(n)), f.filename().string());
      ASSERT_EQ(o.code, Error::kTruncated) << f.filename() << " prefix " << n << ": " << o.message;
    }
  }
}

TEST(StreamForgery, everyBitFlipOfEveryRawStreamGivesAnErrorOrAValidMesh) {
  std::map<Error, size_t> outcomes[wfc_test::kStreams];
  for (const auto& [name, stream] : sampleStreams()) {
    const RawContainer base = unpackOrFail(stream);
    for (int s = 0; s < wfc_test::kStreams; ++s)
      for (size_t bit = 0; bit < 8 * base.raw[s].size(); ++bit) {
        RawContainer c = base;
        c.raw[s][bit / 8] ^= uint8_t(1u << (bit % 8));
        const std::string what = name + " stream " + std::to_string(s) + " bit " + std::to_string(bit);
        Outcome o = decodeAndCheck(pack(c), what);
        expectPastTheContainer(o, what);
        ++outcomes[s][o.code];
      }
  }
  // Vertex and hint bits are mostly data (another position, another
  // decision), and so is much of the range-coded edge stream (a flip there
  // decodes another graph, which the reconstruction may still take); but
  // the correction, winding and order streams are strict: a flip there is
  // almost always found.
  auto accepted = [&](int s) {
    size_t total = 0;
    for (const auto& [code, n] : outcomes[s]) total += n;
    EXPECT_GT(total, 0u) << "stream " << s;
    return double(outcomes[s][Error::kOk]) / double(std::max<size_t>(total, 1));
  };
  EXPECT_LT(accepted(wfc::kEdgeStream), 0.5);
  for (int s : {wfc::kCorrectionStream, wfc::kWindingStream, wfc::kOrderStream})
    EXPECT_LT(accepted(s), 1.0 / 6) << "stream " << s;
}

TEST(StreamForgery, everyBitFlipOfTheHeaderFieldsGivesAnErrorOrAValidMesh) {
  for (const auto& [name, stream] : sampleStreams()) {
    const RawContainer base = unpackOrFail(stream);
    // Bytes 4 (version) to 43 (grid_step); the magic is rewritten by pack.
    for (size_t bit = 8 * 4; bit < 8 * wfc_test::kFixedHeaderBytes; ++bit) {
      RawContainer c = base;
      c.fixed[bit / 8] ^= uint8_t(1u << (bit % 8));
      const std::string what = name + " header bit " + std::to_string(bit);
      expectPastTheContainer(decodeAndCheck(pack(c), what), what);
    }
  }
}

TEST(StreamForgery, everyRawStreamCutOrExtendedGivesAnErrorOrAValidMesh) {
  for (const auto& [name, stream] : sampleStreams()) {
    const RawContainer base = unpackOrFail(stream);
    for (int s = 0; s < wfc_test::kStreams; ++s) {
      for (size_t n = 0; n < base.raw[s].size(); ++n) {
        RawContainer c = base;
        c.raw[s].resize(n);
        const std::string what = name + " stream " + std::to_string(s) + " cut to " + std::to_string(n);
        Outcome o = decodeAndCheck(pack(c), what);
        expectPastTheContainer(o, what);
        // Every byte of a stream is needed; only an empty winding stream
        // (no twisted edge, no flipped component) is valid on its own.
        if (n > 0) {
          EXPECT_NE(o.code, Error::kOk) << what;
        }
      }
      for (uint8_t extra : {0x00, 0x01, 0x7f, 0x80, 0xff}) {
        RawContainer c = base;
        c.raw[s].push_back(extra);
        const std::string what = name + " stream " + std::to_string(s) + " + byte " + std::to_string(extra);
        Outcome o = decodeAndCheck(pack(c), what);
        expectPastTheContainer(o, what);
        EXPECT_NE(o.code, Error::kOk) << what;  // no stream takes trailing bytes
      }
    }
  }
}

TEST(StreamForgery, everyRawByteSetToAnExtremeGivesAnErrorOrAValidMesh) {
  for (const auto& [name, stream] : sampleStreams()) {
    const RawContainer base = unpackOrFail(stream);
    for (int s = 0; s < wfc_test::kStreams; ++s)
      for (size_t i = 0; i < base.raw[s].size(); ++i)
        for (uint8_t value : {0x00, 0x7f, 0x80, 0xff}) {
          if (base.raw[s][i] == value) continue;
          RawContainer c = base;
          c.raw[s][i] = value;
          const std::string what = name + " stream " + std::to_string(s) + " byte " + std::to_string(i) + " = " +
                                   std::to_string(value);
          expectPastTheContainer(decodeAndCheck(pack(c), what), what);
        }
  }
}

// The streams of one mesh spliced into the header of another: consistent
// containers whose streams disagree with each other.
TEST(StreamForgery, streamsSwappedBetweenMeshesGiveAnErrorOrAValidMesh) {
  const auto samples = sampleStreams();
  for (const auto& [a_name, a] : samples)
    for (const auto& [b_name, b] : samples) {
      if (a_name == b_name) continue;
      const RawContainer ca = unpackOrFail(a), cb = unpackOrFail(b);
      for (int s = 0; s < wfc_test::kStreams; ++s) {
        RawContainer c = ca;
        c.raw[s] = cb.raw[s];
        const std::string what = a_name + " with stream " + std::to_string(s) + " of " + b_name;
        expectPastTheContainer(decodeAndCheck(pack(c), what), what);
      }
    }
}

// A header may not make the decoder reserve what the caller's budget does
// not allow: counts within the count limits whose working memory exceeds
// DecodeLimits::max_memory_bytes are refused before any stream is read,
// whatever the streams hold.
TEST(StreamForgery, countsBeyondTheMemoryBudgetAreRefusedBeforeDecoding) {
  const std::vector<uint8_t> base = readBytes(kGolden / "must-decode" / "tetrahedron-q14.wfc");
  RawContainer c = unpackOrFail(base);
  auto put = [&](size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i) c.fixed[at + i] = uint8_t(v >> (8 * i));
  };
  put(8, 1u << 26);   // vertices
  put(16, 1u << 27);  // edges
  const std::vector<uint8_t> s = pack(c);
  wfc::Mesh mesh;
  wfc::Status st = wfc::decode(s.data(), s.size(), wfc::DecodeLimits{}, mesh);
  EXPECT_EQ(st.code, Error::kLimitExceeded) << st.message;
  EXPECT_NE(st.message.find("max_memory_bytes"), std::string::npos) << st.message;
  wfc::DecodeLimits generous;
  generous.max_memory_bytes = uint64_t(1) << 40;  // past the budget, the streams are what fail
  st = wfc::decode(s.data(), s.size(), generous, mesh);
  EXPECT_EQ(st.code, Error::kCorruptStream) << st.message;
}

}  // namespace

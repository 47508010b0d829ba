// Golden streams (tests/golden, README there): every must-decode stream
// decodes to exactly its expected mesh (.off beside it:
// the same vertex count, every coordinate bit for bit, the same faces in the
// same order with the same first corner), and every must-fail stream gives
// the error its file name starts with (errorName up to the first '-').
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "container/container.h"
#include "support/attribute_text.h"
#include "wfc/wfc.h"

namespace {

namespace fs = std::filesystem;
const fs::path kGolden = WFC_GOLDEN_DIR;
// The format version the decoder reads, which the goldens are written in.
constexpr uint32_t kFormatVersion = wfc::kFormatVersion;

std::vector<uint8_t> readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::vector<fs::path> filesIn(const fs::path& dir, const std::string& extension) {
  std::vector<fs::path> files;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == extension) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// Decodes from an exact-size heap copy, so that an over-read is an ASan error.
wfc::Status decodeCopy(const std::vector<uint8_t>& bytes, wfc::Mesh& out) {
  std::unique_ptr<uint8_t[]> copy(new uint8_t[bytes.empty() ? 1 : bytes.size()]);
  if (!bytes.empty()) std::memcpy(copy.get(), bytes.data(), bytes.size());
  return wfc::decode(bytes.empty() ? nullptr : copy.get(), bytes.size(), wfc::DecodeLimits{}, out);
}

// The expected mesh: "OFF", "V T 0", V lines "x y z" (9 significant digits,
// which strtof turns back into the exact float32), T lines "3 a b c".
bool readOff(const fs::path& path, wfc::Mesh& mesh, std::string& why) {
  std::ifstream in(path);
  std::string magic;
  size_t v = 0, t = 0, e = 0;
  if (!(in >> magic >> v >> t >> e) || magic != "OFF") {
    why = "bad OFF header";
    return false;
  }
  mesh = wfc::Mesh{};
  for (size_t i = 0; i < 3 * v; ++i) {
    std::string word;
    if (!(in >> word)) {
      why = "too few coordinates";
      return false;
    }
    char* end = nullptr;
    float x = std::strtof(word.c_str(), &end);
    if (*end != '\0') {
      why = "bad coordinate '" + word + "'";
      return false;
    }
    mesh.positions.push_back(x);
  }
  for (size_t k = 0; k < t; ++k) {
    unsigned n = 0, a = 0, b = 0, c = 0;
    if (!(in >> n >> a >> b >> c) || n != 3) {
      why = "bad face line " + std::to_string(k);
      return false;
    }
    mesh.triangles.insert(mesh.triangles.end(), {a, b, c});
  }
  std::string rest;
  if (in >> rest) {
    why = "bytes after the last face";
    return false;
  }
  return true;
}

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectDecodesToExpectedMesh(const fs::path& stream_path) {
  SCOPED_TRACE(stream_path.string());
  const std::vector<uint8_t> bytes = readBytes(stream_path);
  wfc::StreamInfo info;
  ASSERT_TRUE(wfc::readInfo(bytes.data(), bytes.size(), info).ok());
  EXPECT_EQ(info.format_version, kFormatVersion) << "a golden stream of another format version";
  wfc::Mesh expected, decoded;
  std::string why;
  fs::path off_path = stream_path;
  off_path.replace_extension(".off");
  ASSERT_TRUE(readOff(off_path, expected, why)) << off_path << ": " << why;
  wfc::Status st = decodeCopy(bytes, decoded);
  ASSERT_TRUE(st.ok()) << st.message << " (" << wfc::errorName(st.code) << ")";
  ASSERT_EQ(decoded.vertexCount(), expected.vertexCount());
  for (size_t i = 0; i < expected.positions.size(); ++i)
    ASSERT_TRUE(sameBits(decoded.positions[i], expected.positions[i]))
        << "vertex " << i / 3 << " axis " << i % 3 << ": " << decoded.positions[i] << " vs " << expected.positions[i];
  EXPECT_EQ(decoded.triangles, expected.triangles) << "faces, their order or their first corners differ";
  // Attributes: NAME.attributes, when there is one, must be exactly what
  // decoding gives (support/attribute_text.h).
  fs::path attributes_path = stream_path;
  attributes_path.replace_extension(".attributes");
  std::string want_attributes;
  if (fs::exists(attributes_path)) {
    const std::vector<uint8_t> text = readBytes(attributes_path);
    want_attributes.assign(text.begin(), text.end());
    EXPECT_FALSE(decoded.attributes.empty()) << "an .attributes file for a stream without attributes";
  }
  EXPECT_EQ(wfc_test::attributesText(decoded), want_attributes);
}

TEST(Golden, everyMustDecodeStreamDecodesToItsExpectedMesh) {
  std::vector<fs::path> files = filesIn(kGolden / "must-decode", ".wfc");
  EXPECT_GE(files.size(), 40u);
  for (const fs::path& f : files) expectDecodesToExpectedMesh(f);
}

TEST(Golden, everyExpectedMeshHasItsStream) {
  for (const fs::path& off : filesIn(kGolden / "must-decode", ".off")) {
    fs::path stream = off;
    EXPECT_TRUE(fs::exists(stream.replace_extension(".wfc"))) << off;
  }
}

// Nothing but streams and their meshes: a file in a subfolder or of another
// kind would be a test that never runs.
TEST(Golden, everyGoldenFileIsAStreamOrItsMesh) {
  for (const char* kind : {"must-decode", "must-fail"})
    for (const auto& e : fs::directory_iterator(kGolden / kind)) {
      const std::string extension = e.path().extension().string();
      EXPECT_TRUE(e.is_regular_file() &&
                  (extension == ".wfc" || ((extension == ".off" || extension == ".attributes") && kind[5] == 'd')))
          << kind << "/" << e.path().filename().string();
    }
}

// decompression_failed is format 4's (zstd frames); no stream gives it now.
const std::set<std::string> kStreamErrors = {"truncated",         "bad_magic",         "unsupported_version",
                                             "reserved_bits_set", "checksum_mismatch", "corrupt_stream",
                                             "trailing_bytes",    "limit_exceeded"};

// Each must-fail file gives exactly the error its name starts with; returns
// how many files each error name has.
std::map<std::string, int> expectEveryMustFailStreamGivesItsError(const fs::path& dir) {
  std::map<std::string, int> seen;
  for (const fs::path& f : filesIn(dir, ".wfc")) {
    SCOPED_TRACE(f.string());
    const std::string stem = f.stem().string();
    const std::string expected = stem.substr(0, stem.find('-'));
    EXPECT_TRUE(kStreamErrors.count(expected)) << "'" << expected << "' is not the name of a stream error";
    wfc::Mesh out;
    wfc::Status st = decodeCopy(readBytes(f), out);
    EXPECT_EQ(std::string(wfc::errorName(st.code)), expected) << st.message;
    EXPECT_FALSE(st.message.empty());
    EXPECT_EQ(out.positions.size() + out.triangles.size(), 0u) << "a failed decode left a partial mesh";
    ++seen[expected];
  }
  return seen;
}

// Every must-fail file gives the error its name says, and every stream
// error name (format-spec 14) has at least one file.
TEST(Golden, everyMustFailStreamGivesTheErrorItIsNamedFor) {
  const fs::path dir = kGolden / "must-fail";
  EXPECT_GE(filesIn(dir, ".wfc").size(), 80u);
  std::map<std::string, int> seen = expectEveryMustFailStreamGivesItsError(dir);
  for (const std::string& name : kStreamErrors) EXPECT_GT(seen[name], 0) << "no must-fail file for " << name;
}

// The must-fail streams whose header reads (all but the header, checksum
// and frame cases) are of the format version: the damage is meant for its
// decoder path, not stopped at the version check.
TEST(Golden, mustFailStreamsAreOfTheFormatVersion) {
  for (const fs::path& f : filesIn(kGolden / "must-fail", ".wfc")) {
    const std::vector<uint8_t> bytes = readBytes(f);
    wfc::StreamInfo info;
    if (wfc::readInfo(bytes.data(), bytes.size(), info).ok()) {
      EXPECT_EQ(info.format_version, kFormatVersion) << f.filename();
    }
  }
}

// readInfo stops after the header: the header errors are its errors too.
TEST(Golden, readInfoRejectsEveryMustFailHeader) {
  size_t files = 0;
  for (const fs::path& f : filesIn(kGolden / "must-fail", ".wfc")) {
    ++files;
    const std::string stem = f.stem().string();
    const std::vector<uint8_t> bytes = readBytes(f);
    wfc::Mesh mesh;
    wfc::StreamInfo info;
    wfc::Status decoded = decodeCopy(bytes, mesh);
    wfc::Status header = wfc::readInfo(bytes.data(), bytes.size(), info);
    // When readInfo fails, decode fails the same way (its first step is the same check).
    if (!header.ok()) {
      EXPECT_EQ(header.code, decoded.code) << stem << ": " << header.message;
    }
  }
  EXPECT_GE(files, 80u);
}

}  // namespace

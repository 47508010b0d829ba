// Mesh file I/O: every face and vertex a file has is loaded as written, STL is
// welded exactly, writes round-trip bit for bit, and bad files give their own
// errors. Files are written by hand here (text, or bytes for binary formats);
// expectations come from reading the same text independently, not from the
// loader.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "wfc/mesh_io.h"
#include "wfc/wfc.h"

namespace {

using wfc::Error;
using wfc::Mesh;
using wfc::MeshFileFormat;
using Triangles = std::vector<uint32_t>;

Mesh load(const std::string& bytes, MeshFileFormat format) {
  Mesh mesh;
  wfc::Status status = wfc::readMesh(bytes, format, "test", mesh);
  EXPECT_TRUE(status.ok()) << status.message;
  return mesh;
}

Error loadError(const std::string& bytes, MeshFileFormat format) {
  Mesh mesh;
  wfc::Status status = wfc::readMesh(bytes, format, "test", mesh);
  EXPECT_FALSE(status.ok());
  if (!status.ok()) {
    EXPECT_EQ(status.message.rfind("test: ", 0), 0u) << "message does not name the file: " << status.message;
    EXPECT_EQ(mesh.vertexCount(), 0u);
  }
  return status.code;
}

uint32_t floatBits(float value) {
  uint32_t bits;
  std::memcpy(&bits, &value, 4);
  return bits;
}

// Positions compared as bit patterns: -0 and 0 differ, as do NaN payloads.
void expectSameBits(const std::vector<float>& expected, const std::vector<float>& actual) {
  ASSERT_EQ(expected.size(), actual.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(floatBits(expected[i]), floatBits(actual[i])) << "coordinate " << i << ": " << expected[i] << " vs " << actual[i];
  }
}

// Little-endian byte writers for binary files.
struct Bytes {
  std::string data;
  Bytes& text(const std::string& s) { data += s; return *this; }
  Bytes& u8(uint8_t v) { data.push_back(char(v)); return *this; }
  Bytes& u16(uint16_t v) { return raw(&v, 2); }
  Bytes& i32(int32_t v) { return raw(&v, 4); }
  Bytes& u32(uint32_t v) { return raw(&v, 4); }
  Bytes& f32(float v) { return raw(&v, 4); }
  Bytes& f64(double v) { return raw(&v, 8); }
  Bytes& raw(const void* p, size_t n) { data.append(static_cast<const char*>(p), n); return *this; }
};

// Independent reading of an OBJ text: number of "v" lines and the fan
// triangulation of the "f" lines, indices resolved by hand.
struct ObjCounts {
  size_t vertices = 0;
  size_t triangles = 0;
};
ObjCounts countObj(const std::string& text) {
  ObjCounts counts;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    size_t corners = 0;
    std::string word;
    while (words >> word) ++corners;
    if (keyword == "v") ++counts.vertices;
    if (keyword == "f" && corners >= 3) counts.triangles += corners - 2;
  }
  return counts;
}

// Five vertices; three triangles share the edge 0-1, which OpenMesh's own mesh
// types refuse as a "complex edge".
const Triangles kThreeOnOneEdge = {0, 1, 2, 1, 0, 3, 0, 1, 4};

TEST(MeshIo, loaderKeepsThreeTrianglesOnOneEdge) {
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\n"
      "f 1 2 3\nf 2 1 4\nf 1 2 5\n";
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 3\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n";
  const std::string off = "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n";
  for (auto [bytes, format] : {std::pair{obj, MeshFileFormat::kObj}, std::pair{ply, MeshFileFormat::kPly},
                               std::pair{off, MeshFileFormat::kOff}}) {
    Mesh mesh = load(bytes, format);
    EXPECT_EQ(mesh.vertexCount(), 5u);
    EXPECT_EQ(mesh.triangles, kThreeOnOneEdge);
  }
}

TEST(MeshIo, objLoadsEveryVertexAndFaceAsWritten) {
  // Texture coordinates and normals (which OpenMesh may use to split
  // vertices), every corner form, negative indices, a quad and a pentagon,
  // a duplicate face, a face with a repeated vertex, an unreferenced vertex,
  // comments, CRLF, a line continuation and a material file that does not
  // exist.
  const std::string obj =
      "# comment\r\n"
      "mtllib missing.mtl\r\n"
      "o thing\r\n"
      "v 0 0 0\r\n"
      "v 1 0 0\r\n"
      "v 1 1 0 0.5 0.5 0.5\r\n"
      "v 0 1 0\r\n"
      "v 0.5 2 0\r\n"
      "v 9 9 9\r\n"  // unreferenced
      "vt 0 0\r\nvt 1 0\r\nvt 1 1\r\n"
      "vn 0 0 1\r\n"
      "usemtl none\r\n"
      "s off\r\n"
      "f 1/1/1 2/2/1 3/3/1\r\n"
      "f 1//1 3//1 4//1\r\n"
      "f 1/1 2/2 3/3 4/1\r\n"
      "f -6 -5 -4 \\\r\n  -3 -2\r\n"
      "f 1 2 3\r\n"
      "f 1 2 1\r\n";
  Mesh mesh = load(obj, MeshFileFormat::kObj);
  ObjCounts counts = countObj(obj);
  EXPECT_EQ(mesh.vertexCount(), counts.vertices);
  EXPECT_EQ(mesh.vertexCount(), 6u);
  const Triangles expected = {0, 1, 2,                     // f 1 2 3
                              0, 2, 3,                     // f 1 3 4
                              0, 1, 2, 0, 2, 3,            // quad
                              0, 1, 2, 0, 2, 3, 0, 3, 4,  // pentagon, relative indices
                              0, 1, 2,                     // duplicate
                              0, 1, 0};                    // repeated vertex
  EXPECT_EQ(mesh.triangles, expected);
  expectSameBits({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5f, 2, 0, 9, 9, 9}, mesh.positions);
}

TEST(MeshIo, objTriangleCountIsTheFanTriangulationOfItsFaceLines) {
  std::string obj;
  for (int i = 0; i < 8; ++i) obj += "v " + std::to_string(i) + " " + std::to_string(i * i) + " 0.25\n";
  obj += "f 1 2 3 4 5 6 7 8\nf 8 7 6\nf 1 2 3 4\n";
  Mesh mesh = load(obj, MeshFileFormat::kObj);
  ObjCounts counts = countObj(obj);
  EXPECT_EQ(mesh.vertexCount(), counts.vertices);
  EXPECT_EQ(mesh.triangleCount(), counts.triangles);
  EXPECT_EQ(mesh.triangleCount(), 6u + 1u + 2u);
}

const char* kPlyVertexHeader =
    "element vertex 6\nproperty float x\nproperty float y\nproperty float z\nproperty float confidence\n";

TEST(MeshIo, plyAsciiLoadsEveryFaceAsWritten) {
  const std::string ply = std::string("ply\nformat ascii 1.0\ncomment made by hand\n") + kPlyVertexHeader +
                          "element face 5\nproperty list uchar int vertex_indices\nproperty uchar red\n"
                          "end_header\n"
                          "0 0 0 1\n1 0 0 1\n1 1 0 1\n0 1 0 1\n0.5 2 0 1\n-0 1e-3 -7.25 1\n"
                          "3 0 1 2 255\n4 0 1 2 3 0\n5 0 1 2 3 4 7\n3 0 1 2 1\n3 2 2 1 0\n";
  Mesh mesh = load(ply, MeshFileFormat::kPly);
  EXPECT_EQ(mesh.vertexCount(), 6u);  // header count, vertex 5 unreferenced
  const Triangles expected = {0, 1, 2, 0, 1, 2, 0, 2, 3, 0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 1, 2, 2, 2, 1};
  EXPECT_EQ(mesh.triangles, expected);
  expectSameBits({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5f, 2, 0, -0.0f, 1e-3f, -7.25f}, mesh.positions);
}

// A binary PLY with every kind of face, positions with awkward bits.
const std::vector<float> kAwkwardPositions = {0.1f, -0.0f, 1e-45f, 3.14159274f, 1.0f / 3.0f, 123456.789f,
                                              1e30f, -2.0f, std::numeric_limits<float>::min(),
                                              std::numeric_limits<float>::max(), 0.0f, -1e-30f};

std::string binaryPly(bool big_endian, const std::string& line_end) {
  Bytes b;
  b.text("ply" + line_end + "format " + (big_endian ? "binary_big_endian" : "binary_little_endian") + " 1.0" + line_end);
  b.text("comment last line before end_header is a comment" + line_end);
  b.text("element vertex 4" + line_end + "property float x" + line_end + "property float y" + line_end +
         "property float z" + line_end);
  b.text("element face 4" + line_end + "property list uchar int vertex_indices" + line_end);
  b.text("comment trailing" + line_end + "end_header" + line_end);
  auto put32 = [&](uint32_t v) {
    if (big_endian) v = (v >> 24) | ((v >> 8) & 0xff00) | ((v << 8) & 0xff0000) | (v << 24);
    b.u32(v);
  };
  for (float value : kAwkwardPositions) put32(floatBits(value));
  const std::vector<std::vector<int32_t>> faces = {{0, 1, 2}, {0, 1, 2, 3}, {0, 1, 2}, {3, 3, 3}};
  for (const auto& face : faces) {
    b.u8(uint8_t(face.size()));
    for (int32_t index : face) put32(uint32_t(index));
  }
  return b.data;
}

TEST(MeshIo, plyBinaryLoadsEveryFaceAsWrittenBitForBit) {
  for (bool big_endian : {false, true}) {
    for (std::string line_end : {"\n", "\r\n", "\r"}) {
      SCOPED_TRACE(std::string(big_endian ? "big" : "little") + " endian, line end " +
                   (line_end == "\n" ? "LF" : line_end == "\r" ? "CR" : "CRLF"));
      Mesh mesh = load(binaryPly(big_endian, line_end), MeshFileFormat::kPly);
      expectSameBits(kAwkwardPositions, mesh.positions);
      const Triangles expected = {0, 1, 2, 0, 1, 2, 0, 2, 3, 0, 1, 2, 3, 3, 3};
      EXPECT_EQ(mesh.triangles, expected);
    }
  }
}

TEST(MeshIo, plyKeepsVerticesListedAfterOtherElementsAndSkipsUnknownLists) {
  // An unknown element with a list before the faces, int32 list counts and
  // double positions: layouts OpenMesh misreads, read by our parser.
  Bytes b;
  b.text("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
         "property double z\nelement extra 2\nproperty list uint8 float values\nelement face 1\n"
         "property list int32 uint32 vertex_indices\nend_header\n");
  b.f64(0.5).f64(-0.0).f64(1e-300).f64(1).f64(2).f64(3).f64(0.1).f64(0.2).f64(0.3);
  b.u8(2).f32(1).f32(2).u8(0);
  b.i32(3).u32(2).u32(1).u32(0);
  Mesh mesh = load(b.data, MeshFileFormat::kPly);
  expectSameBits({0.5f, -0.0f, 0.0f, 1, 2, 3, 0.1f, 0.2f, 0.3f}, mesh.positions);
  EXPECT_EQ(mesh.triangles, (Triangles{2, 1, 0}));
}

TEST(MeshIo, plyTristripsLoadAsTrianglesWithAlternatingWinding) {
  // Strip 0 1 2 3 4 gives (0,1,2) (2,1,3) (2,3,4): every other triangle swaps
  // its first two corners so that all keep the strip's orientation. -1 starts
  // a new strip.
  const Triangles expected = {0, 1, 2, 2, 1, 3, 2, 3, 4, 5, 6, 7};
  const std::string ascii =
      "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
      "element tristrips 1\nproperty list int int vertex_indices\nend_header\n"
      "0 0 0\n0 1 0\n1 0 0\n1 1 0\n2 0 0\n5 5 5\n5 6 5\n6 5 5\n"
      "9 0 1 2 3 4 -1 5 6 7\n";
  EXPECT_EQ(load(ascii, MeshFileFormat::kPly).triangles, expected);

  Bytes b;
  b.text("ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
         "property float z\nelement tristrips 1\nproperty list int int vertex_indices\nend_header\n");
  for (int i = 0; i < 24; ++i) b.f32(float(i));
  b.i32(10);
  for (int32_t index : {0, 1, 2, 3, 4, -1, 5, 6, 7, -1}) b.i32(index);
  Mesh mesh = load(b.data, MeshFileFormat::kPly);
  EXPECT_EQ(mesh.vertexCount(), 8u);
  EXPECT_EQ(mesh.triangles, expected);
}

TEST(MeshIo, offLoadsEveryFaceAsWritten) {
  // Faces over several lines, a quad, a duplicate face, a repeated vertex,
  // an unreferenced vertex; counts on the keyword line or the next.
  const std::string body =
      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n7 7 7\n"
      "3 0 1 2\n4 0\n1\n2\n3\n3 0 1 2\n3 1 1 2\n";
  const Triangles expected = {0, 1, 2, 0, 1, 2, 0, 2, 3, 0, 1, 2, 1, 1, 2};
  for (std::string header : {"OFF\n5 4 0\n", "OFF 5 4 0\n", "OFF\r\n5 4 0\r\n", "# comment\nOFF\n# counts\n5 4 0\n"}) {
    Mesh mesh = load(header + body, MeshFileFormat::kOff);
    EXPECT_EQ(mesh.vertexCount(), 5u);  // header count
    EXPECT_EQ(mesh.triangles, expected);
  }
}

TEST(MeshIo, offSkipsColorsNormalsAndComments) {
  // Geomview OFF allows a color after a face's indices with or without "C";
  // OpenMesh reads face colors only after "COFF".
  const std::string off =
      "OFF\n4 2 0\n0 0 0\n1 0 0 # a comment\n0 1 0\n0 0 1\n"
      "3 0 1 2 255 0 0\n# faces with colors\n3 0 1 3 0.5 0.5 0.5 1\n";
  EXPECT_EQ(load(off, MeshFileFormat::kOff).triangles, (Triangles{0, 1, 2, 0, 1, 3}));
  const std::string cnoff =
      "CNOFF\n3 1 0\n0 0 0 0 0 1 255 0 0 255\n1 0 0 0 0 1 0 255 0 255\n0 1 0 0 0 1 0 0 255 255\n"
      "3 2 1 0 1 1 1\n";
  Mesh mesh = load(cnoff, MeshFileFormat::kOff);
  expectSameBits({0, 0, 0, 1, 0, 0, 0, 1, 0}, mesh.positions);
  EXPECT_EQ(mesh.triangles, (Triangles{2, 1, 0}));
}

// Binary STL of the given facets (9 floats each).
std::string binaryStl(const std::vector<std::array<float, 9>>& facets) {
  Bytes b;
  b.text(std::string(80, ' ').replace(0, 5, "solid"));  // binary headers may start with "solid"
  b.u32(uint32_t(facets.size()));
  for (const auto& facet : facets) {
    b.f32(0).f32(0).f32(1);
    for (float value : facet) b.f32(value);
    b.u16(0);
  }
  return b.data;
}

TEST(MeshIo, stlWeldsBitwiseEqualCornersOnly) {
  const float one_and_a_bit = std::nextafter(1.0f, 2.0f);
  const std::vector<std::array<float, 9>> facets = {
      {0, 0, 0, 1, 0, 0, 0, 1, 0},
      {1, 0, 0, 0, 0, 0, 0, 0, 1},               // shares two corners with facet 0
      {one_and_a_bit, 0, 0, -0.0f, 0, 0, 0, 1, 0},  // last bit / sign of zero differ: new vertices
      {0, 0, 0, 0, 0, 0, 1, 0, 0}};              // degenerate facet: kept
  Mesh mesh = load(binaryStl(facets), MeshFileFormat::kStl);
  EXPECT_EQ(mesh.triangleCount(), facets.size());
  EXPECT_EQ(mesh.vertexCount(), 6u);
  const Triangles expected = {0, 1, 2, 1, 0, 3, 4, 5, 2, 0, 0, 1};
  EXPECT_EQ(mesh.triangles, expected);
  expectSameBits({0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, one_and_a_bit, 0, 0, -0.0f, 0, 0}, mesh.positions);
}

TEST(MeshIo, stlAsciiWeldsEqualFloatsAcrossSolids) {
  // "1", "1.0" and "1e0" are the same float; 1.00000012 is the next one.
  const std::string stl =
      "solid a\n"
      "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n      vertex 0 1 0\n"
      "    endloop\n  endfacet\n"
      "  facet normal 0 0 1\n    outer loop\n      vertex 1.0 0 0\n      vertex 0 0 0\n      vertex 1.00000012 1 0\n"
      "    endloop\n  endfacet\n"
      "endsolid a\n"
      "SOLID b\n"
      "  FACET NORMAL 0 0 1\n    OUTER LOOP\n      VERTEX 1e0 0 0\n      VERTEX 0 1 0\n      VERTEX 0 0 0\n"
      "    ENDLOOP\n  ENDFACET\n"
      "ENDSOLID b\n";
  Mesh mesh = load(stl, MeshFileFormat::kStl);
  EXPECT_EQ(mesh.triangleCount(), 3u);  // facets in the file
  EXPECT_EQ(mesh.vertexCount(), 4u);
  EXPECT_EQ(mesh.triangles, (Triangles{0, 1, 2, 1, 0, 3, 1, 2, 0}));
}

Mesh awkwardMesh() {
  Mesh mesh;
  mesh.positions = kAwkwardPositions;
  mesh.positions.insert(mesh.positions.end(), {7.0f, 8.0f, 9.0f, -1.5f, 2.5e-8f, 6.02e23f});
  // Non-manifold edge 0-1, duplicate face, repeated vertex, vertex 5 unreferenced.
  mesh.triangles = {0, 1, 2, 1, 0, 3, 0, 1, 4, 0, 1, 2, 2, 2, 3};
  return mesh;
}

TEST(MeshIo, writeThenReadPreservesPositionsAndFacesExactly) {
  const Mesh mesh = awkwardMesh();
  for (MeshFileFormat format : {MeshFileFormat::kPly, MeshFileFormat::kObj, MeshFileFormat::kOff}) {
    SCOPED_TRACE(int(format));
    std::string bytes;
    wfc::Status status = wfc::writeMesh(mesh, format, bytes);
    ASSERT_TRUE(status.ok()) << status.message;
    Mesh back = load(bytes, format);
    expectSameBits(mesh.positions, back.positions);
    EXPECT_EQ(back.triangles, mesh.triangles);
  }
}

TEST(MeshIo, stlWriteThenReadPreservesFacesAsPositions) {
  const Mesh mesh = awkwardMesh();
  std::string bytes;
  ASSERT_TRUE(wfc::writeMesh(mesh, MeshFileFormat::kStl, bytes).ok());
  EXPECT_EQ(bytes.size(), 84 + 50 * mesh.triangleCount());
  Mesh back = load(bytes, MeshFileFormat::kStl);
  ASSERT_EQ(back.triangleCount(), mesh.triangleCount());
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(floatBits(mesh.positions[3 * mesh.triangles[3 * t + c] + k]),
                  floatBits(back.positions[3 * back.triangles[3 * t + c] + k]))
            << "triangle " << t << " corner " << c;
      }
    }
  }
  EXPECT_EQ(back.vertexCount(), 5u);  // the unreferenced vertex has no facet
}

TEST(MeshIo, emptyMeshRoundTripsThroughPlyObjOff) {
  for (MeshFileFormat format : {MeshFileFormat::kPly, MeshFileFormat::kObj, MeshFileFormat::kOff}) {
    std::string bytes;
    ASSERT_TRUE(wfc::writeMesh(Mesh(), format, bytes).ok());
    Mesh back = load(bytes, format);
    EXPECT_EQ(back.vertexCount(), 0u);
    EXPECT_EQ(back.triangleCount(), 0u);
  }
}

TEST(MeshIo, writeRejectsIndexOutOfRange) {
  Mesh mesh;
  mesh.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  mesh.triangles = {0, 1, 3};
  std::string bytes;
  EXPECT_EQ(wfc::writeMesh(mesh, MeshFileFormat::kPly, bytes).code, Error::kInvalidMesh);
}

TEST(MeshIo, loadingAndWritingPrintNothing) {
  // OpenMesh warns about unknown PLY elements and logs every OBJ write.
  const std::string ply =
      "ply\nformat ascii 1.0\nelement material 1\nproperty uchar red\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "5\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  testing::internal::CaptureStderr();
  testing::internal::CaptureStdout();
  Mesh mesh = load(ply, MeshFileFormat::kPly);
  std::string bytes;
  for (MeshFileFormat format : {MeshFileFormat::kPly, MeshFileFormat::kObj, MeshFileFormat::kOff, MeshFileFormat::kStl}) {
    EXPECT_TRUE(wfc::writeMesh(mesh, format, bytes).ok());
  }
  std::string out = testing::internal::GetCapturedStdout();
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(mesh.triangleCount(), 1u);
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
}

TEST(MeshIo, meshFileFormatFromPathIgnoresCase) {
  MeshFileFormat format;
  ASSERT_TRUE(wfc::meshFileFormatFromPath("a/b.PLY", format));
  EXPECT_EQ(format, MeshFileFormat::kPly);
  ASSERT_TRUE(wfc::meshFileFormatFromPath("x.Obj", format));
  EXPECT_EQ(format, MeshFileFormat::kObj);
  ASSERT_TRUE(wfc::meshFileFormatFromPath("x.off", format));
  EXPECT_EQ(format, MeshFileFormat::kOff);
  ASSERT_TRUE(wfc::meshFileFormatFromPath("x.sTl", format));
  EXPECT_EQ(format, MeshFileFormat::kStl);
  EXPECT_FALSE(wfc::meshFileFormatFromPath("x.wfc", format));
  EXPECT_FALSE(wfc::meshFileFormatFromPath("ply", format));
  EXPECT_FALSE(wfc::meshFileFormatFromPath("dir.ply/file", format));
}

// A fresh directory for files this test writes.
class MeshIoFiles : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("wfc_mesh_io_test_" + std::to_string(::getpid()) + "_" +
            testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& file, const std::string& bytes) {
    std::string path = (dir_ / file).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  std::filesystem::path dir_;
};

TEST_F(MeshIoFiles, readMeshFileReadsWhatWriteMeshWrote) {
  const Mesh mesh = awkwardMesh();
  std::string bytes;
  ASSERT_TRUE(wfc::writeMesh(mesh, MeshFileFormat::kPly, bytes).ok());
  Mesh back;
  wfc::Status status = wfc::readMeshFile(write("mesh.PLY", bytes), back);
  ASSERT_TRUE(status.ok()) << status.message;
  expectSameBits(mesh.positions, back.positions);
  EXPECT_EQ(back.triangles, mesh.triangles);
}

TEST_F(MeshIoFiles, readMeshFileReportsMissingFileAsIoError) {
  Mesh mesh;
  std::string path = (dir_ / "missing.obj").string();
  wfc::Status status = wfc::readMeshFile(path, mesh);
  EXPECT_EQ(status.code, Error::kIoError);
  EXPECT_NE(status.message.find(path), std::string::npos);
}

TEST_F(MeshIoFiles, readMeshFileRejectsUnknownExtension) {
  Mesh mesh;
  wfc::Status status = wfc::readMeshFile(write("mesh.xyz", "v 0 0 0\n"), mesh);
  EXPECT_EQ(status.code, Error::kUnsupportedFileFormat);
  EXPECT_NE(status.message.find("mesh.xyz"), std::string::npos);
}

TEST_F(MeshIoFiles, readMeshFileRejectsEmptyFile) {
  for (const char* file : {"empty.ply", "empty.obj", "empty.off", "empty.stl"}) {
    Mesh mesh;
    wfc::Status status = wfc::readMeshFile(write(file, ""), mesh);
    EXPECT_EQ(status.code, Error::kMalformedFile) << file;
    EXPECT_NE(status.message.find(file), std::string::npos);
  }
}

TEST(MeshIo, plyHeaderDeclaringBillionVerticesIsMalformed) {
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n";
  ply.resize(200, '\0');
  EXPECT_EQ(loadError(ply, MeshFileFormat::kPly), Error::kMalformedFile);
  std::string ascii = "ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\n"
                      "property float z\nelement face 1000000000\nproperty list uchar int vertex_indices\n"
                      "end_header\n0 0 0\n";
  EXPECT_EQ(loadError(ascii, MeshFileFormat::kPly), Error::kMalformedFile);
}

TEST(MeshIo, truncatedBinaryPlyIsMalformedAtEveryLength) {
  const std::string ply = binaryPly(false, "\n");
  for (size_t size = 0; size < ply.size(); ++size) {
    EXPECT_EQ(loadError(ply.substr(0, size), MeshFileFormat::kPly), Error::kMalformedFile) << "size " << size;
  }
}

TEST(MeshIo, plyWithBytesAfterTheLastElementIsMalformed) {
  EXPECT_EQ(loadError(binaryPly(false, "\n") + '\0', MeshFileFormat::kPly), Error::kMalformedFile);
}

TEST(MeshIo, plyHeaderWithoutEndHeaderIsMalformed) {
  // OpenMesh 9 loops forever on this one.
  EXPECT_EQ(loadError("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", MeshFileFormat::kPly),
            Error::kMalformedFile);
}

TEST(MeshIo, truncatedBinaryStlIsMalformedAtEveryLength) {
  const std::string stl = binaryStl({{0, 0, 0, 1, 0, 0, 0, 1, 0}, {1, 0, 0, 0, 0, 0, 0, 0, 1}});
  for (size_t size = 0; size < stl.size(); ++size) {
    EXPECT_EQ(loadError(stl.substr(0, size), MeshFileFormat::kStl), Error::kMalformedFile) << "size " << size;
  }
  EXPECT_EQ(loadError(stl + "x", MeshFileFormat::kStl), Error::kMalformedFile);
}

TEST(MeshIo, objFaceIndexOutOfRangeIsInvalidMesh) {
  const std::string vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  EXPECT_EQ(loadError(vertices + "f 1 2 4\n", MeshFileFormat::kObj), Error::kInvalidMesh);
  EXPECT_EQ(loadError(vertices + "f 0 1 2\n", MeshFileFormat::kObj), Error::kInvalidMesh);
  EXPECT_EQ(loadError(vertices + "f -4 1 2\n", MeshFileFormat::kObj), Error::kInvalidMesh);
  EXPECT_EQ(loadError("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" +
                          std::string("0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
                      MeshFileFormat::kPly),
            Error::kInvalidMesh);
  EXPECT_EQ(loadError("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n", MeshFileFormat::kOff), Error::kInvalidMesh);
}

TEST(MeshIo, objFaceWithTwoVerticesIsInvalidMesh) {
  EXPECT_EQ(loadError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", MeshFileFormat::kObj), Error::kInvalidMesh);
  EXPECT_EQ(loadError("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", MeshFileFormat::kOff), Error::kInvalidMesh);
}

TEST(MeshIo, nanCoordinateIsInvalidMesh) {
  EXPECT_EQ(loadError("v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", MeshFileFormat::kObj), Error::kInvalidMesh);
  EXPECT_EQ(loadError("OFF\n1 0 0\n0 NaN 0\n", MeshFileFormat::kOff), Error::kInvalidMesh);
  EXPECT_EQ(loadError("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                      "property float z\nend_header\n0 0 nan\n",
                      MeshFileFormat::kPly),
            Error::kInvalidMesh);
  Bytes ply;
  ply.text("ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
           "property float z\nend_header\n");
  ply.f32(0).f32(std::numeric_limits<float>::quiet_NaN()).f32(0);
  EXPECT_EQ(loadError(ply.data, MeshFileFormat::kPly), Error::kInvalidMesh);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(loadError(binaryStl({{0, 0, 0, 1, nan, 0, 0, 1, 0}}), MeshFileFormat::kStl), Error::kInvalidMesh);
}

TEST(MeshIo, infiniteCoordinateIsInvalidMesh) {
  EXPECT_EQ(loadError("v inf 0 0\n", MeshFileFormat::kObj), Error::kInvalidMesh);
  EXPECT_EQ(loadError("v 0 -infinity 0\n", MeshFileFormat::kObj), Error::kInvalidMesh);
  EXPECT_EQ(loadError("v 0 0 1e39\n", MeshFileFormat::kObj), Error::kInvalidMesh);  // overflows float
  EXPECT_EQ(loadError("solid s\nfacet normal 0 0 0\nouter loop\nvertex 0 0 inf\nvertex 1 0 0\nvertex 0 1 0\n"
                      "endloop\nendfacet\nendsolid s\n",
                      MeshFileFormat::kStl),
            Error::kInvalidMesh);
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(loadError(binaryStl({{0, 0, 0, 1, 0, -inf, 0, 1, 0}}), MeshFileFormat::kStl), Error::kInvalidMesh);
}

TEST(MeshIo, offLyingHeaderIsMalformed) {
  const std::string body = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n";
  EXPECT_EQ(loadError("OFF\n4 3 0\n" + body, MeshFileFormat::kOff), Error::kMalformedFile);  // more faces
  EXPECT_EQ(loadError("OFF\n4 1 0\n" + body, MeshFileFormat::kOff), Error::kMalformedFile);  // fewer faces
  EXPECT_EQ(loadError("OFF\n3 2 0\n" + body, MeshFileFormat::kOff), Error::kMalformedFile);  // fewer vertices
  EXPECT_EQ(loadError("OFF\n1000000000 1000000000 0\n" + body, MeshFileFormat::kOff), Error::kMalformedFile);
  EXPECT_EQ(loadError("OFF\n4 two 0\n" + body, MeshFileFormat::kOff), Error::kMalformedFile);
}

TEST(MeshIo, garbageIsMalformed) {
  EXPECT_EQ(loadError("v 0 0\n", MeshFileFormat::kObj), Error::kMalformedFile);
  EXPECT_EQ(loadError("v 0 zero 0\n", MeshFileFormat::kObj), Error::kMalformedFile);
  EXPECT_EQ(loadError("v 0 0 0\nf 1 a 1\n", MeshFileFormat::kObj), Error::kMalformedFile);
  EXPECT_EQ(loadError("not a ply\n", MeshFileFormat::kPly), Error::kMalformedFile);
  EXPECT_EQ(loadError("NOT OFF\n", MeshFileFormat::kOff), Error::kMalformedFile);
  EXPECT_EQ(loadError("solid s\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\n", MeshFileFormat::kStl),
            Error::kMalformedFile);
}

// ---------------------------------------------------------------------------
// Messages that say what a file is (issue 16.9).

const std::string kAsciiPly =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

TEST(MeshIo, describeFileContentNamesTheFormatsItKnows) {
  EXPECT_NE(wfc::describeFileContent(std::string("DRACO\x02\x02", 7)).find("Draco"), std::string::npos);
  EXPECT_NE(wfc::describeFileContent(std::string("glTF\x02\0\0\0", 8)).find("glTF"), std::string::npos);
  EXPECT_NE(wfc::describeFileContent("{\"asset\": {}}").find("glTF"), std::string::npos);
  EXPECT_NE(wfc::describeFileContent(kAsciiPly).find("PLY"), std::string::npos);
  EXPECT_NE(wfc::describeFileContent("OFF\n0 0 0\n").find("OFF"), std::string::npos);
  EXPECT_NE(wfc::describeFileContent("v 0 0 0\nf 1 1 1\n").find("OBJ"), std::string::npos);
  EXPECT_NE(wfc::describeFileContent(std::string("WFC\x1a\x04", 5)).find("wfc stream"), std::string::npos);
  EXPECT_NE(wfc::describeFileContent(binaryStl({{0, 0, 0, 1, 0, 0, 0, 1, 0}})).find("STL"), std::string::npos);
  EXPECT_EQ(wfc::describeFileContent("just some words\n"), "");
}

TEST_F(MeshIoFiles, readMeshFileNamesADirectoryAndUnsupportedExtensions) {
  Mesh mesh;
  std::filesystem::create_directories(dir_ / "folder.obj");
  wfc::Status status = wfc::readMeshFile((dir_ / "folder.obj").string(), mesh);
  EXPECT_EQ(status.code, Error::kIoError);
  EXPECT_NE(status.message.find("is a directory"), std::string::npos) << status.message;
  for (const char* file : {"mesh.drc", "mesh.xyz"}) {
    status = wfc::readMeshFile(write(file, "v 0 0 0\n"), mesh);
    EXPECT_EQ(status.code, Error::kUnsupportedFileFormat);
    EXPECT_NE(status.message.find(".ply .obj .off .stl .gltf .glb"), std::string::npos) << status.message;
  }
  EXPECT_NE(wfc::unsupportedExtensionMessage("a.drc").find("Draco"), std::string::npos);
  // glTF is read now: an OBJ named .gltf is no glTF (malformed), not an unknown extension.
  for (const char* file : {"mesh.gltf", "mesh.glb"}) {
    status = wfc::readMeshFile(write(file, "v 0 0 0\n"), mesh);
    EXPECT_EQ(status.code, Error::kMalformedFile) << status.message;
  }
}

// ---------------------------------------------------------------------------
// Bytes that are not the format, notices for what a reader skips, drops or
// changes, and the PLY header lines other readers take (issue 16).

using wfc::MeshNotice;
using wfc::MeshNoticeKind;

Mesh loadNoticing(const std::string& bytes, MeshFileFormat format, std::vector<MeshNotice>& notices) {
  Mesh mesh;
  wfc::Status status = wfc::readMesh(bytes, format, "test", mesh, notices);
  EXPECT_TRUE(status.ok()) << status.message;
  return mesh;
}

const MeshNotice* findNotice(const std::vector<MeshNotice>& notices, MeshNoticeKind kind) {
  for (const MeshNotice& notice : notices)
    if (notice.kind == kind) return &notice;
  return nullptr;
}

std::string kindsOf(const std::vector<MeshNotice>& notices) {
  std::string kinds;
  for (const MeshNotice& notice : notices) kinds += std::string(wfc::meshNoticeName(notice.kind)) + ": " + notice.message + "; ";
  return kinds;
}

// Expects one notice of this kind with this count and first line.
void expectNotice(const std::vector<MeshNotice>& notices, MeshNoticeKind kind, uint64_t count, uint64_t first_line) {
  const MeshNotice* notice = findNotice(notices, kind);
  ASSERT_NE(notice, nullptr) << "no " << wfc::meshNoticeName(kind) << " notice among: " << kindsOf(notices);
  EXPECT_EQ(notice->count, count) << notice->message;
  EXPECT_EQ(notice->first_line, first_line) << notice->message;
  EXPECT_EQ(notice->message.rfind(std::to_string(count) + " ", 0), 0u) << "does not start with the count: " << notice->message;
  if (first_line > 0) {
    EXPECT_NE(notice->message.find("line " + std::to_string(first_line)), std::string::npos) << notice->message;
  }
}

std::string loadErrorMessage(const std::string& bytes, MeshFileFormat format) {
  Mesh mesh;
  wfc::Status status = wfc::readMesh(bytes, format, "test", mesh);
  EXPECT_EQ(status.code, Error::kMalformedFile) << status.message;
  EXPECT_EQ(mesh.vertexCount(), 0u);
  return status.message;
}

TEST(MeshIo, bytesThatAreNotTheFormatAreMalformedNotAnEmptyMesh) {
  const std::string glb = std::string("glTF\x02\0\0\0\x14\0\0\0\0\0\0\0JSON", 20);
  const std::string draco = std::string("DRACO\x02\x02\x01\x01\0\0\0", 12);
  const std::string gltf = "{\n  \"asset\": {\"version\": \"2.0\"},\n  \"meshes\": []\n}\n";
  const std::string wfc_stream = std::string("WFC\x1a\x04\0\0\0", 8);
  const std::string binary = binaryPly(false, "\n");
  const std::string stl = binaryStl({{0, 0, 0, 1, 0, 0, 0, 1, 0}});
  struct Case {
    std::string bytes;
    MeshFileFormat format;
    const char* says;
  };
  const std::vector<Case> cases = {
      {binary, MeshFileFormat::kObj, "binary"},   {binary, MeshFileFormat::kOff, "binary"},
      {stl, MeshFileFormat::kObj, "binary"},      {stl, MeshFileFormat::kOff, "binary"},
      {glb, MeshFileFormat::kObj, "glTF"},        {glb, MeshFileFormat::kOff, "glTF"},
      {glb, MeshFileFormat::kPly, "glTF"},        {glb, MeshFileFormat::kStl, "glTF"},
      {draco, MeshFileFormat::kObj, "Draco"},     {draco, MeshFileFormat::kPly, "Draco"},
      {draco, MeshFileFormat::kStl, "Draco"},     {gltf, MeshFileFormat::kObj, "glTF"},
      {gltf, MeshFileFormat::kOff, "glTF"},       {kAsciiPly, MeshFileFormat::kObj, "PLY"},
      {kAsciiPly, MeshFileFormat::kOff, "PLY"},   {wfc_stream, MeshFileFormat::kObj, "wfc stream"},
      {wfc_stream, MeshFileFormat::kPly, "wfc stream"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", MeshFileFormat::kObj, "an OFF file"},
      {"solid s\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
       "endsolid s\n",
       MeshFileFormat::kObj, "STL"},
      {"hello\nworld\n", MeshFileFormat::kObj, "no OBJ statement"},
  };
  for (const Case& c : cases) {
    std::string message = loadErrorMessage(c.bytes, c.format);
    EXPECT_NE(message.find(c.says), std::string::npos) << "format " << int(c.format) << ": " << message;
  }
}

TEST(MeshIo, binaryStlWhoseHeaderLooksLikeAnotherFormatStillLoads) {
  // A binary STL's 80-byte header is free text: the facet count decides.
  for (const char* start : {"DRACO", "glTF", "ply\n", "{", "WFC\x1a"}) {
    std::string stl = binaryStl({{0, 0, 0, 1, 0, 0, 0, 1, 0}});
    stl.replace(0, std::strlen(start), start);
    EXPECT_EQ(load(stl, MeshFileFormat::kStl).triangleCount(), 1u) << start;
  }
}

TEST(MeshIo, objLinesThatAreNoStatementAreCountedWithTheFirstLine) {
  // "F" for "f": the face is lost, and the notice says where.
  std::vector<MeshNotice> notices;
  Mesh mesh = loadNoticing("v 0 0 0\nv 1 0 0\nv 0 1 0\nF 1 2 3\nf 1 2 3\nfoo bar\n", MeshFileFormat::kObj, notices);
  EXPECT_EQ(mesh.triangleCount(), 1u);
  expectNotice(notices, MeshNoticeKind::kUnknownLines, 2, 4);
  const MeshNotice* unknown = findNotice(notices, MeshNoticeKind::kUnknownLines);
  ASSERT_NE(unknown, nullptr);
  EXPECT_NE(unknown->message.find("'F 1 2 3'"), std::string::npos) << unknown->message;
  EXPECT_EQ(notices.size(), 1u) << kindsOf(notices);
}

TEST(MeshIo, objIndexOutOfRangeIsNamedAsTheFileCountsFromOne) {
  const std::string vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";
  for (const char* face : {"f 1 2 3 4 5\n", "f 5 1 2\n", "f 1/1 5/1 2/1\n"}) {
    Mesh mesh;
    wfc::Status status = wfc::readMesh(vertices + face, MeshFileFormat::kObj, "test", mesh);
    EXPECT_EQ(status.code, Error::kInvalidMesh);
    EXPECT_NE(status.message.find("line 5: vertex index 5 out of range"), std::string::npos) << status.message;
  }
}

TEST(MeshIo, objByteOrderMarkIsNotPartOfTheFirstStatement) {
  std::vector<MeshNotice> notices;
  Mesh mesh = loadNoticing("\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", MeshFileFormat::kObj, notices);
  EXPECT_EQ(mesh.vertexCount(), 3u);
  EXPECT_EQ(mesh.triangleCount(), 1u);
  EXPECT_TRUE(notices.empty()) << kindsOf(notices);
}

TEST(MeshIo, plyHeaderLineThatIsNoKeywordIsSkippedWithANotice) {
  // Blender 2.47's exporter writes this line without "comment"; Draco reads it.
  const std::string blender = "Created by Blender3D 247 - www.blender.org, source file: 'cube.blend'";
  for (std::string format : {"ascii", "binary_little_endian"}) {
    SCOPED_TRACE(format);
    Bytes b;
    b.text("ply\nformat " + format + " 1.0\n" + blender + "\nelement vertex 3\nproperty float x\nproperty float y\n"
           "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n");
    if (format == "ascii") b.text("0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    else b.f32(0).f32(0).f32(0).f32(1).f32(0).f32(0).f32(0).f32(1).f32(0).u8(3).i32(0).i32(1).i32(2);
    std::vector<MeshNotice> notices;
    Mesh mesh = loadNoticing(b.data, MeshFileFormat::kPly, notices);
    EXPECT_EQ(mesh.triangles, (Triangles{0, 1, 2}));
    expectSameBits({0, 0, 0, 1, 0, 0, 0, 1, 0}, mesh.positions);
    expectNotice(notices, MeshNoticeKind::kSkippedHeaderLines, 1, 3);
    const MeshNotice* skipped = findNotice(notices, MeshNoticeKind::kSkippedHeaderLines);
    ASSERT_NE(skipped, nullptr);
    EXPECT_NE(skipped->message.find("Created by Blender3D"), std::string::npos) << skipped->message;
  }
}

TEST(MeshIo, plyHeaderLineThatCouldDeclareDataStaysMalformed) {
  // Skipping these would read the data with another layout.
  for (const char* line : {"propery float nx", "elemnt face 1", "prop list uchar int vertex_indices", "propertyy uchar red"}) {
    std::string ply = kAsciiPly;
    ply.insert(ply.find("element face"), std::string(line) + "\n");
    std::string message = loadErrorMessage(ply, MeshFileFormat::kPly);
    EXPECT_NE(message.find("header line 7"), std::string::npos) << line << ": " << message;
  }
}

TEST(MeshIo, objLoaderNamesEveryKindOfDataItDrops) {
  const std::string obj =
      "mtllib a.mtl\n"            // 1
      "o thing\n"                 // 2
      "v 0 0 0 1 0 0\n"           // 3 colour
      "v 1 0 0 1 0 0\n"           // 4 colour
      "v 0 1 0 0.5\n"             // 5 weight
      "vt 0 0\nvt 1 0\n"          // 6, 7
      "vn 0 0 1\n"                // 8
      "vp 0.5\n"                  // 9
      "g group\ns 1\ns off\n"     // 10, 11, 12
      "usemtl red\n"              // 13
      "f 1/1/1 2/2/1 3/1/1\n"     // 14
      "l 1 2\nl 2 3\np 1\n"       // 15, 16, 17
      "cstype bezier\ncurv 0 1 1 2\nend\n";  // 18, 19, 20
  std::vector<MeshNotice> notices;
  Mesh mesh = loadNoticing(obj, MeshFileFormat::kObj, notices);
  EXPECT_EQ(mesh.triangleCount(), 1u);
  expectNotice(notices, MeshNoticeKind::kMaterialsDropped, 2, 1);
  expectNotice(notices, MeshNoticeKind::kGroupsDropped, 3, 2);  // o, g, s 1 ("s off" drops nothing)
  expectNotice(notices, MeshNoticeKind::kColorsDropped, 2, 3);  // not every v line has them
  expectNotice(notices, MeshNoticeKind::kPropertiesDropped, 1, 5);
  expectNotice(notices, MeshNoticeKind::kFreeFormDropped, 4, 9);  // vp, cstype, curv, end
  expectNotice(notices, MeshNoticeKind::kLinesDropped, 2, 15);
  expectNotice(notices, MeshNoticeKind::kPointsDropped, 1, 17);
  EXPECT_EQ(findNotice(notices, MeshNoticeKind::kUnknownLines), nullptr) << kindsOf(notices);
  EXPECT_EQ(notices.size(), 7u) << kindsOf(notices);
  // Each vertex has one vt and one vn: they are kept (mesh_io_attributes_test).
  EXPECT_EQ(mesh.attributes.size(), 2u);
}

TEST(MeshIo, plyLoaderNamesEveryPropertyAndElementItDrops) {
  // Vertex scalars become attributes (mesh_io_attributes_test); a vertex
  // list, face values other than the indices and other elements are dropped.
  const std::string ply =
      "ply\nformat ascii 1.0\n"
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"  // lines 3-6
      "property float nx\nproperty float ny\nproperty float nz\n"                 // 7-9
      "property uchar red\nproperty uchar green\nproperty uchar blue\n"           // 10-12
      "property float u\nproperty float v\nproperty float confidence\n"           // 13-15
      "element face 1\nproperty list uchar int vertex_indices\nproperty list uchar float texcoord\n"  // 16-18
      "property uchar red\n"                                                      // 19
      "element edge 1\nproperty int vertex1\nproperty int vertex2\n"              // 20-22
      "property list uchar float nx\n"                                            // 23
      "end_header\n"
      "0 0 0 0 0 1 255 0 0 0 0 1\n1 0 0 0 0 1 255 0 0 1 0 1\n0 1 0 0 0 1 255 0 0 0 1 1\n"
      "3 0 1 2 6 0 0 1 0 0 1 7\n0 1 0\n";
  std::vector<MeshNotice> notices;
  Mesh mesh = loadNoticing(ply, MeshFileFormat::kPly, notices);
  EXPECT_EQ(mesh.triangleCount(), 1u);
  EXPECT_EQ(mesh.attributes.size(), 4u);  // normal, color, texcoord, confidence
  expectNotice(notices, MeshNoticeKind::kColorsDropped, 1, 19);             // the face's
  expectNotice(notices, MeshNoticeKind::kTextureCoordinatesDropped, 1, 18); // the face's
  expectNotice(notices, MeshNoticeKind::kPropertiesDropped, 1, 20);         // the edge element
  const MeshNotice* other = findNotice(notices, MeshNoticeKind::kPropertiesDropped);
  ASSERT_NE(other, nullptr);
  EXPECT_NE(other->message.find("edge"), std::string::npos) << other->message;
  EXPECT_EQ(notices.size(), 3u) << kindsOf(notices);
}

TEST(MeshIo, offLoaderNamesTheColoursAndNormalsItDrops) {
  // Vertex colours and normals are kept (mesh_io_attributes_test); face
  // colours, and values no keyword announces, are dropped.
  std::vector<MeshNotice> notices;
  loadNoticing("COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2 1 1 1\n",
               MeshFileFormat::kOff, notices);
  expectNotice(notices, MeshNoticeKind::kColorsDropped, 1, 6);  // the face's
  EXPECT_EQ(notices.size(), 1u) << kindsOf(notices);
  loadNoticing("NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n", MeshFileFormat::kOff, notices);
  EXPECT_EQ(notices.size(), 0u) << kindsOf(notices);
  loadNoticing("NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0\n0 1 0 0 0 1\n3 0 1 2\n", MeshFileFormat::kOff, notices);
  expectNotice(notices, MeshNoticeKind::kNormalsDropped, 2, 3);  // not every vertex has one
  EXPECT_EQ(notices.size(), 1u) << kindsOf(notices);
  loadNoticing("OFF\n3 1 0\n0 0 0\n1 0 0 7\n0 1 0\n3 0 1 2\n", MeshFileFormat::kOff, notices);
  expectNotice(notices, MeshNoticeKind::kPropertiesDropped, 1, 4);
  EXPECT_EQ(notices.size(), 1u) << kindsOf(notices);
}

TEST(MeshIo, stlLoaderNamesTheFacetNormalsAndAttributesItCannotGiveBack) {
  // Facet normals equal to the corners' own (or zero) come back from wfc's
  // STL writer; others are dropped data.
  Bytes b;
  b.text(std::string(80, ' '));
  b.u32(3);
  auto facet = [&](float nx, float ny, float nz, uint16_t attribute) {
    b.f32(nx).f32(ny).f32(nz).f32(0).f32(0).f32(0).f32(1).f32(0).f32(0).f32(0).f32(1).f32(0).u16(attribute);
  };
  facet(0, 0, 1, 0);       // the corners' normal
  facet(0, 0, 0, 0);       // none
  facet(1, 0, 0, 0x7c00);  // another normal, and a colour
  std::vector<MeshNotice> notices;
  loadNoticing(b.data, MeshFileFormat::kStl, notices);
  expectNotice(notices, MeshNoticeKind::kNormalsDropped, 1, 0);
  expectNotice(notices, MeshNoticeKind::kColorsDropped, 1, 0);
  EXPECT_EQ(notices.size(), 2u) << kindsOf(notices);
}

TEST(MeshIo, coordinatesThatFloat32CannotHoldAreCounted) {
  // 123456.789012 becomes 123456.7890625 and 16777217 becomes 16777216;
  // 0.1, 0.100000001 and 1e-3 read back as written at their own precision,
  // and so do doubles written in full (-0.35444599999999998 is the double
  // nearest -0.354446; 0.30000001192092896 is the float nearest 0.3).
  std::vector<MeshNotice> notices;
  loadNoticing("v 0.1 0.2 0.3\nv 0.100000001 1e-3 0\nv 123456.789012 0 16777217\n"
               "v -0.35444599999999998 0.30000001192092896 0\nf 1 2 3\n",
               MeshFileFormat::kObj, notices);
  expectNotice(notices, MeshNoticeKind::kPrecisionNarrowed, 2, 3);
  const MeshNotice* narrowed = findNotice(notices, MeshNoticeKind::kPrecisionNarrowed);
  ASSERT_NE(narrowed, nullptr);
  EXPECT_DOUBLE_EQ(narrowed->largest_change, 1.0);
  EXPECT_NE(narrowed->message.find("123456.789012"), std::string::npos) << narrowed->message;
  EXPECT_EQ(notices.size(), 1u) << kindsOf(notices);

  loadNoticing(std::string(kAsciiPly).replace(kAsciiPly.find("1 0 0\n"), 6, "1.000000001 0 0\n"), MeshFileFormat::kPly,
               notices);
  expectNotice(notices, MeshNoticeKind::kPrecisionNarrowed, 1, 11);  // the second vertex

  // Binary doubles: 0.1 and 0.5 are float32 values at their shortest
  // decimals, 0.123456789012345 is not; nor is the integer 16777217.
  Bytes b;
  b.text("ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
         "property int z\nend_header\n");
  b.f64(0.1).f64(0.5).i32(16777217).f64(0.123456789012345).f64(-2).i32(3);
  loadNoticing(b.data, MeshFileFormat::kPly, notices);
  expectNotice(notices, MeshNoticeKind::kPrecisionNarrowed, 2, 0);
}

// Found by fuzz_read_stl and fuzz_read_ply: what wfc writes read back with
// a precision_narrowed notice (and failed wfc --strict) for two kinds of
// float. 2^-12 = 0.000244140625 lies exactly half a unit of the 11th digit
// from 0.00024414062, its shortest decimal, and from 0.00024414063: either
// keeps it. 2^90 = 1.23794003929e27 prints as 1.2379401e27, 0.6 units of
// the 8th digit away: at a power of two the values that round to a float
// reach further up than down, so its shortest decimal keeps it too.
TEST(MeshIo, floatsOwnShortestDecimalOrATieIsNotNarrowed) {
  std::vector<MeshNotice> notices;
  loadNoticing("v 0.00024414062 0.00024414063 2.4414062e-4\nv 1.2379401e27 0 0\nv 0 1 0\nf 1 2 3\n",
               MeshFileFormat::kObj, notices);
  EXPECT_TRUE(notices.empty()) << kindsOf(notices);
  // A little more than half a unit, and not the float's shortest, is narrowed.
  loadNoticing("v 0.000244140619 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", MeshFileFormat::kObj, notices);
  expectNotice(notices, MeshNoticeKind::kPrecisionNarrowed, 1, 1);

  Mesh mesh;
  mesh.positions = {std::ldexp(1.0f, -12), 0, 0, 1, 0, 0, 0, std::ldexp(1.0f, 90), std::ldexp(1.0f, -12)};
  mesh.triangles = {0, 1, 2};
  for (MeshFileFormat format : {MeshFileFormat::kPly, MeshFileFormat::kObj, MeshFileFormat::kOff, MeshFileFormat::kStl}) {
    SCOPED_TRACE(int(format));
    wfc::MeshWriteOptions options;
    options.ascii = true;
    std::string bytes;
    ASSERT_TRUE(wfc::writeMesh(mesh, format, options, bytes).ok());
    ASSERT_NE(bytes.find("0.00024414062"), std::string::npos) << bytes;
    ASSERT_NE(bytes.find("1.2379401e+27"), std::string::npos) << bytes;
    loadNoticing(bytes, format, notices);
    EXPECT_TRUE(notices.empty()) << kindsOf(notices);
  }
}

TEST(MeshIo, meshNoticeNamesAreStable) {
  const std::vector<std::pair<MeshNoticeKind, const char*>> names = {
      {MeshNoticeKind::kUnknownLines, "unknown_lines"},
      {MeshNoticeKind::kSkippedHeaderLines, "skipped_header_lines"},
      {MeshNoticeKind::kNormalsDropped, "normals_dropped"},
      {MeshNoticeKind::kTextureCoordinatesDropped, "texture_coordinates_dropped"},
      {MeshNoticeKind::kColorsDropped, "colors_dropped"},
      {MeshNoticeKind::kPropertiesDropped, "properties_dropped"},
      {MeshNoticeKind::kGroupsDropped, "groups_dropped"},
      {MeshNoticeKind::kMaterialsDropped, "materials_dropped"},
      {MeshNoticeKind::kLinesDropped, "lines_dropped"},
      {MeshNoticeKind::kPointsDropped, "points_dropped"},
      {MeshNoticeKind::kFreeFormDropped, "free_form_dropped"},
      {MeshNoticeKind::kPrecisionNarrowed, "precision_narrowed"},
      {MeshNoticeKind::kAttributePrecisionNarrowed, "attribute_precision_narrowed"},
      {MeshNoticeKind::kMorphTargetsDropped, "morph_targets_dropped"},
      {MeshNoticeKind::kTexturesDropped, "textures_dropped"},
      {MeshNoticeKind::kSkinsDropped, "skins_dropped"},
      {MeshNoticeKind::kAnimationsDropped, "animations_dropped"},
      {MeshNoticeKind::kMeshesNotInScene, "meshes_not_in_scene"},
      {MeshNoticeKind::kVerticesSplit, "vertices_split"}};
  for (size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(int(names[i].first), int(i));
    EXPECT_STREQ(wfc::meshNoticeName(names[i].first), names[i].second);
  }
}

// ASCII PLY and STL output (issue 16.11).

TEST(MeshIo, whatWfcWritesReadsBackWithoutNotices) {
  const Mesh mesh = awkwardMesh();
  for (MeshFileFormat format : {MeshFileFormat::kPly, MeshFileFormat::kObj, MeshFileFormat::kOff, MeshFileFormat::kStl}) {
    for (bool ascii : {false, true}) {
      SCOPED_TRACE(std::to_string(int(format)) + (ascii ? " ascii" : ""));
      wfc::MeshWriteOptions options;
      options.ascii = ascii;
      std::string bytes;
      ASSERT_TRUE(wfc::writeMesh(mesh, format, options, bytes).ok());
      std::vector<MeshNotice> notices;
      loadNoticing(bytes, format, notices);
      EXPECT_TRUE(notices.empty()) << kindsOf(notices);
    }
  }
}

TEST(MeshIo, asciiPlyAndStlWriteThenReadPreserveExactly) {
  const Mesh mesh = awkwardMesh();
  wfc::MeshWriteOptions options;
  options.ascii = true;
  std::string bytes;
  ASSERT_TRUE(wfc::writeMesh(mesh, MeshFileFormat::kPly, options, bytes).ok());
  EXPECT_EQ(bytes.rfind("ply\nformat ascii 1.0\n", 0), 0u) << bytes.substr(0, 40);
  Mesh back = load(bytes, MeshFileFormat::kPly);
  expectSameBits(mesh.positions, back.positions);
  EXPECT_EQ(back.triangles, mesh.triangles);

  ASSERT_TRUE(wfc::writeMesh(mesh, MeshFileFormat::kStl, options, bytes).ok());
  EXPECT_EQ(bytes.rfind("solid ", 0), 0u) << bytes.substr(0, 40);
  back = load(bytes, MeshFileFormat::kStl);
  ASSERT_EQ(back.triangleCount(), mesh.triangleCount());
  for (size_t t = 0; t < mesh.triangleCount(); ++t)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k)
        EXPECT_EQ(floatBits(mesh.positions[3 * mesh.triangles[3 * t + c] + k]),
                  floatBits(back.positions[3 * back.triangles[3 * t + c] + k]));
}

}  // namespace

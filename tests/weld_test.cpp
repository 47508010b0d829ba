// wfc::weldVertices (wfc.h): what it merges, what it keeps, and that a
// welded mesh round-trips like any other.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "test_meshes.h"
#include "wfc/wfc.h"

namespace {

// Two triangles of a quad, each with its own three vertices (a flat-shaded
// export): 6 vertices at 4 positions.
wfc::Mesh splitQuad() {
  wfc::Mesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0};
  m.triangles = {0, 1, 2, 3, 4, 5};
  return m;
}

wfc::VertexAttribute texcoords(const std::vector<float>& uv) {
  wfc::VertexAttribute a;
  a.name = "texcoord";
  a.kind = wfc::AttributeKind::kTexCoord;
  a.components = 2;
  a.data.resize(uv.size() * sizeof(float));
  std::memcpy(a.data.data(), uv.data(), a.data.size());
  return a;
}

TEST(Weld, mergesBitwiseEqualPositionsKeepingFirstOccurrences) {
  wfc::Mesh m = splitQuad();
  size_t merged = 0;
  ASSERT_TRUE(wfc::weldVertices(m, &merged).ok());
  EXPECT_EQ(merged, 2u);
  EXPECT_EQ(m.positions, (std::vector<float>{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}));
  EXPECT_EQ(m.triangles, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
}

TEST(Weld, keepsCopiesWhoseAttributesDiffer) {
  wfc::Mesh m = splitQuad();
  // Vertex 3 (a copy of 0) has another texture coordinate: a seam.
  m.attributes.push_back(texcoords({0, 0, 1, 0, 1, 1, 0.5f, 0, 1, 1, 0, 1}));
  size_t merged = 0;
  ASSERT_TRUE(wfc::weldVertices(m, &merged).ok());
  EXPECT_EQ(merged, 1u);
  EXPECT_EQ(m.vertexCount(), 5u);
  EXPECT_EQ(m.triangles, (std::vector<uint32_t>{0, 1, 2, 3, 2, 4}));
  ASSERT_EQ(m.attributes[0].valueCount(), 5u);
  EXPECT_EQ(m.attributes[0].values<float>()[6], 0.5f);
}

TEST(Weld, keepsSignedZerosApartAndUnreferencedVertices) {
  wfc::Mesh m = splitQuad();
  m.positions[9] = -0.0f;                         // vertex 3 at (-0, 0, 0): not bitwise equal to vertex 0
  m.positions.insert(m.positions.end(), {7, 7, 7});  // unreferenced
  size_t merged = 0;
  ASSERT_TRUE(wfc::weldVertices(m, &merged).ok());
  EXPECT_EQ(merged, 1u);
  EXPECT_EQ(m.vertexCount(), 6u);
  EXPECT_EQ(m.positions.back(), 7.0f);
}

TEST(Weld, refusesOutOfRangeCornersAndLeavesTheMesh) {
  wfc::Mesh m = splitQuad();
  m.triangles.back() = 6;
  const wfc::Mesh before = m;
  EXPECT_EQ(wfc::weldVertices(m).code, wfc::Error::kInvalidMesh);
  EXPECT_EQ(m.positions, before.positions);
  EXPECT_EQ(m.triangles, before.triangles);
}

TEST(Weld, weldedSoupRoundTripsWithFewerVertices) {
  const wfc::Mesh sphere = wfc_test::icosphere(2);
  wfc::Mesh soup;
  for (uint32_t t : sphere.triangles) {
    soup.positions.insert(soup.positions.end(), sphere.positions.begin() + 3 * t, sphere.positions.begin() + 3 * t + 3);
    soup.triangles.push_back(uint32_t(soup.triangles.size()));
  }
  size_t merged = 0;
  ASSERT_TRUE(wfc::weldVertices(soup, &merged).ok());
  EXPECT_EQ(soup.vertexCount(), sphere.vertexCount());
  EXPECT_EQ(merged, sphere.triangles.size() - sphere.vertexCount());
  std::vector<uint8_t> bytes;
  ASSERT_TRUE(wfc::encode(soup, wfc::EncodeOptions{}, bytes).ok());
  wfc::Mesh back;
  ASSERT_TRUE(wfc::decode(bytes.data(), bytes.size(), wfc::DecodeLimits{}, back).ok());
  EXPECT_EQ(back.vertexCount(), sphere.vertexCount());
  EXPECT_EQ(back.triangleCount(), sphere.triangleCount());
}

}  // namespace

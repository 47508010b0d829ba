// glTF 2.0 and GLB in wfc::io (wfc/mesh_io.h): the reader against files
// built here byte by byte (JSON text and binary buffers written by hand, so
// that it is checked against glTF as the spec lays it out, not against our
// own writer), the refusals of broken files, and the writer's round trip.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/gltf_builder.h"
#include "wfc/mesh_io.h"
#include "wfc/wfc.h"

namespace {

using wfc_test::bytesOf;
using wfc_test::floats;
using wfc_test::Gltf;
using wfc::AttributeKind;
using wfc::AttributeType;
using wfc::Error;
using wfc::Mesh;
using wfc::MeshFileFormat;
using wfc::MeshNotice;
using wfc::MeshNoticeKind;
using wfc::Status;
using wfc::VertexAttribute;

constexpr int kByte = 5120, kUbyte = 5121, kShort = 5122, kUshort = 5123, kUint = 5125, kFloat = 5126;

// A unit right triangle's three corners, as float POSITION data.
const std::string kTriangle = floats({0, 0, 0, 1, 0, 0, 0, 1, 0});

std::string primitive(int position, int indices = -1, int mode = -1, const std::string& more = "") {
  std::string p = "{\"attributes\":{\"POSITION\":" + std::to_string(position) + more + "}";
  if (indices >= 0) p += ",\"indices\":" + std::to_string(indices);
  if (mode >= 0) p += ",\"mode\":" + std::to_string(mode);
  return p + "}";
}

Mesh readOk(const std::string& bytes, MeshFileFormat format, std::vector<MeshNotice>& notices) {
  Mesh mesh;
  const Status st = wfc::readMesh(bytes, format, "t.gl", mesh, notices);
  EXPECT_TRUE(st.ok()) << st.message;
  return mesh;
}
Mesh readOk(const std::string& bytes, MeshFileFormat format = MeshFileFormat::kGlb) {
  std::vector<MeshNotice> notices;
  return readOk(bytes, format, notices);
}

Status readFails(const std::string& bytes, MeshFileFormat format = MeshFileFormat::kGlb) {
  Mesh mesh;
  std::vector<MeshNotice> notices;
  const Status st = wfc::readMesh(bytes, format, "t.gl", mesh, notices);
  EXPECT_FALSE(st.ok());
  EXPECT_EQ(mesh.vertexCount(), 0u);
  EXPECT_TRUE(notices.empty());
  return st;
}

void expectError(const std::string& bytes, Error code, const std::string& says,
                 MeshFileFormat format = MeshFileFormat::kGlb) {
  const Status st = readFails(bytes, format);
  EXPECT_EQ(st.code, code) << st.message;
  EXPECT_NE(st.message.find(says), std::string::npos) << "'" << says << "' not in: " << st.message;
}

const MeshNotice* findNotice(const std::vector<MeshNotice>& notices, MeshNoticeKind kind) {
  for (const MeshNotice& n : notices)
    if (n.kind == kind) return &n;
  return nullptr;
}

const VertexAttribute* findAttribute(const Mesh& mesh, const std::string& name) {
  for (const VertexAttribute& a : mesh.attributes)
    if (a.name == name) return &a;
  return nullptr;
}

// ---------------------------------------------------------------------------
// What is read.

TEST(GltfRead, everyPrimitiveOfEveryDrawnMeshMergesIntoOneMesh) {
  Gltf g;
  const int a = g.data(kTriangle, kFloat, 3, "VEC3");
  const int b = g.data(floats({5, 5, 5, 6, 5, 5, 5, 6, 5}), kFloat, 3, "VEC3");
  const int idx = g.data(bytesOf<uint16_t>({0, 2, 1}), kUshort, 3, "SCALAR");
  const int m0 = g.mesh({primitive(a), primitive(b, idx)});
  const int m1 = g.mesh({primitive(a)});
  g.node("\"mesh\":" + std::to_string(m0));
  g.node("\"mesh\":" + std::to_string(m1));
  for (const std::string& bytes : {g.glb(), g.dataUriJson()}) {
    const Mesh m = readOk(bytes, bytes[0] == 'g' ? MeshFileFormat::kGlb : MeshFileFormat::kGltf);
    ASSERT_EQ(m.vertexCount(), 9u);
    EXPECT_EQ(m.triangles, (std::vector<uint32_t>{0, 1, 2, 3, 5, 4, 6, 7, 8}));
    EXPECT_EQ(m.positions[9], 5.0f);
    EXPECT_TRUE(m.attributes.empty());
  }
}

TEST(GltfRead, nodeTranslationScaleAndMatrixAreApplied) {
  Gltf g;
  const int a = g.data(kTriangle, kFloat, 3, "VEC3");
  const int m = g.mesh({primitive(a)});
  // Parent translates by (10, 0, 0), child scales by 2: world = T * S.
  const int child = g.node("\"mesh\":" + std::to_string(m) + ",\"scale\":[2,2,2]", false);
  g.node("\"translation\":[10,0,0],\"children\":[" + std::to_string(child) + "]");
  // A matrix (column-major) translating by (0, 0, 3).
  g.node("\"mesh\":" + std::to_string(m) + ",\"matrix\":[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,3,1]");
  const Mesh out = readOk(g.glb());
  EXPECT_EQ(out.positions, (std::vector<float>{10, 0, 0, 12, 0, 0, 10, 2, 0, 0, 0, 3, 1, 0, 3, 0, 1, 3}));
  EXPECT_EQ(out.triangles, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
}

TEST(GltfRead, rotationTurnsPositionsAndNormals) {
  Gltf g;
  const int a = g.data(kTriangle, kFloat, 3, "VEC3");
  const int n = g.data(floats({1, 0, 0, 1, 0, 0, 1, 0, 0}), kFloat, 3, "VEC3");
  const int m = g.mesh({primitive(a, -1, -1, ",\"NORMAL\":" + std::to_string(n))});
  // 90 degrees about z: x -> y.
  g.node("\"mesh\":" + std::to_string(m) + ",\"rotation\":[0,0,0.7071067811865476,0.7071067811865476]");
  const Mesh out = readOk(g.glb());
  ASSERT_EQ(out.vertexCount(), 3u);
  EXPECT_NEAR(out.positions[3], 0, 1e-6);
  EXPECT_NEAR(out.positions[4], 1, 1e-6);
  const VertexAttribute* normal = findAttribute(out, "normal");
  ASSERT_NE(normal, nullptr);
  EXPECT_NEAR(normal->values<float>()[0], 0, 1e-6);
  EXPECT_NEAR(normal->values<float>()[1], 1, 1e-6);
}

TEST(GltfRead, nonUniformScaleTransformsNormalsByTheInverseTranspose) {
  Gltf g;
  const int a = g.data(kTriangle, kFloat, 3, "VEC3");
  const float s = float(1 / std::sqrt(2.0));
  const int n = g.data(floats({s, s, 0, s, s, 0, s, s, 0}), kFloat, 3, "VEC3");
  const int m = g.mesh({primitive(a, -1, -1, ",\"NORMAL\":" + std::to_string(n))});
  g.node("\"mesh\":" + std::to_string(m) + ",\"scale\":[2,1,1]");
  const Mesh out = readOk(g.glb());
  const VertexAttribute* normal = findAttribute(out, "normal");
  ASSERT_NE(normal, nullptr);
  // (1,1,0) by diag(1/2, 1, 1) = (0.5, 1, 0), normalised.
  EXPECT_NEAR(normal->values<float>()[0], 0.5 / std::sqrt(1.25), 1e-6);
  EXPECT_NEAR(normal->values<float>()[1], 1 / std::sqrt(1.25), 1e-6);
}

TEST(GltfRead, mirroringTransformKeepsTheFrontFaceByReversingTheWinding) {
  Gltf g;
  const int a = g.data(kTriangle, kFloat, 3, "VEC3");
  const int m = g.mesh({primitive(a)});
  g.node("\"mesh\":" + std::to_string(m) + ",\"scale\":[-1,1,1]");
  const Mesh out = readOk(g.glb());
  EXPECT_EQ(out.positions, (std::vector<float>{0, 0, 0, -1, 0, 0, 0, 1, 0}));
  EXPECT_EQ(out.triangles, (std::vector<uint32_t>{0, 2, 1}));
}

TEST(GltfRead, stripsAlternateWindingAndFansTurnAroundTheFirstVertex) {
  Gltf g;
  const int five = g.data(floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 2, 0}), kFloat, 5, "VEC3");
  const int fan_idx = g.data(bytesOf<uint8_t>({0, 1, 3, 2}), kUbyte, 4, "SCALAR");
  const int m = g.mesh({primitive(five, -1, 5), primitive(five, fan_idx, 6)});
  g.node("\"mesh\":" + std::to_string(m));
  const Mesh out = readOk(g.glb());
  // Section 3.7.2.1: strip p_i = {v_i, v_i+(1+i%2), v_i+(2-i%2)}, fan p_i = {v_i+1, v_i+2, v_0}.
  // The two primitives share their POSITION accessor within one node: one set of vertices.
  ASSERT_EQ(out.vertexCount(), 5u);
  EXPECT_EQ(out.triangles, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4, 1, 3, 0, 3, 2, 0}));
}

TEST(GltfRead, indicesOfEveryUnsignedType) {
  Gltf g;
  const int p = g.data(kTriangle, kFloat, 3, "VEC3");
  const int i8 = g.data(bytesOf<uint8_t>({2, 1, 0}), kUbyte, 3, "SCALAR");
  const int i32 = g.data(bytesOf<uint32_t>({1, 2, 0}), kUint, 3, "SCALAR");
  g.mesh({primitive(p, i8), primitive(p, i32)});
  EXPECT_EQ(readOk(g.glb()).triangles, (std::vector<uint32_t>{2, 1, 0, 4, 5, 3}));
  // Float indices are no indices.
  Gltf h;
  const int q = h.data(kTriangle, kFloat, 3, "VEC3");
  const int f = h.data(floats({0, 1, 2}), kFloat, 3, "SCALAR");
  h.mesh({primitive(q, f)});
  expectError(h.glb(), Error::kMalformedFile, "indices are not SCALAR unsigned");
}

TEST(GltfRead, meshesWithoutAScene) {
  Gltf g;
  const int a = g.data(kTriangle, kFloat, 3, "VEC3");
  g.mesh({primitive(a)});
  g.mesh({primitive(a)});
  const Mesh out = readOk(g.glb());
  EXPECT_EQ(out.vertexCount(), 6u);
  EXPECT_EQ(out.triangleCount(), 2u);
}

TEST(GltfRead, meshesTheSceneDoesNotDrawAreNoticed) {
  Gltf g;
  const int a = g.data(kTriangle, kFloat, 3, "VEC3");
  g.mesh({primitive(a)});
  g.mesh({primitive(a)});
  g.node("\"mesh\":0");
  std::vector<MeshNotice> notices;
  const Mesh out = readOk(g.glb(), MeshFileFormat::kGlb, notices);
  EXPECT_EQ(out.vertexCount(), 3u);
  const MeshNotice* n = findNotice(notices, MeshNoticeKind::kMeshesNotInScene);
  ASSERT_NE(n, nullptr);
  EXPECT_EQ(n->count, 1u);
}

TEST(GltfRead, quantizedAccessorsAreDequantized) {
  Gltf g;
  // KHR_mesh_quantization: POSITION uint16 (not normalized), NORMAL int8
  // normalized, TEXCOORD_0 uint16 normalized (kept as uint16), TEXCOORD_1
  // int16 not normalized (floats).
  const int p = g.data(bytesOf<uint16_t>({0, 0, 0, 1000, 0, 0, 0, 65535, 0, 0}), kUshort, 3, "VEC3");
  const int n = g.data(bytesOf<int8_t>({0, 0, 127, 0, 0, 127, 0, 0, -128, 0}), kByte, 3, "VEC3",
                       ",\"normalized\":true");
  const int t0 = g.data(bytesOf<uint16_t>({0, 65535, 1, 2, 3, 4}), kUshort, 3, "VEC2", ",\"normalized\":true");
  const int t1 = g.data(bytesOf<int16_t>({-5, 5, 7, 8, 9, 10}), kShort, 3, "VEC2");
  // Elements of 3 bytes, 4 apart (section 3.6.2.4's alignment).
  const int pi = g.accessor(g.view(bytesOf<int8_t>({0, 0, 0, 0, 0, 127, 0, 0, 0, -128, -127, 0}), 4), kByte, 3,
                            "VEC3", ",\"normalized\":true");
  g.mesh({primitive(p, -1, -1,
                    ",\"NORMAL\":" + std::to_string(n) + ",\"TEXCOORD_0\":" + std::to_string(t0) +
                        ",\"TEXCOORD_1\":" + std::to_string(t1))});
  g.mesh({primitive(pi)});
  g.extra = ",\"extensionsUsed\":[\"KHR_mesh_quantization\"],\"extensionsRequired\":[\"KHR_mesh_quantization\"]";
  std::vector<MeshNotice> notices;
  const Mesh out = readOk(g.glb(), MeshFileFormat::kGlb, notices);
  ASSERT_EQ(out.vertexCount(), 6u);
  EXPECT_EQ(std::vector<float>(out.positions.begin(), out.positions.begin() + 9),
            (std::vector<float>{0, 0, 0, 1000, 0, 0, 0, 65535, 0}));
  // Normalized int8: c / 127, -128 clamped to -1.
  EXPECT_EQ(out.positions[13], 1.0f);
  EXPECT_EQ(out.positions[16], -1.0f);
  EXPECT_EQ(out.positions[17], -1.0f);
  // The attributes of the first mesh only: dropped, with notices, since the second has none.
  EXPECT_TRUE(out.attributes.empty());
  EXPECT_NE(findNotice(notices, MeshNoticeKind::kNormalsDropped), nullptr);
  EXPECT_NE(findNotice(notices, MeshNoticeKind::kTextureCoordinatesDropped), nullptr);

  // The first mesh alone keeps them.
  Gltf h = g;
  h.meshes.pop_back();
  const Mesh one = readOk(h.glb());
  const VertexAttribute* normal = findAttribute(one, "normal");
  const VertexAttribute* uv = findAttribute(one, "texcoord");
  const VertexAttribute* uv1 = findAttribute(one, "texcoord1");
  ASSERT_TRUE(normal && uv && uv1);
  EXPECT_EQ(normal->type, AttributeType::kFloat32);
  EXPECT_EQ(normal->values<float>()[2], 1.0f);
  EXPECT_EQ(normal->values<float>()[8], -1.0f);
  EXPECT_EQ(uv->type, AttributeType::kUint16);
  EXPECT_EQ(uv->kind, AttributeKind::kTexCoord);
  EXPECT_EQ(uv->values<uint16_t>()[1], 65535);
  EXPECT_EQ(uv1->type, AttributeType::kFloat32);
  EXPECT_EQ(uv1->values<float>()[0], -5.0f);
}

TEST(GltfRead, interleavedBufferViewWithByteStride) {
  Gltf g;
  // x y z nx ny nz per vertex, 24 bytes apart; the NORMAL accessor starts at byte 12.
  const int v = g.view(floats({0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1}), 24);
  const int p = g.accessor(v, kFloat, 3, "VEC3");
  const int n = g.accessor(v, kFloat, 3, "VEC3", ",\"byteOffset\":12");
  g.mesh({primitive(p, -1, -1, ",\"NORMAL\":" + std::to_string(n))});
  const Mesh out = readOk(g.glb());
  EXPECT_EQ(out.positions, (std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}));
  const VertexAttribute* normal = findAttribute(out, "normal");
  ASSERT_NE(normal, nullptr);
  EXPECT_EQ(std::vector<float>(normal->values<float>(), normal->values<float>() + 9),
            (std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1}));
}

TEST(GltfRead, sparseAccessorsSubstituteTheirValues) {
  Gltf g;
  const int base = g.view(kTriangle);
  const int si = g.view(bytesOf<uint8_t>({2}));
  const int sv = g.view(floats({7, 8, 9}));
  const int p = g.accessor(base, kFloat, 3, "VEC3",
                           ",\"sparse\":{\"count\":1,\"indices\":{\"bufferView\":" + std::to_string(si) +
                               ",\"componentType\":5121},\"values\":{\"bufferView\":" + std::to_string(sv) + "}}");
  g.mesh({primitive(p)});
  EXPECT_EQ(readOk(g.glb()).positions, (std::vector<float>{0, 0, 0, 1, 0, 0, 7, 8, 9}));
}

TEST(GltfRead, attributesByTheirGltfNames) {
  Gltf g;
  const int p = g.data(kTriangle, kFloat, 3, "VEC3");
  const int c = g.data(bytesOf<uint8_t>({255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 0}), kUbyte, 3, "VEC4",
                       ",\"normalized\":true");
  const int j = g.data(bytesOf<uint8_t>({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}), kUbyte, 3, "VEC4");
  const int w = g.data(floats({1, 0, 0, 0, 0.5f, 0.5f, 0, 0, 1, 0, 0, 0}), kFloat, 3, "VEC4");
  const int t = g.data(floats({1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, -1}), kFloat, 3, "VEC4");
  const int custom = g.data(bytesOf<int16_t>({-1, 2, -3, 0}), kShort, 3, "SCALAR");
  const int uv1 = g.data(floats({0, 0, 1, 0, 0, 1}), kFloat, 3, "VEC2");
  g.mesh({primitive(p, -1, -1,
                    ",\"COLOR_0\":" + std::to_string(c) + ",\"JOINTS_0\":" + std::to_string(j) +
                        ",\"WEIGHTS_0\":" + std::to_string(w) + ",\"TANGENT\":" + std::to_string(t) +
                        ",\"_TEMPERATURE\":" + std::to_string(custom) + ",\"TEXCOORD_1\":" + std::to_string(uv1))});
  const Mesh out = readOk(g.glb());
  ASSERT_EQ(out.attributes.size(), 6u);
  // In the file's order. A lone TEXCOORD_1 is the primitive's first set
  // (glTF numbers sets without gaps): "texcoord", as the writer numbers it.
  const char* names[] = {"color", "JOINTS_0", "WEIGHTS_0", "TANGENT", "TEMPERATURE", "texcoord"};
  for (size_t i = 0; i < 6; ++i) EXPECT_EQ(out.attributes[i].name, names[i]);
  const VertexAttribute& color = out.attributes[0];
  EXPECT_EQ(color.kind, AttributeKind::kColor);
  EXPECT_EQ(color.type, AttributeType::kUint8);
  EXPECT_EQ(color.components, 4u);
  EXPECT_EQ(color.values<uint8_t>()[7], 128);
  EXPECT_EQ(out.attributes[1].kind, AttributeKind::kGeneric);
  EXPECT_EQ(out.attributes[1].type, AttributeType::kUint8);
  EXPECT_EQ(out.attributes[1].values<uint8_t>()[11], 11);
  EXPECT_EQ(out.attributes[2].type, AttributeType::kFloat32);
  EXPECT_EQ(out.attributes[3].values<float>()[11], -1.0f);
  EXPECT_EQ(out.attributes[4].type, AttributeType::kInt16);
  EXPECT_EQ(out.attributes[4].values<int16_t>()[2], -3);
  EXPECT_EQ(out.attributes[5].kind, AttributeKind::kTexCoord);
}

TEST(GltfRead, attributeNamesStayUnique) {
  // "_normal" would read as "normal", which NORMAL is: it keeps its glTF name.
  Gltf g;
  const int p = g.data(kTriangle, kFloat, 3, "VEC3");
  const int n = g.data(floats({0, 0, 1, 0, 0, 1, 0, 0, 1}), kFloat, 3, "VEC3");
  const int x = g.data(bytesOf<uint8_t>({1, 2, 3, 0}), kUbyte, 3, "SCALAR");
  g.mesh({primitive(p, -1, -1, ",\"NORMAL\":" + std::to_string(n) + ",\"_normal\":" + std::to_string(x) +
                                   ",\"_texcoord\":" + std::to_string(x))});
  const Mesh out = readOk(g.glb());
  ASSERT_EQ(out.attributes.size(), 3u);
  EXPECT_EQ(out.attributes[0].name, "normal");
  EXPECT_EQ(out.attributes[1].name, "_normal");
  EXPECT_EQ(out.attributes[1].data.size(), 3u);
  EXPECT_EQ(out.attributes[2].name, "texcoord");
  EXPECT_EQ(out.attributes[2].kind, AttributeKind::kGeneric);
}

// Accessors of two triangles (positions p and q) and of one texture set as
// float (uv) and as normalized uint8 (uv8): a set 0 given as uv in one
// primitive and uv8 in the other is not alike in both, so kept in neither.
struct MixedTexcoords {
  int p, q, uv, uv8;
};
MixedTexcoords mixedTexcoords(Gltf& g) {
  MixedTexcoords m;
  m.p = g.data(kTriangle, kFloat, 3, "VEC3");
  m.q = g.data(floats({0, 0, 1, 1, 0, 1, 0, 1, 1}), kFloat, 3, "VEC3");
  m.uv = g.data(floats({0, 0, 1, 0, 0, 1}), kFloat, 3, "VEC2");
  m.uv8 = g.data(bytesOf<uint8_t>({0, 0, 0, 0, 255, 0, 0, 0, 0, 255, 0, 0}), kUbyte, 3, "VEC2",
                 ",\"normalized\":true,\"byteOffset\":0");
  return m;
}

TEST(GltfRead, primitivesWithDifferentAttributesKeepOnlyWhatAllHave) {
  Gltf g;
  const auto [p, q, uv, uv8] = mixedTexcoords(g);
  const int n = g.data(floats({0, 0, 1, 0, 0, 1, 0, 0, 1}), kFloat, 3, "VEC3");
  g.mesh({primitive(p, -1, -1, ",\"TEXCOORD_0\":" + std::to_string(uv) + ",\"NORMAL\":" + std::to_string(n)),
          primitive(q, -1, -1, ",\"NORMAL\":" + std::to_string(n) + ",\"TEXCOORD_0\":" + std::to_string(uv8))});
  std::vector<MeshNotice> notices;
  const Mesh out = readOk(g.glb(), MeshFileFormat::kGlb, notices);
  ASSERT_EQ(out.attributes.size(), 1u);
  EXPECT_EQ(out.attributes[0].name, "normal");
  EXPECT_EQ(out.attributes[0].data.size(), 6u * 12);
  const MeshNotice* dropped = findNotice(notices, MeshNoticeKind::kTextureCoordinatesDropped);
  ASSERT_NE(dropped, nullptr);
  EXPECT_NE(dropped->message.find("TEXCOORD_0"), std::string::npos) << dropped->message;
}

// fuzz_read_gltf found it (tests/fuzz/corpus/read_gltf/
// regression_texcoord_set_after_a_dropped_set.gltf): a set dropped (TEXCOORD_0 not VEC2, or not alike in every primitive) left
// "texcoord1" alone, which the writer gave back as TEXCOORD_0, read back as
// "texcoord".
TEST(GltfRead, setsAfterADroppedSetAreNumberedWithoutGaps) {
  Gltf g;
  const int p = g.data(kTriangle, kFloat, 3, "VEC3");
  const int uv3 = g.data(floats({0, 0, 0, 1, 0, 0, 0, 1, 0}), kFloat, 3, "VEC3");
  const int uv = g.data(floats({0, 0, 1, 0, 0, 1}), kFloat, 3, "VEC2");
  const int rg = g.data(floats({1, 0, 0, 1, 1, 1}), kFloat, 3, "VEC2");
  const int rgb = g.data(floats({1, 0, 0, 0, 1, 0, 0, 0, 1}), kFloat, 3, "VEC3");
  const std::string set = ",\"TEXCOORD_1\":" + std::to_string(uv) + ",\"COLOR_1\":" + std::to_string(rgb);
  // TEXCOORD_0 VEC3 and COLOR_0 VEC2 are no sets.
  g.mesh({primitive(p, -1, -1, ",\"TEXCOORD_0\":" + std::to_string(uv3) + ",\"COLOR_0\":" + std::to_string(rg) + set)});
  // TEXCOORD_0 float in one primitive and uint8 in the other is kept in neither.
  Gltf h;
  const auto [hp, hq, huv, huv8] = mixedTexcoords(h);
  h.mesh({primitive(hp, -1, -1, ",\"TEXCOORD_0\":" + std::to_string(huv) + ",\"TEXCOORD_1\":" + std::to_string(huv)),
          primitive(hq, -1, -1, ",\"TEXCOORD_0\":" + std::to_string(huv8) + ",\"TEXCOORD_1\":" + std::to_string(huv))});
  for (const std::string& json : {g.dataUriJson(), h.dataUriJson()}) {
    std::vector<MeshNotice> notices;
    const Mesh out = readOk(json, MeshFileFormat::kGltf, notices);
    ASSERT_TRUE(findAttribute(out, "texcoord")) << json;
    EXPECT_FALSE(findAttribute(out, "texcoord1"));
    EXPECT_EQ(findAttribute(out, "texcoord")->data.size(), out.vertexCount() * 8);
    EXPECT_EQ(findAttribute(out, "color") != nullptr, json == g.dataUriJson());
    EXPECT_FALSE(findAttribute(out, "color1"));
    std::string bytes;
    ASSERT_TRUE(wfc::writeMesh(out, MeshFileFormat::kGltf, bytes).ok());
    const Mesh back = readOk(bytes, MeshFileFormat::kGltf);
    ASSERT_EQ(back.attributes.size(), out.attributes.size());
    for (size_t i = 0; i < out.attributes.size(); ++i) {
      EXPECT_EQ(back.attributes[i].name, out.attributes[i].name);
      EXPECT_EQ(back.attributes[i].data, out.attributes[i].data) << out.attributes[i].name;
    }
  }
}

// fuzz_read_gltf (regression_empty_attribute_name.gltf): the writer writes
// an attribute named "" (which a glTF's "" reads as) as "_", glTF's
// application prefix alone, which the reader read back as "_".
TEST(GltfRead, emptyAttributeNameReadsBackAsItself) {
  for (const char* semantic : {"", "_"}) {
    Gltf g;
    const int p = g.data(kTriangle, kFloat, 3, "VEC3");
    const int x = g.data(bytesOf<uint8_t>({1, 2, 3, 0}), kUbyte, 3, "SCALAR");
    g.mesh({primitive(p, -1, -1, ",\"" + std::string(semantic) + "\":" + std::to_string(x))});
    const Mesh out = readOk(g.dataUriJson(), MeshFileFormat::kGltf);
    ASSERT_EQ(out.attributes.size(), 1u);
    EXPECT_EQ(out.attributes[0].name, "") << "'" << semantic << "'";
    std::string bytes;
    ASSERT_TRUE(wfc::writeMesh(out, MeshFileFormat::kGltf, bytes).ok());
    EXPECT_NE(bytes.find("\"_\":"), std::string::npos);
    const Mesh back = readOk(bytes, MeshFileFormat::kGltf);
    ASSERT_EQ(back.attributes.size(), 1u);
    EXPECT_EQ(back.attributes[0].name, "") << "'" << semantic << "'";
    EXPECT_EQ(back.attributes[0].data, out.attributes[0].data);
  }
}

// fuzz_read_gltf (regression_underscored_name_beside_its_name.gltf):
// JOINTS_0 and _JOINTS_0 read as "JOINTS_0" and "_JOINTS_0", written as
// "_JOINTS_0" and "__JOINTS_0", and "__JOINTS_0" read back as itself.
TEST(GltfRead, namesBesideTheirUnderscoredSelvesReadBackAsThemselves) {
  const std::vector<std::vector<std::string>> files = {
      {"JOINTS_0", "_JOINTS_0"}, {"_JOINTS_0", "JOINTS_0"}, {"X", "_X", "__X"}, {"__X", "_X", "X", "___X"}};
  for (const std::vector<std::string>& semantics : files) {
    Gltf g;
    const int p = g.data(kTriangle, kFloat, 3, "VEC3");
    const int x = g.data(bytesOf<uint8_t>({1, 2, 3, 0}), kUbyte, 3, "SCALAR");
    std::string more;
    for (const std::string& semantic : semantics) more += ",\"" + semantic + "\":" + std::to_string(x);
    g.mesh({primitive(p, -1, -1, more)});
    const Mesh out = readOk(g.dataUriJson(), MeshFileFormat::kGltf);
    ASSERT_EQ(out.attributes.size(), semantics.size());
    std::string bytes;
    ASSERT_TRUE(wfc::writeMesh(out, MeshFileFormat::kGltf, bytes).ok());
    const Mesh back = readOk(bytes, MeshFileFormat::kGltf);
    ASSERT_EQ(back.attributes.size(), out.attributes.size());
    for (size_t i = 0; i < out.attributes.size(); ++i) EXPECT_EQ(back.attributes[i].name, out.attributes[i].name) << more;
  }
}

TEST(GltfRead, morphTargetsMaterialsSkinsAndAnimationsAreNoticed) {
  Gltf g;
  const int p = g.data(kTriangle, kFloat, 3, "VEC3");
  const int d = g.data(floats({0, 0, 1, 0, 0, 1, 0, 0, 1}), kFloat, 3, "VEC3");
  g.mesh({"{\"attributes\":{\"POSITION\":" + std::to_string(p) + "},\"material\":0,\"targets\":[{\"POSITION\":" +
          std::to_string(d) + "},{\"POSITION\":" + std::to_string(d) + "}]}"});
  g.node("\"mesh\":0");
  g.extra = ",\"materials\":[{},{}],\"textures\":[{\"source\":0}],\"images\":[{\"uri\":\"tex.png\"}]";
  std::vector<MeshNotice> notices;
  const Mesh out = readOk(g.glb(), MeshFileFormat::kGlb, notices);
  EXPECT_EQ(out.positions, (std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}));  // the base shape
  const MeshNotice* morph = findNotice(notices, MeshNoticeKind::kMorphTargetsDropped);
  ASSERT_NE(morph, nullptr);
  EXPECT_EQ(morph->count, 2u);
  const MeshNotice* materials = findNotice(notices, MeshNoticeKind::kMaterialsDropped);
  ASSERT_NE(materials, nullptr);
  EXPECT_EQ(materials->count, 2u);
  const MeshNotice* textures = findNotice(notices, MeshNoticeKind::kTexturesDropped);
  ASSERT_NE(textures, nullptr);
  EXPECT_EQ(textures->count, 2u);  // one texture, one image (never opened)
}

TEST(GltfRead, gpuInstancingIsNoticedNotExpanded) {
  Gltf g;
  const int p = g.data(kTriangle, kFloat, 3, "VEC3");
  const int t = g.data(floats({0, 0, 0, 5, 0, 0}), kFloat, 2, "VEC3");
  g.mesh({primitive(p)});
  g.node("\"mesh\":0,\"extensions\":{\"EXT_mesh_gpu_instancing\":{\"attributes\":{\"TRANSLATION\":" +
         std::to_string(t) + "}}}");
  g.extra = ",\"extensionsUsed\":[\"EXT_mesh_gpu_instancing\"]";
  std::vector<MeshNotice> notices;
  EXPECT_EQ(readOk(g.glb(), MeshFileFormat::kGlb, notices).vertexCount(), 3u);
  const MeshNotice* n = findNotice(notices, MeshNoticeKind::kPropertiesDropped);
  ASSERT_NE(n, nullptr);
  EXPECT_NE(n->message.find("EXT_mesh_gpu_instancing"), std::string::npos) << n->message;
}

TEST(GltfRead, linesAndPointsAreSkippedBesideTrianglesAndRefusedAlone) {
  Gltf g;
  const int p = g.data(kTriangle, kFloat, 3, "VEC3");
  g.mesh({primitive(p), primitive(p, -1, 1), primitive(p, -1, 0)});
  g.node("\"mesh\":0");
  std::vector<MeshNotice> notices;
  const Mesh out = readOk(g.glb(), MeshFileFormat::kGlb, notices);
  EXPECT_EQ(out.triangleCount(), 1u);
  EXPECT_NE(findNotice(notices, MeshNoticeKind::kLinesDropped), nullptr);
  EXPECT_NE(findNotice(notices, MeshNoticeKind::kPointsDropped), nullptr);

  Gltf only;
  const int q = only.data(kTriangle, kFloat, 3, "VEC3");
  only.mesh({primitive(q, -1, 0), primitive(q, -1, 3)});
  expectError(only.glb(), Error::kMalformedFile, "no triangles");
}

// A strip or fan of fewer than 3 indices draws nothing: vertices without a face are no mesh wfc codes from a glTF, nor one
// its glTF writer could give back (fuzz_read_glb found it). Beside a primitive
// that draws a triangle they are kept, as any unreferenced vertex is.
TEST(GltfRead, trianglePrimitivesThatDrawNoTriangleAreRefusedAlone) {
  Gltf g;
  const int p = g.data(kTriangle, kFloat, 3, "VEC3");
  const int two = g.data(bytesOf<uint16_t>({0, 1}), kUshort, 2, "SCALAR");
  g.mesh({primitive(p, two, 5), primitive(p, two, 6)});
  expectError(g.glb(), Error::kMalformedFile, "draw no triangle");

  Gltf beside;
  const int q = beside.data(kTriangle, kFloat, 3, "VEC3");
  const int r = beside.data(kTriangle, kFloat, 3, "VEC3");
  const int pair = beside.data(bytesOf<uint16_t>({0, 1}), kUshort, 2, "SCALAR");
  beside.mesh({primitive(q, pair, 5), primitive(r)});
  const Mesh out = readOk(beside.glb());
  EXPECT_EQ(out.vertexCount(), 6u);
  EXPECT_EQ(out.triangleCount(), 1u);
}

TEST(GltfRead, dracoCompressedPrimitiveIsRefusedSayingSo) {
  Gltf g;
  const int p = g.accessor(-1, kFloat, 3, "VEC3");
  const int v = g.view(std::string(16, '\0'));
  g.mesh({"{\"attributes\":{\"POSITION\":" + std::to_string(p) +
          "},\"extensions\":{\"KHR_draco_mesh_compression\":{\"bufferView\":" + std::to_string(v) +
          ",\"attributes\":{\"POSITION\":0}}}}"});
  g.extra = ",\"extensionsUsed\":[\"KHR_draco_mesh_compression\"],\"extensionsRequired\":[\"KHR_draco_mesh_compression\"]";
  expectError(g.glb(), Error::kUnsupportedFileFormat, "Draco-compressed");
}

// ---------------------------------------------------------------------------
// Broken files: a clear error each.

Gltf oneTriangle() {
  Gltf g;
  const int p = g.data(kTriangle, kFloat, 3, "VEC3");
  const int i = g.data(bytesOf<uint16_t>({0, 1, 2}), kUshort, 3, "SCALAR");
  g.mesh({primitive(p, i)});
  g.node("\"mesh\":0");
  return g;
}

TEST(GltfBroken, indexOutOfRange) {
  Gltf g = oneTriangle();
  g.bin.replace(36, 2, bytesOf<uint16_t>({3}));
  expectError(g.glb(), Error::kInvalidMesh, "index 3 (at 0) is out of range for 3 vertices");
}

TEST(GltfBroken, accessorPastTheEndOfItsBufferView) {
  Gltf g = oneTriangle();
  g.accessors[0] = "{\"bufferView\":0,\"componentType\":5126,\"count\":4,\"type\":\"VEC3\"}";
  expectError(g.glb(), Error::kMalformedFile, "run past the end of bufferViews[0]");
  g.accessors[0] = "{\"bufferView\":0,\"byteOffset\":4,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}";
  expectError(g.glb(), Error::kMalformedFile, "run past the end of bufferViews[0]");
}

TEST(GltfBroken, bufferViewPastTheEndOfItsBuffer) {
  Gltf g = oneTriangle();
  g.views[1] = "{\"buffer\":0,\"byteOffset\":36,\"byteLength\":600}";
  expectError(g.glb(), Error::kMalformedFile, "runs past the end of buffer 0");
}

TEST(GltfBroken, byteStrideSmallerThanTheElement) {
  Gltf g = oneTriangle();
  g.views[0] = "{\"buffer\":0,\"byteOffset\":0,\"byteLength\":36,\"byteStride\":8}";
  expectError(g.glb(), Error::kMalformedFile, "byteStride 8 is less than the element's 12 bytes");
}

TEST(GltfBroken, missingBufferAndMissingAccessor) {
  Gltf g = oneTriangle();
  g.views[0] = "{\"buffer\":3,\"byteOffset\":0,\"byteLength\":36}";
  expectError(g.glb(), Error::kMalformedFile, "buffer 3, which does not exist");
  Gltf h = oneTriangle();
  h.meshes[0] = "{\"primitives\":[" + primitive(7) + "]}";
  expectError(h.glb(), Error::kMalformedFile, "accessor 7 does not exist");
  // A .gltf whose buffer has no uri and no GLB chunk to be.
  Gltf k = oneTriangle();
  expectError(k.json(), Error::kMalformedFile, "buffer", MeshFileFormat::kGltf);
}

TEST(GltfBroken, wrongJsonTypes) {
  Gltf g = oneTriangle();
  g.accessors[0] = "{\"bufferView\":0,\"byteOffset\":\"4\",\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}";
  expectError(g.glb(), Error::kMalformedFile, "accessors[0].byteOffset is not a non-negative integer");
  g = oneTriangle();
  g.accessors[0] = "{\"bufferView\":0,\"componentType\":5126,\"count\":\"3\",\"type\":\"VEC3\"}";
  expectError(g.glb(), Error::kMalformedFile, "accessors[0].count");
  g = oneTriangle();
  g.meshes[0] = "{\"primitives\":{\"attributes\":{}}}";
  expectError(g.glb(), Error::kMalformedFile, "meshes[0].primitives is not an array");
  g = oneTriangle();
  g.nodes[0] = "{\"mesh\":0,\"translation\":[1,2]}";
  expectError(g.glb(), Error::kMalformedFile, "translation does not have 3 numbers");
  g = oneTriangle();
  g.meshes[0] = "{\"primitives\":[{\"attributes\":{\"POSITION\":-1}}]}";
  expectError(g.glb(), Error::kMalformedFile, "POSITION is not an accessor index");
  expectError("[1,2,3]", Error::kMalformedFile, "glTF", MeshFileFormat::kGltf);
  expectError("{\"asset\":{\"version\":\"2.0\"", Error::kMalformedFile, "does not parse", MeshFileFormat::kGltf);
  expectError("{\"asset\":{\"version\":\"1.0\"}}", Error::kMalformedFile, "only glTF 2.x", MeshFileFormat::kGltf);
}

TEST(GltfBroken, deeplyNestedJsonIsRefusedBeforeItIsCopied) {
  Gltf g = oneTriangle();
  g.extra = ",\"extras\":" + std::string(100000, '[') + std::string(100000, ']');
  expectError(g.glb(), Error::kMalformedFile, "nests deeper than");
}

TEST(GltfBroken, nanPositionIsAnInvalidMesh) {
  Gltf g = oneTriangle();
  g.bin.replace(16, 4, floats({std::numeric_limits<float>::quiet_NaN()}));
  expectError(g.glb(), Error::kInvalidMesh, "POSITION 1 has a NaN or infinite coordinate");
  // Or one that a transform makes infinite.
  Gltf h = oneTriangle();
  h.nodes[0] = "{\"mesh\":0,\"scale\":[1e300,1,1]}";
  expectError(h.glb(), Error::kInvalidMesh, "after its node's transform");
}

TEST(GltfBroken, nodeCyclesAndMissingNodes) {
  Gltf g = oneTriangle();
  g.nodes[0] = "{\"mesh\":0,\"children\":[0]}";
  expectError(g.glb(), Error::kMalformedFile, "reached twice");
  g = oneTriangle();
  g.nodes[0] = "{\"mesh\":0,\"children\":[5]}";
  expectError(g.glb(), Error::kMalformedFile, "node 5 does not exist");
}

TEST(GltfBroken, unknownModeAndTriangleListNotAMultipleOfThree) {
  Gltf g = oneTriangle();
  g.meshes[0] = "{\"primitives\":[" + primitive(0, 1, 9) + "]}";
  expectError(g.glb(), Error::kMalformedFile, "mode 9");
  Gltf h;
  const int p = h.data(floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}), kFloat, 4, "VEC3");
  h.mesh({primitive(p)});
  expectError(h.glb(), Error::kMalformedFile, "not a multiple of 3");
}

TEST(GltfBroken, glbContainerLies) {
  const std::string good = oneTriangle().glb();
  Mesh mesh;
  ASSERT_TRUE(wfc::readMesh(good, MeshFileFormat::kGlb, "t", mesh).ok());
  // Total length.
  std::string bad = good;
  bad.replace(8, 4, bytesOf<uint32_t>({uint32_t(good.size() + 8)}));
  expectError(bad, Error::kMalformedFile, "truncated");
  // The BIN chunk's length, 8 bytes past the end (tinygltf 2.7 would read them).
  const uint32_t json_length = *reinterpret_cast<const uint32_t*>(good.data() + 12);
  bad = good;
  const size_t bin_header = 20 + json_length;
  const uint32_t bin_length = *reinterpret_cast<const uint32_t*>(good.data() + bin_header);
  bad.replace(bin_header, 4, bytesOf<uint32_t>({bin_length + 8}));
  expectError(bad, Error::kMalformedFile, "GLB chunk 1 says");
  // The JSON chunk's length.
  bad = good;
  bad.replace(12, 4, bytesOf<uint32_t>({0xFFFFFFF0u}));
  expectError(bad, Error::kMalformedFile, "GLB chunk 0 says");
  // Version 1.
  bad = good;
  bad[4] = 1;
  expectError(bad, Error::kMalformedFile, "GLB version 1");
  // A second JSON chunk where BIN belongs.
  bad = good;
  bad.replace(bin_header + 4, 4, bytesOf<uint32_t>({0x4E4F534A}));
  expectError(bad, Error::kMalformedFile, "second JSON or BIN chunk");
}

TEST(GltfBroken, everyTruncationOfAGlbIsAnError) {
  const std::string good = oneTriangle().glb();
  for (size_t n = 1; n < good.size(); ++n) {
    const std::string prefix = good.substr(0, n);  // a buffer of its own, so ASan sees overreads
    Mesh mesh;
    const Status st = wfc::readMesh(prefix, MeshFileFormat::kGlb, "t", mesh);
    EXPECT_EQ(st.code, Error::kMalformedFile) << n << ": " << st.message;
  }
}

// A file with most of what the reader handles, each byte replaced in turn:
// an error or a valid mesh, never a crash (run under ASan in CI).
TEST(GltfBroken, everyByteReplacedIsAnErrorOrAValidMesh) {
  Gltf g;
  const int v = g.view(floats({0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1, 1, 1, 0, 0, 0, 1}), 24);
  const int p = g.accessor(v, kFloat, 4, "VEC3");
  const int n = g.accessor(v, kFloat, 4, "VEC3", ",\"byteOffset\":12");
  const int si = g.view(bytesOf<uint16_t>({1, 0}));
  const int sv = g.view(floats({2, 2, 2}));
  const int sp = g.accessor(g.view(floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0})), kFloat, 4, "VEC3",
                            ",\"sparse\":{\"count\":1,\"indices\":{\"bufferView\":" + std::to_string(si) +
                                ",\"componentType\":5123},\"values\":{\"bufferView\":" + std::to_string(sv) + "}}");
  const int c = g.data(bytesOf<uint8_t>({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16}), kUbyte, 4, "VEC4",
                       ",\"normalized\":true");
  const int idx = g.data(bytesOf<uint8_t>({0, 1, 2, 3}), kUbyte, 4, "SCALAR");
  g.mesh({primitive(p, idx, 5, ",\"NORMAL\":" + std::to_string(n) + ",\"COLOR_0\":" + std::to_string(c)),
          primitive(sp, -1, 6)});
  const int child = g.node("\"mesh\":0,\"scale\":[1,2,-1]", false);
  g.node("\"rotation\":[0,0.6,0,0.8],\"children\":[" + std::to_string(child) + "]");
  const std::string good = g.glb();
  ASSERT_TRUE(wfc::readMesh(good, MeshFileFormat::kGlb, "t", *std::make_unique<Mesh>()).ok());
  size_t accepted = 0;
  for (size_t i = 0; i < good.size(); ++i)
    for (char replacement : {'\0', '\xff', '9', '"', '{', '-'}) {
      if (good[i] == replacement) continue;
      std::string bad = good;
      bad[i] = replacement;
      Mesh mesh;
      const Status st = wfc::readMesh(bad, MeshFileFormat::kGlb, "t", mesh);
      if (!st.ok()) {
        EXPECT_FALSE(st.message.empty());
        continue;
      }
      ++accepted;
      for (uint32_t t : mesh.triangles) ASSERT_LT(t, mesh.vertexCount()) << "byte " << i;
      for (float x : mesh.positions) ASSERT_TRUE(std::isfinite(x)) << "byte " << i;
      for (const VertexAttribute& a : mesh.attributes)
        ASSERT_EQ(a.data.size(), mesh.vertexCount() * a.components * wfc::attributeTypeSize(a.type)) << "byte " << i;
    }
  EXPECT_GT(accepted, 0u);  // some bytes (values in the buffer) change nothing the reader refuses
}

TEST(GltfBroken, dataUrisThatLie) {
  const Gltf g = oneTriangle();
  std::string json = g.dataUriJson();
  const size_t at = json.find(";base64,") + 8;
  std::string bad = json;
  bad[at + 3] = '*';
  expectError(bad, Error::kMalformedFile, "not base64", MeshFileFormat::kGltf);
  bad = json;
  bad.replace(bad.find("\"byteLength\":42"), 15, "\"byteLength\":48");
  expectError(bad, Error::kMalformedFile, "byteLength says 48", MeshFileFormat::kGltf);
  // A second buffer without a uri is no BIN chunk, in a GLB or not.
  Gltf two = oneTriangle();
  two.extra = "";
  std::string glb_json = two.json();
  glb_json.replace(glb_json.find("}]", glb_json.find("\"buffers\"")), 2, "},{\"byteLength\":4}]");
  expectError(glb_json, Error::kMalformedFile, "buffers[0] has no uri", MeshFileFormat::kGltf);
}

TEST(GltfRead, severalDataUriBuffers) {
  // Positions in buffer 1 (tinygltf decodes it), indices in buffer 0 (decoded by wfc).
  const std::string positions = Gltf::base64(kTriangle);
  const std::string indices = Gltf::base64(bytesOf<uint16_t>({0, 1, 2, 0}));
  const std::string json =
      "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"byteLength\":8,\"uri\":\"data:application/octet-stream;base64," +
      indices + "\"},{\"byteLength\":36,\"uri\":\"data:application/octet-stream;base64," + positions +
      "\"}],\"bufferViews\":[{\"buffer\":0,\"byteLength\":6},{\"buffer\":1,\"byteLength\":36}],"
      "\"accessors\":[{\"bufferView\":0,\"componentType\":5123,\"count\":3,\"type\":\"SCALAR\"},"
      "{\"bufferView\":1,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}],"
      "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":1},\"indices\":0}]}]}";
  const Mesh out = readOk(json, MeshFileFormat::kGltf);
  EXPECT_EQ(out.positions, (std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}));
  EXPECT_EQ(out.triangles, (std::vector<uint32_t>{0, 1, 2}));
}

TEST(GltfBroken, externalBuffersFromBytesAreAClearError) {
  const Gltf g = oneTriangle();
  expectError(g.json("mesh.bin"), Error::kMalformedFile, "a glTF read from bytes has no folder",
              MeshFileFormat::kGltf);
}

// ---------------------------------------------------------------------------
// Files beside the .gltf.

class GltfFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("wfc_gltf_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_ / "sub" / "deeper");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& bytes) {
    const std::filesystem::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p.string();
  }
  std::filesystem::path dir_;
};

TEST_F(GltfFiles, externalBufferBesideTheGltfIsRead) {
  const Gltf g = oneTriangle();
  write("mesh.bin", g.bin);
  write("sub/deeper/mesh%20two.bin", g.bin);
  Mesh mesh;
  std::vector<MeshNotice> notices;
  Status st = wfc::readMeshFile(write("a.gltf", g.json("mesh.bin")), mesh, notices);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_EQ(mesh.triangleCount(), 1u);
  // In a subfolder, percent-encoded: the file is "mesh two.bin".
  write("sub/deeper/mesh two.bin", g.bin);
  st = wfc::readMeshFile(write("b.gltf", g.json("sub/deeper/mesh%20two.bin")), mesh, notices);
  ASSERT_TRUE(st.ok()) << st.message;
}

TEST_F(GltfFiles, bufferUrisOutsideTheFolderAreRefused) {
  const Gltf g = oneTriangle();
  write("mesh.bin", g.bin);
  const std::string absolute = (dir_ / "mesh.bin").string();
  for (const std::string& uri : {std::string("../mesh.bin"), std::string("%2e%2e/mesh.bin"), absolute,
                                 std::string("file:///etc/passwd"), std::string("deeper/../../mesh.bin")}) {
    Mesh mesh;
    const Status st = wfc::readMeshFile(write("sub/a.gltf", g.json(uri)), mesh);
    EXPECT_EQ(st.code, Error::kMalformedFile) << uri << ": " << st.message;
    EXPECT_NE(st.message.find("not a file in the glTF's own folder"), std::string::npos) << st.message;
  }
  // A missing file beside it.
  Mesh mesh;
  const Status st = wfc::readMeshFile(write("c.gltf", g.json("missing.bin")), mesh);
  EXPECT_EQ(st.code, Error::kMalformedFile);
  EXPECT_NE(st.message.find("missing.bin"), std::string::npos) << st.message;
}

// ---------------------------------------------------------------------------
// The writer.

Mesh attributeMesh(size_t vertices) {
  Mesh m;
  for (size_t i = 0; i < vertices; ++i) {
    m.positions.push_back(float(i % 97) * 0.25f);
    m.positions.push_back(float(i / 97) * 0.5f);
    m.positions.push_back(float(i % 7) - 3.125f);
  }
  for (uint32_t i = 0; i + 2 < vertices; ++i) {
    m.triangles.push_back(i);
    m.triangles.push_back(i + 1);
    m.triangles.push_back(i + 2);
  }
  auto add = [&](const char* name, AttributeKind kind, AttributeType type, uint32_t components) {
    VertexAttribute a;
    a.name = name;
    a.kind = kind;
    a.type = type;
    a.components = components;
    a.data.resize(vertices * components * wfc::attributeTypeSize(type));
    for (size_t i = 0; i < a.data.size(); ++i) a.data[i] = uint8_t(i * 37 + 11);
    if (type == AttributeType::kFloat32)
      for (size_t i = 0; i < a.data.size() / 4; ++i) a.values<float>()[i] = float(i % 13) / 8 - 0.75f;
    m.attributes.push_back(std::move(a));
    return &m.attributes.back();
  };
  VertexAttribute* n = add("normal", AttributeKind::kNormal, AttributeType::kFloat32, 3);
  for (size_t i = 0; i < vertices; ++i) {
    const float v[3] = {0.6f, 0, 0.8f};
    std::memcpy(n->values<float>() + 3 * i, v, 12);
  }
  add("texcoord", AttributeKind::kTexCoord, AttributeType::kFloat32, 2);
  add("texcoord1", AttributeKind::kTexCoord, AttributeType::kUint16, 2);
  add("color", AttributeKind::kColor, AttributeType::kUint8, 3);
  add("label", AttributeKind::kGeneric, AttributeType::kInt16, 3);
  add("flags", AttributeKind::kGeneric, AttributeType::kUint8, 1);
  add("weight", AttributeKind::kGeneric, AttributeType::kFloat32, 2);
  add("TANGENT", AttributeKind::kGeneric, AttributeType::kInt8, 4);
  return m;
}

void expectSameMesh(const Mesh& a, const Mesh& b) {
  EXPECT_EQ(a.positions.size(), b.positions.size());
  EXPECT_EQ(std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * 4), 0);
  EXPECT_EQ(a.triangles, b.triangles);
  ASSERT_EQ(a.attributes.size(), b.attributes.size());
  for (size_t i = 0; i < a.attributes.size(); ++i) {
    EXPECT_EQ(a.attributes[i].name, b.attributes[i].name);
    EXPECT_EQ(a.attributes[i].kind, b.attributes[i].kind) << a.attributes[i].name;
    EXPECT_EQ(a.attributes[i].type, b.attributes[i].type) << a.attributes[i].name;
    EXPECT_EQ(a.attributes[i].components, b.attributes[i].components) << a.attributes[i].name;
    EXPECT_EQ(a.attributes[i].data, b.attributes[i].data) << a.attributes[i].name;
  }
}

TEST(GltfWrite, roundTripIsBitForBit) {
  for (size_t vertices : {3u, 1000u, 70000u}) {  // 70000: uint32 indices
    const Mesh mesh = attributeMesh(vertices);
    for (MeshFileFormat format : {MeshFileFormat::kGlb, MeshFileFormat::kGltf}) {
      std::string bytes;
      const Status st = wfc::writeMesh(mesh, format, bytes);
      ASSERT_TRUE(st.ok()) << st.message;
      std::vector<MeshNotice> notices;
      const Mesh back = readOk(bytes, format, notices);
      EXPECT_TRUE(notices.empty());
      expectSameMesh(mesh, back);
    }
  }
}

TEST(GltfWrite, glbLayoutIsAligned) {
  const Mesh mesh = attributeMesh(5);
  std::string glb;
  ASSERT_TRUE(wfc::writeMesh(mesh, MeshFileFormat::kGlb, glb).ok());
  ASSERT_GE(glb.size(), 28u);
  EXPECT_EQ(glb.substr(0, 4), "glTF");
  EXPECT_EQ(glb.size() % 4, 0u);
  uint32_t length, json_length;
  std::memcpy(&length, glb.data() + 8, 4);
  std::memcpy(&json_length, glb.data() + 12, 4);
  EXPECT_EQ(length, glb.size());
  EXPECT_EQ(json_length % 4, 0u);
  uint32_t bin_length;
  std::memcpy(&bin_length, glb.data() + 20 + json_length, 4);
  EXPECT_EQ(bin_length % 4, 0u);
  EXPECT_EQ(20 + json_length + 8 + bin_length, glb.size());
  // Elements of 3 bytes (the colour) and 6 (the label) are padded to 4 and 8.
  const std::string json = glb.substr(20, json_length);
  EXPECT_NE(json.find("\"byteStride\":4"), std::string::npos) << json;
  EXPECT_NE(json.find("\"byteStride\":8"), std::string::npos) << json;
  EXPECT_NE(json.find("\"_label\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"COLOR_0\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"TEXCOORD_1\""), std::string::npos) << json;
}

TEST(GltfWrite, whatGltfCannotHoldIsRefusedOrDropped) {
  Mesh mesh = attributeMesh(4);
  VertexAttribute wide;
  wide.name = "id";
  wide.kind = AttributeKind::kGeneric;
  wide.type = AttributeType::kUint32;
  wide.components = 1;
  wide.data.assign(16, 1);
  mesh.attributes.push_back(wide);
  std::string bytes;
  Status st = wfc::writeMesh(mesh, MeshFileFormat::kGlb, bytes);
  EXPECT_EQ(st.code, Error::kUnrepresentable);
  EXPECT_NE(st.message.find("'id'"), std::string::npos) << st.message;
  EXPECT_NE(st.message.find("32-bit"), std::string::npos) << st.message;
  wfc::MeshWriteOptions drop;
  drop.drop_unrepresentable_attributes = true;
  std::vector<MeshNotice> dropped;
  st = wfc::writeMesh(mesh, MeshFileFormat::kGlb, drop, bytes, dropped);
  ASSERT_TRUE(st.ok()) << st.message;
  ASSERT_EQ(dropped.size(), 1u);
  EXPECT_EQ(readOk(bytes).attributes.size(), mesh.attributes.size() - 1);

  // A normal that is no unit vector, a NaN value.
  Mesh odd = attributeMesh(4);
  odd.attributes[0].values<float>()[0] = 2;
  st = wfc::writeMesh(odd, MeshFileFormat::kGlb, bytes);
  EXPECT_EQ(st.code, Error::kUnrepresentable);
  EXPECT_NE(st.message.find("unit"), std::string::npos) << st.message;
  odd = attributeMesh(4);
  odd.attributes[1].values<float>()[3] = std::numeric_limits<float>::quiet_NaN();
  st = wfc::writeMesh(odd, MeshFileFormat::kGlb, bytes);
  EXPECT_EQ(st.code, Error::kUnrepresentable);
  EXPECT_NE(st.message.find("NaN"), std::string::npos) << st.message;

  // Vertices without faces.
  Mesh points;
  points.positions = {0, 0, 0, 1, 1, 1};
  EXPECT_EQ(wfc::writeMesh(points, MeshFileFormat::kGlb, bytes).code, Error::kUnrepresentable);
}

TEST(GltfWrite, emptyMeshRoundTrips) {
  std::string bytes;
  ASSERT_TRUE(wfc::writeMesh(Mesh(), MeshFileFormat::kGlb, bytes).ok());
  const Mesh back = readOk(bytes);
  EXPECT_EQ(back.vertexCount(), 0u);
}

TEST(GltfWrite, attributeNamesAreEscapedInTheJson) {
  Mesh mesh = attributeMesh(3);
  mesh.attributes.resize(1);
  VertexAttribute a;
  a.name = "quote\"back\\slash\ttab";
  a.kind = AttributeKind::kGeneric;
  a.type = AttributeType::kUint8;
  a.components = 1;
  a.data = {1, 2, 3};
  mesh.attributes.push_back(a);
  std::string bytes;
  ASSERT_TRUE(wfc::writeMesh(mesh, MeshFileFormat::kGltf, bytes).ok());
  expectSameMesh(mesh, readOk(bytes, MeshFileFormat::kGltf));
}

}  // namespace

namespace {

// fuzz_read_gltf (tests/fuzz/corpus/read_gltf/regression_texcoord_nan_then_set_1.gltf):
// "texcoord" with a NaN is left out, and "texcoord1", written as TEXCOORD_0,
// read back as "texcoord", with the other set's name.
// One triangle with float32 texture sets of the given names and values.
Mesh triangleWithTexcoords(const std::vector<std::pair<const char*, std::vector<float>>>& sets) {
  Mesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  m.triangles = {0, 1, 2};
  for (const auto& [name, uv] : sets) {
    VertexAttribute a{name, AttributeKind::kTexCoord, AttributeType::kFloat32, 2, {}};
    a.data.resize(uv.size() * sizeof(float));
    std::memcpy(a.data.data(), uv.data(), a.data.size());
    m.attributes.push_back(std::move(a));
  }
  return m;
}

TEST(GltfWrite, aSetNumberedDownToTheNumberOfOneLeftOutIsLeftOutToo) {
  const Mesh m = triangleWithTexcoords(
      {{"texcoord", {std::numeric_limits<float>::quiet_NaN(), 0, 1, 0, 0, 1}}, {"texcoord1", {0, 0, 1, 0, 0, 1}}});
  std::string bytes;
  const Status refused = wfc::writeMesh(m, MeshFileFormat::kGltf, bytes);
  EXPECT_EQ(refused.code, Error::kUnrepresentable);
  EXPECT_NE(refused.message.find("'texcoord'"), std::string::npos) << refused.message;
  wfc::MeshWriteOptions drop;
  drop.drop_unrepresentable_attributes = true;
  std::vector<MeshNotice> dropped;
  ASSERT_TRUE(wfc::writeMesh(m, MeshFileFormat::kGltf, drop, bytes, dropped).ok());
  ASSERT_EQ(dropped.size(), 2u);
  EXPECT_NE(dropped[1].message.find("reads back as 'texcoord'"), std::string::npos) << dropped[1].message;
  EXPECT_TRUE(readOk(bytes, MeshFileFormat::kGltf).attributes.empty());
}

TEST(GltfWrite, textureSetsKeepTheirNumbersWhateverTheMeshOrder) {
  // "texcoord1" before "texcoord": written as TEXCOORD_1 and TEXCOORD_0, so
  // each reads back under its own name with its own values.
  const Mesh m = triangleWithTexcoords({{"texcoord1", {10, 10, 11, 10, 10, 11}}, {"texcoord", {0, 0, 1, 0, 0, 1}}});
  std::string bytes;
  ASSERT_TRUE(wfc::writeMesh(m, MeshFileFormat::kGlb, wfc::MeshWriteOptions{}, bytes).ok());
  EXPECT_NE(bytes.find("\"TEXCOORD_1\""), std::string::npos);
  const Mesh back = readOk(bytes);
  ASSERT_EQ(back.attributes.size(), 2u);
  for (const VertexAttribute& b : back.attributes) {
    const VertexAttribute& a = b.name == "texcoord1" ? m.attributes[0] : m.attributes[1];
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.data, a.data) << b.name;
  }
}

}  // namespace

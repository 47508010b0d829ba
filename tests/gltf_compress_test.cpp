// wfc::compressGltf (wfc/gltf_compression.h; format-spec/gltf-extension.md):
// glTF files built by hand (support/gltf_builder.h) are compressed, and the
// output is read back here with nlohmann's JSON parser and wfc::decode: the
// extension's objects and names, the accessors stripped or kept, the buffer
// views still named carried over byte for byte, each stream decoding to the
// primitive's triangles and attribute values, and the primitives left alone
// with their reasons. The browser's reader of the same files is tested in
// web/test/node/gltf_cli.test.mjs.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/gltf_builder.h"
#include "wfc/gltf_compression.h"
#include "wfc/mesh_io.h"
#include "wfc/wfc.h"

namespace {

using Json = nlohmann::json;
using wfc_test::bytesOf;
using wfc_test::floats;
using wfc_test::Gltf;

constexpr int kUbyte = 5121, kShort = 5122, kUshort = 5123, kUint = 5125, kFloat = 5126;

// A parsed GLB: its JSON and BIN chunk.
struct Glb {
  Json json;
  std::string bin;
};

Glb parseGlb(const std::string& bytes) {
  Glb out;
  EXPECT_GE(bytes.size(), 20u);
  EXPECT_EQ(bytes.compare(0, 4, "glTF"), 0);
  uint32_t json_length = 0;
  std::memcpy(&json_length, bytes.data() + 12, 4);
  out.json = Json::parse(bytes.substr(20, json_length));
  const size_t bin_at = 20 + json_length;
  if (bytes.size() > bin_at + 8) {
    uint32_t bin_length = 0;
    std::memcpy(&bin_length, bytes.data() + bin_at, 4);
    out.bin = bytes.substr(bin_at + 8, bin_length);
  }
  return out;
}

// The bytes of buffer view v of a parsed GLB.
std::string viewBytes(const Glb& g, size_t v) {
  const Json& view = g.json["bufferViews"][v];
  return g.bin.substr(view.value("byteOffset", size_t(0)), view["byteLength"].get<size_t>());
}

// The stream of a compressed primitive, decoded.
wfc::Mesh decodedPrimitive(const Glb& g, size_t mesh, size_t primitive) {
  const Json& ext = g.json["meshes"][mesh]["primitives"][primitive]["extensions"]["WFC_mesh_compression"];
  const std::string stream = viewBytes(g, ext["bufferView"].get<size_t>());
  wfc::Mesh m;
  const wfc::Status st =
      wfc::decode(reinterpret_cast<const uint8_t*>(stream.data()), stream.size(), wfc::DecodeLimits{}, m);
  EXPECT_TRUE(st.ok()) << st.message;
  return m;
}

// Each triangle as its corners' positions, rotated to start at its smallest
// corner (winding kept), sorted: a mesh's faces whatever its vertex order.
std::vector<std::vector<float>> triangleSet(const std::vector<float>& positions, const std::vector<uint32_t>& index) {
  std::vector<std::vector<float>> out;
  for (size_t t = 0; t + 2 < index.size(); t += 3) {
    std::vector<std::vector<float>> c;
    for (int k = 0; k < 3; ++k)
      c.push_back({positions[3 * index[t + k]], positions[3 * index[t + k] + 1], positions[3 * index[t + k] + 2]});
    const size_t first = size_t(std::min_element(c.begin(), c.end()) - c.begin());
    std::vector<float> tri;
    for (int k = 0; k < 3; ++k) tri.insert(tri.end(), c[(first + k) % 3].begin(), c[(first + k) % 3].end());
    out.push_back(tri);
  }
  std::sort(out.begin(), out.end());
  return out;
}

wfc::GltfCompressOptions lossless() {
  wfc::GltfCompressOptions o;
  o.encode.lossless_positions = true;
  o.encode.normal_bits = o.encode.texcoord_bits = o.encode.color_bits = o.encode.generic_bits = 0;
  return o;
}

std::string compressOk(const std::string& in, const wfc::GltfCompressOptions& options, wfc::GltfCompressReport& report) {
  std::string out;
  const wfc::Status st = wfc::compressGltf(in, true, "t.glb", nullptr, options, out, report);
  EXPECT_TRUE(st.ok()) << st.message;
  return out;
}

// A quad (two triangles) with normals, texture coordinates and RGBA uchar
// colours; a LINES primitive over its own positions; an image in a buffer
// view and a material.
struct Scene {
  Gltf g;
  std::string quad = floats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0.5f});
  std::vector<uint32_t> quad_index = {0, 1, 2, 0, 2, 3};
  std::string image = std::string("\x89PNG not really an image, but bytes to carry", 45);
  std::string line_positions = floats({5, 5, 5, 6, 6, 6});
  Scene() {
    const int pos = g.data(quad, kFloat, 4, "VEC3", ",\"min\":[0,0,0],\"max\":[1,1,0.5]");
    const int nor = g.data(floats({0, 0, 1, 0, 0, 1, 0, 0.6f, 0.8f, 0, 0, 1}), kFloat, 4, "VEC3");
    const int uv = g.data(floats({0, 0, 1, 0, 1, 1, 0, 1}), kFloat, 4, "VEC2");
    const int col = g.data(bytesOf<uint8_t>({255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 128, 9, 9, 9, 9}), kUbyte, 4,
                           "VEC4", ",\"normalized\":true");
    const int idx = g.data(bytesOf<uint16_t>({0, 1, 2, 0, 2, 3}), kUshort, 6, "SCALAR");
    const int lpos = g.data(line_positions, kFloat, 2, "VEC3", ",\"min\":[5,5,5],\"max\":[6,6,6]");
    const int image_view = g.view(image);
    g.mesh({"{\"attributes\":{\"POSITION\":" + std::to_string(pos) + ",\"NORMAL\":" + std::to_string(nor) +
                ",\"TEXCOORD_0\":" + std::to_string(uv) + ",\"COLOR_0\":" + std::to_string(col) +
                "},\"indices\":" + std::to_string(idx) + ",\"material\":0}",
            "{\"attributes\":{\"POSITION\":" + std::to_string(lpos) + "},\"mode\":1}"});
    g.node("\"mesh\":0,\"name\":\"the quad\"");
    g.extra = ",\"materials\":[{\"name\":\"m\",\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}}]"
              ",\"textures\":[{\"source\":0}],\"images\":[{\"bufferView\":" +
              std::to_string(image_view) + ",\"mimeType\":\"image/png\"}],\"extras\":{\"kept\":true}";
  }
};

TEST(GltfCompress, TrianglesBecomeStreamsAndEverythingElseIsCarriedOver) {
  Scene s;
  wfc::GltfCompressReport report;
  const Glb out = parseGlb(compressOk(s.g.glb(), lossless(), report));
  const Json& j = out.json;
  EXPECT_EQ(j["extensionsUsed"], Json::array({"WFC_mesh_compression"}));
  EXPECT_EQ(j["extensionsRequired"], Json::array({"WFC_mesh_compression"}));
  EXPECT_EQ(j["extras"]["kept"], true);
  EXPECT_EQ(j["nodes"][0]["name"], "the quad");
  EXPECT_EQ(j["materials"][0]["name"], "m");
  ASSERT_EQ(j["buffers"].size(), 1u);
  EXPECT_EQ(j["buffers"][0]["byteLength"].get<size_t>(), out.bin.size());
  EXPECT_FALSE(j["buffers"][0].contains("uri"));

  const Json& quad = j["meshes"][0]["primitives"][0];
  const Json& ext = quad["extensions"]["WFC_mesh_compression"];
  EXPECT_EQ(ext["attributes"], Json::parse(R"({"NORMAL":0,"TEXCOORD_0":1,"COLOR_0":2})"));
  EXPECT_EQ(quad["material"], 0);
  for (const char* semantic : {"POSITION", "NORMAL", "TEXCOORD_0", "COLOR_0"})
    EXPECT_FALSE(j["accessors"][quad["attributes"][semantic].get<size_t>()].contains("bufferView")) << semantic;
  EXPECT_FALSE(j["accessors"][quad["indices"].get<size_t>()].contains("bufferView"));
  EXPECT_EQ(j["accessors"][quad["indices"].get<size_t>()]["componentType"], kUshort);
  EXPECT_EQ(j["accessors"][quad["attributes"]["COLOR_0"].get<size_t>()]["normalized"], true);

  // The stream: the quad's triangles and attribute bytes (lossless).
  const wfc::Mesh m = decodedPrimitive(out, 0, 0);
  std::vector<float> quad_positions(12);
  std::memcpy(quad_positions.data(), s.quad.data(), 48);
  EXPECT_EQ(triangleSet(m.positions, m.triangles), triangleSet(quad_positions, s.quad_index));
  ASSERT_EQ(m.attributes.size(), 3u);
  EXPECT_EQ(m.attributes[0].kind, wfc::AttributeKind::kNormal);
  EXPECT_EQ(m.attributes[1].kind, wfc::AttributeKind::kTexCoord);
  EXPECT_EQ(m.attributes[2].kind, wfc::AttributeKind::kColor);
  EXPECT_EQ(m.attributes[2].type, wfc::AttributeType::kUint8);
  EXPECT_EQ(m.attributes[2].components, 4u);

  // The LINES primitive and the image: their bytes where their views now are.
  const Json& lines = j["meshes"][0]["primitives"][1];
  EXPECT_FALSE(lines.contains("extensions"));
  const Json& lpos = j["accessors"][lines["attributes"]["POSITION"].get<size_t>()];
  EXPECT_EQ(viewBytes(out, lpos["bufferView"].get<size_t>()), s.line_positions);
  EXPECT_EQ(viewBytes(out, j["images"][0]["bufferView"].get<size_t>()), s.image);
  // Only the views still named, and the stream's.
  EXPECT_EQ(j["bufferViews"].size(), 3u);

  ASSERT_EQ(report.primitives.size(), 2u);
  EXPECT_TRUE(report.primitives[0].compressed);
  EXPECT_EQ(report.primitives[0].vertices, 4u);
  EXPECT_EQ(report.primitives[0].triangles, 2u);
  EXPECT_FALSE(report.primitives[1].compressed);
  EXPECT_NE(report.primitives[1].why_not.find("not TRIANGLES"), std::string::npos) << report.primitives[1].why_not;
}

TEST(GltfCompress, AFallbackKeepsTheDataAndIsNotRequired) {
  Scene s;
  wfc::GltfCompressOptions options = lossless();
  options.fallback = true;
  wfc::GltfCompressReport report;
  const Glb out = parseGlb(compressOk(s.g.glb(), options, report));
  EXPECT_EQ(out.json["extensionsUsed"], Json::array({"WFC_mesh_compression"}));
  EXPECT_FALSE(out.json.contains("extensionsRequired"));
  const Json& quad = out.json["meshes"][0]["primitives"][0];
  const Json& pos = out.json["accessors"][quad["attributes"]["POSITION"].get<size_t>()];
  EXPECT_EQ(viewBytes(out, pos["bufferView"].get<size_t>()), s.quad);
  EXPECT_TRUE(quad["extensions"].contains("WFC_mesh_compression"));
}

TEST(GltfCompress, MorphTargetsKeepTheVertexOrderAndUnindexedPrimitivesGetIndices) {
  Gltf g;
  const std::string tri = floats({0, 0, 0, 1, 0, 0, 0, 1, 0});
  const int pos = g.data(tri, kFloat, 3, "VEC3", ",\"min\":[0,0,0],\"max\":[1,1,0]");
  const int target = g.data(floats({0, 0, 1, 0, 0, 1, 0, 0, 1}), kFloat, 3, "VEC3", ",\"min\":[0,0,1],\"max\":[0,0,1]");
  const int soup = g.data(tri, kFloat, 3, "VEC3", ",\"min\":[0,0,0],\"max\":[1,1,0]");
  const int idx = g.data(bytesOf<uint32_t>({0, 1, 2}), kUint, 3, "SCALAR");
  g.mesh({"{\"attributes\":{\"POSITION\":" + std::to_string(pos) + "},\"indices\":" + std::to_string(idx) +
              ",\"targets\":[{\"POSITION\":" + std::to_string(target) + "}]}",
          "{\"attributes\":{\"POSITION\":" + std::to_string(soup) + "}}"});
  g.node("\"mesh\":0");
  wfc::GltfCompressReport report;
  const Glb out = parseGlb(compressOk(g.glb(), wfc::GltfCompressOptions{}, report));
  const Json& ext = out.json["meshes"][0]["primitives"][0]["extensions"]["WFC_mesh_compression"];
  const std::string stream = viewBytes(out, ext["bufferView"].get<size_t>());
  wfc::StreamInfo info;
  ASSERT_TRUE(wfc::readInfo(reinterpret_cast<const uint8_t*>(stream.data()), stream.size(), info).ok());
  EXPECT_TRUE(info.keep_order);
  // The target's data is still there, for the vertices in their order.
  const Json& t = out.json["accessors"][out.json["meshes"][0]["primitives"][0]["targets"][0]["POSITION"].get<size_t>()];
  EXPECT_TRUE(t.contains("bufferView"));

  const Json& unindexed = out.json["meshes"][0]["primitives"][1];
  ASSERT_TRUE(unindexed.contains("indices"));
  const Json& indices = out.json["accessors"][unindexed["indices"].get<size_t>()];
  EXPECT_EQ(indices["count"], 3);
  EXPECT_EQ(indices["componentType"], kUshort);
  EXPECT_EQ(decodedPrimitive(out, 0, 1).triangleCount(), 1u);
}

TEST(GltfCompress, QuantizedPositionsBecomeFloatsWithTheirBounds) {
  Gltf g;
  // KHR_mesh_quantization: normalized int16 positions.
  const int pos = g.data(bytesOf<int16_t>({0, 0, 0, 32767, 0, 0, 0, -32767, 0, 0}), kShort, 3, "VEC3",
                         ",\"normalized\":true,\"min\":[0,-32767,0],\"max\":[32767,0,0]");
  g.mesh({"{\"attributes\":{\"POSITION\":" + std::to_string(pos) + "}}"});
  g.node("\"mesh\":0");
  g.extra = ",\"extensionsUsed\":[\"KHR_mesh_quantization\"],\"extensionsRequired\":[\"KHR_mesh_quantization\"]";
  wfc::GltfCompressReport report;
  const Glb out = parseGlb(compressOk(g.glb(), lossless(), report));
  const Json& a = out.json["accessors"][out.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<size_t>()];
  EXPECT_EQ(a["componentType"], kFloat);
  EXPECT_FALSE(a.contains("normalized"));
  EXPECT_EQ(a["min"], Json::parse("[0,-1,0]"));
  EXPECT_EQ(a["max"], Json::parse("[1,0,0]"));
  const wfc::Mesh m = decodedPrimitive(out, 0, 0);
  EXPECT_EQ(triangleSet(m.positions, m.triangles), triangleSet({0, 0, 0, 1, 0, 0, 0, -1, 0}, {0, 1, 2}));
}

TEST(GltfCompress, SharedAndSparseAccessorsAreLeftWithTheirReasons) {
  Gltf g;
  const int pos = g.data(floats({0, 0, 0, 1, 0, 0, 0, 1, 0}), kFloat, 3, "VEC3", ",\"min\":[0,0,0],\"max\":[1,1,0]");
  const int sparse_index = g.view(bytesOf<uint8_t>({2, 0, 0, 0}));
  const int sparse_value = g.view(floats({0, 2, 0}));
  const int sparse = g.data(floats({0, 0, 0, 1, 0, 0, 0, 1, 0}), kFloat, 3, "VEC3",
                            ",\"min\":[0,0,0],\"max\":[1,2,0],\"sparse\":{\"count\":1,\"indices\":{\"bufferView\":" +
                                std::to_string(sparse_index) + ",\"componentType\":5121},\"values\":{\"bufferView\":" +
                                std::to_string(sparse_value) + "}}");
  g.mesh({"{\"attributes\":{\"POSITION\":" + std::to_string(pos) + "}}",
          "{\"attributes\":{\"POSITION\":" + std::to_string(pos) + "}}",
          "{\"attributes\":{\"POSITION\":" + std::to_string(sparse) + "}}"});
  g.node("\"mesh\":0");
  wfc::GltfCompressReport report;
  const Glb out = parseGlb(compressOk(g.glb(), wfc::GltfCompressOptions{}, report));
  ASSERT_EQ(report.primitives.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_FALSE(report.primitives[i].compressed);
    EXPECT_NE(report.primitives[i].why_not.find(i < 2 ? "shared" : "sparse"), std::string::npos)
        << report.primitives[i].why_not;
  }
  EXPECT_FALSE(out.json.contains("extensionsUsed"));
  // The sparse accessor's views are carried over with it.
  EXPECT_EQ(out.json["bufferViews"].size(), 4u);
}

TEST(GltfCompress, CompressedAndBrokenFilesAreRefused) {
  Scene s;
  s.g.extra +=
      ",\"extensionsUsed\":[\"KHR_draco_mesh_compression\"],\"extensionsRequired\":[\"KHR_draco_mesh_compression\"]";
  std::string out = "untouched";
  wfc::GltfCompressReport report;
  wfc::Status st = wfc::compressGltf(s.g.glb(), true, "d.glb", nullptr, wfc::GltfCompressOptions{}, out, report);
  EXPECT_EQ(st.code, wfc::Error::kUnsupportedFileFormat);
  EXPECT_NE(st.message.find("Draco"), std::string::npos) << st.message;
  EXPECT_EQ(out, "untouched");

  Scene t;
  std::string glb = t.g.glb();
  st = wfc::compressGltf(glb.substr(0, glb.size() - 7), true, "cut.glb", nullptr, wfc::GltfCompressOptions{}, out,
                         report);
  EXPECT_EQ(st.code, wfc::Error::kMalformedFile) << st.message;
  st = wfc::compressGltf("{\"asset\":{}}", false, "bad.gltf", nullptr, wfc::GltfCompressOptions{}, out, report);
  EXPECT_EQ(st.code, wfc::Error::kMalformedFile) << st.message;
  EXPECT_EQ(out, "untouched");
}

TEST(GltfCompress, AGltfOutputHoldsItsBufferInADataUri) {
  Scene s;
  wfc::GltfCompressOptions options;
  options.binary = false;
  std::string out;
  wfc::GltfCompressReport report;
  ASSERT_TRUE(wfc::compressGltf(s.g.glb(), true, "t.glb", nullptr, options, out, report).ok());
  const Json j = Json::parse(out);
  ASSERT_EQ(j["buffers"].size(), 1u);
  EXPECT_EQ(j["buffers"][0]["uri"].get<std::string>().rfind("data:application/octet-stream;base64,", 0), 0u);
}

}  // namespace

namespace {

// A mesh's triangles as the values of their corners (position and every
// attribute's bytes), rotated to the smallest corner and sorted: the same
// mesh whatever its vertex order.
std::vector<std::string> cornerTriangles(const wfc::Mesh& m) {
  auto corner = [&](uint32_t v) {
    std::string c(reinterpret_cast<const char*>(&m.positions[3 * size_t(v)]), 12);
    for (const wfc::VertexAttribute& a : m.attributes) {
      const size_t size = a.data.size() / m.vertexCount();
      c += a.name + std::string(reinterpret_cast<const char*>(a.data.data()) + size * v, size);
    }
    return c;
  };
  std::vector<std::string> out;
  for (size_t t = 0; t + 2 < m.triangles.size(); t += 3) {
    std::string c[3] = {corner(m.triangles[t]), corner(m.triangles[t + 1]), corner(m.triangles[t + 2])};
    const int first = int(std::min_element(c, c + 3) - c);
    out.push_back(c[first] + "|" + c[(first + 1) % 3] + "|" + c[(first + 2) % 3]);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(GltfCompress, WfcsOwnReaderReadsTheStreamsBack) {
  Scene s;
  wfc::GltfCompressReport report;
  const std::string compressed = compressOk(s.g.glb(), lossless(), report);
  wfc::Mesh original, back;
  ASSERT_TRUE(wfc::readMesh(s.g.glb(), wfc::MeshFileFormat::kGlb, "in.glb", original).ok());
  const wfc::Status st = wfc::readMesh(compressed, wfc::MeshFileFormat::kGlb, "out.glb", back);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_EQ(back.vertexCount(), original.vertexCount());
  EXPECT_EQ(cornerTriangles(back), cornerTriangles(original));

  // A damaged stream is the stream's error, naming the primitive.
  std::string broken = compressed;
  broken[broken.size() - 6] = char(broken[broken.size() - 6] ^ 0x10);
  wfc::Mesh none;
  const wfc::Status bad = wfc::readMesh(broken, wfc::MeshFileFormat::kGlb, "bad.glb", none);
  EXPECT_EQ(bad.code, wfc::Error::kChecksumMismatch) << bad.message;
  EXPECT_NE(bad.message.find("meshes[0].primitives[0] (WFC_mesh_compression)"), std::string::npos) << bad.message;
}

}  // namespace

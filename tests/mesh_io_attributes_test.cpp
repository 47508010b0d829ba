// Vertex attributes in mesh files (wfc/mesh_io.h): what each reader makes of
// PLY vertex properties, OBJ vn/vt and vertex colours, COFF/NOFF/STOFF, what
// stays dropped and why, and that each writer gives back what its reader
// reads, bit for bit, or refuses what its format cannot hold. Files are
// written by hand here; expected values come from the text, not the loader.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "wfc/mesh_io.h"
#include "wfc/wfc.h"

namespace {

using wfc::AttributeKind;
using wfc::AttributeType;
using wfc::Error;
using wfc::Mesh;
using wfc::MeshFileFormat;
using wfc::MeshNotice;
using wfc::MeshNoticeKind;
using wfc::VertexAttribute;

struct Bytes {
  std::string data;
  Bytes& text(const std::string& s) { data += s; return *this; }
  Bytes& i8(int8_t v) { return raw(&v, 1); }
  Bytes& u8(uint8_t v) { return raw(&v, 1); }
  Bytes& i16(int16_t v) { return raw(&v, 2); }
  Bytes& u16(uint16_t v) { return raw(&v, 2); }
  Bytes& i32(int32_t v) { return raw(&v, 4); }
  Bytes& u32(uint32_t v) { return raw(&v, 4); }
  Bytes& f32(float v) { return raw(&v, 4); }
  Bytes& f64(double v) { return raw(&v, 8); }
  Bytes& raw(const void* p, size_t n) { data.append(static_cast<const char*>(p), n); return *this; }
};

std::string kindsOf(const std::vector<MeshNotice>& notices) {
  std::string kinds;
  for (const MeshNotice& n : notices) kinds += std::string(wfc::meshNoticeName(n.kind)) + ": " + n.message + "; ";
  return kinds;
}

Mesh load(const std::string& bytes, MeshFileFormat format, std::vector<MeshNotice>& notices) {
  Mesh mesh;
  const wfc::Status status = wfc::readMesh(bytes, format, "test", mesh, notices);
  EXPECT_TRUE(status.ok()) << status.message;
  return mesh;
}

Mesh load(const std::string& bytes, MeshFileFormat format) {
  std::vector<MeshNotice> notices;
  return load(bytes, format, notices);
}

wfc::Status loadStatus(const std::string& bytes, MeshFileFormat format) {
  Mesh mesh;
  const wfc::Status status = wfc::readMesh(bytes, format, "test", mesh);
  if (!status.ok()) {
    EXPECT_TRUE(mesh.attributes.empty());
  }
  return status;
}

const MeshNotice* findNotice(const std::vector<MeshNotice>& notices, MeshNoticeKind kind) {
  for (const MeshNotice& n : notices)
    if (n.kind == kind) return &n;
  return nullptr;
}

std::string namesOf(const Mesh& mesh) {
  std::string names;
  for (const VertexAttribute& a : mesh.attributes)
    names += a.name + "(" + wfc::attributeKindName(a.kind) + " " + wfc::attributeTypeName(a.type) + " x" +
             std::to_string(a.components) + ") ";
  return names;
}

const VertexAttribute* findAttribute(const Mesh& mesh, const std::string& name) {
  for (const VertexAttribute& a : mesh.attributes)
    if (a.name == name) return &a;
  return nullptr;
}

// The attribute of that name, checked to have this kind, type and component
// count and one value per vertex; nullptr (and a failure) otherwise.
const VertexAttribute* expectAttribute(const Mesh& mesh, const std::string& name, AttributeKind kind,
                                       AttributeType type, uint32_t components) {
  const VertexAttribute* a = findAttribute(mesh, name);
  EXPECT_NE(a, nullptr) << "no attribute '" << name << "' among: " << namesOf(mesh);
  if (!a) return nullptr;
  EXPECT_EQ(a->kind, kind) << name;
  EXPECT_EQ(a->type, type) << name;
  EXPECT_EQ(a->components, components) << name;
  EXPECT_EQ(a->data.size(), mesh.vertexCount() * components * wfc::attributeTypeSize(type)) << name;
  if (a->kind != kind || a->type != type || a->components != components ||
      a->data.size() != mesh.vertexCount() * components * wfc::attributeTypeSize(type))
    return nullptr;
  return a;
}

template <typename T>
std::vector<T> valuesOf(const VertexAttribute& a) {
  std::vector<T> values(a.data.size() / sizeof(T));
  if (!values.empty()) std::memcpy(values.data(), a.data.data(), a.data.size());
  return values;
}

uint32_t bitsOf(float value) {
  uint32_t bits;
  std::memcpy(&bits, &value, 4);
  return bits;
}

std::vector<uint32_t> floatBits(const std::vector<float>& values) {
  std::vector<uint32_t> bits;
  for (float v : values) bits.push_back(bitsOf(v));
  return bits;
}

// Three vertices and one face, with the vertex properties and values given
// (one line per vertex).
std::string asciiPly(const std::string& properties, const std::string& rows) {
  return "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n" +
         properties + "element face 1\nproperty list uchar int vertex_indices\nend_header\n" + rows + "3 0 1 2\n";
}

const float kSqrtHalf = 0.70710677f;

// ---------------------------------------------------------------------------
// PLY reader

TEST(MeshIoAttributes, plyNormalsBecomeOneNormalAttribute) {
  const std::string ascii =
      asciiPly("property float nx\nproperty float ny\nproperty float nz\n",
               "0 0 0 0 0 1\n1 0 0 0.70710677 0.70710677 0\n0 1 0 -1 0 -0\n");
  std::vector<MeshNotice> notices;
  Mesh mesh = load(ascii, MeshFileFormat::kPly, notices);
  EXPECT_TRUE(notices.empty()) << kindsOf(notices);
  ASSERT_EQ(mesh.attributes.size(), 1u) << namesOf(mesh);
  const VertexAttribute* normal = expectAttribute(mesh, "normal", AttributeKind::kNormal, AttributeType::kFloat32, 3);
  ASSERT_NE(normal, nullptr);
  EXPECT_EQ(floatBits(valuesOf<float>(*normal)), floatBits({0, 0, 1, kSqrtHalf, kSqrtHalf, 0, -1, 0, -0.0f}));

  // normal_x normal_y normal_z, as doubles, in binary and between other properties.
  Bytes b;
  b.text("ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty double normal_x\nproperty float x\n"
         "property double normal_y\nproperty float y\nproperty float z\nproperty double normal_z\nend_header\n");
  b.f64(1).f32(0).f64(0).f32(0).f32(0).f64(0);
  b.f64(0.5).f32(1).f64(-0.25).f32(2).f32(3).f64(0.125);
  mesh = load(b.data, MeshFileFormat::kPly, notices);
  EXPECT_TRUE(notices.empty()) << kindsOf(notices);
  EXPECT_EQ(mesh.positions, (std::vector<float>{0, 0, 0, 1, 2, 3}));
  normal = expectAttribute(mesh, "normal", AttributeKind::kNormal, AttributeType::kFloat32, 3);
  ASSERT_NE(normal, nullptr);
  EXPECT_EQ(valuesOf<float>(*normal), (std::vector<float>{1, 0, 0, 0.5f, -0.25f, 0.125f}));
}

TEST(MeshIoAttributes, plyColoursBecomeAColorAttributeInTheirType) {
  Mesh mesh = load(asciiPly("property uchar red\nproperty uchar green\nproperty uchar blue\n",
                            "0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 1 2 3\n"),
                   MeshFileFormat::kPly);
  const VertexAttribute* color = expectAttribute(mesh, "color", AttributeKind::kColor, AttributeType::kUint8, 3);
  ASSERT_NE(color, nullptr);
  EXPECT_EQ(valuesOf<uint8_t>(*color), (std::vector<uint8_t>{255, 0, 0, 0, 255, 0, 1, 2, 3}));

  mesh = load(asciiPly("property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n",
                       "0 0 0 255 0 0 9\n1 0 0 0 255 0 8\n0 1 0 1 2 3 7\n"),
              MeshFileFormat::kPly);
  color = expectAttribute(mesh, "color", AttributeKind::kColor, AttributeType::kUint8, 4);
  ASSERT_NE(color, nullptr);
  EXPECT_EQ(valuesOf<uint8_t>(*color), (std::vector<uint8_t>{255, 0, 0, 9, 0, 255, 0, 8, 1, 2, 3, 7}));

  mesh = load(asciiPly("property ushort r\nproperty ushort g\nproperty ushort b\n",
                       "0 0 0 65535 0 0\n1 0 0 0 65535 0\n0 1 0 1 2 3\n"),
              MeshFileFormat::kPly);
  color = expectAttribute(mesh, "color", AttributeKind::kColor, AttributeType::kUint16, 3);
  ASSERT_NE(color, nullptr);
  EXPECT_EQ(valuesOf<uint16_t>(*color), (std::vector<uint16_t>{65535, 0, 0, 0, 65535, 0, 1, 2, 3}));

  // Floats and doubles mixed are one float32 colour.
  mesh = load(asciiPly("property float diffuse_red\nproperty double diffuse_green\nproperty float diffuse_blue\n"
                       "property float diffuse_alpha\n",
                       "0 0 0 1 0 0 1\n1 0 0 0 0.5 0 1\n0 1 0 0.25 0.25 0.25 0\n"),
              MeshFileFormat::kPly);
  color = expectAttribute(mesh, "color", AttributeKind::kColor, AttributeType::kFloat32, 4);
  ASSERT_NE(color, nullptr);
  EXPECT_EQ(valuesOf<float>(*color), (std::vector<float>{1, 0, 0, 1, 0, 0.5f, 0, 1, 0.25f, 0.25f, 0.25f, 0}));
  EXPECT_EQ(mesh.attributes.size(), 1u) << namesOf(mesh);
}

TEST(MeshIoAttributes, plyTextureCoordinatesBecomeTexcoordAttributesInDeclarationOrder) {
  for (const char* names : {"u v", "s t", "texture_u texture_v", "texture_s texture_t"}) {
    SCOPED_TRACE(names);
    const std::string first(names, std::strchr(names, ' '));
    const std::string second(std::strchr(names, ' ') + 1);
    Mesh mesh = load(asciiPly("property float " + first + "\nproperty double " + second + "\n",
                              "0 0 0 0 0\n1 0 0 1 0\n0 1 0 0.5 1\n"),
                     MeshFileFormat::kPly);
    ASSERT_EQ(mesh.attributes.size(), 1u) << namesOf(mesh);
    const VertexAttribute* uv = expectAttribute(mesh, "texcoord", AttributeKind::kTexCoord, AttributeType::kFloat32, 2);
    ASSERT_NE(uv, nullptr);
    EXPECT_EQ(valuesOf<float>(*uv), (std::vector<float>{0, 0, 1, 0, 0.5f, 1}));
  }
  // Two sets: texcoord, texcoord1 in the order the file declares them; s t
  // with p (GLSL's third name) is a set of three.
  Mesh mesh = load(asciiPly("property float s\nproperty float t\nproperty float p\nproperty float u\nproperty float v\n",
                            "0 0 0 1 2 3 4 5\n1 0 0 1 2 3 4 5\n0 1 0 1 2 3 4 5\n"),
                   MeshFileFormat::kPly);
  ASSERT_EQ(mesh.attributes.size(), 2u) << namesOf(mesh);
  EXPECT_EQ(mesh.attributes[0].name, "texcoord");
  EXPECT_EQ(mesh.attributes[0].components, 3u);
  EXPECT_EQ(mesh.attributes[1].name, "texcoord1");
  const VertexAttribute* second = expectAttribute(mesh, "texcoord1", AttributeKind::kTexCoord, AttributeType::kFloat32, 2);
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(valuesOf<float>(*second), (std::vector<float>{4, 5, 4, 5, 4, 5}));
}

TEST(MeshIoAttributes, plyOtherScalarPropertiesBecomeGenericAttributesInTheirType) {
  Bytes b;
  b.text("ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
         "property float z\nproperty char c8\nproperty uchar u8\nproperty short c16\nproperty ushort u16\n"
         "property int c32\nproperty uint u32\nproperty float confidence\nproperty double intensity\nend_header\n");
  b.f32(0).f32(0).f32(0).i8(-128).u8(255).i16(-32768).u16(65535).i32(INT32_MIN).u32(UINT32_MAX).f32(0.25f).f64(0.5);
  b.f32(1).f32(1).f32(1).i8(127).u8(0).i16(32767).u16(0).i32(INT32_MAX).u32(0).f32(-1).f64(-2);
  std::vector<MeshNotice> notices;
  Mesh mesh = load(b.data, MeshFileFormat::kPly, notices);
  EXPECT_TRUE(notices.empty()) << kindsOf(notices);
  ASSERT_EQ(mesh.attributes.size(), 8u) << namesOf(mesh);
  const char* order[] = {"c8", "u8", "c16", "u16", "c32", "u32", "confidence", "intensity"};
  for (size_t i = 0; i < 8; ++i) EXPECT_EQ(mesh.attributes[i].name, order[i]);
  const VertexAttribute* a = expectAttribute(mesh, "c8", AttributeKind::kGeneric, AttributeType::kInt8, 1);
  if (a) { EXPECT_EQ(valuesOf<int8_t>(*a), (std::vector<int8_t>{-128, 127})); }
  a = expectAttribute(mesh, "u8", AttributeKind::kGeneric, AttributeType::kUint8, 1);
  if (a) { EXPECT_EQ(valuesOf<uint8_t>(*a), (std::vector<uint8_t>{255, 0})); }
  a = expectAttribute(mesh, "c16", AttributeKind::kGeneric, AttributeType::kInt16, 1);
  if (a) { EXPECT_EQ(valuesOf<int16_t>(*a), (std::vector<int16_t>{-32768, 32767})); }
  a = expectAttribute(mesh, "u16", AttributeKind::kGeneric, AttributeType::kUint16, 1);
  if (a) { EXPECT_EQ(valuesOf<uint16_t>(*a), (std::vector<uint16_t>{65535, 0})); }
  a = expectAttribute(mesh, "c32", AttributeKind::kGeneric, AttributeType::kInt32, 1);
  if (a) { EXPECT_EQ(valuesOf<int32_t>(*a), (std::vector<int32_t>{INT32_MIN, INT32_MAX})); }
  a = expectAttribute(mesh, "u32", AttributeKind::kGeneric, AttributeType::kUint32, 1);
  if (a) { EXPECT_EQ(valuesOf<uint32_t>(*a), (std::vector<uint32_t>{UINT32_MAX, 0})); }
  a = expectAttribute(mesh, "confidence", AttributeKind::kGeneric, AttributeType::kFloat32, 1);
  if (a) { EXPECT_EQ(valuesOf<float>(*a), (std::vector<float>{0.25f, -1})); }
  a = expectAttribute(mesh, "intensity", AttributeKind::kGeneric, AttributeType::kFloat32, 1);
  if (a) { EXPECT_EQ(valuesOf<float>(*a), (std::vector<float>{0.5f, -2})); }

  // ASCII, and big-endian binary.
  mesh = load(asciiPly("property char c8\nproperty uint u32\nproperty double d\n",
                       "0 0 0 -128 4294967295 1e-3\n1 0 0 127 0 2\n0 1 0 0 7 -0\n"),
              MeshFileFormat::kPly);
  a = expectAttribute(mesh, "u32", AttributeKind::kGeneric, AttributeType::kUint32, 1);
  if (a) { EXPECT_EQ(valuesOf<uint32_t>(*a), (std::vector<uint32_t>{UINT32_MAX, 0, 7})); }
  a = expectAttribute(mesh, "d", AttributeKind::kGeneric, AttributeType::kFloat32, 1);
  if (a) { EXPECT_EQ(floatBits(valuesOf<float>(*a)), floatBits({1e-3f, 2, -0.0f})); }
  Bytes big;
  big.text("ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
           "property float z\nproperty short temperature\nend_header\n");
  big.raw("\0\0\0\0\0\0\0\0\0\0\0\0\x01\x02", 14);
  mesh = load(big.data, MeshFileFormat::kPly);
  a = expectAttribute(mesh, "temperature", AttributeKind::kGeneric, AttributeType::kInt16, 1);
  if (a) { EXPECT_EQ(valuesOf<int16_t>(*a), (std::vector<int16_t>{0x0102})); }
}

TEST(MeshIoAttributes, plyGroupsWhoseTypesDoNotFitBecomeGenericPerProperty) {
  // Normals declared as int; a normal set without nz; colours of mixed
  // types; texture coordinates as uchar; an alpha of another type than its
  // colour (the colour stays, the alpha is generic).
  const struct {
    const char* properties;
    std::vector<const char*> generics;
  } cases[] = {
      {"property int nx\nproperty int ny\nproperty int nz\n", {"nx", "ny", "nz"}},
      {"property float nx\nproperty float ny\n", {"nx", "ny"}},
      {"property uchar red\nproperty ushort green\nproperty uchar blue\n", {"red", "green", "blue"}},
      {"property int red\nproperty int green\nproperty int blue\n", {"red", "green", "blue"}},
      {"property uchar u\nproperty uchar v\n", {"u", "v"}},
      {"property uchar red\nproperty uchar green\nproperty uchar blue\nproperty float alpha\n", {"alpha"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.properties);
    size_t n = 0;
    for (const char* p = c.properties; (p = std::strstr(p, "property")); ++p) ++n;
    std::string row;
    for (size_t i = 0; i < n; ++i) row += " 1";
    std::vector<MeshNotice> notices;
    Mesh mesh = load(asciiPly(c.properties, "0 0 0" + row + "\n1 0 0" + row + "\n0 1 0" + row + "\n"),
                     MeshFileFormat::kPly, notices);
    EXPECT_TRUE(notices.empty()) << kindsOf(notices);
    for (const char* name : c.generics) {
      const VertexAttribute* a = findAttribute(mesh, name);
      ASSERT_NE(a, nullptr) << name << " among " << namesOf(mesh);
      EXPECT_EQ(a->kind, AttributeKind::kGeneric) << name;
      EXPECT_EQ(a->components, 1u) << name;
    }
    const size_t grouped = c.generics.size() == 1 ? 1 : 0;  // the colour of the last case
    EXPECT_EQ(mesh.attributes.size(), c.generics.size() + grouped) << namesOf(mesh);
  }
}

TEST(MeshIoAttributes, plyDoublesThatChangeInFloat32AreNamedInANotice) {
  Bytes b;
  b.text("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
         "property float z\nproperty double confidence\nproperty double nx\nproperty double ny\n"
         "property double nz\nend_header\n");
  b.f32(0).f32(0).f32(0).f64(0.5).f64(0).f64(0).f64(1);
  b.f32(1).f32(0).f32(0).f64(0.123456789012345).f64(0).f64(0).f64(1);
  b.f32(0).f32(1).f32(0).f64(0.1).f64(0.6).f64(0.8).f64(1e300);
  std::vector<MeshNotice> notices;
  Mesh mesh = load(b.data, MeshFileFormat::kPly, notices);
  ASSERT_EQ(notices.size(), 1u) << kindsOf(notices);
  const MeshNotice& narrowed = notices[0];
  EXPECT_EQ(narrowed.kind, MeshNoticeKind::kAttributePrecisionNarrowed);
  EXPECT_STREQ(wfc::meshNoticeName(narrowed.kind), "attribute_precision_narrowed");
  EXPECT_EQ(narrowed.count, 2u) << narrowed.message;  // 0.123456789012345 and 1e300 (0.1, 0.6, 0.8 are kept)
  EXPECT_EQ(narrowed.message.rfind("2 attribute values", 0), 0u) << narrowed.message;
  EXPECT_NE(narrowed.message.find("confidence"), std::string::npos) << narrowed.message;
  EXPECT_NE(narrowed.message.find("nz"), std::string::npos) << narrowed.message;
  EXPECT_NE(narrowed.message.find("vertex 1"), std::string::npos) << narrowed.message;
  const VertexAttribute* normal = expectAttribute(mesh, "normal", AttributeKind::kNormal, AttributeType::kFloat32, 3);
  ASSERT_NE(normal, nullptr);
  EXPECT_EQ(valuesOf<float>(*normal)[8], std::numeric_limits<float>::infinity());

  // ASCII: a decimal float32 cannot hold, under either declared type.
  mesh = load(asciiPly("property float confidence\n", "0 0 0 0.1\n1 0 0 0.123456789012\n0 1 0 1\n"),
              MeshFileFormat::kPly, notices);
  ASSERT_EQ(notices.size(), 1u) << kindsOf(notices);
  EXPECT_EQ(notices[0].kind, MeshNoticeKind::kAttributePrecisionNarrowed);
  EXPECT_EQ(notices[0].first_line, 12u) << notices[0].message;
  EXPECT_NE(notices[0].message.find("0.123456789012"), std::string::npos) << notices[0].message;
}

TEST(MeshIoAttributes, plyDataTheLoaderCannotCarryStillGivesItsNotice) {
  // A vertex list, face colours and texture coordinates, another element.
  const std::string ply =
      "ply\nformat ascii 1.0\n"
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"   // 3-6
      "property list uchar float weights\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"  // 7-10
      "element face 1\nproperty list uchar int vertex_indices\nproperty list uchar float texcoord\n"  // 11-13
      "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty float quality\n"  // 14-17
      "element edge 1\nproperty int vertex1\nproperty int vertex2\n"  // 18-20
      "end_header\n"
      "0 0 0 2 0.5 0.5 1 2 3\n1 0 0 0 1 2 3\n0 1 0 1 7 1 2 3\n"
      "3 0 1 2 6 0 0 1 0 0 1 9 9 9 0.5\n0 1\n";
  std::vector<MeshNotice> notices;
  Mesh mesh = load(ply, MeshFileFormat::kPly, notices);
  ASSERT_EQ(mesh.attributes.size(), 1u) << namesOf(mesh);
  EXPECT_NE(expectAttribute(mesh, "color", AttributeKind::kColor, AttributeType::kUint8, 3), nullptr);
  const MeshNotice* properties = findNotice(notices, MeshNoticeKind::kPropertiesDropped);
  ASSERT_NE(properties, nullptr) << kindsOf(notices);
  EXPECT_NE(properties->message.find("weights"), std::string::npos) << properties->message;
  EXPECT_NE(properties->message.find("quality"), std::string::npos) << properties->message;
  EXPECT_NE(properties->message.find("element edge"), std::string::npos) << properties->message;
  EXPECT_EQ(properties->first_line, 7u);
  const MeshNotice* colours = findNotice(notices, MeshNoticeKind::kColorsDropped);
  ASSERT_NE(colours, nullptr) << kindsOf(notices);
  EXPECT_EQ(colours->count, 1u) << colours->message;  // the face's
  EXPECT_EQ(colours->first_line, 14u) << colours->message;
  const MeshNotice* texture = findNotice(notices, MeshNoticeKind::kTextureCoordinatesDropped);
  ASSERT_NE(texture, nullptr) << kindsOf(notices);
  EXPECT_EQ(texture->count, 1u) << texture->message;
  EXPECT_EQ(findNotice(notices, MeshNoticeKind::kNormalsDropped), nullptr) << kindsOf(notices);
}

TEST(MeshIoAttributes, plyAttributeValuesAreCheckedAndNamed) {
  const std::string colour = "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  const struct {
    std::string ply;
    const char* wanted;  // in the message
  } cases[] = {
      {asciiPly(colour, "0 0 0 1 2 3\n1 0 0 1 256 3\n0 1 0 1 2 3\n"), "green"},      // out of uchar range
      {asciiPly(colour, "0 0 0 1 2 3\n1 0 0 -1 2 3\n0 1 0 1 2 3\n"), "red"},         // negative
      {asciiPly(colour, "0 0 0 1 2 3\n1 0 0 1 2 3.5\n0 1 0 1 2 3\n"), "blue"},       // not an integer
      {asciiPly("property float nx\nproperty float ny\nproperty float nz\n",
                "0 0 0 0 0 1\n1 0 0 0 0 one\n0 1 0 0 0 1\n"), "nz"},                 // not a number
      {asciiPly("property short t\n", "0 0 0 1\n1 0 0 40000\n0 1 0 1\n"), "'t'"},   // out of short range
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.wanted);
    const wfc::Status status = loadStatus(c.ply, MeshFileFormat::kPly);
    EXPECT_EQ(status.code, Error::kMalformedFile) << status.message;
    EXPECT_NE(status.message.find(c.wanted), std::string::npos) << status.message;
    EXPECT_NE(status.message.find("vertex 1"), std::string::npos) << status.message;
  }
  // Too few values: the record runs into the face, whose list then lies.
  EXPECT_EQ(loadStatus(asciiPly(colour, "0 0 0 1 2 3\n1 0 0 1 2\n0 1 0 1 2 3\n"), MeshFileFormat::kPly).code,
            Error::kMalformedFile);
  // Truncated binary attributes, at every length.
  Bytes b;
  b.text("ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
         "property float z\nproperty double confidence\nproperty uchar red\nproperty uchar green\n"
         "property uchar blue\nend_header\n");
  const size_t header = b.data.size();
  b.f32(0).f32(0).f32(0).f64(1).u8(1).u8(2).u8(3).f32(0).f32(0).f32(0).f64(1).u8(1).u8(2).u8(3);
  for (size_t size = header; size < b.data.size(); ++size)
    EXPECT_EQ(loadStatus(b.data.substr(0, size), MeshFileFormat::kPly).code, Error::kMalformedFile) << size;
}

TEST(MeshIoAttributes, plyHeaderDeclaringHugeCountsIsRefusedBeforeAllocating) {
  // 10^9 vertices of 30 properties each in a few hundred bytes.
  std::string properties;
  for (int i = 0; i < 30; ++i) properties += "property double p" + std::to_string(i) + "\n";
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\n"
                    "property float y\nproperty float z\n" + properties + "end_header\n";
  ply.resize(ply.size() + 64, '\0');
  const wfc::Status status = loadStatus(ply, MeshFileFormat::kPly);
  EXPECT_EQ(status.code, Error::kMalformedFile);
  EXPECT_NE(status.message.find("1000000000"), std::string::npos) << status.message;
}

// ---------------------------------------------------------------------------
// OBJ reader

TEST(MeshIoAttributes, objVnAndVtBecomeAttributesWhenEachVertexHasOne) {
  // Vertex 1 with vt 3 / vn 2, vertex 2 with vt 1 / vn 1, ...; vertex 5 is
  // in no face: 0s, as the pairing is not vertex i with vt i.
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 5 5 5\n"
      "vt 0.1 0.2\nvt 0.3 0.4\nvt 0.5 0.6\nvt 0.7 0.8\n"
      "vn 0 0 1\nvn 0 1 0\nvn 1 0 0\n"
      "f 1/3/2 2/1/1 3/2/3\nf 3/2/3 -4/1/1 4/4/1\n";
  std::vector<MeshNotice> notices;
  Mesh mesh = load(obj, MeshFileFormat::kObj, notices);
  EXPECT_TRUE(notices.empty()) << kindsOf(notices);
  ASSERT_EQ(mesh.attributes.size(), 2u) << namesOf(mesh);
  const VertexAttribute* uv = expectAttribute(mesh, "texcoord", AttributeKind::kTexCoord, AttributeType::kFloat32, 2);
  const VertexAttribute* normal = expectAttribute(mesh, "normal", AttributeKind::kNormal, AttributeType::kFloat32, 3);
  ASSERT_TRUE(uv && normal);
  EXPECT_EQ(valuesOf<float>(*uv), (std::vector<float>{0.5f, 0.6f, 0.1f, 0.2f, 0.3f, 0.4f, 0.7f, 0.8f, 0, 0}));
  EXPECT_EQ(valuesOf<float>(*normal), (std::vector<float>{0, 1, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0}));

  // Written vertex-aligned (vertex i with vt i and vn i): a vertex in no
  // face takes its own index's values; "a//c" and "a/b" forms.
  const std::string aligned =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\nvt 0 0\nvt 1 0\nvt 0 1\nvt 9 9\n"
      "vn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 1 0 0\nf 1//1 2//2 3//3\nf 1/1 2/2 3/3\n";
  mesh = load(aligned, MeshFileFormat::kObj, notices);
  EXPECT_TRUE(notices.empty()) << kindsOf(notices);
  uv = expectAttribute(mesh, "texcoord", AttributeKind::kTexCoord, AttributeType::kFloat32, 2);
  normal = expectAttribute(mesh, "normal", AttributeKind::kNormal, AttributeType::kFloat32, 3);
  ASSERT_TRUE(uv && normal);
  EXPECT_EQ(valuesOf<float>(*uv), (std::vector<float>{0, 0, 1, 0, 0, 1, 9, 9}));
  EXPECT_EQ(valuesOf<float>(*normal), (std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1, 1, 0, 0}));

  // Faces before the vertices they name.
  mesh = load("vt 0 0\nvt 1 1\nf 1/2 2/1 3/1\nv 0 0 0\nv 1 0 0\nv 0 1 0\n", MeshFileFormat::kObj, notices);
  uv = expectAttribute(mesh, "texcoord", AttributeKind::kTexCoord, AttributeType::kFloat32, 2);
  ASSERT_NE(uv, nullptr);
  EXPECT_EQ(valuesOf<float>(*uv), (std::vector<float>{1, 1, 0, 0, 0, 0}));

  // No face names a vt: as many vt as v are vertex i's; otherwise dropped.
  mesh = load("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 1 2\nvt 3 4\nvt 5 6\nf 1 2 3\n", MeshFileFormat::kObj, notices);
  uv = expectAttribute(mesh, "texcoord", AttributeKind::kTexCoord, AttributeType::kFloat32, 2);
  ASSERT_NE(uv, nullptr);
  EXPECT_EQ(valuesOf<float>(*uv), (std::vector<float>{1, 2, 3, 4, 5, 6}));
  mesh = load("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 1 2\nvt 3 4\nf 1 2 3\n", MeshFileFormat::kObj, notices);
  EXPECT_TRUE(mesh.attributes.empty()) << namesOf(mesh);
  const MeshNotice* dropped = findNotice(notices, MeshNoticeKind::kTextureCoordinatesDropped);
  ASSERT_NE(dropped, nullptr) << kindsOf(notices);
  EXPECT_NE(dropped->message.find("no face"), std::string::npos) << dropped->message;
}

TEST(MeshIoAttributes, objThirdTextureCoordinateCountsWhenAnyIsNotZero) {
  const std::string two = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0 0\nvt 1\nvt 0 1 0\nf 1/1 2/2 3/3\n";
  Mesh mesh = load(two, MeshFileFormat::kObj);
  const VertexAttribute* uv = expectAttribute(mesh, "texcoord", AttributeKind::kTexCoord, AttributeType::kFloat32, 2);
  ASSERT_NE(uv, nullptr);
  EXPECT_EQ(valuesOf<float>(*uv), (std::vector<float>{0, 0, 1, 0, 0, 1}));
  const std::string three = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0 0\nvt 1 0 0.5\nvt 0 1\nf 1/1 2/2 3/3\n";
  mesh = load(three, MeshFileFormat::kObj);
  uv = expectAttribute(mesh, "texcoord", AttributeKind::kTexCoord, AttributeType::kFloat32, 3);
  ASSERT_NE(uv, nullptr);
  EXPECT_EQ(valuesOf<float>(*uv), (std::vector<float>{0, 0, 0, 1, 0, 0.5f, 0, 1, 0}));
}

TEST(MeshIoAttributes, objSeamsSplitVerticesSoThatTextureCoordinatesAndNormalsAreKept) {
  // Vertex 2 takes vt 2 on line 10 and vt 4 on line 11: a seam. The v keeps
  // its index for vt 2; (v 2, vt 4) becomes vertex 5, a copy of it.
  const std::string seam =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"          // 1-4
      "vt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\n"              // 5-8
      "vn 0 0 1\n"                                    // 9
      "f 1/1/1 2/2/1 3/3/1\nf 3/3/1 2/4/1 4/1/1\n";  // 10, 11
  std::vector<MeshNotice> notices;
  Mesh mesh = load(seam, MeshFileFormat::kObj, notices);
  ASSERT_EQ(mesh.vertexCount(), 5u);
  EXPECT_EQ(mesh.positions, (std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 1, 0, 0}));
  EXPECT_EQ(mesh.triangles, (std::vector<uint32_t>{0, 1, 2, 2, 4, 3}));
  const VertexAttribute* uv = expectAttribute(mesh, "texcoord", AttributeKind::kTexCoord, AttributeType::kFloat32, 2);
  ASSERT_NE(uv, nullptr);
  EXPECT_EQ(valuesOf<float>(*uv), (std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1, 1}));
  const VertexAttribute* normal = expectAttribute(mesh, "normal", AttributeKind::kNormal, AttributeType::kFloat32, 3);
  ASSERT_NE(normal, nullptr);
  EXPECT_EQ(valuesOf<float>(*normal), (std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}));
  EXPECT_EQ(findNotice(notices, MeshNoticeKind::kTextureCoordinatesDropped), nullptr) << kindsOf(notices);
  const MeshNotice* split = findNotice(notices, MeshNoticeKind::kVerticesSplit);
  ASSERT_NE(split, nullptr) << kindsOf(notices);
  EXPECT_EQ(split->count, 1u);
  EXPECT_NE(split->message.find("first at line 11 (vertex 2: vt 2 and vt 4)"), std::string::npos) << split->message;
  EXPECT_NE(split->message.find("4 v lines give 5 vertices"), std::string::npos) << split->message;

  // A crease: the second face names vn 2 at every corner, so all three of
  // its corners become new vertices; vertex 4, named by no face, keeps its
  // index and its colour; colours follow their v into the copies.
  const std::string crease =
      "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nv 5 5 5 0.5 0.5 0.5\n"
      "vn 0 0 1\nvn 0 0 -1\n"
      "f 1//1 2//1 3//1\nf 1//2 3//2 2//2\n";
  mesh = load(crease, MeshFileFormat::kObj, notices);
  ASSERT_EQ(mesh.vertexCount(), 7u);
  EXPECT_EQ(mesh.triangles, (std::vector<uint32_t>{0, 1, 2, 4, 5, 6}));
  EXPECT_EQ(std::vector<float>(mesh.positions.begin() + 9, mesh.positions.end()),
            (std::vector<float>{5, 5, 5, 0, 0, 0, 0, 1, 0, 1, 0, 0}));
  normal = expectAttribute(mesh, "normal", AttributeKind::kNormal, AttributeType::kFloat32, 3);
  ASSERT_NE(normal, nullptr);
  EXPECT_EQ(valuesOf<float>(*normal),
            (std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, -1, 0, 0, -1, 0, 0, -1}));
  const VertexAttribute* color = expectAttribute(mesh, "color", AttributeKind::kColor, AttributeType::kFloat32, 3);
  ASSERT_NE(color, nullptr);
  EXPECT_EQ(valuesOf<float>(*color),
            (std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0.5f, 0.5f, 0.5f, 1, 0, 0, 0, 0, 1, 0, 1, 0}));
  const MeshNotice* creased = findNotice(notices, MeshNoticeKind::kVerticesSplit);
  ASSERT_NE(creased, nullptr) << kindsOf(notices);
  EXPECT_EQ(creased->count, 3u);
  EXPECT_NE(creased->message.find("vn 1 and vn 2"), std::string::npos) << creased->message;

  // What wfc writes of a split mesh reads back as the same mesh, seam-free.
  std::string written;
  std::vector<MeshNotice> dropped;
  ASSERT_TRUE(wfc::writeMesh(load(seam, MeshFileFormat::kObj), MeshFileFormat::kObj, wfc::MeshWriteOptions{}, written,
                             dropped)
                  .ok());
  std::vector<MeshNotice> again;
  const Mesh back = load(written, MeshFileFormat::kObj, again);
  EXPECT_TRUE(again.empty()) << kindsOf(again);
  EXPECT_EQ(back.positions, load(seam, MeshFileFormat::kObj).positions);
  EXPECT_EQ(back.triangles, load(seam, MeshFileFormat::kObj).triangles);
}

TEST(MeshIoAttributes, objVertexColoursBecomeAColorWhenEveryVertexHasThem) {
  Mesh mesh = load("v 0 0 0 1 0 0\nv 1 0 0 0 0.5 0\nv 0 1 0 0 0 1e-3\nf 1 2 3\n", MeshFileFormat::kObj);
  const VertexAttribute* color = expectAttribute(mesh, "color", AttributeKind::kColor, AttributeType::kFloat32, 3);
  ASSERT_NE(color, nullptr);
  EXPECT_EQ(valuesOf<float>(*color), (std::vector<float>{1, 0, 0, 0, 0.5f, 0, 0, 0, 1e-3f}));
  std::vector<MeshNotice> notices;
  mesh = load("v 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0 0 0 1\nf 1 2 3\n", MeshFileFormat::kObj, notices);
  EXPECT_TRUE(mesh.attributes.empty()) << namesOf(mesh);
  const MeshNotice* dropped = findNotice(notices, MeshNoticeKind::kColorsDropped);
  ASSERT_NE(dropped, nullptr) << kindsOf(notices);
  EXPECT_EQ(dropped->count, 2u);
  EXPECT_NE(dropped->message.find("2 of 3"), std::string::npos) << dropped->message;
  EXPECT_EQ(loadStatus("v 0 0 0 1 0 red\nv 1 0 0 0 0 0\nv 0 1 0 0 0 0\nf 1 2 3\n", MeshFileFormat::kObj).code,
            Error::kMalformedFile);
}

TEST(MeshIoAttributes, objAttributeIndicesAndValuesAreChecked) {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const struct {
    std::string obj;
    Error code;
    const char* wanted;
  } cases[] = {
      {v + "vt 0 0\nf 1/0 2/1 3/1\n", Error::kInvalidMesh, "index 0"},
      {v + "vt 0 0\nf 1/1 2/2 3/1\n", Error::kInvalidMesh, "texture coordinate index 2 out of range"},
      {v + "vn 0 0 1\nf 1//1 2//-2 3//1\n", Error::kInvalidMesh, "line 5"},
      {v + "vt 0 0\nf 1/x 2/1 3/1\n", Error::kMalformedFile, "'1/x'"},
      {v + "vt 0 0\nf 1/1/1/1 2/1 3/1\n", Error::kMalformedFile, "'1/1/1/1'"},
      {v + "vt zero 0\nf 1/1 2/1 3/1\n", Error::kMalformedFile, "'zero'"},
      {v + "vn 0 0\nf 1//1 2//1 3//1\n", Error::kMalformedFile, "line 4"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.obj);
    const wfc::Status status = loadStatus(c.obj, MeshFileFormat::kObj);
    EXPECT_EQ(status.code, c.code) << status.message;
    EXPECT_NE(status.message.find(c.wanted), std::string::npos) << status.message;
  }
}

TEST(MeshIoAttributes, objTextValuesThatChangeInFloat32AreNamed) {
  std::vector<MeshNotice> notices;
  load("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.123456789012 0\nvt 0 0\nvt 0 0\nf 1/1 2/2 3/3\n", MeshFileFormat::kObj,
       notices);
  ASSERT_EQ(notices.size(), 1u) << kindsOf(notices);
  EXPECT_EQ(notices[0].kind, MeshNoticeKind::kAttributePrecisionNarrowed);
  EXPECT_EQ(notices[0].first_line, 4u);
  // Values at a seam are kept (the vertex is split), so named as narrowed too.
  load("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.123456789012 0\nvt 0 0\nf 1/1 2/2 3/2\nf 1/2 2/2 3/2\n",
       MeshFileFormat::kObj, notices);
  EXPECT_NE(findNotice(notices, MeshNoticeKind::kAttributePrecisionNarrowed), nullptr) << kindsOf(notices);
  EXPECT_NE(findNotice(notices, MeshNoticeKind::kVerticesSplit), nullptr) << kindsOf(notices);
}

// ---------------------------------------------------------------------------
// OFF reader

TEST(MeshIoAttributes, offColoursNormalsAndTextureCoordinatesBecomeAttributes) {
  std::vector<MeshNotice> notices;
  Mesh mesh = load("COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 128\n0 1 0 0 0 255 0\n3 0 1 2\n",
                   MeshFileFormat::kOff, notices);
  EXPECT_TRUE(notices.empty()) << kindsOf(notices);
  const VertexAttribute* color = expectAttribute(mesh, "color", AttributeKind::kColor, AttributeType::kUint8, 4);
  ASSERT_NE(color, nullptr);
  EXPECT_EQ(valuesOf<uint8_t>(*color), (std::vector<uint8_t>{255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 0}));

  mesh = load("COFF\n3 1 0\n0 0 0 1 0 0\n1 0 0 0 0.5 0\n0 1 0 0 0 1\n3 0 1 2\n", MeshFileFormat::kOff);
  color = expectAttribute(mesh, "color", AttributeKind::kColor, AttributeType::kFloat32, 3);
  ASSERT_NE(color, nullptr);
  EXPECT_EQ(valuesOf<float>(*color), (std::vector<float>{1, 0, 0, 0, 0.5f, 0, 0, 0, 1}));

  mesh = load("STCNOFF\n3 1 0\n0 0 0 0 0 1 9 8 7 0.5 0.25\n1 0 0 0 1 0 1 2 3 1 1\n0 1 0 1 0 0 4 5 6 0 0\n3 0 1 2\n",
              MeshFileFormat::kOff, notices);
  EXPECT_TRUE(notices.empty()) << kindsOf(notices);
  ASSERT_EQ(mesh.attributes.size(), 3u) << namesOf(mesh);
  EXPECT_EQ(mesh.attributes[0].name, "normal");
  EXPECT_EQ(mesh.attributes[1].name, "color");
  EXPECT_EQ(mesh.attributes[2].name, "texcoord");
  const VertexAttribute* normal = expectAttribute(mesh, "normal", AttributeKind::kNormal, AttributeType::kFloat32, 3);
  const VertexAttribute* uv = expectAttribute(mesh, "texcoord", AttributeKind::kTexCoord, AttributeType::kFloat32, 2);
  color = expectAttribute(mesh, "color", AttributeKind::kColor, AttributeType::kUint8, 3);
  ASSERT_TRUE(normal && uv && color);
  EXPECT_EQ(valuesOf<float>(*normal), (std::vector<float>{0, 0, 1, 0, 1, 0, 1, 0, 0}));
  EXPECT_EQ(valuesOf<float>(*uv), (std::vector<float>{0.5f, 0.25f, 1, 1, 0, 0}));
  EXPECT_EQ(valuesOf<uint8_t>(*color), (std::vector<uint8_t>{9, 8, 7, 1, 2, 3, 4, 5, 6}));
}

TEST(MeshIoAttributes, offAttributesSomeVerticesLackStayDropped) {
  std::vector<MeshNotice> notices;
  Mesh mesh = load("COFF\n3 1 0\n0 0 0 255 0 0\n1 0 0\n0 1 0 0 0 255\n3 0 1 2 1 1 1\n", MeshFileFormat::kOff, notices);
  EXPECT_TRUE(mesh.attributes.empty()) << namesOf(mesh);
  const MeshNotice* colours = findNotice(notices, MeshNoticeKind::kColorsDropped);
  ASSERT_NE(colours, nullptr) << kindsOf(notices);
  EXPECT_EQ(colours->count, 3u) << colours->message;  // 2 vertices and the face
  // Integer colours above 255 are not 8-bit: float32, as written.
  mesh = load("COFF\n3 1 0\n0 0 0 256 0 0\n1 0 0 0 1 0\n0 1 0 0 0 1\n3 0 1 2\n", MeshFileFormat::kOff);
  EXPECT_NE(expectAttribute(mesh, "color", AttributeKind::kColor, AttributeType::kFloat32, 3), nullptr);
  EXPECT_EQ(loadStatus("NOFF\n3 1 0\n0 0 0 0 0 up\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n", MeshFileFormat::kOff).code,
            Error::kMalformedFile);
}

// ---------------------------------------------------------------------------
// Writers

// Attributes equal in name, kind, type, components and bytes, in order.
void expectSameAttributes(const Mesh& expected, const Mesh& actual) {
  ASSERT_EQ(expected.attributes.size(), actual.attributes.size()) << namesOf(expected) << "vs " << namesOf(actual);
  for (size_t i = 0; i < expected.attributes.size(); ++i) {
    const VertexAttribute& a = expected.attributes[i];
    const VertexAttribute& b = actual.attributes[i];
    EXPECT_EQ(a.name, b.name) << i;
    EXPECT_EQ(a.kind, b.kind) << a.name;
    EXPECT_EQ(a.type, b.type) << a.name;
    EXPECT_EQ(a.components, b.components) << a.name;
    EXPECT_TRUE(a.data == b.data) << a.name << ": values differ";
  }
}

// A mesh with every kind of attribute the PLY writer holds.
Mesh attributedMesh() {
  Mesh mesh;
  mesh.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 1};
  mesh.triangles = {0, 1, 2, 2, 1, 3};
  auto add = [&](const char* name, AttributeKind kind, AttributeType type, uint32_t components, const void* values) {
    VertexAttribute a;
    a.name = name;
    a.kind = kind;
    a.type = type;
    a.components = components;
    a.data.resize(4 * components * wfc::attributeTypeSize(type));
    std::memcpy(a.data.data(), values, a.data.size());
    mesh.attributes.push_back(std::move(a));
  };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float normals[] = {0, 0, 1, kSqrtHalf, -kSqrtHalf, 0, -0.0f, 1, 0, 0.1f, 0.2f, nan};
  const uint8_t rgba[] = {255, 0, 0, 255, 0, 255, 0, 128, 1, 2, 3, 4, 0, 0, 0, 0};
  const float uv[] = {0, 0, 1, 0, 0, 1, 1e-30f, 123456.79f};
  const float uv1[] = {0.5f, 0.5f, 0.25f, 0.75f, 1, 1, 0, 0};
  const int16_t temperature[] = {-32768, 0, 1, 32767};
  const uint32_t ids[] = {0, 1, 4000000000u, 7, 8, 9, 10, 11};
  add("normal", AttributeKind::kNormal, AttributeType::kFloat32, 3, normals);
  add("color", AttributeKind::kColor, AttributeType::kUint8, 4, rgba);
  add("texcoord", AttributeKind::kTexCoord, AttributeType::kFloat32, 2, uv);
  add("texcoord1", AttributeKind::kTexCoord, AttributeType::kFloat32, 2, uv1);
  add("temperature", AttributeKind::kGeneric, AttributeType::kInt16, 1, temperature);
  add("ids", AttributeKind::kGeneric, AttributeType::kUint32, 2, ids);
  return mesh;
}

TEST(MeshIoAttributes, plyWriterWritesEachAttributeAsTheReaderNamesIt) {
  const Mesh mesh = attributedMesh();
  wfc::MeshWriteOptions options;
  options.ascii = true;
  std::string bytes;
  ASSERT_TRUE(wfc::writeMesh(mesh, MeshFileFormat::kPly, options, bytes).ok());
  const std::string header = bytes.substr(0, bytes.find("end_header"));
  EXPECT_NE(header.find("property float x\nproperty float y\nproperty float z\n"
                        "property float nx\nproperty float ny\nproperty float nz\n"
                        "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n"
                        "property float s\nproperty float t\nproperty float s1\nproperty float t1\n"
                        "property short temperature\nproperty uint ids_0\nproperty uint ids_1\n"
                        "element face"),
            std::string::npos)
      << header;
}

TEST(MeshIoAttributes, plyWriteThenReadGivesTheSameAttributesBitForBit) {
  const Mesh mesh = attributedMesh();
  for (bool ascii : {false, true}) {
    SCOPED_TRACE(ascii ? "ascii" : "binary");
    wfc::MeshWriteOptions options;
    options.ascii = ascii;
    std::string bytes;
    const wfc::Status status = wfc::writeMesh(mesh, MeshFileFormat::kPly, options, bytes);
    ASSERT_TRUE(status.ok()) << status.message;
    std::vector<MeshNotice> notices;
    const Mesh back = load(bytes, MeshFileFormat::kPly, notices);
    EXPECT_TRUE(notices.empty()) << kindsOf(notices);
    EXPECT_EQ(back.positions, mesh.positions);
    EXPECT_EQ(back.triangles, mesh.triangles);
    expectSameAttributes(mesh, back);
    // And what it read writes the same bytes again.
    std::string again;
    ASSERT_TRUE(wfc::writeMesh(back, MeshFileFormat::kPly, options, again).ok());
    EXPECT_TRUE(again == bytes);
  }
  // A file's own attributes, read, written and read again.
  const std::string ply = asciiPly(
      "property double nx\nproperty double ny\nproperty double nz\nproperty float u\nproperty float v\n"
      "property ushort red\nproperty ushort green\nproperty ushort blue\nproperty char level\n"
      "property int nope_0\nproperty int nope_1\n",
      "0 0 0 0 0 1 0.5 0.5 1 2 3 -4 5 6\n1 0 0 1 0 0 0.25 1 0 0 65535 127 -1 -2\n0 1 0 0 1 0 0 0 9 9 9 0 7 8\n");
  const Mesh read = load(ply, MeshFileFormat::kPly);
  EXPECT_EQ(read.attributes.size(), 5u) << namesOf(read);
  EXPECT_NE(expectAttribute(read, "nope", AttributeKind::kGeneric, AttributeType::kInt32, 2), nullptr);
  for (bool ascii : {false, true}) {
    wfc::MeshWriteOptions options;
    options.ascii = ascii;
    std::string bytes;
    ASSERT_TRUE(wfc::writeMesh(read, MeshFileFormat::kPly, options, bytes).ok());
    expectSameAttributes(read, load(bytes, MeshFileFormat::kPly));
  }
}

TEST(MeshIoAttributes, plyWriterRefusesAttributesItCouldNotReadBack) {
  auto refusal = [](const Mesh& mesh, MeshFileFormat format) {
    std::string bytes;
    const wfc::Status status = wfc::writeMesh(mesh, format, bytes);
    EXPECT_EQ(status.code, Error::kUnrepresentable) << status.message;
    EXPECT_TRUE(bytes.empty());
    return status.message;
  };
  Mesh base;
  base.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  base.triangles = {0, 1, 2};
  auto with = [&](std::vector<VertexAttribute> attributes) {
    Mesh mesh = base;
    for (VertexAttribute& a : attributes) a.data.assign(3 * a.components * wfc::attributeTypeSize(a.type), 0);
    mesh.attributes = std::move(attributes);
    return mesh;
  };
  // An int16 colour would come back as three generic values.
  std::string message = refusal(with({{"color", AttributeKind::kColor, AttributeType::kInt16, 3, {}}}), MeshFileFormat::kPly);
  EXPECT_NE(message.find("'color'"), std::string::npos) << message;
  // Generic values named as a colour would come back as a colour.
  message = refusal(with({{"red", AttributeKind::kGeneric, AttributeType::kUint8, 1, {}},
                          {"green", AttributeKind::kGeneric, AttributeType::kUint8, 1, {}},
                          {"blue", AttributeKind::kGeneric, AttributeType::kUint8, 1, {}}}),
                    MeshFileFormat::kPly);
  EXPECT_NE(message.find("'red'"), std::string::npos) << message;
  // Two attributes written as the same property, a name that is no PLY word.
  refusal(with({{"normal", AttributeKind::kNormal, AttributeType::kFloat32, 3, {}},
                {"nx", AttributeKind::kGeneric, AttributeType::kFloat32, 1, {}}}),
          MeshFileFormat::kPly);
  refusal(with({{"x", AttributeKind::kGeneric, AttributeType::kFloat32, 1, {}}}), MeshFileFormat::kPly);
  refusal(with({{"two words", AttributeKind::kGeneric, AttributeType::kFloat32, 1, {}}}), MeshFileFormat::kPly);
  refusal(with({{"", AttributeKind::kGeneric, AttributeType::kFloat32, 1, {}}}), MeshFileFormat::kPly);
  // A second normal has no place.
  refusal(with({{"normal", AttributeKind::kNormal, AttributeType::kFloat32, 3, {}},
                {"normal2", AttributeKind::kNormal, AttributeType::kFloat32, 3, {}}}),
          MeshFileFormat::kPly);
  // Attributes that break the rules are invalid, in any format.
  Mesh broken = with({{"normal", AttributeKind::kNormal, AttributeType::kFloat32, 3, {}}});
  broken.attributes[0].data.pop_back();
  std::string bytes;
  EXPECT_EQ(wfc::writeMesh(broken, MeshFileFormat::kPly, bytes).code, Error::kInvalidMesh);
  Mesh two_component_normal = with({{"normal", AttributeKind::kNormal, AttributeType::kFloat32, 2, {}}});
  EXPECT_EQ(wfc::writeMesh(two_component_normal, MeshFileFormat::kPly, bytes).code, Error::kInvalidMesh);
}

TEST(MeshIoAttributes, objWriteThenReadGivesTheSameAttributesBitForBit) {
  const std::string obj =
      "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0.25 0.5 0.75\nv 1 1 1 0 0 0\n"
      "vt 0.1 0.2 0.3\nvt 0.4 0.5 0\nvt 0.6 0.7 0\nvt 1e-7 1\n"
      "vn 0 0 1\nvn 0.70710677 0.70710677 0\nvn -0 1 0\n"
      "f 1/2/1 2/1/2 3/3/3\nf 3/3/3 2/1/2 4/4/1\n";
  const Mesh read = load(obj, MeshFileFormat::kObj);
  ASSERT_EQ(read.attributes.size(), 3u) << namesOf(read);
  std::string bytes;
  ASSERT_TRUE(wfc::writeMesh(read, MeshFileFormat::kObj, bytes).ok());
  EXPECT_NE(bytes.find("\nf 1/1/1 2/2/2 3/3/3\n"), std::string::npos) << bytes;
  EXPECT_NE(bytes.find("v 0 0 0 1 0 0\n"), std::string::npos) << bytes;
  std::vector<MeshNotice> notices;
  const Mesh back = load(bytes, MeshFileFormat::kObj, notices);
  EXPECT_TRUE(notices.empty()) << kindsOf(notices);
  EXPECT_EQ(back.positions, read.positions);
  EXPECT_EQ(back.triangles, read.triangles);
  expectSameAttributes(read, back);

  // Only normals (a//a), only texture coordinates (a/a).
  Mesh normals_only = read;
  normals_only.attributes = {*findAttribute(read, "normal")};
  ASSERT_TRUE(wfc::writeMesh(normals_only, MeshFileFormat::kObj, bytes).ok());
  EXPECT_NE(bytes.find("\nf 1//1 2//2 3//3\n"), std::string::npos) << bytes;
  expectSameAttributes(normals_only, load(bytes, MeshFileFormat::kObj));
  Mesh texture_only = read;
  texture_only.attributes = {*findAttribute(read, "texcoord")};
  ASSERT_TRUE(wfc::writeMesh(texture_only, MeshFileFormat::kObj, bytes).ok());
  EXPECT_NE(bytes.find("\nf 1/1 2/2 3/3\n"), std::string::npos) << bytes;
  expectSameAttributes(texture_only, load(bytes, MeshFileFormat::kObj));
}

TEST(MeshIoAttributes, objWriterScalesIntegerColoursToOne) {
  Mesh mesh = load(asciiPly("property uchar red\nproperty uchar green\nproperty uchar blue\n",
                            "0 0 0 255 0 51\n1 0 0 0 128 0\n0 1 0 1 2 3\n"),
                   MeshFileFormat::kPly);
  std::string bytes;
  ASSERT_TRUE(wfc::writeMesh(mesh, MeshFileFormat::kObj, bytes).ok());
  EXPECT_NE(bytes.find("v 0 0 0 1 0 0.2\n"), std::string::npos) << bytes;
  const Mesh back = load(bytes, MeshFileFormat::kObj);
  const VertexAttribute* color = expectAttribute(back, "color", AttributeKind::kColor, AttributeType::kFloat32, 3);
  ASSERT_NE(color, nullptr);
  const std::vector<float> values = valuesOf<float>(*color);
  const uint8_t original[] = {255, 0, 51, 0, 128, 0, 1, 2, 3};
  for (size_t i = 0; i < 9; ++i) EXPECT_EQ(std::lround(values[i] * 255), original[i]) << i;
}

TEST(MeshIoAttributes, writersRefuseWhatTheirFormatCannotHoldUnlessAskedToDropIt) {
  const Mesh mesh = attributedMesh();  // normal, rgba colour, two texcoords, generics
  struct Case {
    MeshFileFormat format;
    std::vector<const char*> refused;
  };
  const Case cases[] = {
      {MeshFileFormat::kObj, {"color", "texcoord1", "temperature", "ids"}},
      {MeshFileFormat::kOff, {"texcoord1", "temperature", "ids"}},
      {MeshFileFormat::kStl, {"normal", "color", "texcoord", "texcoord1", "temperature", "ids"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(int(c.format));
    std::string bytes;
    wfc::Status status = wfc::writeMesh(mesh, c.format, bytes);
    EXPECT_EQ(status.code, Error::kUnrepresentable) << status.message;
    EXPECT_NE(status.message.find(std::string("'") + c.refused[0] + "'"), std::string::npos) << status.message;
    EXPECT_NE(status.message.find("PLY"), std::string::npos) << status.message;
    EXPECT_TRUE(bytes.empty());

    wfc::MeshWriteOptions options;
    options.drop_unrepresentable_attributes = true;
    std::vector<MeshNotice> dropped;
    status = wfc::writeMesh(mesh, c.format, options, bytes, dropped);
    ASSERT_TRUE(status.ok()) << status.message;
    std::string all = kindsOf(dropped);
    for (const char* name : c.refused) EXPECT_NE(all.find(std::string("'") + name + "'"), std::string::npos) << all;
    EXPECT_EQ(dropped.size(), c.refused.size()) << all;
    for (const MeshNotice& notice : dropped) EXPECT_EQ(notice.count, mesh.vertexCount()) << notice.message;
    const Mesh back = load(bytes, c.format);
    EXPECT_EQ(back.triangleCount(), mesh.triangleCount());
    if (c.format != MeshFileFormat::kStl) {
      EXPECT_EQ(back.attributes.size(), mesh.attributes.size() - c.refused.size()) << namesOf(back);
    }
  }
  // A mesh without attributes gives no notices.
  Mesh plain = mesh;
  plain.attributes.clear();
  wfc::MeshWriteOptions options;
  options.drop_unrepresentable_attributes = true;
  std::vector<MeshNotice> dropped(1);
  std::string bytes;
  ASSERT_TRUE(wfc::writeMesh(plain, MeshFileFormat::kStl, options, bytes, dropped).ok());
  EXPECT_TRUE(dropped.empty());
}

TEST(MeshIoAttributes, offWriteThenReadGivesTheSameAttributesBitForBit) {
  for (const char* off : {"COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 128\n0 1 0 0 0 255 0\n3 0 1 2\n",
                          "COFF\n3 1 0\n0 0 0 1 0 0\n1 0 0 0 1 0\n0 1 0 0 0 1\n3 0 1 2\n",  // floats all integral
                          "COFF\n3 1 0\n0 0 0 1.0 0 0\n1 0 0 0 1 0\n0 1 0 0 0 1\n3 0 1 2\n",
                          "STCNOFF\n3 1 0\n0 0 0 0 0 1 9 8 7 0.5 0.25\n1 0 0 0 1 0 1 2 3 1 1\n"
                          "0 1 0 1 0 0 4 5 6 0 0\n3 0 1 2\n"}) {
    SCOPED_TRACE(off);
    const Mesh read = load(off, MeshFileFormat::kOff);
    EXPECT_FALSE(read.attributes.empty());
    std::string bytes;
    ASSERT_TRUE(wfc::writeMesh(read, MeshFileFormat::kOff, bytes).ok());
    std::vector<MeshNotice> notices;
    const Mesh back = load(bytes, MeshFileFormat::kOff, notices);
    EXPECT_TRUE(notices.empty()) << kindsOf(notices);
    expectSameAttributes(read, back);
  }
  // A float32 colour whose values are all integers stays float32.
  Mesh mesh = load("COFF\n3 1 0\n0 0 0 1.0 0 0\n1 0 0 0 1 0\n0 1 0 0 0 1\n3 0 1 2\n", MeshFileFormat::kOff);
  EXPECT_NE(expectAttribute(mesh, "color", AttributeKind::kColor, AttributeType::kFloat32, 3), nullptr);
}

}  // namespace

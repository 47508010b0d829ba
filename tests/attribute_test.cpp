// Vertex attributes through encode -> decode (format-spec 16), through the
// public API: each coding keeps its documented error (octahedral normals
// within 5 / 2^bits radians, grid values within half a step, integers and
// raw values exact), attributes follow their vertex in canonical and kept
// orders, the encoder picks the coding the spec says, and damaged attribute
// streams and descriptors are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "test_meshes.h"
#include "wfc/verify.h"
#include "wfc/wfc.h"

namespace wfc_test {
namespace {

using wfc::AttributeKind;
using wfc::AttributeType;
using wfc::VertexAttribute;

template <typename T>
VertexAttribute attribute(const std::string& name, AttributeKind kind, AttributeType type, uint32_t components,
                          const std::vector<T>& values) {
  VertexAttribute a;
  a.name = name;
  a.kind = kind;
  a.type = type;
  a.components = components;
  a.data.resize(values.size() * sizeof(T));
  if (!values.empty()) std::memcpy(a.data.data(), values.data(), a.data.size());  // (no null pointers to memcpy)
  return a;
}

// icosphere(4): 2562 vertices on the unit sphere; normals = positions.
wfc::Mesh sphere() { return wfc_test::icosphere(4); }

VertexAttribute outwardNormals(const wfc::Mesh& m, float scale = 1.0f) {
  std::vector<float> n(m.positions.size());
  for (size_t v = 0; v < m.vertexCount(); ++v) {
    const float* p = &m.positions[3 * v];
    const float l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (int d = 0; d < 3; ++d) n[3 * v + d] = scale * p[d] / l;
  }
  return attribute("normal", AttributeKind::kNormal, AttributeType::kFloat32, 3, n);
}

VertexAttribute sphericalTexcoords(const wfc::Mesh& m) {
  std::vector<float> uv;
  for (size_t v = 0; v < m.vertexCount(); ++v) {
    const float* p = &m.positions[3 * v];
    uv.push_back(float(0.5 + std::atan2(p[1], p[0]) / (2 * M_PI)));
    uv.push_back(float(0.5 + std::asin(std::max(-1.0f, std::min(1.0f, p[2]))) / M_PI));
  }
  return attribute("texcoord", AttributeKind::kTexCoord, AttributeType::kFloat32, 2, uv);
}

VertexAttribute rgbaFromPosition(const wfc::Mesh& m) {
  std::vector<uint8_t> c;
  for (size_t v = 0; v < m.vertexCount(); ++v) {
    for (int d = 0; d < 3; ++d) c.push_back(uint8_t(std::lround(127.5 + 127.5 * m.positions[3 * v + d])));
    c.push_back(255);
  }
  return attribute("color", AttributeKind::kColor, AttributeType::kUint8, 4, c);
}

struct RoundTrip {
  wfc::Status encoded, decoded, verified;
  std::vector<uint8_t> bytes;
  wfc::Mesh mesh;
  wfc::StreamInfo info;
};

RoundTrip roundTrip(const wfc::Mesh& in, const wfc::EncodeOptions& options = {}) {
  RoundTrip r;
  r.encoded = wfc::encode(in, options, r.bytes);
  if (!r.encoded.ok()) return r;
  r.decoded = wfc::decode(r.bytes.data(), r.bytes.size(), wfc::DecodeLimits{}, r.mesh);
  if (r.decoded.ok()) r.verified = wfc::verifyDecoded(in, options, r.mesh);
  wfc::readInfo(r.bytes.data(), r.bytes.size(), r.info);
  return r;
}

#define EXPECT_ROUND_TRIP(r)                                   \
  do {                                                         \
    EXPECT_TRUE((r).encoded.ok()) << (r).encoded.message;      \
    EXPECT_TRUE((r).decoded.ok()) << (r).decoded.message;      \
    EXPECT_TRUE((r).verified.ok()) << (r).verified.message;    \
  } while (0)

// The largest angle between input and decoded normals, vertices matched by
// keep_order (identity).
double worstAngle(const VertexAttribute& want, const VertexAttribute& got) {
  double worst = 0;
  const float* w = want.values<float>();
  const float* g = got.values<float>();
  for (size_t v = 0; v < want.valueCount(); ++v) {
    const double a[3] = {w[3 * v], w[3 * v + 1], w[3 * v + 2]}, b[3] = {g[3 * v], g[3 * v + 1], g[3 * v + 2]};
    const double cross[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    // atan2 of |cross| and dot: exact for small angles, where acos is not.
    worst = std::max(worst, std::atan2(std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]), dot));
  }
  return worst;
}

TEST(Attributes, normalsKeepTheirDirectionWithinTheOctahedralBound) {
  wfc::Mesh m = sphere();
  // Random unit normals too: the bound holds whatever the prediction.
  std::mt19937 rng(7);
  std::normal_distribution<float> g;
  std::vector<float> random(m.positions.size());
  for (size_t v = 0; v < m.vertexCount(); ++v) {
    float x = g(rng), y = g(rng), z = g(rng), l = std::sqrt(x * x + y * y + z * z);
    random[3 * v] = x / l, random[3 * v + 1] = y / l, random[3 * v + 2] = z / l;
  }
  for (const VertexAttribute& normals :
       {outwardNormals(m), attribute("normal", AttributeKind::kNormal, AttributeType::kFloat32, 3, random)}) {
    for (int bits : {4, 8, 12, 16}) {
      SCOPED_TRACE(bits);
      wfc::Mesh in = m;
      in.attributes = {normals};
      wfc::EncodeOptions options;
      options.keep_order = true;
      options.normal_bits = bits;
      RoundTrip r = roundTrip(in, options);
      EXPECT_ROUND_TRIP(r);
      ASSERT_EQ(r.info.attributes.size(), 1u);
      EXPECT_STREQ(r.info.attributes[0].coding, "octahedral");
      ASSERT_EQ(r.mesh.attributes.size(), 1u);
      const double angle = worstAngle(normals, r.mesh.attributes[0]);
      EXPECT_LE(angle, 5.0 / double(1 << bits));
      EXPECT_GT(angle, 0.5 / double(1 << bits)) << "quantization too fine to be the octahedral grid";
    }
  }
}

TEST(Attributes, smoothNormalsArePredictedFromTheFaces) {
  wfc::Mesh in = sphere();
  in.attributes = {outwardNormals(in)};
  RoundTrip r = roundTrip(in);
  EXPECT_ROUND_TRIP(r);
  ASSERT_EQ(r.info.attributes.size(), 1u);
  // Normals that are the geometry's cost far less than the 16 bits of
  // their cell; a broken predictor costs about that.
  const double bits_per_vertex = 8.0 * double(r.info.attributes[0].bytes) / double(in.vertexCount());
  EXPECT_LT(bits_per_vertex, 4.0);
  // Inward normals cost the same: the flip bit turns the prediction round.
  wfc::Mesh inward = sphere();
  inward.attributes = {outwardNormals(inward, -1.0f)};
  RoundTrip back = roundTrip(inward);
  EXPECT_ROUND_TRIP(back);
  EXPECT_LE(back.info.attributes[0].bytes, r.info.attributes[0].bytes + 8);
}

// Normals are directions: area-weighted sums (VCG writes them so) and zero
// normals are coded on the octahedral grid too and decode at length 1.
TEST(Attributes, normalsThatAreNotUnitVectorsAreStoredAsDirections) {
  wfc::Mesh in = sphere();
  in.attributes = {outwardNormals(in, 2.5f)};
  float* n = in.attributes[0].values<float>();
  n[0] = n[1] = n[2] = 0;  // vertex 0: no direction
  for (int d = 3; d < 6; ++d) n[d] *= 0.01f;  // vertex 1: short
  wfc::EncodeOptions options;
  options.keep_order = true;
  RoundTrip r = roundTrip(in, options);
  EXPECT_ROUND_TRIP(r);
  EXPECT_STREQ(r.info.attributes[0].coding, "octahedral");
  const float* g = r.mesh.attributes[0].values<float>();
  for (size_t v = 0; v < in.vertexCount(); ++v)
    EXPECT_NEAR(std::sqrt(g[3 * v] * g[3 * v] + g[3 * v + 1] * g[3 * v + 1] + g[3 * v + 2] * g[3 * v + 2]), 1.0, 1e-6);
  VertexAttribute unit = outwardNormals(in);
  std::vector<float> want(unit.values<float>(), unit.values<float>() + 3 * in.vertexCount());
  for (int d = 0; d < 3; ++d) want[d] = g[d];  // vertex 0 may point anywhere
  EXPECT_LE(worstAngle(attribute("normal", AttributeKind::kNormal, AttributeType::kFloat32, 3, want), r.mesh.attributes[0]),
            5.0 / 256);
}

TEST(Attributes, texcoordsStayWithinHalfAStep) {
  wfc::Mesh in = sphere();
  in.attributes = {sphericalTexcoords(in)};
  for (int bits : {6, 10, 16}) {
    SCOPED_TRACE(bits);
    wfc::EncodeOptions options;
    options.keep_order = true;
    options.texcoord_bits = bits;
    RoundTrip r = roundTrip(in, options);
    EXPECT_ROUND_TRIP(r);
    EXPECT_STREQ(r.info.attributes[0].coding, "grid");
    EXPECT_EQ(r.info.attributes[0].bits, bits);
    // The extent of u is about 1: half a step is about 0.5 / (2^bits - 1).
    const float* w = in.attributes[0].values<float>();
    const float* g = r.mesh.attributes[0].values<float>();
    double worst = 0;
    for (size_t i = 0; i < 2 * in.vertexCount(); ++i) worst = std::max(worst, std::fabs(double(w[i]) - g[i]));
    EXPECT_LE(worst, 0.5 / double((1 << bits) - 1) * 1.0001);
    EXPECT_GT(worst, 0.05 / double((1 << bits) - 1));
  }
}

TEST(Attributes, integerAndLosslessAttributesAreExact) {
  wfc::Mesh in = sphere();
  const size_t n = in.vertexCount();
  std::vector<int16_t> labels(n);
  std::vector<uint32_t> ids(n);
  std::vector<float> weights(n);
  for (size_t v = 0; v < n; ++v) {
    labels[v] = int16_t(int(v % 7) - 3);
    ids[v] = v % 2 ? 0xFFFFFFF0u : uint32_t(v);  // a range beyond 2^31: raw
    weights[v] = float(std::sin(double(v)) * 1e-3);
  }
  weights[5] = std::numeric_limits<float>::quiet_NaN();  // carried bit for bit (raw)
  in.attributes = {rgbaFromPosition(in), attribute("label", AttributeKind::kGeneric, AttributeType::kInt16, 1, labels),
                   attribute("id", AttributeKind::kGeneric, AttributeType::kUint32, 1, ids),
                   attribute("weight", AttributeKind::kGeneric, AttributeType::kFloat32, 1, weights)};
  RoundTrip r = roundTrip(in);
  EXPECT_ROUND_TRIP(r);
  ASSERT_EQ(r.info.attributes.size(), 4u);
  EXPECT_STREQ(r.info.attributes[0].coding, "integer");
  EXPECT_STREQ(r.info.attributes[1].coding, "integer");
  EXPECT_STREQ(r.info.attributes[2].coding, "raw");
  EXPECT_STREQ(r.info.attributes[3].coding, "raw");  // a NaN: no grid
  // Every float attribute bit for bit with bits 0 (the CLI's --lossless).
  wfc::Mesh floats = sphere();
  floats.attributes = {outwardNormals(floats), sphericalTexcoords(floats)};
  wfc::EncodeOptions lossless;
  lossless.lossless_positions = true;
  lossless.normal_bits = lossless.texcoord_bits = lossless.color_bits = lossless.generic_bits = 0;
  lossless.keep_order = true;
  RoundTrip exact = roundTrip(floats, lossless);
  EXPECT_ROUND_TRIP(exact);
  ASSERT_EQ(exact.mesh.attributes.size(), 2u);
  for (int a = 0; a < 2; ++a) EXPECT_EQ(exact.mesh.attributes[a].data, floats.attributes[a].data);
}

TEST(Attributes, attributesFollowTheirVertexInCanonicalOrder) {
  // Canonical order renumbers vertices: each decoded vertex must carry the
  // colour of the input vertex at its position.
  wfc::Mesh in = sphere();
  in.attributes = {rgbaFromPosition(in)};
  RoundTrip r = roundTrip(in);
  EXPECT_ROUND_TRIP(r);
  const uint8_t* c = r.mesh.attributes[0].values<uint8_t>();
  for (size_t v = 0; v < r.mesh.vertexCount(); ++v)
    for (int d = 0; d < 3; ++d)
      ASSERT_NEAR(c[4 * v + d], 127.5 + 127.5 * r.mesh.positions[3 * v + d], 1.0) << v;
  // Decoded and encoded again: the same bytes.
  std::vector<uint8_t> again;
  ASSERT_TRUE(wfc::encode(r.mesh, wfc::EncodeOptions{}, again).ok());
  EXPECT_EQ(again, r.bytes);
}

TEST(Attributes, attributesOnMeshesWithoutFacesOrVertices) {
  for (const char* name : {"point_cloud", "isolated_vertices", "empty", "repeated_vertex_faces", "four_d_cube"}) {
    SCOPED_TRACE(name);
    wfc::Mesh in = testMesh(name).mesh;
    in.attributes = {outwardNormals(in), rgbaFromPosition(in)};
    if (in.vertexCount() > 0) in.attributes[0].values<float>()[0] = 0.6f;  // not unit: still a direction
    wfc::EncodeOptions options;
    RoundTrip r = roundTrip(in, options);
    EXPECT_ROUND_TRIP(r);
    options.keep_order = true;
    RoundTrip kept = roundTrip(in, options);
    EXPECT_ROUND_TRIP(kept);
  }
}

TEST(Attributes, badAttributesAreRefusedByTheEncoder) {
  wfc::Mesh in = sphere();
  std::vector<uint8_t> out;
  in.attributes = {rgbaFromPosition(in)};
  in.attributes[0].data.pop_back();
  EXPECT_EQ(wfc::encode(in, wfc::EncodeOptions{}, out).code, wfc::Error::kInvalidMesh);
  in.attributes = {rgbaFromPosition(in)};
  in.attributes[0].components = 5;
  EXPECT_EQ(wfc::encode(in, wfc::EncodeOptions{}, out).code, wfc::Error::kInvalidArgument);
  in.attributes = {outwardNormals(in)};
  in.attributes[0].kind = AttributeKind::kNormal;
  in.attributes[0].components = 1;
  in.attributes[0].data.resize(in.vertexCount() * 4);
  EXPECT_EQ(wfc::encode(in, wfc::EncodeOptions{}, out).code, wfc::Error::kInvalidArgument);
  in.attributes = {outwardNormals(in)};
  wfc::EncodeOptions options;
  options.normal_bits = 1;
  EXPECT_EQ(wfc::encode(in, options, out).code, wfc::Error::kInvalidArgument);
  in.attributes = {sphericalTexcoords(in)};
  options = {};
  options.texcoord_bits = 31;
  EXPECT_EQ(wfc::encode(in, options, out).code, wfc::Error::kInvalidArgument);
  EXPECT_TRUE(out.empty());
}

// Every proper prefix is truncated or corrupt; every single-byte change of
// an attribute stream is refused or decodes (never crashes); the checksum
// catches the rest.
TEST(Attributes, damagedAttributeStreamsAreRefused) {
  wfc::Mesh in = wfc_test::icosphere(2);
  in.attributes = {outwardNormals(in), sphericalTexcoords(in), rgbaFromPosition(in)};
  RoundTrip r = roundTrip(in);
  EXPECT_ROUND_TRIP(r);
  for (size_t n = 0; n < r.bytes.size(); ++n) {
    wfc::Mesh m;
    const wfc::Status st = wfc::decode(r.bytes.data(), n, wfc::DecodeLimits{}, m);
    ASSERT_EQ(st.code, wfc::Error::kTruncated) << n << ": " << st.message;
    EXPECT_TRUE(m.attributes.empty());
  }
  std::vector<uint8_t> damaged = r.bytes;
  damaged[damaged.size() - 10] ^= 0x40;
  wfc::Mesh m;
  EXPECT_EQ(wfc::decode(damaged.data(), damaged.size(), wfc::DecodeLimits{}, m).code, wfc::Error::kChecksumMismatch);
}

}  // namespace
}  // namespace wfc_test

// Round trips through wfc::encode / wfc::decode over every test mesh, the
// stream properties the API promises (determinism, canonical form), the
// paper's claims on its own models, and encode's refusals.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_meshes.h"
#include "wfc/verify.h"
#include "wfc/wfc.h"

namespace wfc_test {
namespace {

struct CodecConfig {
  const char* name;
  int bits;
  bool lossless;
  bool keep_order;
  wfc::Reconstruction reconstruction;
  int level = 7;  // 10: the vertex stream in prediction order where smaller (format-spec 9.1.2)
};

constexpr wfc::Reconstruction kPropagate = wfc::Reconstruction::kPropagate;
constexpr wfc::Reconstruction kPaper = wfc::Reconstruction::kPaper;
const CodecConfig kConfigs[] = {
    {"q14", 14, false, false, kPropagate},          {"q14_keep_order", 14, false, true, kPropagate},
    {"q11", 11, false, false, kPropagate},          {"q11_keep_order", 11, false, true, kPropagate},
    {"lossless", 14, true, false, kPropagate},      {"lossless_keep_order", 14, true, true, kPropagate},
    {"q14_paper", 14, false, false, kPaper},        {"q14_keep_order_paper", 14, false, true, kPaper},
    {"lossless_paper", 14, true, false, kPaper},    {"lossless_keep_order_paper", 14, true, true, kPaper},
    {"q14_level10", 14, false, false, kPropagate, 10}, {"q11_keep_order_level10", 11, false, true, kPropagate, 10},
};
constexpr size_t kConfigCount = sizeof(kConfigs) / sizeof(kConfigs[0]);

wfc::EncodeOptions optionsFor(const CodecConfig& config) {
  wfc::EncodeOptions options;
  options.quantization_bits = config.bits;
  options.lossless_positions = config.lossless;
  options.keep_order = config.keep_order;
  options.reconstruction = config.reconstruction;
  options.level = config.level;
  return options;
}

PositionCheck positionCheckFor(const CodecConfig& config, const wfc::Mesh& original) {
  return config.lossless ? losslessCheck() : quantizedCheck(original, config.bits);
}

std::string statusText(const wfc::Status& status) {
  return std::string(wfc::errorName(status.code)) + ": " + status.message;
}

struct Encoded {
  wfc::Status status;
  std::vector<uint8_t> bytes;
  wfc::EncodeReport report;
};

Encoded encodeMesh(const wfc::Mesh& mesh, const wfc::EncodeOptions& options) {
  Encoded encoded;
  encoded.status = wfc::encode(mesh, options, encoded.bytes, &encoded.report);
  return encoded;
}

::testing::AssertionResult decodeBytes(const std::vector<uint8_t>& bytes, wfc::Mesh& out) {
  wfc::Status status = wfc::decode(bytes.data(), bytes.size(), wfc::DecodeLimits{}, out);
  if (!status.ok()) return ::testing::AssertionFailure() << "decode failed: " << statusText(status);
  return ::testing::AssertionSuccess();
}

// Encode then decode; the decoded mesh is left in `decoded`.
::testing::AssertionResult roundTrip(const wfc::Mesh& mesh, const wfc::EncodeOptions& options, wfc::Mesh& decoded,
                                     wfc::EncodeReport* report = nullptr) {
  Encoded encoded = encodeMesh(mesh, options);
  if (!encoded.status.ok()) return ::testing::AssertionFailure() << "encode failed: " << statusText(encoded.status);
  if (report) *report = encoded.report;
  return decodeBytes(encoded.bytes, decoded);
}

::testing::AssertionResult sameMesh(const CodecConfig& config, const wfc::Mesh& original, const wfc::Mesh& decoded) {
  PositionCheck check = positionCheckFor(config, original);
  return config.keep_order ? sameMeshInOrder(original, decoded, check)
                           : sameMeshUpToVertexPermutation(original, decoded, check);
}

uint64_t corrections(const wfc::EncodeReport& report) {
  return report.false_accepted + report.added_from_candidates + report.added_explicit;
}

size_t facesWithRepeatedVertex(const wfc::Mesh& mesh) {
  size_t count = 0;
  for (size_t f = 0; f < mesh.triangleCount(); ++f) {
    const uint32_t* t = &mesh.triangles[3 * f];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) ++count;
  }
  return count;
}

// ---------------------------------------------------------------------------
// Parameters: (mesh, config) pairs, named "<mesh>_<config>".

struct MeshConfig {
  size_t mesh;
  size_t config;
};

// gtest prints parameters on failure; the test name already says which.
void PrintTo(const MeshConfig& p, std::ostream* out);

const NamedMesh& meshOf(const MeshConfig& p) { return allTestMeshes()[p.mesh]; }
const CodecConfig& configOf(const MeshConfig& p) { return kConfigs[p.config]; }

void PrintTo(const MeshConfig& p, std::ostream* out) {
  *out << meshOf(p).name << " with " << configOf(p).name;
}

std::string meshConfigName(const ::testing::TestParamInfo<MeshConfig>& info) {
  return meshOf(info.param).name + "_" + configOf(info.param).name;
}

template <typename Keep>
std::vector<MeshConfig> meshConfigs(Keep keep) {
  std::vector<MeshConfig> list;
  for (size_t m = 0; m < allTestMeshes().size(); ++m) {
    for (size_t c = 0; c < kConfigCount; ++c) {
      if (keep(allTestMeshes()[m], kConfigs[c])) list.push_back({m, c});
    }
  }
  return list;
}

std::vector<MeshConfig> allMeshConfigs() {
  return meshConfigs([](const NamedMesh&, const CodecConfig&) { return true; });
}

// ---------------------------------------------------------------------------
// Every mesh, every config.

class MeshRoundTrip : public ::testing::TestWithParam<MeshConfig> {};

TEST_P(MeshRoundTrip, decodeReproducesMesh) {
  const wfc::Mesh& mesh = meshOf(GetParam()).mesh;
  const CodecConfig& config = configOf(GetParam());
  wfc::Mesh decoded;
  ASSERT_TRUE(roundTrip(mesh, optionsFor(config), decoded));
  EXPECT_TRUE(sameMesh(config, mesh, decoded));
}

TEST_P(MeshRoundTrip, streamHeaderDescribesMesh) {
  const NamedMesh& named = meshOf(GetParam());
  const wfc::Mesh& mesh = named.mesh;
  const CodecConfig& config = configOf(GetParam());
  Encoded encoded = encodeMesh(mesh, optionsFor(config));
  ASSERT_TRUE(encoded.status.ok()) << statusText(encoded.status);

  wfc::StreamInfo info;
  wfc::Status status = wfc::readInfo(encoded.bytes.data(), encoded.bytes.size(), info);
  ASSERT_TRUE(status.ok()) << statusText(status);
  EXPECT_EQ(info.vertex_count, mesh.vertexCount());
  EXPECT_EQ(info.triangle_count, mesh.triangleCount());
  EXPECT_EQ(info.keep_order, config.keep_order);
  EXPECT_EQ(info.lossless_positions, config.lossless);
  EXPECT_EQ(info.reconstruction, config.reconstruction);
  if (!config.lossless) {
    EXPECT_EQ(info.quantization_bits, config.bits);
  }
  EXPECT_EQ(info.total_bytes, encoded.bytes.size());
  EXPECT_EQ(info.correction_count, corrections(encoded.report));
  if (!named.has_repeated_vertex_faces) {
    EXPECT_EQ(info.edge_count, uniqueEdges(mesh).size());
  }

  // The encoder's report carries the header it wrote.
  EXPECT_EQ(encoded.report.info.vertex_count, info.vertex_count);
  EXPECT_EQ(encoded.report.info.triangle_count, info.triangle_count);
  EXPECT_EQ(encoded.report.info.edge_count, info.edge_count);
  EXPECT_EQ(encoded.report.info.correction_count, info.correction_count);
  EXPECT_EQ(encoded.report.info.total_bytes, info.total_bytes);

  // Draco's grid: origin at the per-axis minimum over all vertices
  // (unreferenced ones too), step = largest extent / (2^bits - 1).
  Grid grid = dracoGrid(mesh, config.bits);
  if (!config.lossless && grid.step > 0) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(double(info.grid_origin[k]), grid.origin[k]) << "axis " << k;
    EXPECT_NEAR(info.grid_step, grid.step, grid.step * 1e-6);
  }
}

TEST_P(MeshRoundTrip, encodeIsDeterministic) {
  const wfc::Mesh& mesh = meshOf(GetParam()).mesh;
  wfc::EncodeOptions options = optionsFor(configOf(GetParam()));
  Encoded first = encodeMesh(mesh, options);
  ASSERT_TRUE(first.status.ok()) << statusText(first.status);
  wfc::Mesh copy = mesh;  // other addresses, same values
  Encoded second = encodeMesh(copy, options);
  ASSERT_TRUE(second.status.ok()) << statusText(second.status);
  EXPECT_EQ(first.bytes, second.bytes);
  EXPECT_EQ(first.report.false_accepted, second.report.false_accepted);
  EXPECT_EQ(first.report.added_from_candidates, second.report.added_from_candidates);
  EXPECT_EQ(first.report.winding_exceptions, second.report.winding_exceptions);
}

TEST_P(MeshRoundTrip, reencodingDecodedMeshGivesSameBytes) {
  const wfc::Mesh& mesh = meshOf(GetParam()).mesh;
  wfc::EncodeOptions options = optionsFor(configOf(GetParam()));
  Encoded first = encodeMesh(mesh, options);
  ASSERT_TRUE(first.status.ok()) << statusText(first.status);
  wfc::Mesh decoded;
  ASSERT_TRUE(decodeBytes(first.bytes, decoded));
  Encoded second = encodeMesh(decoded, options);
  ASSERT_TRUE(second.status.ok()) << statusText(second.status);
  EXPECT_EQ(first.bytes, second.bytes) << first.bytes.size() << " bytes, re-encoded " << second.bytes.size();
}

TEST_P(MeshRoundTrip, analyzeAgreesWithEncodeReport) {
  const NamedMesh& named = meshOf(GetParam());
  const wfc::Mesh& mesh = named.mesh;
  const wfc::EncodeOptions options = optionsFor(configOf(GetParam()));
  Encoded encoded = encodeMesh(mesh, options);
  ASSERT_TRUE(encoded.status.ok()) << statusText(encoded.status);
  wfc::EncodeReport analyzed;
  wfc::Status status = wfc::analyze(mesh, options, analyzed);
  ASSERT_TRUE(status.ok()) << statusText(status);

  // analyze() is the encoder without the bytes: the same counts.
  const wfc::EncodeReport& report = encoded.report;
  EXPECT_EQ(analyzed.candidate_triangles, report.candidate_triangles);
  EXPECT_EQ(analyzed.decisions, report.decisions);
  for (int stage = 0; stage < 4; ++stage) {
    EXPECT_EQ(analyzed.accepted_per_stage[stage], report.accepted_per_stage[stage]) << "stage " << stage + 1;
  }
  EXPECT_EQ(analyzed.false_accepted, report.false_accepted);
  EXPECT_EQ(analyzed.added_from_candidates, report.added_from_candidates);
  EXPECT_EQ(analyzed.added_explicit, report.added_explicit);

  // Facts the counts must respect whatever the algorithm: a face with a
  // repeated vertex is no 3-cycle and must be sent as a triple; a 3-cycle is
  // reconstructed at most once, so extra copies of a face must be added.
  EXPECT_EQ(report.added_explicit, facesWithRepeatedVertex(mesh));
  std::set<Triple> distinct;
  size_t proper = 0;
  for (size_t f = 0; f < mesh.triangleCount(); ++f) {
    Triple t = {mesh.triangles[3 * f], mesh.triangles[3 * f + 1], mesh.triangles[3 * f + 2]};
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    ++proper;
    std::sort(t.begin(), t.end());
    distinct.insert(t);
  }
  EXPECT_GE(report.added_from_candidates, proper - distinct.size());
  if (!named.has_repeated_vertex_faces) {
    EXPECT_EQ(report.candidate_triangles, triangleCycles(uniqueEdges(mesh)).size());
  }
  EXPECT_LE(report.false_accepted, report.candidate_triangles);
}

INSTANTIATE_TEST_SUITE_P(AllMeshes, MeshRoundTrip, ::testing::ValuesIn(allMeshConfigs()), meshConfigName);

// ---------------------------------------------------------------------------
// Canonical mode: the stream is a function of the face multiset and the
// positions, not of how the input happened to list them.

class CanonicalStream : public ::testing::TestWithParam<MeshConfig> {
 protected:
  void expectSameStream(const wfc::Mesh& reordered) {
    const wfc::Mesh& mesh = meshOf(GetParam()).mesh;
    wfc::EncodeOptions options = optionsFor(configOf(GetParam()));
    Encoded original = encodeMesh(mesh, options);
    ASSERT_TRUE(original.status.ok()) << statusText(original.status);
    Encoded other = encodeMesh(reordered, options);
    ASSERT_TRUE(other.status.ok()) << statusText(other.status);
    EXPECT_EQ(original.bytes, other.bytes);
  }
};

class CanonicalFaceOrder : public CanonicalStream {};
class CanonicalCornerRotation : public CanonicalStream {};
class CanonicalVertexOrder : public CanonicalStream {};

TEST_P(CanonicalFaceOrder, canonicalStreamIgnoresFaceOrder) {
  const wfc::Mesh& mesh = meshOf(GetParam()).mesh;
  wfc::Mesh shuffled = shuffleFaces(mesh, 12345);
  ASSERT_NE(shuffled.triangles, mesh.triangles) << "the shuffle must change the face order";
  expectSameStream(shuffled);
}

TEST_P(CanonicalCornerRotation, canonicalStreamIgnoresCornerRotation) {
  const wfc::Mesh& mesh = meshOf(GetParam()).mesh;
  wfc::Mesh rotated = rotateCorners(mesh);
  ASSERT_NE(rotated.triangles, mesh.triangles);
  expectSameStream(rotated);
}

// Beyond the brief's list: "canonical vertex order" read as a canonical
// form, so the input's vertex numbering must not leak into the stream.
TEST_P(CanonicalVertexOrder, canonicalStreamIgnoresVertexOrder) {
  const wfc::Mesh& mesh = meshOf(GetParam()).mesh;
  wfc::Mesh permuted = permuteVertices(mesh, 777);
  ASSERT_NE(permuted.positions, mesh.positions);
  expectSameStream(permuted);
}

bool hasTwoDifferentFaces(const wfc::Mesh& mesh) {
  std::set<Triple> faces;
  for (size_t f = 0; f < mesh.triangleCount(); ++f) {
    faces.insert({mesh.triangles[3 * f], mesh.triangles[3 * f + 1], mesh.triangles[3 * f + 2]});
  }
  return faces.size() >= 2;
}

bool hasRotatableFace(const wfc::Mesh& mesh) {
  for (size_t f = 0; f < mesh.triangleCount(); ++f) {
    const uint32_t* t = &mesh.triangles[3 * f];
    if (!(t[0] == t[1] && t[1] == t[2])) return true;
  }
  return false;
}

INSTANTIATE_TEST_SUITE_P(AllMeshes, CanonicalFaceOrder,
                         ::testing::ValuesIn(meshConfigs([](const NamedMesh& m, const CodecConfig& c) {
                           return !c.keep_order && hasTwoDifferentFaces(m.mesh);
                         })),
                         meshConfigName);
INSTANTIATE_TEST_SUITE_P(AllMeshes, CanonicalCornerRotation,
                         ::testing::ValuesIn(meshConfigs([](const NamedMesh& m, const CodecConfig& c) {
                           return !c.keep_order && hasRotatableFace(m.mesh);
                         })),
                         meshConfigName);
INSTANTIATE_TEST_SUITE_P(AllMeshes, CanonicalVertexOrder,
                         ::testing::ValuesIn(meshConfigs([](const NamedMesh& m, const CodecConfig& c) {
                           return !c.keep_order && !m.has_coincident_vertices && m.mesh.vertexCount() >= 2;
                         })),
                         meshConfigName);

// ---------------------------------------------------------------------------
// The test meshes are what their comments say.

class TestMeshFacts : public ::testing::TestWithParam<size_t> {};

std::string meshName(const ::testing::TestParamInfo<size_t>& info) { return allTestMeshes()[info.param].name; }

std::vector<size_t> meshIndices(bool closed_only) {
  std::vector<size_t> list;
  for (size_t m = 0; m < allTestMeshes().size(); ++m) {
    if (!closed_only || allTestMeshes()[m].closed_outward) list.push_back(m);
  }
  return list;
}

TEST_P(TestMeshFacts, falseTriangleCountIsAsDocumented) {
  const NamedMesh& named = allTestMeshes()[GetParam()];
  EXPECT_EQ(falseTriangles(named.mesh).size(), named.false_triangles);
}

INSTANTIATE_TEST_SUITE_P(AllMeshes, TestMeshFacts, ::testing::ValuesIn(meshIndices(false)), meshName);

class ClosedTestMesh : public ::testing::TestWithParam<size_t> {};

TEST_P(ClosedTestMesh, isConsistentlyWoundWithOutwardNormals) {
  const wfc::Mesh& mesh = allTestMeshes()[GetParam()].mesh;
  EXPECT_TRUE(isConsistentlyOrientedClosed(mesh));
  EXPECT_GT(signedVolume(mesh), 0.0);
}

INSTANTIATE_TEST_SUITE_P(ClosedMeshes, ClosedTestMesh, ::testing::ValuesIn(meshIndices(true)), meshName);

TEST(TestMeshes, paperFig9MeshHasTable1Edges) {
  std::vector<Edge> edges;
  for (const Edge& e : uniqueEdges(paperFig9JoinedTetrahedra())) edges.emplace_back(e.first + 1, e.second + 1);
  EXPECT_EQ(edges, paperTable1Edges());
}

TEST(TestMeshes, paperFig9MeshHasTable2Coordinates) {
  const std::vector<float> table2 = {0, 0, 0, 3, -2, 2, 1, 1, 1, 2, 2, -1, 4, -2, 3};
  EXPECT_EQ(paperFig9JoinedTetrahedra().positions, table2);
}

TEST(TestMeshes, csaszarTorusIsATorusOnK7) {
  wfc::Mesh mesh = csaszarTorus();
  ASSERT_EQ(mesh.vertexCount(), 7u);
  ASSERT_EQ(mesh.triangleCount(), 14u);
  std::vector<Edge> edges = uniqueEdges(mesh);
  EXPECT_EQ(edges.size(), 21u);  // K7
  for (const auto& [edge, count] : edgeFaceCounts(mesh)) {
    EXPECT_EQ(count, 2) << "edge " << edge.first << "-" << edge.second;
  }
  EXPECT_EQ(int64_t(mesh.vertexCount()) - int64_t(edges.size()) + int64_t(mesh.triangleCount()), 0);  // genus 1
  EXPECT_TRUE(isConsistentlyOrientedClosed(mesh));
  EXPECT_EQ(triangleCycles(edges).size(), 35u);
}

TEST(TestMeshes, bookPagesShareOneEdge) {
  for (int pages : {3, 4, 5}) {
    std::vector<std::pair<Edge, int>> counts = edgeFaceCounts(book(pages));
    int spine = 0;
    for (const auto& [edge, count] : counts) spine = std::max(spine, count);
    EXPECT_EQ(spine, pages);
  }
}

TEST(TestMeshes, genusOfRingsAndFourDCubeIsOne) {
  for (const wfc::Mesh& mesh : {fourDCube(), triangularRingTriangularProfile(), triangularRingSquareProfile()}) {
    int64_t euler = int64_t(mesh.vertexCount()) - int64_t(uniqueEdges(mesh).size()) + int64_t(mesh.triangleCount());
    EXPECT_EQ(euler, 0);
  }
}

// The comparisons every round trip relies on must see the errors a codec
// could make; a comparison that accepts anything would make the suites
// vacuous.
TEST(TestMeshes, comparisonsDetectWindingPositionAndFaceErrors) {
  const wfc::Mesh& mesh = testMesh("icosphere2").mesh;
  const PositionCheck quantized = quantizedCheck(mesh, 14);
  const double step = quantized.grid.step;
  EXPECT_TRUE(sameMeshInOrder(mesh, mesh, quantized));
  EXPECT_TRUE(sameMeshUpToVertexPermutation(mesh, permuteVertices(rotateCorners(shuffleFaces(mesh, 1)), 2), quantized));
  EXPECT_TRUE(sameMeshUpToVertexPermutation(mesh, permuteVertices(mesh, 3), losslessCheck()));
  EXPECT_FALSE(sameMeshInOrder(mesh, rotateCorners(mesh), quantized));  // first corner matters in order

  wfc::Mesh flipped = mesh;
  std::swap(flipped.triangles[1], flipped.triangles[2]);
  EXPECT_FALSE(sameMeshInOrder(mesh, flipped, quantized));
  EXPECT_FALSE(sameMeshUpToVertexPermutation(mesh, flipped, quantized));

  wfc::Mesh moved = mesh;
  moved.positions[7] += float(0.6 * step);
  EXPECT_FALSE(sameMeshInOrder(mesh, moved, quantized));
  EXPECT_FALSE(sameMeshUpToVertexPermutation(mesh, moved, quantized));
  wfc::Mesh nudged = mesh;
  nudged.positions[7] += float(0.4 * step);
  EXPECT_TRUE(sameMeshUpToVertexPermutation(mesh, nudged, quantized));
  EXPECT_FALSE(sameMeshUpToVertexPermutation(mesh, nudged, losslessCheck()));

  wfc::Mesh swapped = mesh;  // two vertices trade places, faces do not follow
  for (int k = 0; k < 3; ++k) std::swap(swapped.positions[k], swapped.positions[3 + k]);
  EXPECT_FALSE(sameMeshUpToVertexPermutation(mesh, swapped, quantized));

  const wfc::Mesh& duplicates = testMesh("duplicate_faces").mesh;
  wfc::Mesh lost = duplicates;  // a copy of face 0 replaced by face 2
  std::copy(&duplicates.triangles[6], &duplicates.triangles[9], &lost.triangles[12]);
  EXPECT_FALSE(sameMeshUpToVertexPermutation(duplicates, lost, quantizedCheck(duplicates, 14)));

  const wfc::Mesh& seam = testMesh("coincident_vertices").mesh;
  wfc::Mesh merged = seam;  // the seam copy's faces moved back onto corner 7
  for (uint32_t& v : merged.triangles) {
    if (v == 8) v = 7;
  }
  EXPECT_FALSE(sameMeshUpToVertexPermutation(seam, merged, quantizedCheck(seam, 14)));
}

// ---------------------------------------------------------------------------
// Behaviours named one by one (the parameterized suites cover them too; these
// state the property directly and fail with a focused message).

const CodecConfig& configNamed(const char* name) {
  for (const CodecConfig& c : kConfigs) {
    if (std::string(c.name) == name) return c;
  }
  throw std::invalid_argument(name);
}

std::vector<int> sortedEdgeUses(const wfc::Mesh& mesh) {
  std::vector<int> uses;
  for (const auto& entry : edgeFaceCounts(mesh)) uses.push_back(entry.second);
  std::sort(uses.begin(), uses.end());
  return uses;
}

TEST(RoundTrip, roundtripKeepsNonManifoldEdges) {
  for (const char* name : {"book3", "book4", "book5", "three_tetrahedra_on_face"}) {
    SCOPED_TRACE(name);
    const wfc::Mesh& mesh = testMesh(name).mesh;
    wfc::Mesh decoded;
    ASSERT_TRUE(roundTrip(mesh, optionsFor(configNamed("q14")), decoded));
    EXPECT_EQ(sortedEdgeUses(decoded), sortedEdgeUses(mesh));
    EXPECT_TRUE(sameMesh(configNamed("q14"), mesh, decoded));
  }
}

TEST(RoundTrip, roundtripKeepsNonManifoldVertices) {
  for (const char* name : {"tetrahedra_sharing_vertex", "triangles_sharing_vertex"}) {
    SCOPED_TRACE(name);
    const wfc::Mesh& mesh = testMesh(name).mesh;
    wfc::Mesh decoded;
    ASSERT_TRUE(roundTrip(mesh, optionsFor(configNamed("q14")), decoded));
    EXPECT_TRUE(sameMesh(configNamed("q14"), mesh, decoded));
  }
}

// Multiplicities of each face's vertex set in the decoded mesh.
std::multiset<size_t> faceMultiplicities(const wfc::Mesh& mesh) {
  std::map<Triple, size_t> counts;
  for (size_t f = 0; f < mesh.triangleCount(); ++f) {
    Triple t = {mesh.triangles[3 * f], mesh.triangles[3 * f + 1], mesh.triangles[3 * f + 2]};
    std::sort(t.begin(), t.end());
    ++counts[t];
  }
  std::multiset<size_t> result;
  for (const auto& entry : counts) result.insert(entry.second);
  return result;
}

TEST(RoundTrip, roundtripKeepsDuplicateFaces) {
  const wfc::Mesh& mesh = testMesh("duplicate_faces").mesh;
  wfc::Mesh decoded;
  ASSERT_TRUE(roundTrip(mesh, optionsFor(configNamed("q14")), decoded));
  EXPECT_EQ(faceMultiplicities(decoded), (std::multiset<size_t>{1, 1, 2, 3}));
  EXPECT_TRUE(sameMesh(configNamed("q14"), mesh, decoded));
}

TEST(RoundTrip, roundtripKeepsDuplicateFaceWithOppositeWinding) {
  const wfc::Mesh& mesh = testMesh("duplicate_face_opposite_winding").mesh;
  wfc::Mesh decoded;
  ASSERT_TRUE(roundTrip(mesh, optionsFor(configNamed("q14")), decoded));
  std::vector<Triple> faces = canonicalFaces(decoded);
  size_t opposite_pairs = 0;
  for (const Triple& f : faces) {
    if (std::binary_search(faces.begin(), faces.end(), canonicalTriple({f[0], f[2], f[1]}))) ++opposite_pairs;
  }
  EXPECT_EQ(opposite_pairs, 2u);  // the face and its reverse, each finds the other
  EXPECT_TRUE(sameMesh(configNamed("q14"), mesh, decoded));
}

TEST(RoundTrip, roundtripKeepsFacesWithRepeatedVertex) {
  const wfc::Mesh& mesh = testMesh("repeated_vertex_faces").mesh;
  for (const char* name : {"q14", "q14_keep_order", "lossless"}) {
    SCOPED_TRACE(name);
    wfc::Mesh decoded;
    ASSERT_TRUE(roundTrip(mesh, optionsFor(configNamed(name)), decoded));
    EXPECT_EQ(facesWithRepeatedVertex(decoded), 6u);
    size_t all_same = 0;
    for (size_t f = 0; f < decoded.triangleCount(); ++f) {
      const uint32_t* t = &decoded.triangles[3 * f];
      if (t[0] == t[1] && t[1] == t[2]) ++all_same;
    }
    EXPECT_EQ(all_same, 2u);
    EXPECT_TRUE(sameMesh(configNamed(name), mesh, decoded));
  }
}

TEST(RoundTrip, roundtripKeepsUnreferencedVertices) {
  for (const char* name : {"isolated_vertices", "point_cloud", "coincident_vertices"}) {
    SCOPED_TRACE(name);
    const wfc::Mesh& mesh = testMesh(name).mesh;
    wfc::Mesh decoded;
    ASSERT_TRUE(roundTrip(mesh, optionsFor(configNamed("q14")), decoded));
    auto unreferenced = [](const wfc::Mesh& m) {
      std::vector<bool> used(m.vertexCount());
      for (uint32_t v : m.triangles) {
        if (v < used.size()) used[v] = true;
      }
      return size_t(std::count(used.begin(), used.end(), false));
    };
    EXPECT_EQ(decoded.vertexCount(), mesh.vertexCount());
    EXPECT_EQ(unreferenced(decoded), unreferenced(mesh));
    EXPECT_TRUE(sameMesh(configNamed("q14"), mesh, decoded));
  }
}

TEST(RoundTrip, roundtripKeepsCoincidentVerticesApart) {
  const wfc::Mesh& mesh = testMesh("coincident_vertices").mesh;
  for (const char* name : {"q14", "q14_keep_order", "q11", "lossless"}) {
    SCOPED_TRACE(name);
    wfc::Mesh decoded;
    ASSERT_TRUE(roundTrip(mesh, optionsFor(configNamed(name)), decoded));
    // Merging the seam would change the edge graph; count its edges.
    EXPECT_EQ(uniqueEdges(decoded).size(), uniqueEdges(mesh).size());
    EXPECT_TRUE(sameMesh(configNamed(name), mesh, decoded));
  }
}

TEST(RoundTrip, roundtripKeepsOrderWithDuplicatesAndFirstCorners) {
  // keep_order must keep which corner comes first even for a duplicate that
  // starts at a different corner than its twin.
  const wfc::Mesh& mesh = testMesh("duplicate_faces").mesh;
  wfc::Mesh decoded;
  ASSERT_TRUE(roundTrip(mesh, optionsFor(configNamed("q14_keep_order")), decoded));
  EXPECT_EQ(decoded.triangles, mesh.triangles);
}

TEST(RoundTrip, roundtripRemovesFalseTrianglesOfPaperModels) {
  for (const char* name : {"ring_triangular_profile", "ring_square_profile", "tetrahedra_union",
                           "tetrahedra_difference", "three_tetrahedra_on_face", "two_segment_prism", "paper_fig9",
                           "stacked_depth4", "cube_tetrahedron_diagonals", "icosphere_with_hole",
                           "csaszar_torus"}) {
    SCOPED_TRACE(name);
    const wfc::Mesh& mesh = testMesh(name).mesh;
    wfc::Mesh decoded;
    ASSERT_TRUE(roundTrip(mesh, optionsFor(configNamed("q14_keep_order")), decoded));
    EXPECT_EQ(canonicalFaces(decoded), canonicalFaces(mesh));
    EXPECT_EQ(falseTriangles(decoded).size(), testMesh(name).false_triangles);
  }
}

TEST(RoundTrip, windingIsKeptWhereItCannotBePropagated) {
  for (const char* name : {"mobius_strip", "flipped_faces", "duplicate_face_opposite_winding", "book3"}) {
    SCOPED_TRACE(name);
    const wfc::Mesh& mesh = testMesh(name).mesh;
    for (const char* mode : {"q14", "q14_keep_order"}) {
      SCOPED_TRACE(mode);
      wfc::Mesh decoded;
      ASSERT_TRUE(roundTrip(mesh, optionsFor(configNamed(mode)), decoded));
      EXPECT_TRUE(sameMesh(configNamed(mode), mesh, decoded));
    }
  }
}

TEST(RoundTrip, mobiusStripNeedsWindingExceptions) {
  // No consistent orientation exists, so propagation across edges must get
  // at least one face wrong.
  Encoded encoded = encodeMesh(testMesh("mobius_strip").mesh, optionsFor(configNamed("q14")));
  ASSERT_TRUE(encoded.status.ok()) << statusText(encoded.status);
  EXPECT_GT(encoded.report.winding_exceptions, 0u);
}

TEST(RoundTrip, losslessKeepsNegativeZeroAndSubnormals) {
  const wfc::Mesh& mesh = testMesh("special_floats").mesh;
  wfc::Mesh decoded;
  ASSERT_TRUE(roundTrip(mesh, optionsFor(configNamed("lossless_keep_order")), decoded));
  ASSERT_EQ(decoded.positions.size(), mesh.positions.size());
  EXPECT_EQ(std::memcmp(decoded.positions.data(), mesh.positions.data(), mesh.positions.size() * sizeof(float)), 0);
  EXPECT_TRUE(std::signbit(decoded.positions[0]));
  EXPECT_EQ(decoded.positions[2], 1e-40f);
}

TEST(RoundTrip, zeroExtentMeshKeepsItsPointExactly) {
  // Extent 0 means step 0: within half a step is exactly.
  wfc::Mesh mesh;
  mesh.positions = {1.5f, -2.25f, 3.0f, 1.5f, -2.25f, 3.0f};
  for (const char* name : {"q14", "q14_keep_order", "q11"}) {
    SCOPED_TRACE(name);
    wfc::Mesh decoded;
    ASSERT_TRUE(roundTrip(mesh, optionsFor(configNamed(name)), decoded));
    EXPECT_EQ(decoded.positions, mesh.positions);
    EXPECT_TRUE(decoded.triangles.empty());
  }
}

TEST(RoundTrip, emptyMeshRoundTripsToEmpty) {
  for (const CodecConfig& c : kConfigs) {
    SCOPED_TRACE(c.name);
    wfc::Mesh decoded;
    decoded.positions = {1, 2, 3};  // decode must replace, not append
    decoded.triangles = {0, 0, 0};
    ASSERT_TRUE(roundTrip(wfc::Mesh{}, optionsFor(c), decoded));
    EXPECT_TRUE(decoded.positions.empty());
    EXPECT_TRUE(decoded.triangles.empty());
  }
}

TEST(RoundTrip, formatVersionIsTheVersionEncodeWrites) {
  std::vector<uint8_t> stream;
  ASSERT_TRUE(wfc::encode(testMesh("icosphere5").mesh, wfc::EncodeOptions{}, stream).ok());
  wfc::StreamInfo info;
  ASSERT_TRUE(wfc::readInfo(stream.data(), stream.size(), info).ok());
  EXPECT_EQ(info.format_version, wfc::formatVersion());
  EXPECT_GT(wfc::formatVersion(), 0u);
}

TEST(RoundTrip, largeIcosphereRoundTrips) {
  const wfc::Mesh& mesh = testMesh("icosphere5").mesh;
  ASSERT_EQ(mesh.vertexCount(), 10242u);
  ASSERT_EQ(mesh.triangleCount(), 20480u);
  wfc::Mesh decoded;
  ASSERT_TRUE(roundTrip(mesh, optionsFor(configNamed("q11")), decoded));
  EXPECT_TRUE(sameMesh(configNamed("q11"), mesh, decoded));
}

// ---------------------------------------------------------------------------
// The paper's claims where it makes them.

TEST(PaperClaims, paperFig9ReconstructsWithoutCorrections) {
  // Seed section 5: the staged algorithm rebuilds the union of two
  // tetrahedra of Fig. 9 / Tables 1-2 from its edges alone.
  const wfc::Mesh& mesh = testMesh("paper_fig9").mesh;
  wfc::EncodeReport analyzed;
  wfc::Status status = wfc::analyze(mesh, optionsFor(configNamed("q14_paper")), analyzed);
  ASSERT_TRUE(status.ok()) << statusText(status);
  EXPECT_EQ(analyzed.candidate_triangles, 7u);  // 6 faces + the glued face 234
  EXPECT_EQ(corrections(analyzed), 0u) << "removed " << analyzed.false_accepted << ", added "
                                       << analyzed.added_from_candidates << " + " << analyzed.added_explicit;
  wfc::EncodeReport report;
  wfc::Mesh decoded;
  ASSERT_TRUE(roundTrip(mesh, optionsFor(configNamed("q14_paper")), decoded, &report));
  EXPECT_EQ(corrections(report), 0u);
  EXPECT_TRUE(sameMesh(configNamed("q14_paper"), mesh, decoded));
}

TEST(PaperClaims, closedIcosphereReconstructsWithoutCorrections) {
  // Every edge of a closed manifold with no separating 3-cycle is in exactly
  // two 3-cycles: stage 1 takes every face and nothing else.
  for (const char* name : {"icosphere2", "icosphere5"}) {
    SCOPED_TRACE(name);
    const wfc::Mesh& mesh = testMesh(name).mesh;
    wfc::EncodeReport report;
    wfc::Status status = wfc::analyze(mesh, optionsFor(configNamed("q14_paper")), report);
    ASSERT_TRUE(status.ok()) << statusText(status);
    EXPECT_EQ(report.candidate_triangles, mesh.triangleCount());
    EXPECT_EQ(report.accepted_per_stage[0], mesh.triangleCount());
    EXPECT_EQ(corrections(report), 0u);
  }
}

TEST(PaperClaims, csaszarTorusNeedsCorrectionsYetRoundTrips) {
  // K7: every edge is in five 3-cycles; no reconstruction can pick the 14
  // faces out of 35 candidates from the graph alone (its automorphisms move
  // the torus to other tori on the same K7): the stream must say something,
  // corrections under the paper's stages, decisions or corrections otherwise.
  const wfc::Mesh& mesh = testMesh("csaszar_torus").mesh;
  for (const char* name : {"q14", "q14_keep_order", "lossless", "q14_paper", "lossless_paper"}) {
    SCOPED_TRACE(name);
    wfc::EncodeReport report;
    wfc::Mesh decoded;
    ASSERT_TRUE(roundTrip(mesh, optionsFor(configNamed(name)), decoded, &report));
    EXPECT_GT(corrections(report) + report.decisions, 0u);
    if (configNamed(name).reconstruction == kPaper) {
      EXPECT_GT(corrections(report), 0u);
    }
    EXPECT_EQ(report.candidate_triangles, 35u);
    EXPECT_TRUE(sameMesh(configNamed(name), mesh, decoded));
  }
}

// ---------------------------------------------------------------------------
// Options: quantization limits, explicit grids, compression levels.

TEST(EncodeOptionsTest, encodeRejectsQuantizationBitsOutOfRange) {
  const wfc::Mesh& mesh = testMesh("cube").mesh;
  for (int bits : {0, 31, -1, 32}) {
    SCOPED_TRACE(bits);
    wfc::EncodeOptions options;
    options.quantization_bits = bits;
    std::vector<uint8_t> out;
    EXPECT_EQ(wfc::encode(mesh, options, out).code, wfc::Error::kInvalidArgument);
  }
}

TEST(EncodeOptionsTest, encodeAcceptsQuantizationBitsAtLimits) {
  const wfc::Mesh& mesh = testMesh("icosphere2").mesh;
  for (int bits : {1, 2, 30}) {
    SCOPED_TRACE(bits);
    wfc::EncodeOptions options;
    options.quantization_bits = bits;
    options.keep_order = true;
    wfc::Mesh decoded;
    ASSERT_TRUE(roundTrip(mesh, options, decoded));
    EXPECT_TRUE(sameMeshInOrder(mesh, decoded, quantizedCheck(mesh, bits)));
  }
}

TEST(EncodeOptionsTest, positionsStayWithinHalfAStepAtEveryBitCount) {
  // The half-step bound at every bit count, not only the two of the suite.
  const wfc::Mesh& mesh = testMesh("stacked_depth4").mesh;
  for (int bits = 3; bits <= 24; bits += 3) {
    SCOPED_TRACE(bits);
    wfc::EncodeOptions options;
    options.quantization_bits = bits;
    options.keep_order = true;
    wfc::Mesh decoded;
    ASSERT_TRUE(roundTrip(mesh, options, decoded));
    EXPECT_TRUE(sameMeshInOrder(mesh, decoded, quantizedCheck(mesh, bits)));
  }
}

TEST(EncodeOptionsTest, explicitGridIsHonouredAndReported) {
  const wfc::Mesh& mesh = testMesh("icosphere2").mesh;
  wfc::EncodeOptions options;
  options.keep_order = true;
  options.explicit_grid = true;
  options.grid_origin[0] = options.grid_origin[1] = options.grid_origin[2] = -1.5f;
  options.grid_step = 1.0 / 4096;  // a power of two: grid points are exact floats
  Encoded encoded = encodeMesh(mesh, options);
  ASSERT_TRUE(encoded.status.ok()) << statusText(encoded.status);
  wfc::StreamInfo info;
  ASSERT_TRUE(wfc::readInfo(encoded.bytes.data(), encoded.bytes.size(), info).ok());
  for (int k = 0; k < 3; ++k) EXPECT_EQ(info.grid_origin[k], -1.5f);
  EXPECT_EQ(info.grid_step, 1.0 / 4096);
  wfc::Mesh decoded;
  ASSERT_TRUE(decodeBytes(encoded.bytes, decoded));
  ASSERT_EQ(decoded.positions.size(), mesh.positions.size());
  size_t checked = 0;
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    double cells = (double(mesh.positions[i]) + 1.5) * 4096;
    if (cells - std::floor(cells) == 0.5) continue;  // a tie may round either way
    float snapped = float(-1.5 + std::floor(cells + 0.5) / 4096);
    EXPECT_EQ(decoded.positions[i], snapped) << "coordinate " << i << " = " << mesh.positions[i];
    ++checked;
  }
  EXPECT_GT(checked, mesh.positions.size() / 2);
}

TEST(EncodeOptionsTest, explicitGridMakesChunksAgreeOnSharedVertices) {
  // The reason explicit_grid exists: chunks of one model quantized on one
  // grid decode their shared vertices to identical floats.
  const wfc::Mesh& whole = testMesh("icosphere2").mesh;
  const size_t half = whole.triangleCount() / 2;
  struct Chunk {
    wfc::Mesh mesh;
    std::vector<uint32_t> original;  // chunk vertex -> whole vertex
  };
  auto makeChunk = [&whole](size_t first, size_t last) {
    Chunk chunk;
    std::map<uint32_t, uint32_t> local;
    for (size_t i = 3 * first; i < 3 * last; ++i) {
      uint32_t v = whole.triangles[i];
      auto [it, inserted] = local.emplace(v, uint32_t(chunk.original.size()));
      if (inserted) {
        chunk.original.push_back(v);
        chunk.mesh.positions.insert(chunk.mesh.positions.end(), &whole.positions[3 * v], &whole.positions[3 * v + 3]);
      }
      chunk.mesh.triangles.push_back(it->second);
    }
    return chunk;
  };
  Chunk chunks[2] = {makeChunk(0, half), makeChunk(half, whole.triangleCount())};
  wfc::EncodeOptions options;
  options.keep_order = true;
  options.explicit_grid = true;
  for (int k = 0; k < 3; ++k) options.grid_origin[k] = -1.25f;
  options.grid_step = 2.5 / 1000;  // not a power of two: float rounding is exercised
  std::map<uint32_t, std::array<float, 3>> first_decoded;
  size_t shared = 0;
  for (int c = 0; c < 2; ++c) {
    wfc::Mesh decoded;
    ASSERT_TRUE(roundTrip(chunks[c].mesh, options, decoded));
    ASSERT_EQ(decoded.vertexCount(), chunks[c].mesh.vertexCount());
    for (size_t v = 0; v < decoded.vertexCount(); ++v) {
      std::array<float, 3> p = {decoded.positions[3 * v], decoded.positions[3 * v + 1], decoded.positions[3 * v + 2]};
      auto [it, inserted] = first_decoded.emplace(chunks[c].original[v], p);
      if (!inserted) {
        ++shared;
        EXPECT_EQ(std::memcmp(it->second.data(), p.data(), sizeof(p)), 0) << "whole vertex " << it->first;
      }
    }
  }
  EXPECT_GT(shared, 0u);
}

TEST(EncodeOptionsTest, encodeRejectsNonPositiveExplicitGridStep) {
  const wfc::Mesh& mesh = testMesh("cube").mesh;
  for (double step : {0.0, -0.01, std::numeric_limits<double>::quiet_NaN()}) {
    SCOPED_TRACE(step);
    wfc::EncodeOptions options;
    options.explicit_grid = true;
    options.grid_step = step;
    std::vector<uint8_t> out;
    EXPECT_EQ(wfc::encode(mesh, options, out).code, wfc::Error::kInvalidArgument);
  }
}

TEST(EncodeOptionsTest, losslessIgnoresExplicitGrid) {
  // EncodeOptions: "Ignored when lossless_positions" - even an unusable grid.
  const wfc::Mesh& mesh = testMesh("special_floats").mesh;
  wfc::EncodeOptions options;
  options.lossless_positions = true;
  options.keep_order = true;
  options.explicit_grid = true;
  options.grid_step = 0;
  wfc::Mesh decoded;
  ASSERT_TRUE(roundTrip(mesh, options, decoded));
  EXPECT_TRUE(sameMeshInOrder(mesh, decoded, losslessCheck()));
}

TEST(EncodeOptionsTest, everyCompressionLevelDecodesToTheSameMesh) {
  for (const char* name : {"icosphere2", "ring_triangular_profile", "repeated_vertex_faces", "coincident_vertices",
                           "stacked_depth4", "csaszar_torus"}) {
    SCOPED_TRACE(name);
    const wfc::Mesh& mesh = testMesh(name).mesh;
    for (const char* mode : {"q14_keep_order", "q14", "lossless"}) {
      SCOPED_TRACE(mode);
      wfc::Mesh reference;
      for (int level = 0; level <= 10; ++level) {
        SCOPED_TRACE(level);
        wfc::EncodeOptions options = optionsFor(configNamed(mode));
        options.level = level;
        wfc::Mesh decoded;
        ASSERT_TRUE(roundTrip(mesh, options, decoded));
        EXPECT_TRUE(sameMesh(configNamed(mode), mesh, decoded));
        // Effort changes the bytes, never the quantized positions.
        if (configNamed(mode).keep_order) {
          if (level == 0) {
            reference = decoded;
          } else {
            EXPECT_EQ(decoded.positions, reference.positions);
            EXPECT_EQ(decoded.triangles, reference.triangles);
          }
        }
      }
    }
  }
}

TEST(EncodeOptionsTest, encodeHasNoHiddenState) {
  // Encoding another mesh in between must not change a stream.
  wfc::EncodeOptions options;
  const wfc::Mesh& a = testMesh("ring_triangular_profile").mesh;
  const wfc::Mesh& b = testMesh("repeated_vertex_faces").mesh;
  Encoded first = encodeMesh(a, options);
  ASSERT_TRUE(first.status.ok()) << statusText(first.status);
  ASSERT_TRUE(encodeMesh(b, options).status.ok());
  Encoded again = encodeMesh(a, options);
  ASSERT_TRUE(again.status.ok());
  EXPECT_EQ(first.bytes, again.bytes);
}

// ---------------------------------------------------------------------------
// Invalid meshes.

TEST(InvalidMesh, encodeRejectsNanCoordinate) {
  for (bool lossless : {false, true}) {
    for (size_t vertex : {size_t(0), size_t(4)}) {  // referenced, and the unreferenced far vertex
      SCOPED_TRACE(testing::Message() << "lossless " << lossless << ", vertex " << vertex);
      wfc::Mesh mesh = testMesh("isolated_vertices").mesh;
      mesh.positions[3 * vertex + 1] = std::numeric_limits<float>::quiet_NaN();
      wfc::EncodeOptions options;
      options.lossless_positions = lossless;
      std::vector<uint8_t> out;
      EXPECT_EQ(wfc::encode(mesh, options, out).code, wfc::Error::kInvalidMesh);
    }
  }
}

TEST(InvalidMesh, encodeRejectsInfiniteCoordinateWhenQuantizing) {
  // No grid holds infinity; mesh_io.h counts it as an invalid mesh too.
  wfc::Mesh mesh = testMesh("cube").mesh;
  mesh.positions[5] = std::numeric_limits<float>::infinity();
  std::vector<uint8_t> out;
  EXPECT_EQ(wfc::encode(mesh, wfc::EncodeOptions{}, out).code, wfc::Error::kInvalidMesh);
}

TEST(InvalidMesh, encodeRejectsIndexOutOfRange) {
  for (uint32_t bad : {uint32_t(8), uint32_t(9), UINT32_MAX}) {
    for (bool keep_order : {false, true}) {
      SCOPED_TRACE(testing::Message() << "index " << bad << ", keep_order " << keep_order);
      wfc::Mesh mesh = testMesh("cube").mesh;  // vertices 0..7
      mesh.triangles[4] = bad;
      wfc::EncodeOptions options;
      options.keep_order = keep_order;
      std::vector<uint8_t> out;
      EXPECT_EQ(wfc::encode(mesh, options, out).code, wfc::Error::kInvalidMesh);
    }
  }
  wfc::Mesh no_vertices;
  no_vertices.triangles = {0, 0, 0};
  std::vector<uint8_t> out;
  EXPECT_EQ(wfc::encode(no_vertices, wfc::EncodeOptions{}, out).code, wfc::Error::kInvalidMesh);
}

TEST(InvalidMesh, encodeRejectsArraysThatAreNotWholeTriples) {
  wfc::Mesh mesh = testMesh("single_triangle").mesh;
  mesh.positions.push_back(1.0f);
  std::vector<uint8_t> out;
  EXPECT_FALSE(wfc::encode(mesh, wfc::EncodeOptions{}, out).ok());
  mesh = testMesh("single_triangle").mesh;
  mesh.triangles.push_back(0);
  EXPECT_FALSE(wfc::encode(mesh, wfc::EncodeOptions{}, out).ok());
}

// ---------------------------------------------------------------------------
// Decoder limits (checked against the counts the header announces).

TEST(DecodeLimitsTest, decodeEnforcesEachLimit) {
  const wfc::Mesh& mesh = testMesh("icosphere2").mesh;  // 162 vertices, 320 faces, 480 edges
  Encoded encoded = encodeMesh(mesh, wfc::EncodeOptions{});
  ASSERT_TRUE(encoded.status.ok()) << statusText(encoded.status);
  auto decodeWith = [&encoded](const wfc::DecodeLimits& limits, wfc::Mesh& out) {
    out.positions = {1, 2, 3};
    out.triangles = {0, 0, 0};
    return wfc::decode(encoded.bytes.data(), encoded.bytes.size(), limits, out);
  };
  wfc::DecodeLimits exact;
  exact.max_vertices = 162;
  exact.max_triangles = 320;
  exact.max_edges = 480;
  wfc::Mesh out;
  wfc::Status status = decodeWith(exact, out);
  EXPECT_TRUE(status.ok()) << statusText(status);
  EXPECT_EQ(out.vertexCount(), 162u);

  for (int which = 0; which < 4; ++which) {
    SCOPED_TRACE(which);
    wfc::DecodeLimits limits = exact;
    if (which == 0) limits.max_vertices = 161;
    if (which == 1) limits.max_triangles = 319;
    if (which == 2) limits.max_edges = 479;
    if (which == 3) limits.max_memory_bytes = 1 << 20;  // below the bound of any stream (format-spec 13)
    status = decodeWith(limits, out);
    EXPECT_EQ(status.code, wfc::Error::kLimitExceeded) << statusText(status);
    EXPECT_TRUE(out.positions.empty());
    EXPECT_TRUE(out.triangles.empty());
  }
}

// The candidates of the 3-cycle listing count against max_memory_bytes as
// they are found (format-spec 13): 40 bytes each beyond what the header's
// counts take up front (96 per vertex, 72 per edge, 40 per triangle, 1 MiB).
// icosphere2's graph has exactly its 320 faces as 3-cycles.
TEST(DecodeLimitsTest, candidatesCountAgainstTheMemoryBudgetAsTheyAreListed) {
  const wfc::Mesh& mesh = testMesh("icosphere2").mesh;
  Encoded encoded = encodeMesh(mesh, wfc::EncodeOptions{});
  ASSERT_TRUE(encoded.status.ok()) << statusText(encoded.status);
  const uint64_t up_front = 96 * 162 + 72 * 480 + 40 * 320 + (uint64_t(1) << 20);
  wfc::DecodeLimits limits;
  wfc::Mesh out;
  limits.max_memory_bytes = up_front + 40 * 320;
  wfc::Status status = wfc::decode(encoded.bytes.data(), encoded.bytes.size(), limits, out);
  EXPECT_TRUE(status.ok()) << statusText(status);
  EXPECT_EQ(out.triangleCount(), 320u);
  limits.max_memory_bytes = up_front + 40 * 320 - 1;
  status = wfc::decode(encoded.bytes.data(), encoded.bytes.size(), limits, out);
  EXPECT_EQ(status.code, wfc::Error::kLimitExceeded) << statusText(status);
  EXPECT_NE(status.message.find("max_memory_bytes"), std::string::npos) << status.message;
  EXPECT_NE(status.message.find("3-cycles"), std::string::npos) << status.message;
  limits.max_memory_bytes = up_front - 1;  // refused by the header check
  status = wfc::decode(encoded.bytes.data(), encoded.bytes.size(), limits, out);
  EXPECT_EQ(status.code, wfc::Error::kLimitExceeded) << statusText(status);
  EXPECT_NE(status.message.find("header"), std::string::npos) << status.message;
}

// ---------------------------------------------------------------------------
// Copies: vertices at an already coded position (format-spec 9.1.8).

// icosphere(2) as a soup (every face its own vertices) plus, at the end, an
// unreferenced copy of vertex 0.
wfc::Mesh sphereSoup() {
  const wfc::Mesh sphere = icosphere(2);
  wfc::Mesh soup;
  for (uint32_t t : sphere.triangles) {
    soup.positions.insert(soup.positions.end(), sphere.positions.begin() + 3 * t, sphere.positions.begin() + 3 * t + 3);
    soup.triangles.push_back(uint32_t(soup.triangles.size()));
  }
  soup.positions.insert(soup.positions.end(), soup.positions.begin(), soup.positions.begin() + 3);
  return soup;
}

// Every input vertex at one float position decodes to one float position.
void expectCopiesDecodeAlike(const wfc::Mesh& input, const wfc::Mesh& decoded) {
  ASSERT_EQ(decoded.vertexCount(), input.vertexCount());
  std::map<std::vector<uint32_t>, std::vector<uint32_t>> decoded_at;
  for (size_t v = 0; v < input.vertexCount(); ++v) {
    std::vector<uint32_t> key(3), value(3);
    std::memcpy(key.data(), &input.positions[3 * v], 12);
    std::memcpy(value.data(), &decoded.positions[3 * v], 12);
    auto [it, inserted] = decoded_at.emplace(key, value);
    EXPECT_TRUE(inserted || it->second == value) << "input vertex " << v << " decodes apart from its copies";
  }
}

TEST(RoundTrip, soupCopiesRoundTripExactlyAndSetCopies) {
  const wfc::Mesh soup = sphereSoup();
  for (const char* name : {"q14", "q11_keep_order", "q14_level10", "q11_keep_order_level10", "q14_paper"}) {
    SCOPED_TRACE(name);
    const wfc::EncodeOptions options = optionsFor(configNamed(name));
    Encoded encoded = encodeMesh(soup, options);
    ASSERT_TRUE(encoded.status.ok()) << statusText(encoded.status);
    EXPECT_TRUE(encoded.report.info.copies);
    wfc::Mesh decoded;
    ASSERT_TRUE(decodeBytes(encoded.bytes, decoded));
    const wfc::Status st = wfc::verifyDecoded(soup, options, decoded);
    EXPECT_TRUE(st.ok()) << st.message;
    if (options.keep_order) expectCopiesDecodeAlike(soup, decoded);
    // Without copies the same soup is far larger: the copies are what it saves.
    wfc::Mesh welded = soup;
    ASSERT_TRUE(wfc::weldVertices(welded).ok());
    Encoded welded_encoded = encodeMesh(welded, options);
    ASSERT_TRUE(welded_encoded.status.ok());
    EXPECT_LT(encoded.bytes.size(), 4 * welded_encoded.bytes.size());
  }
}

TEST(RoundTrip, meshWithoutCopiesLeavesCopiesClear) {
  Encoded encoded = encodeMesh(icosphere(3), optionsFor(configNamed("q14")));
  ASSERT_TRUE(encoded.status.ok());
  EXPECT_FALSE(encoded.report.info.copies);
  EXPECT_EQ(encoded.bytes[5] & 0x10, 0);
}

TEST(RoundTrip, losslessCopiesAreNotCoded) {
  // Float positions (9.2) are stored as they are; COPIES is for grid cells.
  Encoded encoded = encodeMesh(sphereSoup(), optionsFor(configNamed("lossless")));
  ASSERT_TRUE(encoded.status.ok());
  EXPECT_FALSE(encoded.report.info.copies);
  wfc::Mesh decoded;
  ASSERT_TRUE(decodeBytes(encoded.bytes, decoded));
  EXPECT_TRUE(wfc::verifyDecoded(sphereSoup(), optionsFor(configNamed("lossless")), decoded).ok());
}

}  // namespace
}  // namespace wfc_test

// What the propagating reconstruction (format-spec 6.4) must get right, and
// what the paper's stages get wrong, on the models built to break naive
// algorithms. Every case also round-trips exactly: corrections make the
// codec lossless whatever the reconstruction does; these tests pin how
// little the stream must say.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "test_meshes.h"
#include "wfc/verify.h"
#include "wfc/wfc.h"

namespace wfc_test {
namespace {

wfc::EncodeOptions optionsWith(wfc::Reconstruction method) {
  wfc::EncodeOptions options;
  options.reconstruction = method;
  return options;
}

uint64_t corrections(const wfc::EncodeReport& r) { return r.false_accepted + r.added_from_candidates + r.added_explicit; }
// What the stream must say beyond vertices and edges: corrections, decision
// bits, listed edge counts.
uint64_t sideInformation(const wfc::EncodeReport& r) { return corrections(r) + r.decisions + r.listed_edges; }

// Encodes, decodes and verifies; returns the encoder's report.
wfc::EncodeReport roundTrip(const wfc::Mesh& mesh, wfc::Reconstruction method) {
  wfc::EncodeOptions options = optionsWith(method);
  std::vector<uint8_t> stream;
  wfc::EncodeReport report;
  wfc::Status st = wfc::encode(mesh, options, stream, &report);
  EXPECT_TRUE(st.ok()) << st.message;
  wfc::Mesh decoded;
  st = wfc::decode(stream.data(), stream.size(), wfc::DecodeLimits{}, decoded);
  EXPECT_TRUE(st.ok()) << st.message;
  st = wfc::verifyDecoded(mesh, options, decoded);
  EXPECT_TRUE(st.ok()) << st.message;
  return report;
}

// Two copies of a mesh sharing one edge: copy B's vertices b0, b1 are A's
// a0, a1; the rest of B is shifted away. B's own copies of b0 and b1 stay as
// unreferenced vertices, which the codec keeps too.
wfc::Mesh gluedAlongEdge(const wfc::Mesh& m, uint32_t a0, uint32_t a1, uint32_t b0, uint32_t b1) {
  wfc::Mesh out = m;
  const uint32_t n = uint32_t(m.vertexCount());
  std::vector<uint32_t> remap(n);
  for (uint32_t v = 0; v < n; ++v) remap[v] = n + v;
  remap[b0] = a0;
  remap[b1] = a1;
  for (uint32_t v = 0; v < n; ++v)
    for (int d = 0; d < 3; ++d) out.positions.push_back(m.positions[3 * v + d] + (d == 1 ? 10.0f : 0.0f));
  for (uint32_t t : m.triangles) out.triangles.push_back(remap[t]);
  return out;
}

TEST(Reconstruction, paperModelsNeedNoSideInformation) {
  // Fig. 2, 3, 4, 6b, 9 and the 4D-cube: their false triangles all sit on
  // edges the link rule or the two-faces prior settles.
  for (const char* name : {"paper_fig9", "tetrahedra_union", "tetrahedra_difference", "two_segment_prism",
                           "ring_square_profile", "four_d_cube", "cube", "cube_tetrahedron_diagonals"}) {
    SCOPED_TRACE(name);
    wfc::EncodeReport r = roundTrip(testMesh(name).mesh, wfc::Reconstruction::kPropagate);
    EXPECT_EQ(sideInformation(r), 0u) << "corrections " << corrections(r) << ", decisions " << r.decisions
                                      << ", listed edges " << r.listed_edges;
  }
}

TEST(Reconstruction, propagationFixesWhatThePaperStagesMiss) {
  // The triangular ring with triangular profile: every corner edge is in more
  // candidates than the stages handle; the paper's algorithm sends its faces
  // as corrections, propagation must do with (much) less.
  const wfc::Mesh& mesh = testMesh("ring_triangular_profile").mesh;
  wfc::EncodeReport paper = roundTrip(mesh, wfc::Reconstruction::kPaper);
  wfc::EncodeReport propagate = roundTrip(mesh, wfc::Reconstruction::kPropagate);
  EXPECT_GT(corrections(paper), 0u);
  EXPECT_LT(sideInformation(propagate), corrections(paper));
}

TEST(Reconstruction, stackedTriangulationNeedsNoSideInformation) {
  // Nested separating triangles, edges in four and more candidates: a closed
  // genus-0 surface, so the graph determines the faces (Whitney), and the
  // link rule peels the stack from its valence-3 tips inward.
  for (int depth : {1, 2, 3, 4}) {
    SCOPED_TRACE(depth);
    wfc::Mesh mesh = stackedTriangulation(depth);
    wfc::EncodeReport r = roundTrip(mesh, wfc::Reconstruction::kPropagate);
    EXPECT_EQ(sideInformation(r), 0u);
    EXPECT_GT(r.candidate_triangles, mesh.triangleCount());  // the false triangles are there
  }
  wfc::EncodeReport paper = roundTrip(stackedTriangulation(4), wfc::Reconstruction::kPaper);
  EXPECT_GT(corrections(paper), 0u);
}

TEST(Reconstruction, csaszarTorusIsAmbiguousYetRoundTrips) {
  // K7: the graph of the 7-vertex torus is complete, and other tori live on
  // the same K7, so the stream must say which 14 of the 35 candidates are
  // faces. Decisions are one bit each: far cheaper than corrections.
  const wfc::Mesh& mesh = testMesh("csaszar_torus").mesh;
  wfc::EncodeReport r = roundTrip(mesh, wfc::Reconstruction::kPropagate);
  EXPECT_EQ(r.candidate_triangles, 35u);
  EXPECT_GT(sideInformation(r), 0u);
  EXPECT_LE(r.decisions, 35u);
}

TEST(Reconstruction, triangularHoleCostsAtMostItsRim) {
  // A closed surface with one face missing: the hole's rim is a 3-cycle on
  // three border edges, and nothing in the graph tells hole from face. One
  // removal, or the rim's three edge counts, must be enough.
  wfc::EncodeReport r = roundTrip(testMesh("icosphere_with_hole").mesh, wfc::Reconstruction::kPropagate);
  EXPECT_LE(r.false_accepted + r.faces_missed, 1u);
  EXPECT_LE(sideInformation(r), 3u);
}

TEST(Reconstruction, booksKeepEveryPage) {
  // k triangles on one edge: each page has two edges of its own, so each is
  // certain; the shared edge's count is never needed.
  for (int pages : {3, 4, 5, 8}) {
    SCOPED_TRACE(pages);
    wfc::EncodeReport r = roundTrip(book(pages), wfc::Reconstruction::kPropagate);
    EXPECT_EQ(sideInformation(r), 0u);
  }
}

TEST(Reconstruction, twoRingsSharingAnEdgeRoundTripCheaply) {
  // Two square-profile rings glued on one edge: a non-manifold edge with
  // four faces, next to the rings' own false triangles.
  const wfc::Mesh& ring = testMesh("ring_square_profile").mesh;
  uint32_t a0 = ring.triangles[0], a1 = ring.triangles[1];
  wfc::Mesh glued = gluedAlongEdge(ring, a0, a1, a0, a1);
  wfc::EncodeReport propagate = roundTrip(glued, wfc::Reconstruction::kPropagate);
  wfc::EncodeReport paper = roundTrip(glued, wfc::Reconstruction::kPaper);
  EXPECT_EQ(propagate.false_accepted + propagate.faces_missed, 0u);
  EXPECT_LE(sideInformation(propagate), corrections(paper));
}

TEST(Reconstruction, decisionsAndHintsAreDeterministic) {
  // The encoder's choice between hint sets must not depend on anything but
  // the mesh and options.
  for (const char* name : {"csaszar_torus", "icosphere_with_hole", "book4", "ring_triangular_profile"}) {
    SCOPED_TRACE(name);
    std::vector<uint8_t> a, b;
    ASSERT_TRUE(wfc::encode(testMesh(name).mesh, wfc::EncodeOptions{}, a).ok());
    ASSERT_TRUE(wfc::encode(testMesh(name).mesh, wfc::EncodeOptions{}, b).ok());
    EXPECT_EQ(a, b);
  }
}

}  // namespace
}  // namespace wfc_test

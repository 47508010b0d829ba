// The edge stream (format-spec 10):
// round trips over graphs that stress the traversal (stars, cliques,
// components, isolated vertices, non-manifold books), and the strictness
// of the decoder on damaged bytes.
#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "common/rans_coder.h"
#include "prepare/traversal_order.h"
#include "streams/edge_stream.h"
#include "test_meshes.h"

namespace {

using EdgeList = std::vector<std::pair<uint32_t, uint32_t>>;

// The edges renumbered into the traversal order, as the encoder hands them over.
EdgeList inTraversalOrder(uint32_t n, EdgeList edges) {
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<uint32_t> order = wfc::traversalOrder(n, edges);
  std::vector<uint32_t> position(n);
  for (uint32_t t = 0; t < n; ++t) position[order[t]] = t;
  for (auto& e : edges) e = {std::min(position[e.first], position[e.second]), std::max(position[e.first], position[e.second])};
  std::sort(edges.begin(), edges.end(), wfc::edgeOrderLess);  // the edge list's order (format-spec 6.1)
  return edges;
}

EdgeList meshEdges(const wfc::Mesh& mesh) {
  EdgeList edges;
  for (size_t f = 0; f < mesh.triangleCount(); ++f)
    for (int j = 0; j < 3; ++j) {
      uint32_t a = mesh.triangles[3 * f + j], b = mesh.triangles[3 * f + (j + 1) % 3];
      if (a != b) edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  return edges;
}

void expectRoundTrip(uint32_t n, const EdgeList& raw_edges, std::vector<uint8_t>* bytes_out = nullptr) {
  const EdgeList edges = inTraversalOrder(n, raw_edges);
  std::vector<uint8_t> bytes;
  wfc::Status st = wfc::writeFrontEdges(n, edges, bytes);
  ASSERT_TRUE(st.ok()) << st.message;
  EdgeList back;
  st = wfc::readFrontEdges(bytes.data(), bytes.size(), n, uint32_t(edges.size()), back);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_EQ(back, edges);
  if (bytes_out) *bytes_out = bytes;
}

TEST(EdgeStream, roundTripsTheTestMeshes) {
  for (const auto& named : wfc_test::allTestMeshes()) {
    SCOPED_TRACE(named.name);
    expectRoundTrip(uint32_t(named.mesh.vertexCount()), meshEdges(named.mesh));
  }
}

TEST(EdgeStream, roundTripsGraphsThatAreNoSurface) {
  // A star: one focus with every other vertex as child.
  EdgeList star;
  for (uint32_t v = 1; v < 2000; ++v) star.emplace_back(0, v);
  expectRoundTrip(2000, star);
  // K12: chains meet candidates everywhere.
  EdgeList clique;
  for (uint32_t a = 0; a < 12; ++a)
    for (uint32_t b = a + 1; b < 12; ++b) clique.emplace_back(a, b);
  expectRoundTrip(12, clique);
  // A path, isolated vertices, several components, random sparse and dense graphs.
  EdgeList path;
  for (uint32_t v = 0; v + 1 < 500; ++v) path.emplace_back(v, v + 1);
  expectRoundTrip(700, path);
  expectRoundTrip(1, {});
  expectRoundTrip(5, {});
  std::mt19937 rng(11);
  for (int run = 0; run < 40; ++run) {
    const uint32_t n = 2 + rng() % 300;
    const uint32_t m = rng() % (run % 2 ? 4 * n : n * (n - 1) / 4 + 1);
    EdgeList edges;
    for (uint32_t k = 0; k < m; ++k) {
      uint32_t a = rng() % n, b = rng() % n;
      if (a != b) edges.emplace_back(std::min(a, b), std::max(a, b));
    }
    SCOPED_TRACE(run);
    expectRoundTrip(n, edges);
  }
}

TEST(EdgeStream, regularSurfaceCostsUnderOneBitPerVertex) {
  // A closed 64 x 64 torus grid, every vertex of valence 6: the chains and
  // the later counts are all predictable, so the stream is nearly empty.
  const uint32_t k = 64;
  EdgeList edges;
  auto id = [&](uint32_t i, uint32_t j) { return (i % k) * k + (j % k); };
  for (uint32_t i = 0; i < k; ++i)
    for (uint32_t j = 0; j < k; ++j)
      for (uint32_t other : {id(i + 1, j), id(i, j + 1), id(i + 1, j + 1)})
        edges.emplace_back(std::min(id(i, j), other), std::max(id(i, j), other));
  std::vector<uint8_t> bytes;
  expectRoundTrip(k * k, edges, &bytes);
  EXPECT_LT(8.0 * bytes.size() / (k * k), 1.0) << bytes.size() << " bytes";
}

TEST(EdgeStream, writerRefusesAnOrderThatIsNotItsTraversal) {
  // 0-2, 1-2: vertex 1 has no earlier neighbour but comes before the focus
  // reaches it (0's children are {2}, so 1 is not where a root may start).
  EdgeList edges = {{0, 2}, {1, 2}};
  std::vector<uint8_t> bytes;
  EXPECT_EQ(wfc::writeFrontEdges(3, edges, bytes).code, wfc::Error::kInvalidArgument);
}

class DamagedEdgeStream : public ::testing::Test {
 protected:
  void SetUp() override {
    const wfc::Mesh mesh = wfc_test::icosphere(2);
    n = uint32_t(mesh.vertexCount());
    edges = inTraversalOrder(n, meshEdges(mesh));
    ASSERT_TRUE(wfc::writeFrontEdges(n, edges, bytes).ok());
  }
  wfc::Error decodeError(const std::vector<uint8_t>& b, uint32_t edge_count) {
    EdgeList out;
    wfc::Status st = wfc::readFrontEdges(b.data(), b.size(), n, edge_count, out);
    if (!st.ok()) {
      EXPECT_TRUE(out.empty());
    }
    return st.code;
  }
  uint32_t n = 0;
  EdgeList edges;
  std::vector<uint8_t> bytes;
};

TEST_F(DamagedEdgeStream, everyPrefixIsRejected) {
  for (size_t k = 0; k < bytes.size(); ++k) {
    std::vector<uint8_t> prefix(bytes.begin(), bytes.begin() + k);
    EXPECT_EQ(decodeError(prefix, uint32_t(edges.size())), wfc::Error::kCorruptStream) << k;
  }
}

TEST_F(DamagedEdgeStream, trailingByteAndNonZeroFirstByteAreRejected) {
  std::vector<uint8_t> padded = bytes;
  padded.push_back(0);
  EXPECT_EQ(decodeError(padded, uint32_t(edges.size())), wfc::Error::kCorruptStream);
  std::vector<uint8_t> first = bytes;
  first[0] = 1;
  EXPECT_EQ(decodeError(first, uint32_t(edges.size())), wfc::Error::kCorruptStream);
}

TEST_F(DamagedEdgeStream, anEdgeCountOtherThanTheStreamsIsRejected) {
  EXPECT_EQ(decodeError(bytes, uint32_t(edges.size()) - 1), wfc::Error::kCorruptStream);
  EXPECT_EQ(decodeError(bytes, uint32_t(edges.size()) + 1), wfc::Error::kCorruptStream);
  EXPECT_EQ(decodeError(bytes, uint32_t(edges.size())), wfc::Error::kOk);
}

TEST_F(DamagedEdgeStream, flippedBitsGiveAnErrorOrAValidGraph) {
  for (size_t k = 0; k < 8 * bytes.size(); ++k) {
    std::vector<uint8_t> b = bytes;
    b[k / 8] ^= uint8_t(1u << (k % 8));
    EdgeList out;
    wfc::Status st = wfc::readFrontEdges(b.data(), b.size(), n, uint32_t(edges.size()), out);
    if (!st.ok()) continue;
    ASSERT_EQ(out.size(), edges.size());
    for (size_t e = 0; e < out.size(); ++e) {
      ASSERT_LT(out[e].first, out[e].second);
      ASSERT_LT(out[e].second, n);
      if (e > 0) {
        ASSERT_LT(out[e - 1], out[e]);
      }
    }
  }
}

TEST(EdgeStream, noVerticesMeansNoBytes) {
  std::vector<uint8_t> bytes = {1};
  ASSERT_TRUE(wfc::writeFrontEdges(0, {}, bytes).ok());
  EXPECT_TRUE(bytes.empty());
  EdgeList out;
  EXPECT_TRUE(wfc::readFrontEdges(nullptr, 0, 0, 0, out).ok());
  const uint8_t one = 0;
  EXPECT_EQ(wfc::readFrontEdges(&one, 1, 0, 0, out).code, wfc::Error::kCorruptStream);
}

}  // namespace

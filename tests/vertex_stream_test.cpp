// The quantized vertex stream (streams/vertex_stream.h, format-spec 9.1 and
// 9.1.2, and streams/vertex_prediction_order.h): round trips in both
// prediction orders that must restore the exact cells on every mesh shape
// the predictor has a rule for, and the strict decoder's rejections.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "common/rans_coder.h"
#include "common/raw_bits.h"
#include "prepare/quantization.h"
#include "reconstruction/face_model.h"
#include "streams/residual_model.h"
#include "streams/vertex_prediction_order.h"
#include "streams/vertex_stream.h"
#include "support/reference_faces.h"
#include "test_meshes.h"
#include "wfc/wfc.h"

namespace {

using wfc::Error;
using wfc::VertexStreamOptions;

// The two orders a stream may predict in (spec 9.1.2).
enum class Stream { kIdOrder, kPredictionOrder };
constexpr Stream kAllStreams[] = {Stream::kIdOrder, Stream::kPredictionOrder};
const char* nameOf(Stream s) { return s == Stream::kIdOrder ? "id order" : "prediction order"; }
VertexStreamOptions optionsOf(Stream s) {
  VertexStreamOptions o;
  o.id_order = s == Stream::kIdOrder;
  o.prediction_order = s == Stream::kPredictionOrder;
  o.try_copies = false;  // the copies tests (9.1.8) ask for them
  return o;
}
using Edges = wfc::EdgeList;
constexpr int64_t kInt32Min = std::numeric_limits<int32_t>::min();
constexpr int64_t kInt32Max = std::numeric_limits<int32_t>::max();

struct CellMesh {
  std::vector<int32_t> cells;
  std::vector<uint32_t> triangles;
  Edges edges;
  uint32_t vertexCount() const { return uint32_t(cells.size() / 3); }
};

// The edge graph of the faces (faces with a repeated vertex add their one
// real edge) plus extra wire edges: unique, a < b, in the edge list's order
// (by b, then a: format-spec 6.1).
Edges edgeGraph(const std::vector<uint32_t>& triangles, const Edges& wires = {}) {
  Edges edges = wires;
  for (size_t f = 0; f < triangles.size(); f += 3)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = triangles[f + k], b = triangles[f + (k + 1) % 3];
      if (a != b) edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  for (auto& e : edges)
    if (e.first > e.second) std::swap(e.first, e.second);
  std::sort(edges.begin(), edges.end(), wfc::edgeOrderLess);
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

// Renumbers the vertices breadth-first over the edge graph (like the stream's
// traversal order), so that most vertices are predicted by parallelograms.
CellMesh breadthFirst(const CellMesh& in) {
  const uint32_t n = in.vertexCount();
  std::vector<std::vector<uint32_t>> adjacency(n);
  for (const auto& e : in.edges) {
    adjacency[e.first].push_back(e.second);
    adjacency[e.second].push_back(e.first);
  }
  std::vector<uint32_t> order, new_id(n, UINT32_MAX);
  for (uint32_t seed = 0; seed < n; ++seed) {
    if (new_id[seed] != UINT32_MAX) continue;
    new_id[seed] = uint32_t(order.size());
    order.push_back(seed);
    for (size_t head = order.size() - 1; head < order.size(); ++head) {
      std::vector<uint32_t> next = adjacency[order[head]];
      std::sort(next.begin(), next.end());
      for (uint32_t w : next)
        if (new_id[w] == UINT32_MAX) {
          new_id[w] = uint32_t(order.size());
          order.push_back(w);
        }
    }
  }
  CellMesh out;
  out.cells.resize(in.cells.size());
  for (uint32_t v = 0; v < n; ++v)
    for (int d = 0; d < 3; ++d) out.cells[3 * size_t(new_id[v]) + d] = in.cells[3 * size_t(v) + d];
  for (uint32_t id : in.triangles) out.triangles.push_back(new_id[id]);
  for (const auto& e : in.edges) out.edges.emplace_back(new_id[e.first], new_id[e.second]);
  for (auto& e : out.edges)
    if (e.first > e.second) std::swap(e.first, e.second);
  std::sort(out.edges.begin(), out.edges.end(), wfc::edgeOrderLess);
  return out;
}

CellMesh quantized(const wfc::Mesh& mesh, int bits = 14) {
  wfc::EncodeOptions options;
  options.quantization_bits = bits;
  wfc::Grid grid;
  EXPECT_TRUE(wfc::chooseGrid(mesh, options, grid).ok());
  CellMesh out;
  EXPECT_TRUE(wfc::quantizePositions(mesh.positions, grid, out.cells).ok());
  out.triangles = mesh.triangles;
  out.edges = edgeGraph(mesh.triangles);
  return out;
}

// A bumpy height field over an n x n grid, cells offset by `origin`.
CellMesh heightField(uint32_t n, int32_t origin, int32_t step) {
  CellMesh out;
  std::mt19937 rng(7);
  for (uint32_t y = 0; y < n; ++y)
    for (uint32_t x = 0; x < n; ++x) {
      out.cells.push_back(origin + int32_t(x) * step);
      out.cells.push_back(origin + int32_t(y) * step);
      out.cells.push_back(origin + int32_t(rng() % 64) + int32_t(x * y % 17));
    }
  for (uint32_t y = 0; y + 1 < n; ++y)
    for (uint32_t x = 0; x + 1 < n; ++x) {
      const uint32_t a = y * n + x, b = a + 1, c = a + n, d = c + 1;
      out.triangles.insert(out.triangles.end(), {a, b, d, a, d, c});
    }
  out.edges = edgeGraph(out.triangles);
  return out;
}

std::vector<uint8_t> write(const CellMesh& m, const VertexStreamOptions& options) {
  const wfc_test::ReferenceFaces faces = wfc_test::referenceFaces(m.triangles, m.edges);
  std::vector<uint8_t> bytes;
  wfc::writePredictedCells(m.cells, wfc::PredictorFaces::ofCandidates(faces.candidates, faces.instances), m.edges, options, bytes);
  return bytes;
}

// The prediction order by default: what the smallest levels write. The
// cell range must be the decoder's: it sizes the residuals' classes.
std::vector<uint8_t> encode(const CellMesh& m, Stream stream = Stream::kPredictionOrder, int64_t min_cell = kInt32Min,
                            int64_t max_cell = kInt32Max) {
  VertexStreamOptions options = optionsOf(stream);
  options.min_cell = min_cell, options.max_cell = max_cell;
  return write(m, options);
}

// Decodes from an exact-size heap copy, so that ASan sees any overread.
wfc::Status decode(const std::vector<uint8_t>& bytes, size_t size, const CellMesh& m, int64_t min_cell,
                   int64_t max_cell, std::vector<int32_t>& cells) {
  std::unique_ptr<uint8_t[]> copy(new uint8_t[std::max<size_t>(size, 1)]);
  std::copy(bytes.begin(), bytes.begin() + size, copy.get());
  const wfc_test::ReferenceFaces faces = wfc_test::referenceFaces(m.triangles, m.edges);
  return wfc::readPredictedCells(copy.get(), size, m.vertexCount(), wfc::PredictorFaces::ofCandidates(faces.candidates, faces.instances), m.edges, min_cell,
                                 max_cell, false, cells);
}

// In both orders.
void expectRoundTrip(const CellMesh& m, int64_t min_cell = kInt32Min, int64_t max_cell = kInt32Max) {
  for (Stream stream : kAllStreams) {
    const std::vector<uint8_t> bytes = encode(m, stream, min_cell, max_cell);
    std::vector<int32_t> cells;
    const wfc::Status status = decode(bytes, bytes.size(), m, min_cell, max_cell, cells);
    ASSERT_TRUE(status.ok()) << nameOf(stream) << ": " << status.message;
    EXPECT_EQ(cells, m.cells) << nameOf(stream);
  }
}

TEST(VertexStream, roundtripRestoresGridCells) {
  expectRoundTrip(breadthFirst(heightField(40, 0, 100)), 0, 1 << 14);
}

TEST(VertexStream, roundtripRestoresSphereCellsInBreadthFirstOrder) {
  expectRoundTrip(breadthFirst(quantized(wfc_test::icosphere(3))), 0, (1 << 14) - 1);
}

TEST(VertexStream, roundtripRestoresSphereCellsInInputOrder) {
  expectRoundTrip(quantized(wfc_test::icosphere(3)), 0, (1 << 14) - 1);
}

TEST(VertexStream, predictionMakesSmoothMeshesSmallerThanDeltas) {
  // A plane grid is made of exact parallelograms: almost every residual is 0.
  CellMesh flat = breadthFirst(heightField(64, 0, 50));
  for (size_t i = 2; i < flat.cells.size(); i += 3) flat.cells[i] = 1000;
  const size_t bytes = encode(flat).size();
  EXPECT_LT(bytes * 8, flat.vertexCount()) << "expected < 1 bit per vertex, got " << bytes << " bytes";
  // A sphere: well under zigzag-varint deltas of the cells (in vertex
  // order, x y z interleaved: about 2 bytes per coordinate at 14 bits).
  const CellMesh sphere = breadthFirst(quantized(wfc_test::icosphere(4)));
  size_t delta_bytes = 0;
  for (size_t i = 0; i < sphere.cells.size(); ++i) {
    const int64_t d = int64_t(sphere.cells[i]) - (i >= 3 ? sphere.cells[i - 3] : 0);
    for (uint64_t z = uint64_t(d < 0 ? -2 * d - 1 : 2 * d); ; z >>= 7) {
      ++delta_bytes;
      if (z < 128) break;
    }
  }
  EXPECT_LT(encode(sphere).size() * 2, delta_bytes);
}

TEST(VertexStream, roundtripKeepsWireEdgesAndIsolatedVertices) {
  CellMesh m = breadthFirst(heightField(8, 0, 100));
  const uint32_t n = m.vertexCount();
  // Wire vertices hanging off the grid, a wire path of its own, and
  // isolated vertices (no edge at all).
  for (int i = 0; i < 6; ++i) {
    m.cells.insert(m.cells.end(), {900 + 13 * i, 5 * i, 70 - i});
  }
  m.edges = edgeGraph(m.triangles, {{0, n}, {n, n + 1}, {n + 2, n + 3}, {5, n + 3}});
  expectRoundTrip(m, 0, 1 << 14);
}

TEST(VertexStream, roundtripWithDuplicateFacesAndRepeatedVertices) {
  CellMesh m = breadthFirst(heightField(10, 0, 100));
  const std::vector<uint32_t> extra = {m.triangles[0], m.triangles[1], m.triangles[2],   // duplicate
                                       m.triangles[5], m.triangles[4], m.triangles[3],   // opposite winding
                                       m.triangles[6], m.triangles[6], m.triangles[7],   // repeated vertex
                                       9, 9, 9};
  m.triangles.insert(m.triangles.end(), extra.begin(), extra.end());
  m.edges = edgeGraph(m.triangles);
  expectRoundTrip(m, 0, 1 << 14);
}

TEST(VertexStream, roundtripOfNonManifoldFanStaysLinear) {
  // 5000 faces on one edge: every apex sees the whole fan; the scan cap keeps
  // this linear (quadratic would be 2.5e7 steps per coordinate, still quick,
  // so this pins the round trip through the capped scan, not the time).
  CellMesh m;
  m.cells = {0, 0, 0, 1000, 0, 0};
  for (uint32_t i = 0; i < 5000; ++i) {
    m.cells.insert(m.cells.end(), {int32_t(i % 1000), int32_t(100 + i % 7), int32_t(i)});
    m.triangles.insert(m.triangles.end(), {0, 1, i + 2});
  }
  m.edges = edgeGraph(m.triangles);
  expectRoundTrip(m, 0, 1 << 14);
}

TEST(VertexStream, roundtripNegativeCellsOfAnExplicitGrid) {
  expectRoundTrip(breadthFirst(heightField(20, -5000, 37)), -6000, 6000);
}

TEST(VertexStream, roundtripExtremeCellsAtInt32Limits) {
  // Parallelograms a + b - c reach 3 x 2^31 here; residuals reach 2^32 - 1.
  CellMesh m = breadthFirst(heightField(12, 0, 1));
  std::mt19937 rng(3);
  for (auto& c : m.cells) {
    const uint32_t pick = rng() % 4;
    c = pick == 0 ? int32_t(kInt32Min) : pick == 1 ? int32_t(kInt32Max) : pick == 2 ? int32_t(kInt32Min + 1) : int32_t(rng());
  }
  expectRoundTrip(m, kInt32Min, kInt32Max);
}

TEST(VertexStream, roundtripSingleVertex) {
  CellMesh m;
  m.cells = {-7, 123456, kInt32Max};
  expectRoundTrip(m);
}

TEST(VertexStream, roundtripZeroVertices) {
  const CellMesh m;
  const std::vector<uint8_t> bytes = encode(m, Stream::kPredictionOrder, 0, 0);
  std::vector<int32_t> cells = {1, 2, 3};
  ASSERT_TRUE(decode(bytes, bytes.size(), m, 0, 0, cells).ok());
  EXPECT_TRUE(cells.empty());
}

TEST(VertexStream, encodeIsDeterministic) {
  const CellMesh m = breadthFirst(quantized(wfc_test::icosphere(3)));
  EXPECT_EQ(encode(m), encode(m));
}

// A wheel: hub 0 and a rim of `spokes` vertices (integer positions, no libm
// in a golden). The hub has more edges than the edge lookup scans linearly.
CellMesh wheel(uint32_t spokes) {
  CellMesh out;
  out.cells = {500, 500, 40};
  for (uint32_t i = 0; i < spokes; ++i) {
    out.cells.insert(out.cells.end(), {int32_t(100 + i * 37 % 800), int32_t(100 + i * 53 % 800), int32_t(i % 3 * 11)});
    out.triangles.insert(out.triangles.end(), {0, 1 + i, 1 + (i + 1) % spokes});
  }
  out.edges = edgeGraph(out.triangles);
  return out;
}

// A height field, an isolated vertex and a wheel: every prediction rule.
CellMesh goldenMesh() {
  CellMesh m = breadthFirst(heightField(4, 10, 100));
  m.cells.insert(m.cells.end(), {1, 2, 3});  // an isolated vertex
  const CellMesh hub = wheel(20);
  const uint32_t offset = m.vertexCount();
  m.cells.insert(m.cells.end(), hub.cells.begin(), hub.cells.end());
  for (uint32_t id : hub.triangles) m.triangles.push_back(offset + id);
  m.edges = edgeGraph(m.triangles);
  return m;
}

std::string hexOf(const std::vector<uint8_t>& bytes) {
  std::string hex;
  for (uint8_t b : bytes) hex += "0123456789abcdef"[b >> 4], hex += "0123456789abcdef"[b & 15];
  return hex;
}

// The faces of each edge as apexes, in face order (spec 9.1.1), for faces
// with three distinct vertices.
void apexTables(const CellMesh& m, std::vector<uint32_t>& offsets, std::vector<uint32_t>& apex) {
  auto id = [&](uint32_t a, uint32_t b) {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    return uint32_t(std::lower_bound(m.edges.begin(), m.edges.end(), key) - m.edges.begin());
  };
  std::vector<std::vector<uint32_t>> lists(m.edges.size());
  for (size_t f = 0; f + 2 < m.triangles.size(); f += 3) {
    const uint32_t* t = &m.triangles[f];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    for (int i = 0; i < 3; ++i) lists[id(t[i], t[(i + 1) % 3])].push_back(t[(i + 2) % 3]);
  }
  offsets.assign(1, 0);
  apex.clear();
  for (const auto& l : lists) {
    apex.insert(apex.end(), l.begin(), l.end());
    offsets.push_back(uint32_t(apex.size()));
  }
}

std::vector<uint32_t> predictionOrderOf(const CellMesh& m) {
  std::vector<uint32_t> offsets, apex;
  apexTables(m, offsets, apex);
  return wfc::predictionOrder(m.vertexCount(), m.edges, offsets, apex);
}

TEST(PredictionOrder, followsTheReadiestVertexLatestFirst) {
  // Two triangles (0,1,2), (1,3,2), worked through spec 9.1.2 by hand:
  // 0 first; 1 and 2 wait at level 0, 2 pushed last; 2 makes face (0,1,2)
  // ready for 1 (level 1); 1 makes face (1,3,2) ready for 3.
  CellMesh m;
  m.cells.assign(12, 0);
  m.triangles = {0, 1, 2, 1, 3, 2};
  m.edges = edgeGraph(m.triangles);
  EXPECT_EQ(predictionOrderOf(m), (std::vector<uint32_t>{0, 2, 1, 3}));
}

TEST(PredictionOrder, aVertexWithoutFacesIsPredictedFromItsEarliestPlacedNeighbour) {
  // The two triangles above, order 0 2 1 3, and vertex 4 on wires to 1 and
  // 2 only (rule 3). It is predicted from the earlier neighbour with the
  // smallest place: in prediction order 2 (spec 9.1.2), in id order the
  // smallest id, 1. A cell equal to the neighbour it is predicted from
  // costs a zero residual, so each order's stream is smaller for its own
  // choice.
  CellMesh m;
  m.triangles = {0, 1, 2, 1, 3, 2};
  m.edges = edgeGraph(m.triangles, {{1, 4}, {2, 4}});
  // Far apart, so that a residual between them takes bytes, not bits.
  const std::vector<int32_t> base = {0, 0, 0, 2000000, 0, 0, 0, 3000000, 0, 2000000, 3000000, 0};
  CellMesh like1 = m, like2 = m;
  like1.cells = base, like2.cells = base;
  like1.cells.insert(like1.cells.end(), {2000000, 0, 0});
  like2.cells.insert(like2.cells.end(), {0, 3000000, 0});
  EXPECT_EQ(predictionOrderOf(like2), (std::vector<uint32_t>{0, 2, 1, 3, 4}));
  // Without snapping, which could name either neighbour's value instead.
  auto bytes = [](const CellMesh& c, Stream stream) {
    VertexStreamOptions o = optionsOf(stream);
    o.try_snapping = false;
    std::vector<uint8_t> out;
    return write(c, o).size();
  };
  EXPECT_LT(bytes(like2, Stream::kPredictionOrder), bytes(like1, Stream::kPredictionOrder));
  EXPECT_LT(bytes(like1, Stream::kIdOrder), bytes(like2, Stream::kIdOrder));
  expectRoundTrip(like1);
  expectRoundTrip(like2);
}

TEST(PredictionOrder, visitsEveryVertexOnceAcrossComponentsWiresAndIsolatedVertices) {
  CellMesh m = breadthFirst(quantized(wfc_test::icosphere(1)));
  const uint32_t base = m.vertexCount();
  m.cells.insert(m.cells.end(), {0, 0, 0, 5, 5, 5, 9, 9, 9, 1, 1, 1});  // a wire 0-(base) and two isolated ones
  m.triangles.insert(m.triangles.end(), {base + 1, base + 2, base + 2});  // a face with a repeated vertex
  m.edges = edgeGraph(m.triangles, {{0, base}});
  std::vector<uint32_t> order = predictionOrderOf(m);
  ASSERT_EQ(order.size(), m.vertexCount());
  EXPECT_EQ(order[0], 0u);
  std::sort(order.begin(), order.end());
  for (uint32_t i = 0; i < order.size(); ++i) ASSERT_EQ(order[i], i);
}

TEST(PredictionOrder, predictionOrderIsSmallerThanIdOrderOnSmoothMeshes) {
  // The point of the order (spec 9.1.2): more vertices predicted from two or
  // more parallelograms.
  for (const CellMesh& m : {breadthFirst(quantized(wfc_test::icosphere(3))), breadthFirst(heightField(24, 7, 400))})
    EXPECT_LT(encode(m, Stream::kPredictionOrder).size(), encode(m, Stream::kIdOrder).size());
}

// A stream's rANS part and raw bits (spec 2.6).
wfc::RansAndRawParts ransPart(const std::vector<uint8_t>& bytes) {
  wfc::RansAndRawParts parts;
  EXPECT_TRUE(wfc::splitRansAndRawBits(bytes.data(), bytes.size(), "vertex stream", parts).ok());
  return parts;
}

TEST(PredictionOrder, theFirstDecisionOfAStreamNamesItsOrder) {
  // Both orders allowed: the writer keeps the smaller stream, which decodes
  // without being told its order. The two single-order streams differ from
  // the first decision on, and each decodes.
  const CellMesh m = breadthFirst(quantized(wfc_test::icosphere(3)));
  VertexStreamOptions both;
  std::vector<uint8_t> smallest;
  smallest = write(m, both);
  const std::vector<uint8_t> id = encode(m, Stream::kIdOrder), pred = encode(m, Stream::kPredictionOrder);
  EXPECT_EQ(smallest.size(), std::min(id.size(), pred.size()));
  EXPECT_NE(id, pred);
  for (const std::vector<uint8_t>* s : std::vector<const std::vector<uint8_t>*>{&smallest, &id, &pred}) {
    std::vector<int32_t> cells;
    ASSERT_TRUE(decode(*s, s->size(), m, kInt32Min, kInt32Max, cells).ok());
    EXPECT_EQ(cells, m.cells);
  }
  // The first decision flipped: read in the other order, the stream gives
  // other cells or is rejected, never these.
  std::vector<uint8_t> flipped = pred;
  // Bit 11 of the initial state: the first raw bit (spec 2.4), in the rANS
  // part after its size (2.6).
  flipped[size_t(ransPart(pred).rans - pred.data()) + 1] ^= 0x08;
  std::vector<int32_t> cells;
  if (decode(flipped, flipped.size(), m, kInt32Min, kInt32Max, cells).ok()) {
    EXPECT_NE(cells, m.cells);
  }
}

TEST(ResidualModel, residualsOfEveryClassRoundTripThroughCoderAndRawBits) {
  // Spec 9.1.6: class, sign and the bit below the top through the coder,
  // the bits below those two raw (2.6); every class up to 32 bits.
  std::mt19937_64 rng(9);
  std::vector<int64_t> sent;
  for (int i = 0; i < 20000; ++i) {
    const int64_t m = i % 7 == 0 ? 0 : int64_t(1 + (rng() >> (32 + rng() % 32)));  // 0 .. 2^32 - 1
    sent.push_back(rng() % 2 ? -m : m);
  }
  wfc::ResidualModel model(33);
  wfc::RansEncoder rc;
  wfc::RawBitWriter raw;
  for (int64_t r : sent) model.encode(rc, raw, r);
  std::vector<uint8_t> bytes;
  wfc::writeRansWithRawBits(rc, raw, bytes);
  wfc::RansAndRawParts parts;
  ASSERT_TRUE(wfc::splitRansAndRawBits(bytes.data(), bytes.size(), "test", parts).ok());
  wfc::RansDecoder d(parts.rans, parts.rans_size);
  wfc::RawBitReader bits(parts.raw, parts.raw_size);
  wfc::ResidualModel twin(33);
  for (int64_t r : sent) ASSERT_EQ(twin.decode(d, bits), r);
  EXPECT_TRUE(d.finishedExactly());
  EXPECT_TRUE(bits.finishedExactly());
}

TEST(VertexStream, encodeMatchesGoldenBytes) {
  // Pins the stream format (spec 9.1): any change to the order, a rule,
  // a table, a context or a model must be a deliberate format change.
  EXPECT_EQ(hexOf(encode(goldenMesh(), Stream::kIdOrder)), "58a221d800d2a105b3608b6b0c73315711afea22febb8203b4e0727048bf6c25885594211eb17bc8d93c0b0aa8032cb97954ea9f3c339fe40967bd369e849052e7ea3ebb083962dc94427a96e1d780f9a00caa1877a8e9800b9a64090b490a243349214452a3e95c5e10088e53eb6d8da609c579bed731b2dcb408335a0b7d0fb363a8d63a5b25006cb99a5710");
  EXPECT_EQ(hexOf(encode(goldenMesh(), Stream::kPredictionOrder)), "52b3a9a17cb2223a339bba7a3214c0ff5f3e90b702b19088c261670198390c3008478816eceeb90839b28be14d223976886cb7412e5f5d890856c1c1c86e3f921ca0a4ea5f028519c3c62126a20328f90c00549a844cc45323a5207cb4e7f27a053d7985ca68bdadd134a138cff73a46969b1661466ba1ef61760cd55a67ab048045f801");
}

// The snapping decision (spec 9.1.6): the second of a stream, after the
// order (9.1.2).
bool snappingOn(const std::vector<uint8_t>& bytes) {
  const wfc::RansAndRawParts parts = ransPart(bytes);
  wfc::RansDecoder rc(parts.rans, parts.rans_size);
  rc.bits(1);  // the order
  return rc.bits(1) == 1;
}

TEST(VertexStream, axisAlignedMeshSnapsToNeighbourCoordinates) {
  // A stepped plate like a CAD part: grid lines at irregular spacing, so
  // parallelograms miss, but every coordinate repeats a neighbour's.
  CellMesh m = heightField(30, 0, 1);
  std::mt19937 rng(3);
  std::vector<int32_t> lines(30);
  for (int32_t i = 1; i < 30; ++i) lines[i] = lines[i - 1] + 1 + int32_t(rng() % 200);
  for (uint32_t v = 0; v < m.vertexCount(); ++v) {
    m.cells[3 * v] = lines[m.cells[3 * v]];
    m.cells[3 * v + 1] = lines[m.cells[3 * v + 1]];
    m.cells[3 * v + 2] = (m.cells[3 * v] / 600) * 50;
  }
  m = breadthFirst(m);
  for (Stream stream : kAllStreams) EXPECT_TRUE(snappingOn(encode(m, stream))) << nameOf(stream);
  expectRoundTrip(m, 0, 1 << 14);
  // A scanned-like surface (no symmetry, no shared coordinates) gains
  // nothing from snapping: it stays off.
  CellMesh sphere = quantized(wfc_test::icosphere(3));
  for (int32_t& c : sphere.cells) c += int32_t(rng() % 64);
  for (Stream stream : kAllStreams)
    EXPECT_FALSE(snappingOn(encode(breadthFirst(sphere), stream))) << nameOf(stream);
}

// The encoder and decoder build the predictor from the listing's candidates
// and the decoded instances; the tests above from referenceFaces's triangle
// list.
// Both must give the same stream, or the golden bytes above would pin a
// path nobody runs.
TEST(VertexStream, listedCandidatesWriteTheSameBytesAsTheTriangleList) {
  for (const CellMesh& m : {breadthFirst(quantized(wfc_test::icosphere(2))), breadthFirst(heightField(12, 0, 100))})
    for (Stream stream : kAllStreams) {
      wfc::FaceModel model;
      model.edges = m.edges;
      ASSERT_TRUE(wfc::listCandidates(m.vertexCount(), UINT64_MAX, UINT64_MAX, model).ok());
      // Every 3-cycle of these meshes is a face: the candidates are the faces.
      std::vector<uint32_t> instances(model.candidates.size());
      CellMesh listed = m;
      listed.triangles.clear();
      for (uint32_t c = 0; c < instances.size(); ++c) {
        instances[c] = c;
        listed.triangles.insert(listed.triangles.end(), model.candidates[c].v, model.candidates[c].v + 3);
      }
      ASSERT_EQ(listed.triangles.size(), m.triangles.size());
      std::vector<uint8_t> by_ids;
      wfc::writePredictedCells(m.cells, wfc::PredictorFaces::ofCandidates(model.candidates, instances), m.edges, optionsOf(stream), by_ids);
      EXPECT_EQ(by_ids, encode(listed, stream)) << nameOf(stream);
      std::vector<int32_t> cells;
      ASSERT_TRUE(wfc::readPredictedCells(by_ids.data(), by_ids.size(), m.vertexCount(), wfc::PredictorFaces::ofCandidates(model.candidates, instances),
                                          m.edges, kInt32Min, kInt32Max, false, cells)
                      .ok());
      EXPECT_EQ(cells, m.cells);
    }
}

TEST(VertexStream, decodeRejectsEveryTruncation) {
  const CellMesh m = breadthFirst(quantized(wfc_test::icosphere(2)));
  const std::vector<uint8_t> bytes = encode(m, Stream::kPredictionOrder, 0, (1 << 14) - 1);
  for (size_t size = 0; size < bytes.size(); ++size) {
    std::vector<int32_t> cells;
    const wfc::Status status = decode(bytes, size, m, 0, (1 << 14) - 1, cells);
    ASSERT_EQ(status.code, Error::kCorruptStream) << "prefix of " << size << " bytes";
    EXPECT_EQ(status.message.rfind("vertex stream: ", 0), 0u) << status.message;
    EXPECT_TRUE(cells.empty());
  }
}

TEST(VertexStream, decodeRejectsTrailingBytes) {
  const CellMesh m = breadthFirst(quantized(wfc_test::icosphere(2)));
  for (std::vector<uint8_t> extra : std::vector<std::vector<uint8_t>>{{0x00}, {0x5a}, {0xff, 0xff}, {0, 0}}) {
    std::vector<uint8_t> bytes = encode(m, Stream::kPredictionOrder, 0, (1 << 14) - 1);
    bytes.insert(bytes.end(), extra.begin(), extra.end());
    std::vector<int32_t> cells;
    const wfc::Status status = decode(bytes, bytes.size(), m, 0, (1 << 14) - 1, cells);
    EXPECT_EQ(status.code, Error::kCorruptStream) << extra.size();
    EXPECT_TRUE(cells.empty());
  }
}

TEST(VertexStream, decodeRejectsCellOutsideRange) {
  const CellMesh m = breadthFirst(heightField(6, 0, 100));
  const int32_t low = *std::min_element(m.cells.begin(), m.cells.end());
  const int32_t high = *std::max_element(m.cells.begin(), m.cells.end());
  const std::vector<uint8_t> bytes = encode(m, Stream::kPredictionOrder, low, high);
  std::vector<int32_t> cells;
  ASSERT_TRUE(decode(bytes, bytes.size(), m, low, high, cells).ok());
  const wfc::Status above = decode(bytes, bytes.size(), m, low, high - 1, cells);
  EXPECT_EQ(above.code, Error::kCorruptStream);
  EXPECT_NE(above.message.find("outside the grid"), std::string::npos) << above.message;
  EXPECT_TRUE(cells.empty());
  EXPECT_EQ(decode(bytes, bytes.size(), m, low + 1, high, cells).code, Error::kCorruptStream);
}

TEST(VertexStream, decodeOfArbitraryBytesFailsOrStaysInRange) {
  const CellMesh m = breadthFirst(quantized(wfc_test::icosphere(1)));
  std::mt19937 rng(11);
  int accepted = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<uint8_t> bytes(1 + rng() % 64);
    for (auto& b : bytes) b = uint8_t(rng());
    if (trial % 2 == 0) bytes.resize(bytes.size() & ~size_t(1));  // an even size gets past the first check
    std::vector<int32_t> cells;
    const wfc::Status status = decode(bytes, bytes.size(), m, 0, 1023, cells);
    if (!status.ok()) {
      EXPECT_EQ(status.code, Error::kCorruptStream);
      EXPECT_TRUE(cells.empty());
      continue;
    }
    ++accepted;
    ASSERT_EQ(cells.size(), m.cells.size());
    for (int32_t c : cells) ASSERT_TRUE(c >= 0 && c <= 1023);
  }
  (void)accepted;
}

// ---------------------------------------------------------------------------
// Copies (format-spec 9.1.8).

// icosphere(2) as a triangle soup: every face its own three vertices, so
// every cell but the first of each position is a copy.
CellMesh soupOfSphere() {
  const CellMesh sphere = quantized(wfc_test::icosphere(2));
  CellMesh soup;
  for (uint32_t t : sphere.triangles) {
    soup.cells.insert(soup.cells.end(), sphere.cells.begin() + 3 * t, sphere.cells.begin() + 3 * t + 3);
    soup.triangles.push_back(uint32_t(soup.triangles.size()));
  }
  soup.edges = edgeGraph(soup.triangles);
  return soup;
}

// Writes with copies allowed (the default); *copies gets the writer's answer.
std::vector<uint8_t> encodeWithCopies(const CellMesh& m, Stream stream, bool& copies) {
  VertexStreamOptions options = optionsOf(stream);
  options.min_cell = 0, options.max_cell = (1 << 14) - 1, options.try_copies = true;
  const wfc_test::ReferenceFaces faces = wfc_test::referenceFaces(m.triangles, m.edges);
  std::vector<uint8_t> bytes;
  copies = wfc::writePredictedCells(m.cells, wfc::PredictorFaces::ofCandidates(faces.candidates, faces.instances), m.edges, options, bytes);
  return bytes;
}

wfc::Status decodeWithCopies(const std::vector<uint8_t>& bytes, const CellMesh& m, std::vector<int32_t>& cells) {
  std::unique_ptr<uint8_t[]> copy(new uint8_t[std::max<size_t>(bytes.size(), 1)]);
  std::copy(bytes.begin(), bytes.end(), copy.get());
  const wfc_test::ReferenceFaces faces = wfc_test::referenceFaces(m.triangles, m.edges);
  return wfc::readPredictedCells(copy.get(), bytes.size(), m.vertexCount(), wfc::PredictorFaces::ofCandidates(faces.candidates, faces.instances), m.edges,
                                 0, (1 << 14) - 1, true, cells);
}

TEST(VertexStream, copiesRoundTripInBothOrdersAndShrinkASoup) {
  const CellMesh soup = soupOfSphere();
  for (Stream stream : kAllStreams) {
    bool copies = false;
    const std::vector<uint8_t> bytes = encodeWithCopies(soup, stream, copies);
    ASSERT_TRUE(copies) << nameOf(stream);
    std::vector<int32_t> cells;
    const wfc::Status st = decodeWithCopies(bytes, soup, cells);
    ASSERT_TRUE(st.ok()) << nameOf(stream) << ": " << st.message;
    EXPECT_EQ(cells, soup.cells) << nameOf(stream);
    const std::vector<uint8_t> without = encode(soup, stream, 0, (1 << 14) - 1);
    EXPECT_LT(2 * bytes.size(), without.size()) << nameOf(stream) << ": copies should halve a soup's vertex stream";
  }
}

TEST(VertexStream, meshWithoutCopiesIsWrittenWithoutThem) {
  const CellMesh sphere = breadthFirst(quantized(wfc_test::icosphere(3)));
  for (Stream stream : kAllStreams) {
    bool copies = true;
    const std::vector<uint8_t> bytes = encodeWithCopies(sphere, stream, copies);
    EXPECT_FALSE(copies) << nameOf(stream);
    VertexStreamOptions none = optionsOf(stream);
    none.min_cell = 0, none.max_cell = (1 << 14) - 1, none.try_copies = false;
    EXPECT_EQ(bytes, write(sphere, none)) << nameOf(stream);
  }
}

TEST(VertexStream, decodeRejectsCopyOfAVertexNotYetDecoded) {
  // Some single-byte change of a soup's stream makes a copy name a distance
  // beyond the vertices decoded so far: corrupt_stream naming it, never a
  // read outside the cells.
  const CellMesh soup = soupOfSphere();
  bool copies = false;
  const std::vector<uint8_t> bytes = encodeWithCopies(soup, Stream::kIdOrder, copies);
  ASSERT_TRUE(copies);
  bool found = false;
  for (size_t at = 4; at < bytes.size() && !found; ++at)
    for (int bit = 0; bit < 8 && !found; ++bit) {
      std::vector<uint8_t> damaged = bytes;
      damaged[at] ^= uint8_t(1 << bit);
      std::vector<int32_t> cells;
      const wfc::Status st = decodeWithCopies(damaged, soup, cells);
      if (st.code == Error::kCorruptStream && st.message.find("places back, but only") != std::string::npos) {
        found = true;
        EXPECT_TRUE(cells.empty());
      }
    }
  EXPECT_TRUE(found) << "no single-bit change names a copy beyond the decoded vertices";
}

}  // namespace

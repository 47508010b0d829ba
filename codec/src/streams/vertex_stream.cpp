#include "streams/vertex_stream.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <string>

#include "common/byte_io.h"
#include "common/rans_coder.h"
#include "common/raw_bits.h"
#include "streams/residual_model.h"
#include "streams/vertex_prediction_order.h"

namespace wfc {
namespace {

// Spec 9.1.4. A vertex takes at most kMaxParallelograms predictions; of the
// faces on each owned face's opposite edge at most kMaxEdgeFaceScan are
// looked at (a manifold edge has 2), so an edge shared by k faces costs O(k),
// not O(k^2), and the whole predictor is O(V + E + T).
constexpr uint32_t kMaxParallelograms = 16;
constexpr uint32_t kMaxEdgeFaceScan = 8;
constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
// Spec 9.1.6: a coordinate the prediction misses may equal the same axis of
// an earlier neighbour (CAD meshes: axis-aligned edges everywhere). At most
// kSnapScan neighbours are looked at, kMaxSnapValues values offered.
constexpr uint32_t kSnapScan = 16;
constexpr uint32_t kMaxSnapValues = 8;

// Prediction rules (spec 9.1.4), also the first context component.
enum Rule : int { kRuleParallelograms = 0, kRuleParallelogram = 1, kRuleMidpoint = 2, kRuleNeighbour = 3 };
constexpr int kRuleCount = 4;


// floor(a / 2): an arithmetic shift (C++20 defines >> on negative values
// so; GCC and Clang have always done it).
inline int64_t halfFloor(int64_t a) { return a >> 1; }

// Median of count (1..16) values; for an even count the rounded-up mean of
// the two middle values (for 2: the rounded mean). Counts up to 4, nearly
// every vertex, take min/max networks instead of a sort (no branch on the
// data); larger counts are sorted in place.
// Measured on the corpus: the mean of 3 or more parallelograms is 2% worse
// (creases and non-manifold fans give outliers).
inline int64_t median(int64_t* p, uint32_t count) {
  switch (count) {
    case 1: return p[0];
    case 2: return halfFloor(p[0] + p[1] + 1);
    case 3: return std::max(std::min(p[0], p[1]), std::min(std::max(p[0], p[1]), p[2]));
    case 4: {
      // The middle two of four: the larger of the pairs' minima and the
      // smaller of their maxima.
      const int64_t lo = std::max(std::min(p[0], p[1]), std::min(p[2], p[3]));
      const int64_t hi = std::min(std::max(p[0], p[1]), std::max(p[2], p[3]));
      return halfFloor(lo + hi + 1);
    }
    default: break;
  }
  for (uint32_t i = 1; i < count; ++i)
    for (uint32_t j = i; j > 0 && p[j - 1] > p[j]; --j) std::swap(p[j - 1], p[j]);
  const uint32_t k = count / 2;
  return count % 2 != 0 ? p[k] : halfFloor(p[k - 1] + p[k] + 1);
}

// Components per vertex at most: positions have 3, attributes 1 to 4 (16.3).
constexpr int kMaxComponents = 4;

// What the residual contexts need from a prediction (spec 9.1.5).
struct Prediction {
  Rule rule;
  int64_t cell[kMaxComponents];
  uint32_t ref[2];                // vertices whose residual sizes select the context (kNone: none)
  int64_t scale[kMaxComponents];  // per component, the size of the predicting shape (rules 0-2)
};

// The faces and edges in the flat arrays the predictor walks (spec 9.1.1).
// A face is *usable* when its three vertices differ and its three edges are
// in the edge list; its *owner* is the vertex of it predicted last. Vertices
// are predicted in vertex id order or in prediction order (spec 9.1.2).
// Every table is kept in *places* (a vertex's index in that order) rather
// than vertex ids, so that the predictor runs over places 0, 1, 2, ... with
// the cells stored by place: "earlier" is then "smaller", and the memory
// walks stay as local as in id order. In vertex id order place and id
// coincide.
class Predictor {
 public:
  // The tables from the face instances with their edge ids (PredictorFaces,
  // either form): the usable faces of the canonical list (5.2) are exactly
  // the instances, in order (the explicit faces after them have a repeated
  // vertex). Orientation does not matter to the tables.
  void build(uint32_t n, const PredictorFaces& faces, const EdgeList& edges, VertexPredictionOrder order) {
    if (faces.candidates) {
      buildTables(n, edges, order, [&](auto&& visit) {
        for (uint32_t c : *faces.instances) {
          const Candidate& cand = (*faces.candidates)[c];
          // Edges (v0,v1), (v1,v2), (v2,v0): e[0], e[1], e[2].
          visit(cand.v, cand.e);
        }
      });
    } else {
      buildTables(n, edges, order, [&](auto&& visit) {
        for (size_t f = 0; f < faces.corner_face_count; ++f) visit(faces.corners + 3 * f, faces.edge_ids + 3 * f);
      });
    }
  }


  // The vertex at place p.
  uint32_t vertexAt(uint32_t p) const { return order_.empty() ? p : order_[p]; }
  bool inIdOrder() const { return order_.empty(); }

  // The distinct values of axis d among the first kSnapScan earlier
  // neighbours of place p (latest first) other than prediction, at most
  // kMaxSnapValues, in that order (spec 9.1.6). cells by place. Returns how
  // many.
  template <int K>
  uint32_t snapValues(uint32_t p, int d, int64_t prediction, const int32_t* cells, int32_t* out) const {
    uint32_t count = 0;
    const uint32_t end = std::min(earlier_offsets_[p + 1], earlier_offsets_[p] + kSnapScan);
    for (uint32_t k = earlier_offsets_[p]; k < end && count < kMaxSnapValues; ++k) {
      const int32_t value = cells[K * size_t(earlier_[k]) + d];
      if (value == prediction) continue;
      bool seen = false;
      for (uint32_t j = 0; j < count; ++j) seen |= out[j] == value;
      if (!seen) out[count++] = value;
    }
    return count;
  }

  // The prediction of place p from the cells (by place, K per vertex) of
  // the places before it (spec 9.1.4); out.ref holds places.
  template <int K>
  void predict(uint32_t p, const int32_t* cells, Prediction& out) const {
    const Edge* ends = ends_;
    const uint32_t owned_begin = owned_offsets_[p], owned_end = owned_offsets_[p + 1];
    int64_t candidates[K][kMaxParallelograms];
    uint32_t count = 0;
    for (uint32_t i = owned_begin; i < owned_end && count < kMaxParallelograms; ++i) {
      const uint32_t e = owned_edge_[i];
      const int32_t* a = cells + K * size_t(ends[e].first);
      const int32_t* b = cells + K * size_t(ends[e].second);
      const uint32_t scan_end = std::min(edge_offsets_[e + 1], edge_offsets_[e] + kMaxEdgeFaceScan);
      for (uint32_t j = edge_offsets_[e]; j < scan_end && count < kMaxParallelograms; ++j) {
        const uint32_t c_place = apex_[j];
        if (c_place >= p) continue;
        const int32_t* c = cells + K * size_t(c_place);
        for (int d = 0; d < K; ++d) {
          if (count == 0) out.scale[d] = std::abs(int64_t(a[d]) - c[d]) + std::abs(int64_t(b[d]) - c[d]);
          candidates[d][count] = int64_t(a[d]) + int64_t(b[d]) - int64_t(c[d]);
        }
        ++count;
      }
    }
    if (count > 0) {
      out.rule = count >= 2 ? kRuleParallelograms : kRuleParallelogram;
      // Spec 9.1.5: with two or more parallelograms, how far they disagree
      // says more about the residual than the first one's size.
      if (count >= 2)
        for (int d = 0; d < K; ++d) {
          int64_t lo = candidates[d][0], hi = lo;
          for (uint32_t k = 1; k < count; ++k) lo = std::min(lo, candidates[d][k]), hi = std::max(hi, candidates[d][k]);
          out.scale[d] = 4 * (hi - lo);
        }
      // A parallelogram can leave int32 (a + b - c); the clamp keeps |residual| < 2^32.
      for (int d = 0; d < K; ++d)
        out.cell[d] = std::clamp<int64_t>(median(candidates[d], count), std::numeric_limits<int32_t>::min(),
                                          std::numeric_limits<int32_t>::max());
    } else if (owned_begin < owned_end) {
      const auto& e = ends[owned_edge_[owned_begin]];
      const int32_t* a = cells + K * size_t(e.first);
      const int32_t* b = cells + K * size_t(e.second);
      for (int d = 0; d < K; ++d) {
        out.cell[d] = halfFloor(int64_t(a[d]) + int64_t(b[d]));
        out.scale[d] = std::abs(int64_t(a[d]) - b[d]);
      }
      out.rule = kRuleMidpoint;
    } else {
      // p's first predicted earlier neighbour (in vertex id order: the BFS
      // parent), the last of its list; else the place just before.
      const uint32_t q = earlier_offsets_[p] != earlier_offsets_[p + 1] ? earlier_[earlier_offsets_[p + 1] - 1]
                         : p > 0                                       ? p - 1
                                                                       : kNone;
      for (int d = 0; d < K; ++d) out.cell[d] = q != kNone ? cells[K * size_t(q) + d] : 0;
      out.rule = kRuleNeighbour;
      out.ref[0] = out.ref[1] = q;
      return;
    }
    // Rules 0-2: the ends of the edge opposite p in p's first usable face.
    const auto& e = ends[owned_edge_[owned_begin]];
    out.ref[0] = e.first;
    out.ref[1] = e.second;
  }

 private:
  // forEachFace(visit) calls visit(t, ids) for every usable face in list
  // order, ids[i] the edge (t[i], t[i+1]); it is run twice in vertex id
  // order (count, fill) and four times in prediction order (the faces per
  // owner wait for the order, which needs the faces per edge), so that no
  // per-face edge ids are kept.
  template <typename ForEachFace>
  void buildTables(uint32_t n, const EdgeList& edges, VertexPredictionOrder order, ForEachFace forEachFace) {
    const bool in_id_order = order == VertexPredictionOrder::kVertexIds;
    // Which corner of a face (as places) is predicted last: its owner.
    auto ownerOf = [](const uint32_t* q) { return q[0] > q[1] ? (q[0] > q[2] ? 0 : 2) : (q[1] > q[2] ? 1 : 2); };
    std::vector<uint32_t> owned_fill;
    auto sizeOwned = [&] {
      for (uint32_t v = 0; v < n; ++v) owned_offsets_[v + 1] += owned_offsets_[v];
      owned_edge_.resize(owned_offsets_[n]);
      owned_fill.assign(owned_offsets_.begin(), owned_offsets_.end() - 1);
    };
    auto fillOwned = [&](const uint32_t* q, const uint32_t* ids) {
      const int owner = ownerOf(q);
      owned_edge_[owned_fill[q[owner]]++] = ids[(owner + 1) % 3];
    };
    // The faces of each edge, as their apexes (spec 9.1.1), first as vertex
    // ids; in vertex id order the faces each vertex owns in the same passes.
    edge_offsets_.assign(edges.size() + 1, 0);
    owned_offsets_.assign(size_t(n) + 1, 0);
    forEachFace([&](const uint32_t* t, const uint32_t* ids) {
      for (int i = 0; i < 3; ++i) ++edge_offsets_[ids[i] + 1];
      if (in_id_order) ++owned_offsets_[t[ownerOf(t)] + 1];
    });
    for (size_t e = 0; e < edges.size(); ++e) edge_offsets_[e + 1] += edge_offsets_[e];
    apex_.resize(edge_offsets_[edges.size()]);
    if (in_id_order) sizeOwned();
    {
      std::vector<uint32_t> edge_fill(edge_offsets_.begin(), edge_offsets_.end() - 1);
      forEachFace([&](const uint32_t* t, const uint32_t* ids) {
        // ids[i] is the edge (t[i], t[i+1]); its apex is t[i+2].
        for (int i = 0; i < 3; ++i) apex_[edge_fill[ids[i]]++] = t[(i + 2) % 3];
        if (in_id_order) fillOwned(t, ids);
      });
    }
    // Prediction order (spec 9.1.2): everything in places, then the faces
    // each place owns.
    ends_ = edges.data();
    if (!in_id_order) {
      order_ = predictionOrder(n, edges, edge_offsets_, apex_);
      std::vector<uint32_t> place(n);  // of each vertex; only the tables need it
      for (uint32_t i = 0; i < n; ++i) place[order_[i]] = i;
      for (uint32_t& x : apex_) x = place[x];
      place_edges_.resize(edges.size());
      for (size_t e = 0; e < edges.size(); ++e) place_edges_[e] = {place[edges[e].first], place[edges[e].second]};
      ends_ = place_edges_.data();
      auto placesOf = [&](const uint32_t* t, uint32_t* q) {
        for (int i = 0; i < 3; ++i) q[i] = place[t[i]];
      };
      forEachFace([&](const uint32_t* t, const uint32_t*) {
        uint32_t q[3];
        placesOf(t, q);
        ++owned_offsets_[q[ownerOf(q)] + 1];
      });
      sizeOwned();
      forEachFace([&](const uint32_t* t, const uint32_t* ids) {
        uint32_t q[3];
        placesOf(t, q);
        fillOwned(q, ids);
      });
    }
    // Earlier neighbours per place, latest first (spec 9.1.6, the snap values).
    earlier_offsets_.assign(size_t(n) + 1, 0);
    for (size_t e = 0; e < edges.size(); ++e) ++earlier_offsets_[std::max(ends_[e].first, ends_[e].second) + 1];
    for (uint32_t v = 0; v < n; ++v) earlier_offsets_[v + 1] += earlier_offsets_[v];
    earlier_.resize(edges.size());
    {
      std::vector<uint32_t> fill(earlier_offsets_.begin() + 1, earlier_offsets_.end());
      for (size_t e = 0; e < edges.size(); ++e) {
        const uint32_t a = ends_[e].first, b = ends_[e].second;
        earlier_[--fill[std::max(a, b)]] = std::min(a, b);
      }
    }
    // Each vertex's lower edges ascend (6.1), so in vertex id order the lists filled from the top are
    // already descending; in prediction order each is sorted.
    if (!in_id_order)
      for (uint32_t v = 0; v < n; ++v)
        std::sort(earlier_.begin() + earlier_offsets_[v], earlier_.begin() + earlier_offsets_[v + 1],
                  std::greater<uint32_t>());
  }

  std::vector<uint32_t> order_;            // prediction order: the vertex at each place (empty: place = id)
  EdgeList place_edges_;                   // prediction order: each edge's ends as places
  const Edge* ends_ = nullptr;  // each edge's ends as places
  std::vector<uint32_t> earlier_offsets_;  // n + 1, by place
  std::vector<uint32_t> earlier_;          // per place its earlier neighbours' places, descending
  std::vector<uint32_t> owned_offsets_;    // n + 1, by place: usable faces owned
  std::vector<uint32_t> owned_edge_;       // per owned face, ascending face index: the edge opposite the owner
  std::vector<uint32_t> edge_offsets_;     // E + 1: usable faces of edge e
  std::vector<uint32_t> apex_;             // per (edge, face), ascending face index: the third vertex's place
};

// Residual contexts (spec 9.1.5): rule x axis x size bucket, 72 in all
// (rule x component x bucket for the K components of an attribute, 16.3). The
// bucket estimates the residual's bit length from three sizes: the shape
// that predicted (a parallelogram spanning s cells gives residuals ~ s/4),
// the same axis's residuals at the two reference vertices, and this vertex's
// residual on the previous axis. Measured on the corpus, ~1% fewer bits
// than one context per rule and axis; more buckets cost more to learn than
// they gain on the small meshes.
constexpr int kBuckets = 6;

// The snap decision (spec 9.1.6): [rule][axis][an earlier axis of this
// vertex snapped], and the value's rank.
struct SnapModels {
  BitModel snap[kRuleCount][kMaxComponents][2];
  BitModel rank[4];
};

// Copies (spec 9.1.8, COPIES set): whether a vertex repeats an earlier
// vertex's cell, [rule]; whether it lies as many places back as the last
// copy did; else how many places back, less one.
struct CopyModels {
  BitModel copy[kRuleCount];
  BitModel same_distance;
  GammaModel distance;
};

template <int K>
class Contexts {
 public:
  Contexts(uint32_t n, int classes)
      : bits_(size_t(n) * K, 0), models_(size_t(kRuleCount) * K * kBuckets, ResidualModel(classes)) {}

  ResidualModel& model(const Prediction& p, int axis, const int current_bits[K]) const {
    int neighbours = 0;
    if (p.ref[0] != kNone)
      neighbours = (bits_[K * size_t(p.ref[0]) + axis] + bits_[K * size_t(p.ref[1]) + axis] + 1) / 2;
    int bucket = neighbours;
    if (p.rule != kRuleNeighbour) {
      const int previous = axis > 0 ? current_bits[axis - 1] : neighbours;
      // Rule 0's scale is the parallelograms' spread, rules 1 and 2 a shape's size.
      bucket = p.rule == kRuleParallelograms
                   ? std::max(0, 4 * bitLength(uint64_t(p.scale[axis])) + neighbours + previous - 4) / 6
                   : std::max(0, bitLength(uint64_t(p.scale[axis])) + neighbours + previous - 1) / 3;
    }
    bucket = std::min(bucket, kBuckets - 1);
    return models_[(p.rule * K + axis) * kBuckets + bucket];
  }
  // Returns the residual's bit length.
  int record(uint32_t v, int axis, uint64_t magnitude) {
    return bits_[K * size_t(v) + axis] = uint8_t(bitLength(magnitude));
  }

 private:
  std::vector<uint8_t> bits_;  // per vertex and axis: bit length of |residual|
  mutable std::vector<ResidualModel> models_;
};

}  // namespace

namespace {

// The cells by place (spec 9.1.2): a copy in prediction order, the cells
// themselves in vertex id order.
template <int K>
const std::vector<int32_t>& cellsByPlace(const Predictor& predictor, const std::vector<int32_t>& cells,
                                         std::vector<int32_t>& copy) {
  if (predictor.inIdOrder()) return cells;
  copy.resize(cells.size());
  for (size_t p = 0; p < cells.size() / K; ++p)
    for (int d = 0; d < K; ++d) copy[K * p + d] = cells[K * size_t(predictor.vertexAt(uint32_t(p))) + d];
  return copy;
}

// No order decision in the stream: attribute streams (16.3) predict in
// vertex id order.
constexpr int kNoOrderDecision = -1;

// One stream: the order decision (spec 9.1.1) unless kNoOrderDecision, the
// snapping decision, the cells. cells: by place, K per vertex.
// copy_distance (spec 9.1.8): empty without COPIES, else per place 0 or how
// many places back the latest earlier vertex with the same cell lies.
template <int K>
void writeWithPredictor(const Predictor& predictor, const std::vector<int32_t>& cells, bool snapping,
                        int order_decision, int classes, const std::vector<uint32_t>& copy_distance,
                        std::vector<uint8_t>& out) {
  out.clear();
  const uint32_t n = uint32_t(cells.size() / K);
  Contexts<K> contexts(n, classes);
  SnapModels snap;
  CopyModels copy;
  uint32_t last_distance = 0;
  RansEncoder rc;
  RawBitWriter raw;
  if (order_decision != kNoOrderDecision) rc.putBits(uint32_t(order_decision != 0), 1);
  rc.putBits(snapping, 1);
  for (uint32_t v = 0; v < n; ++v) {  // v: a place
    Prediction p;
    predictor.predict<K>(v, cells.data(), p);
    int current_bits[K] = {};
    if (!copy_distance.empty() && v > 0) {
      const uint32_t distance = copy_distance[v];
      copy.copy[p.rule].encode(rc, distance != 0);
      if (distance != 0) {
        if (last_distance != 0) copy.same_distance.encode(rc, distance == last_distance);
        if (distance != last_distance) encodeGamma(rc, copy.distance, distance - 1);
        last_distance = distance;
        for (int d = 0; d < K; ++d) {
          const int64_t r = int64_t(cells[K * size_t(v) + d]) - p.cell[d];
          contexts.record(v, d, uint64_t(r < 0 ? -r : r));
        }
        continue;
      }
    }
    int snapped = 0;
    for (int d = 0; d < K; ++d) {
      ResidualModel& m = contexts.model(p, d, current_bits);
      const int64_t r = int64_t(cells[K * size_t(v) + d]) - p.cell[d];
      const uint64_t magnitude = uint64_t(r < 0 ? -r : r);  // < 2^32: both sides are in int32
      m.nonzero.encode(rc, magnitude != 0);
      if (magnitude != 0) {
        int32_t values[kMaxSnapValues];
        const uint32_t count = snapping ? predictor.snapValues<K>(v, d, p.cell[d], cells.data(), values) : 0;
        uint32_t rank = 0;
        while (rank < count && values[rank] != cells[K * size_t(v) + d]) ++rank;
        if (count > 0) snap.snap[p.rule][d][snapped].encode(rc, rank < count);
        if (rank < count) {
          for (uint32_t i = 0; i < rank; ++i) snap.rank[std::min<uint32_t>(i, 3)].encode(rc, 1);
          if (rank + 1 < count) snap.rank[std::min<uint32_t>(rank, 3)].encode(rc, 0);
          snapped = 1;
        } else {
          m.encodeMagnitude(rc, raw, magnitude, r < 0);
        }
      }
      current_bits[d] = contexts.record(v, d, magnitude);
    }
  }
  writeRansWithRawBits(rc, raw, out);
}

// A decision says whether snapping is on (spec 9.1.6): the encoder writes
// both and keeps the smaller, so meshes without axis-aligned structure pay
// one bit, not a snap flag per coordinate.
// The share of coordinates (vertex and axis) with an edge to a vertex of the
// same value on that axis: an upper bound of what snapping can name. An
// encoder choice only (the stream says whether it snaps), so that meshes
// without axis-aligned edges, scans and organic models, skip a second
// vertex-stream pass that could not win.
template <int K>
double snapOpportunity(const std::vector<int32_t>& cells, const EdgeList& edges) {
  const size_t n = cells.size() / K;
  if (n == 0) return 0;
  std::vector<uint8_t> axes(n, 0);
  for (const Edge& e : edges)
    for (int d = 0; d < K; ++d)
      if (cells[K * size_t(e.first) + d] == cells[K * size_t(e.second) + d]) axes[e.second] |= uint8_t(1u << d);
  size_t marked = 0;
  for (uint8_t a : axes) marked += size_t(__builtin_popcount(a));
  return double(marked) / double(K * n);
}

// Below this snapOpportunity the encoder does not try snapping: snapping can
// then change at most 2% of the coordinates. Measured: no corpus mesh's
// stream changes at q 11 or q 14 with it (the same bytes as trying always).
constexpr double kSnapOpportunityToTry = 0.02;

// Spec 9.1.8: per place, 0 or how many places back the latest earlier
// vertex with the same cell lies; empty when no vertex repeats a cell.
std::vector<uint32_t> copyDistances(const std::vector<int32_t>& cells_by_place) {
  const uint32_t n = uint32_t(cells_by_place.size() / 3);
  const int32_t* cells = cells_by_place.data();
  // Open addressing over places, keyed by their cells: each slot holds the
  // latest place with its cell (measured with perf: writeSmaller's own share
  // of an encode went from 3.5% with an unordered_map to 1.3%).
  size_t slots = 16;
  while (slots < 2 * size_t(n)) slots *= 2;
  constexpr uint32_t kEmpty = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> latest(slots, kEmpty);
  auto hashOf = [&](uint32_t v) {
    uint64_t h = uint32_t(cells[3 * size_t(v)]);
    h = h * 0x9E3779B97F4A7C15ull ^ uint32_t(cells[3 * size_t(v) + 1]);
    h = h * 0x9E3779B97F4A7C15ull ^ uint32_t(cells[3 * size_t(v) + 2]);
    h *= 0x9E3779B97F4A7C15ull;
    return size_t(h >> 32);
  };
  auto sameCell = [&](uint32_t a, uint32_t b) {
    return cells[3 * size_t(a)] == cells[3 * size_t(b)] && cells[3 * size_t(a) + 1] == cells[3 * size_t(b) + 1] &&
           cells[3 * size_t(a) + 2] == cells[3 * size_t(b) + 2];
  };
  std::vector<uint32_t> distance(n, 0);
  bool any = false;
  for (uint32_t v = 0; v < n; ++v) {
    size_t slot = hashOf(v) & (slots - 1);
    while (latest[slot] != kEmpty && !sameCell(latest[slot], v)) slot = (slot + 1) & (slots - 1);
    if (latest[slot] != kEmpty) {
      distance[v] = v - latest[slot];
      any = true;
    }
    latest[slot] = v;
  }
  if (!any) distance.clear();
  return distance;
}

// With copies (positions only, K = 3) it also tries COPIES (spec 9.1.8)
// with the snapping decision already taken, and keeps the smaller, the
// stream without on a tie: a mesh without copies pays nothing, and one whose
// copies cost more as flags than as residuals neither. *copies_used says
// which.
template <int K>
void writeSmaller(const Predictor& predictor, const std::vector<int32_t>& cells_by_id, const EdgeList& edges,
                  int order_decision, const VertexStreamOptions& options, std::vector<uint8_t>& out,
                  bool* copies_used = nullptr) {
  std::vector<int32_t> copy;
  const std::vector<int32_t>& cells = cellsByPlace<K>(predictor, cells_by_id, copy);
  const int classes = sizeClasses(options.min_cell, options.max_cell);
  const std::vector<uint32_t> no_copies;
  bool snapping = false;
  writeWithPredictor<K>(predictor, cells, false, order_decision, classes, no_copies, out);
  if (options.try_snapping && snapOpportunity<K>(cells_by_id, edges) >= kSnapOpportunityToTry) {
    std::vector<uint8_t> snapped;
    writeWithPredictor<K>(predictor, cells, true, order_decision, classes, no_copies, snapped);
    if (snapped.size() < out.size()) out.swap(snapped), snapping = true;
  }
  if (copies_used) *copies_used = false;
  if (!copies_used || !options.try_copies || K != 3) return;  // positions only
  const std::vector<uint32_t> distances = copyDistances(cells);
  if (distances.empty()) return;
  std::vector<uint8_t> copied;
  writeWithPredictor<K>(predictor, cells, snapping, order_decision, classes, distances, copied);
  if (copied.size() < out.size()) out.swap(copied), *copies_used = true;
}

// Every order the options allow, each through writeSmaller; the smallest
// stream is kept, the earlier on a tie. build(predictor, order) fills the
// predictor's tables.
template <typename Build>
void writeSmallest(const std::vector<int32_t>& cells, const EdgeList& edges, const VertexStreamOptions& options,
                   Build build, std::vector<uint8_t>& out, bool& copies_used) {
  assert(options.id_order || options.prediction_order);
  bool written = false;
  copies_used = false;
  for (VertexPredictionOrder order : {VertexPredictionOrder::kVertexIds, VertexPredictionOrder::kPredictionDegree}) {
    const bool prediction = order == VertexPredictionOrder::kPredictionDegree;
    if (prediction ? !options.prediction_order : !options.id_order) continue;
    Predictor predictor;
    build(predictor, order);
    std::vector<uint8_t> stream;
    bool copies = false;
    writeSmaller<3>(predictor, cells, edges, int(prediction), options, stream, &copies);
    if (!written || stream.size() < out.size()) out.swap(stream), copies_used = copies;
    written = true;
  }
}

// rc: positioned after the order decision, if any. what: "vertex stream"
// or an attribute stream's name, for messages.
// copies: the header's COPIES (spec 9.1.8), positions only.
template <int K>
Status readWithPredictor(const Predictor& predictor, RansDecoder& rc, RawBitReader& raw, uint32_t vertex_count,
                         int64_t min_cell, int64_t max_cell, const char* what, bool copies,
                         std::vector<int32_t>& cells) {
  Contexts<K> contexts(vertex_count, sizeClasses(min_cell, max_cell));
  SnapModels snap;
  CopyModels copy;
  uint32_t last_distance = 0;
  cells.resize(size_t(vertex_count) * K);
  const bool snapping = rc.bits(1) != 0;
  for (uint32_t v = 0; v < vertex_count; ++v) {  // v: a place; cells by place until the end
    Prediction p;
    predictor.predict<K>(v, cells.data(), p);
    int current_bits[K] = {};
    if (copies && v > 0 && copy.copy[p.rule].decode(rc)) {
      const bool same = last_distance != 0 && copy.same_distance.decode(rc);
      // At most 2^32 - 1: decodeGamma returns at most 2^32 - 2.
      const uint32_t distance = same ? last_distance : decodeGamma(rc, copy.distance) + 1;
      if (distance > v) {
        cells.clear();
        return Status::failure(Error::kCorruptStream,
                               std::string(what) + ": vertex " + std::to_string(predictor.vertexAt(v)) +
                                   " copies the vertex " + std::to_string(distance) + " places back, but only " +
                                   std::to_string(v) + " are decoded (spec 9.1.8)");
      }
      last_distance = distance;
      for (int d = 0; d < K; ++d) {
        const int64_t c = cells[K * size_t(v - distance) + d];
        cells[K * size_t(v) + d] = int32_t(c);
        contexts.record(v, d, uint64_t(c < p.cell[d] ? p.cell[d] - c : c - p.cell[d]));
      }
      if (rc.overrun()) break;
      continue;
    }
    int snapped = 0;
    for (int d = 0; d < K; ++d) {
      ResidualModel& m = contexts.model(p, d, current_bits);
      uint64_t magnitude = 0;
      int64_t c = p.cell[d];
      if (m.nonzero.decode(rc)) {
        int32_t values[kMaxSnapValues];
        const uint32_t count = snapping ? predictor.snapValues<K>(v, d, p.cell[d], cells.data(), values) : 0;
        if (count > 0 && snap.snap[p.rule][d][snapped].decode(rc)) {
          uint32_t rank = 0;
          while (rank + 1 < count && snap.rank[std::min<uint32_t>(rank, 3)].decode(rc)) ++rank;
          c = values[rank];
          magnitude = uint64_t(c < p.cell[d] ? p.cell[d] - c : c - p.cell[d]);
          snapped = 1;
        } else {
          bool negative = false;
          magnitude = m.decodeMagnitude(rc, raw, negative);  // < 2^32: c stays far inside int64
          c = negative ? c - int64_t(magnitude) : c + int64_t(magnitude);
        }
      }
      if (c < min_cell || c > max_cell) {
        cells.clear();
        return Status::failure(Error::kCorruptStream, std::string(what) + ": cell " + std::to_string(c) +
                                                          " of vertex " + std::to_string(predictor.vertexAt(v)) +
                                                          " component " + std::to_string(d) + " outside the grid");
      }
      cells[K * size_t(v) + d] = int32_t(c);
      current_bits[d] = contexts.record(v, d, magnitude);
    }
    // A truncated stream decodes zeros from here on; its end is rejected below.
    if (rc.overrun() || raw.overrun()) break;
  }
  if (!rc.finishedExactly() || !raw.finishedExactly()) {
    cells.clear();
    return Status::failure(Error::kCorruptStream,
                           std::string(what) + (rc.overrun() || raw.overrun()
                                                    ? ": truncated (read past the end)"
                                                    : ": bytes left after the last vertex, or a bad coder state"));
  }
  if (!predictor.inIdOrder()) {
    std::vector<int32_t> by_id(cells.size());
    for (uint32_t p = 0; p < vertex_count; ++p)
      for (int d = 0; d < K; ++d) by_id[K * size_t(predictor.vertexAt(p)) + d] = cells[K * size_t(p) + d];
    cells.swap(by_id);
  }
  return Status::success();
}

Status checkCellRange(int64_t min_cell, int64_t max_cell, uint32_t vertex_count) {
  if (min_cell < std::numeric_limits<int32_t>::min() || max_cell > std::numeric_limits<int32_t>::max() ||
      min_cell > max_cell || vertex_count == kNone)
    return Status::failure(Error::kInvalidArgument, "vertex stream: cell range outside int32");
  return Status::success();
}

}  // namespace

bool writePredictedCells(const std::vector<int32_t>& cells, const PredictorFaces& faces, const EdgeList& edges,
                         const VertexStreamOptions& options, std::vector<uint8_t>& out) {
  assert(cells.size() % 3 == 0 && cells.size() / 3 < kNone);
  bool copies = false;
  writeSmallest(cells, edges, options, [&](Predictor& predictor, VertexPredictionOrder order) {
    predictor.build(uint32_t(cells.size() / 3), faces, edges, order);
  }, out, copies);
  return copies;
}

Status readPredictedCells(const uint8_t* data, size_t size, uint32_t vertex_count, const PredictorFaces& faces,
                          const EdgeList& edges, int64_t min_cell, int64_t max_cell, bool copies,
                          std::vector<int32_t>& cells, const std::function<void()>& tables_built) {
  cells.clear();
  Status st = checkCellRange(min_cell, max_cell, vertex_count);
  if (!st.ok()) return st;
  RansAndRawParts parts;
  st = splitRansAndRawBits(data, size, "vertex stream", parts);
  if (!st.ok()) return st;
  RansDecoder rc(parts.rans, parts.rans_size);
  RawBitReader raw(parts.raw, parts.raw_size);
  // The first decision names the prediction order (spec 9.1.1).
  const VertexPredictionOrder order =
      rc.bits(1) ? VertexPredictionOrder::kPredictionDegree : VertexPredictionOrder::kVertexIds;
  Predictor predictor;
  predictor.build(vertex_count, faces, edges, order);
  if (tables_built) tables_built();
  return readWithPredictor<3>(predictor, rc, raw, vertex_count, min_cell, max_cell, "vertex stream", copies, cells);
}

void writePredictedComponents(const std::vector<int32_t>& cells, int components, const PredictorFaces& faces,
                              const EdgeList& edges, const VertexStreamOptions& options, std::vector<uint8_t>& out) {
  assert(components >= 1 && components <= kMaxComponents && cells.size() % components == 0);
  const uint32_t n = uint32_t(cells.size() / components);
  Predictor predictor;
  predictor.build(n, faces, edges, VertexPredictionOrder::kVertexIds);
  switch (components) {
    case 1: writeSmaller<1>(predictor, cells, edges, kNoOrderDecision, options, out); break;
    case 2: writeSmaller<2>(predictor, cells, edges, kNoOrderDecision, options, out); break;
    case 3: writeSmaller<3>(predictor, cells, edges, kNoOrderDecision, options, out); break;
    default: writeSmaller<4>(predictor, cells, edges, kNoOrderDecision, options, out); break;
  }
}

Status readPredictedComponents(const uint8_t* data, size_t size, uint32_t vertex_count, int components,
                               const PredictorFaces& faces, const EdgeList& edges, int64_t min_cell,
                               int64_t max_cell, const char* what, std::vector<int32_t>& cells) {
  cells.clear();
  Status st = checkCellRange(min_cell, max_cell, vertex_count);
  if (!st.ok()) return st;
  if (components < 1 || components > kMaxComponents)
    return Status::failure(Error::kInvalidArgument, "attribute: components must be 1..4");
  RansAndRawParts parts;
  st = splitRansAndRawBits(data, size, what, parts);
  if (!st.ok()) return st;
  RansDecoder rc(parts.rans, parts.rans_size);
  RawBitReader raw(parts.raw, parts.raw_size);
  Predictor predictor;
  predictor.build(vertex_count, faces, edges, VertexPredictionOrder::kVertexIds);
  switch (components) {
    case 1: return readWithPredictor<1>(predictor, rc, raw, vertex_count, min_cell, max_cell, what, false, cells);
    case 2: return readWithPredictor<2>(predictor, rc, raw, vertex_count, min_cell, max_cell, what, false, cells);
    case 3: return readWithPredictor<3>(predictor, rc, raw, vertex_count, min_cell, max_cell, what, false, cells);
    default: return readWithPredictor<4>(predictor, rc, raw, vertex_count, min_cell, max_cell, what, false, cells);
  }
}

void writeFloatVertices(const std::vector<float>& positions, std::vector<uint8_t>& out) {
  out.clear();
  ByteWriter w(out);
  for (float v : positions) w.f32(v);
}

Status readFloatVertices(const uint8_t* data, size_t size, uint32_t vertex_count, std::vector<float>& positions) {
  positions.clear();
  if (uint64_t(vertex_count) * 12 != size)
    return Status::failure(Error::kCorruptStream, "vertex stream: " + std::to_string(size) + " bytes for " +
                                                      std::to_string(vertex_count) + " float vertices (needs 12 each)");
  ByteReader r(data, size, "vertex stream");
  positions.resize(size_t(vertex_count) * 3);
  for (size_t i = 0; i < positions.size() && r.ok(); ++i) {
    positions[i] = r.f32();
    if (!std::isfinite(positions[i])) r.fail(Error::kCorruptStream, "non-finite coordinate");
  }
  if (!r.ok()) {
    positions.clear();
    return r.status();
  }
  return Status::success();
}

}  // namespace wfc

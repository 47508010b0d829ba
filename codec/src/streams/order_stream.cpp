#include "streams/order_stream.h"

#include <algorithm>
#include <string>

#include "common/rans_coder.h"

namespace wfc {
namespace {

constexpr uint32_t kNone = UINT32_MAX;

// Symbols of the choice (format-spec 11, its introduction): the canonical successor, one
// of the nearest unplaced neighbours of the previous item, one of the
// unplaced items at the sweep, or an explicit rank.
constexpr int kSuccessor = 0;
constexpr int kNearSlots = 6;    // symbols 1 .. 6
constexpr int kSweepSlots = 4;   // symbols 7 .. 10
constexpr int kEscape = 1 + kNearSlots + kSweepSlots;
constexpr int kChoices = kEscape + 1;
// At most this many unplaced neighbours (unused faces) of an item are
// looked at per step: bounded work per step whatever the degree.
constexpr uint32_t kScan = 32;

// Present items 0 .. n - 1 with rank (how many present below i) and select
// (the present item of rank r): a Fenwick tree.
class RankSet {
 public:
  explicit RankSet(uint32_t n) : tree_(size_t(n) + 1, 0), n_(n) {
    for (uint32_t i = 1; i <= n; ++i) {
      tree_[i] += 1;
      const uint32_t parent = i + (i & (0u - i));
      if (parent <= n) tree_[parent] += tree_[i];
    }
    for (top_ = 1; top_ * 2 <= n; top_ *= 2) {}
  }
  uint32_t rank(uint32_t i) const {  // present items below i (i <= n)
    uint32_t r = 0;
    for (; i > 0; i &= i - 1) r += tree_[i];
    return r;
  }
  uint32_t select(uint32_t r) const {  // r < present count
    uint32_t i = 0;
    for (uint32_t step = top_; step > 0; step >>= 1)
      if (i + step <= n_ && tree_[i + step] <= r) {
        i += step;
        r -= tree_[i];
      }
    return i;
  }
  void remove(uint32_t i) {
    for (uint32_t k = i + 1; k <= n_; k += k & (0u - k)) --tree_[k];
  }

 private:
  std::vector<uint32_t> tree_;
  uint32_t n_;
  uint32_t top_ = 1;
};

// A signed difference: its size class (0 for 0, else its bit length), the
// sign and the bits below the top one raw.
struct SignedModel {
  SymbolModel size_class{34};
  BitModel sign;

  void encode(RansEncoder& e, int64_t d) {
    const uint64_t m = uint64_t(d < 0 ? -d : d);
    int k = 0;
    while ((m >> k) != 0) ++k;
    size_class.encode(e, uint32_t(k));
    if (k == 0) return;
    sign.encode(e, d < 0);
    e.putWideBits(uint32_t(m) & uint32_t((uint64_t(1) << (k - 1)) - 1), k - 1);
  }
  int64_t decode(RansDecoder& d) {
    const int k = int(size_class.decode(d));
    if (k == 0) return 0;
    const bool negative = sign.decode(d) != 0;
    const int64_t m = int64_t((uint64_t(1) << (k - 1)) | d.wideBits(k - 1));
    return negative ? -m : m;
  }
};

// Compressed rows: items of each key, ascending.
struct Rows {
  std::vector<uint32_t> offsets, items;
  uint32_t begin(uint32_t k) const { return offsets[k]; }
  uint32_t end(uint32_t k) const { return offsets[k + 1]; }
};

Rows neighbourRows(uint32_t n, const EdgeList& edges) {
  Rows r;
  r.offsets.assign(size_t(n) + 1, 0);
  for (const Edge& e : edges) ++r.offsets[e.first + 1], ++r.offsets[e.second + 1];
  for (uint32_t v = 0; v < n; ++v) r.offsets[v + 1] += r.offsets[v];
  r.items.resize(r.offsets[n]);
  std::vector<uint32_t> fill(r.offsets.begin(), r.offsets.end() - 1);
  for (const Edge& e : edges) r.items[fill[e.first]++] = e.second, r.items[fill[e.second]++] = e.first;
  for (uint32_t v = 0; v < n; ++v) std::sort(r.items.begin() + r.offsets[v], r.items.begin() + r.offsets[v + 1]);
  return r;
}

// The faces of each vertex (each face once per distinct corner), ascending.
Rows faceRows(const CanonicalMesh& m) {
  Rows r;
  r.offsets.assign(size_t(m.vertex_count) + 1, 0);
  auto distinct = [&](uint64_t f, int j) {
    const uint32_t* t = m.triangles + 3 * f;
    return j == 0 || (j == 1 && t[1] != t[0]) || (j == 2 && t[2] != t[0] && t[2] != t[1]);
  };
  for (uint64_t f = 0; f < m.face_count; ++f)
    for (int j = 0; j < 3; ++j)
      if (distinct(f, j)) ++r.offsets[m.triangles[3 * f + j] + 1];
  for (uint32_t v = 0; v < m.vertex_count; ++v) r.offsets[v + 1] += r.offsets[v];
  r.items.resize(r.offsets[m.vertex_count]);
  std::vector<uint32_t> fill(r.offsets.begin(), r.offsets.end() - 1);
  for (uint64_t f = 0; f < m.face_count; ++f)
    for (int j = 0; j < 3; ++j)
      if (distinct(f, j)) r.items[fill[m.triangles[3 * f + j]]++] = uint32_t(f);
  return r;
}

double squaredDistance(const float* a, const double* b) {
  double s = 0;
  for (int d = 0; d < 3; ++d) s += (double(a[d]) - b[d]) * (double(a[d]) - b[d]);
  return s;
}

// The candidates of one step, in symbol order; kNone where a slot is empty.
struct Choices {
  uint32_t item[kEscape];
  void clear() { std::fill(item, item + kEscape, kNone); }
  int find(uint32_t x) const {
    for (int s = 0; s < kEscape; ++s)
      if (item[s] == x) return s;
    return kEscape;
  }
};

// The vertex order (format-spec 11.1): input vertex j is placed at step j.
class VertexWalk {
 public:
  explicit VertexWalk(const CanonicalMesh& m)
      : m_(m), nbrs_(neighbourRows(m.vertex_count, *m.edges)), placed_(m.vertex_count, 0),
        open_(m.vertex_count), cursor_(nbrs_.offsets.begin(), nbrs_.offsets.end() - 1), free_(m.vertex_count) {
    for (uint32_t v = 0; v < m.vertex_count; ++v) open_[v] = nbrs_.end(v) - nbrs_.begin(v);
    canonical_.reserve(m.vertex_count);
  }

  void choices(Choices& c) {
    c.clear();
    const uint32_t n = m_.vertex_count;
    const uint32_t prev = canonical_.empty() ? kNone : canonical_.back();
    const uint32_t successor = prev == kNone ? 0 : prev + 1;
    if (successor < n && !placed_[successor]) c.item[kSuccessor] = successor;
    if (prev != kNone) {
      // Nearest to where the last step points (to prev itself after one step).
      double target[3];
      const float* p = m_.positions + 3 * size_t(prev);
      const float* q = canonical_.size() >= 2 ? m_.positions + 3 * size_t(canonical_[canonical_.size() - 2]) : p;
      for (int d = 0; d < 3; ++d) target[d] = 2.0 * double(p[d]) - double(q[d]);
      nearest(prev, target, c.item + 1, kNearSlots);
    }
    // The sweep: the oldest placed vertex with unplaced neighbours.
    while (sweep_ < canonical_.size() && open_[canonical_[sweep_]] == 0) ++sweep_;
    if (sweep_ < canonical_.size()) firstOpen(canonical_[sweep_], c.item + 1 + kNearSlots, kSweepSlots);
  }

  // The explicit choice: the rank of v among unplaced vertices, relative to
  // the rank of the previous vertex's successor.
  int64_t escapeOf(uint32_t v) const { return int64_t(free_.rank(v)) - int64_t(escapeBase()); }
  // kNone when the difference lands outside the unplaced vertices.
  uint32_t escapeTarget(int64_t difference) const {
    const int64_t r = int64_t(escapeBase()) + difference;
    if (r < 0 || r >= int64_t(m_.vertex_count - canonical_.size())) return kNone;
    return free_.select(uint32_t(r));
  }

  void place(uint32_t v) {
    placed_[v] = 1;
    free_.remove(v);
    canonical_.push_back(v);
    for (uint32_t k = nbrs_.begin(v); k < nbrs_.end(v); ++k) --open_[nbrs_.items[k]];
  }
  bool placed(uint32_t v) const { return placed_[v] != 0; }
  // The canonical vertex of each input index.
  const std::vector<uint32_t>& canonical() const { return canonical_; }

 private:
  uint32_t escapeBase() const { return canonical_.empty() ? 0 : free_.rank(canonical_.back() + 1); }

  // Skips placed neighbours at the front of v's row (each once).
  void advanceCursor(uint32_t v) {
    while (cursor_[v] < nbrs_.end(v) && placed_[nbrs_.items[cursor_[v]]]) ++cursor_[v];
  }

  // Up to slots unplaced neighbours of v, nearest to target first (ties by
  // index), from the first kScan unplaced ones.
  void nearest(uint32_t v, const double* target, uint32_t* out, int slots) {
    advanceCursor(v);
    std::pair<double, uint32_t> found[kScan];
    uint32_t count = 0;
    for (uint32_t k = cursor_[v]; k < nbrs_.end(v) && count < kScan; ++k) {
      const uint32_t u = nbrs_.items[k];
      if (!placed_[u]) found[count++] = {squaredDistance(m_.positions + 3 * size_t(u), target), u};
    }
    const uint32_t keep = std::min<uint32_t>(count, uint32_t(slots));
    std::partial_sort(found, found + keep, found + count);
    for (uint32_t i = 0; i < keep; ++i) out[i] = found[i].second;
  }

  void firstOpen(uint32_t v, uint32_t* out, int slots) {
    advanceCursor(v);
    int count = 0;
    for (uint32_t k = cursor_[v]; k < nbrs_.end(v) && count < slots; ++k)
      if (!placed_[nbrs_.items[k]]) out[count++] = nbrs_.items[k];
  }

  const CanonicalMesh& m_;
  Rows nbrs_;
  std::vector<uint8_t> placed_;
  std::vector<uint32_t> open_;    // unplaced neighbours per vertex
  std::vector<uint32_t> cursor_;  // per vertex: no unplaced neighbour before it in its row
  RankSet free_;
  std::vector<uint32_t> canonical_;
  size_t sweep_ = 0;
};

// The face order (format-spec 11.2): input face k is placed at step k.
class FaceWalk {
 public:
  FaceWalk(const CanonicalMesh& m, const std::vector<uint32_t>& input_of_vertex,
           const std::vector<uint32_t>& vertex_of_input)
      : m_(m), input_of_(input_of_vertex), vertex_of_input_(vertex_of_input), faces_(faceRows(m)),
        used_(m.face_count, 0), open_(m.vertex_count), cursor_(faces_.offsets.begin(), faces_.offsets.end() - 1),
        free_(uint32_t(m.face_count)) {
    for (uint32_t v = 0; v < m.vertex_count; ++v) open_[v] = faces_.end(v) - faces_.begin(v);
  }

  void choices(Choices& c) {
    c.clear();
    const uint64_t successor = prev_ == kNone ? 0 : uint64_t(prev_) + 1;
    if (successor < m_.face_count && !used_[successor]) c.item[kSuccessor] = uint32_t(successor);
    if (prev_ != kNone) {
      // Across the previous face's edges, from its first input corner on.
      const uint32_t* t = m_.triangles + 3 * size_t(prev_);
      int count = 0;
      for (int j = 0; j < 3 && count < kNearSlots; ++j) {
        const uint32_t a = t[(prev_rotation_ + j) % 3], b = t[(prev_rotation_ + j + 1) % 3];
        if (a != b) count += facesOnEdge(a, b, c.item + 1 + count, kNearSlots - count);
      }
    }
    // The sweep: the vertex of smallest input index that has unused faces.
    while (sweep_ < vertex_of_input_.size() && open_[vertex_of_input_[sweep_]] == 0) ++sweep_;
    if (sweep_ < vertex_of_input_.size()) firstOpen(vertex_of_input_[sweep_], c.item + 1 + kNearSlots, kSweepSlots);
  }

  int64_t escapeOf(uint32_t f) const { return int64_t(free_.rank(f)) - int64_t(escapeBase()); }
  uint32_t escapeTarget(int64_t difference) const {
    const int64_t r = int64_t(escapeBase()) + difference;
    if (r < 0 || r >= int64_t(m_.face_count - placed_)) return kNone;
    return free_.select(uint32_t(r));
  }

  // The rotation that puts the corner of smallest input index first: the
  // rotation symbol is the input's rotation relative to it.
  uint32_t predictedRotation(uint32_t f) const {
    const uint32_t* t = m_.triangles + 3 * size_t(f);
    uint32_t best = 0;
    for (uint32_t j = 1; j < 3; ++j)
      if (input_of_[t[j]] < input_of_[t[best]]) best = j;
    return best;
  }

  void place(uint32_t f, uint32_t rotation) {
    used_[f] = 1;
    free_.remove(f);
    ++placed_;
    const uint32_t* t = m_.triangles + 3 * size_t(f);
    --open_[t[0]];
    if (t[1] != t[0]) --open_[t[1]];
    if (t[2] != t[0] && t[2] != t[1]) --open_[t[2]];
    prev_ = f;
    prev_rotation_ = rotation;
  }

 private:
  uint32_t escapeBase() const { return prev_ == kNone ? 0 : free_.rank(prev_ + 1); }

  void advanceCursor(uint32_t v) {
    while (cursor_[v] < faces_.end(v) && used_[faces_.items[cursor_[v]]]) ++cursor_[v];
  }

  // Unused faces holding both a and b (from the first kScan unused faces of
  // a), ascending; at most slots. Returns how many.
  int facesOnEdge(uint32_t a, uint32_t b, uint32_t* out, int slots) {
    advanceCursor(a);
    int count = 0;
    uint32_t looked = 0;
    for (uint32_t k = cursor_[a]; k < faces_.end(a) && count < slots && looked < kScan; ++k) {
      const uint32_t f = faces_.items[k];
      if (used_[f]) continue;
      ++looked;
      const uint32_t* t = m_.triangles + 3 * size_t(f);
      if (t[0] == b || t[1] == b || t[2] == b) out[count++] = f;
    }
    return count;
  }

  void firstOpen(uint32_t v, uint32_t* out, int slots) {
    advanceCursor(v);
    int count = 0;
    for (uint32_t k = cursor_[v]; k < faces_.end(v) && count < slots; ++k)
      if (!used_[faces_.items[k]]) out[count++] = faces_.items[k];
  }

  const CanonicalMesh& m_;
  const std::vector<uint32_t>& input_of_;
  const std::vector<uint32_t>& vertex_of_input_;
  Rows faces_;
  std::vector<uint8_t> used_;
  std::vector<uint32_t> open_;    // unused faces per vertex
  std::vector<uint32_t> cursor_;  // per vertex: no unused face before it in its row
  RankSet free_;
  uint64_t placed_ = 0;
  uint32_t prev_ = kNone, prev_rotation_ = 0;
  size_t sweep_ = 0;
};

// The models (format-spec 11.3): the choice in the context of the previous
// choice, the escape's difference, the rotation in the context of the
// previous rotation symbol.
struct OrderModels {
  OrderModels() {
    for (SymbolModel& m : vertex_choice) m.reset(kChoices);
    for (SymbolModel& m : face_choice) m.reset(kChoices);
    for (SymbolModel& m : rotation) m.reset(3);
  }
  SymbolModel vertex_choice[kChoices + 1];
  SymbolModel face_choice[kChoices + 1];
  SignedModel vertex_escape, face_escape;
  SymbolModel rotation[3];
};

}  // namespace

void writeOrder(const CanonicalMesh& mesh, const std::vector<uint32_t>& vertex_of_canonical,
                const std::vector<uint64_t>& face_codes, std::vector<uint8_t>& out) {
  out.clear();
  if (mesh.vertex_count == 0 && mesh.face_count == 0) return;  // nothing to order: an empty stream
  RansEncoder e;
  OrderModels models;
  const uint32_t n = mesh.vertex_count;
  std::vector<uint32_t> canonical_of_input(n);
  for (uint32_t c = 0; c < n; ++c) canonical_of_input[vertex_of_canonical[c]] = c;
  VertexWalk vertices(mesh);
  Choices choices;
  int context = kChoices;
  for (uint32_t j = 0; j < n; ++j) {
    const uint32_t v = canonical_of_input[j];
    vertices.choices(choices);
    const int symbol = choices.find(v);
    models.vertex_choice[context].encode(e, uint32_t(symbol));
    if (symbol == kEscape) models.vertex_escape.encode(e, vertices.escapeOf(v));
    vertices.place(v);
    context = symbol;
  }
  FaceWalk faces(mesh, vertex_of_canonical, canonical_of_input);
  context = kChoices;
  uint32_t rotation_context = 0;
  for (uint64_t code : face_codes) {
    const uint32_t f = uint32_t(code / 3), rotation = uint32_t(code % 3);
    faces.choices(choices);
    const int symbol = choices.find(f);
    models.face_choice[context].encode(e, uint32_t(symbol));
    if (symbol == kEscape) models.face_escape.encode(e, faces.escapeOf(f));
    const uint32_t relative = (rotation + 3 - faces.predictedRotation(f)) % 3;
    models.rotation[rotation_context].encode(e, relative);
    faces.place(f, rotation);
    context = symbol;
    rotation_context = relative;
  }
  e.finish(out);
}

Status readOrder(const uint8_t* data, size_t size, const CanonicalMesh& mesh,
                 std::vector<uint32_t>& vertex_of_canonical, std::vector<uint64_t>& face_codes) {
  vertex_of_canonical.clear();
  face_codes.clear();
  auto corrupt = [&](const std::string& why) {
    vertex_of_canonical.clear();
    face_codes.clear();
    return Status::failure(Error::kCorruptStream, "order stream: " + why);
  };
  if (mesh.vertex_count == 0 && mesh.face_count == 0)
    return size == 0 ? Status::success() : corrupt("bytes for an empty mesh");
  RansDecoder d(data, size);
  OrderModels models;
  const uint32_t n = mesh.vertex_count;
  VertexWalk vertices(mesh);
  Choices choices;
  int context = kChoices;
  for (uint32_t j = 0; j < n; ++j) {
    vertices.choices(choices);
    const int symbol = int(models.vertex_choice[context].decode(d));
    const uint32_t v = symbol == kEscape ? vertices.escapeTarget(models.vertex_escape.decode(d)) : choices.item[symbol];
    if (d.overrun()) return corrupt("its bytes end before its last symbol");
    if (v == kNone) return corrupt("vertex " + std::to_string(j) + " names no unplaced vertex");
    vertices.place(v);
    context = symbol;
  }
  const std::vector<uint32_t>& canonical_of_input = vertices.canonical();
  vertex_of_canonical.resize(n);
  for (uint32_t j = 0; j < n; ++j) vertex_of_canonical[canonical_of_input[j]] = j;
  FaceWalk faces(mesh, vertex_of_canonical, canonical_of_input);
  context = kChoices;
  uint32_t rotation_context = 0;
  face_codes.reserve(mesh.face_count);
  for (uint64_t k = 0; k < mesh.face_count; ++k) {
    faces.choices(choices);
    const int symbol = int(models.face_choice[context].decode(d));
    const uint32_t f = symbol == kEscape ? faces.escapeTarget(models.face_escape.decode(d)) : choices.item[symbol];
    if (d.overrun()) return corrupt("its bytes end before its last symbol");
    if (f == kNone) return corrupt("face " + std::to_string(k) + " names no unused face");
    const uint32_t relative = models.rotation[rotation_context].decode(d);
    const uint32_t rotation = (faces.predictedRotation(f) + relative) % 3;
    face_codes.push_back(3 * uint64_t(f) + rotation);
    faces.place(f, rotation);
    context = symbol;
    rotation_context = relative;
  }
  if (!d.finishedExactly()) return corrupt("bytes left over, or a bad coder state");
  return Status::success();
}

}  // namespace wfc

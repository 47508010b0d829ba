#include "streams/edge_stream.h"

#include <algorithm>
#include <string>

#include "common/rans_coder.h"
#include "common/uninitialized_vector.h"

namespace wfc {
namespace {

// Models (format-spec 10.3), all starting at probability 1/2.
constexpr uint32_t kEarlierContexts = 8;   // earlier-neighbour count of the new vertex, capped
constexpr uint32_t kStepContexts = 3;      // chain step, capped
constexpr uint32_t kRankPositions = 4;
// A chain step looks at no more than this many neighbours of the chain's
// end (format-spec 10.2): bounded work per edge whatever the graph.
constexpr uint32_t kChainScan = 32;

enum Side { kLeft = 0, kRight = 1 };

// A vertex's later-neighbour count, per earlier count: 0 .. kLaterEscape - 1
// directly, larger counts as kLaterEscape and a gamma of the excess.
constexpr uint32_t kLaterEscape = 15;

struct FrontModels {
  FrontModels() {
    for (SymbolModel& model : later) model.reset(kLaterEscape + 1);
  }
  SymbolModel later[kEarlierContexts];
  GammaModel later_excess;
  BitModel more[2][2][2][kStepContexts];  // [side][end is the focus][end just filled][step]
  BitModel rank[2][kRankPositions];       // [side][position]
  BitModel extra[4];
  GammaModel extra_gap;
};

inline uint32_t capped(uint32_t v, uint32_t count) { return v < count ? v : count - 1; }

// The graph as the decoder knows it while it creates vertex after vertex
// (format-spec 10.1): each vertex's earlier neighbours (ascending), its
// later neighbours so far (ascending, in a slot range sized by its later
// count when it was created) and how many later neighbours it still awaits.
// Encoder and decoder both run it, so their chain candidates agree.
class Front {
 public:
  // The header's counts (checked against the caller's memory budget before
  // decoding) size every array once; the arrays fill as vertices are
  // created.
  Front(uint32_t vertex_count, uint32_t edge_count) : edge_count_(edge_count) {
    earlier_offsets_.reserve(size_t(vertex_count) + 1);
    earlier_offsets_.push_back(0);
    earlier_.reserve(edge_count);
    later_slots_.reserve(edge_count);
    state_.reserve(vertex_count);
  }

  uint32_t open(uint32_t x) const { return state_[x].open; }
  bool chosen(uint32_t x, uint32_t v) const { return state_[x].chosen == v; }
  // x becomes an earlier neighbour of the vertex v being created.
  void choose(uint32_t x, uint32_t v) {
    state_[x].chosen = v;
    --state_[x].open;
  }

  // The open, not yet chosen neighbours of end inside the window (f, v), in
  // the side's order (left: descending, right: ascending), from at most
  // kChainScan neighbours looked at. Returns how many (<= kChainScan).
  uint32_t candidates(Side side, uint32_t end, uint32_t f, uint32_t v, uint32_t* out) const {
    uint32_t count = 0, looked = 0;
    auto consider = [&](uint32_t x) {
      ++looked;
      const VertexState& s = state_[x];
      if (s.open > 0 && s.chosen != v) out[count++] = x;
    };
    const uint32_t* e_begin = earlier_.data() + earlier_offsets_[end];
    const uint32_t* e_end = earlier_.data() + earlier_offsets_[end + 1];
    const VertexState& e = state_[end];
    const uint32_t* l_begin = later_slots_.data() + e.later_begin;
    const uint32_t* l_end = l_begin + e.later_size;
    // Earlier neighbours above f: they lie in (f, end). The lists are short
    // and ascending: a scan from the top finds the window's start.
    const uint32_t* e_window = e_end;
    while (e_window != e_begin && e_window[-1] > f) --e_window;
    if (side == kLeft) {
      for (const uint32_t* p = l_end; p != l_begin && looked < kChainScan;) consider(*--p);
      for (const uint32_t* p = e_end; p != e_window && looked < kChainScan;) consider(*--p);
    } else {
      for (const uint32_t* p = e_window; p != e_end && looked < kChainScan; ++p) consider(*p);
      for (const uint32_t* p = l_begin; p != l_end && looked < kChainScan; ++p) consider(*p);
    }
    return count;
  }

  // Records v with its earlier neighbours (any order; sorted here) and the
  // number of later neighbours it will have. False when the slots would
  // exceed the edge count (only a corrupt stream asks for that).
  bool create(uint32_t v, uint32_t* earlier_begin, uint32_t* earlier_end, uint32_t later_count) {
    if (later_count > edge_count_ - slots_used_) return false;
    // Insertion sort: a vertex has a few earlier neighbours, almost in order.
    // (With none, earlier_begin may be null: no pointer arithmetic on it.)
    if (earlier_end - earlier_begin > 1)
      for (uint32_t* p = earlier_begin + 1; p < earlier_end; ++p)
        for (uint32_t* q = p; q != earlier_begin && q[-1] > q[0]; --q) std::swap(q[-1], q[0]);
    for (uint32_t* p = earlier_begin; p != earlier_end; ++p) {
      VertexState& x = state_[*p];
      later_slots_[x.later_begin + x.later_size++] = v;
      earlier_.push_back(*p);
    }
    earlier_offsets_.push_back(uint32_t(earlier_.size()));
    state_.push_back(VertexState{uint32_t(slots_used_), 0, later_count, UINT32_MAX});
    slots_used_ += later_count;
    later_slots_.resize(slots_used_);
    return true;
  }

  size_t edgesCreated() const { return earlier_.size(); }
  const std::vector<uint32_t>& earlierLists() const { return earlier_; }
  const std::vector<uint32_t>& earlierOffsets() const { return earlier_offsets_; }

 private:
  // What a chain step reads of a vertex, together.
  struct VertexState {
    uint32_t later_begin;  // its later neighbours' slots in later_slots_
    uint32_t later_size;   // how many of them are created
    uint32_t open;         // later neighbours still to come
    uint32_t chosen;       // the vertex whose earlier neighbour it was made last
  };
  std::vector<uint32_t> earlier_offsets_;
  std::vector<uint32_t> earlier_;
  UninitializedVector<uint32_t> later_slots_;  // each slot written when its vertex is created
  std::vector<VertexState> state_;
  size_t slots_used_ = 0;
  const size_t edge_count_;
};

// The model of "the chain goes on" (format-spec 10.2), one place for the
// writer and the reader: [side][end is the focus][end just filled][step].
BitModel& moreModel(FrontModels& m, const Front& front, Side side, uint32_t end, uint32_t f, uint32_t step) {
  return m.more[side][end == f][front.open(end) == 0][capped(step, kStepContexts)];
}

// Earlier neighbours per vertex of a known graph: lists[offsets[v] .. offsets[v+1]) ascending.
struct EarlierNeighbours {
  std::vector<uint32_t> offsets;
  std::vector<uint32_t> lists;
  std::vector<uint32_t> degree;
};

EarlierNeighbours earlierNeighbours(uint32_t n, const EdgeList& edges) {
  EarlierNeighbours b;
  b.offsets.assign(size_t(n) + 1, 0);
  b.degree.assign(n, 0);
  for (const auto& e : edges) {
    ++b.offsets[e.second + 1];
    ++b.degree[e.first];
    ++b.degree[e.second];
  }
  for (uint32_t v = 0; v < n; ++v) b.offsets[v + 1] += b.offsets[v];
  b.lists.resize(edges.size());
  std::vector<uint32_t> fill(b.offsets.begin(), b.offsets.end() - 1);
  for (const auto& e : edges) b.lists[fill[e.second]++] = e.first;  // edges sorted: ascending per vertex
  return b;
}

}  // namespace

Status writeFrontEdges(uint32_t n, const EdgeList& edges, std::vector<uint8_t>& out) {
  out.clear();
  if (n == 0) return Status::success();  // no vertex, no byte
  const EarlierNeighbours b = earlierNeighbours(n, edges);
  auto notTraversal = [](uint32_t v) {
    return Status::failure(Error::kInvalidArgument,
                           "edge stream: vertex " + std::to_string(v) + " is not in breadth-first traversal order");
  };
  FrontModels m;
  RansEncoder rc;
  Front front(n, uint32_t(edges.size()));
  std::vector<uint32_t> in_list(n, UINT32_MAX);  // in_list[x] == v: x is an earlier neighbour of v
  std::vector<uint32_t> chain;
  uint32_t cand[kChainScan];

  // Creates v: codes its earlier neighbours (chains, extras; format-spec
  // 10.2) when it has a parent f, then its later neighbour count.
  auto createVertex = [&](uint32_t v, bool has_parent, uint32_t f) -> bool {
    const uint32_t* list = b.lists.data() + b.offsets[v];
    const uint32_t count = b.offsets[v + 1] - b.offsets[v];
    chain.clear();
    if (has_parent) {
      for (uint32_t k = 0; k < count; ++k) in_list[list[k]] = v;
      chain.push_back(f);
      front.choose(f, v);
      for (Side side : {kLeft, kRight}) {
        uint32_t end = f;
        for (uint32_t step = 0;; ++step) {
          const uint32_t c = front.candidates(side, end, f, v, cand);
          if (c == 0) break;
          uint32_t r = 0;
          while (r < c && in_list[cand[r]] != v) ++r;
          moreModel(m, front, side, end, f, step).encode(rc, r < c);
          if (r == c) break;
          encodeUnary(rc, m.rank[side], kRankPositions, r, c - 1);
          end = cand[r];
          front.choose(end, v);
          chain.push_back(end);
        }
      }
      // The rest, top down, as gaps below v.
      const uint32_t extras = count - uint32_t(chain.size());
      encodeUnary(rc, m.extra, 4, extras, v - f - uint32_t(chain.size()));
      uint32_t above = v;
      for (uint32_t k = count; k-- > 0;) {
        const uint32_t x = list[k];
        if (front.chosen(x, v)) continue;
        encodeGamma(rc, m.extra_gap, above - 1 - x);
        above = x;
        front.choose(x, v);
        chain.push_back(x);
      }
    }
    const uint32_t later = b.degree[v] - count;
    SymbolModel& later_model = m.later[capped(count, kEarlierContexts)];
    later_model.encode(rc, std::min(later, kLaterEscape));
    if (later >= kLaterEscape) encodeGamma(rc, m.later_excess, later - kLaterEscape);
    return front.create(v, chain.data(), chain.data() + chain.size(), later);
  };

  uint32_t created = 0;
  for (uint32_t f = 0; f < n; ++f) {
    if (f == created) {  // a new component's first vertex has no earlier neighbour
      if (b.offsets[f] != b.offsets[f + 1]) return notTraversal(f);
      if (!createVertex(created++, false, 0)) return notTraversal(f);
    }
    // Every neighbour of f not created yet is a child of f (format-spec 10.1).
    const uint32_t children = front.open(f);
    if (children > n - created) return notTraversal(f);
    for (uint32_t j = 0; j < children; ++j) {
      const uint32_t v = created + j;
      if (b.offsets[v] == b.offsets[v + 1] || b.lists[b.offsets[v]] != f) return notTraversal(v);
      if (!createVertex(v, true, f)) return notTraversal(v);
    }
    created += children;
  }
  if (created != n || front.edgesCreated() != edges.size()) return notTraversal(created);
  rc.finish(out);
  return Status::success();
}

Status readFrontEdges(const uint8_t* data, size_t size, uint32_t n, uint32_t edge_count,
                      EdgeList& edges) {
  edges.clear();
  auto corrupt = [&](const std::string& why) {
    edges.clear();
    return Status::failure(Error::kCorruptStream, "edge stream: " + why);
  };
  if (n == 0) {
    if (size != 0 || edge_count != 0) return corrupt("bytes or edges without vertices");
    return Status::success();
  }
  FrontModels m;
  RansDecoder rc(data, size);
  Front front(n, edge_count);
  std::vector<uint32_t> chain;
  uint32_t cand[kChainScan];

  // Mirrors writeFrontEdges' createVertex; false on what no encoder writes.
  auto createVertex = [&](uint32_t v, bool has_parent, uint32_t f) -> bool {
    chain.clear();
    if (has_parent) {
      chain.push_back(f);
      front.choose(f, v);
      for (Side side : {kLeft, kRight}) {
        uint32_t end = f;
        for (uint32_t step = 0;; ++step) {
          const uint32_t c = front.candidates(side, end, f, v, cand);
          if (c == 0) break;
          if (moreModel(m, front, side, end, f, step).decode(rc) == 0) break;
          end = cand[decodeUnary(rc, m.rank[side], kRankPositions, c - 1)];
          front.choose(end, v);
          chain.push_back(end);
          if (chain.size() > edge_count) return false;
        }
      }
      const uint32_t extras = decodeUnary(rc, m.extra, 4, v - f - uint32_t(chain.size()));
      if (chain.size() + extras > edge_count - front.edgesCreated()) return false;
      uint64_t above = v;
      for (uint32_t k = 0; k < extras; ++k) {
        const uint64_t gap = decodeGamma(rc, m.extra_gap);
        if (gap + 1 >= above - f) return false;  // must stay above f
        above -= gap + 1;
        const uint32_t x = uint32_t(above);
        if (front.chosen(x, v) || front.open(x) == 0) return false;
        front.choose(x, v);
        chain.push_back(x);
      }
    }
    if (chain.size() > edge_count - front.edgesCreated()) return false;
    uint64_t later = m.later[capped(uint32_t(chain.size()), kEarlierContexts)].decode(rc);
    if (later == kLaterEscape) later += decodeGamma(rc, m.later_excess);
    if (later > n - 1 - v) return false;  // more later neighbours than vertices after v
    return front.create(v, chain.data(), chain.data() + chain.size(), uint32_t(later));
  };

  uint32_t created = 0;
  for (uint32_t f = 0; f < n; ++f) {
    if (rc.overrun()) return corrupt("ends early");
    if (f == created && !createVertex(created++, false, 0))
      return corrupt("vertex " + std::to_string(f) + " has more later neighbours than the edge count allows");
    const uint32_t children = front.open(f);
    if (children > n - created)
      return corrupt("vertex " + std::to_string(f) + " expects " + std::to_string(children) +
                     " new neighbours, only " + std::to_string(n - created) + " vertices are left");
    for (uint32_t j = 0; j < children; ++j) {
      if (rc.overrun()) return corrupt("ends early");
      if (!createVertex(created + j, true, f))
        return corrupt("neighbours of vertex " + std::to_string(created + j) + " are inconsistent");
    }
    created += children;
  }
  if (rc.overrun()) return corrupt("ends early");
  if (!rc.finishedExactly()) return corrupt("bytes left over after the last vertex");
  if (front.edgesCreated() != edge_count)
    return corrupt(std::to_string(front.edgesCreated()) + " edges, header says " + std::to_string(edge_count));
  // The edges in the order the vertices created them: by b, then a (each
  // vertex's earlier neighbours are kept sorted), the edge list's order.
  const std::vector<uint32_t>& lists = front.earlierLists();
  const std::vector<uint32_t>& offsets = front.earlierOffsets();
  edges.resize(lists.size());
  for (uint32_t v = 0; v < n; ++v)
    for (uint32_t k = offsets[v]; k < offsets[v + 1]; ++k) edges[k] = {lists[k], v};
  return Status::success();
}

}  // namespace wfc

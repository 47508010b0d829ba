// The default reconstruction: constraint propagation (format-spec 6.4).
//
// need[e] is the number of faces edge e is taken to have: 2, the closed
// manifold prior, unless the encoder listed e's true count in the hint
// stream (edge_faces empty: no edge listed). Two facts and one prior drive it:
//   - every face is a candidate, so an edge whose live candidates number at
//     most need[e] keeps them all; an edge with need[e] accepted faces
//     rejects its other candidates;
//   - the faces around a manifold vertex form one cycle through all its
//     neighbours (its link): a candidate that would close the accepted link
//     early is rejected, one that closes a link covering every neighbour is
//     accepted (prior). The link of a valence-3 vertex is the classic case:
//     once its three faces are in, the false triangle on its neighbours
//     would close their links early.
// When nothing follows any more, the lowest pending candidate is decided by
// one bit from the hint stream (the encoder knows the truth), and the
// propagation goes on. Where a prior is wrong (an unlisted border edge beside
// a triangular hole, an unlisted non-manifold edge or vertex) the encoder's
// corrections repair it.
//
// Speed: phase 1 settles, in one pass over the candidates, everything on an
// edge with at most need[e] candidates (nearly the whole of a real mesh),
// reading the per-edge candidate counts the listing took (edge_share). Only
// the rest enters the queue, with indexes and live counters built for its
// edges and vertices alone: on a mesh that phase 1 settles whole, no
// per-edge array is written at all. Phase 2 works on slots (the queue's
// edges and vertices numbered densely) and keeps each queue vertex's link as
// its candidates are accepted, so an application of the link rule reads only
// the paths formed since the last one instead of every candidate at the
// vertex (on a non-manifold mesh, where nearly every vertex is in the queue,
// rebuilding the link took two thirds of the decode).
//
// Memory: phase 2's state is counted (format-spec 13) before any of it is
// allocated, from the marks phase 2's indexes start from, and every array of
// it is allocated once at its size: the queue is a ring of one place per
// queue item (each is queued at most once at a time), the noted paths are
// reserved to their bound (one per link edge that joins two paths: fewer
// than deg(v) at v). A state past the caller's memory is limit_exceeded.
#include <algorithm>

#include "reconstruction/reconstruction.h"

namespace wfc {
namespace {

enum : uint8_t { kPending = 0, kAccepted = 1, kRejected = 2 };

// Links wider than this are left to the edge rule and to decisions; real
// meshes rarely exceed a dozen neighbours, and the bound keeps work per
// vertex small and the scratch arrays on the stack.
constexpr uint32_t kMaxLinkDegree = 64;
constexpr uint32_t kNone = UINT32_MAX;
// Slot-map values of a queue edge or vertex before it has its slot: found
// (counted), then listed. Only the queue's own items are compared with them
// (the other edges at queue vertices get their slots while these are in the
// map, and are never an edge of a pending candidate).
constexpr uint32_t kFound = kNone - 1, kListed = kNone - 2;

class Propagation {
 public:
  // state: the caller's output array, used as the candidates' state.
  Propagation(const EdgeGraph& g, const std::vector<Candidate>& cands, const std::vector<uint32_t>& share,
              const std::vector<uint32_t>& need, std::vector<uint8_t>& state, uint64_t max_work, uint64_t max_bytes)
      : g_(g), cands_(cands), share_(share), need_(need), state_(state), work_left_(max_work), max_bytes_(max_bytes) {}

  enum Outcome { kDone, kOutOfWork, kOutOfMemory };

  // kOutOfWork: the link rule ran out of work; kOutOfMemory: phase 2's
  // state would take more than max_bytes (hostile input, both).
  Outcome run(DecisionSource& decisions) {
    settleEasyCandidates();
    if (pending_.empty()) return kDone;
    findQueueItems();
    if (phase2Bytes() > max_bytes_) return kOutOfMemory;
    buildQueueIndexes();
    // Slots follow ids, so this is 6.4.4's order: edges, then vertices,
    // ascending.
    for (uint32_t slot = 0; slot < hard_edge_count_; ++slot) push(edgeItem(slot));
    for (uint32_t slot = 0; slot < hard_vertex_count_; ++slot) push(vertexItem(slot));
    uint32_t next = 0;  // a pending_ rank: ascending candidate ids
    for (;;) {
      while (queue_size_ != 0) {
        const uint32_t item = queue_[queue_head_];
        if (++queue_head_ == queue_.size()) queue_head_ = 0;
        --queue_size_;
        queued_[item] = 0;
        if (item < hard_edge_count_) edgeRule(item);
        else vertexRule(item - hard_edge_count_);
        if (out_of_work_) return kOutOfWork;
      }
      while (next < pending_.size() && hard_state_[next] != kPending) ++next;
      if (next == pending_.size()) break;
      if (decisions.isFace(pending_[next])) accept(next);
      else reject(next);
    }
    return kDone;
  }

  // Format-spec 13: the bytes phase 2 holds, from the counts findQueueItems
  // took (P pending candidates, H_E queue edges, H_V queue vertices, S edge
  // slots, D the noted paths' bound) and C, the candidates: per pending
  // candidate its rank in pending_ (with room for doubling, 8), slots (24),
  // state (1) and places in the queue edges' lists (12); per queue edge its
  // list's offset, fill position, live count, need, queued flag and queue
  // place (4 + 4 + 4 + 4 + 1 + 4), its id (4); per queue vertex its id,
  // degree, candidate and pending counts, noted-path head (4 each), inert
  // and queued flags (1 each) and queue place (4); per edge slot its face
  // count (4) and two path ends (16); 12 per noted path; one bit per
  // candidate (the marks of those at a queue vertex); the offsets' last 4.
  uint64_t phase2Bytes() const {
    return 45 * uint64_t(pending_.size()) + 25 * uint64_t(hard_edge_count_) + 26 * uint64_t(hard_vertex_count_) +
           20 * uint64_t(edge_slot_count_) + 12 * note_bound_ + 8 * uint64_t(at_queue_.size()) + 4;
  }

  // The state array becomes the accepted flags, in place.
  void finish() {
    for (uint8_t& s : state_) s = s == kAccepted;
  }

 private:
  // A pending candidate's edges and vertices by slot (phase 2's indexes).
  struct HardCandidate {
    uint32_t edge_slot[3], vertex_slot[3];
  };

  // Phase 1 (6.4.1): share[e] = candidates on e. A candidate with an edge
  // where share <= need is accepted; the others (every edge over its need)
  // stay pending for phase 2.
  void settleEasyCandidates() {
    const size_t n = cands_.size();
    state_.resize(n);
    // Without listed edges every need is 2: the common case, kept free of
    // the need_ lookups.
    if (need_.empty()) settle(n, [](uint32_t) { return 2u; });
    else settle(n, [this](uint32_t e) { return need_[e]; });
  }

  template <class Need>
  void settle(size_t n, Need need) {
    const uint32_t* share = share_.data();
    for (uint32_t t = 0; t < uint32_t(n); ++t) {
      const Candidate& c = cands_[t];
      if (share[c.e[0]] <= need(c.e[0]) || share[c.e[1]] <= need(c.e[1]) || share[c.e[2]] <= need(c.e[2])) {
        state_[t] = kAccepted;
      } else {
        state_[t] = kPending;
        pending_.push_back(t);
      }
    }
  }

  uint32_t needOf(uint32_t e) const { return need_.empty() ? 2 : need_[e]; }

  // Phase 2's items, counted before its state is allocated (phase2Bytes):
  // the queue's edges and vertices, those of the pending candidates, marked
  // kFound in the slot maps (of E and V entries, within B of format-spec
  // 13); the candidates at a queue vertex, marked in at_queue_; and every
  // other edge at a queue vertex, with its slot after the queue's edges (its
  // accepted faces are the link degree of its far end, 6.4.3).
  void findQueueItems() {
    edge_slot_.assign(g_.edge_count, kNone);
    vertex_slot_.assign(g_.vertex_count, kNone);
    for (uint32_t t : pending_)
      for (int k = 0; k < 3; ++k) {
        uint32_t& edge = edge_slot_[cands_[t].e[k]];
        if (edge == kNone) edge = kFound, ++hard_edge_count_;
        const uint32_t v = cands_[t].v[k];
        if (vertex_slot_[v] == kNone) {
          vertex_slot_[v] = kFound;
          ++hard_vertex_count_;
          // v's noted paths: one per link edge joining two of its paths,
          // over at most deg(v) neighbours (none past kMaxLinkDegree).
          if (g_.degree[v] <= kMaxLinkDegree) note_bound_ += g_.degree[v] - 1;
        }
      }
    at_queue_.assign((cands_.size() + 63) / 64, 0);
    uint32_t edge_slots = hard_edge_count_;
    for (uint32_t t = 0; t < uint32_t(cands_.size()); ++t) {
      const Candidate& c = cands_[t];
      // kNone has every bit set: the AND is kNone only when no vertex is
      // marked (one test instead of three branches, on every candidate).
      if ((vertex_slot_[c.v[0]] & vertex_slot_[c.v[1]] & vertex_slot_[c.v[2]]) == kNone) continue;
      at_queue_[t / 64] |= uint64_t(1) << (t % 64);
      for (int k = 0; k < 3; ++k) {
        if (vertex_slot_[c.v[k]] == kNone) continue;
        for (int i : kEdgesAtCorner[k])
          if (edge_slot_[c.e[i]] == kNone) edge_slot_[c.e[i]] = edge_slots++;
      }
    }
    edge_slot_count_ = edge_slots;
  }

  // f(t) for each candidate t at a queue vertex, ascending.
  template <class F>
  void forEachAtQueueVertex(F f) const {
    for (size_t w = 0; w < at_queue_.size(); ++w)
      for (uint64_t bits = at_queue_[w]; bits != 0; bits &= bits - 1)
        f(uint32_t(64 * w + size_t(__builtin_ctzll(bits))));
  }

  // Phase 2 indexes, for the pending candidates only: their edges (each with
  // its pending candidates) and their vertices (each with its link, 6.4.3).
  void buildQueueIndexes() {
    indexQueueItems();
    indexHardCandidates();
    buildLinks();
    // Live counts of the queue's edges: after phase 1 each of an edge's
    // candidates is accepted or pending.
    alive_.resize(hard_edge_count_);
    edge_need_.resize(hard_edge_count_);
    for (uint32_t slot = 0; slot < hard_edge_count_; ++slot) {
      alive_[slot] = share_[hard_edges_[slot]];
      edge_need_[slot] = needOf(hard_edges_[slot]);
    }
    queued_.assign(size_t(hard_edge_count_) + hard_vertex_count_, 0);
    queue_.resize(queued_.size());
  }

  // The queue's edges and vertices, each numbered by a slot in id order.
  void indexQueueItems() {
    hard_edges_.reserve(hard_edge_count_);
    hard_vertices_.reserve(hard_vertex_count_);
    for (uint32_t t : pending_)
      for (int k = 0; k < 3; ++k) {
        uint32_t& edge = edge_slot_[cands_[t].e[k]];
        if (edge == kFound) edge = kListed, hard_edges_.push_back(cands_[t].e[k]);
        uint32_t& vertex = vertex_slot_[cands_[t].v[k]];
        if (vertex == kFound) vertex = kListed, hard_vertices_.push_back(cands_[t].v[k]);
      }
    // Process in id order (normative), and number the slots to match.
    std::sort(hard_edges_.begin(), hard_edges_.end());
    std::sort(hard_vertices_.begin(), hard_vertices_.end());
    for (uint32_t i = 0; i < hard_edge_count_; ++i) edge_slot_[hard_edges_[i]] = i;
    for (uint32_t i = 0; i < hard_vertex_count_; ++i) vertex_slot_[hard_vertices_[i]] = i;
  }

  // The pending candidates by slots, each queue edge's list of them
  // (ascending, for the edge rule) and each queue vertex's pending count.
  void indexHardCandidates() {
    hard_.resize(pending_.size());
    hard_state_.assign(pending_.size(), kPending);
    pending_at_vertex_.assign(hard_vertex_count_, 0);
    edge_offsets_.assign(hard_edge_count_ + 1, 0);
    for (uint32_t rank = 0; rank < pending_.size(); ++rank) {
      const Candidate& c = cands_[pending_[rank]];
      for (int k = 0; k < 3; ++k) {
        hard_[rank].edge_slot[k] = edge_slot_[c.e[k]];
        hard_[rank].vertex_slot[k] = vertex_slot_[c.v[k]];
        ++edge_offsets_[hard_[rank].edge_slot[k] + 1];
        ++pending_at_vertex_[hard_[rank].vertex_slot[k]];
      }
    }
    for (uint32_t i = 0; i < hard_edge_count_; ++i) edge_offsets_[i + 1] += edge_offsets_[i];
    edge_ranks_.resize(edge_offsets_.back());
    std::vector<uint32_t> fill(edge_offsets_.begin(), edge_offsets_.end() - 1);
    for (uint32_t rank = 0; rank < pending_.size(); ++rank)
      for (uint32_t slot : hard_[rank].edge_slot) edge_ranks_[fill[slot]++] = rank;
  }

  // The links of the queue's vertices as phase 1 left them, built by adding
  // the accepted candidates one by one, as phase 2 adds the ones it accepts.
  // A vertex the rule can never act on (6.4.3's skip conditions: a degree
  // over 64, a listed edge) is marked inert from the start and gets no link.
  void buildLinks() {
    candidates_at_vertex_.assign(hard_vertex_count_, 0);
    vertex_degree_.resize(hard_vertex_count_);
    link_inert_.resize(hard_vertex_count_);
    for (uint32_t slot = 0; slot < hard_vertex_count_; ++slot) {
      vertex_degree_[slot] = g_.degree[hard_vertices_[slot]];
      link_inert_[slot] = vertex_degree_[slot] > kMaxLinkDegree;
    }
    forEachAtQueueVertex([this](uint32_t t) {
      const Candidate& c = cands_[t];
      for (int k = 0; k < 3; ++k) {
        const uint32_t slot = vertex_slot_[c.v[k]];
        if (slot == kNone) continue;
        ++candidates_at_vertex_[slot];
        if (!need_.empty())
          for (int i : kEdgesAtCorner[k])
            if (need_[c.e[i]] != 2) link_inert_[slot] = 1;
      }
    });
    faces_.assign(edge_slot_count_, 0);
    path_ends_.resize(2 * size_t(edge_slot_count_));
    noted_head_.assign(hard_vertex_count_, kNone);
    noted_paths_.reserve(note_bound_);
    forEachAtQueueVertex([this](uint32_t t) {
      if (state_[t] != kAccepted) return;
      const Candidate& c = cands_[t];
      uint32_t edge_slot[3], vertex_slot[3];
      for (int k = 0; k < 3; ++k) {
        edge_slot[k] = edge_slot_[c.e[k]];
        vertex_slot[k] = vertex_slot_[c.v[k]];
      }
      addFace(edge_slot, vertex_slot);
    });
  }

  // Queue items: edge slots, then hard_edge_count_ + vertex slots. Slots
  // ascend with ids, so the queue's order is 6.4.4's.
  static uint32_t edgeItem(uint32_t edge_slot) { return edge_slot; }
  uint32_t vertexItem(uint32_t vertex_slot) const { return hard_edge_count_ + vertex_slot; }

  // A ring of one place per item: an item is queued at most once at a time.
  void push(uint32_t item) {
    if (queued_[item]) return;
    queued_[item] = 1;
    size_t tail = queue_head_ + queue_size_;
    if (tail >= queue_.size()) tail -= queue_.size();
    queue_[tail] = item;
    ++queue_size_;
  }

  void touch(const HardCandidate& h) {
    for (uint32_t slot : h.edge_slot) push(edgeItem(slot));
    for (uint32_t slot : h.vertex_slot) {
      --pending_at_vertex_[slot];
      push(vertexItem(slot));
    }
  }

  // Phase 2's reads go to the dense copy by rank; the caller's array gets
  // each decision as it is made, so that it is the same whether or not the
  // run completes.
  void decide(uint32_t rank, uint8_t state) {
    hard_state_[rank] = state;
    state_[pending_[rank]] = state;
  }

  // Only pending candidates are decided here (by pending_ rank).
  void accept(uint32_t rank) {
    decide(rank, kAccepted);
    addFace(hard_[rank].edge_slot, hard_[rank].vertex_slot);
    touch(hard_[rank]);
  }

  void reject(uint32_t rank) {
    decide(rank, kRejected);
    for (uint32_t slot : hard_[rank].edge_slot) --alive_[slot];
    touch(hard_[rank]);
  }

  // An accepted candidate, by the slots of its edges and vertices (kNone
  // off the queue's vertices and the edges at them): a link edge at each of
  // its queue vertices, read against the face counts before it, then one
  // face more on each counted edge.
  void addFace(const uint32_t edge_slot[3], const uint32_t vertex_slot[3]) {
    for (int k = 0; k < 3; ++k)
      if (vertex_slot[k] != kNone && !link_inert_[vertex_slot[k]]) addLinkEdge(vertex_slot[k], edge_slot, k);
    for (int k = 0; k < 3; ++k)
      if (edge_slot[k] != kNone) ++faces_[edge_slot[k]];
  }

  // 6.4.2: an edge with need faces rejects the rest; one whose live
  // candidates number at most its need keeps them all.
  void edgeRule(uint32_t slot) {
    const uint32_t need = edge_need_[slot];
    if (faces_[slot] < need && alive_[slot] > need) return;
    const bool closed = faces_[slot] >= need;
    for (uint32_t k = edge_offsets_[slot]; k < edge_offsets_[slot + 1]; ++k) {
      const uint32_t rank = edge_ranks_[k];
      if (hard_state_[rank] != kPending) continue;
      if (closed)
        reject(rank);
      else
        accept(rank);
    }
  }

  // The link of a queue vertex v (6.4.3) is kept up to date as its
  // candidates are accepted, instead of being rebuilt from all candidates at
  // v on every application of the rule. A neighbour x of v is named by the
  // edge v-x seen from v: the link end endOf(slot of v-x, side), side 1 when
  // v is the edge's larger vertex. x's link degree is the accepted faces on
  // v-x, so only the ends of paths carry data: the other end of their path
  // and the path's vertex count (a neighbour of no link edge is its own path
  // of one).
  struct PathEnd {
    uint32_t other_end, size;
  };
  static uint32_t endOf(uint32_t edge_slot, uint32_t side) { return 2 * edge_slot + side; }
  static uint32_t edgeSlotOfEnd(uint32_t end) { return end / 2; }

  // The two edges at corner k of a candidate (e[0] = {v0,v1}, e[1] = {v1,v2},
  // e[2] = {v0,v2}), and the side of each on which corner k lies.
  static constexpr int kEdgesAtCorner[3][2] = {{0, 2}, {0, 1}, {1, 2}};
  static constexpr uint32_t kSideAtCorner[3][2] = {{0, 0}, {1, 0}, {1, 1}};

  static void linkEndsAt(const uint32_t edge_slot[3], int k, uint32_t ends[2]) {
    for (int i = 0; i < 2; ++i) ends[i] = endOf(edge_slot[kEdgesAtCorner[k][i]], kSideAtCorner[k][i]);
  }

  // The link edge {x, y} of an accepted candidate (v, x, y), v its corner k:
  // it joins the paths ending at x and y. v turns inert where 6.4.3 would
  // skip it from now on: x or y gets a third link edge (faces > 2 on its
  // edge; the count only grows), or x and y end one path, which the edge
  // closes into a cycle (link edges are never removed, and a cycle grows
  // only by a third edge at one of its vertices).
  void addLinkEdge(uint32_t vertex_slot, const uint32_t edge_slot[3], int k) {
    uint32_t ends[2];
    linkEndsAt(edge_slot, k, ends);
    PathEnd far[2];
    for (int i = 0; i < 2; ++i) {
      const uint32_t degree = faces_[edgeSlotOfEnd(ends[i])];
      if (degree >= 2) {
        link_inert_[vertex_slot] = 1;
        return;
      }
      far[i] = degree == 0 ? PathEnd{ends[i], 1} : path_ends_[ends[i]];
    }
    if (far[0].other_end == ends[1]) {
      link_inert_[vertex_slot] = 1;
      return;
    }
    const uint32_t size = far[0].size + far[1].size;
    path_ends_[far[0].other_end] = {far[1].other_end, size};
    path_ends_[far[1].other_end] = {far[0].other_end, size};
    notePath(vertex_slot, far[0].other_end, far[1].other_end);
  }

  // A path of v's link just formed, by its ends: the rule's next application
  // at v looks for its closer. A noted path that has since grown or closed
  // never ends at both again, and is dropped then.
  void notePath(uint32_t vertex_slot, uint32_t a, uint32_t b) {
    noted_paths_.push_back({a, b, noted_head_[vertex_slot]});
    noted_head_[vertex_slot] = uint32_t(noted_paths_.size() - 1);
  }

  struct PathCloser {
    uint32_t rank, path_size;
  };

  // The closers of v's link, read before any is decided (6.4.3 computes L
  // once; deciding one changes only its own path): for each noted path that
  // still is one, with ends x and y, the pending candidate (v, x, y) if there
  // is one, on both their edges. Ascending (by rank, which is by id), each
  // with its path's vertex count; v's noted paths are consumed. A path has
  // at most one closer and v at most d / 2 paths of two or more vertices.
  uint32_t takePathClosers(uint32_t vertex_slot, PathCloser* out) {
    uint32_t count = 0;
    for (uint32_t i = noted_head_[vertex_slot]; i != kNone; i = noted_paths_[i].next) {
      const uint32_t a = noted_paths_[i].end_a, b = noted_paths_[i].end_b;
      if (faces_[edgeSlotOfEnd(a)] != 1 || faces_[edgeSlotOfEnd(b)] != 1 || path_ends_[a].other_end != b) continue;
      const uint32_t rank = pendingOnBoth(edgeSlotOfEnd(a), edgeSlotOfEnd(b));
      if (rank != kNone) out[count++] = {rank, path_ends_[a].size};
    }
    noted_head_[vertex_slot] = kNone;
    std::sort(out, out + count, [](const PathCloser& p, const PathCloser& q) { return p.rank < q.rank; });
    return count;
  }

  // The pending candidate on edge slots a and b (two edges at one vertex:
  // at most one candidate has both), or kNone. Beyond the queue's edges no
  // candidate is pending (phase 1 accepted all).
  uint32_t pendingOnBoth(uint32_t a, uint32_t b) const {
    if (a >= hard_edge_count_) return kNone;
    for (uint32_t k = edge_offsets_[a]; k < edge_offsets_[a + 1]; ++k) {
      const uint32_t rank = edge_ranks_[k];
      const uint32_t* slots = hard_[rank].edge_slot;
      if ((slots[0] == b || slots[1] == b || slots[2] == b) && hard_state_[rank] == kPending) return rank;
    }
    return kNone;
  }

  // 6.4.3: the link rule at the vertex of a queue vertex slot.
  void vertexRule(uint32_t slot) {
    if (pending_at_vertex_[slot] == 0) return;
    const uint32_t d = vertex_degree_[slot];
    if (d > kMaxLinkDegree) return;
    // Spec 13's charge: up to d steps per candidate at v, twice (a linear
    // neighbour search's cost over a link rebuilt on each application; the
    // link kept here costs far less, the charge stays).
    const uint64_t steps = 2 * uint64_t(candidates_at_vertex_[slot]) * (d + 1);
    if (steps > work_left_) {
      out_of_work_ = true;
      return;
    }
    work_left_ -= steps;
    if (link_inert_[slot]) return;
    PathCloser closers[kMaxLinkDegree / 2];
    const uint32_t count = takePathClosers(slot, closers);
    for (uint32_t i = 0; i < count; ++i) {
      // The closer would close its path x ... y into a cycle around v.
      if (closers[i].path_size < d)
        reject(closers[i].rank);
      else
        accept(closers[i].rank);
    }
  }

  const EdgeGraph& g_;
  const std::vector<Candidate>& cands_;
  const std::vector<uint32_t>& share_;  // candidates per edge id
  const std::vector<uint32_t>& need_;
  std::vector<uint8_t>& state_;
  std::vector<uint32_t> pending_;  // phase-2 candidates, ascending: their ids by rank
  std::vector<HardCandidate> hard_;  // per rank
  std::vector<uint8_t> hard_state_;  // per rank: state_[pending_[rank]]
  // Edge slots: first the queue's edges (hard_edge_count_ of them, by id),
  // then the other edges at queue vertices. hard_edges_: the queue edges' ids.
  std::vector<uint32_t> hard_edges_, edge_slot_;
  uint32_t hard_edge_count_ = 0, edge_slot_count_ = 0;
  std::vector<uint32_t> hard_vertices_, vertex_slot_;  // queue vertices by slot (ascending ids), and back
  uint32_t hard_vertex_count_ = 0;
  std::vector<uint64_t> at_queue_;  // per candidate, a bit: at a queue vertex
  std::vector<uint32_t> faces_;  // per edge slot: accepted faces
  // Per queue edge slot: live candidates, need, and its pending candidates'
  // ranks (edge_ranks_ from edge_offsets_[slot]).
  std::vector<uint32_t> alive_, edge_need_, edge_offsets_, edge_ranks_;
  // Per queue vertex slot: its degree, its candidates in any state (spec
  // 13's charge), its pending ones, and whether the link rule can no longer
  // act there.
  std::vector<uint32_t> vertex_degree_, candidates_at_vertex_, pending_at_vertex_;
  std::vector<uint8_t> link_inert_;
  std::vector<PathEnd> path_ends_;  // per link end (endOf): valid at a path's ends
  // Per queue vertex slot, the head of its list of paths noted since its
  // rule last ran (entries never reclaimed: at most one per link edge that
  // joins two paths, so fewer than deg(v) at v, note_bound_ in all).
  struct NotedPath {
    uint32_t end_a, end_b, next;
  };
  std::vector<NotedPath> noted_paths_;
  std::vector<uint32_t> noted_head_;
  uint64_t note_bound_ = 0;
  std::vector<uint8_t> queued_;  // per queue item
  std::vector<uint32_t> queue_;  // a ring: queue_size_ items from queue_head_
  size_t queue_head_ = 0, queue_size_ = 0;
  uint64_t work_left_;
  bool out_of_work_ = false;
  uint64_t max_bytes_;
};

}  // namespace

Status reconstructPropagate(const EdgeGraph& graph, const std::vector<Candidate>& candidates,
                            const std::vector<uint32_t>& edge_share, const std::vector<uint32_t>& edge_faces,
                            DecisionSource& decisions, std::vector<uint8_t>& accepted, uint64_t max_work,
                            uint64_t max_bytes) {
  Propagation p(graph, candidates, edge_share, edge_faces, accepted, max_work, max_bytes);
  switch (p.run(decisions)) {
    case Propagation::kDone:
      break;
    case Propagation::kOutOfWork:
      return Status::failure(Error::kLimitExceeded, "the link rule takes more than " + std::to_string(max_work) +
                                                        " steps (decode limit)");
    case Propagation::kOutOfMemory:
      return Status::failure(Error::kLimitExceeded,
                             "propagation: phase 2's state takes " + std::to_string(p.phase2Bytes()) +
                                 " bytes, more than the " + std::to_string(max_bytes) +
                                 " that DecodeLimits::max_memory_bytes leaves after B + 40 C (spec 13)");
  }
  p.finish();
  return Status::success();
}

}  // namespace wfc

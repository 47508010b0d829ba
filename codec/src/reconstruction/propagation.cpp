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
// per-edge array is written at all.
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

class Propagation {
 public:
  // state: the caller's output array, used as the candidates' state.
  Propagation(const EdgeGraph& g, const std::vector<Candidate>& cands, const std::vector<uint32_t>& share,
              const std::vector<uint32_t>& need, std::vector<uint8_t>& state, uint64_t max_work)
      : g_(g), cands_(cands), share_(share), need_(need), state_(state), work_left_(max_work) {}

  // False when the link rule ran out of work (hostile input).
  bool run(DecisionSource& decisions) {
    settleEasyCandidates();
    if (pending_.empty()) return true;
    buildQueueIndexes();
    for (uint32_t e : hard_edges_) push(e);
    for (uint32_t v : hard_vertices_) push(g_.edge_count + v);
    size_t next = 0;  // into pending_, ascending candidate ids
    for (;;) {
      while (head_ < queue_.size()) {
        uint32_t item = queue_[head_++];
        queued_[slotOf(item)] = 0;
        if (item < g_.edge_count) edgeRule(item);
        else vertexRule(item - g_.edge_count);
        if (out_of_work_) return false;
      }
      while (next < pending_.size() && state_[pending_[next]] != kPending) ++next;
      if (next == pending_.size()) break;
      uint32_t t = pending_[next];
      if (decisions.isFace(t)) accept(t);
      else reject(t);
    }
    return true;
  }

  // The state array becomes the accepted flags, in place.
  void finish() {
    for (uint8_t& s : state_) s = s == kAccepted;
  }

 private:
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

  // Accepted faces on edge e. An edge of no pending candidate (no slot)
  // had all its candidates accepted by phase 1.
  uint32_t facesOn(uint32_t e) const {
    const uint32_t slot = edge_slot_[e];
    return slot == kNone ? share_[e] : faces_[slot];
  }

  // Phase 2 indexes, for the pending candidates only: their edges (each with
  // its pending candidates) and their vertices (each with every candidate on
  // it, accepted ones too, for the link rule).
  void buildQueueIndexes() {
    std::vector<uint32_t> edge_slot(g_.edge_count, kNone), vertex_slot(g_.vertex_count, kNone);
    for (uint32_t t : pending_)
      for (int k = 0; k < 3; ++k) {
        if (edge_slot[cands_[t].e[k]] == kNone) {
          edge_slot[cands_[t].e[k]] = uint32_t(hard_edges_.size());
          hard_edges_.push_back(cands_[t].e[k]);
        }
        if (vertex_slot[cands_[t].v[k]] == kNone) {
          vertex_slot[cands_[t].v[k]] = uint32_t(hard_vertices_.size());
          hard_vertices_.push_back(cands_[t].v[k]);
        }
      }
    // Process in id order (normative), and renumber the slots to match.
    std::sort(hard_edges_.begin(), hard_edges_.end());
    std::sort(hard_vertices_.begin(), hard_vertices_.end());
    for (uint32_t i = 0; i < hard_edges_.size(); ++i) edge_slot[hard_edges_[i]] = i;
    for (uint32_t i = 0; i < hard_vertices_.size(); ++i) vertex_slot[hard_vertices_[i]] = i;
    edge_slot_ = std::move(edge_slot);
    vertex_slot_ = std::move(vertex_slot);

    edge_offsets_.assign(hard_edges_.size() + 1, 0);
    for (uint32_t t : pending_)
      for (uint32_t e : cands_[t].e) ++edge_offsets_[edge_slot_[e] + 1];
    for (size_t i = 0; i < hard_edges_.size(); ++i) edge_offsets_[i + 1] += edge_offsets_[i];
    edge_cands_.resize(edge_offsets_.back());
    std::vector<uint32_t> fill(edge_offsets_.begin(), edge_offsets_.end() - 1);
    for (uint32_t t : pending_)
      for (uint32_t e : cands_[t].e) edge_cands_[fill[edge_slot_[e]]++] = t;

    vertex_offsets_.assign(hard_vertices_.size() + 1, 0);
    for (const Candidate& c : cands_)
      for (uint32_t v : c.v)
        if (vertex_slot_[v] != kNone) ++vertex_offsets_[vertex_slot_[v] + 1];
    for (size_t i = 0; i < hard_vertices_.size(); ++i) vertex_offsets_[i + 1] += vertex_offsets_[i];
    vertex_cands_.resize(vertex_offsets_.back());
    fill.assign(vertex_offsets_.begin(), vertex_offsets_.end() - 1);
    for (uint32_t t = 0; t < uint32_t(cands_.size()); ++t)
      for (uint32_t v : cands_[t].v)
        if (vertex_slot_[v] != kNone) vertex_cands_[fill[vertex_slot_[v]]++] = t;
    // Live and accepted counts of the queue's edges: after phase 1 each of
    // an edge's candidates is accepted or pending, and the pending ones are
    // the edge's list above.
    alive_.resize(hard_edges_.size());
    faces_.resize(hard_edges_.size());
    for (size_t i = 0; i < hard_edges_.size(); ++i) {
      alive_[i] = share_[hard_edges_[i]];
      faces_[i] = alive_[i] - (edge_offsets_[i + 1] - edge_offsets_[i]);
    }
    pending_at_vertex_.assign(hard_vertices_.size(), 0);
    link_dead_.assign(hard_vertices_.size(), 0);
    local_of_.assign(g_.vertex_count, 0);
    for (uint32_t t : pending_)
      for (uint32_t v : cands_[t].v) ++pending_at_vertex_[vertex_slot_[v]];
    queued_.assign(hard_edges_.size() + hard_vertices_.size(), 0);
  }

  // Queue items: edge ids, and edge_count + vertex ids.
  uint32_t slotOf(uint32_t item) const {
    return item < g_.edge_count ? edge_slot_[item] : uint32_t(hard_edges_.size()) + vertex_slot_[item - g_.edge_count];
  }

  void push(uint32_t item) {
    uint32_t slot = slotOf(item);
    if (queued_[slot]) return;
    queued_[slot] = 1;
    queue_.push_back(item);
    // Reclaim the consumed prefix so the queue stays as small as its items.
    if (head_ > 4096 && head_ * 2 > queue_.size()) {
      queue_.erase(queue_.begin(), queue_.begin() + long(head_));
      head_ = 0;
    }
  }

  void touch(uint32_t t) {
    const Candidate& c = cands_[t];
    for (uint32_t e : c.e) push(e);
    for (uint32_t v : c.v) {
      --pending_at_vertex_[vertex_slot_[v]];
      push(g_.edge_count + v);
    }
  }

  // Only pending candidates are decided here, and all their edges have slots.
  void accept(uint32_t t) {
    state_[t] = kAccepted;
    for (uint32_t e : cands_[t].e) ++faces_[edge_slot_[e]];
    touch(t);
  }

  void reject(uint32_t t) {
    state_[t] = kRejected;
    for (uint32_t e : cands_[t].e) --alive_[edge_slot_[e]];
    touch(t);
  }

  // 6.4.2: an edge with need faces rejects the rest; one whose live
  // candidates number at most its need keeps them all.
  void edgeRule(uint32_t e) {
    const uint32_t need = needOf(e);
    const uint32_t slot = edge_slot_[e];
    if (faces_[slot] < need && alive_[slot] > need) return;
    const bool closed = faces_[slot] >= need;
    for (uint32_t k = edge_offsets_[slot]; k < edge_offsets_[slot + 1]; ++k) {
      uint32_t t = edge_cands_[k];
      if (state_[t] != kPending) continue;
      if (closed)
        reject(t);
      else
        accept(t);
    }
  }

  // 6.4.3: the link rule at vertex v.
  void vertexRule(uint32_t v) {
    const uint32_t slot = vertex_slot_[v];
    if (pending_at_vertex_[slot] == 0) return;
    const uint32_t d = g_.degree[v];
    if (d > kMaxLinkDegree) return;
    const uint32_t begin = vertex_offsets_[slot], end = vertex_offsets_[slot + 1];
    // Spec 13's charge: up to d steps per candidate at v, twice (a linear
    // neighbour search's cost; the lookup below is cheaper, the charge stays).
    const uint64_t steps = 2 * uint64_t(end - begin) * (d + 1);
    if (steps > work_left_) {
      out_of_work_ = true;
      return;
    }
    work_left_ -= steps;
    // Every way out below that leaves v's candidates alone stays so for the
    // rest of the run (a need, accepted faces only growing, a closed cycle
    // of the link staying closed): v is marked and its candidates are not
    // scanned again. The steps are charged all the same (spec 13 counts
    // them per application).
    if (link_dead_[slot]) return;
    // The rule acts only on a pending candidate whose edges v-x and v-y each
    // carry one accepted face (x and y are path ends of the link): without
    // one, the scan below would change nothing.
    bool can_close = false;
    for (uint32_t k = begin; k < end && !can_close; ++k) {
      const uint32_t t = vertex_cands_[k];
      if (state_[t] != kPending) continue;
      uint32_t x, y, e_vx, e_vy;
      otherTwo(cands_[t], v, x, y, e_vx, e_vy);
      can_close = facesOn(e_vx) == 1 && facesOn(e_vy) == 1;
    }
    if (!can_close) return;
    auto leave = [&] { link_dead_[slot] = 1; };
    // v's neighbours as they appear in its candidates, each with its link
    // degree (accepted faces on edge v-x) and link partners.
    uint32_t link_degree[kMaxLinkDegree], partner[kMaxLinkDegree][2];
    uint32_t seen = 0;
    // x's index among them: local_of_ remembers it under this call's stamp,
    // so a lookup is one load, not a search of the neighbours seen (a
    // non-manifold CAD vertex has dozens).
    if (++stamp_ == kStampLimit) {
      std::fill(local_of_.begin(), local_of_.end(), 0);
      stamp_ = 1;
    }
    const uint32_t stamp_base = stamp_ * kMaxLinkDegree;
    auto local = [&](uint32_t x) {
      const uint32_t known = local_of_[x];
      if (known >= stamp_base) return known - stamp_base;
      local_of_[x] = stamp_base + seen;
      link_degree[seen] = 0;
      return seen++;
    };
    for (uint32_t k = begin; k < end; ++k) {
      const Candidate& c = cands_[vertex_cands_[k]];
      uint32_t x, y, e_vx, e_vy;
      otherTwo(c, v, x, y, e_vx, e_vy);
      // A border or non-manifold edge at v: its link is no single cycle.
      if (needOf(e_vx) != 2 || needOf(e_vy) != 2 || facesOn(e_vx) > 2 || facesOn(e_vy) > 2) return leave();
      uint32_t sx = local(x), sy = local(y);
      if (state_[vertex_cands_[k]] == kAccepted) {
        partner[sx][link_degree[sx]++] = sy;
        partner[sy][link_degree[sy]++] = sx;
      }
    }
    // Label the link's paths and count their vertices; a closed cycle means
    // the accepted link is complete or v is no manifold vertex: leave it.
    uint32_t path_of[kMaxLinkDegree], path_size[kMaxLinkDegree];
    uint32_t paths = 0;
    for (uint32_t i = 0; i < seen; ++i) path_of[i] = kNone;
    for (uint32_t i = 0; i < seen; ++i) {
      if (link_degree[i] == 2 || path_of[i] != kNone) continue;
      uint32_t id = paths++, size = 0, previous = kNone, at = i;
      while (at != kNone) {
        path_of[at] = id;
        ++size;
        uint32_t next = kNone;
        for (uint32_t j = 0; j < link_degree[at]; ++j)
          if (partner[at][j] != previous && path_of[partner[at][j]] == kNone) next = partner[at][j];
        previous = at;
        at = next;
      }
      path_size[id] = size;
    }
    for (uint32_t i = 0; i < seen; ++i)
      if (path_of[i] == kNone) return leave();
    for (uint32_t k = begin; k < end; ++k) {
      uint32_t t = vertex_cands_[k];
      if (state_[t] != kPending) continue;
      uint32_t x, y, e_vx, e_vy;
      otherTwo(cands_[t], v, x, y, e_vx, e_vy);
      uint32_t sx = local(x), sy = local(y);
      if (link_degree[sx] != 1 || link_degree[sy] != 1 || path_of[sx] != path_of[sy]) continue;
      // t would close the path x ... y into a cycle around v.
      if (path_size[path_of[sx]] < d)
        reject(t);
      else
        accept(t);
    }
  }

  static void otherTwo(const Candidate& c, uint32_t v, uint32_t& x, uint32_t& y, uint32_t& e_vx, uint32_t& e_vy) {
    // e[0] = {v0,v1}, e[1] = {v1,v2}, e[2] = {v0,v2}.
    if (c.v[0] == v) x = c.v[1], y = c.v[2], e_vx = c.e[0], e_vy = c.e[2];
    else if (c.v[1] == v) x = c.v[0], y = c.v[2], e_vx = c.e[0], e_vy = c.e[1];
    else x = c.v[0], y = c.v[1], e_vx = c.e[2], e_vy = c.e[1];
  }

  const EdgeGraph& g_;
  const std::vector<Candidate>& cands_;
  const std::vector<uint32_t>& share_;  // candidates per edge id
  const std::vector<uint32_t>& need_;
  std::vector<uint8_t>& state_;
  std::vector<uint32_t> alive_, faces_;  // per queue edge slot: live candidates, accepted faces
  std::vector<uint32_t> pending_;  // phase-2 candidates, ascending
  std::vector<uint32_t> hard_edges_, hard_vertices_, edge_slot_, vertex_slot_;
  std::vector<uint32_t> edge_offsets_, edge_cands_, vertex_offsets_, vertex_cands_, pending_at_vertex_;
  std::vector<uint8_t> queued_;
  std::vector<uint8_t> link_dead_;  // per queue vertex slot: the link rule can no longer act there
  // vertexRule's neighbour indexes: per vertex id stamp * kMaxLinkDegree +
  // index, valid when written under the current stamp (sized with the queue
  // indexes, which phase 2 alone builds).
  static constexpr uint32_t kStampLimit = UINT32_MAX / kMaxLinkDegree;
  std::vector<uint32_t> local_of_;
  uint32_t stamp_ = 0;
  std::vector<uint32_t> queue_;
  size_t head_ = 0;
  uint64_t work_left_;
  bool out_of_work_ = false;
};

}  // namespace

Status reconstructPropagate(const EdgeGraph& graph, const std::vector<Candidate>& candidates,
                            const std::vector<uint32_t>& edge_share, const std::vector<uint32_t>& edge_faces,
                            DecisionSource& decisions, std::vector<uint8_t>& accepted, uint64_t max_work) {
  Propagation p(graph, candidates, edge_share, edge_faces, accepted, max_work);
  if (!p.run(decisions))
    return Status::failure(Error::kLimitExceeded, "the link rule takes more than " + std::to_string(max_work) +
                                                      " steps (decode limit)");
  p.finish();
  return Status::success();
}

}  // namespace wfc

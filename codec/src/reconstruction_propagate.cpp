// The default reconstruction: constraint propagation (format-spec 6.4).
//
// Two facts and two priors drive it:
//   - every edge lies in at least one face, and every face is a candidate, so
//     an edge with a single live candidate has that face (certain);
//   - in a closed manifold every edge lies in exactly two faces: an edge with
//     two accepted faces rejects its other candidates, and an edge with at
//     most two live candidates accepts them (prior);
//   - the faces around a manifold vertex form one cycle through all its
//     neighbours (its link): a candidate that would close the accepted link
//     early is rejected, one that closes a link covering every neighbour is
//     accepted (prior). The link of a valence-3 vertex is the classic case:
//     once its three faces are in, the false triangle on its neighbours
//     would close their links early.
// When nothing follows any more, the lowest pending candidate is decided by
// one bit from the decision stream (the encoder knows the truth), and the
// propagation goes on. Where a prior is wrong (border edges beside a
// triangular hole, non-manifold edges) the encoder's corrections repair it.
#include <algorithm>

#include "reconstruction.h"

namespace wfc {
namespace {

enum : uint8_t { kPending = 0, kAccepted = 1, kRejected = 2 };

// Links wider than this are left to the edge rule and to decisions; real
// meshes rarely exceed a dozen neighbours, and the bound keeps work per
// vertex small and the scratch arrays on the stack.
constexpr uint32_t kMaxLinkDegree = 64;

class Propagation {
 public:
  Propagation(const EdgeGraph& g, const std::vector<Candidate>& cands, ReconstructionStats& stats)
      : g_(g), cands_(cands), stats_(stats) {
    const uint32_t e_count = g.edge_count, v_count = g.vertex_count;
    const size_t c_count = cands.size();
    buildIndex(e_count, [](const Candidate& c, int k) { return c.e[k]; }, edge_offsets_, edge_cands_);
    buildIndex(v_count, [](const Candidate& c, int k) { return c.v[k]; }, vertex_offsets_, vertex_cands_);
    state_.assign(c_count, kPending);
    alive_.resize(e_count);
    for (uint32_t e = 0; e < e_count; ++e) alive_[e] = edge_offsets_[e + 1] - edge_offsets_[e];
    faces_.assign(e_count, 0);
    pending_at_vertex_.resize(v_count);
    for (uint32_t v = 0; v < v_count; ++v) pending_at_vertex_[v] = vertex_offsets_[v + 1] - vertex_offsets_[v];
    queued_.assign(size_t(e_count) + v_count, 0);
    queue_.reserve(size_t(e_count) + v_count);
  }

  void run(DecisionSource& decisions) {
    for (uint32_t e = 0; e < g_.edge_count; ++e) push(e);
    size_t next_pending = 0;
    for (;;) {
      while (head_ < queue_.size()) {
        uint32_t item = queue_[head_++];
        queued_[item] = 0;
        if (item < g_.edge_count) edgeRule(item);
        else vertexRule(item - g_.edge_count);
        // Reclaim the consumed prefix so the queue stays O(E + V).
        if (head_ > 4096 && head_ * 2 > queue_.size()) {
          queue_.erase(queue_.begin(), queue_.begin() + long(head_));
          head_ = 0;
        }
      }
      while (next_pending < cands_.size() && state_[next_pending] != kPending) ++next_pending;
      if (next_pending == cands_.size()) break;
      ++stats_.decisions;
      if (decisions.isFace(uint32_t(next_pending))) accept(uint32_t(next_pending));
      else reject(uint32_t(next_pending));
    }
  }

  void result(std::vector<uint8_t>& accepted) const {
    accepted.resize(cands_.size());
    for (size_t i = 0; i < cands_.size(); ++i) accepted[i] = state_[i] == kAccepted;
  }

 private:
  template <class Key>
  void buildIndex(uint32_t n, Key key, std::vector<uint32_t>& offsets, std::vector<uint32_t>& list) {
    offsets.assign(size_t(n) + 1, 0);
    for (const Candidate& c : cands_)
      for (int k = 0; k < 3; ++k) ++offsets[key(c, k) + 1];
    for (uint32_t i = 0; i < n; ++i) offsets[i + 1] += offsets[i];
    list.resize(3 * cands_.size());
    std::vector<uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (uint32_t t = 0; t < uint32_t(cands_.size()); ++t)
      for (int k = 0; k < 3; ++k) list[fill[key(cands_[t], k)]++] = t;
  }

  void push(uint32_t item) {
    if (queued_[item]) return;
    queued_[item] = 1;
    queue_.push_back(item);
  }

  void touch(uint32_t t) {
    const Candidate& c = cands_[t];
    for (uint32_t e : c.e) push(e);
    for (uint32_t v : c.v) {
      --pending_at_vertex_[v];
      push(g_.edge_count + v);
    }
  }

  void accept(uint32_t t) {
    state_[t] = kAccepted;
    for (uint32_t e : cands_[t].e) ++faces_[e];
    touch(t);
  }

  void reject(uint32_t t) {
    state_[t] = kRejected;
    for (uint32_t e : cands_[t].e) --alive_[e];
    touch(t);
  }

  void edgeRule(uint32_t e) {
    if (faces_[e] < 2 && alive_[e] > 2) return;
    const bool closed = faces_[e] >= 2;
    for (uint32_t k = edge_offsets_[e]; k < edge_offsets_[e + 1]; ++k) {
      uint32_t t = edge_cands_[k];
      if (state_[t] != kPending) continue;
      if (closed) {
        reject(t);
        ++stats_.rejected_closed_edge;
      } else {
        accept(t);
        ++stats_.accepted_edge_rule;
      }
    }
  }

  // Position of neighbour x in v's sorted adjacency row.
  uint32_t slotOf(uint32_t row_begin, uint32_t row_end, uint32_t x) const {
    auto first = g_.neighbors.begin() + row_begin, last = g_.neighbors.begin() + row_end;
    return uint32_t(std::lower_bound(first, last, x) - first);
  }

  void vertexRule(uint32_t v) {
    if (pending_at_vertex_[v] == 0) return;
    const uint32_t begin = g_.offsets[v], end = g_.offsets[v + 1], d = end - begin;
    if (d > kMaxLinkDegree) return;
    uint8_t link_degree[kMaxLinkDegree];
    uint32_t partner[kMaxLinkDegree][2];
    for (uint32_t i = 0; i < d; ++i) {
      uint32_t f = faces_[g_.edge_ids[begin + i]];
      if (f > 2) return;  // a non-manifold edge at v: its link is no cycle
      link_degree[i] = 0;
    }
    // Link edges x-y of the accepted faces (v, x, y).
    for (uint32_t k = vertex_offsets_[v]; k < vertex_offsets_[v + 1]; ++k) {
      uint32_t t = vertex_cands_[k];
      if (state_[t] != kAccepted) continue;
      uint32_t x, y;
      otherTwo(cands_[t], v, x, y);
      uint32_t sx = slotOf(begin, end, x), sy = slotOf(begin, end, y);
      partner[sx][link_degree[sx]++] = sy;
      partner[sy][link_degree[sy]++] = sx;
    }
    // Label the link's paths (and cycles) and count their vertices.
    uint32_t path_of[kMaxLinkDegree], path_size[kMaxLinkDegree];
    uint32_t paths = 0;
    for (uint32_t i = 0; i < d; ++i) path_of[i] = UINT32_MAX;
    auto walk = [&](uint32_t start) {
      uint32_t id = paths++, size = 0, previous = UINT32_MAX, at = start;
      while (at != UINT32_MAX && path_of[at] == UINT32_MAX) {
        path_of[at] = id;
        ++size;
        uint32_t next = UINT32_MAX;
        for (uint32_t j = 0; j < link_degree[at]; ++j)
          if (partner[at][j] != previous && path_of[partner[at][j]] == UINT32_MAX) next = partner[at][j];
        previous = at;
        at = next;
      }
      path_size[id] = size;
    };
    for (uint32_t i = 0; i < d; ++i)
      if (link_degree[i] < 2 && path_of[i] == UINT32_MAX) walk(i);
    for (uint32_t i = 0; i < d; ++i)
      if (path_of[i] == UINT32_MAX) return;  // the accepted link holds a cycle: leave v to the edge rule
    for (uint32_t k = vertex_offsets_[v]; k < vertex_offsets_[v + 1]; ++k) {
      uint32_t t = vertex_cands_[k];
      if (state_[t] != kPending) continue;
      uint32_t x, y;
      otherTwo(cands_[t], v, x, y);
      uint32_t sx = slotOf(begin, end, x), sy = slotOf(begin, end, y);
      if (link_degree[sx] != 1 || link_degree[sy] != 1 || path_of[sx] != path_of[sy]) continue;
      // t would close the path x ... y into a cycle around v.
      if (path_size[path_of[sx]] < d) {
        reject(t);
        ++stats_.rejected_early_link;
      } else {
        accept(t);
        ++stats_.accepted_link_closure;
      }
    }
  }

  static void otherTwo(const Candidate& c, uint32_t v, uint32_t& x, uint32_t& y) {
    if (c.v[0] == v) x = c.v[1], y = c.v[2];
    else if (c.v[1] == v) x = c.v[0], y = c.v[2];
    else x = c.v[0], y = c.v[1];
  }

  const EdgeGraph& g_;
  const std::vector<Candidate>& cands_;
  ReconstructionStats& stats_;
  std::vector<uint32_t> edge_offsets_, edge_cands_, vertex_offsets_, vertex_cands_;
  std::vector<uint8_t> state_;
  std::vector<uint32_t> alive_, faces_, pending_at_vertex_;
  std::vector<uint8_t> queued_;
  std::vector<uint32_t> queue_;
  size_t head_ = 0;
};

}  // namespace

void reconstructPropagate(const EdgeGraph& graph, const std::vector<Candidate>& candidates, DecisionSource& decisions,
                          std::vector<uint8_t>& accepted, ReconstructionStats& stats) {
  Propagation p(graph, candidates, stats);
  p.run(decisions);
  p.result(accepted);
}

}  // namespace wfc

// The propagating reconstruction (format-spec 6.4, reconstruction/
// propagation.cpp) against a plain transcription of the specification's
// pseudo-code on generated non-manifold inputs: cube grids sharing faces,
// edges and vertices, tetrahedra on a few shared vertices, a fan too wide for
// the link rule, each with random faces left out and random edges listed.
// What must match: every candidate's state, the candidates the decisions are
// asked for and their order, and the link rule's work (spec 13): a limit one
// step below the reference's total fails, at the same point, and the total
// itself passes.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "common/ids.h"
#include "reconstruction/candidate_listing.h"
#include "reconstruction/decisions.h"
#include "reconstruction/edge_graph.h"
#include "reconstruction/reconstruction.h"
#include "streams/hint_stream.h"

namespace {

using Triangle = std::array<uint32_t, 3>;

enum : uint8_t { kPending = 0, kAccepted = 1, kRejected = 2 };

// The answers of a decision source, a fixed function of the candidate so
// that the reference and the codec get the same answer for the same question;
// the questions are recorded.
class ScriptedDecisions : public wfc::DecisionSource {
 public:
  explicit ScriptedDecisions(const std::vector<uint8_t>& answers) : answers_(answers) {}
  bool isFace(uint32_t candidate) override {
    asked.push_back(candidate);
    return answers_[candidate] != 0;
  }
  std::vector<uint32_t> asked;

 private:
  const std::vector<uint8_t>& answers_;
};

struct Outcome {
  bool ok = true;
  std::vector<uint8_t> state;  // PENDING, ACCEPTED, REJECTED (as the codec leaves them when it fails)
  std::vector<uint32_t> asked;
  uint64_t work = 0;           // spec 13's steps of the link rule
  uint64_t link_decisions = 0; // candidates the link rule accepted or rejected
};

// Format-spec 6.4 as written: phase 1, then the queue of edge and vertex
// items with the edge rule (6.4.2) and the vertex rule (6.4.3) rebuilding
// the link from every candidate at the vertex on each application.
class ReferencePropagation {
 public:
  ReferencePropagation(const wfc::EdgeGraph& g, const std::vector<wfc::Candidate>& cands,
                       const std::vector<uint32_t>& need, uint64_t max_work, wfc::DecisionSource& decisions)
      : g_(g), cands_(cands), need_(need), max_work_(max_work), decisions_(decisions),
        on_edge_(g.edge_count), at_vertex_(g.vertex_count), share_(g.edge_count), faces_(g.edge_count) {
    for (uint32_t t = 0; t < cands.size(); ++t)
      for (int k = 0; k < 3; ++k) {
        on_edge_[cands[t].e[k]].push_back(t);
        at_vertex_[cands[t].v[k]].push_back(t);
      }
  }

  Outcome run() {
    out_.state.assign(cands_.size(), kPending);
    for (uint32_t e = 0; e < g_.edge_count; ++e) share_[e] = uint32_t(on_edge_[e].size());
    for (uint32_t t = 0; t < cands_.size(); ++t) {  // phase 1
      bool easy = false;
      for (uint32_t e : cands_[t].e) easy = easy || share_[e] <= needOf(e);
      if (!easy) continue;
      out_.state[t] = kAccepted;
      for (uint32_t e : cands_[t].e) ++faces_[e];
    }
    phase2();
    return out_;
  }

 private:
  uint32_t needOf(uint32_t e) const { return need_.empty() ? 2 : need_[e]; }

  void phase2() {
    std::set<uint32_t> edges, vertices;
    for (uint32_t t = 0; t < cands_.size(); ++t)
      if (out_.state[t] == kPending) {
        edges.insert(cands_[t].e, cands_[t].e + 3);
        vertices.insert(cands_[t].v, cands_[t].v + 3);
      }
    if (edges.empty()) return;
    for (uint32_t e : edges) push(e);
    for (uint32_t v : vertices) push(g_.edge_count + v);
    for (;;) {
      while (!queue_.empty()) {
        const uint32_t item = queue_.front();
        queue_.pop_front();
        queued_.erase(item);
        if (item < g_.edge_count) edgeRule(item);
        else vertexRule(item - g_.edge_count);
        if (!out_.ok) return;
      }
      uint32_t t = 0;
      while (t < cands_.size() && out_.state[t] != kPending) ++t;
      if (t == cands_.size()) return;
      if (decisions_.isFace(t)) accept(t);
      else reject(t);
    }
  }

  void push(uint32_t item) {
    if (queued_.insert(item).second) queue_.push_back(item);
  }
  void touch(uint32_t t) {
    for (uint32_t e : cands_[t].e) push(e);
    for (uint32_t v : cands_[t].v) push(g_.edge_count + v);
  }
  void accept(uint32_t t) {
    out_.state[t] = kAccepted;
    for (uint32_t e : cands_[t].e) ++faces_[e];
    touch(t);
  }
  void reject(uint32_t t) {
    out_.state[t] = kRejected;
    for (uint32_t e : cands_[t].e) --share_[e];
    touch(t);
  }

  void edgeRule(uint32_t e) {
    bool close;
    if (faces_[e] >= needOf(e)) close = true;
    else if (share_[e] <= needOf(e)) close = false;
    else return;
    for (uint32_t t : on_edge_[e])
      if (out_.state[t] == kPending) {
        if (close) reject(t);
        else accept(t);
      }
  }

  // The two vertices of t other than v, x < y, and the edges v-x, v-y.
  void otherTwo(uint32_t t, uint32_t v, uint32_t& x, uint32_t& y, uint32_t& vx, uint32_t& vy) const {
    const wfc::Candidate& c = cands_[t];
    const uint32_t edge_of[3][3] = {{kNo, c.e[0], c.e[2]}, {c.e[0], kNo, c.e[1]}, {c.e[2], c.e[1], kNo}};
    int k = c.v[0] == v ? 0 : c.v[1] == v ? 1 : 2, i = (k + 1) % 3, j = (k + 2) % 3;
    if (c.v[i] > c.v[j]) std::swap(i, j);
    x = c.v[i], y = c.v[j], vx = edge_of[k][i], vy = edge_of[k][j];
  }

  void vertexRule(uint32_t v) {
    const std::vector<uint32_t>& a = at_vertex_[v];
    bool any_pending = false;
    for (uint32_t t : a) any_pending = any_pending || out_.state[t] == kPending;
    if (!any_pending) return;
    const uint32_t d = g_.degree[v];
    if (d > 64) return;
    const uint64_t steps = 2 * uint64_t(a.size()) * (d + 1);
    if (out_.work + steps > max_work_) {
      out_.ok = false;
      return;
    }
    out_.work += steps;
    std::map<uint32_t, std::vector<uint32_t>> link;  // N, and L's edges at each vertex of N
    for (uint32_t t : a) {
      uint32_t x, y, vx, vy;
      otherTwo(t, v, x, y, vx, vy);
      if (needOf(vx) != 2 || needOf(vy) != 2 || faces_[vx] > 2 || faces_[vy] > 2) return;
      link[x], link[y];
      if (out_.state[t] == kAccepted) link[x].push_back(y), link[y].push_back(x);
    }
    // Components of L: a component number and a size per vertex; a
    // component whose vertices all have two link edges is a cycle.
    std::map<uint32_t, uint32_t> component;
    std::vector<uint32_t> size;
    for (const auto& [start, unused] : link) {
      if (component.count(start)) continue;
      const uint32_t id = uint32_t(size.size());
      std::vector<uint32_t> stack = {start}, members;
      component[start] = id;
      while (!stack.empty()) {
        const uint32_t at = stack.back();
        stack.pop_back();
        members.push_back(at);
        for (uint32_t next : link[at])
          if (component.emplace(next, id).second) stack.push_back(next);
      }
      bool cycle = true;
      for (uint32_t m : members) cycle = cycle && link[m].size() == 2;
      if (cycle) return;
      size.push_back(uint32_t(members.size()));
    }
    // L as it stands now: the decisions below do not update it.
    for (uint32_t t : a) {
      if (out_.state[t] != kPending) continue;
      uint32_t x, y, vx, vy;
      otherTwo(t, v, x, y, vx, vy);
      if (link[x].size() != 1 || link[y].size() != 1 || component[x] != component[y]) continue;
      ++out_.link_decisions;
      if (size[component[x]] < d) reject(t);
      else accept(t);
    }
  }

  static constexpr uint32_t kNo = UINT32_MAX;
  const wfc::EdgeGraph& g_;
  const std::vector<wfc::Candidate>& cands_;
  const std::vector<uint32_t>& need_;
  const uint64_t max_work_;
  wfc::DecisionSource& decisions_;
  std::vector<std::vector<uint32_t>> on_edge_, at_vertex_;
  std::vector<uint32_t> share_, faces_;
  std::deque<uint32_t> queue_;
  std::set<uint32_t> queued_;
  Outcome out_;
};

// One generated input: the graph of some triangles, its candidates, the
// needs and the decision answers.
struct Input {
  wfc::EdgeList edges;
  wfc::EdgeGraph graph;
  std::vector<wfc::Candidate> candidates;
  std::vector<uint32_t> share, need;
  std::vector<uint8_t> answers;
};

// Cubes on random cells of a small grid: neighbouring cubes share a face
// (four faces on each of its edges), cubes meeting at an edge or a corner
// make non-manifold edges and vertices.
std::vector<Triangle> cubeCells(std::mt19937& rng, int n, double fill) {
  std::vector<Triangle> out;
  auto id = [n](int x, int y, int z) { return uint32_t((z * (n + 1) + y) * (n + 1) + x); };
  std::bernoulli_distribution occupied(fill);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        if (!occupied(rng)) continue;
        // Each face: its corners in order round it, split on a diagonal
        // that depends on its position only, so that cubes sharing it
        // split it alike.
        const int faces[6][4][3] = {
            {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
            {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}, {{0, 1, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 1}},
            {{0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}}, {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}};
        for (const auto& f : faces) {
          uint32_t q[4];
          for (int k = 0; k < 4; ++k) q[k] = id(x + f[k][0], y + f[k][1], z + f[k][2]);
          if ((q[0] + q[2]) % 3 == 0) out.push_back({q[0], q[1], q[2]}), out.push_back({q[0], q[2], q[3]});
          else out.push_back({q[1], q[2], q[3]}), out.push_back({q[1], q[3], q[0]});
        }
      }
  return out;
}

// Tetrahedra on a few vertices: many share edges and vertices.
std::vector<Triangle> sharedTetrahedra(std::mt19937& rng, uint32_t vertices, int count) {
  std::vector<Triangle> out;
  std::uniform_int_distribution<uint32_t> pick(0, vertices - 1);
  for (int i = 0; i < count; ++i) {
    uint32_t q[4];
    for (int k = 0; k < 4; ++k) {
      do q[k] = pick(rng);
      while (std::find(q, q + k, q[k]) != q + k);
    }
    out.push_back({q[0], q[1], q[2]}), out.push_back({q[0], q[1], q[3]});
    out.push_back({q[0], q[2], q[3]}), out.push_back({q[1], q[2], q[3]});
  }
  return out;
}

// A closed fan of 70 triangles round vertex 0 with a tetrahedron on each
// rim edge: vertex 0 has degree 70, over the link rule's bound of 64.
std::vector<Triangle> wideFan() {
  std::vector<Triangle> out;
  const uint32_t rim = 70;
  for (uint32_t i = 0; i < rim; ++i) {
    const uint32_t a = 1 + i, b = 1 + (i + 1) % rim, apex = 1 + rim + i;
    out.push_back({0, a, b});
    out.push_back({a, b, apex}), out.push_back({0, a, apex}), out.push_back({0, b, apex});
  }
  return out;
}

// The triangles' graph on randomly renumbered vertices, with a random share
// of the faces left out, and its candidates; some edges listed with a
// random face count; decision answers: the truth or random bits.
Input makeInput(std::mt19937& rng, std::vector<Triangle> triangles) {
  uint32_t vertex_count = 0;
  for (const Triangle& t : triangles) vertex_count = std::max({vertex_count, t[0] + 1, t[1] + 1, t[2] + 1});
  std::vector<uint32_t> renumber(vertex_count);
  for (uint32_t v = 0; v < vertex_count; ++v) renumber[v] = v;
  std::shuffle(renumber.begin(), renumber.end(), rng);
  const double keep = std::uniform_real_distribution<double>(0.6, 1.0)(rng);
  std::set<Triangle> faces;
  for (Triangle t : triangles) {
    if (!std::bernoulli_distribution(keep)(rng)) continue;
    for (uint32_t& v : t) v = renumber[v];
    std::sort(t.begin(), t.end());
    faces.insert(t);
  }
  Input in;
  for (const Triangle& t : faces) {
    in.edges.emplace_back(t[0], t[1]);
    in.edges.emplace_back(t[1], t[2]);
    in.edges.emplace_back(t[0], t[2]);
  }
  std::sort(in.edges.begin(), in.edges.end(), wfc::edgeOrderLess);
  in.edges.erase(std::unique(in.edges.begin(), in.edges.end()), in.edges.end());
  in.graph = wfc::buildEdgeGraph(vertex_count, in.edges);
  EXPECT_TRUE(wfc::listThreeCycles(in.graph, in.edges, UINT64_MAX, in.candidates, UINT64_MAX, &in.share).ok());
  std::vector<wfc::EdgeFaceCount> listed;
  const double list = std::bernoulli_distribution(0.5)(rng) ? 0.0 : 0.05;
  for (uint32_t e = 0; e < in.graph.edge_count; ++e)
    if (std::bernoulli_distribution(list)(rng)) {
      uint32_t count = std::uniform_int_distribution<uint32_t>(0, 4)(rng);
      listed.push_back({e, count == 2 ? 3 : count});
    }
  in.need = wfc::edgeFaceNeeds(in.graph.edge_count, listed);
  const bool truthful = std::bernoulli_distribution(0.5)(rng);
  for (const wfc::Candidate& c : in.candidates)
    in.answers.push_back(truthful ? faces.count({c.v[0], c.v[1], c.v[2]}) > 0
                                  : std::bernoulli_distribution(0.5)(rng));
  return in;
}

Outcome reference(const Input& in, uint64_t max_work) {
  ScriptedDecisions decisions(in.answers);
  Outcome out = ReferencePropagation(in.graph, in.candidates, in.need, max_work, decisions).run();
  out.asked = decisions.asked;
  return out;
}

Outcome codec(const Input& in, uint64_t max_work) {
  ScriptedDecisions decisions(in.answers);
  Outcome out;
  const wfc::Status st =
      wfc::reconstructPropagate(in.graph, in.candidates, in.share, in.need, decisions, out.state, max_work);
  out.ok = st.ok();
  if (!st.ok()) {
    EXPECT_EQ(st.code, wfc::Error::kLimitExceeded);
  }
  out.asked = decisions.asked;
  return out;
}

// The codec's accepted flags on success; its raw states when it stops.
void expectSame(const Outcome& want, const Outcome& got, const char* what, int round) {
  SCOPED_TRACE(testing::Message() << what << ", round " << round);
  ASSERT_EQ(got.ok, want.ok);
  std::vector<uint8_t> state = want.state;
  if (want.ok)
    for (uint8_t& s : state) s = s == kAccepted;
  EXPECT_EQ(got.state, state);
  EXPECT_EQ(got.asked, want.asked);
}

TEST(Propagation, matchesTheSpecificationOnNonManifoldInputsDecisionsAndWorkIncluded) {
  std::mt19937 rng(20261217);
  uint64_t link_decisions = 0, decisions = 0, limited = 0;
  for (int round = 0; round < 240; ++round) {
    std::vector<Triangle> triangles;
    switch (round % 4) {
      case 0: triangles = cubeCells(rng, 3, 0.7); break;
      case 1: triangles = cubeCells(rng, 4, 0.4); break;
      case 2: triangles = sharedTetrahedra(rng, 14, 12); break;
      case 3: triangles = round % 8 == 3 ? wideFan() : sharedTetrahedra(rng, 40, 30); break;
    }
    const Input in = makeInput(rng, triangles);
    const Outcome want = reference(in, UINT64_MAX);
    ASSERT_TRUE(want.ok);
    link_decisions += want.link_decisions;
    decisions += want.asked.size();
    expectSame(want, codec(in, UINT64_MAX), "no limit", round);
    // Spec 13: the total passes; one step less fails at the last charge,
    // and a limit somewhere below at an earlier one, with the states and
    // questions up to there the reference's.
    expectSame(want, codec(in, want.work), "limit = the work", round);
    if (want.work == 0) continue;
    ++limited;
    expectSame(reference(in, want.work - 1), codec(in, want.work - 1), "limit = the work - 1", round);
    const uint64_t below = std::uniform_int_distribution<uint64_t>(0, want.work - 1)(rng);
    expectSame(reference(in, below), codec(in, below), "a limit below the work", round);
  }
  // The inputs exercise what is compared: the link rule deciding, decisions
  // asked, work charged (2129, 328 and 198 with libstdc++'s distributions).
  EXPECT_GT(link_decisions, 1000u);
  EXPECT_GT(decisions, 200u);
  EXPECT_GT(limited, 100u);
}

}  // namespace

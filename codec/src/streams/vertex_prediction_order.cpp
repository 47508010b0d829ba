#include "streams/vertex_prediction_order.h"

#include <algorithm>

namespace wfc {

namespace {
// Spec 9.1.2: faces ready to predict a vertex are counted up to this many;
// more make no better prediction worth waiting for.
constexpr uint32_t kTopDegree = 3;
}  // namespace

std::vector<uint32_t> predictionOrder(uint32_t n, const EdgeList& edges,
                                      const std::vector<uint32_t>& face_offsets, const std::vector<uint32_t>& apex) {
  // Each vertex's neighbours in ascending order, with their edge ids: first
  // its lower neighbours a (the edges (a, v), contiguous in the edge list,
  // 6.1), then its higher ones (the edges (v, b), listed per v below in
  // ascending b, since the list is ordered by b).
  std::vector<uint32_t> up(size_t(n) + 1, 0), down(size_t(n) + 1, 0);
  for (const auto& e : edges) {
    ++up[e.first + 1];
    ++down[e.second + 1];
  }
  for (uint32_t v = 0; v < n; ++v) {
    up[v + 1] += up[v];
    down[v + 1] += down[v];
  }
  std::vector<uint32_t> up_edge(edges.size());
  {
    std::vector<uint32_t> fill(up.begin(), up.end() - 1);
    for (uint32_t id = 0; id < uint32_t(edges.size()); ++id) up_edge[fill[edges[id].first]++] = id;
  }
  auto forEachNeighbour = [&](uint32_t v, auto&& f) {
    for (uint32_t id = down[v]; id < down[v + 1]; ++id) f(edges[id].first, id);
    for (uint32_t k = up[v]; k < up[v + 1]; ++k) f(edges[up_edge[k]].second, up_edge[k]);
  };

  std::vector<uint8_t> done(n, 0), waiting(n, 0);  // waiting: pushed onto stack 0 once
  std::vector<uint32_t> ready(n, 0);               // faces whose two other vertices are done
  std::vector<uint32_t> stack[kTopDegree + 1];
  std::vector<uint32_t> order;
  order.reserve(n);
  auto level = [&](uint32_t x) { return std::min(ready[x], kTopDegree); };
  auto visit = [&](uint32_t v) {
    done[v] = 1;
    order.push_back(v);
    forEachNeighbour(v, [&](uint32_t w, uint32_t e) {
      if (done[w]) {
        // A face (v, w, x) with w done now has two done vertices: x is one
        // face readier. Each face is seen here once, through the edge from
        // its later done vertex to the earlier.
        for (uint32_t j = face_offsets[e]; j < face_offsets[e + 1]; ++j) {
          const uint32_t x = apex[j];
          if (done[x]) continue;
          ++ready[x];
          stack[level(x)].push_back(x);
        }
      } else if (!waiting[w]) {
        // A neighbour not yet ready waits at level 0, pushed once: ready
        // never falls, so a vertex that leaves level 0 never needs it again
        // (edges without faces, a new component's first steps).
        waiting[w] = 1;
        if (ready[w] == 0) stack[0].push_back(w);
      }
    });
  };
  uint32_t seed = 0;  // vertices below it are done
  while (order.size() < n) {
    uint32_t next = n;
    // The readiest vertex, the latest pushed first (LIFO keeps the front
    // compact, as Draco's prediction-degree traversal does); entries whose
    // vertex is done or changed level are stale.
    for (int l = int(kTopDegree); l >= 0 && next == n; --l) {
      std::vector<uint32_t>& s = stack[l];
      while (!s.empty()) {
        const uint32_t x = s.back();
        s.pop_back();
        if (!done[x] && level(x) == uint32_t(l)) {
          next = x;
          break;
        }
      }
    }
    if (next == n) {  // nothing waits: the lowest vertex not done (a new component)
      while (done[seed]) ++seed;
      next = seed;
    }
    visit(next);
  }
  return order;
}

}  // namespace wfc

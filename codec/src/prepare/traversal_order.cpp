#include "prepare/traversal_order.h"

#include <algorithm>

namespace wfc {
namespace {

constexpr uint32_t kUnplaced = UINT32_MAX;
// A child of the current focus, not placed yet (positions stay below n < 2^32 - 1).
constexpr uint32_t kPendingChild = UINT32_MAX - 1;

struct Adjacency {
  std::vector<uint32_t> offsets;  // n + 1
  std::vector<uint32_t> neighbours;
};

Adjacency buildAdjacency(uint32_t n, const EdgeList& edges) {
  Adjacency g;
  g.offsets.assign(size_t(n) + 1, 0);
  for (const auto& e : edges) {
    ++g.offsets[e.first + 1];
    ++g.offsets[e.second + 1];
  }
  for (uint32_t v = 0; v < n; ++v) g.offsets[v + 1] += g.offsets[v];
  g.neighbours.resize(2 * edges.size());
  std::vector<uint32_t> fill(g.offsets.begin(), g.offsets.end() - 1);
  for (const auto& e : edges) {
    g.neighbours[fill[e.first]++] = e.second;
    g.neighbours[fill[e.second]++] = e.first;
  }
  return g;
}

}  // namespace

std::vector<uint32_t> traversalOrder(uint32_t n, const EdgeList& edges) {
  const Adjacency g = buildAdjacency(n, edges);
  std::vector<uint32_t> order;
  order.reserve(n);
  std::vector<uint32_t> placed_at(n, kUnplaced);
  auto place = [&](uint32_t v) {
    placed_at[v] = uint32_t(order.size());
    order.push_back(v);
  };
  std::vector<uint32_t> children;  // the focus's unplaced neighbours, by rank
  uint32_t next_root = 0;
  for (size_t focus = 0; order.size() < n; ++focus) {
    if (focus == order.size()) {  // the component is done: start the next one
      while (placed_at[next_root] != kUnplaced) ++next_root;
      place(next_root);
    }
    const uint32_t f = order[focus];
    children.clear();
    for (uint32_t k = g.offsets[f]; k < g.offsets[f + 1]; ++k)
      if (placed_at[g.neighbours[k]] == kUnplaced) children.push_back(g.neighbours[k]);
    if (children.empty()) continue;
    std::sort(children.begin(), children.end());
    // Mark them, so that a walk step can tell a child from another vertex.
    for (uint32_t c : children) placed_at[c] = kPendingChild;
    size_t remaining = children.size(), cursor = 0;
    uint32_t current = order.back();  // the left anchor: the last vertex created
    while (remaining > 0) {
      // Walk on: the lowest-ranked child adjacent to the current vertex
      // (in a manifold fan, the one next to it around the focus).
      uint32_t next = kUnplaced;
      for (uint32_t k = g.offsets[current]; k < g.offsets[current + 1]; ++k) {
        uint32_t w = g.neighbours[k];
        if (placed_at[w] == kPendingChild && w < next) next = w;
      }
      if (next == kUnplaced) {  // a new walk from the lowest-ranked child left
        while (placed_at[children[cursor]] != kPendingChild) ++cursor;
        next = children[cursor];
      }
      place(next);
      current = next;
      --remaining;
    }
  }
  return order;
}

}  // namespace wfc

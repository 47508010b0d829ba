#include "prepare/canonical_order.h"

#include <algorithm>
#include <numeric>

#include "prepare/traversal_order.h"

namespace wfc {
namespace {

// True when the highest set bit of a is below that of b (Chan's trick).
inline bool msbBelow(uint32_t a, uint32_t b) { return a < b && a < (a ^ b); }

inline bool mortonLess(const uint32_t* a, const uint32_t* b) {
  int dim = 0;
  uint32_t highest = 0;
  for (int d = 0; d < 3; ++d) {
    uint32_t diff = a[d] ^ b[d];
    if (msbBelow(highest, diff)) {
      highest = diff;
      dim = d;
    }
  }
  return a[dim] < b[dim];
}

// Bit i of v at bit 3i.
inline uint64_t spreadBits(uint32_t v) {
  uint64_t x = v & 0x1FFFFF;
  x = (x | x << 32) & 0x1F00000000FFFFull;
  x = (x | x << 16) & 0x1F0000FF0000FFull;
  x = (x | x << 8) & 0x100F00F00F00F00Full;
  x = (x | x << 4) & 0x10C30C30C30C30C3ull;
  x = (x | x << 2) & 0x1249249249249249ull;
  return x;
}

}  // namespace

std::vector<uint32_t> mortonVertexOrder(const std::vector<uint32_t>& keys) {
  const size_t n = keys.size() / 3;
  std::vector<uint32_t> order(n);
  if (n == 0) return order;
  std::iota(order.begin(), order.end(), 0u);
  // The bits in which some keys of an axis differ: mortonLess reads only
  // those (it compares two keys at their highest differing bit).
  uint32_t varying = 0;
  for (int d = 0; d < 3; ++d) {
    uint32_t any = 0, all = ~0u;
    for (size_t v = 0; v < n; ++v) any |= keys[3 * v + d], all &= keys[3 * v + d];
    varying |= any ^ all;
  }
  if (varying >> 21 == 0) {
    // Keys that differ only below bit 21 (every grid of q <= 21): the 63-bit
    // Morton codes of their low bits, bit i of axis d at bit 3i + 2 - d,
    // compare as mortonLess does (at a tie of the highest differing bit the
    // first axis decides). A stable radix sort of the codes, 11 bits a pass,
    // gives the stable comparator sort's order at a fraction of its cost.
    std::vector<uint64_t> code(n);
    for (size_t v = 0; v < n; ++v)
      code[v] = spreadBits(keys[3 * v]) << 2 | spreadBits(keys[3 * v + 1]) << 1 | spreadBits(keys[3 * v + 2]);
    std::vector<uint32_t> scratch(n);
    constexpr int kDigitBits = 11;
    constexpr uint32_t kDigits = 1u << kDigitBits;
    std::vector<uint32_t> count(kDigits);
    for (int shift = 0; shift < 63; shift += kDigitBits) {
      std::fill(count.begin(), count.end(), 0);
      for (uint32_t v : order) ++count[(code[v] >> shift) & (kDigits - 1)];
      if (count[(code[order[0]] >> shift) & (kDigits - 1)] == n) continue;  // one digit for all: nothing moves
      uint32_t sum = 0;
      for (uint32_t& c : count) {
        const uint32_t here = c;
        c = sum;
        sum += here;
      }
      for (uint32_t v : order) scratch[count[(code[v] >> shift) & (kDigits - 1)]++] = v;
      order.swap(scratch);
    }
    return order;
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](uint32_t a, uint32_t b) { return mortonLess(&keys[3 * size_t(a)], &keys[3 * size_t(b)]); });
  return order;
}

namespace {

// (a, b) pairs, a < b, unique and in the edge list's order (by b, then a),
// from forEachEdge(visit), which calls visit(a, b) with a < b and is run
// twice: bucketed by the larger end, then each (short) bucket sorted, linear
// where one sort of all pairs was the encoder's largest cost.
template <typename ForEachEdge>
EdgeList sortedUniqueEdges(size_t n, ForEachEdge forEachEdge) {
  std::vector<uint32_t> start(n + 1, 0);
  forEachEdge([&](uint32_t, uint32_t b) { ++start[b + 1]; });
  for (size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<uint32_t> lower(start[n]);
  std::vector<uint32_t> fill(start.begin(), start.end() - 1);
  forEachEdge([&](uint32_t a, uint32_t b) { lower[fill[b]++] = a; });
  EdgeList edges;
  edges.reserve(lower.size() / 2 + 1);
  for (size_t b = 0; b < n; ++b) {
    uint32_t* first = lower.data() + start[b];
    uint32_t* last = lower.data() + start[b + 1];
    std::sort(first, last);
    for (uint32_t* p = first; p != last; ++p)
      if (p == first || *p != p[-1]) edges.emplace_back(*p, uint32_t(b));
  }
  return edges;
}

}  // namespace

EdgeList faceEdges(const Mesh& mesh, const std::vector<uint32_t>& id_of_vertex) {
  return sortedUniqueEdges(id_of_vertex.size(), [&](auto&& visit) {
    for (size_t k = 0; k < mesh.triangleCount(); ++k) {
      const uint32_t t[3] = {id_of_vertex[mesh.triangles[3 * k]], id_of_vertex[mesh.triangles[3 * k + 1]],
                             id_of_vertex[mesh.triangles[3 * k + 2]]};
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
      for (int j = 0; j < 3; ++j) visit(std::min(t[j], t[(j + 1) % 3]), std::max(t[j], t[(j + 1) % 3]));
    }
  });
}

std::vector<uint32_t> canonicalVertexOrder(const Mesh& mesh, const std::vector<uint32_t>& keys,
                                           EdgeList* canonical_edges) {
  const std::vector<uint32_t> vertex_of_rank = mortonVertexOrder(keys);
  const uint32_t n = uint32_t(vertex_of_rank.size());
  std::vector<uint32_t> rank_of_vertex(n);
  for (uint32_t i = 0; i < n; ++i) rank_of_vertex[vertex_of_rank[i]] = i;
  const EdgeList rank_edges = faceEdges(mesh, rank_of_vertex);
  std::vector<uint32_t> order = traversalOrder(n, rank_edges);
  if (canonical_edges) {
    // The same edges renumbered (rank -> position in the order): half the
    // pairs that listing the faces' edges again would visit.
    std::vector<uint32_t> position_of_rank(n);
    for (uint32_t t = 0; t < n; ++t) position_of_rank[order[t]] = t;
    *canonical_edges = sortedUniqueEdges(n, [&](auto&& visit) {
      for (const auto& e : rank_edges) {
        const uint32_t a = position_of_rank[e.first], b = position_of_rank[e.second];
        visit(std::min(a, b), std::max(a, b));
      }
    });
  }
  for (uint32_t& v : order) v = vertex_of_rank[v];
  return order;
}

int smallestRotation(const uint32_t t[3]) {
  int best = 0;
  for (int r = 1; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) {
      uint32_t x = t[(r + k) % 3], y = t[(best + k) % 3];
      if (x != y) {
        if (x < y) best = r;
        break;
      }
    }
  }
  return best;
}

}  // namespace wfc

#include "reconstruction/orientation.h"

#include <algorithm>

namespace wfc {
namespace {

constexpr uint32_t kNone = UINT32_MAX;  // no component rank

// o_f ^ o_g when faces f, g run their shared edge (slots k, j) in opposite
// directions. Orientation o runs slot k upward (lower to higher vertex) iff
// (k != 2) != o, so opposite directions need o_f ^ o_g = 1 ^ (k != 2) ^ (j != 2).
inline uint8_t oppositeRelation(uint32_t corner_f, uint32_t corner_g) {
  return uint8_t(1 ^ (corner_f % 3 != 2) ^ (corner_g % 3 != 2));
}

// Union-find over faces; parity[f] is o_f ^ o_parent(f). The smaller face
// index becomes the root, so a component's root is its first face.
class OrientationForest {
 public:
  explicit OrientationForest(uint32_t n) : parent_(n), parity_(n, 0) {
    for (uint32_t f = 0; f < n; ++f) parent_[f] = f;
  }

  // Root of f, and o_f ^ o_root in parity.
  uint32_t find(uint32_t f, uint8_t& parity) {
    uint32_t root = f;
    uint8_t p = 0;
    while (parent_[root] != root) {
      p ^= parity_[root];
      root = parent_[root];
    }
    parity = p;
    // Path compression: point every face on the path at the root.
    while (parent_[f] != root) {
      uint32_t next = parent_[f];
      uint8_t rest = p ^ parity_[f];
      parent_[f] = root;
      parity_[f] = p;
      p = rest;
      f = next;
    }
    return root;
  }

  // Joins f and g with o_f ^ o_g = relation. False when they are already
  // joined with the other relation (the edge would contradict).
  bool join(uint32_t f, uint32_t g, uint8_t relation) {
    uint8_t pf, pg;
    uint32_t rf = find(f, pf), rg = find(g, pg);
    if (rf == rg) return (pf ^ pg) == relation;
    if (rf > rg) std::swap(rf, rg);
    parent_[rg] = rf;
    parity_[rg] = uint8_t(pf ^ pg ^ relation);
    return true;
  }

 private:
  std::vector<uint32_t> parent_;
  std::vector<uint8_t> parity_;
};

// Component rank of every root (components in order of their first face).
std::vector<uint32_t> componentRanks(OrientationForest& forest, uint32_t n, uint32_t& components) {
  std::vector<uint32_t> rank(n, kNone);
  components = 0;
  for (uint32_t f = 0; f < n; ++f) {
    uint8_t parity;
    if (forest.find(f, parity) == f) rank[f] = components++;
  }
  return rank;
}

}  // namespace

std::vector<EdgeFaces> facesOnEdges(const std::vector<Candidate>& candidates, const std::vector<uint32_t>& instances,
                                    uint32_t edge_count) {
  std::vector<EdgeFaces> on_edge(edge_count);
  for (uint32_t f = 0; f < uint32_t(instances.size()); ++f) {
    const Candidate& c = candidates[instances[f]];
    for (uint32_t k = 0; k < 3; ++k) {
      EdgeFaces& ef = on_edge[c.e[k]];
      if (ef.first == kNoFace) ef.first = 3 * f + k;
      else if (ef.second == kNoFace) ef.second = 3 * f + k;
      else ef.second = kManyFaces;
    }
  }
  return on_edge;
}

WindingHints windingHints(const std::vector<Candidate>& candidates, const std::vector<uint32_t>& instances,
                          uint32_t edge_count, const std::vector<uint8_t>& orientation) {
  WindingHints hints;
  const uint32_t n = uint32_t(instances.size());
  std::vector<EdgeFaces> on_edge = facesOnEdges(candidates, instances, edge_count);
  OrientationForest forest(n);
  for (uint32_t e = 0; e < edge_count; ++e) {
    const EdgeFaces& ef = on_edge[e];
    if (!ef.manifold()) continue;
    const uint32_t f = ef.first / 3, g = ef.second / 3;
    // Joined only where the actual orientations agree with the prediction;
    // such joins never contradict each other.
    if ((orientation[f] ^ orientation[g]) != oppositeRelation(ef.first, ef.second)) hints.twisted_edges.push_back(e);
    else forest.join(f, g, oppositeRelation(ef.first, ef.second));
  }
  uint32_t components;
  std::vector<uint32_t> rank = componentRanks(forest, n, components);
  for (uint32_t f = 0; f < n; ++f)
    if (rank[f] != kNone && orientation[f]) hints.flipped_components.push_back(rank[f]);
  return hints;
}

Status applyWinding(const std::vector<Candidate>& candidates, const std::vector<uint32_t>& instances,
                    uint32_t edge_count, const WindingHints& hints, std::vector<uint8_t>& orientation) {
  const uint32_t n = uint32_t(instances.size());
  std::vector<EdgeFaces> on_edge = facesOnEdges(candidates, instances, edge_count);
  OrientationForest forest(n);
  size_t next_twisted = 0;
  for (uint32_t e = 0; e < edge_count; ++e) {
    const EdgeFaces& ef = on_edge[e];
    const bool twisted = next_twisted < hints.twisted_edges.size() && hints.twisted_edges[next_twisted] == e;
    if (twisted) ++next_twisted;
    if (!ef.manifold()) {
      if (twisted)
        return Status::failure(Error::kCorruptStream,
                               "winding stream: twisted edge " + std::to_string(e) + " is not a manifold edge");
      continue;
    }
    if (twisted) continue;
    // The encoder only joins consistent edges, so a contradiction is damage.
    if (!forest.join(ef.first / 3, ef.second / 3, oppositeRelation(ef.first, ef.second)))
      return Status::failure(Error::kCorruptStream,
                             "winding stream: edge " + std::to_string(e) + " contradicts the orientations joined so far");
  }
  uint32_t components;
  std::vector<uint32_t> rank = componentRanks(forest, n, components);
  if (!hints.flipped_components.empty() && hints.flipped_components.back() >= components)
    return Status::failure(Error::kCorruptStream, "winding stream: flipped component beyond the " +
                                                      std::to_string(components) + " components");
  // Root orientations, then every face from its root.
  orientation.assign(n, 0);
  std::vector<uint8_t> root_bit(components, 0);
  for (uint32_t c : hints.flipped_components) root_bit[c] = 1;
  for (uint32_t f = 0; f < n; ++f) {
    uint8_t parity;
    uint32_t root = forest.find(f, parity);
    orientation[f] = uint8_t(root_bit[rank[root]] ^ parity);
  }
  return Status::success();
}

}  // namespace wfc

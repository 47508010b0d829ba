#include "winding_v1.h"

#include "winding.h"

#include <algorithm>

#include "byte_io.h"

namespace wfc {
namespace {

// Does face orientation o run edge slot k (e[0]={v0,v1}, e[1]={v1,v2},
// e[2]={v0,v2}) from its lower to its higher vertex? Orientation 0 runs
// v0->v1, v1->v2, v2->v0.
inline bool runsUp(int slot, uint8_t o) { return (slot != 2) != (o != 0); }

// Breadth-first propagation over manifold edges (format-spec 8.3, version 1
// streams); decide(rank, face, predicted) returns the face's orientation.
template <class Decide>
std::vector<uint8_t> propagate(const std::vector<Candidate>& candidates, const std::vector<uint32_t>& instances,
                               uint32_t edge_count, Decide decide) {
  const uint32_t n = uint32_t(instances.size());
  std::vector<EdgeFaces> on_edge = facesOnEdges(candidates, instances, edge_count);
  // Each face's neighbour corner across each of its edges (kNoFace on border
  // and non-manifold edges), in one pass in face order: the traversal below
  // then touches only this and the state bytes.
  std::vector<uint32_t> across(3 * size_t(n));
  for (uint32_t f = 0; f < n; ++f) {
    const Candidate& c = candidates[instances[f]];
    for (uint32_t k = 0; k < 3; ++k) {
      const EdgeFaces& ef = on_edge[c.e[k]];
      across[3 * size_t(f) + k] = !ef.manifold() ? kNoFace : ef.first / 3 == f ? ef.second : ef.first;
    }
  }
  on_edge = std::vector<EdgeFaces>();
  // Bit 0: orientation, bit 1: visited.
  std::vector<uint8_t> state(n, 0);
  std::vector<uint32_t> queue(n);
  uint32_t rank = 0, head = 0, tail = 0;
  for (uint32_t root = 0; root < n; ++root) {
    if (state[root]) continue;
    state[root] = uint8_t(2 | decide(rank++, root, uint8_t(0)));
    queue[tail++] = root;
    while (head < tail) {
      const uint32_t f = queue[head++];
      const uint8_t o_f = state[f] & 1;
      for (int k = 0; k < 3; ++k) {
        const uint32_t other = across[3 * size_t(f) + k];
        if (other == kNoFace) continue;  // border or non-manifold edge
        const uint32_t g = other / 3;
        if (state[g]) continue;
        // g runs the shared edge against f: runsUp(slot, o_g) != runsUp(k, o_f).
        uint8_t predicted = uint8_t(runsUp(int(other % 3), 0) == runsUp(k, o_f));
        state[g] = uint8_t(2 | decide(rank++, g, predicted));
        queue[tail++] = g;
      }
    }
  }
  for (uint8_t& s : state) s &= 1;
  return state;
}

}  // namespace

std::vector<uint8_t> applyWindingV1(const std::vector<Candidate>& candidates,
                                            const std::vector<uint32_t>& instances, uint32_t edge_count,
                                            const std::vector<uint32_t>& exceptions) {
  size_t next = 0;
  return propagate(candidates, instances, edge_count, [&](uint32_t rank, uint32_t, uint8_t predicted) {
    if (next < exceptions.size() && exceptions[next] == rank) {
      ++next;
      return uint8_t(predicted ^ 1);
    }
    return predicted;
  });
}

Status readWindingV1(const uint8_t* data, size_t size, uint64_t face_count, std::vector<uint32_t>& exceptions) {
  exceptions.clear();
  if (size == 0) return Status::success();
  ByteReader r(data, size, "winding stream");
  uint64_t n = r.varintAtMost(std::min<uint64_t>(face_count, r.remaining()), "exception count");
  if (r.ok() && n == 0) r.fail(Error::kCorruptStream, "a winding stream with no exception must be empty");
  exceptions.resize(r.ok() ? n : 0);
  uint64_t next_min = 0;
  for (uint64_t k = 0; k < n && r.ok(); ++k) {
    uint64_t rank = next_min + r.varint();
    if (r.ok() && (rank < next_min || rank >= face_count))
      r.fail(Error::kCorruptStream, "winding exception rank out of range");
    exceptions[k] = uint32_t(rank);
    next_min = rank + 1;
  }
  r.expectEnd();
  if (!r.ok()) {
    exceptions.clear();
    return r.status();
  }
  return Status::success();
}

}  // namespace wfc

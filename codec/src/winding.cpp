#include "winding.h"

#include <algorithm>

#include "byte_io.h"

namespace wfc {
namespace {

// Does face orientation o run edge slot k (e[0]={v0,v1}, e[1]={v1,v2},
// e[2]={v0,v2}) from its lower to its higher vertex? Orientation 0 runs
// v0->v1, v1->v2, v2->v0.
inline bool runsUp(int slot, uint8_t o) { return (slot != 2) != (o != 0); }

// Breadth-first propagation over manifold edges (format-spec 8.1);
// decide(rank, face, predicted) returns the face's actual orientation.
template <class Decide>
std::vector<uint8_t> propagate(const std::vector<Candidate>& candidates, const std::vector<uint32_t>& instances,
                               uint32_t edge_count, Decide decide) {
  const uint32_t n = uint32_t(instances.size());
  constexpr uint32_t kNone = UINT32_MAX;
  std::vector<uint32_t> faces_on_edge(edge_count, 0), first(edge_count, kNone), second(edge_count, kNone);
  for (uint32_t f = 0; f < n; ++f)
    for (uint32_t e : candidates[instances[f]].e) {
      uint32_t k = faces_on_edge[e]++;
      if (k == 0) first[e] = f;
      else if (k == 1) second[e] = f;
    }
  std::vector<uint8_t> orientation(n, 0), visited(n, 0);
  std::vector<uint32_t> queue(n);
  uint32_t rank = 0, head = 0, tail = 0;
  for (uint32_t root = 0; root < n; ++root) {
    if (visited[root]) continue;
    visited[root] = 1;
    orientation[root] = decide(rank++, root, uint8_t(0));
    queue[tail++] = root;
    while (head < tail) {
      uint32_t f = queue[head++];
      const Candidate& c = candidates[instances[f]];
      for (int k = 0; k < 3; ++k) {
        uint32_t e = c.e[k];
        if (faces_on_edge[e] != 2) continue;
        uint32_t g = first[e] == f ? second[e] : first[e];
        if (visited[g]) continue;
        visited[g] = 1;
        const Candidate& d = candidates[instances[g]];
        int slot = d.e[0] == e ? 0 : d.e[1] == e ? 1 : 2;
        // g runs the shared edge against f: runsUp(slot, o_g) != runsUp(k, o_f).
        uint8_t predicted = uint8_t(runsUp(slot, 0) == runsUp(k, orientation[f]));
        orientation[g] = decide(rank++, g, predicted);
        queue[tail++] = g;
      }
    }
  }
  return orientation;
}

}  // namespace

std::vector<uint32_t> windingExceptions(const std::vector<Candidate>& candidates, const std::vector<uint32_t>& instances,
                                        uint32_t edge_count, const std::vector<uint8_t>& orientation) {
  std::vector<uint32_t> exceptions;
  propagate(candidates, instances, edge_count, [&](uint32_t rank, uint32_t face, uint8_t predicted) {
    if (orientation[face] != predicted) exceptions.push_back(rank);
    return orientation[face];
  });
  return exceptions;
}

std::vector<uint8_t> applyWindingExceptions(const std::vector<Candidate>& candidates,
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

void writeWinding(const std::vector<uint32_t>& exceptions, std::vector<uint8_t>& out) {
  out.clear();
  if (exceptions.empty()) return;  // an empty stream means no exception (8.2)
  ByteWriter w(out);
  w.varint(exceptions.size());
  for (size_t k = 0; k < exceptions.size(); ++k) w.varint(k == 0 ? exceptions[0] : exceptions[k] - exceptions[k - 1] - 1);
}

Status readWinding(const uint8_t* data, size_t size, uint64_t face_count, std::vector<uint32_t>& exceptions) {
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

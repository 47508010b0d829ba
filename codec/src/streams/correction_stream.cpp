#include "streams/correction_stream.h"

#include <algorithm>

#include "common/byte_io.h"
#include "prepare/canonical_order.h"

namespace wfc {

void writeCorrections(const Corrections& c, std::vector<uint8_t>& out) {
  out.clear();
  if (c.count() == 0) return;  // an empty stream means no corrections (7.1)
  ByteWriter w(out);
  w.varint(c.removed.size());
  w.varint(c.added.size());
  w.varint(c.explicit_faces.size());
  // removed: first index, then gap - 1 (strictly increasing).
  for (size_t k = 0; k < c.removed.size(); ++k) w.varint(k == 0 ? c.removed[0] : c.removed[k] - c.removed[k - 1] - 1);
  // added: first index, then gap (non-decreasing).
  for (size_t k = 0; k < c.added.size(); ++k) w.varint(k == 0 ? c.added[0] : c.added[k] - c.added[k - 1]);
  for (const CornerTriple& t : c.explicit_faces)
    for (uint32_t v : t) w.varint(v);
}

Status readCorrections(const uint8_t* data, size_t size, const std::vector<uint8_t>& accepted, uint32_t vertex_count,
                       uint64_t triangle_count, Corrections& out) {
  out = Corrections{};
  if (size == 0) return Status::success();
  ByteReader r(data, size, "correction stream");
  const uint64_t candidates = accepted.size();
  // Each entry takes at least one byte, so the remaining size bounds every
  // count before anything is allocated.
  uint64_t n_removed = r.varintAtMost(std::min<uint64_t>(candidates, r.remaining()), "removed count");
  uint64_t n_added = r.varintAtMost(std::min<uint64_t>(triangle_count, r.remaining()), "added count");
  uint64_t n_explicit = r.varintAtMost(std::min<uint64_t>(triangle_count, r.remaining() / 3), "explicit count");
  if (!r.ok()) return r.status();
  if (n_removed + n_added + n_explicit == 0) r.fail(Error::kCorruptStream, "a correction stream with no entry must be empty");
  out.removed.resize(n_removed);
  for (uint64_t k = 0; k < n_removed && r.ok(); ++k) {
    uint64_t base = k == 0 ? 0 : uint64_t(out.removed[k - 1]) + 1;
    uint64_t gap = r.varintAtMost(candidates - 1 - std::min(base, candidates - 1), "removed index gap");
    uint64_t index = base + gap;
    if (r.ok() && (index >= candidates || !accepted[index]))
      r.fail(Error::kCorruptStream, "removed triangle " + std::to_string(index) + " is not a reconstructed face");
    out.removed[k] = uint32_t(index);
  }
  out.added.resize(n_added);
  for (uint64_t k = 0; k < n_added && r.ok(); ++k) {
    uint64_t base = k == 0 ? 0 : out.added[k - 1];
    uint64_t index = base + r.varintAtMost(candidates - 1 - std::min(base, candidates - 1), "added index gap");
    if (r.ok() && index >= candidates) r.fail(Error::kCorruptStream, "added triangle index out of range");
    out.added[k] = uint32_t(index);
  }
  // A candidate is never both removed and added (the encoder would send neither).
  for (size_t i = 0, j = 0; r.ok() && i < out.removed.size(); ++i) {
    while (j < out.added.size() && out.added[j] < out.removed[i]) ++j;
    if (j < out.added.size() && out.added[j] == out.removed[i])
      r.fail(Error::kCorruptStream, "triangle " + std::to_string(out.removed[i]) + " is both removed and added");
  }
  out.explicit_faces.resize(n_explicit);
  for (uint64_t k = 0; k < n_explicit && r.ok(); ++k) {
    CornerTriple& t = out.explicit_faces[k];
    for (uint32_t& v : t) v = uint32_t(r.varintAtMost(vertex_count == 0 ? 0 : vertex_count - 1, "explicit face vertex"));
    if (!r.ok()) break;
    if (vertex_count == 0) r.fail(Error::kCorruptStream, "explicit face in a mesh without vertices");
    else if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
      r.fail(Error::kCorruptStream, "explicit face has three distinct vertices (must be a candidate)");
    else if (smallestRotation(t.data()) != 0)
      r.fail(Error::kCorruptStream, "explicit face is not in its smallest rotation");
    else if (k > 0 && t < out.explicit_faces[k - 1])
      r.fail(Error::kCorruptStream, "explicit faces are not sorted");
  }
  r.expectEnd();
  if (!r.ok()) {
    Status s = r.status();
    out = Corrections{};
    return s;
  }
  return Status::success();
}

}  // namespace wfc

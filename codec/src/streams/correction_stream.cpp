#include "streams/correction_stream.h"

#include <algorithm>

#include "common/ascending_list.h"
#include "common/rans_coder.h"
#include "prepare/canonical_order.h"

namespace wfc {

namespace {

// The correction stream's models (format-spec 7.1).
struct CorrectionModels {
  AscendingListModels removed, added;
  GammaModel explicit_count, first_gap, second, third;
};

}  // namespace

void writeCorrections(const Corrections& c, std::vector<uint8_t>& out) {
  out.clear();
  if (c.count() == 0) return;  // an empty stream means no corrections (7.1)
  RansEncoder e;
  CorrectionModels m;
  encodeAscending(e, m.removed, c.removed, true);
  encodeAscending(e, m.added, c.added, false);  // a repeat adds a duplicate face
  encodeGamma(e, m.explicit_count, uint32_t(c.explicit_faces.size()));
  uint32_t previous = 0;
  // Each in its smallest rotation, so t[1] and t[2] are at least t[0]; the
  // faces sorted, so t[0] never decreases.
  for (const CornerTriple& t : c.explicit_faces) {
    encodeGamma(e, m.first_gap, t[0] - previous);
    encodeGamma(e, m.second, t[1] - t[0]);
    encodeGamma(e, m.third, t[2] - t[0]);
    previous = t[0];
  }
  e.finish(out);
}

Status readCorrections(const uint8_t* data, size_t size, const std::vector<uint8_t>& accepted, uint32_t vertex_count,
                       uint64_t triangle_count, Corrections& out) {
  out = Corrections{};
  if (size == 0) return Status::success();
  RansDecoder d(data, size);
  CorrectionModels m;
  const uint64_t candidates = accepted.size();
  auto fail = [&](const std::string& why) {
    out = Corrections{};
    return Status::failure(Error::kCorruptStream, "correction stream: " + (d.overrun() ? std::string("its bytes end before its last symbol") : why));
  };
  if (!decodeAscending(d, m.removed, candidates, candidates, true, out.removed))
    return fail("removed triangle index out of range");
  for (uint32_t index : out.removed)
    if (!accepted[index]) return fail("removed triangle " + std::to_string(index) + " is not a reconstructed face");
  if (!decodeAscending(d, m.added, triangle_count, candidates, false, out.added))
    return fail("added triangle index out of range");
  // A candidate is never both removed and added (the encoder would send neither).
  for (size_t i = 0, j = 0; i < out.removed.size(); ++i) {
    while (j < out.added.size() && out.added[j] < out.removed[i]) ++j;
    if (j < out.added.size() && out.added[j] == out.removed[i])
      return fail("triangle " + std::to_string(out.removed[i]) + " is both removed and added");
  }
  const uint64_t n_explicit = decodeGamma(d, m.explicit_count);
  if (n_explicit > triangle_count) return fail("more explicit faces than triangles");
  uint64_t previous = 0;
  for (uint64_t k = 0; k < n_explicit; ++k) {
    const uint64_t t0 = previous + decodeGamma(d, m.first_gap);
    const uint64_t t1 = t0 + decodeGamma(d, m.second), t2 = t0 + decodeGamma(d, m.third);
    if (d.overrun()) return fail("its bytes end before its last symbol");
    if (t1 >= vertex_count || t2 >= vertex_count) return fail("explicit face vertex out of range");
    const CornerTriple t = {uint32_t(t0), uint32_t(t1), uint32_t(t2)};
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
      return fail("explicit face has three distinct vertices (must be a candidate)");
    if (smallestRotation(t.data()) != 0) return fail("explicit face is not in its smallest rotation");
    if (k > 0 && t < out.explicit_faces.back()) return fail("explicit faces are not sorted");
    out.explicit_faces.push_back(t);
    previous = t0;
  }
  if (out.count() == 0) return fail("a correction stream with no entry must be empty");
  if (!d.finishedExactly()) return fail("bytes left over, or a bad coder state");
  return Status::success();
}

}  // namespace wfc

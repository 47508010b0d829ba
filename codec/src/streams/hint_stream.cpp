#include "streams/hint_stream.h"

#include <algorithm>

#include "common/ascending_list.h"
#include "common/rans_coder.h"

namespace wfc {

std::vector<uint32_t> edgeFaceNeeds(uint32_t edge_count, const std::vector<EdgeFaceCount>& listed) {
  if (listed.empty()) return {};
  std::vector<uint32_t> need(edge_count, 2);
  for (const EdgeFaceCount& c : listed) need[c.edge] = c.faces;
  return need;
}

namespace {

// The hint stream's models (format-spec 12.1).
struct HintModels {
  AscendingListModels listed;
  GammaModel face_code, decision_count;
  BitModel decision[2];  // [previous decision]
};

}  // namespace

void writeHints(const Hints& hints, std::vector<uint8_t>& out) {
  out.clear();
  if (hints.edge_face_counts.empty() && hints.decisions.empty()) return;  // no hint: empty stream
  RansEncoder e;
  HintModels m;
  std::vector<uint32_t> edges;
  for (const EdgeFaceCount& c : hints.edge_face_counts) edges.push_back(c.edge);
  encodeAscending(e, m.listed, edges, true);
  // 1 -> 0, 3 -> 1, 4 -> 2, ...: 2 never appears.
  for (const EdgeFaceCount& c : hints.edge_face_counts) encodeGamma(e, m.face_code, c.faces == 1 ? 0 : c.faces - 2);
  encodeGamma(e, m.decision_count, uint32_t(hints.decisions.size()));
  uint32_t previous = 0;
  for (uint8_t bit : hints.decisions) {
    m.decision[previous].encode(e, bit);
    previous = bit;
  }
  e.finish(out);
}

Status readHints(const uint8_t* data, size_t size, uint32_t edge_count, uint64_t candidate_count, Hints& hints) {
  hints = Hints{};
  if (size == 0) return Status::success();
  RansDecoder d(data, size);
  HintModels m;
  auto fail = [&](Error code, const std::string& why) {
    hints = Hints{};
    return Status::failure(code, "hint stream: " + (d.overrun() ? std::string("its bytes end before its last symbol") : why));
  };
  std::vector<uint32_t> edges;
  if (!decodeAscending(d, m.listed, edge_count, edge_count, true, edges))
    return fail(Error::kCorruptStream, "listed edge out of range");
  for (uint32_t e : edges) {
    // An edge has at most one face per candidate on it; 2^32 - 1 bounds that.
    const uint64_t code = decodeGamma(d, m.face_code);
    if (code > UINT32_MAX - 2) return fail(Error::kCorruptStream, "edge face count too large");
    hints.edge_face_counts.push_back({e, uint32_t(code == 0 ? 1 : code + 2)});
  }
  const uint64_t n = decodeGamma(d, m.decision_count);
  if (n > candidate_count) return fail(Error::kCorruptStream, "more decisions than candidates");
  uint32_t previous = 0;
  for (uint64_t i = 0; i < n && !d.overrun(); ++i) {
    const uint32_t bit = m.decision[previous].decode(d);
    hints.decisions.push_back(uint8_t(bit));
    previous = bit;
  }
  if (edges.empty() && n == 0) return fail(Error::kCorruptStream, "a hint stream with no hint must be empty");
  if (!d.finishedExactly()) return fail(Error::kCorruptStream, "bytes left over, or a bad coder state");
  return Status::success();
}

}  // namespace wfc

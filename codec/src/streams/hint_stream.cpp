#include "streams/hint_stream.h"

#include <algorithm>

#include "common/byte_io.h"

namespace wfc {

std::vector<uint32_t> edgeFaceNeeds(uint32_t edge_count, const std::vector<EdgeFaceCount>& listed) {
  if (listed.empty()) return {};
  std::vector<uint32_t> need(edge_count, 2);
  for (const EdgeFaceCount& c : listed) need[c.edge] = c.faces;
  return need;
}

void writeHints(const Hints& hints, std::vector<uint8_t>& out) {
  out.clear();
  if (hints.edge_face_counts.empty() && hints.decisions.empty()) return;  // no hint: empty stream
  ByteWriter w(out);
  w.varint(hints.edge_face_counts.size());
  for (size_t k = 0; k < hints.edge_face_counts.size(); ++k) {
    const EdgeFaceCount& c = hints.edge_face_counts[k];
    w.varint(k == 0 ? c.edge : c.edge - hints.edge_face_counts[k - 1].edge - 1);
    // 1 -> 0, 3 -> 1, 4 -> 2, ...: 2 never appears.
    w.varint(c.faces == 1 ? 0 : c.faces - 2);
  }
  const std::vector<uint8_t>& bits = hints.decisions;
  w.varint(bits.size());
  // Packed least significant bit first; the last byte's unused bits are zero.
  for (size_t i = 0; i < bits.size(); i += 8) {
    uint8_t byte = 0;
    for (size_t k = 0; k < 8 && i + k < bits.size(); ++k) byte |= uint8_t(bits[i + k] ? 1u << k : 0);
    w.u8(byte);
  }
}

Status readHints(const uint8_t* data, size_t size, uint32_t edge_count, uint64_t candidate_count, Hints& hints) {
  hints = Hints{};
  if (size == 0) return Status::success();
  ByteReader r(data, size, "hint stream");
  // Two bytes at least per listed edge: the count bounds the allocation.
  uint64_t listed = r.varintAtMost(std::min<uint64_t>(edge_count, r.remaining() / 2), "edge count list length");
  hints.edge_face_counts.resize(r.ok() ? listed : 0);
  uint64_t next_min = 0;
  for (uint64_t k = 0; k < listed && r.ok(); ++k) {
    uint64_t edge = next_min + r.varintAtMost(edge_count, "edge gap");
    if (r.ok() && edge >= edge_count) r.fail(Error::kCorruptStream, "listed edge out of range");
    // An edge has at most one face per candidate on it; 2^32 - 1 bounds that.
    uint64_t code = r.varintAtMost(UINT32_MAX - 2, "edge face count");
    hints.edge_face_counts[k] = {uint32_t(edge), uint32_t(code == 0 ? 1 : code + 2)};
    next_min = edge + 1;
  }
  uint64_t n = r.varintAtMost(std::min<uint64_t>(candidate_count, uint64_t(r.remaining()) * 8), "decision count");
  if (r.ok() && listed == 0 && n == 0) r.fail(Error::kCorruptStream, "a hint stream with no hint must be empty");
  if (r.ok() && r.remaining() != (n + 7) / 8)
    r.fail(Error::kCorruptStream, std::to_string(r.remaining()) + " bytes for " + std::to_string(n) + " decisions");
  if (r.ok()) hints.decisions.resize(n);
  for (uint64_t i = 0; i < n && r.ok(); i += 8) {
    uint8_t byte = r.u8();
    for (uint64_t k = 0; k < 8; ++k) {
      if (i + k < n) hints.decisions[i + k] = (byte >> k) & 1;
      else if ((byte >> k) & 1) r.fail(Error::kReservedBitsSet, "padding bits of the last decision byte are set");
    }
  }
  if (!r.ok()) {
    hints = Hints{};
    return r.status();
  }
  return Status::success();
}

}  // namespace wfc

#include "decision_codec.h"

#include <algorithm>

#include "byte_io.h"

namespace wfc {

void writeDecisions(const std::vector<uint8_t>& bits, std::vector<uint8_t>& out) {
  out.clear();
  if (bits.empty()) return;  // no decision: empty stream
  ByteWriter w(out);
  w.varint(bits.size());
  // Packed least significant bit first; the last byte's unused bits are zero.
  for (size_t i = 0; i < bits.size(); i += 8) {
    uint8_t byte = 0;
    for (size_t k = 0; k < 8 && i + k < bits.size(); ++k) byte |= uint8_t(bits[i + k] ? 1u << k : 0);
    w.u8(byte);
  }
}

Status readDecisions(const uint8_t* data, size_t size, uint64_t max_count, std::vector<uint8_t>& bits) {
  bits.clear();
  if (size == 0) return Status::success();
  ByteReader r(data, size, "decision stream");
  uint64_t n = r.varintAtMost(std::min<uint64_t>(max_count, uint64_t(r.remaining()) * 8), "decision count");
  if (r.ok() && n == 0) r.fail(Error::kCorruptStream, "a decision stream with no decision must be empty");
  if (r.ok() && r.remaining() != (n + 7) / 8)
    r.fail(Error::kCorruptStream, std::to_string(r.remaining()) + " bytes for " + std::to_string(n) + " decisions");
  if (!r.ok()) return r.status();
  bits.resize(n);
  for (uint64_t i = 0; i < n; i += 8) {
    uint8_t byte = r.u8();
    for (uint64_t k = 0; k < 8; ++k) {
      if (i + k < n) bits[i + k] = (byte >> k) & 1;
      else if ((byte >> k) & 1) r.fail(Error::kReservedBitsSet, "padding bits of the last decision byte are set");
    }
  }
  if (!r.ok()) {
    bits.clear();
    return r.status();
  }
  return Status::success();
}

}  // namespace wfc

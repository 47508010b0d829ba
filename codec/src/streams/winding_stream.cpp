#include "streams/winding_stream.h"

#include <algorithm>

#include "common/byte_io.h"

namespace wfc {

void writeWinding(const WindingHints& hints, std::vector<uint8_t>& out) {
  out.clear();
  if (hints.count() == 0) return;  // an empty stream: no twisted edge, no flipped component (8.2)
  ByteWriter w(out);
  for (const std::vector<uint32_t>* list : {&hints.twisted_edges, &hints.flipped_components}) {
    w.varint(list->size());
    for (size_t k = 0; k < list->size(); ++k) w.varint(k == 0 ? (*list)[0] : (*list)[k] - (*list)[k - 1] - 1);
  }
}

Status readWinding(const uint8_t* data, size_t size, uint32_t edge_count, uint64_t face_count, WindingHints& hints) {
  hints = WindingHints{};
  if (size == 0) return Status::success();
  ByteReader r(data, size, "winding stream");
  std::vector<uint32_t>* lists[2] = {&hints.twisted_edges, &hints.flipped_components};
  const uint64_t bounds[2] = {edge_count, face_count};
  const char* names[2] = {"twisted edge", "flipped component"};
  for (int l = 0; l < 2 && r.ok(); ++l) {
    // A byte at least per entry bounds the allocation.
    uint64_t n = r.varintAtMost(std::min<uint64_t>(bounds[l], r.remaining()), names[l]);
    lists[l]->resize(r.ok() ? n : 0);
    uint64_t next_min = 0;
    for (uint64_t k = 0; k < n && r.ok(); ++k) {
      uint64_t value = next_min + r.varintAtMost(bounds[l], names[l]);
      if (r.ok() && value >= bounds[l]) r.fail(Error::kCorruptStream, std::string(names[l]) + " out of range");
      (*lists[l])[k] = uint32_t(value);
      next_min = value + 1;
    }
  }
  if (r.ok() && hints.count() == 0) r.fail(Error::kCorruptStream, "a winding stream with no entry must be empty");
  r.expectEnd();
  if (!r.ok()) {
    hints = WindingHints{};
    return r.status();
  }
  return Status::success();
}

}  // namespace wfc

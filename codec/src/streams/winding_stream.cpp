#include "streams/winding_stream.h"

#include "common/ascending_list.h"
#include "common/rans_coder.h"

namespace wfc {

void writeWinding(const WindingHints& hints, std::vector<uint8_t>& out) {
  out.clear();
  if (hints.count() == 0) return;  // an empty stream: no twisted edge, no flipped component (8.2)
  RansEncoder e;
  AscendingListModels twisted, flipped;
  encodeAscending(e, twisted, hints.twisted_edges, true);
  encodeAscending(e, flipped, hints.flipped_components, true);
  e.finish(out);
}

Status readWinding(const uint8_t* data, size_t size, uint32_t edge_count, uint64_t face_count, WindingHints& hints) {
  hints = WindingHints{};
  if (size == 0) return Status::success();
  RansDecoder d(data, size);
  AscendingListModels twisted, flipped;
  const char* why = nullptr;
  if (!decodeAscending(d, twisted, edge_count, edge_count, true, hints.twisted_edges))
    why = "twisted edge out of range";
  else if (!decodeAscending(d, flipped, face_count, face_count, true, hints.flipped_components))
    why = "flipped component out of range";
  else if (hints.count() == 0)
    why = "a winding stream with no entry must be empty";
  else if (!d.finishedExactly())
    why = d.overrun() ? "its bytes end before its last symbol" : "bytes left over, or a bad coder state";
  if (why) {
    hints = WindingHints{};
    return Status::failure(Error::kCorruptStream, std::string("winding stream: ") + (d.overrun() ? "its bytes end before its last symbol" : why));
  }
  return Status::success();
}

}  // namespace wfc

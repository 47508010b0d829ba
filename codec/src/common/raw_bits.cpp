#include "common/raw_bits.h"

#include <string>

#include "common/byte_io.h"

namespace wfc {

void writeRansWithRawBits(const RansEncoder& rc, const RawBitWriter& raw, std::vector<uint8_t>& out) {
  std::vector<uint8_t> coded;
  rc.finish(coded);
  out.clear();
  ByteWriter w(out);
  w.varint(coded.size());
  w.bytes(coded.data(), coded.size());
  raw.finish(out);
}

Status splitRansAndRawBits(const uint8_t* data, size_t size, const char* what, RansAndRawParts& parts) {
  parts = RansAndRawParts{};
  // The container delimits the stream: bytes missing inside it are a
  // corrupt stream, not a truncated input (format-spec 14).
  ByteReader r(data, size, what);
  const uint64_t rans_size = r.varint();
  if (!r.ok())
    return Status::failure(Error::kCorruptStream, std::string(what) + ": the size of its rANS part is cut off or malformed");
  if (rans_size > r.remaining())
    return Status::failure(Error::kCorruptStream, std::string(what) + ": its rANS part has " +
                                                      std::to_string(rans_size) + " bytes, " +
                                                      std::to_string(r.remaining()) + " follow");
  parts.rans = data + r.offset();
  parts.rans_size = size_t(rans_size);
  parts.raw = parts.rans + parts.rans_size;
  parts.raw_size = r.remaining() - parts.rans_size;
  return Status::success();
}

}  // namespace wfc

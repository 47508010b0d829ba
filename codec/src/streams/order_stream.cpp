#include "streams/order_stream.h"

#include "common/byte_io.h"

namespace wfc {

void writeOrder(const std::vector<uint32_t>& vertex_of_canonical, const std::vector<uint64_t>& face_codes,
                std::vector<uint8_t>& out) {
  out.clear();
  ByteWriter w(out);
  for (uint32_t v : vertex_of_canonical) w.varint(v);
  for (uint64_t code : face_codes) w.varint(code);
}

Status readOrder(const uint8_t* data, size_t size, uint32_t vertex_count, uint64_t face_count,
                 std::vector<uint32_t>& vertex_of_canonical, std::vector<uint64_t>& face_codes) {
  vertex_of_canonical.clear();
  face_codes.clear();
  if (uint64_t(vertex_count) + face_count > size)
    return Status::failure(Error::kCorruptStream, "order stream: " + std::to_string(size) + " bytes cannot hold " +
                                                      std::to_string(vertex_count) + " vertices and " +
                                                      std::to_string(face_count) + " faces");
  ByteReader r(data, size, "order stream");
  std::vector<uint8_t> seen(vertex_count, 0);
  vertex_of_canonical.resize(vertex_count);
  for (uint32_t i = 0; i < vertex_count && r.ok(); ++i) {
    uint32_t v = uint32_t(r.varintAtMost(vertex_count - 1, "vertex index"));
    if (r.ok() && seen[v]) r.fail(Error::kCorruptStream, "vertex order is not a permutation");
    seen[v] = 1;
    vertex_of_canonical[i] = v;
  }
  std::vector<uint8_t> face_seen(r.ok() ? face_count : 0, 0);
  face_codes.resize(r.ok() ? face_count : 0);
  for (uint64_t k = 0; k < face_count && r.ok(); ++k) {
    uint64_t code = r.varintAtMost(face_count * 3 - 1, "face code");
    if (r.ok() && face_seen[code / 3]) r.fail(Error::kCorruptStream, "face order is not a permutation");
    face_seen[code / 3] = 1;
    face_codes[k] = code;
  }
  r.expectEnd();
  if (!r.ok()) {
    vertex_of_canonical.clear();
    face_codes.clear();
    return r.status();
  }
  return Status::success();
}

}  // namespace wfc

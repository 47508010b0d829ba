// Bytes of hand-made streams in tests: LEB128 varints (format-spec 2.2).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <vector>

#include "common/byte_io.h"

namespace wfc_test {

inline std::vector<uint8_t> varints(std::initializer_list<uint64_t> values) {
  std::vector<uint8_t> out;
  wfc::ByteWriter w(out);
  for (uint64_t v : values) w.varint(v);
  return out;
}

}  // namespace wfc_test

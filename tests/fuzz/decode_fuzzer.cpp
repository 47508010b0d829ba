// libFuzzer target: decode arbitrary bytes. The decoder must return an error
// or a mesh that keeps the rules (decode_check.h).
#include <cstddef>
#include <cstdint>

#include "decode_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  wfc_fuzz::checkDecode(data, size);
  return 0;
}

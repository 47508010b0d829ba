// libFuzzer target, structure-aware: the input is a raw container
// (raw_container.h: the header's fixed fields and each stream's bytes before
// zstd). The target wraps every stream in a fresh zstd frame with correct
// sizes and CRCs, so the damage the fuzzer makes reaches the stream parsers
// and the reconstruction instead of stopping at a checksum. Seeds: valid
// streams converted with `fuzz_raw_convert` (tests/fuzz/README.md).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "decode_check.h"
#include "raw_container.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  wfc_test::RawContainer container;
  if (!wfc_test::parseRaw(data, size, container)) return 0;
  std::vector<uint8_t> stream;
  if (!wfc_test::packStream(container, stream)) return 0;
  wfc_fuzz::checkDecode(stream.data(), stream.size());
  return 0;
}

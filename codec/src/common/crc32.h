// CRC-32 as in ISO-HDLC / zlib / PNG (reflected polynomial 0xEDB88320,
// initial value and final xor 0xFFFFFFFF); format-spec section 2.3.
#pragma once

#include <cstddef>
#include <cstdint>

namespace wfc {

uint32_t crc32(const uint8_t* data, size_t size);

}  // namespace wfc

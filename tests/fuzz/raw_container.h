// Raw containers: a wfc stream with its streams decompressed, for tests and
// fuzzers that damage the bytes the stream parsers see (not the CRCs, not the
// zstd frames). pack() re-wraps every raw stream in a fresh zstd frame and
// recomputes the stream table and both kinds of CRC, so the container checks
// (format-spec 14, items 1 to 20) pass and the damage reaches items 21 to 30.
//
// Serialized layout (the input of the fuzz_decode_raw target):
//   44 bytes   the header's fixed fields, as in format-spec 3.1 (magic to
//              grid_step); the magic is rewritten by pack()
//   per stream (six):
//     u32      raw length n (little-endian; clamped to the bytes left)
//     n bytes  the raw stream
// Bytes after the last stream are ignored.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace wfc_test {

constexpr size_t kFixedHeaderBytes = 44;
constexpr int kStreams = 6;  // format-spec 3.4

struct RawContainer {
  uint8_t fixed[kFixedHeaderBytes] = {};  // header bytes 0..43 (magic .. grid_step)
  std::array<std::vector<uint8_t>, kStreams> raw;

  uint8_t version() const { return fixed[4]; }
};

// A valid wfc stream -> its raw container. False when the stream is not a
// well-formed container of the format version (its streams must
// decompress).
bool unpackStream(const uint8_t* data, size_t size, RawContainer& out);

// Raw container -> a wfc stream whose container layer is valid: zstd frames
// (level 1) with their sizes and CRCs in the table, and the header CRC. Any
// version byte is kept as it is (the decoder rejects all but its own).
bool packStream(const RawContainer& container, std::vector<uint8_t>& out);

// Serialized form, as described above.
void serializeRaw(const RawContainer& container, std::vector<uint8_t>& out);
bool parseRaw(const uint8_t* data, size_t size, RawContainer& out);

}  // namespace wfc_test

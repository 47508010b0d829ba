// Raw containers: a wfc stream taken apart into its header fields and its
// streams, for tests and fuzzers that damage what the stream parsers see
// rather than what the checksum covers. packStream() writes the fields back
// as a valid container (varint counts, the stream sizes, a correct CRC-32),
// so the container checks (format-spec 14, items 1 to 12) pass and the
// damage reaches the streams.
//
// Serialized layout (the input of the fuzz_decode_raw target):
//   8 bytes    magic (rewritten by pack), version, flags, quantization_bits,
//              reconstruction
//   16 bytes   vertex, triangle, edge and correction counts (u32 each,
//              little-endian)
//   20 bytes   grid origin (3 x f32) and step (f64); written only when
//              FLOAT_POSITIONS is clear
//   per stream (six):
//     u32      length n (little-endian; clamped to the bytes left)
//     n bytes  the stream
//   then, optionally, per attribute (format-spec 16.2; at most 255):
//     u32      length, then the descriptor's bytes without its stream size
//     u32      length, then the attribute's stream
// Bytes after the last complete attribute are ignored. packStream writes
// the attribute count and the descriptors after the six stream sizes when
// there is an attribute, whatever the ATTRIBUTES flag says.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace wfc_test {

constexpr size_t kFixedHeaderBytes = 44;  // the serialized fields before the streams
constexpr int kStreams = 6;               // format-spec 3.4

struct RawContainer {
  // 0..7: magic, version, flags, quantization_bits, reconstruction;
  // 8..23: the four counts (u32 LE); 24..43: grid origin and step.
  uint8_t fixed[kFixedHeaderBytes] = {};
  std::array<std::vector<uint8_t>, kStreams> raw;
  std::vector<std::vector<uint8_t>> attribute_fields;  // each descriptor without its stream size
  std::vector<std::vector<uint8_t>> attribute_raw;     // each attribute's stream

  uint8_t version() const { return fixed[4]; }
};

// A valid wfc stream -> its parts. False when the stream is not a
// well-formed container.
bool unpackStream(const uint8_t* data, size_t size, RawContainer& out);

// Parts -> a wfc stream whose container layer is valid: the counts as
// varints, the streams' sizes, the checksum. Any version byte is kept as it
// is (the decoder rejects all but its own).
bool packStream(const RawContainer& container, std::vector<uint8_t>& out);

// Serialized form, as described above.
void serializeRaw(const RawContainer& container, std::vector<uint8_t>& out);
bool parseRaw(const uint8_t* data, size_t size, RawContainer& out);

}  // namespace wfc_test

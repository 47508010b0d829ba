// Raw containers: a wfc stream with its streams decompressed, for tests and
// fuzzers that damage the bytes the stream parsers see (not the CRCs, not the
// zstd frames). pack() re-wraps every raw stream in a fresh zstd frame and
// recomputes the stream table and both kinds of CRC, so the container checks
// (format-spec 13, items 1 to 17) pass and the damage reaches items 18 to 25.
//
// Serialized layout (the input of the fuzz_decode_raw target):
//   44 bytes   the header's fixed fields, as in format-spec 3.1 (magic to
//              grid_step); the magic is rewritten by pack()
//   per stream of the version (5 in version 1, 6 in versions 2 to 4):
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
constexpr int kMaxStreams = 6;

struct RawContainer {
  uint8_t fixed[kFixedHeaderBytes] = {};  // header bytes 0..43 (magic .. grid_step)
  std::array<std::vector<uint8_t>, kMaxStreams> raw;

  uint8_t version() const { return fixed[4]; }
  int streamCount() const { return version() == 1 ? 5 : 6; }
};

// Versions with a container layout these functions know: 1, and 2 to 4
// (versions 3 and 4 changed what is inside the edge and vertex streams, not
// the container). A version added to the codec must be added here too.
constexpr uint8_t kMaxKnownVersion = 4;
inline bool knownVersion(uint8_t version) { return version >= 1 && version <= kMaxKnownVersion; }

// A valid wfc stream (version 1 to 4) -> its raw container. False when the
// stream is not a well-formed container (its streams must decompress).
bool unpackStream(const uint8_t* data, size_t size, RawContainer& out);

// Raw container -> a wfc stream whose container layer is valid: zstd frames
// (level 1) with their sizes and CRCs in the table, and the header CRC.
// False when the version is not one of knownVersion.
bool packStream(const RawContainer& container, std::vector<uint8_t>& out);

// Serialized form, as described above.
void serializeRaw(const RawContainer& container, std::vector<uint8_t>& out);
bool parseRaw(const uint8_t* data, size_t size, RawContainer& out);

}  // namespace wfc_test

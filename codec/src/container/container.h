// The container (format-spec section 3): header, stream table, and the
// streams as zstd frames. The only file that talks to zstd.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "wfc/wfc.h"

namespace wfc {

constexpr uint8_t kMagic[4] = {'W', 'F', 'C', 0x1A};
// The one format version this code writes and reads. Until a release is
// tagged, a format change replaces it (format-spec 1.3): the decoder reads
// no other version.
constexpr uint8_t kFormatVersion = 4;
constexpr int kStreamCount = StreamInfo::kStreamCount;
enum StreamId {
  kVertexStream = 0,
  kEdgeStream = 1,
  kCorrectionStream = 2,
  kWindingStream = 3,
  kOrderStream = 4,
  kHintStream = 5
};
// Header bytes: 44 fixed, 12 per stream table entry, 4 of checksum.
constexpr size_t kHeaderBytes = 44 + 12 * size_t(kStreamCount) + 4;

// Header flags (format-spec 3.2).
constexpr uint8_t kFlagKeepOrder = 1 << 0;
constexpr uint8_t kFlagFloatPositions = 1 << 1;
constexpr uint8_t kFlagExplicitGrid = 1 << 2;
constexpr uint8_t kReservedFlags = 0xF8;

// A zstd frame inflates at most 2^15 times (RLE blocks: 4 bytes per 128 KiB).
constexpr uint32_t kZstdFrameMagic = 0xFD2FB528u;
constexpr uint64_t kMaxExpansion = uint64_t(1) << 15;

struct Header {
  uint8_t version = kFormatVersion;
  uint8_t flags = 0;
  uint8_t quantization_bits = 0;
  uint8_t reconstruction = 0;
  uint32_t vertex_count = 0;
  uint32_t triangle_count = 0;
  uint32_t edge_count = 0;
  uint32_t correction_count = 0;
  float grid_origin[3] = {0, 0, 0};
  double grid_step = 0;
  uint32_t stored_size[kStreamCount] = {};
  uint32_t raw_size[kStreamCount] = {};
  uint32_t crc32[kStreamCount] = {};
};

using RawStreams = std::array<std::vector<uint8_t>, kStreamCount>;

// zstd_level: 1..22. Fills the header's stream table.
Status writeContainer(Header header, const RawStreams& streams, int zstd_level, std::vector<uint8_t>& out);

// Parses and validates the header alone (magic, version, reserved bits,
// field ranges, header checksum, total size).
Status readHeader(const uint8_t* data, size_t size, Header& header);

// readHeader, then checks every stream's checksum and decompresses it.
Status readContainer(const uint8_t* data, size_t size, const DecodeLimits& limits, Header& header,
                     RawStreams& streams);

StreamInfo streamInfoOf(const Header& header);

// Bytes a raw stream takes as stored (0 for an empty one): what the encoder
// weighs when it chooses between equivalent ways to say something.
uint64_t compressedSize(const std::vector<uint8_t>& raw, int zstd_level);

}  // namespace wfc

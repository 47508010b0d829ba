// The container (format-spec section 3): a compact header, the six streams
// as they are, and one CRC-32 over everything before it.
//
// Why no zstd frame around the streams any more: every stream is entropy
// coded by the codec itself (common/rans_coder.h), so a general-purpose
// compressor finds nothing left to take (the vertex and edge streams of
// format 4 grew by a few bytes in their frames), while its frames, its
// per-stream table entries and its 90 KB decoder context cost more than
// the smallest meshes' streams. Decoding needs no third-party library.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "wfc/wfc.h"

namespace wfc {

constexpr uint8_t kMagic[4] = {'W', 'F', 'C', 0x1A};
// The one format version this code writes and reads. Until a release is
// tagged, a format change replaces it (format-spec 1.3): the decoder reads
// no other version.
constexpr uint8_t kFormatVersion = 9;
constexpr int kStreamCount = StreamInfo::kStreamCount;
enum StreamId {
  kVertexStream = 0,
  kEdgeStream = 1,
  kCorrectionStream = 2,
  kWindingStream = 3,
  kOrderStream = 4,
  kHintStream = 5
};

// Header flags (format-spec 3.2).
constexpr uint8_t kFlagKeepOrder = 1 << 0;
constexpr uint8_t kFlagFloatPositions = 1 << 1;
constexpr uint8_t kFlagExplicitGrid = 1 << 2;
constexpr uint8_t kFlagAttributes = 1 << 3;
constexpr uint8_t kFlagCopies = 1 << 4;  // the vertex stream codes copies (9.1.8)
constexpr uint8_t kReservedFlags = 0xE0;

// How an attribute's values are coded (format-spec 16.2).
enum AttributeCoding : uint8_t {
  kCodingRaw = 0,         // the values' bytes as they are (16.5)
  kCodingGrid = 1,        // float32 on a grid of its own, predicted along the faces (16.3)
  kCodingInteger = 2,     // integers minus their minimum, predicted along the faces (16.3)
  kCodingOctahedral = 3,  // unit normals on an octahedral grid, predicted from the faces (16.4)
};
constexpr uint8_t kAttributeCodingCount = 4;
constexpr size_t kMaxAttributes = 255;
constexpr size_t kMaxAttributeNameBytes = 255;

// A view of the streams inside the caller's buffer (no copy).
struct StreamView {
  const uint8_t* data = nullptr;
  size_t size = 0;
};

// An attribute descriptor of the header (format-spec 3.1, 16.2).
struct AttributeHeader {
  std::string name;
  AttributeKind kind = AttributeKind::kGeneric;
  AttributeType type = AttributeType::kFloat32;
  uint8_t components = 1;
  uint8_t coding = kCodingRaw;
  uint8_t bits = 0;                // grid, octahedral
  float origin[4] = {0, 0, 0, 0};  // grid: per component
  double step = 0;                 // grid
  int64_t min_value = 0;           // integer: the smallest value
  uint32_t value_range = 0;        // integer: largest - smallest, < 2^31
  uint32_t stream_size = 0;
  StreamView stream;               // filled by readContainer
};

// The fixed part of the header (magic, version, flags, quantization bits,
// reconstruction), the grid (quantized positions only) and the checksum.
constexpr size_t kFixedHeaderBytes = 8;
constexpr size_t kGridBytes = 20;
constexpr size_t kChecksumBytes = 4;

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
  uint32_t stream_size[kStreamCount] = {};
  std::vector<AttributeHeader> attributes;  // with kFlagAttributes only
  // Filled by readHeader: bytes of the header (fields up to the last
  // stream size) and of the whole stream.
  size_t header_bytes = 0;
  size_t total_bytes = 0;
};

using Streams = std::array<StreamView, kStreamCount>;
using RawStreams = std::array<std::vector<uint8_t>, kStreamCount>;

// Fills the header's stream sizes (the six streams', and each attribute's
// from attribute_streams) and writes header, streams and checksum.
Status writeContainer(Header header, const RawStreams& streams,
                      const std::vector<std::vector<uint8_t>>& attribute_streams, std::vector<uint8_t>& out);
inline Status writeContainer(const Header& header, const RawStreams& streams, std::vector<uint8_t>& out) {
  return writeContainer(header, streams, {}, out);
}

// The working memory of an attribute's decoding and its values, per vertex
// (format-spec 13): its cells, contexts and decoded values, and for normals
// the predicted directions.
uint64_t attributeBytesPerVertex(const AttributeHeader& attribute);

// Parses and validates the header (magic, version, field ranges, the total
// size, the checksum over the whole stream, reserved bits).
Status readHeader(const uint8_t* data, size_t size, Header& header);

// readHeader, then the caller's limits and the stream sizes the header's
// counts allow; streams point into data.
Status readContainer(const uint8_t* data, size_t size, const DecodeLimits& limits, Header& header,
                     Streams& streams);

// Working memory per candidate the 3-cycle listing finds (the candidate, its
// reconstruction state, room for doubling; format-spec 13).
constexpr uint64_t kBytesPerCandidate = 40;

// The candidates the caller's max_memory_bytes leaves room for once the
// counts' own memory (checked by readContainer) is taken: the listing stops
// with kLimitExceeded past it, so a graph with more 3-cycles than its
// triangles cannot take more memory than the caller allowed, while a real
// mesh, whose candidates are about its triangles, is not refused up front.
uint64_t candidateBudget(const Header& header, const DecodeLimits& limits);

// What max_memory_bytes leaves the propagation's phase 2 once the counts'
// memory and the candidates listed (40 bytes each) are taken: format-spec
// 13's max_memory_bytes - B - 40 C. candidates must be within
// candidateBudget (the listing stops there).
uint64_t phase2Budget(const Header& header, const DecodeLimits& limits, uint64_t candidates);

StreamInfo streamInfoOf(const Header& header);

}  // namespace wfc

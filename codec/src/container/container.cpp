#include "container/container.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "common/byte_io.h"
#include "common/crc32.h"

namespace wfc {
namespace {

const char* streamName(int s) { return StreamInfo{}.stream_names[s]; }

// A count field: a varint that must fit in 32 bits.
uint32_t readCount(ByteReader& r, const char* field) { return uint32_t(r.varintAtMost(UINT32_MAX, field)); }

uint64_t zigzag(int64_t v) { return (uint64_t(v) << 1) ^ uint64_t(v >> 63); }
int64_t unzigzag(uint64_t v) { return int64_t(v >> 1) ^ -int64_t(v & 1); }

void writeHeaderFields(const Header& h, std::vector<uint8_t>& out) {
  ByteWriter w(out);
  w.bytes(kMagic, 4);
  w.u8(h.version);
  w.u8(h.flags);
  w.u8(h.quantization_bits);
  w.u8(h.reconstruction);
  w.varint(h.vertex_count);
  w.varint(h.triangle_count);
  w.varint(h.edge_count);
  w.varint(h.correction_count);
  if (!(h.flags & kFlagFloatPositions)) {
    for (float o : h.grid_origin) w.f32(o);
    w.f64(h.grid_step);
  }
  for (uint32_t size : h.stream_size) w.varint(size);
  if (!(h.flags & kFlagAttributes)) return;
  // Format-spec 3.1 and 16.2: the count, then each descriptor.
  w.varint(h.attributes.size());
  for (const AttributeHeader& a : h.attributes) {
    w.u8(uint8_t(a.kind));
    w.u8(uint8_t(a.type));
    w.u8(a.components);
    w.u8(a.coding);
    w.varint(a.name.size());
    w.bytes(reinterpret_cast<const uint8_t*>(a.name.data()), a.name.size());
    if (a.coding == kCodingGrid) {
      w.u8(a.bits);
      for (int c = 0; c < a.components; ++c) w.f32(a.origin[c]);
      w.f64(a.step);
    } else if (a.coding == kCodingInteger) {
      w.varint(zigzag(a.min_value));
      w.varint(a.value_range);
    } else if (a.coding == kCodingOctahedral) {
      w.u8(a.bits);
    }
    w.varint(a.stream_size);
  }
}

// The smallest and largest value of an integer type.
void integerTypeRange(AttributeType type, int64_t& lo, int64_t& hi) {
  switch (type) {
    case AttributeType::kInt8: lo = INT8_MIN, hi = INT8_MAX; return;
    case AttributeType::kUint8: lo = 0, hi = UINT8_MAX; return;
    case AttributeType::kInt16: lo = INT16_MIN, hi = INT16_MAX; return;
    case AttributeType::kUint16: lo = 0, hi = UINT16_MAX; return;
    case AttributeType::kInt32: lo = INT32_MIN, hi = INT32_MAX; return;
    case AttributeType::kUint32: lo = 0, hi = UINT32_MAX; return;
    case AttributeType::kFloat32: lo = hi = 0; return;
  }
}

// Reads one descriptor's fields (16.2); their meaning is checked after the
// checksum (checkAttribute).
void readAttributeFields(ByteReader& r, AttributeHeader& a) {
  a.kind = AttributeKind(r.u8());
  a.type = AttributeType(r.u8());
  a.components = r.u8();
  a.coding = r.u8();
  const uint64_t name_bytes = r.varintAtMost(kMaxAttributeNameBytes, "attribute name length");
  for (uint64_t i = 0; i < name_bytes && r.ok(); ++i) a.name.push_back(char(r.u8()));
  if (a.coding == kCodingGrid) {
    a.bits = r.u8();
    for (int c = 0; c < std::min<int>(a.components, 4); ++c) a.origin[c] = r.f32();
    a.step = r.f64();
  } else if (a.coding == kCodingInteger) {
    a.min_value = unzigzag(r.varint());
    a.value_range = uint32_t(r.varintAtMost(INT32_MAX, "attribute value range"));
  } else if (a.coding == kCodingOctahedral) {
    a.bits = r.u8();
  }
  a.stream_size = readCount(r, "attribute stream size");
}

Status corruptAttribute(size_t i, const std::string& why) {
  return Status::failure(Error::kCorruptStream, "header: attribute " + std::to_string(i) + ": " + why);
}

// The rules of 16.2 for descriptor i.
Status checkAttribute(size_t i, const AttributeHeader& a) {
  if (uint8_t(a.kind) > uint8_t(AttributeKind::kGeneric)) return corruptAttribute(i, "unknown kind");
  if (uint8_t(a.type) > uint8_t(AttributeType::kUint32)) return corruptAttribute(i, "unknown type");
  if (a.components < 1 || a.components > 4) return corruptAttribute(i, "components must be 1..4");
  if (a.coding >= kAttributeCodingCount) return corruptAttribute(i, "unknown coding");
  // A normal has one shape whatever its coding: the encoder takes no other.
  if (a.kind == AttributeKind::kNormal && (a.type != AttributeType::kFloat32 || a.components != 3))
    return corruptAttribute(i, "a normal must be 3 float32 components");
  const bool is_float = a.type == AttributeType::kFloat32;
  switch (a.coding) {
    case kCodingGrid:
      if (!is_float) return corruptAttribute(i, "grid coding of an integer type");
      if (a.bits < 1 || a.bits > 30) return corruptAttribute(i, "grid bits must be 1..30");
      for (int c = 0; c < a.components; ++c)
        if (!std::isfinite(a.origin[c])) return corruptAttribute(i, "grid origin is not finite");
      if (!std::isfinite(a.step) || !(a.step > 0)) return corruptAttribute(i, "grid step must be finite and positive");
      break;
    case kCodingInteger: {
      if (is_float) return corruptAttribute(i, "integer coding of float32");
      int64_t lo, hi;
      integerTypeRange(a.type, lo, hi);
      if (a.min_value < lo || a.min_value > hi || int64_t(a.value_range) > hi - a.min_value)
        return corruptAttribute(i, "integer range outside its type");
      break;
    }
    case kCodingOctahedral:
      if (a.kind != AttributeKind::kNormal) return corruptAttribute(i, "octahedral coding of something other than a normal");
      if (a.bits < 2 || a.bits > 16) return corruptAttribute(i, "octahedral bits must be 2..16");
      break;
    default:
      break;
  }
  return Status::success();
}

// Bytes of the decoder's working memory a header's counts ask for, at most,
// before the 3-cycle listing (format-spec 13's B): per vertex, edge and
// triangle, what the decoder's arrays hold for it, with room for vectors
// that grow by doubling. Checked against DecodeLimits::max_memory_bytes
// before anything is decoded; what remains bounds the candidates
// (candidateBudget), and what they leave phase 2 (phase2Budget).
uint64_t memoryBeforeListing(const Header& h) {
  uint64_t per_vertex = 96;
  for (const AttributeHeader& a : h.attributes) per_vertex += attributeBytesPerVertex(a);
  return per_vertex * uint64_t(h.vertex_count) + 72 * uint64_t(h.edge_count) + 40 * uint64_t(h.triangle_count) +
         (uint64_t(1) << 20);
}

}  // namespace

uint64_t attributeBytesPerVertex(const AttributeHeader& a) {
  return 16 * uint64_t(a.components) + (a.coding == kCodingOctahedral ? 32 : 0);
}

Status writeContainer(Header header, const RawStreams& streams,
                      const std::vector<std::vector<uint8_t>>& attribute_streams, std::vector<uint8_t>& out) {
  uint64_t payload = 0;
  for (int s = 0; s < kStreamCount; ++s) {
    if (streams[s].size() > UINT32_MAX)
      return Status::failure(Error::kUnrepresentable, std::string(streamName(s)) + " stream exceeds 4 GiB");
    header.stream_size[s] = uint32_t(streams[s].size());
    payload += streams[s].size();
  }
  if (attribute_streams.size() != header.attributes.size() || header.attributes.size() > kMaxAttributes)
    return Status::failure(Error::kInvalidArgument, "container: one stream per attribute, at most 255 attributes");
  header.flags = uint8_t(header.flags & ~kFlagAttributes) | (header.attributes.empty() ? 0 : kFlagAttributes);
  for (size_t i = 0; i < attribute_streams.size(); ++i) {
    if (attribute_streams[i].size() > UINT32_MAX)
      return Status::failure(Error::kUnrepresentable, "attribute stream '" + header.attributes[i].name + "' exceeds 4 GiB");
    header.attributes[i].stream_size = uint32_t(attribute_streams[i].size());
    payload += attribute_streams[i].size();
  }
  out.clear();
  out.reserve(64 + payload);  // one allocation (and no GCC 12 -Wstringop-overflow false alarm on the empty vector)
  writeHeaderFields(header, out);
  for (const std::vector<uint8_t>& s : streams) out.insert(out.end(), s.begin(), s.end());
  for (const std::vector<uint8_t>& s : attribute_streams) out.insert(out.end(), s.begin(), s.end());
  ByteWriter(out).u32(crc32(out.data(), out.size()));
  return Status::success();
}

Status readHeader(const uint8_t* data, size_t size, Header& h) {
  h = Header{};
  // A prefix of the magic number is a truncated stream, anything else is not ours.
  // (size 0 may come with data == nullptr, which memcmp must not see.)
  if (size != 0 && std::memcmp(data, kMagic, std::min<size_t>(size, 4)) != 0)
    return Status::failure(Error::kBadMagic, "header: not a wfc stream (magic number differs)");
  if (size < 5) return Status::failure(Error::kTruncated, "header: stream ends inside the magic number or version");
  ByteReader r(data, size, "header");
  r.u32();  // magic, checked above
  h.version = r.u8();
  if (h.version != kFormatVersion)
    return Status::failure(Error::kUnsupportedVersion,
                           "header: format version " + std::to_string(h.version) + ", this decoder reads version " +
                               std::to_string(kFormatVersion) + " only");
  h.flags = r.u8();
  h.quantization_bits = r.u8();
  h.reconstruction = r.u8();
  h.vertex_count = readCount(r, "vertex_count");
  h.triangle_count = readCount(r, "triangle_count");
  h.edge_count = readCount(r, "edge_count");
  h.correction_count = readCount(r, "correction_count");
  if (!(h.flags & kFlagFloatPositions)) {
    for (float& o : h.grid_origin) o = r.f32();
    h.grid_step = r.f64();
  }
  for (uint32_t& s : h.stream_size) s = readCount(r, "stream size");
  if (h.flags & kFlagAttributes) {
    const uint64_t count = r.varintAtMost(kMaxAttributes, "attribute count");
    // Each descriptor takes at least 6 bytes: no allocation past the input.
    if (r.ok() && count * 6 > r.remaining())
      return Status::failure(Error::kTruncated, "header: " + std::to_string(count) + " attribute descriptors announced, " +
                                                    std::to_string(r.remaining()) + " bytes left");
    h.attributes.resize(r.ok() ? size_t(count) : 0);
    for (AttributeHeader& a : h.attributes) {
      if (!r.ok()) break;
      readAttributeFields(r, a);
    }
  }
  if (!r.ok()) return r.status();
  h.header_bytes = r.offset();
  // The size, then the checksum, before the fields' meaning: a damaged
  // header should say so, not report whatever its damaged fields mean.
  uint64_t total = uint64_t(h.header_bytes) + kChecksumBytes;
  for (uint32_t s : h.stream_size) total += s;
  for (const AttributeHeader& a : h.attributes) total += a.stream_size;
  if (size < total)
    return Status::failure(Error::kTruncated, "stream: " + std::to_string(size) + " bytes, header announces " +
                                                  std::to_string(total));
  if (size > total)
    return Status::failure(Error::kTrailingBytes, "stream: " + std::to_string(size - total) +
                                                      " bytes after the checksum");
  h.total_bytes = size_t(total);
  const uint8_t* stored = data + total - kChecksumBytes;
  const uint32_t stored_crc = uint32_t(stored[0]) | uint32_t(stored[1]) << 8 | uint32_t(stored[2]) << 16 |
                              uint32_t(stored[3]) << 24;
  if (crc32(data, size_t(total) - kChecksumBytes) != stored_crc)
    return Status::failure(Error::kChecksumMismatch, "stream: checksum mismatch");
  if (h.flags & kReservedFlags) return Status::failure(Error::kReservedBitsSet, "header: reserved flag bits set");
  const bool float_positions = h.flags & kFlagFloatPositions;
  if (float_positions ? (h.quantization_bits != 0 || (h.flags & kFlagExplicitGrid))
                      : (h.quantization_bits < 1 || h.quantization_bits > 30))
    return Status::failure(Error::kCorruptStream, "header: quantization_bits " + std::to_string(h.quantization_bits) +
                                                      " does not fit the position flags");
  if (float_positions && (h.flags & kFlagCopies))
    return Status::failure(Error::kCorruptStream, "header: COPIES set with float positions (copies are of grid cells, spec 3.1, 9.1.8)");
  if (h.reconstruction > uint8_t(Reconstruction::kPropagate))
    return Status::failure(Error::kUnsupportedVersion, "header: reconstruction method " +
                                                           std::to_string(h.reconstruction) +
                                                           " is unknown to this decoder");
  if (!float_positions) {
    for (float o : h.grid_origin)
      if (!std::isfinite(o)) return Status::failure(Error::kCorruptStream, "header: grid origin is not finite");
    if (!std::isfinite(h.grid_step) || !(h.grid_step > 0))
      return Status::failure(Error::kCorruptStream, "header: grid step must be finite and positive");
  }
  if (!(h.flags & kFlagKeepOrder) && h.stream_size[kOrderStream] != 0)
    return Status::failure(Error::kCorruptStream, "header: order stream without KEEP_ORDER");
  if (h.reconstruction != uint8_t(Reconstruction::kPropagate) && h.stream_size[kHintStream] != 0)
    return Status::failure(Error::kCorruptStream, "header: hint stream for a reconstruction that takes none");
  if ((h.flags & kFlagAttributes) && h.attributes.empty())
    return Status::failure(Error::kCorruptStream, "header: ATTRIBUTES set with no attribute");
  for (size_t i = 0; i < h.attributes.size(); ++i) {
    Status st = checkAttribute(i, h.attributes[i]);
    if (!st.ok()) return st;
  }
  return Status::success();
}

Status readContainer(const uint8_t* data, size_t size, const DecodeLimits& limits, Header& h, Streams& streams) {
  Status st = readHeader(data, size, h);
  if (!st.ok()) return st;
  if (h.vertex_count > limits.max_vertices)
    return Status::failure(Error::kLimitExceeded, "header: " + std::to_string(h.vertex_count) + " vertices, limit " +
                                                      std::to_string(limits.max_vertices));
  if (h.triangle_count > limits.max_triangles)
    return Status::failure(Error::kLimitExceeded, "header: " + std::to_string(h.triangle_count) +
                                                      " triangles, limit " + std::to_string(limits.max_triangles));
  if (h.edge_count > limits.max_edges)
    return Status::failure(Error::kLimitExceeded, "header: " + std::to_string(h.edge_count) + " edges, limit " +
                                                      std::to_string(limits.max_edges));
  const uint64_t memory = memoryBeforeListing(h);
  if (memory > limits.max_memory_bytes)
    return Status::failure(Error::kLimitExceeded,
                           "header: decoding " + std::to_string(h.vertex_count) + " vertices, " +
                               std::to_string(h.edge_count) + " edges and " + std::to_string(h.triangle_count) +
                               " triangles may take " + std::to_string(memory) + " bytes, limit " +
                               std::to_string(limits.max_memory_bytes) + " (DecodeLimits::max_memory_bytes)");
  const uint8_t* p = data + h.header_bytes;
  for (int s = 0; s < kStreamCount; ++s) {
    streams[s] = StreamView{h.stream_size[s] ? p : nullptr, h.stream_size[s]};
    p += h.stream_size[s];
  }
  for (AttributeHeader& a : h.attributes) {
    a.stream = StreamView{a.stream_size ? p : nullptr, a.stream_size};
    p += a.stream_size;
  }
  return Status::success();
}

uint64_t candidateBudget(const Header& h, const DecodeLimits& limits) {
  const uint64_t before = memoryBeforeListing(h);
  return before >= limits.max_memory_bytes ? 0 : (limits.max_memory_bytes - before) / kBytesPerCandidate;
}

uint64_t phase2Budget(const Header& h, const DecodeLimits& limits, uint64_t candidates) {
  const uint64_t taken = memoryBeforeListing(h) + kBytesPerCandidate * candidates;
  return taken >= limits.max_memory_bytes ? 0 : limits.max_memory_bytes - taken;
}

StreamInfo streamInfoOf(const Header& h) {
  StreamInfo info;
  info.format_version = h.version;
  info.keep_order = h.flags & kFlagKeepOrder;
  info.lossless_positions = h.flags & kFlagFloatPositions;
  info.copies = h.flags & kFlagCopies;
  info.quantization_bits = h.quantization_bits;
  info.reconstruction = Reconstruction(h.reconstruction);
  info.vertex_count = h.vertex_count;
  info.triangle_count = h.triangle_count;
  info.edge_count = h.edge_count;
  info.correction_count = h.correction_count;
  for (int d = 0; d < 3; ++d) info.grid_origin[d] = h.grid_origin[d];
  info.grid_step = h.grid_step;
  info.header_bytes = h.header_bytes + kChecksumBytes;
  info.total_bytes = h.total_bytes;
  // Streams are stored as coded: the raw and the stored size are one.
  for (int s = 0; s < kStreamCount; ++s) info.stored_bytes[s] = info.raw_bytes[s] = h.stream_size[s];
  static const char* const kCodingNames[kAttributeCodingCount] = {"raw", "grid", "integer", "octahedral"};
  for (const AttributeHeader& a : h.attributes) {
    StreamInfo::Attribute out;
    out.name = a.name;
    out.kind = a.kind;
    out.type = a.type;
    out.components = a.components;
    out.coding = kCodingNames[a.coding];
    out.bits = a.bits;
    out.bytes = a.stream_size;
    info.attributes.push_back(out);
  }
  return info;
}

}  // namespace wfc

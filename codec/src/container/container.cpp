#include "container/container.h"

#include <zstd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include "common/byte_io.h"
#include "common/crc32.h"
#include "common/default_limits.h"

namespace wfc {
namespace {

void writeHeaderFields(const Header& h, std::vector<uint8_t>& out) {
  ByteWriter w(out);
  w.bytes(kMagic, 4);
  w.u8(h.version);
  w.u8(h.flags);
  w.u8(h.quantization_bits);
  w.u8(h.reconstruction);
  w.u32(h.vertex_count);
  w.u32(h.triangle_count);
  w.u32(h.edge_count);
  w.u32(h.correction_count);
  for (float o : h.grid_origin) w.f32(o);
  w.f64(h.grid_step);
  for (int s = 0; s < kStreamCount; ++s) {
    w.u32(h.stored_size[s]);
    w.u32(h.raw_size[s]);
    w.u32(h.crc32[s]);
  }
  w.u32(crc32(out.data(), out.size()));
}

const char* streamName(int s) { return StreamInfo{}.stream_names[s]; }

// Every raw_size against what the header's counts let the stream hold, so
// that no stream is inflated beyond what it can describe (a tetrahedron's
// header cannot make the decoder allocate gigabytes: 2^15 x stored_size,
// format-spec 3.3, bounds the frame, not the count). A varint takes at most
// 10 bytes; L is the candidate limit. Bounds that involve L are the
// caller's limit (limit_exceeded), the others hold for every stream that
// decodes (corrupt_stream). Checked before any stream is read.
Status checkRawSizes(const Header& h, const DecodeLimits& limits) {
  const uint64_t V = h.vertex_count, T = h.triangle_count, E = h.edge_count;
  // (L capped where it stops mattering, raw sizes being u32, so that sums cannot wrap.)
  const uint64_t L = std::min<uint64_t>(limits.max_candidates ? limits.max_candidates : defaultCandidateLimit(E),
                                        uint64_t(1) << 40);
  // Removed <= candidates <= L, added <= T, explicit <= T (format-spec 7.1).
  if (h.correction_count > L + 2 * T)
    return Status::failure(Error::kLimitExceeded, "header: correction_count " + std::to_string(h.correction_count) +
                                                      " is more than " + std::to_string(L) +
                                                      " candidates and twice the triangles allow");
  uint64_t most[kStreamCount];
  // Range coded (2.4): a decision costs at most 8 bits (probabilities stay
  // within 31/4096 of 0 and 1). Per cell at most 65 decisions (zero, snap,
  // sign, a 62-decision gamma); per vertex 4 unary ends (later count, two
  // chains, extras), per edge one later-count step and either a chain step
  // (a continue bit and a rank of up to 31) or an extra (a count step and a
  // gamma): at most 65; the 8 bytes cover the coder's 5-byte flush and the
  // order and snapping decisions.
  most[kVertexStream] = (h.flags & kFlagFloatPositions) ? 12 * V : 8 + 3 * 65 * V;
  most[kEdgeStream] = 8 + 5 * V + 66 * E;
  most[kCorrectionStream] = h.correction_count == 0 ? 0 : 30 + 30 * uint64_t(h.correction_count);  // 3 counts, <= 3 varints per entry
  most[kWindingStream] = 20 + 10 * (E + T);  // two counts, a gap per twisted edge and flipped component
  most[kOrderStream] = 10 * (V + T);
  most[kHintStream] = 20 + 20 * E + L / 8 + 1;  // two counts, two varints per listed edge, a bit per decision
  for (int s = 0; s < kStreamCount; ++s)
    if (h.raw_size[s] > most[s])
      return Status::failure(s == kHintStream ? Error::kLimitExceeded : Error::kCorruptStream,
                             std::string("header: ") + streamName(s) + " stream: raw size " +
                                 std::to_string(h.raw_size[s]) + " is more than " + std::to_string(most[s]) +
                                 (s == kHintStream ? " bytes, what the candidate limit allows"
                                                   : " bytes, what the header's counts allow"));
  return Status::success();
}

}  // namespace

Status writeContainer(Header header, const RawStreams& streams, int zstd_level, std::vector<uint8_t>& out) {
  RawStreams stored;
  for (int s = 0; s < kStreamCount; ++s) {
    const std::vector<uint8_t>& raw = streams[s];
    if (raw.size() > UINT32_MAX)
      return Status::failure(Error::kUnrepresentable, std::string(streamName(s)) + " stream exceeds 4 GiB");
    if (!raw.empty()) {
      stored[s].resize(ZSTD_compressBound(raw.size()));
      size_t n = ZSTD_compress(stored[s].data(), stored[s].size(), raw.data(), raw.size(), zstd_level);
      if (ZSTD_isError(n))
        return Status::failure(Error::kInvalidArgument, std::string("zstd: ") + ZSTD_getErrorName(n));
      stored[s].resize(n);
    }
    if (stored[s].size() > UINT32_MAX)
      return Status::failure(Error::kUnrepresentable, std::string(streamName(s)) + " stream exceeds 4 GiB");
    header.stored_size[s] = uint32_t(stored[s].size());
    header.raw_size[s] = uint32_t(raw.size());
    header.crc32[s] = crc32(stored[s].data(), stored[s].size());
  }
  size_t total = kHeaderBytes;
  for (int s = 0; s < kStreamCount; ++s) total += stored[s].size();
  out.clear();
  out.reserve(total);  // one allocation (and no GCC 12 -Wstringop-overflow false alarm on the empty vector)
  writeHeaderFields(header, out);
  for (int s = 0; s < kStreamCount; ++s) out.insert(out.end(), stored[s].begin(), stored[s].end());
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
  const size_t header_bytes = kHeaderBytes;
  if (size < header_bytes)
    return Status::failure(Error::kTruncated, "header: " + std::to_string(size) + " bytes, the header takes " +
                                                  std::to_string(header_bytes));
  // Checksum before the fields: a damaged header should say so, not report
  // whatever its damaged fields happen to mean.
  uint32_t expected = crc32(data, header_bytes - 4);
  h.flags = r.u8();
  h.quantization_bits = r.u8();
  h.reconstruction = r.u8();
  h.vertex_count = r.u32();
  h.triangle_count = r.u32();
  h.edge_count = r.u32();
  h.correction_count = r.u32();
  for (float& o : h.grid_origin) o = r.f32();
  h.grid_step = r.f64();
  for (int s = 0; s < kStreamCount; ++s) {
    h.stored_size[s] = r.u32();
    h.raw_size[s] = r.u32();
    h.crc32[s] = r.u32();
  }
  uint32_t stored_crc = r.u32();
  if (!r.ok()) return r.status();
  if (stored_crc != expected) return Status::failure(Error::kChecksumMismatch, "header: checksum mismatch");
  if (h.flags & kReservedFlags)
    return Status::failure(Error::kReservedBitsSet, "header: reserved flag bits set");
  bool float_positions = h.flags & kFlagFloatPositions;
  if (float_positions ? (h.quantization_bits != 0 || (h.flags & kFlagExplicitGrid))
                      : (h.quantization_bits < 1 || h.quantization_bits > 30))
    return Status::failure(Error::kCorruptStream, "header: quantization_bits " + std::to_string(h.quantization_bits) +
                                                      " does not fit the position flags");
  if (h.reconstruction > uint8_t(Reconstruction::kPropagate))
    return Status::failure(Error::kUnsupportedVersion, "header: reconstruction method " +
                                                           std::to_string(h.reconstruction) +
                                                           " is unknown to this decoder");
  if (float_positions) {
    if (h.grid_step != 0 || h.grid_origin[0] != 0 || h.grid_origin[1] != 0 || h.grid_origin[2] != 0)
      return Status::failure(Error::kCorruptStream, "header: a float-position stream has a grid");
  } else {
    for (float o : h.grid_origin)
      if (!std::isfinite(o)) return Status::failure(Error::kCorruptStream, "header: grid origin is not finite");
    if (!std::isfinite(h.grid_step) || !(h.grid_step > 0))
      return Status::failure(Error::kCorruptStream, "header: grid step must be finite and positive");
  }
  if (!(h.flags & kFlagKeepOrder) && h.stored_size[kOrderStream] != 0)
    return Status::failure(Error::kCorruptStream, "header: order stream without KEEP_ORDER");
  if (h.reconstruction != uint8_t(Reconstruction::kPropagate) && h.stored_size[kHintStream] != 0)
    return Status::failure(Error::kCorruptStream, "header: hint stream for a reconstruction that takes none");
  uint64_t total = header_bytes;
  for (int s = 0; s < kStreamCount; ++s) {
    if ((h.raw_size[s] == 0) != (h.stored_size[s] == 0))
      return Status::failure(Error::kCorruptStream, std::string("header: ") + streamName(s) +
                                                        " stream: stored and raw sizes must both be zero or neither");
    if (h.raw_size[s] > kMaxExpansion * h.stored_size[s])
      return Status::failure(Error::kCorruptStream, std::string("header: ") + streamName(s) +
                                                        " stream: raw size beyond what zstd can expand to");
    total += h.stored_size[s];
  }
  if (size < total)
    return Status::failure(Error::kTruncated, "stream: " + std::to_string(size) + " bytes, header announces " +
                                                  std::to_string(total));
  if (size > total)
    return Status::failure(Error::kTrailingBytes, "stream: " + std::to_string(size - total) +
                                                      " bytes after the last stream");
  return Status::success();
}

Status readContainer(const uint8_t* data, size_t size, const DecodeLimits& limits, Header& h, RawStreams& streams) {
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
  uint64_t raw_total = 0;
  for (int s = 0; s < kStreamCount; ++s) raw_total += h.raw_size[s];
  if (raw_total > limits.max_stream_bytes)
    return Status::failure(Error::kLimitExceeded, "header: " + std::to_string(raw_total) +
                                                      " decompressed stream bytes, limit " +
                                                      std::to_string(limits.max_stream_bytes));
  st = checkRawSizes(h, limits);
  if (!st.ok()) return st;
  const uint8_t* p = data + kHeaderBytes;
  // One decompression context for all streams (each would cost ~90 KB and
  // tens of microseconds to set up: most of a small mesh's decode).
  struct ContextDeleter {
    void operator()(ZSTD_DCtx* c) const { ZSTD_freeDCtx(c); }
  };
  std::unique_ptr<ZSTD_DCtx, ContextDeleter> dctx(ZSTD_createDCtx());
  if (!dctx) return Status::failure(Error::kDecompressionFailed, "zstd: cannot create a decompression context");
  for (int s = 0; s < kStreamCount; ++s) {
    const uint32_t n = h.stored_size[s];
    if (crc32(p, n) != h.crc32[s])
      return Status::failure(Error::kChecksumMismatch, std::string(streamName(s)) + " stream: checksum mismatch");
    streams[s].clear();
    if (n != 0) {
      // Only a current zstd frame: libzstd would also take legacy formats.
      if (n < 4 || (uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24) != kZstdFrameMagic)
        return Status::failure(Error::kDecompressionFailed, std::string(streamName(s)) + " stream: not a zstd frame");
      unsigned long long content = ZSTD_getFrameContentSize(p, n);
      if (content != h.raw_size[s])
        return Status::failure(Error::kDecompressionFailed,
                               std::string(streamName(s)) + " stream: zstd frame does not declare the header's size");
      if (ZSTD_findFrameCompressedSize(p, n) != n)
        return Status::failure(Error::kDecompressionFailed,
                               std::string(streamName(s)) + " stream: not exactly one zstd frame");
      streams[s].resize(h.raw_size[s]);
      size_t got = ZSTD_decompressDCtx(dctx.get(), streams[s].data(), streams[s].size(), p, n);
      if (ZSTD_isError(got) || got != h.raw_size[s])
        return Status::failure(Error::kDecompressionFailed,
                               std::string(streamName(s)) + " stream: " +
                                   (ZSTD_isError(got) ? ZSTD_getErrorName(got) : "short zstd frame"));
    }
    p += n;
  }
  return Status::success();
}

uint64_t compressedSize(const std::vector<uint8_t>& raw, int zstd_level) {
  if (raw.empty()) return 0;
  std::vector<uint8_t> out(ZSTD_compressBound(raw.size()));
  size_t n = ZSTD_compress(out.data(), out.size(), raw.data(), raw.size(), zstd_level);
  return ZSTD_isError(n) ? UINT64_MAX / 4 : n;
}

StreamInfo streamInfoOf(const Header& h) {
  StreamInfo info;
  info.format_version = h.version;
  info.keep_order = h.flags & kFlagKeepOrder;
  info.lossless_positions = h.flags & kFlagFloatPositions;
  info.quantization_bits = h.quantization_bits;
  info.reconstruction = Reconstruction(h.reconstruction);
  info.vertex_count = h.vertex_count;
  info.triangle_count = h.triangle_count;
  info.edge_count = h.edge_count;
  info.correction_count = h.correction_count;
  for (int d = 0; d < 3; ++d) info.grid_origin[d] = h.grid_origin[d];
  info.grid_step = h.grid_step;
  info.header_bytes = kHeaderBytes;
  info.total_bytes = info.header_bytes;
  for (int s = 0; s < kStreamCount; ++s) {
    info.stored_bytes[s] = h.stored_size[s];
    info.raw_bytes[s] = h.raw_size[s];
    info.total_bytes += h.stored_size[s];
  }
  return info;
}

}  // namespace wfc

#include "quantized_arrays.h"

#include <zstd.h>

#include <cstring>

namespace wfc_bench {
namespace {

template <typename T>
void put(std::vector<uint8_t>& out, T v) {
  const size_t at = out.size();
  out.resize(at + sizeof(T));
  std::memcpy(&out[at], &v, sizeof(T));
}

template <typename T>
T get(const uint8_t*& p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  p += sizeof(T);
  return v;
}

}  // namespace

QuantizedHeader headerFor(const wfc::Mesh& mesh, const CellGrid& grid) {
  QuantizedHeader h;
  h.vertex_count = uint32_t(mesh.vertexCount());
  h.triangle_count = uint32_t(mesh.triangleCount());
  for (int d = 0; d < 3; ++d) h.origin[d] = grid.origin()[d];
  h.step = grid.step();
  h.bits = uint8_t(grid.bits());
  return h;
}

void appendHeader(const QuantizedHeader& h, std::vector<uint8_t>& out) {
  put(out, h.vertex_count);
  put(out, h.triangle_count);
  for (float o : h.origin) put(out, o);
  put(out, h.step);
  put(out, uint32_t(h.bits));
  put(out, h.first_frame_bytes);
}

bool readHeader(const std::vector<uint8_t>& bytes, QuantizedHeader& h) {
  if (bytes.size() < kQuantizedHeaderBytes) return false;
  const uint8_t* p = bytes.data();
  h.vertex_count = get<uint32_t>(p);
  h.triangle_count = get<uint32_t>(p);
  for (float& o : h.origin) o = get<float>(p);
  h.step = get<double>(p);
  h.bits = uint8_t(get<uint32_t>(p));
  h.first_frame_bytes = get<uint32_t>(p);
  return h.bits >= 1 && h.bits <= 30 && h.first_frame_bytes <= bytes.size() - kQuantizedHeaderBytes;
}

int cellBytes(int bits) { return bits <= 16 ? 2 : 4; }

void quantizeVertices(const wfc::Mesh& mesh, const CellGrid& grid, int components, std::vector<uint8_t>& out) {
  const size_t n = mesh.vertexCount();
  const int width = cellBytes(grid.bits());
  out.assign(n * size_t(components) * size_t(width), 0);
  if (width == 2) {
    uint16_t* dst = reinterpret_cast<uint16_t*>(out.data());
    for (size_t i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) dst[i * components + d] = uint16_t(grid.inputCell(mesh.positions[3 * i + d], d));
  } else {
    uint32_t* dst = reinterpret_cast<uint32_t*>(out.data());
    for (size_t i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) dst[i * components + d] = uint32_t(grid.inputCell(mesh.positions[3 * i + d], d));
  }
}

void dequantizeVertices(const uint8_t* cells, size_t n, int components, const QuantizedHeader& h,
                        std::vector<float>& positions) {
  positions.resize(3 * n);
  const double origin[3] = {h.origin[0], h.origin[1], h.origin[2]};
  if (cellBytes(h.bits) == 2) {
    const uint16_t* src = reinterpret_cast<const uint16_t*>(cells);
    for (size_t i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) positions[3 * i + d] = float(origin[d] + double(src[i * components + d]) * h.step);
  } else {
    const uint32_t* src = reinterpret_cast<const uint32_t*>(cells);
    for (size_t i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) positions[3 * i + d] = float(origin[d] + double(src[i * components + d]) * h.step);
  }
}

size_t appendZstdFrame(const void* data, size_t size, int level, std::vector<uint8_t>& out, std::string& error) {
  const size_t at = out.size();
  out.resize(at + ZSTD_compressBound(size));
  const size_t n = ZSTD_compress(out.data() + at, out.size() - at, data, size, level);
  if (ZSTD_isError(n)) {
    error = std::string("zstd: ") + ZSTD_getErrorName(n);
    out.resize(at);
    return 0;
  }
  out.resize(at + n);
  return n;
}

bool decompressZstdFrame(const uint8_t* p, size_t n, std::vector<uint8_t>& out, std::string& error) {
  const unsigned long long content = ZSTD_getFrameContentSize(p, n);
  if (content == ZSTD_CONTENTSIZE_ERROR || content == ZSTD_CONTENTSIZE_UNKNOWN || content > (1ull << 34)) {
    error = "zstd: frame has no usable content size";
    return false;
  }
  out.resize(size_t(content));
  const size_t got = ZSTD_decompress(out.data(), out.size(), p, n);
  if (ZSTD_isError(got) || got != content) {
    error = std::string("zstd: ") + (ZSTD_isError(got) ? ZSTD_getErrorName(got) : "short frame");
    return false;
  }
  return true;
}

bool decompressZstdFrameInto(const uint8_t* p, size_t n, void* dst, size_t dst_size, std::string& error) {
  const unsigned long long content = ZSTD_getFrameContentSize(p, n);
  if (content != dst_size) {
    error = "zstd: frame content size " + std::to_string(content) + ", expected " + std::to_string(dst_size);
    return false;
  }
  const size_t got = ZSTD_decompress(dst, dst_size, p, n);
  if (ZSTD_isError(got) || got != dst_size) {
    error = std::string("zstd: ") + (ZSTD_isError(got) ? ZSTD_getErrorName(got) : "short frame");
    return false;
  }
  return true;
}

bool writeTwoFrames(QuantizedHeader header, const void* first, size_t first_size, const void* second,
                    size_t second_size, int level, std::vector<uint8_t>& out, std::string& error) {
  out.clear();
  appendHeader(header, out);
  const size_t first_bytes = appendZstdFrame(first, first_size, level, out, error);
  if (!first_bytes || !appendZstdFrame(second, second_size, level, out, error)) return false;
  header.first_frame_bytes = uint32_t(first_bytes);
  std::memcpy(&out[kQuantizedHeaderBytes - 4], &header.first_frame_bytes, 4);
  return true;
}

EncodedSizes twoFrameSizes(const std::vector<uint8_t>& bytes, bool first_is_geometry) {
  EncodedSizes s;
  s.total = bytes.size();
  QuantizedHeader h;
  if (!readHeader(bytes, h)) return s;
  s.split = true;
  s.other = kQuantizedHeaderBytes;
  const uint64_t first = h.first_frame_bytes, second = s.total - s.other - first;
  s.geometry = first_is_geometry ? first : second;
  s.connectivity = first_is_geometry ? second : first;
  return s;
}

}  // namespace wfc_bench

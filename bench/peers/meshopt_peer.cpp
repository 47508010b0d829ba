// meshoptimizer 0.18 + zstd, the fast-decoder anchor, used the way its
// documentation tells a user to: optimize the index buffer for the vertex
// cache (meshopt_optimizeVertexCache) and the vertex order for fetch
// (meshopt_optimizeVertexFetchRemap), then meshopt_encodeIndexBuffer
// (format version 1) and meshopt_encodeVertexBuffer, then one zstd frame
// each. Both optimizations are part of the timed encode.
//
// Vertices are wfc's cells as uint16 x, y, z plus a zero pad (a meshopt
// vertex must be a multiple of 4 bytes; uint32 x, y, z above 16 bits).
// Unreferenced vertices, which meshopt_optimizeVertexFetch would drop, are
// kept after the referenced ones so that the mesh survives whole and the
// sizes compare like for like.
#include "codec.h"

#ifdef WFC_BENCH_HAVE_MESHOPT
#include <meshoptimizer.h>

#include <cstring>

#include "quantized_arrays.h"

namespace wfc_bench {
namespace {

int componentsFor(int bits) { return cellBytes(bits) == 2 ? 4 : 3; }

class MeshoptCodec : public Codec {
 public:
  explicit MeshoptCodec(int zstd_level) : zstd_level_(zstd_level) {
    info_.family = "meshopt";
    info_.level = zstd_level;
    info_.name = "meshopt+zstd" + std::to_string(zstd_level);
    info_.description = "meshopt_optimizeVertexCache + meshopt_optimizeVertexFetchRemap (unreferenced vertices kept), "
                        "meshopt_encodeIndexBuffer (v1) + meshopt_encodeVertexBuffer on wfc's cells as uint16 x, y, z "
                        "+ pad, one zstd " + std::to_string(zstd_level) +
                        " frame each; all of it in the encode time, dequantization to float in the decode time";
    meshopt_encodeIndexVersion(1);
  }

  const CodecInfo& info() const override { return info_; }
  std::string libraryVersion() const override {
    return "meshoptimizer " + std::to_string(MESHOPTIMIZER_VERSION / 1000) + "." + std::to_string(MESHOPTIMIZER_VERSION % 1000 / 10);
  }

  wfc::Status setInput(const wfc::Mesh& mesh, int bits) override {
    input_ = &mesh;
    bits_ = bits;
    return wfc::Status::success();
  }

  wfc::Status encode(std::vector<uint8_t>& out) override {
    const size_t n = input_->vertexCount(), index_count = input_->triangles.size();
    const CellGrid grid = CellGrid::wfcGrid(*input_, bits_);
    const int components = componentsFor(bits_);
    const size_t stride = size_t(components) * size_t(cellBytes(bits_));
    std::vector<uint8_t> cells;
    quantizeVertices(*input_, grid, components, cells);

    std::vector<uint32_t> indices(index_count);
    meshopt_optimizeVertexCache(indices.data(), input_->triangles.data(), index_count, n);
    std::vector<uint32_t> remap(n);
    size_t next = meshopt_optimizeVertexFetchRemap(remap.data(), indices.data(), index_count, n);
    for (uint32_t& r : remap)
      if (r == ~0u) r = uint32_t(next++);
    meshopt_remapIndexBuffer(indices.data(), indices.data(), index_count, remap.data());
    std::vector<uint8_t> vertices(cells.size());
    meshopt_remapVertexBuffer(vertices.data(), cells.data(), n, stride, remap.data());

    std::vector<uint8_t> index_bytes(meshopt_encodeIndexBufferBound(index_count, n));
    index_bytes.resize(meshopt_encodeIndexBuffer(index_bytes.data(), index_bytes.size(), indices.data(), index_count));
    std::vector<uint8_t> vertex_bytes(meshopt_encodeVertexBufferBound(n, stride));
    vertex_bytes.resize(meshopt_encodeVertexBuffer(vertex_bytes.data(), vertex_bytes.size(), vertices.data(), n, stride));
    if (index_bytes.empty() || vertex_bytes.empty())
      return wfc::Status::failure(wfc::Error::kInvalidArgument, "meshopt: encode buffer too small");

    std::string error;
    if (!writeTwoFrames(headerFor(*input_, grid), index_bytes.data(), index_bytes.size(), vertex_bytes.data(),
                        vertex_bytes.size(), zstd_level_, out, error))
      return wfc::Status::failure(wfc::Error::kInvalidArgument, error);
    return wfc::Status::success();
  }

  EncodedSizes sizesOf(const std::vector<uint8_t>& bytes) const override {
    return twoFrameSizes(bytes, /*first_is_geometry=*/false);  // index buffer first, vertex buffer second
  }

  wfc::Status decode(const std::vector<uint8_t>& bytes) override {
    QuantizedHeader h;
    if (!readHeader(bytes, h)) return wfc::Status::failure(wfc::Error::kTruncated, "meshopt: bad header");
    const uint8_t* p = bytes.data() + kQuantizedHeaderBytes;
    const size_t rest = bytes.size() - kQuantizedHeaderBytes;
    std::string error;
    std::vector<uint8_t> encoded;
    if (!decompressZstdFrame(p, h.first_frame_bytes, encoded, error))
      return wfc::Status::failure(wfc::Error::kDecompressionFailed, "meshopt indices: " + error);
    decoded_.triangles.resize(size_t(h.triangle_count) * 3);
    if (meshopt_decodeIndexBuffer(decoded_.triangles.data(), decoded_.triangles.size(), 4, encoded.data(), encoded.size()))
      return wfc::Status::failure(wfc::Error::kCorruptStream, "meshopt: index buffer does not decode");
    if (!decompressZstdFrame(p + h.first_frame_bytes, rest - h.first_frame_bytes, encoded, error))
      return wfc::Status::failure(wfc::Error::kDecompressionFailed, "meshopt vertices: " + error);
    const int components = componentsFor(h.bits);
    const size_t stride = size_t(components) * size_t(cellBytes(h.bits));
    std::vector<uint8_t> vertices(size_t(h.vertex_count) * stride);
    if (meshopt_decodeVertexBuffer(vertices.data(), h.vertex_count, stride, encoded.data(), encoded.size()))
      return wfc::Status::failure(wfc::Error::kCorruptStream, "meshopt: vertex buffer does not decode");
    // To float32, so that every codec's decode ends in the same output.
    dequantizeVertices(vertices.data(), h.vertex_count, components, h, decoded_.positions);
    return wfc::Status::success();
  }

  Verification verify() const override { return verifyByCells(*input_, decoded_, CellGrid::wfcGrid(*input_, bits_)); }

  void releaseDecoded() override { decoded_ = wfc::Mesh{}; }
  void releaseInput() override { input_ = nullptr; }

 private:
  CodecInfo info_;
  int zstd_level_;
  int bits_ = 14;
  const wfc::Mesh* input_ = nullptr;
  wfc::Mesh decoded_;
};

}  // namespace

std::unique_ptr<Codec> makeMeshoptCodec(int zstd_level) { return std::make_unique<MeshoptCodec>(zstd_level); }

}  // namespace wfc_bench

#else

namespace wfc_bench {
std::unique_ptr<Codec> makeMeshoptCodec(int) { return nullptr; }
}  // namespace wfc_bench

#endif

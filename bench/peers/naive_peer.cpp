// The naive baseline: quantized positions (uint16 per coordinate up to 16
// bits) and the face index array (uint32) exactly as given, each one zstd
// frame at a high level. What any codec has to beat.
#include <zstd.h>

#include <cstring>

#include "codec.h"
#include "quantized_arrays.h"

namespace wfc_bench {
namespace {

class NaiveCodec : public Codec {
 public:
  explicit NaiveCodec(int zstd_level) : zstd_level_(zstd_level) {
    info_.family = "naive";
    info_.level = zstd_level;
    info_.name = "naive+zstd" + std::to_string(zstd_level);
    info_.description = "wfc's cells as uint16 x, y, z and the face indices as uint32, as given, one zstd " +
                        std::to_string(zstd_level) + " frame each; decode includes dequantization to float";
  }

  const CodecInfo& info() const override { return info_; }
  std::string libraryVersion() const override { return std::string("zstd ") + ZSTD_versionString(); }

  wfc::Status setInput(const wfc::Mesh& mesh, int bits) override {
    input_ = &mesh;
    bits_ = bits;
    return wfc::Status::success();
  }

  wfc::Status encode(std::vector<uint8_t>& out) override {
    // The grid is part of encoding: wfc's encoder computes it too.
    const CellGrid grid = CellGrid::wfcGrid(*input_, bits_);
    std::vector<uint8_t> cells;
    quantizeVertices(*input_, grid, 3, cells);
    std::string error;
    if (!writeTwoFrames(headerFor(*input_, grid), cells.data(), cells.size(), input_->triangles.data(),
                        input_->triangles.size() * 4, zstd_level_, out, error))
      return wfc::Status::failure(wfc::Error::kInvalidArgument, error);
    return wfc::Status::success();
  }

  EncodedSizes sizesOf(const std::vector<uint8_t>& bytes) const override {
    return twoFrameSizes(bytes, /*first_is_geometry=*/true);  // positions first, indices second
  }

  wfc::Status decode(const std::vector<uint8_t>& bytes) override {
    QuantizedHeader h;
    if (!readHeader(bytes, h)) return wfc::Status::failure(wfc::Error::kTruncated, "naive: bad header");
    const uint8_t* p = bytes.data() + kQuantizedHeaderBytes;
    const size_t rest = bytes.size() - kQuantizedHeaderBytes;
    std::string error;
    std::vector<uint8_t> cells(size_t(h.vertex_count) * 3 * size_t(cellBytes(h.bits)));
    if (!decompressZstdFrameInto(p, h.first_frame_bytes, cells.data(), cells.size(), error))
      return wfc::Status::failure(wfc::Error::kDecompressionFailed, "naive positions: " + error);
    dequantizeVertices(cells.data(), h.vertex_count, 3, h, decoded_.positions);
    decoded_.triangles.resize(size_t(h.triangle_count) * 3);
    if (!decompressZstdFrameInto(p + h.first_frame_bytes, rest - h.first_frame_bytes, decoded_.triangles.data(),
                                 decoded_.triangles.size() * 4, error))
      return wfc::Status::failure(wfc::Error::kDecompressionFailed, "naive indices: " + error);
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

std::unique_ptr<Codec> makeNaiveCodec(int zstd_level) { return std::make_unique<NaiveCodec>(zstd_level); }

}  // namespace wfc_bench

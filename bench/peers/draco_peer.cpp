// Draco 1.5.5 through its C++ library, as the `draco_encoder -cl N` tool sets
// it up: SetSpeedOptions(10 - cl, 10 - cl) and position quantization at the
// benchmark's bits (cl 0 is the sequential coder, higher levels edgebreaker).
//
// The draco::Mesh is built directly from our arrays, one point per input
// vertex with identity mapping and one face per input face, so that nothing
// is merged before Draco sees it (Draco's file loaders and
// TriangleSoupMeshBuilder deduplicate equal positions and point ids, which
// would hide part of what the codec changes). What the encoder itself
// changes -- split non-manifold vertices, dropped degenerate faces, dropped
// unreferenced vertices -- shows in the comparison of the decoded mesh.
//
// Sizes: Draco's public API gives the total only. sizesOf encodes once more,
// untimed, through Draco's own mesh encoder classes with the connectivity
// step wrapped (SplitRecording below), which reads off where in the buffer
// the connectivity starts and ends. That split is reported only when the
// instrumented encoding is byte for byte the stream the timed encode wrote.
#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/compression/expert_encode.h>
#include <draco/compression/mesh/mesh_edgebreaker_encoder.h>
#include <draco/compression/mesh/mesh_sequential_encoder.h>
#include <draco/core/draco_version.h>
#include <draco/mesh/mesh.h>

#include <cstring>

#include "codec.h"

namespace wfc_bench {
namespace {

// Draco's PointCloudEncoder::Encode writes, in order: header and metadata,
// the encoder's own data, the geometry data (for a mesh: EncodeConnectivity),
// then the point attributes. Wrapping EncodeConnectivity of the encoder
// class ExpertEncoder::EncodeMeshToBuffer would pick (sequential at speed 10,
// else edgebreaker) marks the connectivity's byte range.
template <class DracoMeshEncoder>
class SplitRecording : public DracoMeshEncoder {
 public:
  size_t connectivity_begin = 0, connectivity_end = 0;

 protected:
  draco::Status EncodeConnectivity() override {
    connectivity_begin = this->buffer()->size();
    draco::Status st = DracoMeshEncoder::EncodeConnectivity();
    connectivity_end = this->buffer()->size();
    return st;
  }
};

class DracoCodec : public Codec {
 public:
  explicit DracoCodec(int compression_level) : level_(compression_level) {
    info_.family = "draco";
    info_.level = compression_level;
    info_.name = "draco-cl" + std::to_string(compression_level);
    info_.description = "Draco EncodeMeshToBuffer with SetSpeedOptions(10 - cl, 10 - cl) (cl 0: the sequential "
                        "coder, else edgebreaker) and POSITION quantization q, on a draco::Mesh built from the arrays "
                        "(one point per vertex, no deduplication); decode is DecodeMeshFromBuffer";
  }

  const CodecInfo& info() const override { return info_; }
  std::string libraryVersion() const override { return std::string("Draco ") + draco::kDracoVersion; }

  wfc::Status setInput(const wfc::Mesh& mesh, int bits) override {
    input_ = &mesh;
    bits_ = bits;
    const size_t n = mesh.vertexCount(), f = mesh.triangleCount();
    auto dm = std::make_unique<draco::Mesh>();
    dm->set_num_points(draco::PointIndex::ValueType(n));
    draco::GeometryAttribute position;
    position.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false, sizeof(float) * 3, 0);
    const int id = dm->AddAttribute(position, /*identity_mapping=*/true, draco::AttributeValueIndex::ValueType(n));
    if (id < 0) return wfc::Status::failure(wfc::Error::kInvalidArgument, "draco: AddAttribute failed");
    if (n) dm->attribute(id)->buffer()->Write(0, mesh.positions.data(), mesh.positions.size() * sizeof(float));
    dm->SetNumFaces(f);
    for (size_t k = 0; k < f; ++k) {
      const uint32_t* t = &mesh.triangles[3 * k];
      dm->SetFace(draco::FaceIndex(uint32_t(k)), {draco::PointIndex(t[0]), draco::PointIndex(t[1]), draco::PointIndex(t[2])});
    }
    mesh_ = std::move(dm);
    return wfc::Status::success();
  }

  wfc::Status encode(std::vector<uint8_t>& out) override {
    draco::Encoder encoder;
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, bits_);
    encoder.SetSpeedOptions(10 - level_, 10 - level_);
    draco::EncoderBuffer buffer;
    const draco::Status st = encoder.EncodeMeshToBuffer(*mesh_, &buffer);
    if (!st.ok()) return wfc::Status::failure(wfc::Error::kInvalidArgument, std::string("draco encode: ") + st.error_msg());
    out.assign(buffer.data(), buffer.data() + buffer.size());
    return wfc::Status::success();
  }

  EncodedSizes sizesOf(const std::vector<uint8_t>& bytes) const override {
    EncodedSizes s;
    s.total = bytes.size();
    // The options draco::Encoder hands its ExpertEncoder: position
    // quantization (the only attribute, id 0) and the speeds.
    draco::ExpertEncoder expert(*mesh_);
    expert.SetAttributeQuantization(0, bits_);
    expert.SetSpeedOptions(10 - level_, 10 - level_);
    draco::EncoderBuffer buffer;
    size_t begin = 0, end = 0;
    auto run = [&](auto& encoder) {
      encoder.SetMesh(*mesh_);
      const bool ok = encoder.Encode(expert.options(), &buffer).ok();
      begin = encoder.connectivity_begin;
      end = encoder.connectivity_end;
      return ok;
    };
    bool ok;
    if (expert.options().GetSpeed() == 10) {
      SplitRecording<draco::MeshSequentialEncoder> encoder;
      ok = run(encoder);
    } else {
      SplitRecording<draco::MeshEdgebreakerEncoder> encoder;
      ok = run(encoder);
    }
    // Only a split of the very stream that was measured is reported.
    if (!ok || buffer.size() != bytes.size() || std::memcmp(buffer.data(), bytes.data(), bytes.size()) != 0 ||
        begin > end || end > bytes.size())
      return s;
    s.split = true;
    s.other = begin;                 // header, metadata, encoder data
    s.connectivity = end - begin;    // EncodeConnectivity
    s.geometry = bytes.size() - end; // the position attribute, with its encoder's identifiers
    return s;
  }

  wfc::Status decode(const std::vector<uint8_t>& bytes) override {
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    draco::Decoder decoder;
    auto result = decoder.DecodeMeshFromBuffer(&buffer);
    if (!result.ok())
      return wfc::Status::failure(wfc::Error::kCorruptStream, std::string("draco decode: ") + result.status().error_msg());
    decoded_ = std::move(result).value();
    return wfc::Status::success();
  }

  Verification verify() const override {
    Verification v;
    const draco::PointAttribute* position = decoded_->GetNamedAttribute(draco::GeometryAttribute::POSITION);
    if (!position && decoded_->num_points() > 0) {
      v.message = "draco: decoded mesh has no position attribute";
      return v;
    }
    // Positions through the point -> attribute value map: after an
    // edgebreaker decode the points are renumbered and the map is not the
    // identity.
    wfc::Mesh out;
    out.positions.resize(size_t(decoded_->num_points()) * 3);
    for (draco::PointIndex i(0); i < decoded_->num_points(); ++i)
      position->GetValue(position->mapped_index(i), &out.positions[3 * size_t(i.value())]);
    out.triangles.resize(size_t(decoded_->num_faces()) * 3);
    for (draco::FaceIndex k(0); k < decoded_->num_faces(); ++k)
      for (int j = 0; j < 3; ++j) out.triangles[3 * size_t(k.value()) + j] = decoded_->face(k)[j].value();
    return verifyByCells(*input_, out, CellGrid::dracoGrid(*input_, bits_));
  }

  void releaseDecoded() override { decoded_.reset(); }
  void releaseInput() override {
    mesh_.reset();
    input_ = nullptr;
  }

 private:
  CodecInfo info_;
  int level_;
  int bits_ = 14;
  const wfc::Mesh* input_ = nullptr;
  std::unique_ptr<draco::Mesh> mesh_;
  std::unique_ptr<draco::Mesh> decoded_;
};

}  // namespace

std::unique_ptr<Codec> makeDracoCodec(int compression_level) { return std::make_unique<DracoCodec>(compression_level); }

}  // namespace wfc_bench

// The two codecs of wfc_bench_attributes. Draco's mesh is built as
// peers/draco_peer.cpp builds it (one point per input vertex, identity
// mapping, one face per input face, nothing deduplicated), with one more
// identity-mapped attribute per wfc attribute: normal -> NORMAL, texcoord ->
// TEX_COORD, color -> COLOR (integer colours normalized, as a PLY's uchar
// colours are), generic -> GENERIC, each in its own data type.
#include "attribute_codecs.h"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/core/draco_version.h>
#include <draco/mesh/mesh.h>


#include "cell_grid.h"
#include "wfc/verify.h"

namespace wfc_bench {
namespace {

std::vector<std::vector<double>> valuesOf(const wfc::Mesh& m) {
  std::vector<std::vector<double>> out;
  for (const wfc::VertexAttribute& a : m.attributes) out.push_back(attributeValues(a));
  return out;
}

class WfcAttributeCodec : public AttributeCodec {
 public:
  explicit WfcAttributeCodec(const AttributeSettings& s) : options_(wfcAttributeOptions(s)) {}
  std::string name() const override { return "wfc-L" + std::to_string(options_.level); }
  std::string version() const override { return "wfc format " + std::to_string(wfc::formatVersion()); }
  wfc::Status prepare(const wfc::Mesh& mesh) override {
    input_ = &mesh;
    return wfc::Status::success();
  }
  wfc::Status encode(std::vector<uint8_t>& out) override { return wfc::encode(*input_, options_, out); }
  wfc::Status decode(const std::vector<uint8_t>& bytes) override {
    return wfc::decode(bytes.data(), bytes.size(), wfc::DecodeLimits{}, decoded_);
  }
  RoundTrip verify() const override {
    RoundTrip r;
    const wfc::Status st = wfc::verifyDecoded(*input_, options_, decoded_);
    std::vector<AttributeBound> bounds;
    for (const wfc::VertexAttribute& a : input_->attributes) bounds.push_back(wfcAttributeBound(a, options_));
    // The decoded attributes must be the input's, in its order, for the
    // cell check to pair them (verifyDecoded checks this too).
    bool same_list = decoded_.attributes.size() == input_->attributes.size();
    for (size_t a = 0; same_list && a < decoded_.attributes.size(); ++a)
      same_list = decoded_.attributes[a].kind == input_->attributes[a].kind &&
                  decoded_.attributes[a].type == input_->attributes[a].type &&
                  decoded_.attributes[a].components == input_->attributes[a].components;
    AttributeCheck cells;
    if (same_list)
      cells = checkAttributes(*input_, decoded_, valuesOf(decoded_),
                              CellGrid::wfcGrid(*input_, options_.quantization_bits), bounds);
    else
      cells.message = "decoded attribute list differs from the input's";
    r.worst = cells.worst;
    if (!st.ok()) {
      r.verdict = RoundTrip::Verdict::kFailed;
      r.message = std::string("verifyDecoded: ") + wfc::errorName(st.code) + ": " + st.message;
      return r;
    }
    r.verdict = RoundTrip::Verdict::kExact;
    if (!cells.ok) r.note = "verifyDecoded passed but the cell check did not: " + cells.message;
    return r;
  }
  void releaseDecoded() override { decoded_ = wfc::Mesh{}; }

 private:
  wfc::EncodeOptions options_;
  const wfc::Mesh* input_ = nullptr;
  wfc::Mesh decoded_;
};

draco::DataType dracoType(wfc::AttributeType t) {
  switch (t) {
    case wfc::AttributeType::kFloat32: return draco::DT_FLOAT32;
    case wfc::AttributeType::kInt8: return draco::DT_INT8;
    case wfc::AttributeType::kUint8: return draco::DT_UINT8;
    case wfc::AttributeType::kInt16: return draco::DT_INT16;
    case wfc::AttributeType::kUint16: return draco::DT_UINT16;
    case wfc::AttributeType::kInt32: return draco::DT_INT32;
    case wfc::AttributeType::kUint32: return draco::DT_UINT32;
  }
  return draco::DT_INVALID;
}

draco::GeometryAttribute::Type dracoKind(wfc::AttributeKind k) {
  switch (k) {
    case wfc::AttributeKind::kNormal: return draco::GeometryAttribute::NORMAL;
    case wfc::AttributeKind::kTexCoord: return draco::GeometryAttribute::TEX_COORD;
    case wfc::AttributeKind::kColor: return draco::GeometryAttribute::COLOR;
    case wfc::AttributeKind::kGeneric: return draco::GeometryAttribute::GENERIC;
  }
  return draco::GeometryAttribute::GENERIC;
}

class DracoAttributeCodec : public AttributeCodec {
 public:
  explicit DracoAttributeCodec(const AttributeSettings& s) : settings_(s) {}
  std::string name() const override { return "draco-cl" + std::to_string(settings_.draco_level); }
  std::string version() const override { return std::string("Draco ") + draco::kDracoVersion; }

  wfc::Status prepare(const wfc::Mesh& mesh) override {
    input_ = &mesh;
    const size_t n = mesh.vertexCount(), f = mesh.triangleCount();
    auto dm = std::make_unique<draco::Mesh>();
    dm->set_num_points(draco::PointIndex::ValueType(n));
    auto add = [&](draco::GeometryAttribute::Type type, uint32_t components, draco::DataType dt, bool normalized,
                   const void* data, size_t bytes) {
      draco::GeometryAttribute g;
      g.Init(type, nullptr, uint8_t(components), dt, normalized, int64_t(draco::DataTypeLength(dt) * components), 0);
      const int id = dm->AddAttribute(g, /*identity_mapping=*/true, draco::AttributeValueIndex::ValueType(n));
      if (id >= 0 && bytes) dm->attribute(id)->buffer()->Write(0, data, bytes);
      return id;
    };
    if (add(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32, false, mesh.positions.data(),
            mesh.positions.size() * sizeof(float)) != 0)
      return wfc::Status::failure(wfc::Error::kInvalidArgument, "draco: AddAttribute(POSITION) failed");
    for (size_t a = 0; a < mesh.attributes.size(); ++a) {
      const wfc::VertexAttribute& v = mesh.attributes[a];
      const bool normalized = v.kind == wfc::AttributeKind::kColor && v.type != wfc::AttributeType::kFloat32;
      // Attribute ids (= unique ids) are 1 + the wfc attribute's index.
      if (add(dracoKind(v.kind), v.components, dracoType(v.type), normalized, v.data.data(), v.data.size()) !=
          int(a + 1))
        return wfc::Status::failure(wfc::Error::kInvalidArgument, "draco: AddAttribute(" + v.name + ") failed");
    }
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
    encoder.SetSpeedOptions(10 - settings_.draco_level, 10 - settings_.draco_level);
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, settings_.position_bits);
    // Draco quantizes float attributes only; integer ones (uint8 colours)
    // are coded as they are whatever these say.
    encoder.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, settings_.normal_bits);
    encoder.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, settings_.texcoord_bits);
    encoder.SetAttributeQuantization(draco::GeometryAttribute::COLOR, settings_.color_bits);
    encoder.SetAttributeQuantization(draco::GeometryAttribute::GENERIC, settings_.generic_bits);
    draco::EncoderBuffer buffer;
    const draco::Status st = encoder.EncodeMeshToBuffer(*mesh_, &buffer);
    if (!st.ok()) return wfc::Status::failure(wfc::Error::kInvalidArgument, std::string("draco encode: ") + st.error_msg());
    out.assign(buffer.data(), buffer.data() + buffer.size());
    return wfc::Status::success();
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

  RoundTrip verify() const override {
    RoundTrip r;
    const wfc::Mesh& in = *input_;
    const draco::PointAttribute* position = decoded_->GetNamedAttribute(draco::GeometryAttribute::POSITION);
    if (!position && decoded_->num_points() > 0) {
      r.message = "decoded mesh has no position attribute";
      return r;
    }
    // Values through the point -> value map: edgebreaker renumbers points.
    const size_t np = decoded_->num_points();
    wfc::Mesh out;
    out.positions.resize(np * 3);
    for (draco::PointIndex i(0); i < decoded_->num_points(); ++i)
      position->GetValue(position->mapped_index(i), &out.positions[3 * size_t(i.value())]);
    out.triangles.resize(size_t(decoded_->num_faces()) * 3);
    for (draco::FaceIndex k(0); k < decoded_->num_faces(); ++k)
      for (int j = 0; j < 3; ++j) out.triangles[3 * size_t(k.value()) + j] = decoded_->face(k)[j].value();
    std::vector<std::vector<double>> values;
    std::vector<AttributeBound> bounds;
    for (size_t a = 0; a < in.attributes.size(); ++a) {
      const wfc::VertexAttribute& v = in.attributes[a];
      const draco::PointAttribute* att = decoded_->GetAttributeByUniqueId(uint32_t(a + 1));
      if (!att || att->attribute_type() != dracoKind(v.kind) || att->num_components() != v.components ||
          att->data_type() != dracoType(v.type)) {
        r.message = "attribute " + v.name + " is missing from the decoded mesh or has another type or size";
        return r;
      }
      // The bytes as decoded, in the input's type, read as doubles (not
      // through ConvertValue, which scales normalized integers to [0, 1]).
      wfc::VertexAttribute d;
      d.type = v.type;
      d.components = v.components;
      const size_t value_bytes = wfc::attributeTypeSize(v.type) * v.components;
      d.data.resize(np * value_bytes);
      for (draco::PointIndex i(0); i < decoded_->num_points(); ++i)
        att->GetValue(att->mapped_index(i), d.data.data() + size_t(i.value()) * value_bytes);
      values.push_back(attributeValues(d));
      bounds.push_back(dracoAttributeBound(v, settings_.bitsFor(v.kind)));
    }
    const AttributeCheck cells =
        checkAttributes(in, out, values, CellGrid::dracoGrid(in, settings_.position_bits), bounds);
    r.worst = cells.worst;
    if (!cells.ok) {
      r.message = cells.message;
      return r;
    }
    if (np == in.vertexCount() && out.triangleCount() == in.triangleCount() && cells.changes.unchanged()) {
      r.verdict = RoundTrip::Verdict::kExact;
    } else {
      r.verdict = RoundTrip::Verdict::kChanged;
      r.message = "points " + std::to_string(in.vertexCount()) + " -> " + std::to_string(np) + ", faces " +
                  std::to_string(in.triangleCount()) + " -> " + std::to_string(out.triangleCount()) + "; " +
                  cells.changes.summary();
    }
    return r;
  }

  void releaseDecoded() override { decoded_.reset(); }

 private:
  AttributeSettings settings_;
  const wfc::Mesh* input_ = nullptr;
  std::unique_ptr<draco::Mesh> mesh_;
  std::unique_ptr<draco::Mesh> decoded_;
};

}  // namespace

int AttributeSettings::bitsFor(wfc::AttributeKind kind) const {
  switch (kind) {
    case wfc::AttributeKind::kNormal: return normal_bits;
    case wfc::AttributeKind::kTexCoord: return texcoord_bits;
    case wfc::AttributeKind::kColor: return color_bits;
    case wfc::AttributeKind::kGeneric: return generic_bits;
  }
  return 0;
}

const char* verdictName(RoundTrip::Verdict v) {
  switch (v) {
    case RoundTrip::Verdict::kExact: return "exact";
    case RoundTrip::Verdict::kChanged: return "changed";
    case RoundTrip::Verdict::kFailed: return "FAIL";
  }
  return "?";
}

wfc::EncodeOptions wfcAttributeOptions(const AttributeSettings& s) {
  wfc::EncodeOptions o;
  o.level = s.wfc_level;
  o.quantization_bits = s.position_bits;
  o.normal_bits = s.normal_bits;
  o.texcoord_bits = s.texcoord_bits;
  o.color_bits = s.color_bits;
  o.generic_bits = s.generic_bits;
  return o;
}

std::unique_ptr<AttributeCodec> makeWfcAttributeCodec(const AttributeSettings& s) {
  return std::make_unique<WfcAttributeCodec>(s);
}
std::unique_ptr<AttributeCodec> makeDracoAttributeCodec(const AttributeSettings& s) {
  return std::make_unique<DracoAttributeCodec>(s);
}

}  // namespace wfc_bench

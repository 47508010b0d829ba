// wfc::decode and wfc::readInfo: container -> vertices and edges -> the
// reconstruction -> corrections -> winding -> (order) -> mesh.
#include <algorithm>
#include <cmath>

#include "container.h"
#include "corrections.h"
#include "hint_codec.h"
#include "edge_codec.h"
#include "edge_front_codec.h"
#include "face_model.h"
#include "order_codec.h"
#include "parallelogram_codec.h"
#include "quantization.h"
#include "vertex_codec.h"
#include "winding.h"
#include "winding_v1.h"
#include "wfc/wfc.h"

namespace wfc {
namespace {

// Versions 1 and 2 code positions on their own (format-spec 9.1); versions
// 3 and 4 predict quantized cells over the decoded faces and edges (9.3,
// 9.4), so their vertex stream is read last.
// faces: the decoded face instances (versions 3 and 4; their candidates carry the edge ids).
struct DecodedFaces {
  const std::vector<Candidate>* candidates = nullptr;
  const std::vector<uint32_t>* instances = nullptr;
  const std::vector<std::pair<uint32_t, uint32_t>>* edges = nullptr;
};

Status decodePositions(const Header& h, const RawStreams& raw, const DecodedFaces& faces, std::vector<float>& positions) {
  const std::vector<uint8_t>& s = raw[kVertexStream];
  if (h.flags & kFlagFloatPositions) return readFloatVertices(s.data(), s.size(), h.vertex_count, positions);
  // The default grid holds cells 0 .. 2^bits - 1; an explicit one any int32.
  int64_t min_cell = 0, max_cell = (int64_t(1) << h.quantization_bits) - 1;
  if (h.flags & kFlagExplicitGrid) min_cell = INT32_MIN, max_cell = INT32_MAX;
  std::vector<int32_t> cells;
  // A version 4 stream names its prediction order (format-spec 9.4); version 3 uses vertex id order.
  const VertexStreamVersion version = h.version >= 4 ? VertexStreamVersion::k4 : VertexStreamVersion::k3;
  Status st = h.version >= 3 ? readPredictedCells(s.data(), s.size(), h.vertex_count, *faces.candidates,
                                                  *faces.instances, *faces.edges, version, min_cell, max_cell, cells)
                             : readQuantizedVertices(s.data(), s.size(), h.vertex_count, min_cell, max_cell, cells);
  if (!st.ok()) return st;
  positions.resize(cells.size());
  for (size_t i = 0; i < cells.size(); ++i) {
    positions[i] = dequantize(h.grid_origin[i % 3], h.grid_step, cells[i]);
    if (!std::isfinite(positions[i]))
      return Status::failure(Error::kCorruptStream, "vertex stream: vertex " + std::to_string(i / 3) +
                                                        " decodes outside the float range");
  }
  return Status::success();
}

Status decodeCanonical(const Header& h, const RawStreams& raw, const DecodeLimits& limits, Mesh& mesh) {
  Status st;
  if (h.version <= 2) {
    st = decodePositions(h, raw, DecodedFaces{}, mesh.positions);
    if (!st.ok()) return st;
  }

  FaceModel model;
  const std::vector<uint8_t>& es = raw[kEdgeStream];
  st = h.version >= 3 ? readFrontEdges(es.data(), es.size(), h.vertex_count, h.edge_count, model.edges)
                      : readEdges(es.data(), es.size(), h.vertex_count, h.edge_count, model.edges);
  if (!st.ok()) return st;
  uint64_t max_candidates = limits.max_candidates ? limits.max_candidates : defaultCandidateLimit(h.edge_count);
  const uint64_t max_work = limits.max_work ? limits.max_work : defaultWorkLimit(h.edge_count);
  st = listCandidates(h.vertex_count, max_candidates, max_work, model);
  if (!st.ok()) return st;
  // Version 1 numbered candidates in lexicographic order of their vertices.
  if (h.version == 1)
    std::sort(model.candidates.begin(), model.candidates.end(), [](const Candidate& a, const Candidate& b) {
      return std::lexicographical_compare(a.v, a.v + 3, b.v, b.v + 3);
    });
  Hints hints;
  const std::vector<uint8_t>& hs = raw[kHintStream];
  st = readHints(hs.data(), hs.size(), h.edge_count, model.candidates.size(), hints);
  if (!st.ok()) return st;
  ReplayedDecisions decisions(hints.decisions);
  st = reconstructModel(Reconstruction(h.reconstruction), edgeFaceNeeds(h.edge_count, hints.edge_face_counts), decisions,
                        max_work, model);
  if (!st.ok()) return st;
  if (decisions.ranShort())
    return Status::failure(Error::kCorruptStream, "hint stream: the reconstruction asks for more decisions");
  if (!decisions.usedAll()) return Status::failure(Error::kCorruptStream, "hint stream: decisions left unused");

  Corrections corrections;
  const std::vector<uint8_t>& cs = raw[kCorrectionStream];
  st = readCorrections(cs.data(), cs.size(), model.accepted, h.vertex_count, h.triangle_count, corrections);
  if (!st.ok()) return st;
  if (corrections.count() != h.correction_count)
    return Status::failure(Error::kCorruptStream, "correction stream: " + std::to_string(corrections.count()) +
                                                      " corrections, header says " +
                                                      std::to_string(h.correction_count));
  std::vector<uint32_t> instances = faceInstances(model.accepted, corrections);
  if (instances.size() + corrections.explicit_faces.size() != h.triangle_count)
    return Status::failure(Error::kCorruptStream,
                           "decoded " + std::to_string(instances.size() + corrections.explicit_faces.size()) +
                               " triangles, header says " + std::to_string(h.triangle_count));

  const std::vector<uint8_t>& ws = raw[kWindingStream];
  std::vector<uint8_t> orientation;
  if (h.version == 1) {
    std::vector<uint32_t> exceptions;
    st = readWindingV1(ws.data(), ws.size(), instances.size(), exceptions);
    if (!st.ok()) return st;
    orientation = applyWindingV1(model.candidates, instances, h.edge_count, exceptions);
  } else {
    WindingHints winding;
    st = readWinding(ws.data(), ws.size(), h.edge_count, instances.size(), winding);
    if (!st.ok()) return st;
    st = applyWinding(model.candidates, instances, h.edge_count, winding, orientation);
    if (!st.ok()) return st;
  }

  canonicalFaces(model.candidates, instances, orientation, corrections, mesh.triangles);
  if (h.version >= 3)
    return decodePositions(h, raw, DecodedFaces{&model.candidates, &instances, &model.edges}, mesh.positions);
  return Status::success();
}

// KEEP_ORDER: move the canonical mesh into the input's order (format-spec 11).
Status restoreOrder(const Header& h, const RawStreams& raw, Mesh& mesh) {
  std::vector<uint32_t> vertex_of_canonical;
  std::vector<uint64_t> face_codes;
  const std::vector<uint8_t>& os = raw[kOrderStream];
  Status st = readOrder(os.data(), os.size(), h.vertex_count, h.triangle_count, vertex_of_canonical, face_codes);
  if (!st.ok()) return st;
  Mesh out;
  out.positions.resize(mesh.positions.size());
  for (size_t i = 0; i < vertex_of_canonical.size(); ++i)
    for (int d = 0; d < 3; ++d) out.positions[3 * size_t(vertex_of_canonical[i]) + d] = mesh.positions[3 * i + d];
  out.triangles.resize(mesh.triangles.size());
  for (size_t k = 0; k < face_codes.size(); ++k) {
    const uint32_t* t = &mesh.triangles[3 * (face_codes[k] / 3)];
    const uint32_t r = uint32_t(face_codes[k] % 3);
    for (int j = 0; j < 3; ++j) out.triangles[3 * k + j] = vertex_of_canonical[t[(r + j) % 3]];
  }
  mesh = std::move(out);
  return Status::success();
}

}  // namespace

Status readInfo(const uint8_t* data, size_t size, StreamInfo& info) {
  info = StreamInfo{};
  Header h;
  Status st = readHeader(data, size, h);
  if (!st.ok()) return st;
  info = streamInfoOf(h);
  return Status::success();
}

Status decode(const uint8_t* data, size_t size, const DecodeLimits& limits, Mesh& out) {
  out = Mesh{};
  Header h;
  RawStreams raw;
  Status st = readContainer(data, size, limits, h, raw);
  if (st.ok()) st = decodeCanonical(h, raw, limits, out);
  if (st.ok() && (h.flags & kFlagKeepOrder)) st = restoreOrder(h, raw, out);
  if (!st.ok()) out = Mesh{};
  return st;
}

}  // namespace wfc

// wfc::decode and wfc::readInfo, in the order of the format spec:
// container (3) -> edge stream (10) -> edge graph and 3-cycles (6.1, 6.2)
// -> hint stream and reconstruction (12, 6.3/6.4) -> corrections (7)
// -> winding (8) -> canonical faces (5.2) -> vertex stream (9)
// -> (order stream, 11) -> mesh.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "container/container.h"
#include "streams/attribute_stream.h"
#include "decode_profile.h"
#include "prepare/quantization.h"
#include "reconstruction/corrections.h"
#include "reconstruction/decisions.h"
#include "reconstruction/face_model.h"
#include "reconstruction/orientation.h"
#include "streams/correction_stream.h"
#include "streams/edge_stream.h"
#include "streams/hint_stream.h"
#include "streams/order_stream.h"
#include "streams/vertex_stream.h"
#include "streams/winding_stream.h"
#include "wfc/wfc.h"

namespace wfc {
namespace {

// Marks the end of each stage when profiling; free otherwise.
class StageClock {
 public:
  explicit StageClock(DecodeProfile* profile) : profile_(profile) {
    if (profile_) last_ = std::chrono::steady_clock::now();
  }
  void stageDone(int stage) {
    if (!profile_) return;
    const auto now = std::chrono::steady_clock::now();
    profile_->seconds[stage] = std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  DecodeProfile* profile_;
  std::chrono::steady_clock::time_point last_;
};

// The faces: edges, candidates, reconstruction, corrections, winding
// (format-spec 6 to 8), into mesh.triangles in canonical order (5.2).
// instances: the face instances (7.2), which the vertex stream predicts over.
Status decodeFaces(const Header& h, const Streams& streams, const DecodeLimits& limits, FaceModel& model,
                   std::vector<uint32_t>& face_edges, Mesh& mesh, StageClock& clock) {
  const StreamView es = streams[kEdgeStream];
  Status st = readFrontEdges(es.data, es.size, h.vertex_count, h.edge_count, model.edges);
  if (!st.ok()) return st;
  clock.stageDone(1);
  const uint64_t candidate_limit = limits.max_candidates ? limits.max_candidates : defaultCandidateLimit(h.edge_count);
  const uint64_t memory_budget = candidateBudget(h, limits);
  const uint64_t max_candidates = std::min(candidate_limit, memory_budget);
  const uint64_t max_work = limits.max_work ? limits.max_work : defaultWorkLimit(h.edge_count);
  st = listCandidates(h.vertex_count, max_candidates, max_work, model);
  if (!st.ok() && st.code == Error::kLimitExceeded && memory_budget < candidate_limit &&
      model.candidates.size() >= memory_budget)
    return Status::failure(Error::kLimitExceeded,
                           "edge graph: more than " + std::to_string(memory_budget) +
                               " 3-cycles would take more working memory than DecodeLimits::max_memory_bytes (" +
                               std::to_string(limits.max_memory_bytes) + ")");
  if (!st.ok()) return st;
  clock.stageDone(2);

  Hints hints;
  const StreamView hs = streams[kHintStream];
  st = readHints(hs.data, hs.size, h.edge_count, model.candidates.size(), hints);
  if (!st.ok()) return st;
  ReplayedDecisions decisions(hints.decisions);
  // What B + 40 C (format-spec 13) leaves the propagation's phase 2,
  // checked before it allocates.
  const uint64_t phase2_budget = phase2Budget(h, limits, model.candidates.size());
  st = reconstructModel(Reconstruction(h.reconstruction), edgeFaceNeeds(h.edge_count, hints.edge_face_counts), decisions,
                        max_work, phase2_budget, model);
  if (!st.ok()) return st;
  if (decisions.ranShort())
    return Status::failure(Error::kCorruptStream, "hint stream: the reconstruction asks for more decisions");
  if (!decisions.usedAll()) return Status::failure(Error::kCorruptStream, "hint stream: decisions left unused");
  clock.stageDone(3);

  Corrections corrections;
  const StreamView cs = streams[kCorrectionStream];
  st = readCorrections(cs.data, cs.size, model.accepted, h.vertex_count, h.triangle_count, corrections);
  if (!st.ok()) return st;
  if (corrections.count() != h.correction_count)
    return Status::failure(Error::kCorruptStream, "correction stream: " + std::to_string(corrections.count()) +
                                                      " corrections, header says " +
                                                      std::to_string(h.correction_count));
  std::vector<uint32_t> instances = faceInstances(model.accepted, corrections);
  // What only the reconstruction reads, freed before the arrays of the
  // faces and the vertex predictor's tables are made (the decode's peaks).
  model.graph = EdgeGraph{};
  std::vector<uint32_t>().swap(model.edge_share);
  std::vector<uint8_t>().swap(model.accepted);
  if (instances.size() + corrections.explicit_faces.size() != h.triangle_count)
    return Status::failure(Error::kCorruptStream,
                           "decoded " + std::to_string(instances.size() + corrections.explicit_faces.size()) +
                               " triangles, header says " + std::to_string(h.triangle_count));
  clock.stageDone(4);

  const StreamView ws = streams[kWindingStream];
  WindingHints winding;
  st = readWinding(ws.data, ws.size, h.edge_count, instances.size(), winding);
  if (!st.ok()) return st;
  std::vector<uint8_t> orientation;
  st = applyWinding(model.candidates, instances, h.edge_count, winding, orientation);
  if (!st.ok()) return st;
  clock.stageDone(5);
  canonicalFaces(model.candidates, instances, orientation, corrections, mesh.triangles);
  // What the predictors need of the candidates (PredictorFaces): the edge
  // ids of each face instance, in the corner order canonicalFaces wrote;
  // then the candidates go, a third of the decoder's memory, before the
  // predictor builds its tables (the peak).
  face_edges.resize(3 * instances.size());
  for (size_t i = 0; i < instances.size(); ++i) {
    const Candidate& c = model.candidates[instances[i]];
    // c.e: (v0,v1), (v1,v2), (v2,v0); orientation 1 has the corners v0 v2 v1.
    uint32_t* e = &face_edges[3 * i];
    e[0] = orientation[i] ? c.e[2] : c.e[0];
    e[1] = c.e[1];
    e[2] = orientation[i] ? c.e[0] : c.e[2];
  }
  std::vector<Candidate>().swap(model.candidates);
  clock.stageDone(6);
  return Status::success();
}

// Positions (format-spec 9, 4.3): read last, because quantized cells are
// predicted over the decoded faces.
Status decodePositions(const Header& h, const Streams& streams, const PredictorFaces& faces, const EdgeList& edges,
                       std::vector<uint32_t>& face_edges, std::vector<float>& positions) {
  const StreamView s = streams[kVertexStream];
  if (h.flags & kFlagFloatPositions) return readFloatVertices(s.data, s.size, h.vertex_count, positions);
  // The default grid holds cells 0 .. 2^bits - 1; an explicit one any int32.
  int64_t min_cell = 0, max_cell = (int64_t(1) << h.quantization_bits) - 1;
  if (h.flags & kFlagExplicitGrid) min_cell = INT32_MIN, max_cell = INT32_MAX;
  std::vector<int32_t> cells;
  // Without attribute streams nothing after the positions reads the faces'
  // edge ids: they go once the predictor has its tables.
  auto release = [&] {
    if (h.attributes.empty()) std::vector<uint32_t>().swap(face_edges);
  };
  Status st = readPredictedCells(s.data, s.size, h.vertex_count, faces, edges, min_cell, max_cell,
                                 (h.flags & kFlagCopies) != 0, cells, release);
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

// Attributes (format-spec 16): read after the positions, which the
// octahedral normals are predicted from, in canonical vertex order.
Status decodeAttributes(const Header& h, const PredictorFaces& faces, const EdgeList& edges, Mesh& mesh) {
  const AttributeContext context{h.vertex_count, faces, &edges, mesh.positions.data(), mesh.triangles.data(),
                                 h.triangle_count};
  mesh.attributes.resize(h.attributes.size());
  for (size_t i = 0; i < h.attributes.size(); ++i) {
    Status st = readAttributeStream(h.attributes[i], context, mesh.attributes[i]);
    if (!st.ok()) return st;
  }
  return Status::success();
}

// KEEP_ORDER: move the canonical mesh into the input's order (format-spec 11).
Status restoreOrder(const Header& h, const Streams& streams, const EdgeList& edges, Mesh& mesh) {
  std::vector<uint32_t> vertex_of_canonical;
  std::vector<uint64_t> face_codes;
  const StreamView os = streams[kOrderStream];
  CanonicalMesh canonical{h.vertex_count, mesh.positions.data(), mesh.triangles.data(), h.triangle_count, &edges};
  Status st = readOrder(os.data, os.size, canonical, vertex_of_canonical, face_codes);
  if (!st.ok()) return st;
  Mesh out;
  out.positions.resize(mesh.positions.size());
  for (size_t i = 0; i < vertex_of_canonical.size(); ++i)
    for (int d = 0; d < 3; ++d) out.positions[3 * size_t(vertex_of_canonical[i]) + d] = mesh.positions[3 * i + d];
  out.attributes.resize(mesh.attributes.size());
  for (size_t a = 0; a < mesh.attributes.size(); ++a) {
    const VertexAttribute& from = mesh.attributes[a];
    VertexAttribute& to = out.attributes[a];
    to = from;
    const size_t value_bytes = attributeTypeSize(from.type) * from.components;
    for (size_t i = 0; i < vertex_of_canonical.size(); ++i)
      std::memcpy(to.data.data() + size_t(vertex_of_canonical[i]) * value_bytes, from.data.data() + i * value_bytes,
                  value_bytes);
  }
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

Status decodeProfiled(const uint8_t* data, size_t size, const DecodeLimits& limits, Mesh& out,
                      DecodeProfile* profile) {
  out = Mesh{};
  StageClock clock(profile);
  Header h;
  Streams streams;
  FaceModel model;
  std::vector<uint32_t> face_edges;
  Status st = readContainer(data, size, limits, h, streams);
  clock.stageDone(0);
  if (st.ok()) st = decodeFaces(h, streams, limits, model, face_edges, out, clock);
  const PredictorFaces faces = PredictorFaces::ofTriples(out.triangles.data(), face_edges.data(), face_edges.size() / 3);
  if (st.ok()) st = decodePositions(h, streams, faces, model.edges, face_edges, out.positions);
  if (st.ok() && !h.attributes.empty()) st = decodeAttributes(h, faces, model.edges, out);
  clock.stageDone(7);
  if (st.ok() && (h.flags & kFlagKeepOrder)) st = restoreOrder(h, streams, model.edges, out);
  clock.stageDone(8);
  if (!st.ok()) out = Mesh{};
  return st;
}

Status decode(const uint8_t* data, size_t size, const DecodeLimits& limits, Mesh& out) {
  return decodeProfiled(data, size, limits, out, nullptr);
}

}  // namespace wfc

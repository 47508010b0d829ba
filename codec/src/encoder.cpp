// wfc::encode and wfc::analyze: input mesh -> canonical vertex order ->
// edge set -> reconstruction (the decoder's own) -> corrections, winding,
// order -> container.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "attributes/attribute_coding.h"
#include "container/container.h"
#include "prepare/canonical_order.h"
#include "prepare/quantization.h"
#include "reconstruction/corrections.h"
#include "reconstruction/decisions.h"
#include "reconstruction/face_model.h"
#include "reconstruction/orientation.h"
#include "streams/correction_stream.h"
#include "streams/edge_stream.h"
#include "streams/hint_stream.h"
#include "streams/attribute_stream.h"
#include "streams/order_stream.h"
#include "streams/vertex_stream.h"
#include "streams/winding_stream.h"
#include "wfc/wfc.h"

namespace wfc {
namespace {

// From this --level on the vertex stream is also tried with snapping (9.1.6).
constexpr int kSnappingLevel = 5;
// From this --level on the vertex stream predicts in the prediction order
// (9.1.2): about 3% fewer vertex-stream bits, about a quarter more decode time
// (bench/COMPRESSION.md); from kBothOrdersLevel on both orders are written
// and the smaller kept (the id order wins on regular grids).
constexpr int kPredictionOrderLevel = 8;
constexpr int kBothOrdersLevel = 10;

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Status validateMesh(const Mesh& mesh) {
  if (mesh.positions.size() % 3 != 0)
    return Status::failure(Error::kInvalidMesh, "positions size is not a multiple of 3");
  if (mesh.triangles.size() % 3 != 0)
    return Status::failure(Error::kInvalidMesh, "triangles size is not a multiple of 3");
  if (mesh.vertexCount() > UINT32_MAX || mesh.triangleCount() > UINT32_MAX)
    return Status::failure(Error::kUnrepresentable, "more than 2^32 - 1 vertices or triangles");
  for (size_t i = 0; i < mesh.positions.size(); ++i)
    if (!std::isfinite(mesh.positions[i]))
      return Status::failure(Error::kInvalidMesh, "vertex " + std::to_string(i / 3) + " has a non-finite coordinate");
  const uint32_t n = uint32_t(mesh.vertexCount());
  for (size_t i = 0; i < mesh.triangles.size(); ++i)
    if (mesh.triangles[i] >= n)
      return Status::failure(Error::kInvalidMesh, "triangle " + std::to_string(i / 3) + " references vertex " +
                                                      std::to_string(mesh.triangles[i]) + " of " + std::to_string(n));
  if (mesh.attributes.size() > kMaxAttributes)
    return Status::failure(Error::kUnrepresentable, "more than 255 attributes");
  for (size_t i = 0; i < mesh.attributes.size(); ++i) {
    Status st = validateAttribute(mesh.attributes[i], mesh.vertexCount(), i);
    if (!st.ok()) return st;
  }
  return Status::success();
}

// Everything the encoder derives before writing bytes.
struct Prepared {
  Grid grid;
  std::vector<uint32_t> vertex_of_canonical;
  std::vector<int32_t> cells;            // canonical order (quantized)
  std::vector<float> float_positions;    // canonical order (lossless)
  std::vector<CornerTriple> input_faces; // input order, canonical vertex ids
  FaceModel model;
  Corrections corrections;
  std::vector<uint32_t> instances;
  std::vector<uint8_t> orientation;
  WindingHints winding;
  std::vector<uint32_t> candidate_of_face;  // per input face; UINT32_MAX for explicit faces
  Hints hints;                               // what the hint stream tells the reconstruction
  uint64_t faces_missed = 0;
  uint64_t duplicate_copies = 0;
  Reconstruction reconstruction = Reconstruction::kPropagate;  // what the stream's decoder runs
  double listing_seconds = 0;               // graph and 3-cycle listing, as the decoder runs them
  double reconstruction_seconds = 0;        // the chosen variant's reconstruction
};

// The edges whose distinct face count differs from 2, and the subset with
// three or more (non-manifold).
void edgesOffTwo(const FaceModel& model, const std::vector<uint32_t>& want, std::vector<EdgeFaceCount>& all,
                 std::vector<EdgeFaceCount>& non_manifold) {
  std::vector<uint32_t> faces(model.graph.edge_count, 0);
  for (size_t c = 0; c < model.candidates.size(); ++c)
    if (want[c] > 0)
      for (uint32_t e : model.candidates[c].e) ++faces[e];
  for (uint32_t e = 0; e < model.graph.edge_count; ++e) {
    if (faces[e] != 2) all.push_back({e, faces[e]});
    if (faces[e] > 2) non_manifold.push_back({e, faces[e]});
  }
}

// Runs the decoder's reconstruction, answering its questions from the input,
// under each hint set worth trying (none; the non-manifold edges' face counts;
// every edge's count that is not 2), and keeps the one whose corrections and
// hints take the fewest bytes: side information only where it pays for
// itself.
Status chooseHints(const EncodeOptions& options, const std::vector<uint32_t>& want,
                   const std::vector<CornerTriple>& explicit_faces, Prepared& p) {
  std::vector<std::vector<EdgeFaceCount>> hint_sets(1);
  uint64_t best_cost = UINT64_MAX;
  for (size_t variant = 0; variant < hint_sets.size(); ++variant) {
    RecordingDecisions decisions(want);
    Hints hints;
    hints.edge_face_counts = hint_sets[variant];
    std::vector<uint8_t> accepted;
    ReconstructionStats stats;
    const auto start = std::chrono::steady_clock::now();
    Status st = reconstructFaces(options.reconstruction, p.model.graph, p.model.candidates, p.model.edge_share,
                                 edgeFaceNeeds(p.model.graph.edge_count, hints.edge_face_counts), decisions, accepted,
                                 stats, defaultWorkLimit(p.model.graph.edge_count));
    if (!st.ok()) return Status::failure(Error::kUnrepresentable, st.message);
    const double seconds = secondsSince(start);
    hints.decisions = decisions.bits();
    Corrections corrections = computeCorrections(accepted, want, explicit_faces);
    std::vector<uint8_t> raw;
    writeCorrections(corrections, raw);
    uint64_t cost = raw.size();
    writeHints(hints, raw);
    cost += raw.size();
    if (cost < best_cost) {
      best_cost = cost;
      p.model.accepted = std::move(accepted);
      p.model.stats = stats;
      p.corrections = std::move(corrections);
      p.hints = std::move(hints);
      p.reconstruction_seconds = seconds;
    }
    // Hints only serve the propagating reconstruction, and only where the
    // priors cost corrections.
    if (variant == 0 && options.reconstruction == Reconstruction::kPropagate && p.corrections.count() > 0) {
      std::vector<EdgeFaceCount> all, non_manifold;
      edgesOffTwo(p.model, want, all, non_manifold);
      if (!non_manifold.empty()) hint_sets.push_back(non_manifold);
      if (all.size() != non_manifold.size()) hint_sets.push_back(all);
    }
  }
  return Status::success();
}

bool hasRepeatedVertex(const CornerTriple& t) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; }

Status prepare(const Mesh& mesh, const EncodeOptions& options, Prepared& p) {
  Status st = validateMesh(mesh);
  if (!st.ok()) return st;
  if (options.level < 0 || options.level > 10)
    return Status::failure(Error::kInvalidArgument, "level must be 0..10, got " + std::to_string(options.level));
  st = chooseGrid(mesh, options, p.grid);
  if (!st.ok()) return st;
  const uint32_t n = uint32_t(mesh.vertexCount());

  // Canonical vertex order (format-spec 5.1) from the values the decoder sees.
  std::vector<int32_t> input_cells;
  std::vector<uint32_t> keys(mesh.positions.size());
  if (options.lossless_positions) {
    for (size_t i = 0; i < keys.size(); ++i) keys[i] = orderKeyOfFloat(mesh.positions[i]);
  } else {
    st = quantizePositions(mesh.positions, p.grid, input_cells);
    if (!st.ok()) return st;
    for (size_t i = 0; i < keys.size(); ++i) keys[i] = orderKeyOfCell(input_cells[i]);
  }
  p.vertex_of_canonical = canonicalVertexOrder(mesh, keys, &p.model.edges);
  std::vector<uint32_t> canonical_of_vertex(n);
  for (uint32_t i = 0; i < n; ++i) canonical_of_vertex[p.vertex_of_canonical[i]] = i;
  if (options.lossless_positions) {
    p.float_positions.resize(mesh.positions.size());
    for (uint32_t i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) p.float_positions[3 * i + d] = mesh.positions[3 * size_t(p.vertex_of_canonical[i]) + d];
  } else {
    p.cells.resize(input_cells.size());
    for (uint32_t i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) p.cells[3 * i + d] = input_cells[3 * size_t(p.vertex_of_canonical[i]) + d];
  }

  // Faces in canonical ids; edges of the faces with three distinct vertices.
  const size_t f = mesh.triangleCount();
  p.input_faces.resize(f);
  std::vector<CornerTriple> explicit_faces;
  for (size_t k = 0; k < f; ++k) {
    CornerTriple t;
    for (int j = 0; j < 3; ++j) t[j] = canonical_of_vertex[mesh.triangles[3 * k + j]];
    p.input_faces[k] = t;
    if (hasRepeatedVertex(t)) {
      int r = smallestRotation(t.data());
      explicit_faces.push_back({t[r], t[(r + 1) % 3], t[(r + 2) % 3]});
    }
  }
  if (p.model.edges.size() > UINT32_MAX) return Status::failure(Error::kUnrepresentable, "more than 2^32 - 1 edges");

  // The decoder's candidate listing, under the decoder's default limit, so
  // that every stream we write decodes with default DecodeLimits.
  const auto listing_start = std::chrono::steady_clock::now();
  st = listCandidates(n, defaultCandidateLimit(p.model.edges.size()), defaultWorkLimit(p.model.edges.size()), p.model);
  if (!st.ok()) return Status::failure(Error::kUnrepresentable, st.message);
  p.listing_seconds = secondsSince(listing_start);
  const std::vector<Candidate>& cands = p.model.candidates;

  // Match each proper face to its candidate; count faces per candidate and
  // per orientation (0 when the corners are an even permutation of v0<v1<v2).
  // The listing order (6.2) groups the candidates by their edge {v1, v2},
  // groups ascending by that edge's id and each ascending by v0: a face
  // finds its candidate by that edge, then v0 in its group. No sort.
  const EdgeList& edges = p.model.edges;
  const std::vector<uint32_t>& lower = p.model.graph.lower_begin;
  auto edgeId = [&](uint32_t a, uint32_t b) {  // a < b: among b's lower edges, ascending by a
    auto first = edges.begin() + lower[b], last = edges.begin() + lower[b + 1];
    return uint32_t(std::lower_bound(first, last, a, [](const Edge& e, uint32_t x) { return e.first < x; }) -
                    edges.begin());
  };
  std::vector<uint32_t> group_begin(edges.size() + 1, 0);
  for (const Candidate& c : cands) ++group_begin[c.e[1] + 1];
  for (size_t e = 0; e < edges.size(); ++e) group_begin[e + 1] += group_begin[e];
  std::vector<uint32_t> want(cands.size(), 0), want_flipped(cands.size(), 0);
  p.candidate_of_face.assign(f, UINT32_MAX);
  std::vector<uint8_t> face_orientation(f, 0);
  for (size_t k = 0; k < f; ++k) {
    const CornerTriple& t = p.input_faces[k];
    if (hasRepeatedVertex(t)) continue;
    CornerTriple s = t;
    std::sort(s.begin(), s.end());
    const uint32_t e = edgeId(s[1], s[2]);
    auto it = std::lower_bound(cands.begin() + group_begin[e], cands.begin() + group_begin[e + 1], s[0],
                               [](const Candidate& c, uint32_t first) { return c.v[0] < first; });
    const uint32_t c = uint32_t(it - cands.begin());  // every proper face is a 3-cycle of its own edges
    p.candidate_of_face[k] = c;
    int inversions = (t[0] > t[1]) + (t[0] > t[2]) + (t[1] > t[2]);
    face_orientation[k] = uint8_t(inversions & 1);
    ++want[c];
    want_flipped[c] += face_orientation[k];
  }
  p.reconstruction = options.reconstruction;
  st = chooseHints(options, want, explicit_faces, p);
  if (!st.ok() && options.reconstruction == Reconstruction::kPropagate) {
    // A graph too dense for the link rule's work limit (cliques): the
    // paper's stages are linear, so the stream falls back to them rather
    // than refusing the mesh; the header says which reconstruction to run.
    EncodeOptions paper = options;
    paper.reconstruction = Reconstruction::kPaper;
    p.reconstruction = Reconstruction::kPaper;
    st = chooseHints(paper, want, explicit_faces, p);
  }
  if (!st.ok()) return st;
  for (size_t c = 0; c < cands.size(); ++c) {
    p.faces_missed += want[c] > 0 && !p.model.accepted[c];
    p.duplicate_copies += want[c] > 1 ? want[c] - 1 : 0;
  }
  p.instances = faceInstances(p.model.accepted, p.corrections);

  // Instances of one candidate are interchangeable: orientation 0 ones first.
  p.orientation.resize(p.instances.size());
  for (size_t i = 0; i < p.instances.size();) {
    uint32_t c = p.instances[i];
    size_t end = i + want[c];
    for (size_t j = i; j < end; ++j) p.orientation[j] = uint8_t(j >= end - want_flipped[c]);
    i = end;
  }
  p.winding = windingHints(cands, p.instances, p.model.graph.edge_count, p.orientation);
  return Status::success();
}

void fillReport(const Prepared& p, EncodeReport& report) {
  report.reconstruction = p.reconstruction;
  report.candidate_triangles = p.model.candidates.size();
  for (int s = 0; s < 3; ++s) report.accepted_per_stage[s] = p.model.stats.accepted_per_stage[s];
  report.accepted_per_stage[3] = p.model.stats.rejected_stage4;
  report.decisions = p.hints.decisions.size();
  report.listed_edges = p.hints.edge_face_counts.size();
  report.false_accepted = p.corrections.removed.size();
  report.faces_missed = p.faces_missed;
  report.duplicate_copies = p.duplicate_copies;
  report.added_from_candidates = p.corrections.added.size();
  report.added_explicit = p.corrections.explicit_faces.size();
  report.winding_exceptions = p.winding.count();
  report.left_undecided = p.model.stats.left_undecided;
  report.open_border_vertices = p.model.stats.open_border_vertices;
  report.reconstruction_seconds = p.listing_seconds + p.reconstruction_seconds;
}

// Order stream entries: input face k -> 3 * canonical face + rotation.
std::vector<uint64_t> faceCodes(const Prepared& p) {
  const size_t f = p.input_faces.size();
  std::vector<uint64_t> codes(f);
  // Canonical index of the first instance of each candidate, and how many of
  // its orientation-0 / orientation-1 instances have been handed out.
  std::vector<uint32_t> first_instance(p.model.candidates.size(), UINT32_MAX);
  for (uint32_t i = uint32_t(p.instances.size()); i-- > 0;) first_instance[p.instances[i]] = i;
  std::vector<uint32_t> used0(p.model.candidates.size(), 0), used1(p.model.candidates.size(), 0);
  std::vector<uint32_t> count0(p.model.candidates.size(), 0);
  for (size_t i = 0; i < p.instances.size(); ++i) count0[p.instances[i]] += p.orientation[i] == 0;
  std::vector<std::pair<CornerTriple, uint32_t>> degenerate;
  for (size_t k = 0; k < f; ++k) {
    const CornerTriple& t = p.input_faces[k];
    uint32_t c = p.candidate_of_face[k];
    if (c == UINT32_MAX) {
      int r = smallestRotation(t.data());
      degenerate.push_back({{t[r], t[(r + 1) % 3], t[(r + 2) % 3]}, uint32_t(k)});
      continue;
    }
    int inversions = (t[0] > t[1]) + (t[0] > t[2]) + (t[1] > t[2]);
    uint64_t index = (inversions & 1) ? first_instance[c] + count0[c] + used1[c]++ : first_instance[c] + used0[c]++;
    // Canonical corners start at the smallest vertex; the input starts at t[0].
    const Candidate& cand = p.model.candidates[c];
    CornerTriple canon = (inversions & 1) ? CornerTriple{cand.v[0], cand.v[2], cand.v[1]}
                                          : CornerTriple{cand.v[0], cand.v[1], cand.v[2]};
    uint64_t rotation = canon[0] == t[0] ? 0 : canon[1] == t[0] ? 1 : 2;
    codes[k] = 3 * index + rotation;
  }
  std::stable_sort(degenerate.begin(), degenerate.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (size_t j = 0; j < degenerate.size(); ++j) {
    const CornerTriple& t = p.input_faces[degenerate[j].second];
    int r = smallestRotation(t.data());
    codes[degenerate[j].second] = 3 * uint64_t(p.instances.size() + j) + uint64_t((3 - r) % 3);
  }
  return codes;
}

}  // namespace

Status analyze(const Mesh& mesh, const EncodeOptions& options, EncodeReport& report) {
  report = EncodeReport{};
  Prepared p;
  Status st = prepare(mesh, options, p);
  if (!st.ok()) return st;
  fillReport(p, report);
  return Status::success();
}

Status encode(const Mesh& mesh, const EncodeOptions& options, std::vector<uint8_t>& out, EncodeReport* report) {
  out.clear();
  Prepared p;
  Status st = prepare(mesh, options, p);
  if (!st.ok()) return st;

  Header h;
  h.flags = uint8_t((options.keep_order ? kFlagKeepOrder : 0) | (options.lossless_positions ? kFlagFloatPositions : 0) |
                    (p.grid.explicit_grid ? kFlagExplicitGrid : 0));
  h.quantization_bits = uint8_t(p.grid.bits);
  h.reconstruction = uint8_t(p.reconstruction);
  h.vertex_count = uint32_t(mesh.vertexCount());
  h.triangle_count = uint32_t(mesh.triangleCount());
  h.edge_count = uint32_t(p.model.edges.size());
  h.correction_count = uint32_t(p.corrections.count());
  if (!options.lossless_positions) {
    for (int d = 0; d < 3; ++d) h.grid_origin[d] = p.grid.origin[d];
    h.grid_step = p.grid.step;
  }

  std::vector<AttributeHeader> attribute_codings(mesh.attributes.size());
  for (size_t i = 0; i < mesh.attributes.size(); ++i) {
    st = chooseAttributeCoding(mesh.attributes[i], options, attribute_codings[i]);
    if (!st.ok()) return st;
  }

  RawStreams raw;
  if (options.lossless_positions) {
    writeFloatVertices(p.float_positions, raw[kVertexStream]);
  } else {
    // Predicted over the faces the decoder will have rebuilt (format-spec 9.1).
    VertexStreamOptions vertex_options;
    vertex_options.try_snapping = options.level >= kSnappingLevel;
    if (!p.grid.explicit_grid) vertex_options.min_cell = 0, vertex_options.max_cell = (int64_t(1) << p.grid.bits) - 1;
    vertex_options.prediction_order = options.level >= kPredictionOrderLevel;
    vertex_options.id_order = options.level < kPredictionOrderLevel || options.level >= kBothOrdersLevel;
    // COPIES (9.1.8) only when the stream that codes copies is the smaller.
    if (writePredictedCells(p.cells, PredictorFaces::ofCandidates(p.model.candidates, p.instances), p.model.edges, vertex_options,
                            raw[kVertexStream]))
      h.flags |= kFlagCopies;
  }
  st = writeFrontEdges(h.vertex_count, p.model.edges, raw[kEdgeStream]);
  if (!st.ok()) return st;
  writeCorrections(p.corrections, raw[kCorrectionStream]);
  writeWinding(p.winding, raw[kWindingStream]);
  // What the decoder has when it reads the order and attribute streams:
  // the canonical faces and the decoded positions.
  std::vector<uint32_t> triangles;
  std::vector<float> positions;
  if (options.keep_order || !mesh.attributes.empty()) {
    canonicalFaces(p.model.candidates, p.instances, p.orientation, p.corrections, triangles);
    positions = p.float_positions;
    if (!options.lossless_positions) {
      positions.resize(p.cells.size());
      for (size_t i = 0; i < p.cells.size(); ++i) positions[i] = dequantize(h.grid_origin[i % 3], h.grid_step, p.cells[i]);
    }
  }
  if (options.keep_order) {
    const CanonicalMesh canonical{h.vertex_count, positions.data(), triangles.data(), h.triangle_count, &p.model.edges};
    writeOrder(canonical, p.vertex_of_canonical, faceCodes(p), raw[kOrderStream]);
  }
  writeHints(p.hints, raw[kHintStream]);

  // Attributes (format-spec 16), in canonical vertex order.
  AttributeContext context{h.vertex_count, PredictorFaces::ofCandidates(p.model.candidates, p.instances), &p.model.edges,
                           positions.data(), triangles.data(), h.triangle_count};
  std::vector<std::vector<uint8_t>> attribute_streams(mesh.attributes.size());
  for (size_t i = 0; i < mesh.attributes.size(); ++i)
    writeAttributeStream(mesh.attributes[i], attribute_codings[i], p.vertex_of_canonical, context,
                         options.level >= kSnappingLevel, attribute_streams[i]);
  h.attributes = std::move(attribute_codings);

  st = writeContainer(h, raw, attribute_streams, out);
  if (!st.ok()) {
    out.clear();
    return st;
  }
  if (report) {
    *report = EncodeReport{};
    fillReport(p, *report);
    Header written;
    readHeader(out.data(), out.size(), written);
    report->info = streamInfoOf(written);
  }
  return Status::success();
}

}  // namespace wfc

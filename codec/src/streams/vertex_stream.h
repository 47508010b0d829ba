// The vertex stream (format-spec section 9).
//
// Quantized positions (9.1): each vertex's cell is predicted from already
// decoded vertices, in vertex id order or in the prediction order of
// vertex_prediction_order.h (the stream's first decision says which, 9.1.1),
// by the per-axis median of up to 16 parallelograms over the decoded faces
// (falling back to a face midpoint, the breadth-first parent, the previous
// vertex), and the residuals are range coded (common/rans_coder.h, their low
// bits raw beside it: common/raw_bits.h) with contexts
// from the prediction rule, the axis, the spread or size of the predicting
// shape and the sizes of nearby residuals; a coordinate may instead name an
// earlier neighbour's equal value (snapping, 9.1.6).
//
// The decoder reads this stream last: it knows vertex_count, the faces and
// the edge graph, so it runs the encoder's predictor on the same data. Work
// and memory are linear in V + E + T whatever the faces are (a capped scan
// per face, spec 9.1.4), so a hostile vertex of huge degree costs no more
// than its faces.
//
// Float positions (9.2): the float32 bits of x, y, z per vertex.
#pragma once

#include <cstddef>
#include <climits>
#include <cstdint>
#include <functional>
#include <vector>

#include "common/ids.h"
#include "reconstruction/candidate_listing.h"
#include "wfc/wfc.h"

namespace wfc {

// The order in which vertices are predicted (spec 9.1: vertex ids; 9.1.2:
// the prediction-degree order).
enum class VertexPredictionOrder { kVertexIds, kPredictionDegree };

// What the writer tries; it keeps the smallest stream. The prediction order
// costs decode time (about a quarter more for the whole decode of a scanned
// mesh, measured on bun_zipper) for about 3% fewer vertex-stream bits, so
// the encoder's levels choose (encoder.cpp). At least one order is allowed.
struct VertexStreamOptions {
  bool id_order = true;          // try the vertex id order
  bool prediction_order = true;  // try the prediction order
  bool try_snapping = true;      // try snapping on as well as off (9.1.6)
  bool try_copies = true;        // positions: try COPIES when a cell repeats (9.1.8)
  // The range every cell lies in (the grid's): it bounds the residuals'
  // size classes, as the decoder's min_cell and max_cell do.
  int64_t min_cell = INT32_MIN;
  int64_t max_cell = INT32_MAX;
};

// The faces the predictors walk (spec 9.1.1): the face instances, in order
// (the faces of the canonical list that have three distinct vertices,
// format-spec 5.2), each with the ids of its edges (t[0], t[1]), (t[1],
// t[2]), (t[2], t[0]). Either as listed candidates (what the encoder has), or
// as corner and edge-id triples: the decoder's, so that it can free the
// candidates, a third of its memory, before the predictor builds its tables
// (the decode's peak). Orientation does not matter to the tables.
struct PredictorFaces {
  const std::vector<Candidate>* candidates = nullptr;  // with instances
  const std::vector<uint32_t>* instances = nullptr;
  const uint32_t* corners = nullptr;   // or 3 per face
  const uint32_t* edge_ids = nullptr;  // 3 per face, edge i = (corner i, corner i + 1)
  size_t corner_face_count = 0;

  static PredictorFaces ofCandidates(const std::vector<Candidate>& c, const std::vector<uint32_t>& i) {
    PredictorFaces f;
    f.candidates = &c;
    f.instances = &i;
    return f;
  }
  static PredictorFaces ofTriples(const uint32_t* corners, const uint32_t* edge_ids, size_t count) {
    PredictorFaces f;
    f.corners = corners;
    f.edge_ids = edge_ids;
    f.corner_face_count = count;
    return f;
  }
};

// cells: x y z per vertex. edges: the edge list (6.1). out is replaced.
// Returns whether the stream codes copies (9.1.8): the header's COPIES flag.
bool writePredictedCells(const std::vector<int32_t>& cells, const PredictorFaces& faces, const EdgeList& edges,
                         const VertexStreamOptions& options, std::vector<uint8_t>& out);

// Decodes vertex_count cells, each in [min_cell, max_cell] (a subrange of
// int32), else kCorruptStream; truncated or padded streams are
// kCorruptStream. copies: the header's COPIES flag (9.1.8). On error, cells
// is left empty. tables_built, when given, is called once the predictor has
// built its tables, after which faces is not read again: the decoder frees
// the face arrays there when no attribute stream needs them.
Status readPredictedCells(const uint8_t* data, size_t size, uint32_t vertex_count, const PredictorFaces& faces,
                          const EdgeList& edges, int64_t min_cell, int64_t max_cell, bool copies,
                          std::vector<int32_t>& cells, const std::function<void()>& tables_built = {});

// Attribute cells (format-spec 16.3): components (1..4) per vertex,
// predicted like the positions over the same faces, always in vertex id
// order, so the stream starts with the snapping decision. Uses
// options.try_snapping, min_cell and max_cell only.
void writePredictedComponents(const std::vector<int32_t>& cells, int components, const PredictorFaces& faces,
                              const EdgeList& edges, const VertexStreamOptions& options, std::vector<uint8_t>& out);
// what names the stream in messages ("attribute stream 'color'").
Status readPredictedComponents(const uint8_t* data, size_t size, uint32_t vertex_count, int components,
                               const PredictorFaces& faces, const EdgeList& edges, int64_t min_cell,
                               int64_t max_cell, const char* what, std::vector<int32_t>& cells);

// FLOAT_POSITIONS (9.2): 12 bytes per vertex, little-endian.
void writeFloatVertices(const std::vector<float>& positions, std::vector<uint8_t>& out);
// Rejects NaN and infinite values: no encoder writes them.
Status readFloatVertices(const uint8_t* data, size_t size, uint32_t vertex_count, std::vector<float>& positions);

}  // namespace wfc

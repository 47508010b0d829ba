// The vertex stream of versions 3 and 4 for quantized positions (format-spec
// sections 9.3, 9.4): each vertex's cell is predicted from already decoded
// vertices (version 3 in vertex id order, version 4 in the prediction order
// of prediction_order.h), by the
// per-axis median of up to 16 parallelograms over the decoded faces (falling
// back to a face midpoint, the breadth-first parent, the previous vertex),
// and the residuals are range coded (range_coder.h) with contexts from the
// prediction rule, the axis, the size of the predicting parallelogram and
// the sizes of nearby residuals; a coordinate may instead name an earlier
// neighbour's equal value (snapping, 9.3.4).
//
// The decoder runs last: it knows vertex_count, the faces and the edge graph,
// so it runs the encoder's predictor on the same data. Work and memory are
// linear in V + E + T whatever the faces are (a capped scan per face, spec
// 9.3.2), so a hostile vertex of huge degree costs no more than its faces.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "triangle_enumeration.h"
#include "wfc/wfc.h"

namespace wfc {

// The order in which vertices are predicted (spec 9.3: vertex ids; 9.4.1:
// the prediction-degree order, prediction_order.h).
enum class VertexPredictionOrder { kVertexIds, kPredictionDegree };
// Version 3 streams predict in vertex id order; a version 4 stream's first
// decision says which of the two orders it uses (spec 9.4).
enum class VertexStreamVersion { k3, k4 };

// What the writer tries; it keeps the smallest stream. The prediction order
// costs decode time (about a quarter more for the whole decode of a scanned
// mesh, measured on bun_zipper) for about 3% fewer vertex-stream bits, so
// the encoder's levels choose (encoder.cpp).
struct VertexStreamOptions {
  VertexStreamVersion version = VertexStreamVersion::k4;
  bool id_order = true;          // version 4: try the vertex id order (version 3 always uses it)
  bool prediction_order = true;  // version 4: try the prediction order
  bool try_snapping = true;      // try snapping on as well as off (9.3.4)
};

// cells: x y z per vertex in stream order. triangles: 3 vertex ids per face
// (faces with a repeated vertex are ignored for prediction). edges: the edge
// graph, (a, b) with a < b, sorted and unique; every edge of a face should be
// in it (a face with an edge missing is ignored for prediction). out is
// replaced. Preconditions (asserted): ids < vertex count, cells.size() % 3 == 0.
void writePredictedCells(const std::vector<int32_t>& cells, const std::vector<uint32_t>& triangles,
                         const std::vector<std::pair<uint32_t, uint32_t>>& edges, const VertexStreamOptions& options,
                         std::vector<uint8_t>& out);

// Decodes vertex_count cells, each in [min_cell, max_cell] (a subrange of
// int32), else kCorruptStream; truncated or padded streams are
// kCorruptStream. triangles and edges as for the writer, with ids <
// vertex_count (else kInvalidArgument). On error, cells is left empty.
Status readPredictedCells(const uint8_t* data, size_t size, uint32_t vertex_count, const std::vector<uint32_t>& triangles,
                          const std::vector<std::pair<uint32_t, uint32_t>>& edges, VertexStreamVersion version,
                          int64_t min_cell, int64_t max_cell, std::vector<int32_t>& cells);

// The same streams from the decoder's face instances (the candidates of
// instances, in order: the faces of the canonical list that have three
// distinct vertices, format-spec 5.2), whose edge ids the candidates carry:
// no edge search. Encoder and decoder use these; the triangle forms above
// are the reference the tests compare with.
void writePredictedCells(const std::vector<int32_t>& cells, const std::vector<Candidate>& candidates,
                         const std::vector<uint32_t>& instances, const std::vector<std::pair<uint32_t, uint32_t>>& edges,
                         const VertexStreamOptions& options, std::vector<uint8_t>& out);
Status readPredictedCells(const uint8_t* data, size_t size, uint32_t vertex_count,
                          const std::vector<Candidate>& candidates, const std::vector<uint32_t>& instances,
                          const std::vector<std::pair<uint32_t, uint32_t>>& edges, VertexStreamVersion version,
                          int64_t min_cell, int64_t max_cell, std::vector<int32_t>& cells);

}  // namespace wfc

// The version 3 vertex stream for quantized positions (format-spec section
// 9.3): each vertex's cell is predicted from already decoded vertices, by the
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

// cells: x y z per vertex in stream order. triangles: 3 vertex ids per face
// (faces with a repeated vertex are ignored for prediction). edges: the edge
// graph, (a, b) with a < b, sorted and unique; every edge of a face should be
// in it (a face with an edge missing is ignored for prediction). out is
// replaced. Preconditions (asserted): ids < vertex count, cells.size() % 3 == 0.
void writePredictedCells(const std::vector<int32_t>& cells, const std::vector<uint32_t>& triangles,
                         const std::vector<std::pair<uint32_t, uint32_t>>& edges, std::vector<uint8_t>& out);

// Decodes vertex_count cells, each in [min_cell, max_cell] (a subrange of
// int32), else kCorruptStream; truncated or padded streams are
// kCorruptStream. triangles and edges as for the writer, with ids <
// vertex_count (else kInvalidArgument). On error, cells is left empty.
Status readPredictedCells(const uint8_t* data, size_t size, uint32_t vertex_count, const std::vector<uint32_t>& triangles,
                          const std::vector<std::pair<uint32_t, uint32_t>>& edges, int64_t min_cell, int64_t max_cell,
                          std::vector<int32_t>& cells);

// The same streams from the decoder's face instances (the candidates of
// instances, in order: the faces of the canonical list that have three
// distinct vertices, format-spec 5.2), whose edge ids the candidates carry:
// no edge search. Encoder and decoder use these; the triangle forms above
// are the reference the tests compare with.
// try_snapping: also write the stream with snapping on and keep the
// smaller (the triangle form always tries both).
void writePredictedCells(const std::vector<int32_t>& cells, const std::vector<Candidate>& candidates,
                         const std::vector<uint32_t>& instances, const std::vector<std::pair<uint32_t, uint32_t>>& edges,
                         bool try_snapping, std::vector<uint8_t>& out);
Status readPredictedCells(const uint8_t* data, size_t size, uint32_t vertex_count,
                          const std::vector<Candidate>& candidates, const std::vector<uint32_t>& instances,
                          const std::vector<std::pair<uint32_t, uint32_t>>& edges, int64_t min_cell, int64_t max_cell,
                          std::vector<int32_t>& cells);

}  // namespace wfc

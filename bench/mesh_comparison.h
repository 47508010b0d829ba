// What a codec changed: the decoded mesh against the input, compared as
// quantized positions (cells), since lossy peers renumber and reorder.
#pragma once

#include <cstdint>
#include <string>

#include "cell_grid.h"
#include "wfc/wfc.h"

namespace wfc_bench {

struct MeshChanges {
  int64_t input_vertices = 0, decoded_vertices = 0;
  int64_t input_faces = 0, decoded_faces = 0;
  // Referenced vertices decoded minus referenced vertices in the input:
  // positive when the codec splits vertices (Draco at non-manifold vertices),
  // negative when it merges them.
  int64_t referenced_vertex_delta = 0;
  // Input vertices no face uses, that the decoded mesh no longer has.
  int64_t unreferenced_dropped = 0;
  // Face multisets as cell triples (rotation-invariant, winding kept).
  int64_t faces_dropped = 0;             // in the input, not decoded
  int64_t faces_dropped_degenerate = 0;  // of those, with a repeated cell
  int64_t faces_added = 0;               // decoded, not in the input
  int64_t faces_reoriented = 0;          // decoded with the opposite winding
  // Decoded vertices whose cell holds no input vertex.
  int64_t vertices_off_grid = 0;
  // Largest |decoded - input| coordinate over decoded vertices, each against
  // the closest input vertex of its cell.
  double max_position_error = 0;

  bool unchanged() const;
  // "faces dropped 3 (3 degenerate), vertices added 12, ..." or "unchanged".
  std::string summary() const;
};

// Vertex i of decoded is in input vertex i's cell, for every i, and the
// face arrays are equal (the same order and first corners): the codec kept
// the input's order.
bool orderKept(const wfc::Mesh& input, const wfc::Mesh& decoded, const CellGrid& grid);

MeshChanges compareByCells(const wfc::Mesh& input, const wfc::Mesh& decoded, const CellGrid& grid);

}  // namespace wfc_bench

// Checks decoded attributes against the input, within the error each codec
// documents for them, when the decoded vertices are not in the input's
// order (wfc's canonical order, Draco's edgebreaker order).
//
// Each decoded vertex is matched to the input vertices in its position cell
// (cell_grid.h, in the codec's own grid); of those, the one whose attributes
// are all closest (in units of their bounds) is its input vertex, and every
// one of its attributes must be within bounds of that one vertex's. Where
// several input vertices share a cell (a split texture seam) this accepts a
// decoded vertex that carries another of them's values whole, i.e. it checks
// the values per cell, not which of the coincident vertices got which; the
// vertex and face counts are compared apart. (wfc's verdict is
// wfc::verifyDecoded, which knows the vertex order; this check gives its
// error columns.)
#pragma once

#include <string>
#include <vector>

#include "cell_grid.h"
#include "mesh_comparison.h"
#include "wfc/wfc.h"

namespace wfc_bench {

// How far a codec may move the values of one attribute.
struct AttributeBound {
  enum class Kind { kExact, kAbsolute, kAngle };
  Kind kind = Kind::kExact;
  double limit = 0;  // kAbsolute: per component, in the attribute's units; kAngle: radians
  double slack = 0;  // kAbsolute: float32 rounding of the decoded value on top of limit
  std::string describe() const;  // "exact", "abs 0.00049", "angle 0.0195 rad"
};

// wfc's bound (format-spec 16.6) for an attribute encoded with options:
// integer types and bits 0 exact, normals 5 / 2^bits radians, any other
// float32 attribute half its grid step.
AttributeBound wfcAttributeBound(const wfc::VertexAttribute& a, const wfc::EncodeOptions& options);

// Draco 1.5.5's error for an attribute quantized with bits (0: none):
// integer types exact; a float attribute on the grid of
// AttributeQuantizationTransform (range = the largest per-component extent
// in float, delta = range / (2^bits - 1)): delta / 2; normals on Draco's
// octahedral grid (2^bits - 2 steps per side, one fewer than wfc's):
// 5 / (2^bits - 2) radians, wfc's bound on the coarser grid.
AttributeBound dracoAttributeBound(const wfc::VertexAttribute& a, int bits);

// An attribute's values as doubles, vertex after vertex, components inside.
std::vector<double> attributeValues(const wfc::VertexAttribute& a);

struct AttributeCheck {
  bool ok = false;
  std::string message;       // the first value outside its bound, or why the check could not run
  MeshChanges changes;       // positions and faces by cells
  std::vector<double> worst; // per attribute: the largest error found / its limit (0: exact)
  int64_t unmatched = 0;     // decoded vertices with no input vertex within every bound
};

// decoded: positions and faces as decoded; values[a]: attribute a of the
// input as decoded (attributeValues layout, decoded vertex order).
AttributeCheck checkAttributes(const wfc::Mesh& input, const wfc::Mesh& decoded,
                               const std::vector<std::vector<double>>& values, const CellGrid& grid,
                               const std::vector<AttributeBound>& bounds);

}  // namespace wfc_bench

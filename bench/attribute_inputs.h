// The inputs of wfc_bench_attributes (README.md, "wfc_bench_attributes"):
// corpus files that carry attributes, with the attributes as loaded, and
// generated meshes with attributes made here from their geometry, so that
// the benchmark and its test need no files.
#pragma once

#include <string>
#include <vector>

#include "bench_mesh.h"

namespace wfc_bench {

// A mesh and the attribute set measured on it (BenchMesh::mesh.attributes),
// with how each attribute was made (generated) or where it came from.
struct AttributeMesh {
  BenchMesh base;                              // name, source ("corpus" or "generated"), note, mesh
  std::vector<std::string> attribute_notes;    // one per attribute of base.mesh.attributes
};

// Generated meshes with a normal (area-weighted from the geometry, or that
// with Gaussian noise), texture coordinates (a seam-free chart: x, y of a
// height field or a planar projection; or a cylindrical wrap, whose seam is
// not split), a colour from the position (uint8 RGB, float RGB on two
// meshes) and a float curvature-like scalar. quick: only the two small
// meshes of the ctest (a grid and a trefoil knot, about 2k vertices).
std::vector<AttributeMesh> generatedAttributeMeshes(bool quick);

// Every corpus file (loadCorpus, keeping attributes) whose loaded mesh has
// at least one attribute.
void loadAttributeCorpus(const std::string& dir, const std::vector<std::string>& only,
                         std::vector<AttributeMesh>& meshes, std::vector<LoadFailure>& failures,
                         int& files_without_attributes);

}  // namespace wfc_bench

// A benchmark input: a mesh with its name and where it came from.
#pragma once

#include <string>
#include <vector>

#include "wfc/wfc.h"

namespace wfc_bench {

struct BenchMesh {
  std::string name;    // file name, or a generated mesh's name
  std::string source;  // "generated", "corpus", "large" or "family"
  std::string note;    // how it was made (large meshes, families)
  wfc::Mesh mesh;
  std::string group;   // families: "cad", "scan", "subdivided", "noisy", "holes", "nonmanifold", "multi"
};

struct LoadFailure {
  std::string name;
  std::string error;
};

// Small generated meshes for --quick: the default trefoil at two sizes, an
// open grid, a Moebius band (not orientable) and a mesh of the cases peers
// change (non-manifold vertex and edge, a face with a repeated vertex, a
// duplicated face, an unreferenced vertex, two vertices at one position).
std::vector<BenchMesh> generatedMeshes();

// The generated families of --families (families.cpp, README.md "Inputs"):
// CAD-like, scanned, subdivided, noisy, with holes, non-manifold and
// multi-component meshes of 1k to 200k faces, seeded, in their natural
// vertex and face order.
std::vector<BenchMesh> familyMeshes();

// Every .obj/.off/.ply/.stl file of dir (sorted by name) through
// wfc::readMeshFile; files that fail are listed in failures, not fatal.
// only: if not empty, the file names to keep. The attributes are dropped
// (wfc_bench compares positions and faces) unless keep_attributes
// (wfc_bench_attributes).
void loadCorpus(const std::string& dir, const std::vector<std::string>& only, std::vector<BenchMesh>& meshes,
                std::vector<LoadFailure>& failures, bool keep_attributes = false);

// Loop subdivision (OpenMesh's LoopT) of a closed manifold mesh, once per
// entry of steps (ascending numbers of subdivision steps). False with a
// message when OpenMesh refuses a face of base.
bool loopSubdivide(const BenchMesh& base, const std::vector<int>& steps, std::vector<BenchMesh>& out,
                   std::string& error);

}  // namespace wfc_bench

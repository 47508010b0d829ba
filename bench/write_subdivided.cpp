// wfc_write_subdivided: writes the benchmark's large meshes (Loop
// subdivisions of a corpus mesh, subdivision.cpp, as wfc_bench --large makes
// them) to binary PLY files, for tools outside this process: the browser race
// (web/bench/race.mjs) encodes them with the wfc CLI and draco_encoder.
//   wfc_write_subdivided CORPUS_DIR BASE_NAME STEPS(3,4) OUT_DIR
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bench_mesh.h"
#include "wfc/mesh_io.h"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: wfc_write_subdivided CORPUS_DIR BASE_NAME STEPS OUT_DIR  (e.g. corpus arm.obj 3,4 /tmp/large)\n");
    return 2;
  }
  std::vector<int> steps;
  std::stringstream list(argv[3]);
  for (std::string item; std::getline(list, item, ',');) steps.push_back(std::stoi(item));
  std::vector<wfc_bench::BenchMesh> base;
  std::vector<wfc_bench::LoadFailure> failures;
  wfc_bench::loadCorpus(argv[1], {argv[2]}, base, failures);
  if (base.size() != 1) {
    std::fprintf(stderr, "wfc_write_subdivided: %s does not load from %s\n", argv[2], argv[1]);
    return 1;
  }
  std::vector<wfc_bench::BenchMesh> large;
  std::string error;
  if (!wfc_bench::loopSubdivide(base[0], steps, large, error)) {
    std::fprintf(stderr, "wfc_write_subdivided: %s\n", error.c_str());
    return 1;
  }
  for (const wfc_bench::BenchMesh& m : large) {
    std::string bytes;
    wfc::Status st = wfc::writeMesh(m.mesh, wfc::MeshFileFormat::kPly, bytes);
    const std::string path = std::string(argv[4]) + "/" + m.name + ".ply";
    std::ofstream out(path, std::ios::binary);
    if (!st.ok() || !out.write(bytes.data(), std::streamsize(bytes.size())) || !out.flush()) {
      std::fprintf(stderr, "wfc_write_subdivided: cannot write %s\n", path.c_str());
      return 1;
    }
    std::printf("%s: %zu vertices, %zu triangles\n", path.c_str(), m.mesh.vertexCount(), m.mesh.triangleCount());
  }
  return 0;
}

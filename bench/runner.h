// Measures one mesh at one quantization with every codec: first a
// verification pass (encode, decode, check the decoded mesh, count heap),
// then the timed runs, runs outermost and codecs inside so that drift on the
// machine hits every codec alike.
#pragma once

#include <memory>
#include <vector>

#include "bench_mesh.h"
#include "codec.h"
#include "progress.h"
#include "results.h"

namespace wfc_bench {

struct RunOptions {
  int runs = 5;                           // timed runs per mesh
  int large_runs = 3;                     // timed runs for meshes of at least large_faces faces
  uint64_t large_faces = 1000000;
  // Calls shorter than this are repeated and averaged within one sample, so
  // that a sample of a tiny mesh is not one timer tick.
  double min_sample_seconds = 0.005;
  int max_batch = 200;
};

int timedRunsFor(const RunOptions& options, uint64_t faces);

MeshResult measureMesh(const BenchMesh& mesh, int bits, std::vector<std::unique_ptr<Codec>>& codecs,
                       const RunOptions& options, Progress& progress);

}  // namespace wfc_bench

// Reconstruction throughput against mesh size (issue: face reconstruction
// beyond the paper, item 4). For a closed corpus mesh Loop-subdivided 0..N
// times (OpenMesh), it times what the decoder does after reading the edge
// stream: building the edge graph, listing the 3-cycles and reconstructing,
// for each reconstruction, on the canonical vertex order a stream carries.
// Medians of --runs runs, one core. A benchmark, not a test: nothing asserts
// a time.
//   wfc_reconstruction_speed MESH_FILE [--steps 0,1,2,3,4] [--runs 5] [--target5]
// --target5 ends the table with issue 12's target 5 judged on it (run_full.sh
// appends that to RESULTS.md): graph + listing + propagation at least 100 M
// triangles/s at 200k faces and above, and at the largest size within 20% of
// the figure at the smallest size of at least 200k faces.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "bench_mesh.h"
#include "reconstruction/decisions.h"
#include "reconstruction/face_model.h"
#include "streams/hint_stream.h"
#include "wfc/mesh_io.h"
#include "wfc/verify.h"
#include "wfc/wfc.h"

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The edge list exactly as the decoder gets it from a canonical stream.
std::vector<std::pair<uint32_t, uint32_t>> edgesOf(const wfc::Mesh& m) {
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  for (size_t f = 0; f < m.triangleCount(); ++f)
    for (int j = 0; j < 3; ++j) {
      uint32_t a = m.triangles[3 * f + j], b = m.triangles[3 * f + (j + 1) % 3];
      if (a != b) edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: wfc_reconstruction_speed MESH_FILE [--steps 0,1,2] [--runs 5]\n");
    return 2;
  }
  std::vector<int> steps = {0, 1, 2, 3, 4};
  int runs = 5;
  bool target5 = false;
  for (int i = 2; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "--target5") {
      target5 = true;
      continue;
    }
    if (i + 1 >= argc) break;
    const std::string v = argv[++i];
    if (k == "--runs") runs = std::max(1, std::atoi(v.c_str()));
    if (k == "--steps") {
      steps.clear();
      std::stringstream ss(v);
      std::string part;
      while (std::getline(ss, part, ',')) steps.push_back(std::atoi(part.c_str()));
    }
  }
  wfc_bench::BenchMesh base;
  base.name = argv[1];
  wfc::Status st = wfc::readMeshFile(argv[1], base.mesh);
  if (!st.ok()) {
    std::fprintf(stderr, "%s\n", st.message.c_str());
    return 1;
  }
  std::vector<wfc_bench::BenchMesh> sizes;
  std::string error;
  if (!wfc_bench::loopSubdivide(base, steps, sizes, error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  std::printf("| mesh | faces | graph ms | listing ms | paper ms | propagate ms | paper Mtri/s | propagate Mtri/s "
              "| full decode ms | decode Mtri/s |\n| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  struct Throughput {
    double faces, mtri_per_s;
  };
  std::vector<Throughput> propagate_speed;
  for (const auto& bm : sizes) {
    // Canonical order: what a decoder sees. Verify the round trip first.
    std::vector<uint8_t> stream;
    wfc::EncodeOptions options;
    if (!wfc::encode(bm.mesh, options, stream).ok()) return 1;
    wfc::Mesh canonical;
    if (!wfc::decode(stream.data(), stream.size(), wfc::DecodeLimits{}, canonical).ok() ||
        !wfc::verifyDecoded(bm.mesh, options, canonical).ok()) {
      std::fprintf(stderr, "%s: round trip failed\n", bm.name.c_str());
      return 1;
    }
    const auto edges = edgesOf(canonical);
    const uint32_t n = uint32_t(canonical.vertexCount());
    std::vector<double> graph_t, list_t, paper_t, prop_t, decode_t;
    for (int r = 0; r < runs; ++r) {
      wfc::FaceModel model;
      model.edges = edges;
      auto t0 = Clock::now();
      model.graph = wfc::buildEdgeGraph(n, model.edges);
      auto t1 = Clock::now();
      wfc::listThreeCycles(model.graph, model.edges, UINT64_MAX, model.candidates, UINT64_MAX, &model.edge_share);
      auto t2 = Clock::now();
      std::vector<uint32_t> need = wfc::edgeFaceNeeds(model.graph.edge_count, {});
      std::vector<uint32_t> all(model.candidates.size(), 1);
      wfc::RecordingDecisions decisions(all);
      wfc::reconstructFaces(wfc::Reconstruction::kPaper, model.graph, model.candidates, model.edge_share, need, decisions, model.accepted,
                            model.stats);
      auto t3 = Clock::now();
      wfc::reconstructFaces(wfc::Reconstruction::kPropagate, model.graph, model.candidates, model.edge_share, need, decisions,
                            model.accepted, model.stats);
      auto t4 = Clock::now();
      wfc::Mesh out;
      wfc::decode(stream.data(), stream.size(), wfc::DecodeLimits{}, out);
      auto t5 = Clock::now();
      auto ms = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count() * 1e3; };
      graph_t.push_back(ms(t0, t1));
      list_t.push_back(ms(t1, t2));
      paper_t.push_back(ms(t2, t3));
      prop_t.push_back(ms(t3, t4));
      decode_t.push_back(ms(t4, t5));
    }
    double f = double(bm.mesh.triangleCount());
    double g = median(graph_t), l = median(list_t), pa = median(paper_t), pr = median(prop_t), de = median(decode_t);
    std::printf("| %s | %.0f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n", bm.name.c_str(), f, g, l, pa, pr,
                f / (g + l + pa) / 1e3, f / (g + l + pr) / 1e3, de, f / de / 1e3);
    std::fflush(stdout);
    propagate_speed.push_back({f, f / (g + l + pr) / 1e3});
  }
  if (target5) {
    constexpr double kMinFaces = 200e3, kTarget = 100.0, kDrift = 0.20;
    std::vector<Throughput> judged;
    for (const Throughput& t : propagate_speed)
      if (t.faces >= kMinFaces) judged.push_back(t);
    std::printf("\nTarget 5: edge graph + listing + reconstruction (propagate) at least %.0f M triangles/s at %.0fk faces "
                "and above, and at the largest size within %.0f%% of the figure at the smallest size of at least %.0fk "
                "faces. ",
                kTarget, kMinFaces / 1e3, kDrift * 100, kMinFaces / 1e3);
    if (judged.size() < 2) {
      std::printf("Not judged: fewer than two sizes of at least %.0fk faces.\n", kMinFaces / 1e3);
    } else {
      bool fast = true;
      for (const Throughput& t : judged) fast &= t.mtri_per_s >= kTarget;
      const Throughput &first = judged.front(), &last = judged.back();
      const double ratio = last.mtri_per_s / first.mtri_per_s;
      std::printf("Speed: ");
      for (size_t i = 0; i < judged.size(); ++i)
        std::printf("%s%.1f M/s at %.0f faces", i ? ", " : "", judged[i].mtri_per_s, judged[i].faces);
      std::printf(": **%s**. Scaling: %.0f faces at %.3fx the speed at %.0f faces: **%s**.\n", fast ? "met" : "missed",
                  last.faces, ratio, first.faces, ratio >= 1 - kDrift ? "met" : "missed");
    }
  }
  return 0;
}

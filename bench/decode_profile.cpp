// wfc_decode_profile: where wfc's decode time goes, stage by stage, next to
// Draco's decode of the same mesh at the same quantization, in one process.
// The per-stage budget of bench/COMPRESSION.md comes from here; the targets
// are judged by the full benchmark (RESULTS.md).
//
//   wfc_decode_profile [--runs N] [-q BITS] [--level L] [--draco-level C] FILE...
//
// Every decode is verified once before it is timed; each figure is the
// minimum over N runs (runs alternate between the codecs).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "codec.h"
#include "decode_profile.h"
#include "wfc/mesh_io.h"
#include "wfc/verify.h"
#include "wfc/wfc.h"

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

int usage() {
  std::fprintf(stderr, "usage: wfc_decode_profile [--runs N] [-q BITS] [--level L] [--draco-level C] FILE...\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 15, bits = 14, level = 7, draco_level = 7;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() { return i + 1 < argc ? std::atoi(argv[++i]) : -1; };
    if (a == "--runs") runs = value();
    else if (a == "-q") bits = value();
    else if (a == "--level") level = value();
    else if (a == "--draco-level") draco_level = value();
    else if (!a.empty() && a[0] == '-') return usage();
    else files.push_back(a);
  }
  if (files.empty() || runs < 1) return usage();
  std::printf("%-28s %9s %8s %8s %6s", "mesh", "faces", "wfc ms", "draco ms", "ratio");
  for (int s = 0; s < wfc::DecodeProfile::kStages; ++s) std::printf(" %8.8s", wfc::DecodeProfile::stageName(s));
  std::printf("   (ms; ratio = Draco time / wfc time)\n");
  double log_ratio_sum = 0;
  int measured = 0;
  for (const std::string& file : files) {
    wfc::Mesh mesh;
    wfc::Status st = wfc::readMeshFile(file, mesh);
    if (!st.ok()) {
      std::fprintf(stderr, "%s: %s\n", file.c_str(), st.message.c_str());
      continue;
    }
    // Positions and faces, as the Draco peer gets them (and as wfc_bench's
    // corpus reads them): a file's attributes would be timed on wfc's side only.
    mesh.attributes.clear();
    wfc::EncodeOptions options;
    options.quantization_bits = bits;
    options.level = level;
    std::vector<uint8_t> stream;
    st = wfc::encode(mesh, options, stream);
    wfc::Mesh decoded;
    if (st.ok()) st = wfc::decode(stream.data(), stream.size(), wfc::DecodeLimits{}, decoded);
    if (st.ok()) st = wfc::verifyDecoded(mesh, options, decoded);
    if (!st.ok()) {
      std::fprintf(stderr, "%s: wfc: %s\n", file.c_str(), st.message.c_str());
      return 1;
    }
    auto draco = wfc_bench::makeDracoCodec(draco_level);
    std::vector<uint8_t> draco_stream;
    if (!draco->setInput(mesh, bits).ok() || !draco->encode(draco_stream).ok() || !draco->decode(draco_stream).ok() ||
        !draco->verify().ok) {
      std::fprintf(stderr, "%s: draco failed\n", file.c_str());
      continue;
    }
    draco->releaseDecoded();
    double best_wfc = 1e30, best_draco = 1e30;
    wfc::DecodeProfile best;
    for (double& s : best.seconds) s = 1e30;
    for (int r = 0; r < runs; ++r) {
      wfc::Mesh out;
      wfc::DecodeProfile profile;
      double t0 = now();
      wfc::decodeProfiled(stream.data(), stream.size(), wfc::DecodeLimits{}, out, &profile);
      best_wfc = std::min(best_wfc, now() - t0);
      for (int s = 0; s < wfc::DecodeProfile::kStages; ++s) best.seconds[s] = std::min(best.seconds[s], profile.seconds[s]);
      t0 = now();
      draco->decode(draco_stream);
      best_draco = std::min(best_draco, now() - t0);
      draco->releaseDecoded();
    }
    const double ratio = best_draco / best_wfc;
    log_ratio_sum += std::log(ratio);
    ++measured;
    std::string name = file.substr(file.find_last_of('/') + 1);
    std::printf("%-28.28s %9zu %8.3f %8.3f %6.3f", name.c_str(), mesh.triangleCount(), 1e3 * best_wfc, 1e3 * best_draco,
                ratio);
    for (double s : best.seconds) std::printf(" %8.3f", 1e3 * s);
    std::printf("\n");
  }
  if (measured > 0) std::printf("geometric mean of Draco/wfc decode time over %d meshes: %.3f\n", measured,
                                std::exp(log_ratio_sum / measured));
  return 0;
}

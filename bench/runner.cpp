#include "runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "memory_tracker.h"

namespace wfc_bench {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

int batchFor(double seconds, const RunOptions& options) {
  if (!(seconds > 0)) return options.max_batch;
  return std::clamp(int(std::ceil(options.min_sample_seconds / seconds)), 1, options.max_batch);
}

std::string label(const BenchMesh& mesh, int bits) {
  return mesh.name + " q" + std::to_string(bits) + " (" + std::to_string(mesh.mesh.triangleCount()) + " faces)";
}

}  // namespace

int timedRunsFor(const RunOptions& options, uint64_t faces) {
  return faces >= options.large_faces ? options.large_runs : options.runs;
}

MeshResult measureMesh(const BenchMesh& mesh, int bits, std::vector<std::unique_ptr<Codec>>& all_codecs,
                       const RunOptions& options, Progress& progress) {
  MeshResult result;
  result.name = mesh.name;
  result.source = mesh.source;
  result.group = mesh.group;
  result.note = mesh.note;
  result.vertices = mesh.mesh.vertexCount();
  result.faces = mesh.mesh.triangleCount();
  result.bits = bits;
  result.runs = timedRunsFor(options, result.faces);
  const double units_per_pass = workUnits(result.faces, 1);

  // The codecs measured at this q (a codec may be limited to one, as the
  // keep-order column is to q 14).
  std::vector<Codec*> codecs;
  for (auto& c : all_codecs)
    if (c->info().only_bits == 0 || c->info().only_bits == bits) codecs.push_back(c.get());

  std::vector<std::vector<uint8_t>> streams(codecs.size());
  result.codecs.resize(codecs.size());
  for (size_t c = 0; c < codecs.size(); ++c) {
    CodecResult& r = result.codecs[c];
    r.info = codecs[c]->info();
    const wfc::Status st = codecs[c]->setInput(mesh.mesh, bits);
    if (!st.ok()) r.error = "input: " + st.message;
  }
  // Verification pass: nothing is timed for the report before its round
  // trip has been checked. Heap peaks are taken here, one call each.
  for (size_t c = 0; c < codecs.size(); ++c) {
    CodecResult& r = result.codecs[c];
    if (!r.error.empty()) continue;
    Codec& codec = *codecs[c];
    resetHeapPeak();
    auto t0 = Clock::now();
    wfc::Status st = codec.encode(streams[c]);
    const double encode_estimate = secondsSince(t0);
    r.encode_peak_bytes = heapPeakSinceReset();
    if (!st.ok()) {
      r.error = "encode: " + std::string(wfc::errorName(st.code)) + ": " + st.message;
      continue;
    }
    r.sizes = codec.sizesOf(streams[c]);
    resetHeapPeak();
    t0 = Clock::now();
    st = codec.decode(streams[c]);
    const double decode_estimate = secondsSince(t0);
    r.decode_peak_bytes = heapPeakSinceReset();
    if (!st.ok()) {
      r.error = "decode: " + std::string(wfc::errorName(st.code)) + ": " + st.message;
      codec.releaseDecoded();
      continue;
    }
    r.verification = codec.verify();
    codec.releaseDecoded();
    r.encode_batch = batchFor(encode_estimate, options);
    r.decode_batch = batchFor(decode_estimate, options);
  }
  progress.advance(units_per_pass, label(mesh, bits) + ": verified");

  // Timed runs. A wfc that failed its check is not timed (its numbers would
  // describe a codec that does not work); peers that changed the mesh are.
  for (int run = 0; run < result.runs; ++run) {
    for (size_t c = 0; c < codecs.size(); ++c) {
      CodecResult& r = result.codecs[c];
      if (r.failed()) continue;
      Codec& codec = *codecs[c];
      double total = 0;
      for (int b = 0; b < r.encode_batch; ++b) {
        std::vector<uint8_t> out;
        auto t0 = Clock::now();
        const wfc::Status st = codec.encode(out);
        total += secondsSince(t0);
        if (!st.ok() || out != streams[c]) r.deterministic = false;
      }
      r.encode_seconds.push_back(total / r.encode_batch);
      total = 0;
      for (int b = 0; b < r.decode_batch; ++b) {
        codec.releaseDecoded();  // every timed decode allocates its output, as the first one did
        auto t0 = Clock::now();
        codec.decode(streams[c]);
        total += secondsSince(t0);
      }
      codec.releaseDecoded();
      r.decode_seconds.push_back(total / r.decode_batch);
    }
    progress.advance(units_per_pass, label(mesh, bits) + ": run " + std::to_string(run + 1) + " of " +
                                         std::to_string(result.runs));
  }
  for (auto& codec : codecs) {
    codec->releaseDecoded();
    codec->releaseInput();
  }
  return result;
}

}  // namespace wfc_bench

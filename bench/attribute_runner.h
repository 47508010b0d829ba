// Measures one mesh and its attribute set with wfc and Draco: every stream
// (the mesh bare, with each attribute alone, with all of them) is encoded,
// decoded and verified first; then the decodes of the bare and the full
// streams are timed, runs outermost and codecs inside.
#pragma once

#include <string>
#include <vector>

#include "attribute_codecs.h"
#include "attribute_inputs.h"

namespace wfc_bench {

struct AttributeRunOptions {
  int runs = 5;                      // timed runs; the best sample is reported
  double min_sample_seconds = 0.005; // shorter decodes are repeated within a sample (mean)
  int max_batch = 200;
};

// One stream of one codec.
struct StreamResult {
  uint64_t bytes = 0;
  std::string error;  // encode or decode failed
  RoundTrip check;
  bool failed() const { return !error.empty() || check.verdict == RoundTrip::Verdict::kFailed; }
  std::string verdict() const;  // "exact", "changed: ...", "FAIL: ..."
};

struct AttributeResult {
  std::string name, note;
  wfc::AttributeKind kind = wfc::AttributeKind::kGeneric;
  wfc::AttributeType type = wfc::AttributeType::kFloat32;
  uint32_t components = 1;
  bool constant = false;           // every vertex has the same value
  StreamResult wfc_alone, draco_alone;  // the mesh with this attribute only
  // Bytes the attribute adds: the stream with it alone minus the bare stream.
  int64_t wfc_bytes = 0, draco_bytes = 0;
  // wfc's own split: its attribute stream in the full stream (StreamInfo).
  uint64_t wfc_stream_bytes = 0;
  std::string wfc_coding;          // "octahedral", "grid", "integer", "raw"
  int wfc_bits = 0;
  std::string wfc_bound, draco_bound;  // AttributeBound::describe
  // Largest error / bound in the full streams (0: exact).
  double wfc_worst = 0, draco_worst = 0;
};

struct AttributeMeshResult {
  std::string name, source, group, note;
  uint64_t vertices = 0, faces = 0;
  std::vector<AttributeResult> attributes;
  StreamResult wfc_bare, draco_bare, wfc_all, draco_all;
  // Best decode time in seconds (0 when not timed: a failed stream).
  double wfc_decode_all = 0, draco_decode_all = 0, wfc_decode_bare = 0, draco_decode_bare = 0;
  int runs = 0;
  int batch_wfc_all = 1, batch_draco_all = 1, batch_wfc_bare = 1, batch_draco_bare = 1;
  // Every failed round trip, "codec stream: message".
  std::vector<std::string> failures;
};

AttributeMeshResult measureAttributeMesh(const AttributeMesh& mesh, const AttributeSettings& settings,
                                         const AttributeRunOptions& options);

}  // namespace wfc_bench

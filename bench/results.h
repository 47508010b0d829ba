// What one benchmark run measured, as the report and the CSV read it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "codec.h"

namespace wfc_bench {

struct CodecResult {
  CodecInfo info;
  std::string error;  // setInput, encode or decode refused; empty when they ran
  EncodedSizes sizes;
  Verification verification;
  // One entry per timed sample; a sample is the mean of `batch` calls.
  std::vector<double> encode_seconds, decode_seconds;
  int encode_batch = 1, decode_batch = 1;
  int64_t encode_peak_bytes = -1, decode_peak_bytes = -1;  // -1: not measured
  bool deterministic = true;  // every timed encode gave the verified bytes

  double medianEncodeSeconds() const;
  double medianDecodeSeconds() const;
  // wfc that did not give back its input, or any codec that refused to run.
  bool failed() const;
  // "exact", "changed: ...", "FAIL: ...", "error: ..."
  std::string verdict() const;
};

struct MeshResult {
  std::string name, source, note;
  std::string group;  // the family of a --families mesh
  uint64_t vertices = 0, faces = 0;
  int bits = 0;
  int runs = 0;
  std::vector<CodecResult> codecs;
};

double median(std::vector<double> v);

}  // namespace wfc_bench

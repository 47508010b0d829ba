// Where wfc::decode spends its time, stage by stage in the spec's order:
// for the benchmark's per-stage budget (bench/decode_profile.cpp), not part
// of the public API. Profiling reads the clock between stages only.
#pragma once

#include <cstddef>
#include <cstdint>

#include "wfc/wfc.h"

namespace wfc {

struct DecodeProfile {
  static constexpr int kStages = 9;
  // Seconds per stage of the last decode.
  double seconds[kStages] = {};
  static const char* stageName(int stage) {
    static const char* const kNames[kStages] = {"container", "edges",   "listing", "reconstruction", "corrections",
                                                "winding",   "faces",   "vertices", "order"};
    return kNames[stage];
  }
};

// wfc::decode, recording each stage's time in profile when it is not null.
Status decodeProfiled(const uint8_t* data, size_t size, const DecodeLimits& limits, Mesh& out,
                      DecodeProfile* profile);

}  // namespace wfc

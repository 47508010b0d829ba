// Progress on stderr with an estimate of the time left: work is counted in
// units (faces + a fixed cost per mesh, times the passes over it), and the
// rate so far predicts the rest.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace wfc_bench {

class Progress {
 public:
  explicit Progress(double total_units, bool enabled = true);
  // Work done; prints at most once a second unless force.
  void advance(double units, const std::string& label, bool force = false);
  double elapsedSeconds() const;

 private:
  double total_, done_ = 0;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_print_;
};

// Work units of one mesh measured at one quantization with `passes` passes
// (the verification pass plus the timed runs).
double workUnits(uint64_t faces, int passes);

std::string formatDuration(double seconds);

}  // namespace wfc_bench

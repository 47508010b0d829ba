#include "progress.h"

#include <cstdio>

namespace wfc_bench {

double workUnits(uint64_t faces, int passes) {
  // Below a few thousand faces a pass costs about the same whatever the size
  // (batching to a minimum sample time, setup of every codec).
  return double(passes) * (double(faces) + 20000.0);
}

std::string formatDuration(double seconds) {
  char buf[32];
  const long s = long(seconds + 0.5);
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", s);
  return buf;
}

Progress::Progress(double total_units, bool enabled)
    : total_(total_units), enabled_(enabled), start_(std::chrono::steady_clock::now()), last_print_(start_) {}

double Progress::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::advance(double units, const std::string& label, bool force) {
  done_ += units;
  const auto now = std::chrono::steady_clock::now();
  if (!enabled_ || (!force && now - last_print_ < std::chrono::seconds(1))) return;
  last_print_ = now;
  const double elapsed = elapsedSeconds();
  const double fraction = total_ > 0 ? done_ / total_ : 1;
  std::string left = fraction > 0.005 ? "about " + formatDuration(elapsed / fraction - elapsed) + " left" : "estimating";
  std::fprintf(stderr, "[%3.0f%%] %s; elapsed %s, %s\n", 100 * (fraction < 1 ? fraction : 1), label.c_str(),
               formatDuration(elapsed).c_str(), left.c_str());
}

}  // namespace wfc_bench

#include "results.h"

#include <algorithm>

namespace wfc_bench {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double CodecResult::medianEncodeSeconds() const { return median(encode_seconds); }
double CodecResult::medianDecodeSeconds() const { return median(decode_seconds); }

bool CodecResult::failed() const {
  if (!error.empty()) return true;
  return info.must_be_exact && !(verification.ok && verification.unchanged);
}

std::string CodecResult::verdict() const {
  if (!error.empty()) return (info.must_be_exact ? "FAIL: " : "error: ") + error;
  if (info.must_be_exact) {
    if (!verification.ok || !verification.unchanged) return "FAIL: " + verification.message;
    return deterministic ? "exact" : "exact (encoder not deterministic)";
  }
  if (!verification.ok) return "error: " + verification.message;
  std::string v = verification.unchanged ? "exact" : "changed: " + verification.changes.summary();
  if (!deterministic) v += " (encoder not deterministic)";
  return v;
}

}  // namespace wfc_bench

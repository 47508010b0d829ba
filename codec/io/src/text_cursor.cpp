#include "text_cursor.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

namespace wfc::detail {
namespace {

bool isNonFiniteWord(std::string_view token) {
  if (!token.empty() && (token[0] == '+' || token[0] == '-')) token.remove_prefix(1);
  std::string lower(token.substr(0, 8));
  for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
  return lower.rfind("nan", 0) == 0 || lower.rfind("inf", 0) == 0;
}

}  // namespace

NumberParse parseFloat(std::string_view token, float& out) {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);
  if (token.empty() || token[0] == '+') return NumberParse::kNotANumber;
  if (isNonFiniteWord(token)) return NumberParse::kNonFinite;
  const char* end = token.data() + token.size();
  auto result = std::from_chars(token.data(), end, out);
  if (result.ec == std::errc() && result.ptr == end) return NumberParse::kOk;
  if (result.ec != std::errc::result_out_of_range || result.ptr != end) return NumberParse::kNotANumber;
  // from_chars reports underflow and overflow alike; tell them apart.
  double wide = 0;
  auto wide_result = std::from_chars(token.data(), end, wide);
  if (wide_result.ec == std::errc::result_out_of_range) {
    wide = std::strtod(std::string(token).c_str(), nullptr);
  }
  if (!std::isfinite(wide) || std::fabs(wide) > double(std::numeric_limits<float>::max())) {
    return NumberParse::kNonFinite;
  }
  out = static_cast<float>(wide);  // a value below the smallest subnormal
  return NumberParse::kOk;
}

float nonFiniteValue(std::string_view token, bool& overflow) {
  const bool negative = !token.empty() && token[0] == '-';
  overflow = !isNonFiniteWord(token);
  std::string_view word = token;
  if (!word.empty() && (word[0] == '+' || word[0] == '-')) word.remove_prefix(1);
  const bool nan = !overflow && (word[0] == 'n' || word[0] == 'N');
  const float value = nan ? std::numeric_limits<float>::quiet_NaN() : std::numeric_limits<float>::infinity();
  return negative ? -value : value;
}

bool parseInteger(std::string_view token, int64_t& out) {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);
  if (token.empty() || token[0] == '+') return false;
  const char* end = token.data() + token.size();
  auto result = std::from_chars(token.data(), end, out);
  return result.ec == std::errc() && result.ptr == end;
}

std::string quoted(std::string_view token) {
  std::string shown(token.substr(0, 40));
  if (token.size() > 40) shown += "...";
  return "'" + shown + "'";
}

}  // namespace wfc::detail

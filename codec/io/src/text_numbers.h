// Numbers as text for the writers: the shortest decimal that reads back to
// the same value (std::to_chars), so that text files and glTF JSON keep
// float32 values exactly. T says the value's type (float, double,
// uint64_t, int64_t): appendDecimal<float> prints a float's own shortest
// decimal, not its double's.
#pragma once

#include <charconv>
#include <string>

namespace wfc::detail {

template <typename T>
void appendDecimal(std::string& out, T value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

}  // namespace wfc::detail

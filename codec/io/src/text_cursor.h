// Text formats (OBJ, OFF, ASCII PLY and STL): numbers parsed exactly as
// strtof would, locale-independently, and a cursor over white-space
// separated tokens that knows its line for messages.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace wfc::detail {

enum class NumberParse { kOk, kNotANumber, kNonFinite };

// Decimal float token to float32, rounded once as strtof does. "nan" and
// "inf" words and values beyond the float range are kNonFinite.
NumberParse parseFloat(std::string_view token, float& out);
// The value of a token parseFloat finds kNonFinite: a NaN for a "nan"
// word, an infinity of its sign otherwise; overflow says whether it was a
// number beyond the float range rather than a word.
float nonFiniteValue(std::string_view token, bool& overflow);
// A decimal integer token, optionally signed.
bool parseInteger(std::string_view token, int64_t& out);
// The token in quotes, cut at 40 characters, for messages.
std::string quoted(std::string_view token);

inline bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
inline bool isLineBreak(char c) { return c == '\n' || c == '\r'; }

// A cursor over text: tokens separated by white space, with line positions for
// messages. A line ends at LF, CRLF or a lone CR.

class TextCursor {
 public:
  TextCursor(const char* begin, const char* end) : begin_(begin), p_(begin), end_(end) {}

  void skipSpace(bool comments) {
    while (p_ != end_) {
      if (isSpace(*p_)) {
        ++p_;
      } else if (comments && *p_ == '#') {
        while (p_ != end_ && !isLineBreak(*p_)) ++p_;
      } else {
        break;
      }
    }
  }

  // The next token, or false at the end of the text.
  bool next(std::string_view& token, bool comments) {
    skipSpace(comments);
    if (p_ == end_) return false;
    const char* start = p_;
    while (p_ != end_ && !isSpace(*p_) && !(comments && *p_ == '#')) ++p_;
    token = std::string_view(start, size_t(p_ - start));
    return true;
  }

  // Whether a token follows before the end of the current line.
  bool tokenBeforeLineEnd(bool comments) const {
    for (const char* q = p_; q != end_ && !isLineBreak(*q); ++q) {
      if (comments && *q == '#') return false;
      if (!isSpace(*q)) return true;
    }
    return false;
  }

  void skipRestOfLine() {
    while (p_ != end_ && !isLineBreak(*p_)) ++p_;
    if (p_ != end_ && *p_ == '\r') ++p_;
    if (p_ != end_ && *p_ == '\n') ++p_;  // LF, or the LF of CRLF
  }

  bool atEnd(bool comments) {
    skipSpace(comments);
    return p_ == end_;
  }

  const char* position() const { return p_; }
  void setPosition(const char* p) { p_ = p; }

  // 1-based line of the current position (counted only for messages).
  uint64_t line() const {
    uint64_t line = 1;
    for (const char* q = begin_; q < p_; ++q) {
      if (*q == '\n' || (*q == '\r' && (q + 1 == end_ || q[1] != '\n'))) ++line;
    }
    return line;
  }

  std::string where() const { return "line " + std::to_string(line()); }

 private:
  const char* begin_;
  const char* p_;
  const char* end_;
};

}  // namespace wfc::detail

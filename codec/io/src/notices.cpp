#include "notices.h"

#include "text_cursor.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace wfc::detail {
namespace {

struct Wording {
  const char* one;
  const char* many;
  const char* what_happened;
};

Wording wordingOf(MeshNoticeKind kind) {
  switch (kind) {
    case MeshNoticeKind::kUnknownLines: return {"line", "lines", "not understood and skipped"};
    case MeshNoticeKind::kSkippedHeaderLines: return {"header line", "header lines", "that are no PLY keyword skipped"};
    case MeshNoticeKind::kNormalsDropped: return {"normal", "normals", "dropped"};
    case MeshNoticeKind::kTextureCoordinatesDropped: return {"texture coordinate", "texture coordinates", "dropped"};
    case MeshNoticeKind::kColorsDropped: return {"colour", "colours", "dropped"};
    case MeshNoticeKind::kPropertiesDropped: return {"other value", "other values", "dropped"};
    case MeshNoticeKind::kGroupsDropped: return {"group statement", "group statements", "dropped"};
    case MeshNoticeKind::kMaterialsDropped: return {"material statement", "material statements", "dropped"};
    case MeshNoticeKind::kLinesDropped: return {"polyline", "polylines", "dropped"};
    case MeshNoticeKind::kPointsDropped: return {"point statement", "point statements", "dropped"};
    case MeshNoticeKind::kFreeFormDropped: return {"free-form statement", "free-form statements", "dropped"};
    case MeshNoticeKind::kPrecisionNarrowed: return {"coordinate", "coordinates", "changed when rounded to float32"};
    case MeshNoticeKind::kAttributePrecisionNarrowed:
      return {"attribute value", "attribute values", "changed when rounded to float32"};
    case MeshNoticeKind::kMorphTargetsDropped: return {"morph target", "morph targets", "dropped"};
    case MeshNoticeKind::kTexturesDropped: return {"texture or image", "textures and images", "dropped"};
    case MeshNoticeKind::kSkinsDropped: return {"skin", "skins", "dropped"};
    case MeshNoticeKind::kAnimationsDropped: return {"animation", "animations", "dropped"};
    case MeshNoticeKind::kMeshesNotInScene: return {"mesh not in the scene", "meshes not in the scene", "skipped"};
    case MeshNoticeKind::kVerticesSplit: return {"vertex", "vertices", "added at seams and creases"};
  }
  return {"item", "items", "dropped"};
}

std::string shortest(float value) {
  char buffer[32];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string roughly(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  return buffer;
}

}  // namespace

NoticeSet::Entry& NoticeSet::entry(MeshNoticeKind kind) {
  for (Entry& e : entries_)
    if (e.kind == kind) return e;
  Entry added;
  added.kind = kind;
  entries_.push_back(std::move(added));
  return entries_.back();
}

const NoticeSet::Entry* NoticeSet::find(MeshNoticeKind kind) const {
  for (const Entry& e : entries_)
    if (e.kind == kind) return &e;
  return nullptr;
}

void NoticeSet::add(MeshNoticeKind kind, uint64_t n, uint64_t line, std::string_view where, std::string_view detail,
                    std::string_view tag) {
  if (n == 0) return;
  Entry& e = entry(kind);
  if (e.count == 0) {
    e.first_line = line;
    e.first_where = std::string(where);
    e.detail = std::string(detail);
  }
  e.count += n;
  addTag(e, tag);
}

void NoticeSet::addNarrowed(uint64_t line, std::string_view where, std::string_view written, float kept,
                            double change, MeshNoticeKind kind, std::string_view tag) {
  Entry& e = entry(kind);
  if (e.count == 0) {
    e.first_line = line;
    e.first_where = std::string(where);
    e.detail = std::string(written) + " became " + shortest(kept);
  }
  ++e.count;
  e.largest_change = std::max(e.largest_change, change);
  addTag(e, tag);
}

void NoticeSet::setReason(MeshNoticeKind kind, std::string reason) {
  Entry& e = entry(kind);
  if (e.reason.empty()) e.reason = std::move(reason);
}

void NoticeSet::remove(MeshNoticeKind kind) {
  for (size_t i = 0; i < entries_.size(); ++i)
    if (entries_[i].kind == kind) {
      entries_.erase(entries_.begin() + std::ptrdiff_t(i));
      return;
    }
}

void NoticeSet::absorb(const NoticeSet& other) {
  for (const Entry& o : other.entries_) {
    Entry& e = entry(o.kind);
    if (e.count == 0) {
      e.first_line = o.first_line;
      e.first_where = o.first_where;
      e.detail = o.detail;
    }
    e.count += o.count;
    e.largest_change = std::max(e.largest_change, o.largest_change);
    for (const std::string& tag : o.tags) addTag(e, tag);
    if (e.reason.empty()) e.reason = o.reason;
  }
}

void NoticeSet::addTag(Entry& e, std::string_view tag) {
  if (tag.empty()) return;
  for (const std::string& t : e.tags)
    if (t == tag) return;
  e.tags.emplace_back(tag);
}

std::vector<MeshNotice> NoticeSet::take() {
  std::vector<MeshNotice> notices;
  for (const Entry& e : entries_) {
    Wording w = wordingOf(e.kind);
    MeshNotice notice;
    notice.kind = e.kind;
    notice.count = e.count;
    notice.first_line = e.first_line;
    notice.largest_change = e.largest_change;
    std::string text = std::to_string(e.count) + " " + (e.count == 1 ? w.one : w.many) + " " + w.what_happened;
    std::string inside;
    for (size_t i = 0; i < e.tags.size(); ++i) inside += (i ? ", " : "") + e.tags[i];
    std::string first = e.first_line ? "first at line " + std::to_string(e.first_line)
                                     : e.first_where.empty() ? std::string() : "first: " + e.first_where;
    if (!e.detail.empty()) first += (first.empty() ? "" : ": ") + e.detail;
    if (!first.empty()) inside += (inside.empty() ? "" : "; ") + first;
    const bool narrowed =
        e.kind == MeshNoticeKind::kPrecisionNarrowed || e.kind == MeshNoticeKind::kAttributePrecisionNarrowed;
    if (narrowed && e.count > 1) inside += "; the largest change " + roughly(e.largest_change);
    if (!inside.empty()) text += " (" + inside + ")";
    if (!e.reason.empty()) text += ": " + e.reason;
    notice.message = std::move(text);
    notices.push_back(std::move(notice));
  }
  entries_.clear();
  return notices;
}

namespace {

// Significant digits of a decimal without its trailing zeros (a value's
// shortest decimal has none), and the power of ten of the last one.
void digitsOf(std::string_view token, int& significant, int& last_exponent) {
  const char* p = token.data();
  const char* const end = p + token.size();
  if (p != end && (*p == '+' || *p == '-')) ++p;
  const char* first = nullptr;  // first and last nonzero digit
  const char* last = nullptr;
  const char* point = nullptr;
  for (; p != end; ++p) {
    const char c = *p;
    if (c >= '1' && c <= '9') {
      if (!first) first = p;
      last = p;
    } else if (c == '.') {
      point = p;
    } else if (c != '0') {
      break;
    }
  }
  int exponent = 0;
  if (p != end && (*p == 'e' || *p == 'E')) {
    const char* e = p + 1;
    if (e != end && *e == '+') ++e;
    std::from_chars(e, end, exponent);
  }
  if (!first) {
    significant = 0;
    last_exponent = 0;
    return;
  }
  if (!point) point = p;  // the mantissa's end
  significant = int(last - first) + 1 - (first < point && point < last ? 1 : 0);
  last_exponent = exponent + (last < point ? int(point - last) - 1 : -int(last - point));
}

constexpr double kFloatMinNormal = 1.1754943508222875e-38;

double halfUnit(int last_exponent) {
  // 10^-350 .. 10^310, computed once.
  static const auto table = [] {
    std::array<double, 661> t{};
    for (int e = -350; e <= 310; ++e) t[size_t(e + 350)] = 0.5 * std::pow(10.0, double(e));
    return t;
  }();
  if (last_exponent < -350) return 0;
  if (last_exponent > 310) return HUGE_VAL;
  return table[size_t(last_exponent + 350)];
}

// kept keeps value (whose shortest decimal has these digits) when it lies
// within half a unit of the last digit; up to 6 significant digits always
// survive float32 (FLT_DIG) in its normal range.
// Exactly half a unit keeps it too: a float halfway between two decimals of
// that length (2^-12 = 0.000244140625, between 0.00024414062 and ...63) has
// either as its shortest decimal. change and the half unit are doubles,
// each a rounding away from its exact value, so a tie compares as "more"
// or "less" at random: the slack is those roundings' bound (value's half
// ulp, the half unit's ulp), far below any digit the decimal has.
// And the float's own shortest decimal (std::to_chars, what wfc's writers
// print) keeps it wherever it lies: at a power of two the values that round
// to the float reach further up than down, and the shortest decimal may be
// beyond half a unit (2^90 = 1.23794003929e27 prints as 1.2379401e27).
bool narrows(double value, float kept, int significant, int last_exponent, double& change) {
  change = std::fabs(double(kept) - value);
  if (change == 0) return false;
  if (significant <= 6 && std::fabs(value) >= kFloatMinNormal) return false;
  const double half = halfUnit(last_exponent);
  if (change <= half + (std::fabs(value) + half) * 0x1p-52) return false;
  char buffer[32];
  const auto printed = std::to_chars(buffer, buffer + sizeof buffer, kept);
  double own = 0;
  if (std::from_chars(buffer, printed.ptr, own).ec == std::errc() && own == value) return false;
  return true;
}

}  // namespace

bool doubleNarrows(double value, float kept, double& change) {
  change = 0;
  if (double(kept) == value) return false;
  // The value's own digits: its shortest decimal (a text written at full
  // double precision, "0.35444599999999998", holds the double nearest
  // 0.354446, and float32 keeps that).
  char buffer[32];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  int significant = 0, last_exponent = 0;
  digitsOf(std::string_view(buffer, size_t(result.ptr - buffer)), significant, last_exponent);
  return narrows(value, kept, significant, last_exponent, change);
}

bool decimalNarrows(std::string_view token, float kept, double& change) {
  change = 0;
  int significant = 0, last_exponent = 0;
  digitsOf(token, significant, last_exponent);
  if (significant <= 6 && std::fabs(kept) >= float(kFloatMinNormal)) return false;  // the common case, quickly
  double written = 0;
  std::string_view digits = token[0] == '+' ? token.substr(1) : token;
  if (std::from_chars(digits.data(), digits.data() + digits.size(), written).ec != std::errc())
    written = std::strtod(std::string(token).c_str(), nullptr);
  // Up to 15 significant digits, the token is the double's shortest decimal.
  if (significant <= 15) return narrows(written, kept, significant, last_exponent, change);
  return doubleNarrows(written, kept, change);
}

bool parseAttributeValue(std::string_view token, float& value, bool& narrowed, double& change) {
  const NumberParse parsed = parseFloat(token, value);
  if (parsed == NumberParse::kNotANumber) return false;
  if (parsed == NumberParse::kNonFinite) {
    value = nonFiniteValue(token, narrowed);
    change = HUGE_VAL;
  } else {
    narrowed = decimalNarrows(token, value, change);
  }
  return true;
}

}  // namespace wfc::detail

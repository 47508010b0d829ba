// Collecting MeshNotices (wfc/mesh_io.h) while a reader runs: one entry per
// kind, in the order the kinds first occur, counting every occurrence and
// keeping where the first was. The sentence is made once, at the end.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "wfc/mesh_io.h"

namespace wfc::detail {

class NoticeSet {
 public:
  // n more of kind. The first occurrence sets where it was: a 1-based line,
  // or (line 0) a place such as "facet 12"; detail says what it was
  // ("'F 1 2 3'"). tag, when given, is listed once (a keyword, a property).
  void add(MeshNoticeKind kind, uint64_t n, uint64_t line, std::string_view where = {}, std::string_view detail = {},
           std::string_view tag = {});
  // A coordinate (kPrecisionNarrowed) or an attribute value
  // (kAttributePrecisionNarrowed, tag: the property) that changed by change
  // when rounded to float32.
  void addNarrowed(uint64_t line, std::string_view where, std::string_view written, float kept, double change,
                   MeshNoticeKind kind = MeshNoticeKind::kPrecisionNarrowed, std::string_view tag = {});
  // Why a kind was dropped, said after the count ("...: per-corner normals
  // are not carried yet"); the first reason given stays.
  void setReason(MeshNoticeKind kind, std::string reason);
  // Forgets a kind (what was counted as dropped turned out to be kept).
  void remove(MeshNoticeKind kind);
  // Adds other's entries to these, as if they had been added here.
  void absorb(const NoticeSet& other);
  bool has(MeshNoticeKind kind) const { return find(kind) != nullptr; }

  std::vector<MeshNotice> take();

 private:
  struct Entry {
    MeshNoticeKind kind = MeshNoticeKind::kUnknownLines;
    uint64_t count = 0;
    uint64_t first_line = 0;
    std::string first_where;
    std::string detail;
    std::vector<std::string> tags;
    double largest_change = 0;
    std::string reason;
  };
  Entry& entry(MeshNoticeKind kind);
  static void addTag(Entry& e, std::string_view tag);
  const Entry* find(MeshNoticeKind kind) const;

  std::vector<Entry> entries_;
};

// Whether a value changes when read as the float32 kept: kept lies outside
// half a unit of the last digit of the value's shortest decimal (so 0.1,
// 0.100000001 and 0.35444599999999998, which is the double 0.354446, are
// kept; 123456.789012 and 16777217 are not). change is |kept - value|. For a
// double or an integer value, and for a decimal token (read as a double).
bool doubleNarrows(double value, float kept, double& change);
bool decimalNarrows(std::string_view token, float kept, double& change);

// A text attribute value (OBJ vt, vn, colours; OFF normals, colours,
// texture coordinates) as float32: false for text that is no number.
// Non-finite values are kept, as the codec keeps them; narrowed says
// whether the value changed (a number beyond float32 became infinite).
bool parseAttributeValue(std::string_view token, float& value, bool& narrowed, double& change);

}  // namespace wfc::detail

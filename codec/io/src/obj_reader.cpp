#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "file_errors.h"
#include "mesh_builder.h"
#include "readers.h"
#include "text_cursor.h"

namespace wfc::detail {
namespace {

// OBJ statements a wfc::Mesh has no place for, by what they carry. Anything
// else that is neither "v" nor "f" is a line not understood (a typo such as
// "F 1 2 3" loses a face: the notice says where).
struct Dropped {
  const char* keyword;
  MeshNoticeKind kind;
};
constexpr Dropped kDropped[] = {
    {"vt", MeshNoticeKind::kTextureCoordinatesDropped},
    {"vn", MeshNoticeKind::kNormalsDropped},
    {"g", MeshNoticeKind::kGroupsDropped},
    {"o", MeshNoticeKind::kGroupsDropped},
    {"s", MeshNoticeKind::kGroupsDropped},
    {"mg", MeshNoticeKind::kGroupsDropped},
    {"mtllib", MeshNoticeKind::kMaterialsDropped},
    {"usemtl", MeshNoticeKind::kMaterialsDropped},
    {"usemap", MeshNoticeKind::kMaterialsDropped},
    {"maplib", MeshNoticeKind::kMaterialsDropped},
    {"lod", MeshNoticeKind::kMaterialsDropped},
    {"shadow_obj", MeshNoticeKind::kMaterialsDropped},
    {"trace_obj", MeshNoticeKind::kMaterialsDropped},
    {"ctech", MeshNoticeKind::kMaterialsDropped},
    {"stech", MeshNoticeKind::kMaterialsDropped},
    {"bevel", MeshNoticeKind::kMaterialsDropped},
    {"c_interp", MeshNoticeKind::kMaterialsDropped},
    {"d_interp", MeshNoticeKind::kMaterialsDropped},
    {"l", MeshNoticeKind::kLinesDropped},
    {"p", MeshNoticeKind::kPointsDropped},
    {"vp", MeshNoticeKind::kFreeFormDropped},
    {"cstype", MeshNoticeKind::kFreeFormDropped},
    {"deg", MeshNoticeKind::kFreeFormDropped},
    {"bmat", MeshNoticeKind::kFreeFormDropped},
    {"step", MeshNoticeKind::kFreeFormDropped},
    {"curv", MeshNoticeKind::kFreeFormDropped},
    {"curv2", MeshNoticeKind::kFreeFormDropped},
    {"surf", MeshNoticeKind::kFreeFormDropped},
    {"parm", MeshNoticeKind::kFreeFormDropped},
    {"trim", MeshNoticeKind::kFreeFormDropped},
    {"hole", MeshNoticeKind::kFreeFormDropped},
    {"scrv", MeshNoticeKind::kFreeFormDropped},
    {"sp", MeshNoticeKind::kFreeFormDropped},
    {"end", MeshNoticeKind::kFreeFormDropped},
    {"con", MeshNoticeKind::kFreeFormDropped},
};

}  // namespace

// OBJ: "v x y z [w | r g b [a]]" and "f a b c ..." where a corner is v, v/vt,
// v//vn or v/vt/vn, 1-based, negative counting back from the last "v" so far.
// Other statements carry nothing a wfc::Mesh keeps (kDropped: counted in
// notices). A trailing backslash continues a line; '#' starts a comment; a
// UTF-8 byte order mark before the first statement is skipped.

Status readObj(const std::string& bytes, const std::string& name, Mesh& out, std::vector<MeshNotice>& notices) {
  MeshBuilder builder(1);
  NoticeSet& noticed = builder.notices();
  const char* p = bytes.data();
  const char* end = p + bytes.size();
  if (bytes.compare(0, 3, "\xEF\xBB\xBF") == 0) p += 3;
  uint64_t line_number = 0;
  uint64_t statements = 0, unknown = 0, first_unknown = 0;
  std::string first_unknown_text;
  std::string logical;
  std::vector<int64_t> corners;
  while (p < end) {
    // One logical line: physical lines joined where they end in a backslash.
    logical.clear();
    uint64_t first_line = line_number + 1;
    while (p < end) {
      const char* line_end = p;
      while (line_end < end && !isLineBreak(*line_end)) ++line_end;
      ++line_number;
      std::string_view physical(p, size_t(line_end - p));
      p = line_end;
      if (p < end && *p == '\r') ++p;
      if (p < end && *p == '\n') ++p;  // LF, or the LF of CRLF
      size_t last = physical.find_last_not_of(" \t");
      if (last != std::string_view::npos && physical[last] == '\\') {
        logical.append(physical.substr(0, last));
        logical += ' ';
        continue;
      }
      logical.append(physical);
      break;
    }
    size_t hash = logical.find('#');
    if (hash != std::string::npos) logical.resize(hash);
    TextCursor words(logical.data(), logical.data() + logical.size());
    std::string_view keyword;
    if (!words.next(keyword, false)) continue;
    auto where = [first_line] { return "line " + std::to_string(first_line); };
    if (keyword == "v") {
      ++statements;
      float xyz[3];
      std::string_view tokens[3];
      for (int axis = 0; axis < 3; ++axis) {
        if (!words.next(tokens[axis], false)) return malformed(name, where() + ": vertex with fewer than 3 coordinates");
        NumberParse parsed = parseFloat(tokens[axis], xyz[axis]);
        if (parsed == NumberParse::kNonFinite) {
          return invalidMesh(name, where() + ": vertex " + std::to_string(builder.vertexCount() + 1) +
                                       " has a non-finite coordinate " + quoted(tokens[axis]));
        }
        if (parsed != NumberParse::kOk) {
          return malformed(name, where() + ": expected a coordinate, found " + quoted(tokens[axis]));
        }
        double change = 0;
        if (decimalNarrows(tokens[axis], xyz[axis], change))
          noticed.addNarrowed(first_line, {}, quoted(tokens[axis]), xyz[axis], change);
      }
      builder.addVertex(xyz[0], xyz[1], xyz[2]);
      int extra = 0;
      std::string_view token;
      while (words.next(token, false)) ++extra;
      if (extra == 1) {
        noticed.add(MeshNoticeKind::kPropertiesDropped, 1, first_line, {}, {}, "vertex weights (v x y z w)");
      } else if (extra == 3 || extra == 4) {
        noticed.add(MeshNoticeKind::kColorsDropped, 1, first_line, {}, {}, "vertex colours (v x y z r g b)");
      } else if (extra > 0) {
        noticed.add(MeshNoticeKind::kPropertiesDropped, 1, first_line, {}, {}, "values after v x y z");
      }
    } else if (keyword == "f") {
      ++statements;
      corners.clear();
      std::string_view token;
      while (words.next(token, false)) {
        std::string_view index = token.substr(0, token.find('/'));
        int64_t value = 0;
        if (!parseInteger(index, value)) return malformed(name, where() + ": bad face corner " + quoted(token));
        if (value == 0) return invalidMesh(name, where() + ": face vertex index 0 (OBJ indices start at 1)");
        // Negative indices count back from the vertices read so far.
        value = value < 0 ? int64_t(builder.vertexCount()) + value : value - 1;
        if (value < 0) return invalidMesh(name, where() + ": relative face index " + std::string(index) + " before the first vertex");
        corners.push_back(value);
      }
      if (!builder.addPolygon(corners.data(), corners.size(), "line", first_line)) {
        return invalidMesh(name, builder.problem());
      }
    } else {
      const Dropped* dropped = nullptr;
      for (const Dropped& d : kDropped)
        if (keyword == d.keyword) dropped = &d;
      if (!dropped) {
        if (unknown++ == 0) {
          first_unknown = first_line;
          std::string_view text(logical);
          text.remove_suffix(text.size() - (text.find_last_not_of(" \t\r") + 1));
          first_unknown_text = quoted(text.substr(text.find_first_not_of(" \t")));
        }
        noticed.add(MeshNoticeKind::kUnknownLines, 1, first_line, {}, first_unknown_text);
        continue;
      }
      ++statements;
      // "s off" and "s 0" turn smoothing groups off: nothing is dropped.
      std::string_view argument;
      if (keyword == "s" && words.next(argument, false) && (argument == "off" || argument == "0")) continue;
      noticed.add(dropped->kind, 1, first_line, {}, {}, keyword);
    }
  }
  if (statements == 0 && unknown > 0) {
    return malformed(name, "not an OBJ file: no OBJ statement in its " + std::to_string(unknown) + " line" +
                               (unknown == 1 ? "" : "s") + " (line " + std::to_string(first_unknown) + ": " +
                               first_unknown_text + ")");
  }
  Status status = builder.finish(name, out);
  if (status.ok()) notices = noticed.take();
  return status;
}

}  // namespace wfc::detail

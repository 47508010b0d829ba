#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "file_errors.h"
#include "mesh_builder.h"
#include "readers.h"
#include "text_cursor.h"

namespace wfc::detail {

// OBJ: "v x y z [w | r g b]" and "f a b c ..." where a corner is v, v/vt,
// v//vn or v/vt/vn, 1-based, negative counting back from the last "v" so far.
// Other statements (vt, vn, g, o, s, usemtl, mtllib, l, p, ...) carry nothing
// a wfc::Mesh keeps. A trailing backslash continues a line; '#' starts a comment.

Status readObj(const std::string& bytes, const std::string& name, Mesh& out) {
  MeshBuilder builder;
  const char* p = bytes.data();
  const char* end = p + bytes.size();
  uint64_t line_number = 0;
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
      float xyz[3];
      for (int axis = 0; axis < 3; ++axis) {
        std::string_view token;
        if (!words.next(token, false)) return malformed(name, where() + ": vertex with fewer than 3 coordinates");
        NumberParse parsed = parseFloat(token, xyz[axis]);
        if (parsed == NumberParse::kNonFinite) {
          return invalidMesh(name, where() + ": vertex " + std::to_string(builder.vertexCount()) +
                                       " has a non-finite coordinate " + quoted(token));
        }
        if (parsed != NumberParse::kOk) return malformed(name, where() + ": expected a coordinate, found " + quoted(token));
      }
      builder.addVertex(xyz[0], xyz[1], xyz[2]);
    } else if (keyword == "f") {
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
    }
  }
  return builder.finish(name, out);
}

}  // namespace wfc::detail

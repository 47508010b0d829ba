#include <cstdint>
#include <string>
#include <vector>

#include "file_errors.h"
#include "mesh_builder.h"
#include "readers.h"
#include "text_cursor.h"

namespace wfc::detail {

// OFF (ASCII): [ST][C][N]OFF, then counts "vertices faces edges" (on the same
// line or the next), then per vertex x y z and optional values to the end of
// the line (Geomview's order: normal after N, colour after C, texture
// coordinates after ST), then per face n i0 .. in-1 (which may run over
// several lines) and optional colour values to the end of the line. '#'
// starts a comment. The values after x y z and after the indices are
// dropped, and counted in notices.

namespace {

// The tokens left on the current line.
int tokensToLineEnd(TextCursor& text) {
  int n = 0;
  std::string_view token;
  while (text.tokenBeforeLineEnd(true) && text.next(token, true)) ++n;
  return n;
}

}  // namespace

Status readOff(const std::string& bytes, const std::string& name, Mesh& out, std::vector<MeshNotice>& notices) {
  TextCursor text(bytes.data(), bytes.data() + bytes.size());
  if (bytes.compare(0, 3, "\xEF\xBB\xBF") == 0) text.setPosition(bytes.data() + 3);
  std::string_view token;
  if (!text.next(token, true)) return malformed(name, "OFF file has no header");
  std::string keyword(token);
  size_t k = 0;
  const bool has_texture = keyword.compare(0, 2, "ST") == 0;
  if (has_texture) k = 2;
  const bool has_color = k < keyword.size() && keyword[k] == 'C';
  if (has_color) ++k;
  const bool has_normal = k < keyword.size() && keyword[k] == 'N';
  if (has_normal) ++k;
  if (keyword.compare(k, std::string::npos, "OFF") != 0) {
    return malformed(name, "not an OFF file (header " + quoted(keyword) + "; 4OFF and nOFF are not supported)");
  }
  if (text.tokenBeforeLineEnd(true)) {
    const char* save = text.position();
    text.next(token, true);
    if (token == "BINARY") return malformed(name, "binary OFF is not supported");
    text.setPosition(save);
  }
  const char* count_names[3] = {"vertex", "face", "edge"};
  int64_t counts[3] = {0, 0, 0};
  for (int i = 0; i < 3; ++i) {
    if (!text.next(token, true) || !parseInteger(token, counts[i]) || counts[i] < 0) {
      return malformed(name, text.where() + ": bad or missing " + count_names[i] + " count in OFF header");
    }
  }
  const char* body = text.position();
  uint64_t vertex_count = uint64_t(counts[0]);
  uint64_t face_count = uint64_t(counts[1]);
  // A vertex takes at least 6 bytes ("0 0 0\n"), a face at least 8.
  uint64_t left = uint64_t(bytes.data() + bytes.size() - body);
  if (vertex_count > left || face_count > left || vertex_count * 6 + face_count * 8 > left + 2) {
    return malformed(name, "OFF header declares " + std::to_string(vertex_count) + " vertices and " +
                               std::to_string(face_count) + " faces, more than the " + std::to_string(left) +
                               " bytes after it can hold");
  }
  MeshBuilder builder;
  NoticeSet& noticed = builder.notices();
  builder.reserve(vertex_count, face_count);
  for (uint64_t v = 0; v < vertex_count; ++v) {
    float xyz[3];
    for (int axis = 0; axis < 3; ++axis) {
      if (!text.next(token, true)) return malformed(name, "OFF file ends in vertex " + std::to_string(v) + " (header lies)");
      NumberParse parsed = parseFloat(token, xyz[axis]);
      if (parsed == NumberParse::kNonFinite) {
        return invalidMesh(name, text.where() + ": vertex " + std::to_string(v) + " has a non-finite coordinate " + quoted(token));
      }
      if (parsed != NumberParse::kOk) return malformed(name, text.where() + ": expected a coordinate, found " + quoted(token));
      double change = 0;
      if (decimalNarrows(token, xyz[axis], change)) {
        // (line() counts from the start: only for the first one.)
        const uint64_t line = noticed.has(MeshNoticeKind::kPrecisionNarrowed) ? 0 : text.line();
        noticed.addNarrowed(line, {}, quoted(token), xyz[axis], change);
      }
    }
    builder.addVertex(xyz[0], xyz[1], xyz[2]);
    // Normals, colours, texture coordinates: counted, then skipped.
    if (text.tokenBeforeLineEnd(true)) {
      // The line of the first of each kind only (line() counts from the start).
      uint64_t line = 0;
      auto lineIfFirst = [&](MeshNoticeKind kind) {
        if (!noticed.has(kind) && line == 0) line = text.line();
        return noticed.has(kind) ? 0 : line;
      };
      int extra = tokensToLineEnd(text);
      if (has_normal && extra >= 3) {
        noticed.add(MeshNoticeKind::kNormalsDropped, 1, lineIfFirst(MeshNoticeKind::kNormalsDropped), {}, {},
                    "vertex normals (NOFF)");
        extra -= 3;
      }
      if (has_color && extra >= 3) {
        noticed.add(MeshNoticeKind::kColorsDropped, 1, lineIfFirst(MeshNoticeKind::kColorsDropped), {}, {},
                    "vertex colours (COFF)");
        extra -= extra >= 4 + (has_texture ? 2 : 0) ? 4 : 3;
      }
      if (has_texture && extra >= 2) {
        noticed.add(MeshNoticeKind::kTextureCoordinatesDropped, 1,
                    lineIfFirst(MeshNoticeKind::kTextureCoordinatesDropped), {}, {}, "texture coordinates (STOFF)");
        extra -= 2;
      }
      if (extra > 0) {
        noticed.add(MeshNoticeKind::kPropertiesDropped, 1, lineIfFirst(MeshNoticeKind::kPropertiesDropped), {}, {},
                    "values after x y z");
      }
    }
    text.skipRestOfLine();
  }
  std::vector<int64_t> corners;
  for (uint64_t f = 0; f < face_count; ++f) {
    int64_t count = 0;
    if (!text.next(token, true)) return malformed(name, "OFF file ends before face " + std::to_string(f) + " (header lies)");
    if (!parseInteger(token, count) || count < 0) {
      return malformed(name, text.where() + ": expected the corner count of face " + std::to_string(f) + ", found " + quoted(token));
    }
    if (uint64_t(count) > left) return malformed(name, text.where() + ": face " + std::to_string(f) + " has more corners than the file has bytes");
    corners.resize(size_t(count));
    for (int64_t i = 0; i < count; ++i) {
      if (!text.next(token, true)) return malformed(name, "OFF file ends in face " + std::to_string(f) + " (header lies)");
      if (!parseInteger(token, corners[size_t(i)])) {
        return malformed(name, text.where() + ": expected a vertex index, found " + quoted(token));
      }
    }
    if (text.tokenBeforeLineEnd(true)) {
      const uint64_t line = noticed.has(MeshNoticeKind::kColorsDropped) ? 0 : text.line();
      noticed.add(MeshNoticeKind::kColorsDropped, 1, line, {}, {}, "face colours");
    }
    text.skipRestOfLine();
    builder.addPolygon(corners.data(), corners.size(), "face", f);
  }
  if (!text.atEnd(true)) {
    return malformed(name, text.where() + ": data after the " + std::to_string(face_count) +
                               " faces the OFF header declares (header lies)");
  }
  Status status = builder.finish(name, out);
  if (status.ok()) notices = noticed.take();
  return status;
}

}  // namespace wfc::detail

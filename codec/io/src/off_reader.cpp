#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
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
// starts a comment. What the keyword announces becomes an attribute when
// every vertex has it: "normal" (float32 x3), "color" (3 or 4 values on
// every vertex: uint8 when every value is an integer 0..255, float32
// otherwise), "texcoord" (float32 x2). Other values after x y z, and face
// colours, are dropped and counted in notices.

namespace {

// One kind of value after x y z: what the vertices had of it.
struct VertexValues {
  VertexValues(MeshNoticeKind dropped_as, const char* what) : kind(dropped_as), tag(what) {}
  MeshNoticeKind kind;
  const char* tag;
  std::vector<float> values;  // vertex after vertex
  uint64_t vertices = 0;      // that have them
  uint64_t first_line = 0;
  uint32_t components = 0;    // on every vertex that has them; 0 when they differ
  NoticeSet narrowed;
};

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
  std::vector<std::string_view> extras;
  VertexValues normal{MeshNoticeKind::kNormalsDropped, "vertex normals (NOFF)"};
  VertexValues color{MeshNoticeKind::kColorsDropped, "vertex colours (COFF)"};
  VertexValues texcoord{MeshNoticeKind::kTextureCoordinatesDropped, "texture coordinates (STOFF)"};
  bool byte_colors = true;  // every colour value an integer 0..255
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
    // Normals, colours, texture coordinates.
    extras.clear();
    while (text.tokenBeforeLineEnd(true) && text.next(token, true)) extras.push_back(token);
    size_t at = 0;
    uint64_t line = 0;  // of this vertex, once asked (line() counts from the start)
    auto lineNow = [&]() { return line ? line : (line = text.line()); };
    auto take = [&](VertexValues& kind, size_t n) -> Status {
      if (kind.vertices++ == 0) {
        kind.first_line = lineNow();
        kind.components = uint32_t(n);
      } else if (kind.components != n) {
        kind.components = 0;
      }
      for (size_t i = 0; i < n; ++i, ++at) {
        float value = 0;
        bool changed = false;
        double change = 0;
        if (!parseAttributeValue(extras[at], value, changed, change))
          return malformed(name, text.where() + ": vertex " + std::to_string(v) + ": expected a number, found " +
                                     quoted(extras[at]));
        if (changed) {
          const uint64_t first = kind.narrowed.has(MeshNoticeKind::kAttributePrecisionNarrowed) ? 0 : lineNow();
          kind.narrowed.addNarrowed(first, {}, quoted(extras[at]), value, change,
                                    MeshNoticeKind::kAttributePrecisionNarrowed, kind.tag);
        }
        kind.values.push_back(value);
        if (&kind == &color) {
          int64_t integer = 0;
          byte_colors = byte_colors && parseInteger(extras[at], integer) && integer >= 0 && integer <= 255;
        }
      }
      return Status::success();
    };
    size_t extra = extras.size();
    Status taken;
    if (has_normal && extra >= 3) {
      taken = take(normal, 3);
      extra -= 3;
    }
    if (taken.ok() && has_color && extra >= 3) {
      const size_t n = extra >= 4 + (has_texture ? 2 : 0) ? 4 : 3;
      taken = take(color, n);
      extra -= n;
    }
    if (taken.ok() && has_texture && extra >= 2) {
      taken = take(texcoord, 2);
      extra -= 2;
    }
    if (!taken.ok()) return taken;
    if (extra > 0) {
      const uint64_t first = noticed.has(MeshNoticeKind::kPropertiesDropped) ? 0 : lineNow();
      noticed.add(MeshNoticeKind::kPropertiesDropped, 1, first, {}, {}, "values after x y z");
    }
    text.skipRestOfLine();
  }
  // Kept when every vertex has them, as many on each; else dropped.
  std::vector<VertexAttribute> attributes;
  for (VertexValues* kind : {&normal, &color, &texcoord}) {
    if (kind->vertices == 0) continue;
    if (kind->vertices != vertex_count || kind->components == 0) {
      noticed.add(kind->kind, kind->vertices, kind->first_line, {}, {}, kind->tag);
      noticed.setReason(kind->kind, kind->vertices != vertex_count
                                        ? "only " + std::to_string(kind->vertices) + " of " +
                                              std::to_string(vertex_count) + " vertices have them"
                                        : std::string("the vertices have different numbers of them"));
      continue;
    }
    VertexAttribute attribute;
    attribute.kind = kind == &normal ? AttributeKind::kNormal
                     : kind == &color ? AttributeKind::kColor
                                      : AttributeKind::kTexCoord;
    attribute.name = kind == &normal ? "normal" : kind == &color ? "color" : "texcoord";
    attribute.components = kind->components;
    if (kind == &color && byte_colors) {
      attribute.type = AttributeType::kUint8;
      for (float value : kind->values) attribute.data.push_back(uint8_t(value));
    } else {
      attribute.type = AttributeType::kFloat32;
      attribute.data.resize(kind->values.size() * 4);
      if (!kind->values.empty()) std::memcpy(attribute.data.data(), kind->values.data(), attribute.data.size());
      noticed.absorb(kind->narrowed);
    }
    attributes.push_back(std::move(attribute));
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
  for (VertexAttribute& attribute : attributes) builder.addAttribute(std::move(attribute));
  Status status = builder.finish(name, out);
  if (status.ok()) notices = noticed.take();
  return status;
}

}  // namespace wfc::detail

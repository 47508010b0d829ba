#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "file_errors.h"
#include "mesh_builder.h"
#include "readers.h"
#include "text_cursor.h"

namespace wfc::detail {
namespace {

// OBJ statements a wfc::Mesh has no place for, by what they carry. Anything
// else that is not "v", "vt", "vn" or "f" is a line not understood (a typo
// such as "F 1 2 3" loses a face: the notice says where).
struct Dropped {
  const char* keyword;
  MeshNoticeKind kind;
};
constexpr Dropped kDropped[] = {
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

// Which vt (or vn) the face corners of each vertex name. They become a
// per-vertex attribute only when every corner of a vertex names the same
// one; a vertex no corner pairs takes its own index's when the file pairs
// every vertex i with its i-th (a file written vertex-aligned, as wfc
// writes them), and 0s otherwise.
class CornerPairing {
 public:
  // A corner of vertex (0-based; it may come later in the file) names
  // index (0-based, relative indices resolved), on this line.
  void add(int64_t vertex, int64_t index, uint64_t line, size_t vertices_so_far) {
    any_ = true;
    if (index > largest_) {
      largest_ = index;
      largest_line_ = line;
    }
    if (vertex >= int64_t(vertices_so_far)) {
      pending_.push_back(Pending{vertex, index, line});
      return;
    }
    pair(size_t(vertex), index, line, vertices_so_far);
  }

  // After the last line, every vertex index valid: the corners that named
  // vertices not yet read.
  void finish(size_t vertex_count) {
    for (const Pending& p : pending_) pair(size_t(p.vertex), p.index, p.line, vertex_count);
    pending_.clear();
  }

  bool any() const { return any_; }
  bool agrees() const { return conflict_line_ == 0; }
  // The first corner that disagrees: "line 9 (vertex 2: vt 2 and vt 4)".
  std::string conflict(const char* keyword) const {
    return "first at line " + std::to_string(conflict_line_) + " (vertex " + std::to_string(conflict_vertex_ + 1) +
           ": " + keyword + " " + std::to_string(conflict_first_ + 1) + " and " + keyword + " " +
           std::to_string(conflict_second_ + 1) + ")";
  }
  int64_t largest() const { return largest_; }
  uint64_t largestLine() const { return largest_line_; }
  // The index vertex i takes, or -1 for 0s.
  int64_t indexOf(size_t vertex, size_t count) const {
    if (vertex < of_.size() && of_[vertex] >= 0) return of_[vertex];
    return identity_ && vertex < count ? int64_t(vertex) : -1;
  }

 private:
  struct Pending {
    int64_t vertex;
    int64_t index;
    uint64_t line;
  };
  void pair(size_t vertex, int64_t index, uint64_t line, size_t vertices) {
    if (of_.size() < vertices) of_.resize(vertices, -1);
    if (index != int64_t(vertex)) identity_ = false;
    int64_t& known = of_[vertex];
    if (known < 0) {
      known = index;
    } else if (known != index && (conflict_line_ == 0 || line < conflict_line_)) {
      conflict_line_ = line;
      conflict_vertex_ = int64_t(vertex);
      conflict_first_ = known;
      conflict_second_ = index;
    }
  }

  std::vector<int64_t> of_;
  std::vector<Pending> pending_;
  bool any_ = false;
  bool identity_ = true;
  int64_t largest_ = -1;
  uint64_t largest_line_ = 0;
  uint64_t conflict_line_ = 0;
  int64_t conflict_vertex_ = 0, conflict_first_ = 0, conflict_second_ = 0;
};

constexpr uint32_t kNoIndex = UINT32_MAX;  // a corner that names no vt (or vn)

// Seams: the corners of one v name different vt or vn (texture seams,
// normal creases). Then every (v, vt, vn) the corners name is a vertex, as
// glTF stores them: a v keeps its index for the first pair its corners name
// (a file without seams reads as before), every other pair becomes a vertex
// after the file's, a copy of its position. source: the v each vertex
// copies; vt_of, vn_of: what its corners name (kNoIndex: none);
// referenced: whether a corner names v at all.
struct SplitVertices {
  std::vector<uint32_t> source, vt_of, vn_of;
  std::vector<uint8_t> referenced;
};

bool splitSeams(Mesh& mesh, const std::vector<uint32_t>& corner_vt, const std::vector<uint32_t>& corner_vn,
                SplitVertices& split) {
  const size_t n = mesh.vertexCount();
  split.source.resize(n);
  for (size_t i = 0; i < n; ++i) split.source[i] = uint32_t(i);
  split.vt_of.assign(n, kNoIndex);
  split.vn_of.assign(n, kNoIndex);
  split.referenced.assign(n, 0);
  struct Key {
    uint32_t v, vt, vn;
    bool operator==(const Key& o) const { return v == o.v && vt == o.vt && vn == o.vn; }
  };
  struct KeyHash {
    size_t operator()(const Key& k) const {
      return std::hash<uint64_t>()((uint64_t(k.v) << 32 | k.vt) * 0x9E3779B97F4A7C15ull ^ k.vn);
    }
  };
  std::unordered_map<Key, uint32_t, KeyHash> copies;
  for (size_t c = 0; c < mesh.triangles.size(); ++c) {
    const uint32_t v = mesh.triangles[c], vt = corner_vt[c], vn = corner_vn[c];
    if (!split.referenced[v]) {
      split.referenced[v] = 1;
      split.vt_of[v] = vt;
      split.vn_of[v] = vn;
      continue;
    }
    if (split.vt_of[v] == vt && split.vn_of[v] == vn) continue;
    auto found = copies.emplace(Key{v, vt, vn}, uint32_t(split.source.size()));
    if (found.second) {
      if (split.source.size() >= size_t(kNoIndex)) return false;
      split.source.push_back(v);
      split.vt_of.push_back(vt);
      split.vn_of.push_back(vn);
    }
    mesh.triangles[c] = found.first->second;
  }
  mesh.positions.resize(3 * split.source.size());
  for (size_t i = n; i < split.source.size(); ++i)
    for (int d = 0; d < 3; ++d) mesh.positions[3 * i + size_t(d)] = mesh.positions[3 * size_t(split.source[i]) + size_t(d)];
  return true;
}

// A value of a vt, vn or vertex colour, its narrowing counted (tag: what).
bool readValue(std::string_view token, uint64_t line, const char* tag, float& value, NoticeSet& narrowed) {
  bool changed = false;
  double change = 0;
  if (!parseAttributeValue(token, value, changed, change)) return false;
  if (changed)
    narrowed.addNarrowed(line, {}, quoted(token), value, change, MeshNoticeKind::kAttributePrecisionNarrowed, tag);
  return true;
}

// A vt or vn index of a face corner, resolved as OBJ counts (from 1, or
// back from the last one read when negative) to 0-based.
Status resolveIndex(std::string_view text, size_t so_far, const char* what, const std::string& where,
                    const std::string& name, int64_t& index) {
  int64_t value = 0;
  if (!parseInteger(text, value)) return malformed(name, where + ": bad " + what + " index " + quoted(text));
  if (value == 0) return invalidMesh(name, where + ": face " + what + " index 0 (OBJ indices start at 1)");
  index = value < 0 ? int64_t(so_far) + value : value - 1;
  if (index < 0)
    return invalidMesh(name, where + ": relative " + what + " index " + std::string(text) + " before the first one");
  return Status::success();
}

}  // namespace

// OBJ: "v x y z [w | r g b [a]]" and "f a b c ..." where a corner is v, v/vt,
// v//vn or v/vt/vn, 1-based, negative counting back from the last "v" so far.
// vt and vn become per-vertex attributes when the corners of each vertex
// name one only (CornerPairing), and "v x y z r g b" colours when every v
// line has them. Other statements carry nothing a wfc::Mesh keeps
// (kDropped: counted in notices). A trailing backslash continues a line;
// '#' starts a comment; a UTF-8 byte order mark before the first statement
// is skipped.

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
  // vt (u v w), vn (x y z) and vertex colours (r g b) as read, and the
  // narrowings of each, kept only when the attribute is.
  std::vector<float> texcoords, normals, colors;
  bool third_texcoord = false;
  uint64_t colored_vertices = 0;
  NoticeSet texcoords_narrowed, normals_narrowed, colors_narrowed;
  CornerPairing texcoord_pairing, normal_pairing;
  // The vt and vn each triangle corner names (kNoIndex: none), parallel to
  // the builder's triangles, for the seams (splitSeams).
  std::vector<uint32_t> corner_vt, corner_vn, polygon_vt, polygon_vn;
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
      std::string_view token, rgb[3];
      while (words.next(token, false)) {
        if (extra < 3) rgb[extra] = token;
        ++extra;
      }
      if (extra == 3) {
        for (const std::string_view& value : rgb) {
          float c = 0;
          if (!readValue(value, first_line, "vertex colours", c, colors_narrowed))
            return malformed(name, where() + ": expected a colour value, found " + quoted(value));
          colors.push_back(c);
        }
        ++colored_vertices;
      }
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
      polygon_vt.clear();
      polygon_vn.clear();
      std::string_view token;
      while (words.next(token, false)) {
        // v, v/vt, v//vn or v/vt/vn.
        std::string_view parts[3];
        size_t count = 0;
        for (size_t from = 0;; ++count) {
          const size_t slash = token.find('/', from);
          if (count == 3) return malformed(name, where() + ": bad face corner " + quoted(token));
          parts[count] = token.substr(from, slash == std::string_view::npos ? slash : slash - from);
          if (slash == std::string_view::npos) break;
          from = slash + 1;
        }
        std::string_view index = parts[0];
        int64_t value = 0;
        if (!parseInteger(index, value)) return malformed(name, where() + ": bad face corner " + quoted(token));
        if (value == 0) return invalidMesh(name, where() + ": face vertex index 0 (OBJ indices start at 1)");
        // Negative indices count back from the vertices read so far.
        value = value < 0 ? int64_t(builder.vertexCount()) + value : value - 1;
        if (value < 0) return invalidMesh(name, where() + ": relative face index " + std::string(index) + " before the first vertex");
        corners.push_back(value);
        polygon_vt.push_back(kNoIndex);
        polygon_vn.push_back(kNoIndex);
        const struct {
          std::string_view text;
          size_t so_far;
          const char* what;
          CornerPairing& pairing;
          uint32_t& recorded;
        } named[] = {{count >= 1 ? parts[1] : std::string_view(), texcoords.size() / 3, "texture coordinate",
                      texcoord_pairing, polygon_vt.back()},
                     {count >= 2 ? parts[2] : std::string_view(), normals.size() / 3, "normal", normal_pairing,
                      polygon_vn.back()}};
        for (const auto& n : named) {
          if (n.text.empty()) continue;
          int64_t attribute_index = 0;
          Status status = resolveIndex(n.text, n.so_far, n.what, where(), name, attribute_index);
          if (!status.ok()) {
            if (status.code == Error::kMalformedFile) status.message += " in face corner " + quoted(token);
            return status;
          }
          n.pairing.add(value, attribute_index, first_line, builder.vertexCount());
          // An index past 2^32 - 2 is out of range anyway (checked below).
          n.recorded = uint32_t(std::min<int64_t>(attribute_index, kNoIndex - 1));
        }
      }
      if (!builder.addPolygon(corners.data(), corners.size(), "line", first_line)) {
        return invalidMesh(name, builder.problem());
      }
      // The corners of the builder's fan (v0, vi, vi+1).
      for (size_t i = 1; i + 1 < corners.size(); ++i)
        for (size_t c : {size_t(0), i, i + 1}) {
          corner_vt.push_back(polygon_vt[c]);
          corner_vn.push_back(polygon_vn[c]);
        }
    } else if (keyword == "vt" || keyword == "vn") {
      ++statements;
      const bool vt = keyword == "vt";
      float values[3] = {0, 0, 0};
      int n = 0;
      std::string_view token;
      while (words.next(token, false)) {
        if (n == 3) {
          noticed.add(MeshNoticeKind::kPropertiesDropped, 1, first_line, {}, {},
                      vt ? "values after vt u v w" : "values after vn x y z");
          break;
        }
        if (!readValue(token, first_line, vt ? "vt" : "vn", values[n], vt ? texcoords_narrowed : normals_narrowed))
          return malformed(name, where() + ": expected " + (vt ? "a texture coordinate" : "a normal component") +
                                     ", found " + quoted(token));
        ++n;
      }
      if (vt ? n == 0 : n < 3)
        return malformed(name,
                         where() + (vt ? ": texture coordinate with no value" : ": normal with fewer than 3 components"));
      third_texcoord = third_texcoord || (vt && values[2] != 0);
      (vt ? texcoords : normals).insert((vt ? texcoords : normals).end(), values, values + 3);
      // Counted as dropped until the faces say whether they can be kept.
      noticed.add(vt ? MeshNoticeKind::kTextureCoordinatesDropped : MeshNoticeKind::kNormalsDropped, 1, first_line,
                  {}, {}, keyword);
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
  if (!status.ok()) return status;
  const size_t vertices = out.vertexCount();

  // vn, vt: per vertex when the corners agree.
  const struct {
    std::vector<float>& values;
    CornerPairing& pairing;
    const NoticeSet& narrowed;
    MeshNoticeKind dropped;
    const char* keyword;
    const char* what;
    VertexAttribute attribute;
  } lists[] = {
      {normals, normal_pairing, normals_narrowed, MeshNoticeKind::kNormalsDropped, "vn", "normal",
       VertexAttribute{"normal", AttributeKind::kNormal, AttributeType::kFloat32, 3, {}}},
      {texcoords, texcoord_pairing, texcoords_narrowed, MeshNoticeKind::kTextureCoordinatesDropped, "vt",
       "texture coordinate",
       VertexAttribute{"texcoord", AttributeKind::kTexCoord, AttributeType::kFloat32, third_texcoord ? 3u : 2u, {}}},
  };
  for (const auto& list : lists) {
    const size_t count = list.values.size() / 3;
    if (list.pairing.any() && uint64_t(list.pairing.largest()) >= count)
      return invalidMesh(name, "line " + std::to_string(list.pairing.largestLine()) + ": " + list.what + " index " +
                                   std::to_string(list.pairing.largest() + 1) + " out of range (" +
                                   std::to_string(count) + " " + list.keyword + ")");
  }
  bool seams = false;
  for (const auto& list : lists) {
    list.pairing.finish(vertices);
    seams = seams || (!list.values.empty() && list.pairing.any() && !list.pairing.agrees());
  }
  SplitVertices split;
  if (seams) {
    if (!splitSeams(out, corner_vt, corner_vn, split))
      return invalidMesh(name, "more vertices than a wfc::Mesh holds once split at seams (2^32 - 1)");
    const uint64_t added = split.source.size() - vertices;
    if (added > 0) {
      noticed.add(MeshNoticeKind::kVerticesSplit, added, 0, {}, {});
      const bool vt_seam = !texcoord_pairing.agrees();
      noticed.setReason(MeshNoticeKind::kVerticesSplit,
                        "the corners of one v name different vt or vn (" +
                            (vt_seam ? texcoord_pairing.conflict("vt") : normal_pairing.conflict("vn")) +
                            "): each (v, vt, vn) is a vertex, " + std::to_string(vertices) + " v lines give " +
                            std::to_string(split.source.size()) + " vertices");
    }
  }
  const size_t final_vertices = out.vertexCount();
  for (const auto& list : lists) {
    const size_t count = list.values.size() / 3;
    if (count == 0) continue;
    if (!list.pairing.any() && count != vertices) {
      noticed.setReason(list.dropped, "no face corner names one, and there are " + std::to_string(count) + " " +
                                          list.keyword + " for " + std::to_string(vertices) + " v");
      continue;
    }
    const std::vector<uint32_t>& named = list.dropped == MeshNoticeKind::kNormalsDropped ? split.vn_of : split.vt_of;
    VertexAttribute attribute = list.attribute;
    const uint32_t k = attribute.components;
    std::vector<float> values(final_vertices * k, 0.0f);
    for (size_t i = 0; i < final_vertices; ++i) {
      // Split: what the vertex's corners name (0s for none); a v no corner
      // names, and every vertex without seams, as CornerPairing says.
      int64_t index = -1;
      if (seams && (i >= vertices || split.referenced[i]))
        index = named[i] == kNoIndex ? -1 : int64_t(named[i]);
      else
        index = list.pairing.indexOf(i, count);
      if (index >= 0) std::copy_n(&list.values[3 * size_t(index)], k, &values[k * i]);
    }
    attribute.data.resize(values.size() * 4);
    if (!values.empty()) std::memcpy(attribute.data.data(), values.data(), attribute.data.size());
    out.attributes.push_back(std::move(attribute));
    noticed.remove(list.dropped);
    noticed.absorb(list.narrowed);
  }

  // v x y z r g b: when every v line has them.
  if (colored_vertices > 0 && colored_vertices == vertices) {
    VertexAttribute color{"color", AttributeKind::kColor, AttributeType::kFloat32, 3, {}};
    for (size_t i = vertices; i < final_vertices; ++i)  // split vertices: their v's colour
      for (int c = 0; c < 3; ++c) colors.push_back(colors[3 * size_t(split.source[i]) + size_t(c)]);
    color.data.resize(colors.size() * 4);
    std::memcpy(color.data.data(), colors.data(), color.data.size());
    out.attributes.push_back(std::move(color));
    noticed.remove(MeshNoticeKind::kColorsDropped);
    noticed.absorb(colors_narrowed);
  } else if (noticed.has(MeshNoticeKind::kColorsDropped)) {
    noticed.setReason(MeshNoticeKind::kColorsDropped, "only " + std::to_string(colored_vertices) + " of " +
                                                          std::to_string(vertices) + " v lines have r g b");
  }
  notices = noticed.take();
  return status;
}

}  // namespace wfc::detail

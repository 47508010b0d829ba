#include <cctype>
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

// STL stores no indices: corners are welded here exactly when their float
// bit patterns are equal (not within an epsilon, which would merge +0 and
// -0 and drop facets whose welded corners coincide); vertices are numbered
// in order of first appearance.

class CornerWelder {
 public:
  explicit CornerWelder(MeshBuilder& builder) : builder_(builder) {}

  void reserve(size_t corners) { index_.reserve(corners / 4); }

  int64_t vertex(const float xyz[3]) {
    Key key;
    std::memcpy(key.bits, xyz, sizeof key.bits);
    auto found = index_.find(key);
    if (found != index_.end()) return found->second;
    int64_t index = int64_t(builder_.vertexCount());
    builder_.addVertex(xyz[0], xyz[1], xyz[2]);
    index_.emplace(key, index);
    return index;
  }

 private:
  struct Key {
    uint32_t bits[3];
    bool operator==(const Key& other) const { return std::memcmp(bits, other.bits, sizeof bits) == 0; }
  };
  struct KeyHash {
    size_t operator()(const Key& key) const {
      uint64_t h = 1469598103934665603ull;
      for (uint32_t word : key.bits) h = (h ^ word) * 1099511628211ull;
      return size_t(h ^ (h >> 32));
    }
  };
  MeshBuilder& builder_;
  std::unordered_map<Key, int64_t, KeyHash> index_;
};

// A facet normal carries something only when it is not the one wfc's STL
// writer gives back: the unit normal of the corners (zero for a degenerate
// facet). CAD exporters' normals differ from the float corners' by up to a
// few degrees (the corpus: 1 to 2 typically, never 5), which is rounding, not
// data; beyond 5 degrees a normal says something (smooth shading, a flipped
// side). Zero and non-finite normals carry nothing.
bool normalIsDropped(const float n[3], const float a[3], const float b[3], const float c[3]) {
  if (!std::isfinite(n[0]) || !std::isfinite(n[1]) || !std::isfinite(n[2])) return false;
  const double length = std::sqrt(double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2]);
  if (length == 0) return false;
  const double u[3] = {double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
  const double v[3] = {double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
  const double w[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const double own = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  if (!(own > 0) || !std::isfinite(own)) return true;
  const double cosine = (n[0] * w[0] + n[1] * w[1] + n[2] * w[2]) / (length * own);
  return cosine < 0.9961947;  // cos 5 degrees
}

Status readStlBinary(const std::string& bytes, const std::string& name, Mesh& out, std::vector<MeshNotice>& notices) {
  uint32_t facets = 0;
  std::memcpy(&facets, bytes.data() + 80, 4);  // little-endian hosts only, like the rest of wfc
  MeshBuilder builder;
  builder.reserve(facets / 2, facets);
  CornerWelder welder(builder);
  welder.reserve(size_t(facets) * 3);
  const char* p = bytes.data() + kStlHeaderBytes;
  NoticeSet& noticed = builder.notices();
  for (uint32_t f = 0; f < facets; ++f, p += kStlFacetBytes) {
    int64_t corners[3];
    float normal_and_corners[4][3];
    std::memcpy(normal_and_corners, p, 48);
    for (int c = 0; c < 3; ++c) {
      const float* xyz = normal_and_corners[1 + c];
      if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2])) {
        return invalidMesh(name, "facet " + std::to_string(f) + " has a NaN or infinite coordinate");
      }
      corners[c] = welder.vertex(xyz);
    }
    builder.addPolygon(corners, 3, "facet", f);
    auto facetIfFirst = [&](MeshNoticeKind kind) {
      return noticed.has(kind) ? std::string() : "facet " + std::to_string(f);
    };
    if (normalIsDropped(normal_and_corners[0], normal_and_corners[1], normal_and_corners[2], normal_and_corners[3]))
      noticed.add(MeshNoticeKind::kNormalsDropped, 1, 0, facetIfFirst(MeshNoticeKind::kNormalsDropped), {},
                  "facet normals other than the corners' own");
    uint16_t attribute = 0;
    std::memcpy(&attribute, p + 48, 2);
    if (attribute != 0)
      noticed.add(MeshNoticeKind::kColorsDropped, 1, 0, facetIfFirst(MeshNoticeKind::kColorsDropped), {},
                  "facet attribute words (a colour in some exporters)");
  }
  Status status = builder.finish(name, out);
  if (status.ok()) notices = noticed.take();
  return status;
}

bool equalsIgnoringCase(std::string_view a, const char* b) {
  size_t n = std::strlen(b);
  if (a.size() != n) return false;
  for (size_t i = 0; i < n; ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) != b[i]) return false;
  }
  return true;
}

// ASCII STL: one or more "solid [name] ... endsolid [name]" blocks of
// "facet normal nx ny nz / outer loop / vertex x y z (3 or more) / endloop /
// endfacet". Loops of more than three vertices are fan-triangulated.
Status readStlAscii(const std::string& bytes, const std::string& name, Mesh& out, std::vector<MeshNotice>& notices) {
  TextCursor text(bytes.data(), bytes.data() + bytes.size());
  MeshBuilder builder;
  NoticeSet& noticed = builder.notices();
  std::vector<float> loop;  // the loop's corners, for its normal
  CornerWelder welder(builder);
  welder.reserve(bytes.size() / 40);
  std::string_view token;
  std::vector<int64_t> corners;
  uint64_t facet = 0;
  auto expect = [&](const char* word) {
    return text.next(token, false) && equalsIgnoringCase(token, word);
  };
  auto unexpected = [&](const char* wanted) {
    return malformed(name, text.where() + ": expected '" + wanted + "' in ASCII STL, found " +
                               (text.atEnd(false) ? std::string("end of file") : quoted(token)));
  };
  bool any_solid = false;
  while (!text.atEnd(false)) {
    if (!expect("solid")) return unexpected("solid");
    any_solid = true;
    text.skipRestOfLine();  // the solid's name
    while (true) {
      if (!text.next(token, false)) return unexpected("endsolid");
      if (equalsIgnoringCase(token, "endsolid")) {
        text.skipRestOfLine();
        break;
      }
      if (!equalsIgnoringCase(token, "facet")) return unexpected("facet");
      if (!expect("normal")) return unexpected("normal");
      // A normal that is no number carries nothing (and was never refused).
      float normal[3] = {0, 0, 0};
      const char* normal_at = text.position();
      for (int i = 0; i < 3; ++i) {
        if (!text.next(token, false)) return unexpected("normal component");
        if (parseFloat(token, normal[i]) != NumberParse::kOk) normal[i] = 0;
      }
      if (!expect("outer")) return unexpected("outer");
      if (!expect("loop")) return unexpected("loop");
      corners.clear();
      loop.clear();
      while (true) {
        if (!text.next(token, false)) return unexpected("endloop");
        if (equalsIgnoringCase(token, "endloop")) break;
        if (!equalsIgnoringCase(token, "vertex")) return unexpected("vertex");
        float xyz[3];
        for (int axis = 0; axis < 3; ++axis) {
          if (!text.next(token, false)) return unexpected("coordinate");
          NumberParse parsed = parseFloat(token, xyz[axis]);
          if (parsed == NumberParse::kNonFinite) {
            return invalidMesh(name, text.where() + ": facet " + std::to_string(facet) + " has a non-finite coordinate " + quoted(token));
          }
          if (parsed != NumberParse::kOk) return malformed(name, text.where() + ": expected a coordinate, found " + quoted(token));
          double change = 0;
          if (decimalNarrows(token, xyz[axis], change)) {
            const uint64_t line = noticed.has(MeshNoticeKind::kPrecisionNarrowed) ? 0 : text.line();
            noticed.addNarrowed(line, {}, quoted(token), xyz[axis], change);
          }
        }
        corners.push_back(welder.vertex(xyz));
        loop.insert(loop.end(), xyz, xyz + 3);
      }
      // The normal of the triangle wfc's writer would give: the fan's first.
      if (loop.size() >= 9 && normalIsDropped(normal, &loop[0], &loop[3], &loop[6])) {
        uint64_t line = 0;
        if (!noticed.has(MeshNoticeKind::kNormalsDropped)) {
          const char* here = text.position();
          text.setPosition(normal_at);
          line = text.line();
          text.setPosition(here);
        }
        noticed.add(MeshNoticeKind::kNormalsDropped, 1, line, {}, {}, "facet normals other than the corners' own");
      }
      if (!expect("endfacet")) return unexpected("endfacet");
      if (!builder.addPolygon(corners.data(), corners.size(), "facet", facet)) return invalidMesh(name, builder.problem());
      ++facet;
    }
  }
  if (!any_solid) return malformed(name, "ASCII STL without 'solid'");
  Status status = builder.finish(name, out);
  if (status.ok()) notices = noticed.take();
  return status;
}

}  // namespace

Status readStl(const std::string& bytes, const std::string& name, Mesh& out, std::vector<MeshNotice>& notices) {
  // Binary exactly when the facet count matches the size: binary headers may
  // begin with "solid" too.
  if (bytes.size() >= kStlHeaderBytes) {
    uint32_t facets = 0;
    std::memcpy(&facets, bytes.data() + 80, 4);
    uint64_t expected = kStlHeaderBytes + uint64_t(facets) * kStlFacetBytes;
    if (expected == bytes.size()) return readStlBinary(bytes, name, out, notices);
    size_t start = 0;
    while (start < bytes.size() && isSpace(bytes[start])) ++start;
    if (bytes.compare(start, 5, "solid") != 0) {
      return malformed(name, "binary STL declares " + std::to_string(facets) + " facets (" + std::to_string(expected) +
                                 " bytes) but the file has " + std::to_string(bytes.size()) + " bytes");
    }
    Status ascii = readStlAscii(bytes, name, out, notices);
    if (ascii.code != Error::kMalformedFile) return ascii;
    return malformed(name, "neither binary STL (" + std::to_string(facets) + " facets need " + std::to_string(expected) +
                               " bytes, the file has " + std::to_string(bytes.size()) + ") nor ASCII STL (" +
                               ascii.message.substr(name.size() + 2) + ")");
  }
  return readStlAscii(bytes, name, out, notices);
}

}  // namespace wfc::detail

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

Status readStlBinary(const std::string& bytes, const std::string& name, Mesh& out) {
  uint32_t facets = 0;
  std::memcpy(&facets, bytes.data() + 80, 4);  // little-endian hosts only, like the rest of wfc
  MeshBuilder builder;
  builder.reserve(facets / 2, facets);
  CornerWelder welder(builder);
  welder.reserve(size_t(facets) * 3);
  const char* p = bytes.data() + kStlHeaderBytes;
  for (uint32_t f = 0; f < facets; ++f, p += kStlFacetBytes) {
    int64_t corners[3];
    for (int c = 0; c < 3; ++c) {
      float xyz[3];
      std::memcpy(xyz, p + 12 + 12 * c, 12);  // after the facet normal
      if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2])) {
        return invalidMesh(name, "facet " + std::to_string(f) + " has a NaN or infinite coordinate");
      }
      corners[c] = welder.vertex(xyz);
    }
    builder.addPolygon(corners, 3, "facet", f);
  }
  return builder.finish(name, out);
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
Status readStlAscii(const std::string& bytes, const std::string& name, Mesh& out) {
  TextCursor text(bytes.data(), bytes.data() + bytes.size());
  MeshBuilder builder;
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
      for (int i = 0; i < 3; ++i) {
        if (!text.next(token, false)) return unexpected("normal component");
      }
      if (!expect("outer")) return unexpected("outer");
      if (!expect("loop")) return unexpected("loop");
      corners.clear();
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
        }
        corners.push_back(welder.vertex(xyz));
      }
      if (!expect("endfacet")) return unexpected("endfacet");
      if (!builder.addPolygon(corners.data(), corners.size(), "facet", facet)) return invalidMesh(name, builder.problem());
      ++facet;
    }
  }
  if (!any_solid) return malformed(name, "ASCII STL without 'solid'");
  return builder.finish(name, out);
}

}  // namespace

Status readStl(const std::string& bytes, const std::string& name, Mesh& out) {
  // Binary exactly when the facet count matches the size: binary headers may
  // begin with "solid" too.
  if (bytes.size() >= kStlHeaderBytes) {
    uint32_t facets = 0;
    std::memcpy(&facets, bytes.data() + 80, 4);
    uint64_t expected = kStlHeaderBytes + uint64_t(facets) * kStlFacetBytes;
    if (expected == bytes.size()) return readStlBinary(bytes, name, out);
    size_t start = 0;
    while (start < bytes.size() && isSpace(bytes[start])) ++start;
    if (bytes.compare(start, 5, "solid") != 0) {
      return malformed(name, "binary STL declares " + std::to_string(facets) + " facets (" + std::to_string(expected) +
                                 " bytes) but the file has " + std::to_string(bytes.size()) + " bytes");
    }
    Status ascii = readStlAscii(bytes, name, out);
    if (ascii.code != Error::kMalformedFile) return ascii;
    return malformed(name, "neither binary STL (" + std::to_string(facets) + " facets need " + std::to_string(expected) +
                               " bytes, the file has " + std::to_string(bytes.size()) + ") nor ASCII STL (" +
                               ascii.message.substr(name.size() + 2) + ")");
  }
  return readStlAscii(bytes, name, out);
}

}  // namespace wfc::detail

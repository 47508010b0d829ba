// The PLY header (element and property declarations) and what its elements
// mean to a mesh: the vertex element's x, y, z and the face or tristrips
// element's index list. Shared by the reader and by the tests that compare
// it with an independent reader.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "wfc/wfc.h"

namespace wfc::detail {

enum class PlyFormat { kAscii, kBinaryLittleEndian, kBinaryBigEndian };
enum class PlyType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::kFloat32;  // of the value, or of a list's entries
  bool is_list = false;
  PlyType count_type = PlyType::kUint8;
  uint64_t line = 0;  // in the header, for messages
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> properties;
  uint64_t line = 0;
};

// A header line that is no keyword, skipped: nothing declared depends on it
// (parsePlyHeader refuses one that could declare data).
struct PlySkippedLine {
  uint64_t line = 0;
  std::string text;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
  std::vector<PlySkippedLine> skipped;
  size_t body_offset = 0;
  uint64_t body_line = 0;  // the line the body starts on (ASCII), for messages
};

bool plyTypeFromName(const std::string& word, PlyType& type);
size_t plyTypeSize(PlyType type);
const char* plyTypeName(PlyType type);
bool plyTypeIsFloat(PlyType type);
// Whether an ASCII integer fits its declared type.
bool fitsPlyType(int64_t value, PlyType type);

// Parses the header strictly, but for a line that is no keyword and could
// not declare data (an old Blender exporter writes "Created by Blender3D
// ..." without "comment"; Draco's reader takes it): kept in skipped. Lines
// may end in LF, CRLF or CR (some exporters write CR only).
Status parsePlyHeader(const std::string& bytes, const std::string& name, PlyHeader& header);

// What each element means to us.
struct PlyLayout {
  int vertex_element = -1;
  int xyz[3] = {-1, -1, -1};
  int face_element = -1;
  int face_indices = -1;
  int strip_element = -1;
  int strip_indices = -1;
};

// A vertex attribute (wfc/mesh_io.h) made of vertex-element properties:
// properties[c] fills component c.
struct PlyAttributeSource {
  std::string name;
  AttributeKind kind = AttributeKind::kGeneric;
  AttributeType type = AttributeType::kFloat32;
  std::vector<int> properties;
};

// The attributes the vertex element's scalar properties other than x, y, z
// make, in the order of their first property (lists are no attributes):
//   normal    nx ny nz, else normal_x normal_y normal_z, float or double
//   color     red green blue [alpha], else r g b [a], else diffuse_red
//             diffuse_green diffuse_blue [diffuse_alpha], all uchar (uint8),
//             all ushort (uint16) or all float or double (float32)
//   texcoord  each of u v, s t [p [q]], texture_u texture_v, texture_s
//             texture_t, sN tN [pN [qN]] (N = 1, 2, ...), float or double;
//             named texcoord, texcoord1, ... in declaration order
//   generic   every other property, named by it, in its type (double as
//             float32); NAME_0 NAME_1 [NAME_2 [NAME_3]] of one type in a row
//             make one attribute NAME of 2 to 4 components.
// A set that does not fit (a missing member, another type) is generic, per
// property; an alpha (p, q) that does not fit its set is generic alone.
std::vector<PlyAttributeSource> plyVertexAttributes(const PlyElement& vertex, const int xyz[3]);
AttributeType attributeTypeOfPly(PlyType type);

// Finds the elements and properties a mesh needs, and checks that every
// declared record fits in the body_bytes after the header before anything
// is allocated.
Status plyLayout(const PlyHeader& header, const std::string& name, size_t body_bytes, PlyLayout& layout);

}  // namespace wfc::detail

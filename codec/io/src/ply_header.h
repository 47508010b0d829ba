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

// Finds the elements and properties a mesh needs, and checks that every
// declared record fits in the body_bytes after the header before anything
// is allocated.
Status plyLayout(const PlyHeader& header, const std::string& name, size_t body_bytes, PlyLayout& layout);

}  // namespace wfc::detail

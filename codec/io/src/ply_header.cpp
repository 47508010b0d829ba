#include "ply_header.h"

#include <algorithm>
#include <initializer_list>
#include <string_view>
#include <utility>

#include "file_errors.h"
#include "text_cursor.h"

namespace wfc::detail {
namespace {

std::vector<std::string> splitWords(std::string_view line) {
  std::vector<std::string> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSpace(line[i])) ++i;
    size_t start = i;
    while (i < line.size() && !isSpace(line[i])) ++i;
    if (i > start) words.emplace_back(line.substr(start, i - start));
  }
  return words;
}

int findProperty(const PlyElement& element, std::initializer_list<const char*> names) {
  for (size_t i = 0; i < element.properties.size(); ++i) {
    for (const char* candidate : names) {
      if (element.properties[i].name == candidate) return int(i);
    }
  }
  return -1;
}

}  // namespace

bool plyTypeFromName(const std::string& word, PlyType& type) {
  static const struct { const char* name; PlyType type; } kTypes[] = {
      {"char", PlyType::kInt8},     {"int8", PlyType::kInt8},      {"uchar", PlyType::kUint8},
      {"uint8", PlyType::kUint8},   {"short", PlyType::kInt16},    {"int16", PlyType::kInt16},
      {"ushort", PlyType::kUint16}, {"uint16", PlyType::kUint16},  {"int", PlyType::kInt32},
      {"int32", PlyType::kInt32},   {"uint", PlyType::kUint32},    {"uint32", PlyType::kUint32},
      {"float", PlyType::kFloat32}, {"float32", PlyType::kFloat32}, {"double", PlyType::kFloat64},
      {"float64", PlyType::kFloat64}};
  for (const auto& entry : kTypes) {
    if (word == entry.name) {
      type = entry.type;
      return true;
    }
  }
  return false;
}

size_t plyTypeSize(PlyType type) {
  switch (type) {
    case PlyType::kInt8: case PlyType::kUint8: return 1;
    case PlyType::kInt16: case PlyType::kUint16: return 2;
    case PlyType::kInt32: case PlyType::kUint32: case PlyType::kFloat32: return 4;
    case PlyType::kFloat64: return 8;
  }
  return 1;
}

const char* plyTypeName(PlyType type) {
  switch (type) {
    case PlyType::kInt8: return "char";
    case PlyType::kUint8: return "uchar";
    case PlyType::kInt16: return "short";
    case PlyType::kUint16: return "ushort";
    case PlyType::kInt32: return "int";
    case PlyType::kUint32: return "uint";
    case PlyType::kFloat32: return "float";
    case PlyType::kFloat64: return "double";
  }
  return "?";
}

bool plyTypeIsFloat(PlyType type) { return type == PlyType::kFloat32 || type == PlyType::kFloat64; }

bool fitsPlyType(int64_t value, PlyType type) {
  switch (type) {
    case PlyType::kInt8: return value >= -128 && value <= 127;
    case PlyType::kUint8: return value >= 0 && value <= 255;
    case PlyType::kInt16: return value >= -32768 && value <= 32767;
    case PlyType::kUint16: return value >= 0 && value <= 65535;
    case PlyType::kInt32: return value >= INT32_MIN && value <= INT32_MAX;
    case PlyType::kUint32: return value >= 0 && value <= int64_t(UINT32_MAX);
    case PlyType::kFloat32: case PlyType::kFloat64: return true;
  }
  return false;
}

Status parsePlyHeader(const std::string& bytes, const std::string& name, PlyHeader& header) {
  size_t pos = 0;
  bool have_format = false;
  uint64_t line_number = 0;
  while (true) {
    if (pos >= bytes.size()) return malformed(name, "PLY header has no end_header line");
    size_t end = pos;
    while (end < bytes.size() && !isLineBreak(bytes[end])) ++end;
    if (end == bytes.size()) return malformed(name, "PLY header has no end_header line");
    std::string_view line(bytes.data() + pos, end - pos);
    size_t next = end + 1;
    if (bytes[end] == '\r' && next < bytes.size() && bytes[next] == '\n') ++next;
    ++line_number;
    std::vector<std::string> words = splitWords(line);
    std::string where = "PLY header line " + std::to_string(line_number);
    if (line_number == 1) {
      if (words.size() != 1 || words[0] != "ply") return malformed(name, "not a PLY file (first line is not 'ply')");
    } else if (words.empty()) {
      // blank line: tolerated
    } else if (words[0] == "format") {
      if (words.size() != 3 || have_format) return malformed(name, where + ": bad format line");
      if (words[1] == "ascii") header.format = PlyFormat::kAscii;
      else if (words[1] == "binary_little_endian") header.format = PlyFormat::kBinaryLittleEndian;
      else if (words[1] == "binary_big_endian") header.format = PlyFormat::kBinaryBigEndian;
      else return malformed(name, where + ": unknown format " + quoted(words[1]));
      if (words[2] != "1.0" && words[2] != "1") return malformed(name, where + ": unsupported version " + quoted(words[2]));
      have_format = true;
    } else if (words[0] == "comment" || words[0] == "obj_info") {
      // free text
    } else if (words[0] == "element") {
      int64_t count = 0;
      if (words.size() != 3 || !parseInteger(words[2], count) || count < 0) {
        return malformed(name, where + ": bad element line");
      }
      for (const PlyElement& element : header.elements) {
        if (element.name == words[1]) return malformed(name, where + ": element " + quoted(words[1]) + " declared twice");
      }
      header.elements.push_back(PlyElement{words[1], uint64_t(count), {}, line_number});
    } else if (words[0] == "property") {
      if (header.elements.empty()) return malformed(name, where + ": property before any element");
      PlyProperty property;
      bool fine = false;
      if (words.size() == 5 && words[1] == "list") {
        property.is_list = true;
        property.name = words[4];
        fine = plyTypeFromName(words[2], property.count_type) && plyTypeFromName(words[3], property.type) &&
               !plyTypeIsFloat(property.count_type);
      } else if (words.size() == 3) {
        property.name = words[2];
        fine = plyTypeFromName(words[1], property.type);
      }
      if (!fine) return malformed(name, where + ": bad property line");
      property.line = line_number;
      PlyElement& element = header.elements.back();
      for (const PlyProperty& other : element.properties) {
        if (other.name == property.name) return malformed(name, where + ": property " + quoted(property.name) + " declared twice");
      }
      element.properties.push_back(property);
    } else if (words[0] == "end_header") {
      if (words.size() != 1) return malformed(name, where + ": bad end_header line");
      header.body_offset = next;
      header.body_line = line_number + 1;
      break;
    } else {
      // Skipping a line that could be a misspelt declaration would read the
      // data with another layout: a type name or "list" in second place
      // ("propery float nx"), or a name and a count ("elemnt face 1").
      PlyType type;
      int64_t count = 0;
      bool like_property = words.size() >= 3 && (words[1] == "list" || plyTypeFromName(words[1], type));
      bool like_element = words.size() == 3 && parseInteger(words[2], count);
      if (like_property || like_element) {
        return malformed(name, where + ": unknown keyword " + quoted(words[0]) + " in a line that would declare " +
                                   (like_property ? "a property" : "an element"));
      }
      std::string_view text = line;
      size_t first = text.find_first_not_of(" \t");
      size_t last = text.find_last_not_of(" \t");
      header.skipped.push_back(PlySkippedLine{line_number, std::string(text.substr(first, last - first + 1))});
    }
    pos = next;
  }
  if (!have_format) return malformed(name, "PLY header has no format line");
  return Status::success();
}

AttributeType attributeTypeOfPly(PlyType type) {
  switch (type) {
    case PlyType::kInt8: return AttributeType::kInt8;
    case PlyType::kUint8: return AttributeType::kUint8;
    case PlyType::kInt16: return AttributeType::kInt16;
    case PlyType::kUint16: return AttributeType::kUint16;
    case PlyType::kInt32: return AttributeType::kInt32;
    case PlyType::kUint32: return AttributeType::kUint32;
    case PlyType::kFloat32: case PlyType::kFloat64: return AttributeType::kFloat32;
  }
  return AttributeType::kFloat32;
}

std::vector<PlyAttributeSource> plyVertexAttributes(const PlyElement& vertex, const int xyz[3]) {
  const std::vector<PlyProperty>& properties = vertex.properties;
  std::vector<bool> used(properties.size(), false);
  for (size_t p = 0; p < properties.size(); ++p) used[p] = properties[p].is_list;
  for (int k = 0; k < 3; ++k)
    if (xyz[k] >= 0) used[size_t(xyz[k])] = true;
  auto unused = [&](const std::string& name) {
    for (size_t p = 0; p < properties.size(); ++p)
      if (!used[p] && properties[p].name == name) return int(p);
    return -1;
  };
  // Whether property p fits a set of this kind whose first member has type first.
  auto fits = [&](AttributeKind kind, int p, AttributeType first) {
    const AttributeType type = attributeTypeOfPly(properties[size_t(p)].type);
    if (kind != AttributeKind::kColor) return type == AttributeType::kFloat32;
    return type == first && (type == AttributeType::kUint8 || type == AttributeType::kUint16 ||
                             type == AttributeType::kFloat32);
  };
  std::vector<PlyAttributeSource> out;
  // The set as one attribute, when every required member is there and fits,
  // with the optional members that follow in order.
  auto take = [&](AttributeKind kind, std::initializer_list<std::string> required,
                  std::initializer_list<std::string> optional) {
    PlyAttributeSource source;
    source.kind = kind;
    for (const std::string& name : required) {
      const int p = unused(name);
      if (p < 0) return false;
      if (source.properties.empty()) source.type = attributeTypeOfPly(properties[size_t(p)].type);
      if (!fits(kind, p, source.type)) return false;
      source.properties.push_back(p);
    }
    for (const std::string& name : optional) {
      const int p = unused(name);
      if (p < 0 || !fits(kind, p, source.type)) break;
      source.properties.push_back(p);
    }
    if (kind != AttributeKind::kColor) source.type = AttributeType::kFloat32;
    for (int p : source.properties) used[size_t(p)] = true;
    out.push_back(std::move(source));
    return true;
  };
  if (!take(AttributeKind::kNormal, {"nx", "ny", "nz"}, {}))
    take(AttributeKind::kNormal, {"normal_x", "normal_y", "normal_z"}, {});
  if (!take(AttributeKind::kColor, {"red", "green", "blue"}, {"alpha"}) &&
      !take(AttributeKind::kColor, {"r", "g", "b"}, {"a"}))
    take(AttributeKind::kColor, {"diffuse_red", "diffuse_green", "diffuse_blue"}, {"diffuse_alpha"});
  take(AttributeKind::kTexCoord, {"u", "v"}, {});
  take(AttributeKind::kTexCoord, {"s", "t"}, {"p", "q"});
  take(AttributeKind::kTexCoord, {"texture_u", "texture_v"}, {});
  take(AttributeKind::kTexCoord, {"texture_s", "texture_t"}, {});
  for (size_t p = 0; p < properties.size(); ++p) {
    const std::string& name = properties[p].name;
    if (used[p] || name.size() < 2 || name[0] != 's' || name[1] < '1' || name[1] > '9' ||
        name.find_first_not_of("0123456789", 1) != std::string::npos)
      continue;
    const std::string n = name.substr(1);
    take(AttributeKind::kTexCoord, {name, "t" + n}, {"p" + n, "q" + n});
  }
  for (size_t p = 0; p < properties.size(); ++p) {
    if (used[p]) continue;
    PlyAttributeSource source;
    source.name = properties[p].name;
    source.type = attributeTypeOfPly(properties[p].type);
    source.properties.push_back(int(p));
    const std::string& name = properties[p].name;
    if (name.size() > 2 && name.compare(name.size() - 2, 2, "_0") == 0) {
      const std::string base = name.substr(0, name.size() - 2);
      for (size_t c = 1; c < 4 && p + c < properties.size(); ++c) {
        const PlyProperty& next = properties[p + c];
        if (used[p + c] || next.name != base + "_" + std::to_string(c) ||
            attributeTypeOfPly(next.type) != source.type)
          break;
        source.properties.push_back(int(p + c));
      }
      if (source.properties.size() > 1) source.name = base;
    }
    for (int q : source.properties) used[size_t(q)] = true;
    out.push_back(std::move(source));
  }
  std::stable_sort(out.begin(), out.end(), [](const PlyAttributeSource& a, const PlyAttributeSource& b) {
    return *std::min_element(a.properties.begin(), a.properties.end()) <
           *std::min_element(b.properties.begin(), b.properties.end());
  });
  int texcoords = 0;
  for (PlyAttributeSource& source : out) {
    if (source.kind == AttributeKind::kNormal) source.name = "normal";
    if (source.kind == AttributeKind::kColor) source.name = "color";
    if (source.kind == AttributeKind::kTexCoord)
      source.name = texcoords++ == 0 ? "texcoord" : "texcoord" + std::to_string(texcoords - 1);
  }
  return out;
}

Status plyLayout(const PlyHeader& header, const std::string& name, size_t body_bytes, PlyLayout& layout) {
  bool binary = header.format != PlyFormat::kAscii;
  // Each record needs at least this many bytes; checked before anything is
  // allocated, so that a header declaring 10^9 vertices in 200 bytes fails here.
  uint64_t needed = 0;
  for (size_t e = 0; e < header.elements.size(); ++e) {
    const PlyElement& element = header.elements[e];
    uint64_t record = 0;
    for (const PlyProperty& property : element.properties) {
      record += binary ? (property.is_list ? plyTypeSize(property.count_type) : plyTypeSize(property.type)) : 2;
    }
    if (element.count > 0 && record == 0) {
      return malformed(name, "PLY element " + quoted(element.name) + " has " + std::to_string(element.count) +
                                 " records but no properties");
    }
    if (element.count > (uint64_t(body_bytes) + 1) / std::max<uint64_t>(record, 1)) {
      return malformed(name, "PLY header declares " + std::to_string(element.count) + " " + element.name +
                                 " records, more than the " + std::to_string(body_bytes) + " bytes after the header can hold");
    }
    needed += element.count * record;
    if (needed > uint64_t(body_bytes) + 1) {
      return malformed(name, "PLY header declares more records than the " + std::to_string(body_bytes) +
                                 " bytes after the header can hold");
    }
    if (element.name == "vertex") {
      layout.vertex_element = int(e);
      const char* axes[3] = {"x", "y", "z"};
      for (int k = 0; k < 3; ++k) {
        layout.xyz[k] = findProperty(element, {axes[k]});
        if (layout.xyz[k] < 0 || element.properties[size_t(layout.xyz[k])].is_list) {
          return malformed(name, std::string("PLY vertex element has no scalar property ") + axes[k]);
        }
      }
    } else if (element.name == "face" || element.name == "tristrips") {
      int indices = findProperty(element, {"vertex_indices", "vertex_index"});
      if (indices < 0 || !element.properties[size_t(indices)].is_list) {
        return malformed(name, "PLY " + element.name + " element has no vertex_indices list");
      }
      (element.name == "face" ? layout.face_element : layout.strip_element) = int(e);
      (element.name == "face" ? layout.face_indices : layout.strip_indices) = indices;
    }
  }
  if (layout.vertex_element < 0) return malformed(name, "PLY file has no vertex element");
  return Status::success();
}

}  // namespace wfc::detail

// PLY, ASCII and binary (both byte orders): every element in declaration
// order, vertices from x/y/z (any numeric type) and their other scalar
// properties as attributes (plyVertexAttributes), faces from vertex_indices
// lists (fan-triangulated) and from tristrips.
#include <charconv>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "file_errors.h"
#include "mesh_builder.h"
#include "ply_header.h"
#include "readers.h"
#include "text_cursor.h"

namespace wfc::detail {
namespace {

class PlyValueReader {
 public:
  PlyValueReader(const std::string& bytes, const PlyHeader& header)
      : format_(header.format),
        p_(reinterpret_cast<const unsigned char*>(bytes.data()) + header.body_offset),
        begin_(p_),
        end_(reinterpret_cast<const unsigned char*>(bytes.data()) + bytes.size()),
        text_(bytes.data() + header.body_offset, bytes.data() + bytes.size()) {}

  // Integer value (list counts, indices). False with problem() set on error.
  bool readInteger(PlyType type, int64_t& value) {
    if (format_ == PlyFormat::kAscii) {
      std::string_view token;
      if (!text_.next(token, false)) return fail("the data ends early");
      if (plyTypeIsFloat(type)) {
        float f = 0;
        if (parseFloat(token, f) != NumberParse::kOk || f != std::floor(f) || std::fabs(f) > 4e9f) {
          return fail("expected an integer, found " + quoted(token));
        }
        value = int64_t(f);
        return true;
      }
      if (!parseInteger(token, value) || !fitsPlyType(value, type)) {
        return fail(std::string("expected an integer of type ") + plyTypeName(type) + ", found " + quoted(token));
      }
      return true;
    }
    unsigned char raw[8] = {};
    if (!take(plyTypeSize(type), raw)) return false;
    switch (type) {
      case PlyType::kInt8: { int8_t v; std::memcpy(&v, raw, 1); value = v; break; }
      case PlyType::kUint8: value = raw[0]; break;
      case PlyType::kInt16: { int16_t v; std::memcpy(&v, raw, 2); value = v; break; }
      case PlyType::kUint16: { uint16_t v; std::memcpy(&v, raw, 2); value = v; break; }
      case PlyType::kInt32: { int32_t v; std::memcpy(&v, raw, 4); value = v; break; }
      case PlyType::kUint32: { uint32_t v; std::memcpy(&v, raw, 4); value = v; break; }
      case PlyType::kFloat32: case PlyType::kFloat64: {
        double d = 0;
        if (type == PlyType::kFloat32) { float f; std::memcpy(&f, raw, 4); d = f; } else { std::memcpy(&d, raw, 8); }
        if (!std::isfinite(d) || d != std::floor(d) || std::fabs(d) > 4e9) return fail("a list entry is not an integer");
        value = int64_t(d);
        break;
      }
    }
    return true;
  }

  // A coordinate, as float32. Non-finite values are returned (the builder
  // reports them); text that is no number is an error. narrowed() says
  // whether the value as written changed on the way to float32.
  bool readCoordinate(PlyType type, float& value) {
    narrowed_ = false;
    if (format_ == PlyFormat::kAscii) {
      std::string_view token;
      if (!text_.next(token, false)) return fail("the data ends early");
      NumberParse parsed = parseFloat(token, value);
      if (parsed == NumberParse::kNonFinite) {
        // "nan", "inf" or a number beyond float32 (which changed): the
        // builder refuses it as a coordinate, an attribute keeps it.
        bool overflow = false;
        value = nonFiniteValue(token, overflow);
        narrowed_ = overflow;
        if (overflow) {
          change_ = HUGE_VAL;
          written_ = quoted(token);
        }
        return true;
      }
      if (parsed != NumberParse::kOk) return fail("expected a number, found " + quoted(token));
      narrowed_ = decimalNarrows(token, value, change_);
      if (narrowed_) written_ = quoted(token);
      return true;
    }
    if (type == PlyType::kFloat32) {
      unsigned char raw[4] = {};
      if (!take(4, raw)) return false;
      std::memcpy(&value, raw, 4);
      return true;
    }
    if (type == PlyType::kFloat64) {
      unsigned char raw[8] = {};
      if (!take(8, raw)) return false;
      double d;
      std::memcpy(&d, raw, 8);
      // Narrowed to float32, rounding to nearest; out-of-range doubles
      // become infinite (and are reported) instead of undefined behaviour.
      if (std::isnan(d)) value = std::numeric_limits<float>::quiet_NaN();
      else if (std::fabs(d) > double(std::numeric_limits<float>::max())) value = d > 0 ? std::numeric_limits<float>::infinity() : -std::numeric_limits<float>::infinity();
      else value = static_cast<float>(d);
      if (std::isfinite(d) && !std::isfinite(value)) {
        narrowed_ = true;
        change_ = HUGE_VAL;
      } else {
        narrowed_ = std::isfinite(value) && doubleNarrows(d, value, change_);
      }
      if (narrowed_) wide_ = d;
      return true;
    }
    int64_t integer = 0;
    if (!readInteger(type, integer)) return false;
    value = static_cast<float>(integer);
    narrowed_ = doubleNarrows(double(integer), value, change_);
    if (narrowed_) wide_ = double(integer);
    return true;
  }

  // The last coordinate's narrowing: by how much, and as written ("'1.2345678901'",
  // or the binary value).
  bool narrowed() const { return narrowed_; }
  double change() const { return change_; }
  std::string written() const {
    if (format_ == PlyFormat::kAscii) return written_;
    char buffer[32];
    auto result = std::to_chars(buffer, buffer + sizeof buffer, wide_);
    return std::string(buffer, result.ptr);
  }
  // The line of the text's position (ASCII), counted from the body's start.
  uint64_t textLine() const { return text_.line(); }

  // Skips a value we do not keep, checking that it is a number of its type.
  bool skip(PlyType type) {
    if (format_ == PlyFormat::kAscii) {
      std::string_view token;
      if (!text_.next(token, false)) return fail("the data ends early");
      if (plyTypeIsFloat(type)) {
        float value;
        NumberParse parsed = parseFloat(token, value);
        if (parsed == NumberParse::kNotANumber) return fail("expected a number, found " + quoted(token));
        return true;
      }
      int64_t value;
      if (!parseInteger(token, value) || !fitsPlyType(value, type)) {
        return fail(std::string("expected an integer of type ") + plyTypeName(type) + ", found " + quoted(token));
      }
      return true;
    }
    size_t size = plyTypeSize(type);
    if (size_t(end_ - p_) < size) return fail("the data ends early");
    p_ += size;
    return true;
  }

  // Bytes or tokens left after the last element: a header that lies.
  bool hasTrailingData() {
    if (format_ == PlyFormat::kAscii) return !text_.atEnd(false);
    return p_ != end_;
  }

  std::string where() const {
    if (format_ == PlyFormat::kAscii) return "PLY data " + text_.where();
    return "PLY data byte " + std::to_string(p_ - begin_);
  }
  const std::string& problem() const { return problem_; }

 private:
  bool take(size_t size, unsigned char* raw) {
    if (size_t(end_ - p_) < size) return fail("the data ends early (truncated file)");
    if (format_ == PlyFormat::kBinaryBigEndian) {
      for (size_t i = 0; i < size; ++i) raw[i] = p_[size - 1 - i];
    } else {
      std::memcpy(raw, p_, size);
    }
    p_ += size;
    return true;
  }
  bool fail(std::string problem) {
    if (problem_.empty()) problem_ = where() + ": " + std::move(problem);
    return false;
  }

  PlyFormat format_;
  bool narrowed_ = false;
  double change_ = 0;
  double wide_ = 0;
  std::string written_;
  const unsigned char* p_;
  const unsigned char* begin_;
  const unsigned char* end_;
  TextCursor text_;
  std::string problem_;
};

// Our PLY body reader: every element in order, vertices from x/y/z, faces from
// vertex_indices lists and triangles from tristrips.
//
// OpenMesh 9's PLY reader treats "tristrips" as an unknown element and skips it
// as if its list were one scalar, so tristrip files are read here only. A strip
// lists vertices; -1 ends a strip; triangle k of a strip is (s[k], s[k+1],
// s[k+2]) for even k and (s[k+1], s[k], s[k+2]) for odd k, so that all keep
// the strip's winding. Triangles with a repeated corner (strip joins) are kept

// What a property that is not read carries, by its name.
MeshNoticeKind kindOfProperty(const std::string& property) {
  std::string name = property;
  for (char& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
  static const char* const kNormals[] = {"nx", "ny", "nz", "normal_x", "normal_y", "normal_z"};
  static const char* const kColors[] = {"red", "green", "blue", "alpha", "r", "g", "b", "a", "color", "colour",
                                        "diffuse_red", "diffuse_green", "diffuse_blue", "diffuse_alpha",
                                        "ambient_red", "ambient_green", "ambient_blue", "ambient_alpha",
                                        "specular_red", "specular_green", "specular_blue", "specular_alpha"};
  static const char* const kTexture[] = {"u", "v", "s", "t", "texture_u", "texture_v", "texture_s", "texture_t",
                                         "texcoord", "texcoords", "texture_coordinates", "uv", "st"};
  for (const char* n : kNormals)
    if (name == n) return MeshNoticeKind::kNormalsDropped;
  for (const char* n : kColors)
    if (name == n) return MeshNoticeKind::kColorsDropped;
  for (const char* n : kTexture)
    if (name == n) return MeshNoticeKind::kTextureCoordinatesDropped;
  return MeshNoticeKind::kPropertiesDropped;
}

// Every property and element the reader does not keep, by kind: the count
// is the records that carry it, the line the first declaration's. Kept:
// the vertex element's scalars (x, y, z and the attributes), the face
// indices and the tristrips.
void noticeDroppedProperties(const PlyHeader& header, const PlyLayout& layout, NoticeSet& noticed) {
  for (size_t e = 0; e < header.elements.size(); ++e) {
    const PlyElement& element = header.elements[e];
    if (element.count == 0) continue;
    const bool is_vertex = int(e) == layout.vertex_element;
    int kept[3] = {-1, -1, -1};
    if (is_vertex) std::copy(layout.xyz, layout.xyz + 3, kept);
    else if (int(e) == layout.face_element) kept[0] = layout.face_indices;
    else if (int(e) == layout.strip_element) kept[0] = layout.strip_indices;
    else {
      noticed.add(MeshNoticeKind::kPropertiesDropped, element.count, element.line, {}, {},
                  "element " + element.name);
      continue;
    }
    const MeshNoticeKind kinds[] = {MeshNoticeKind::kNormalsDropped, MeshNoticeKind::kColorsDropped,
                                    MeshNoticeKind::kTextureCoordinatesDropped, MeshNoticeKind::kPropertiesDropped};
    for (MeshNoticeKind kind : kinds) {
      std::string names;
      uint64_t line = 0;
      for (size_t p = 0; p < element.properties.size(); ++p) {
        if (int(p) == kept[0] || int(p) == kept[1] || int(p) == kept[2]) continue;
        const PlyProperty& property = element.properties[p];
        if (is_vertex && !property.is_list) continue;  // an attribute (plyVertexAttributes)
        if (kindOfProperty(property.name) != kind) continue;
        if (line == 0) line = property.line;
        names += " " + property.name;
      }
      if (line != 0) noticed.add(kind, element.count, line, {}, {}, element.name + names);
    }
  }
}

Status readPlyBody(const std::string& bytes, const PlyHeader& header, const PlyLayout& layout,
                   const std::string& name, Mesh& out, std::vector<MeshNotice>& notices) {
  PlyValueReader reader(bytes, header);
  MeshBuilder builder;
  NoticeSet& noticed = builder.notices();
  for (const PlySkippedLine& skipped : header.skipped)
    noticed.add(MeshNoticeKind::kSkippedHeaderLines, 1, skipped.line, {}, quoted(skipped.text));
  noticeDroppedProperties(header, layout, noticed);
  const PlyElement& vertices = header.elements[size_t(layout.vertex_element)];
  uint64_t faces = layout.face_element >= 0 ? header.elements[size_t(layout.face_element)].count : 0;
  builder.reserve(vertices.count, faces);
  std::vector<int64_t> list;
  auto readFailed = [&]() { return malformed(name, reader.problem()); };

  // The attributes, and per vertex property the one it fills (plyLayout
  // has checked the records against the bytes: a value takes at most 4
  // bytes, a binary property at least 1, an ASCII one at least 2).
  const std::vector<PlyAttributeSource> sources = plyVertexAttributes(vertices, layout.xyz);
  std::vector<VertexAttribute> attributes(sources.size());
  struct Slot {
    int attribute = -1;
    uint32_t component = 0;
  };
  std::vector<Slot> slots(vertices.properties.size());
  for (size_t a = 0; a < sources.size(); ++a) {
    VertexAttribute& attribute = attributes[a];
    attribute.name = sources[a].name;
    attribute.kind = sources[a].kind;
    attribute.type = sources[a].type;
    attribute.components = uint32_t(sources[a].properties.size());
    attribute.data.resize(size_t(vertices.count) * attribute.components * attributeTypeSize(attribute.type));
    for (uint32_t c = 0; c < attribute.components; ++c) slots[size_t(sources[a].properties[c])] = Slot{int(a), c};
  }
  auto readAttributeValue = [&](const PlyProperty& property, const Slot& slot, uint64_t r) {
    VertexAttribute& attribute = attributes[size_t(slot.attribute)];
    const size_t size = attributeTypeSize(attribute.type);
    uint8_t* at = attribute.data.data() + (size_t(r) * attribute.components + slot.component) * size;
    if (attribute.type == AttributeType::kFloat32) {
      float value = 0;
      if (!reader.readCoordinate(property.type, value)) return false;
      std::memcpy(at, &value, 4);
      if (reader.narrowed()) {
        uint64_t line = 0;
        std::string where;
        if (!noticed.has(MeshNoticeKind::kAttributePrecisionNarrowed)) {
          if (header.format == PlyFormat::kAscii) line = header.body_line - 1 + reader.textLine();
          else where = "vertex " + std::to_string(r);
        }
        noticed.addNarrowed(line, where, reader.written(), value, reader.change(),
                            MeshNoticeKind::kAttributePrecisionNarrowed, property.name);
      }
      return true;
    }
    int64_t value = 0;
    if (!reader.readInteger(property.type, value)) return false;
    // readInteger has checked that the value fits the property's type,
    // which is the attribute's.
    const int8_t i8 = int8_t(value);
    const uint8_t u8 = uint8_t(value);
    const int16_t i16 = int16_t(value);
    const uint16_t u16 = uint16_t(value);
    const int32_t i32 = int32_t(value);
    const uint32_t u32 = uint32_t(value);
    switch (attribute.type) {
      case AttributeType::kInt8: std::memcpy(at, &i8, 1); break;
      case AttributeType::kUint8: std::memcpy(at, &u8, 1); break;
      case AttributeType::kInt16: std::memcpy(at, &i16, 2); break;
      case AttributeType::kUint16: std::memcpy(at, &u16, 2); break;
      case AttributeType::kInt32: std::memcpy(at, &i32, 4); break;
      case AttributeType::kUint32: std::memcpy(at, &u32, 4); break;
      case AttributeType::kFloat32: break;
    }
    return true;
  };

  for (size_t e = 0; e < header.elements.size(); ++e) {
    const PlyElement& element = header.elements[e];
    bool is_vertex = int(e) == layout.vertex_element;
    bool is_face = int(e) == layout.face_element;
    bool is_strip = int(e) == layout.strip_element;
    int indices = is_face ? layout.face_indices : is_strip ? layout.strip_indices : -1;
    for (uint64_t r = 0; r < element.count; ++r) {
      float xyz[3] = {0, 0, 0};
      for (size_t p = 0; p < element.properties.size(); ++p) {
        const PlyProperty& property = element.properties[p];
        if (property.is_list) {
          int64_t count = 0;
          if (!reader.readInteger(property.count_type, count)) return readFailed();
          if (count < 0) return malformed(name, reader.where() + ": negative list length " + std::to_string(count));
          bool keep = int(p) == indices;
          // A list cannot be longer than the bytes left; checked before resizing.
          if (uint64_t(count) > bytes.size()) return malformed(name, reader.where() + ": list length " + std::to_string(count) + " exceeds the file");
          if (keep) list.resize(size_t(count));
          for (int64_t i = 0; i < count; ++i) {
            if (keep) {
              if (!reader.readInteger(property.type, list[size_t(i)])) return readFailed();
            } else if (!reader.skip(property.type)) {
              return readFailed();
            }
          }
          if (keep && is_face) {
            builder.addPolygon(list.data(), list.size(), "face", r);
          } else if (keep && is_strip) {
            size_t start = 0;
            for (size_t i = 0; i <= list.size(); ++i) {
              if (i < list.size() && list[i] != -1) continue;
              for (size_t k = start; k + 2 < i; ++k) {
                bool odd = (k - start) % 2 == 1;
                int64_t triangle[3] = {list[odd ? k + 1 : k], list[odd ? k : k + 1], list[k + 2]};
                builder.addPolygon(triangle, 3, "tristrip entry", k + 2);
              }
              start = i + 1;
            }
          }
        } else if (is_vertex && (int(p) == layout.xyz[0] || int(p) == layout.xyz[1] || int(p) == layout.xyz[2])) {
          int axis = int(p) == layout.xyz[0] ? 0 : int(p) == layout.xyz[1] ? 1 : 2;
          if (!reader.readCoordinate(property.type, xyz[axis])) return readFailed();
          if (reader.narrowed()) {
            uint64_t line = 0;
            std::string where;
            if (!noticed.has(MeshNoticeKind::kPrecisionNarrowed)) {  // (textLine() counts from the start)
              if (header.format == PlyFormat::kAscii) line = header.body_line - 1 + reader.textLine();
              else where = "vertex " + std::to_string(r);
            }
            noticed.addNarrowed(line, where, reader.written(), xyz[axis], reader.change());
          }
        } else if (is_vertex && slots[p].attribute >= 0) {
          if (!readAttributeValue(property, slots[p], r))
            return malformed(name, reader.problem() + " (vertex " + std::to_string(r) + ", property " +
                                       quoted(property.name) + ")");
        } else if (!reader.skip(property.type)) {
          return readFailed();
        }
      }
      if (is_vertex) builder.addVertex(xyz[0], xyz[1], xyz[2]);
    }
  }
  if (reader.hasTrailingData()) {
    return malformed(name, reader.where() + ": data after the last element the header declares");
  }
  for (VertexAttribute& attribute : attributes) builder.addAttribute(std::move(attribute));
  Status status = builder.finish(name, out);
  if (status.ok()) notices = noticed.take();
  return status;
}

// OpenMesh's PLY reader reads the file exactly when: faces come as a "face"
// element (no tristrips); no list is skipped (it skips lists as scalars);
// in binary, the properties it converts to float (x y z nx ny nz u v s t) are
// floats, and the face indices are integers; no property name is a type name

}  // namespace

Status readPly(const std::string& bytes, const std::string& name, Mesh& out, std::vector<MeshNotice>& notices) {
  PlyHeader header;
  Status status = parsePlyHeader(bytes, name, header);
  if (!status.ok()) return status;
  PlyLayout layout;
  status = plyLayout(header, name, bytes.size() - header.body_offset, layout);
  if (status.ok()) status = readPlyBody(bytes, header, layout, name, out, notices);
  // Where the data does not fit, a skipped header line may be why.
  if (status.code == Error::kMalformedFile && !header.skipped.empty())
    status.message += " (header line " + std::to_string(header.skipped[0].line) + ", skipped as no keyword, " +
                      quoted(header.skipped[0].text) + ")";
  return status;
}

}  // namespace wfc::detail

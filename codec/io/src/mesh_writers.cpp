// Writing mesh files: binary little-endian PLY and binary STL store float32
// as is; OBJ, OFF and ASCII PLY and STL write each coordinate as the
// shortest decimal that reads back to the same float32 (std::to_chars), so
// every format but STL round-trips a wfc::Mesh exactly. Attributes go where
// their format has a place that its reader reads back as the same
// attribute (planAttributes); nothing else is written.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "ply_header.h"
#include "readers.h"
#include "text_numbers.h"
#include "text_cursor.h"

namespace wfc::detail {
namespace {

template <typename T>
void appendBinary(std::string& out, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));  // little-endian hosts only, like the rest of wfc
  out.append(raw, sizeof(T));
}

// Component i of an attribute (value v, component c): as a float, as an integer.
float floatAt(const VertexAttribute& a, size_t v, uint32_t c) {
  float value;
  std::memcpy(&value, a.data.data() + 4 * (v * a.components + c), 4);
  return value;
}

int64_t integerAt(const VertexAttribute& a, size_t v, uint32_t c) {
  const uint8_t* p = a.data.data() + (v * a.components + c) * attributeTypeSize(a.type);
  switch (a.type) {
    case AttributeType::kInt8: { int8_t x; std::memcpy(&x, p, 1); return x; }
    case AttributeType::kUint8: return *p;
    case AttributeType::kInt16: { int16_t x; std::memcpy(&x, p, 2); return x; }
    case AttributeType::kUint16: { uint16_t x; std::memcpy(&x, p, 2); return x; }
    case AttributeType::kInt32: { int32_t x; std::memcpy(&x, p, 4); return x; }
    case AttributeType::kUint32: { uint32_t x; std::memcpy(&x, p, 4); return x; }
    case AttributeType::kFloat32: break;
  }
  return 0;
}

// A value as text: the shortest decimal of a float, or the integer.
void appendValue(std::string& out, const VertexAttribute& a, size_t v, uint32_t c) {
  if (a.type == AttributeType::kFloat32) appendDecimal<float>(out, floatAt(a, v, c));
  else appendDecimal<int64_t>(out, integerAt(a, v, c));
}

// The unit normal of a triangle in float32 (zero for a degenerate one):
// STL readers expect one, and viewers shade with it.
void facetNormal(const float* a, const float* b, const float* c, float n[3]) {
  const double u[3] = {double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
  const double v[3] = {double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
  double w[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const double length = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  for (int d = 0; d < 3; ++d) n[d] = length > 0 && std::isfinite(length) ? float(w[d] / length) : 0.0f;
}

const char* plyTypeOf(AttributeType type) {
  switch (type) {
    case AttributeType::kInt8: return "char";
    case AttributeType::kUint8: return "uchar";
    case AttributeType::kInt16: return "short";
    case AttributeType::kUint16: return "ushort";
    case AttributeType::kInt32: return "int";
    case AttributeType::kUint32: return "uint";
    case AttributeType::kFloat32: return "float";
  }
  return "float";
}

PlyType plyTypeFor(AttributeType type) {
  switch (type) {
    case AttributeType::kInt8: return PlyType::kInt8;
    case AttributeType::kUint8: return PlyType::kUint8;
    case AttributeType::kInt16: return PlyType::kInt16;
    case AttributeType::kUint16: return PlyType::kUint16;
    case AttributeType::kInt32: return PlyType::kInt32;
    case AttributeType::kUint32: return PlyType::kUint32;
    case AttributeType::kFloat32: return PlyType::kFloat32;
  }
  return PlyType::kFloat32;
}

// "'color' (color uint8 x4)", for messages.
std::string describe(const VertexAttribute& a) {
  return "'" + a.name + "' (" + attributeKindName(a.kind) + " " + attributeTypeName(a.type) + " x" +
         std::to_string(a.components) + ")";
}

bool refuse(std::string& why, std::string reason) {
  why = std::move(reason);
  return false;
}

// PLY: each attribute as vertex properties its reader reads back as the
// same attribute (ply_header.h, plyVertexAttributes): normal as nx ny nz,
// colour as red green blue [alpha] in its type, the texture coordinate sets
// as s t [p [q]], s1 t1 ..., generic values by name (NAME_0 .. NAME_3 for
// several components) in their type. False, with the attribute and why, for
// the first one that cannot be.
bool planPly(const Mesh& mesh, const std::vector<bool>& refused, AttributePlan& plan, size_t& culprit,
             std::string& why) {
  plan.written.clear();
  plan.ply_names.clear();
  bool normal = false, color = false;
  int texcoords = 0;
  std::vector<std::string> taken = {"x", "y", "z"};
  for (size_t i = 0; i < mesh.attributes.size(); ++i) {
    if (refused[i]) continue;
    const VertexAttribute& a = mesh.attributes[i];
    culprit = i;
    std::vector<std::string> names;
    switch (a.kind) {
      case AttributeKind::kNormal:
        if (normal) return refuse(why, "PLY has one place for normals (nx ny nz)");
        normal = true;
        names = {"nx", "ny", "nz"};
        break;
      case AttributeKind::kColor:
        if (color) return refuse(why, "PLY has one place for colours (red green blue alpha)");
        if (a.components < 3 || (a.type != AttributeType::kUint8 && a.type != AttributeType::kUint16 &&
                                 a.type != AttributeType::kFloat32))
          return refuse(why, "PLY colours are 3 or 4 components of uint8, uint16 or float32");
        color = true;
        names = {"red", "green", "blue", "alpha"};
        names.resize(a.components);
        break;
      case AttributeKind::kTexCoord: {
        if (a.components < 2 || a.type != AttributeType::kFloat32)
          return refuse(why, "PLY texture coordinates are 2 to 4 float32 components");
        const std::string n = texcoords++ == 0 ? "" : std::to_string(texcoords - 1);
        names = {"s" + n, "t" + n, "p" + n, "q" + n};
        names.resize(a.components);
        break;
      }
      case AttributeKind::kGeneric:
        if (a.name.empty()) return refuse(why, "its name is empty, and PLY properties need one");
        for (char c : a.name)
          if (isSpace(c)) return refuse(why, "its name holds white space, which no PLY property name can");
        if (a.components == 1) {
          names = {a.name};
        } else {
          for (uint32_t c = 0; c < a.components; ++c) names.push_back(a.name + "_" + std::to_string(c));
        }
        break;
    }
    for (const std::string& name : names) {
      if (std::find(taken.begin(), taken.end(), name) != taken.end())
        return refuse(why, "it would be written as PLY property '" + name + "', which " +
                               (name == "x" || name == "y" || name == "z" ? "a position" : "another attribute") +
                               " already is");
    }
    taken.insert(taken.end(), names.begin(), names.end());
    plan.written.push_back(i);
    plan.ply_names.push_back(std::move(names));
  }
  // What the reader makes of these properties must be these attributes.
  PlyElement vertex;
  for (const char* axis : {"x", "y", "z"}) vertex.properties.push_back(PlyProperty{axis, PlyType::kFloat32});
  for (size_t k = 0; k < plan.written.size(); ++k)
    for (const std::string& name : plan.ply_names[k])
      vertex.properties.push_back(PlyProperty{name, plyTypeFor(mesh.attributes[plan.written[k]].type)});
  const int xyz[3] = {0, 1, 2};
  const std::vector<PlyAttributeSource> read = plyVertexAttributes(vertex, xyz);
  for (size_t k = 0; k < plan.written.size(); ++k) {
    const VertexAttribute& a = mesh.attributes[plan.written[k]];
    culprit = plan.written[k];
    if (k >= read.size()) return refuse(why, "PLY readers would read it as part of another attribute");
    const PlyAttributeSource& r = read[k];
    if (r.kind != a.kind || r.type != a.type || r.properties.size() != a.components ||
        (a.kind == AttributeKind::kGeneric && r.name != a.name))
      return refuse(why, std::string("PLY readers would read its properties as ") +
                             (r.kind == AttributeKind::kGeneric ? "generic values" : attributeKindName(r.kind)) +
                             " '" + r.name + "'");
  }
  return true;
}

// OBJ (v x y z r g b, vt, vn), OFF (COFF, NOFF, STOFF) and STL (nothing):
// one place each for a normal, a texture coordinate set and a colour.
bool planPlaces(const Mesh& mesh, MeshFileFormat format, const std::vector<bool>& refused, AttributePlan& plan,
                size_t& culprit, std::string& why) {
  plan.written.clear();
  plan.normal = plan.texcoord = plan.color = -1;
  const bool obj = format == MeshFileFormat::kObj;
  for (size_t i = 0; i < mesh.attributes.size(); ++i) {
    if (refused[i]) continue;
    const VertexAttribute& a = mesh.attributes[i];
    culprit = i;
    if (format == MeshFileFormat::kStl) return refuse(why, "STL holds no vertex attributes");
    switch (a.kind) {
      case AttributeKind::kNormal:
        if (plan.normal >= 0)
          return refuse(why, obj ? "OBJ has one place for normals (vn)" : "OFF has one place for normals (NOFF)");
        plan.normal = int(i);
        break;
      case AttributeKind::kTexCoord:
        if (plan.texcoord >= 0)
          return refuse(why, obj ? "OBJ has one set of texture coordinates (vt)"
                                 : "OFF has one set of texture coordinates (STOFF)");
        if (a.type != AttributeType::kFloat32 || a.components < 2 || a.components > (obj ? 3u : 2u))
          return refuse(why, obj ? "OBJ texture coordinates are 2 or 3 float32 components"
                                 : "OFF texture coordinates are 2 float32 components");
        plan.texcoord = int(i);
        break;
      case AttributeKind::kColor:
        if (plan.color >= 0)
          return refuse(why, obj ? "OBJ has one place for colours" : "OFF has one place for colours (COFF)");
        if (obj && a.components == 4) return refuse(why, "OBJ vertex colours (v x y z r g b) have no alpha");
        if (obj && (a.components != 3 || (a.type != AttributeType::kUint8 && a.type != AttributeType::kUint16 &&
                                          a.type != AttributeType::kFloat32)))
          return refuse(why, "OBJ vertex colours are 3 components of uint8, uint16 (written scaled to 0..1) "
                             "or float32");
        if (!obj && (a.components < 3 || (a.type != AttributeType::kUint8 && a.type != AttributeType::kFloat32)))
          return refuse(why, "OFF colours are 3 or 4 components of uint8 or float32");
        plan.color = int(i);
        break;
      case AttributeKind::kGeneric:
        return refuse(why, std::string(obj ? "OBJ" : "OFF") + " has no place for generic values");
    }
    plan.written.push_back(i);
  }
  return true;
}

const char* formatName(MeshFileFormat format) {
  switch (format) {
    case MeshFileFormat::kPly: return "PLY";
    case MeshFileFormat::kObj: return "OBJ";
    case MeshFileFormat::kOff: return "OFF";
    case MeshFileFormat::kStl: return "STL";
    case MeshFileFormat::kGltf:
    case MeshFileFormat::kGlb: return "glTF";
  }
  return "this format";
}

bool planFor(const Mesh& mesh, MeshFileFormat format, const std::vector<bool>& refused, AttributePlan& plan,
             size_t& culprit, std::string& why) {
  if (format == MeshFileFormat::kGltf || format == MeshFileFormat::kGlb)
    return planGltf(mesh, refused, plan, culprit, why);
  return format == MeshFileFormat::kPly ? planPly(mesh, refused, plan, culprit, why)
                                        : planPlaces(mesh, format, refused, plan, culprit, why);
}

}  // namespace

Status planAttributes(const Mesh& mesh, MeshFileFormat format, bool drop, AttributePlan& plan) {
  plan = AttributePlan();
  std::vector<bool> refused(mesh.attributes.size(), false);
  std::vector<std::string> reasons(mesh.attributes.size());
  size_t culprit = 0;
  std::string why;
  // Each round refuses one attribute more, so this ends.
  while (!planFor(mesh, format, refused, plan, culprit, why)) {
    if (!drop) {
      std::string message = "attribute " + describe(mesh.attributes[culprit]) + " cannot be written to " +
                            formatName(format) + ": " + why;
      std::vector<bool> others(mesh.attributes.size(), true);
      others[culprit] = false;
      AttributePlan alone;
      if (format != MeshFileFormat::kPly && planPly(mesh, others, alone, culprit, why))
        message += " (PLY holds it: write a .ply file)";
      return Status::failure(Error::kUnrepresentable, message);
    }
    refused[culprit] = true;
    reasons[culprit] = why;
  }
  for (size_t i = 0; i < refused.size(); ++i)
    if (refused[i]) {
      plan.dropped.push_back(i);
      plan.dropped_why.push_back(reasons[i]);
    }
  return Status::success();
}

namespace {

void plyHeader(const Mesh& mesh, const AttributePlan& plan, bool ascii, std::string& out) {
  const size_t v = mesh.vertexCount(), f = mesh.triangleCount();
  out = ascii ? "ply\nformat ascii 1.0\ncomment written by wfc\nelement vertex "
              : "ply\nformat binary_little_endian 1.0\ncomment written by wfc\nelement vertex ";
  appendDecimal<uint64_t>(out, v);
  out += "\nproperty float x\nproperty float y\nproperty float z\n";
  for (size_t k = 0; k < plan.written.size(); ++k)
    for (const std::string& name : plan.ply_names[k])
      out += std::string("property ") + plyTypeOf(mesh.attributes[plan.written[k]].type) + " " + name + "\n";
  out += "element face ";
  appendDecimal<uint64_t>(out, f);
  // int indices, as most readers expect; uint only where int cannot hold them.
  out += v > size_t(std::numeric_limits<int32_t>::max()) ? "\nproperty list uchar uint vertex_indices\nend_header\n"
                                                          : "\nproperty list uchar int vertex_indices\nend_header\n";
}

}  // namespace

void writePly(const Mesh& mesh, const AttributePlan& plan, std::string& out) {
  const size_t v = mesh.vertexCount(), f = mesh.triangleCount();
  plyHeader(mesh, plan, false, out);
  size_t record = 12;
  for (size_t i : plan.written)
    record += mesh.attributes[i].components * attributeTypeSize(mesh.attributes[i].type);
  out.reserve(out.size() + record * v + 13 * f);
  for (size_t i = 0; i < v; ++i) {
    out.append(reinterpret_cast<const char*>(&mesh.positions[3 * i]), 12);
    for (size_t a : plan.written) {
      const VertexAttribute& attribute = mesh.attributes[a];
      const size_t bytes = attribute.components * attributeTypeSize(attribute.type);
      out.append(reinterpret_cast<const char*>(attribute.data.data()) + i * bytes, bytes);
    }
  }
  for (size_t k = 0; k < f; ++k) {
    out += char(3);
    for (int j = 0; j < 3; ++j) appendBinary(out, mesh.triangles[3 * k + j]);
  }
}

void writePlyAscii(const Mesh& mesh, const AttributePlan& plan, std::string& out) {
  const size_t v = mesh.vertexCount(), f = mesh.triangleCount();
  plyHeader(mesh, plan, true, out);
  for (size_t i = 0; i < v; ++i) {
    for (int d = 0; d < 3; ++d) {
      if (d > 0) out += ' ';
      appendDecimal<float>(out, mesh.positions[3 * i + d]);
    }
    for (size_t a : plan.written) {
      for (uint32_t c = 0; c < mesh.attributes[a].components; ++c) {
        out += ' ';
        appendValue(out, mesh.attributes[a], i, c);
      }
    }
    out += '\n';
  }
  for (size_t k = 0; k < f; ++k) {
    out += '3';
    for (int j = 0; j < 3; ++j) {
      out += ' ';
      appendDecimal<uint64_t>(out, mesh.triangles[3 * k + j]);
    }
    out += '\n';
  }
}

void writeObj(const Mesh& mesh, const AttributePlan& plan, std::string& out) {
  out = "# written by wfc\n";
  const VertexAttribute* color = plan.color >= 0 ? &mesh.attributes[size_t(plan.color)] : nullptr;
  for (size_t i = 0; i < mesh.vertexCount(); ++i) {
    out += 'v';
    for (int d = 0; d < 3; ++d) {
      out += ' ';
      appendDecimal<float>(out, mesh.positions[3 * i + d]);
    }
    // OBJ colours are floats in 0..1 (the convention of MeshLab, Blender,
    // trimesh): integer colours are scaled to it.
    for (uint32_t c = 0; color && c < 3; ++c) {
      out += ' ';
      const float scale = color->type == AttributeType::kUint8 ? 255.0f : 65535.0f;
      if (color->type == AttributeType::kFloat32) appendDecimal<float>(out, floatAt(*color, i, c));
      else appendDecimal<float>(out, float(integerAt(*color, i, c)) / scale);
    }
    out += '\n';
  }
  const struct {
    int attribute;
    const char* keyword;
  } lists[] = {{plan.texcoord, "vt"}, {plan.normal, "vn"}};
  for (const auto& list : lists) {
    if (list.attribute < 0) continue;
    const VertexAttribute& a = mesh.attributes[size_t(list.attribute)];
    for (size_t i = 0; i < mesh.vertexCount(); ++i) {
      out += list.keyword;
      for (uint32_t c = 0; c < a.components; ++c) {
        out += ' ';
        appendDecimal<float>(out, floatAt(a, i, c));
      }
      out += '\n';
    }
  }
  // Vertex i with vt i and vn i: "i", "i/i", "i//i" or "i/i/i".
  const bool texcoord = plan.texcoord >= 0, normal = plan.normal >= 0;
  for (size_t k = 0; k < mesh.triangleCount(); ++k) {
    out += 'f';
    for (int j = 0; j < 3; ++j) {
      out += ' ';
      const uint64_t index = uint64_t(mesh.triangles[3 * k + j]) + 1;
      appendDecimal<uint64_t>(out, index);
      if (texcoord || normal) out += '/';
      if (texcoord) appendDecimal<uint64_t>(out, index);
      if (normal) {
        out += '/';
        appendDecimal<uint64_t>(out, index);
      }
    }
    out += '\n';
  }
}

void writeOff(const Mesh& mesh, const AttributePlan& plan, std::string& out) {
  // Geomview's [ST][C][N]OFF: after x y z the normal, the colour, the
  // texture coordinates.
  const int places[3] = {plan.normal, plan.color, plan.texcoord};
  out.clear();
  if (plan.texcoord >= 0) out += "ST";
  if (plan.color >= 0) out += "C";
  if (plan.normal >= 0) out += "N";
  out += "OFF\n";
  appendDecimal<uint64_t>(out, mesh.vertexCount());
  out += ' ';
  appendDecimal<uint64_t>(out, mesh.triangleCount());
  out += " 0\n";
  for (size_t i = 0; i < mesh.vertexCount(); ++i) {
    for (int d = 0; d < 3; ++d) {
      if (d > 0) out += ' ';
      appendDecimal<float>(out, mesh.positions[3 * i + d]);
    }
    for (int place : places) {
      if (place < 0) continue;
      const VertexAttribute& a = mesh.attributes[size_t(place)];
      for (uint32_t c = 0; c < a.components; ++c) {
        out += ' ';
        const size_t start = out.size();
        appendValue(out, a, i, c);
        // The reader takes colours written as integers for 8-bit ones: a
        // float colour always has a point ("1.0").
        if (place == plan.color && a.type == AttributeType::kFloat32 &&
            out.find_first_of(".eEn", start) == std::string::npos)
          out += ".0";
      }
    }
    out += '\n';
  }
  for (size_t k = 0; k < mesh.triangleCount(); ++k) {
    out += '3';
    for (int j = 0; j < 3; ++j) {
      out += ' ';
      appendDecimal<uint64_t>(out, mesh.triangles[3 * k + j]);
    }
    out += '\n';
  }
}

void writeStl(const Mesh& mesh, std::string& out) {
  // The header must not start with "solid": readers take that for ASCII STL.
  out.assign(80, ' ');
  const char kTitle[] = "binary STL written by wfc";
  out.replace(0, sizeof kTitle - 1, kTitle);
  appendBinary(out, uint32_t(mesh.triangleCount()));
  out.reserve(kStlHeaderBytes + kStlFacetBytes * mesh.triangleCount());
  for (size_t k = 0; k < mesh.triangleCount(); ++k) {
    const float* corner[3];
    for (int j = 0; j < 3; ++j) corner[j] = &mesh.positions[3 * size_t(mesh.triangles[3 * k + j])];
    float normal[3];
    facetNormal(corner[0], corner[1], corner[2], normal);
    for (float x : normal) appendBinary(out, x);
    for (int j = 0; j < 3; ++j)
      for (int d = 0; d < 3; ++d) appendBinary(out, corner[j][d]);
    appendBinary(out, uint16_t(0));
  }
}

void writeStlAscii(const Mesh& mesh, std::string& out) {
  out = "solid wfc\n";
  for (size_t k = 0; k < mesh.triangleCount(); ++k) {
    const float* corner[3];
    for (int j = 0; j < 3; ++j) corner[j] = &mesh.positions[3 * size_t(mesh.triangles[3 * k + j])];
    float normal[3];
    facetNormal(corner[0], corner[1], corner[2], normal);
    out += "facet normal";
    for (float x : normal) {
      out += ' ';
      appendDecimal<float>(out, x);
    }
    out += "\n outer loop\n";
    for (int j = 0; j < 3; ++j) {
      out += "  vertex";
      for (int d = 0; d < 3; ++d) {
        out += ' ';
        appendDecimal<float>(out, corner[j][d]);
      }
      out += '\n';
    }
    out += " endloop\nendfacet\n";
  }
  out += "endsolid wfc\n";
}

}  // namespace wfc::detail

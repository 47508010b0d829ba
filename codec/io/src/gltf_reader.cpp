// glTF 2.0 (.gltf JSON and .glb binary) into one wfc::Mesh (wfc/mesh_io.h
// says what is read and how). gltf_checks.cpp checks the bytes tinygltf
// would trust, tinygltf parses the JSON and loads the buffers, and this
// file turns its model into a mesh, checking what tinygltf does not: every
// index into accessors, bufferViews, buffers and nodes, every accessor
// against its bufferView and buffer, every vertex index.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "file_errors.h"
#include "gltf_accessors.h"
#include "gltf_document.h"
#include "gltf_wfc_primitives.h"
#include "readers.h"

namespace wfc::detail {
namespace {

using gltf::AccessorReader;
using gltf::AttributeOrder;
using gltf::Json;
using gltf::Values;


// ---- Node transforms (column-major 4x4, as glTF stores them). ----

using Matrix = std::array<double, 16>;

Matrix identity() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix r{};
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + row] * b[c * 4 + k];
      r[c * 4 + row] = s;
    }
  return r;
}

// T * R * S (section 5.25), or the node's matrix.
Matrix localMatrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    Matrix m;
    std::copy(node.matrix.begin(), node.matrix.end(), m.begin());
    return m;
  }
  double t[3] = {0, 0, 0}, q[4] = {0, 0, 0, 1}, s[3] = {1, 1, 1};
  if (node.translation.size() == 3) std::copy(node.translation.begin(), node.translation.end(), t);
  if (node.rotation.size() == 4) std::copy(node.rotation.begin(), node.rotation.end(), q);
  if (node.scale.size() == 3) std::copy(node.scale.begin(), node.scale.end(), s);
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  const double r[9] = {1 - 2 * (y * y + z * z), 2 * (x * y + z * w),     2 * (x * z - y * w),
                       2 * (x * y - z * w),     1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
                       2 * (x * z + y * w),     2 * (y * z - x * w),     1 - 2 * (x * x + y * y)};
  Matrix m = identity();
  for (int c = 0; c < 3; ++c)
    for (int row = 0; row < 3; ++row) m[c * 4 + row] = r[c * 3 + row] * s[c];
  m[12] = t[0];
  m[13] = t[1];
  m[14] = t[2];
  return m;
}

double determinant3(const Matrix& m) {
  return m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) +
         m[8] * (m[1] * m[6] - m[5] * m[2]);
}

// The inverse transpose of the upper 3x3 (for normals), up to the
// determinant's scale, which renormalising removes: the cofactor matrix.
std::array<double, 9> cofactors(const Matrix& m) {
  auto a = [&](int row, int col) { return m[col * 4 + row]; };
  std::array<double, 9> c{};  // c[col * 3 + row]
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) {
      const int r0 = (row + 1) % 3, r1 = (row + 2) % 3, c0 = (col + 1) % 3, c1 = (col + 2) % 3;
      c[col * 3 + row] = a(r0, c0) * a(r1, c1) - a(r0, c1) * a(r1, c0);
    }
  return c;
}

// ---- One primitive as drawn by one node. ----

struct Instance {
  int mesh = -1;
  int primitive = -1;
  int node = -1;  // -1: a mesh read without a scene
  Matrix matrix = identity();
  bool is_identity = true;
};

struct Candidate {  // one attribute of one primitive, converted
  VertexAttribute attribute;
  std::string semantic;
};

std::string where(const Instance& in) {
  return "meshes[" + std::to_string(in.mesh) + "].primitives[" + std::to_string(in.primitive) + "]";
}

template <typename T>
void put(std::vector<uint8_t>& out, T v) {
  const size_t at = out.size();
  out.resize(at + sizeof v);
  std::memcpy(out.data() + at, &v, sizeof v);
}

void putFloat(std::vector<uint8_t>& out, double v) { put(out, float(v)); }

// Integers as their type; anything else read as float32 (asFloats).
AttributeType typeOf(int component_type) {
  AttributeType type = AttributeType::kFloat32;
  gltf::attributeTypeOf(component_type, type);
  return type;
}

// Values as float32: float bytes as they are, integers as glTF means them.
std::vector<uint8_t> asFloats(const Values& v) {
  if (v.component_type == TINYGLTF_COMPONENT_TYPE_FLOAT) return v.bytes;
  std::vector<uint8_t> out;
  out.reserve(v.count * size_t(v.components) * 4);
  for (size_t i = 0; i < v.count; ++i)
    for (int c = 0; c < v.components; ++c) putFloat(out, v.value(i, c));
  return out;
}

bool startsWith(const std::string& s, const char* prefix) { return s.compare(0, std::strlen(prefix), prefix) == 0; }

// The wfc attribute a glTF semantic becomes (mesh_io.h lists the rules).
// False (with why) for one wfc has no place for.
bool convertAttribute(const std::string& semantic, const Values& v, const std::map<std::string, int>& all,
                      Candidate& out, std::string& why) {
  VertexAttribute& a = out.attribute;
  out.semantic = semantic;
  a.components = uint32_t(v.components);
  const bool float_type = v.component_type == TINYGLTF_COMPONENT_TYPE_FLOAT;
  const bool unorm8_16 = v.normalized && (v.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                          v.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  if (semantic == "NORMAL") {
    if (v.components != 3) return (why = "NORMAL is not VEC3"), false;
    a.name = "normal";
    a.kind = AttributeKind::kNormal;
    a.type = AttributeType::kFloat32;
    a.data = asFloats(v);
    return true;
  }
  const bool texcoord = startsWith(semantic, "TEXCOORD_");
  const bool color = startsWith(semantic, "COLOR_");
  if (texcoord || color) {
    const std::string set = semantic.substr(texcoord ? 9 : 6);
    const bool numbered = !set.empty() && set.size() < 6 && std::all_of(set.begin(), set.end(), ::isdigit) &&
                          (set == "0" || set[0] != '0');
    if (numbered) {
      if (texcoord && v.components != 2) return (why = semantic + " is not VEC2"), false;
      if (color && v.components != 3 && v.components != 4) return (why = semantic + " is not VEC3 or VEC4"), false;
      // Named by the set's rank among the primitive's sets of its kind
      // (glTF numbers them 0, 1, ... without gaps; a file with gaps is read
      // as if it had none), as the writer numbers them from the names.
      const char* prefix = texcoord ? "TEXCOORD_" : "COLOR_";
      const long number = std::stol(set);
      int rank = 0;
      for (const auto& other : all) {
        if (!startsWith(other.first, prefix)) continue;
        const std::string other_set = other.first.substr(std::strlen(prefix));
        if (!other_set.empty() && other_set.size() < 6 && std::all_of(other_set.begin(), other_set.end(), ::isdigit) &&
            (other_set == "0" || other_set[0] != '0') && std::stol(other_set) < number)
          ++rank;
      }
      a.name = std::string(texcoord ? "texcoord" : "color") + (rank == 0 ? "" : std::to_string(rank));
      a.kind = texcoord ? AttributeKind::kTexCoord : AttributeKind::kColor;
      // Normalized 8- and 16-bit values stay integers (as PLY colours do);
      // any other integer (KHR_mesh_quantization) becomes the float it means.
      if (float_type || !unorm8_16) {
        a.type = AttributeType::kFloat32;
        a.data = asFloats(v);
      } else {
        a.type = typeOf(v.component_type);
        a.data = v.bytes;
      }
      return true;
    }
  }
  a.kind = AttributeKind::kGeneric;
  a.name = semantic;
  // "_NAME" (an application's own attribute) is read as NAME, which the
  // writer turns back into "_NAME" ("_" too, as the "" the writer writes as
  // "_"), unless the primitive has NAME too and NAME reads as itself:
  // "_JOINTS_0" beside JOINTS_0 keeps its name, but "__X" beside "_X"
  // (itself read as "X") reads as "_X": the writer's names for "_X" and "X".
  if (!semantic.empty() && semantic[0] == '_') {
    bool name_reads_as_itself = false;
    for (size_t k = 1; all.count(semantic.substr(k)) != 0; ++k)
      if (k == semantic.size() || semantic[k] != '_') {
        name_reads_as_itself = true;
        break;
      }
    if (!name_reads_as_itself) a.name = semantic.substr(1);
  }
  if (a.name.size() > 255) return (why = "its name is longer than the 255 bytes a wfc attribute name holds"), false;
  if (semantic == "TANGENT") {
    // A direction: read as float32 whatever its quantization, so that a
    // node transform can turn it (see transformTangents).
    if (v.components != 4) return (why = "TANGENT is not VEC4"), false;
    a.type = AttributeType::kFloat32;
    a.data = asFloats(v);
    return true;
  }
  a.type = typeOf(v.component_type);
  a.data = v.bytes;
  return true;
}

bool isIdentity(const Matrix& m) { return m == identity(); }

struct Notes {
  std::vector<MeshNotice> list;
  void add(MeshNoticeKind kind, uint64_t count, const std::string& message) {
    if (count == 0) return;
    for (MeshNotice& n : list)
      if (n.kind == kind) {
        n.count += count;
        n.message += "; " + message;
        return;
      }
    MeshNotice n;
    n.kind = kind;
    n.count = count;
    n.message = message;
    list.push_back(std::move(n));
  }
};

std::string plural(uint64_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

MeshNoticeKind droppedKind(AttributeKind kind) {
  switch (kind) {
    case AttributeKind::kNormal: return MeshNoticeKind::kNormalsDropped;
    case AttributeKind::kTexCoord: return MeshNoticeKind::kTextureCoordinatesDropped;
    case AttributeKind::kColor: return MeshNoticeKind::kColorsDropped;
    case AttributeKind::kGeneric: break;
  }
  return MeshNoticeKind::kPropertiesDropped;
}

Status buildMesh(const tinygltf::Model& model, const AttributeOrder& order, const std::string& name, Mesh& out,
                 std::vector<MeshNotice>& notices) {
  Notes notes;
  // (Files that require another codec's extension are refused before
  // tinygltf reads them: gltf_document.cpp.)

  // The instances: the default scene's (or the first scene's, as three.js
  // does) node trees, else every mesh once without a transform.
  std::vector<Instance> instances;
  std::vector<bool> mesh_used(model.meshes.size(), false);
  uint64_t gpu_instanced = 0;
  auto addMesh = [&](int mesh, int node, const Matrix& m) -> Status {
    if (mesh < 0) return Status::success();
    if (size_t(mesh) >= model.meshes.size())
      return malformed(name, "nodes[" + std::to_string(node) + "].mesh " + std::to_string(mesh) + " does not exist");
    mesh_used[size_t(mesh)] = true;
    for (size_t p = 0; p < model.meshes[size_t(mesh)].primitives.size(); ++p) {
      Instance in;
      in.mesh = mesh;
      in.primitive = int(p);
      in.node = node;
      in.matrix = m;
      in.is_identity = isIdentity(m);
      instances.push_back(in);
    }
    return Status::success();
  };
  if (!model.scenes.empty()) {
    const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (size_t(scene) >= model.scenes.size())
      return malformed(name, "scene " + std::to_string(scene) + " does not exist");
    std::vector<bool> visited(model.nodes.size(), false);
    std::vector<std::pair<int, Matrix>> stack;  // explicit: node chains may be deep
    const std::vector<int>& roots = model.scenes[size_t(scene)].nodes;
    for (auto r = roots.rbegin(); r != roots.rend(); ++r) stack.push_back({*r, identity()});
    while (!stack.empty()) {
      auto [node, parent] = stack.back();
      stack.pop_back();
      if (node < 0 || size_t(node) >= model.nodes.size())
        return malformed(name, "node " + std::to_string(node) + " does not exist");
      if (visited[size_t(node)])
        return malformed(name, "nodes[" + std::to_string(node) +
                                   "] is reached twice from the scene (nodes must form trees, section 3.5.2)");
      visited[size_t(node)] = true;
      const tinygltf::Node& n = model.nodes[size_t(node)];
      if (n.mesh >= 0 && n.extensions.count("EXT_mesh_gpu_instancing")) ++gpu_instanced;
      const Matrix world = multiply(parent, localMatrix(n));
      Status st = addMesh(n.mesh, node, world);
      if (!st.ok()) return st;
      for (auto c = n.children.rbegin(); c != n.children.rend(); ++c) stack.push_back({*c, world});
    }
  } else {
    for (size_t m = 0; m < model.meshes.size(); ++m) {
      Status st = addMesh(int(m), -1, identity());
      if (!st.ok()) return st;
    }
  }

  AccessorReader reader(model, name);
  // Triangle primitives, and what the others are.
  std::vector<Instance> triangles;
  uint64_t line_primitives = 0, point_primitives = 0, targets = 0, target_primitives = 0;
  for (const Instance& in : instances) {
    const tinygltf::Primitive& p = model.meshes[size_t(in.mesh)].primitives[size_t(in.primitive)];
    if (p.extensions.count("KHR_draco_mesh_compression"))
      return Status::failure(Error::kUnsupportedFileFormat,
                             name + ": " + where(in) +
                                 " is Draco-compressed (KHR_draco_mesh_compression), which wfc does not decode: "
                                 "decompress it first (e.g. gltf-transform copy, or draco_decoder)");
    const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
    if (mode > TINYGLTF_MODE_TRIANGLE_FAN)
      return malformed(name, where(in) + ".mode " + std::to_string(mode) + " is no glTF primitive mode");
    if (mode == TINYGLTF_MODE_POINTS) ++point_primitives;
    else if (mode < TINYGLTF_MODE_TRIANGLES) ++line_primitives;
    else triangles.push_back(in);
    if (!p.targets.empty() && mode >= TINYGLTF_MODE_TRIANGLES) {
      targets += p.targets.size();
      ++target_primitives;
    }
  }
  if (triangles.empty() && (line_primitives || point_primitives))
    return malformed(name, "the glTF's scene holds " + plural(line_primitives, "line primitive", "line primitives") +
                               " and " + plural(point_primitives, "point primitive", "point primitives") +
                               " but no triangles, and wfc codes triangle meshes");

  // Each primitive's attributes, converted; the set every one of them has
  // (same name, kind, type and components) is kept.
  struct Converted {
    Values positions;
    std::vector<Candidate> attributes;
  };
  // The merged size, from the accessors' counts, before anything is
  // converted: instancing multiplies a file's vertices, so this is the
  // check that bounds the work.
  {
    uint64_t vertices = 0;
    std::map<std::pair<int, std::map<std::string, int>>, bool> seen;
    for (const Instance& in : triangles) {
      const tinygltf::Primitive& p = model.meshes[size_t(in.mesh)].primitives[size_t(in.primitive)];
      if (in.node >= 0 && !seen.emplace(std::make_pair(in.node, p.attributes), true).second) continue;
      auto pos = p.attributes.find("POSITION");
      if (pos != p.attributes.end() && pos->second >= 0 && size_t(pos->second) < model.accessors.size())
        vertices += model.accessors[size_t(pos->second)].count;
    }
    if (vertices > std::numeric_limits<uint32_t>::max())
      return Status::failure(Error::kUnrepresentable, name + ": the scene draws " + std::to_string(vertices) +
                                                          " vertices, more than a wfc::Mesh holds (2^32 - 1)");
  }
  std::vector<Converted> converted(triangles.size());
  // Primitives drawn by one node from the same accessors share their
  // vertices (a multi-material mesh's primitives usually do).
  std::map<std::pair<int, std::map<std::string, int>>, size_t> shared;
  std::vector<long> same_as(triangles.size(), -1);
  for (size_t t = 0; t < triangles.size(); ++t) {
    const Instance& in = triangles[t];
    const tinygltf::Primitive& p = model.meshes[size_t(in.mesh)].primitives[size_t(in.primitive)];
    auto key = std::make_pair(in.node, p.attributes);
    auto found = shared.find(key);
    if (found != shared.end() && in.node >= 0) {
      same_as[t] = long(found->second);
      continue;
    }
    shared[key] = t;
    auto pos = p.attributes.find("POSITION");
    if (pos == p.attributes.end()) return malformed(name, where(in) + " has no POSITION");
    Status st = reader.read(pos->second, where(in) + " POSITION", converted[t].positions);
    if (!st.ok()) return st;
    if (converted[t].positions.components != 3) return malformed(name, where(in) + " POSITION is not VEC3");
    const bool ordered = size_t(in.mesh) < order.size() && size_t(in.primitive) < order[size_t(in.mesh)].size() &&
                         order[size_t(in.mesh)][size_t(in.primitive)].size() == p.attributes.size();
    std::vector<std::string> semantics;
    if (ordered) semantics = order[size_t(in.mesh)][size_t(in.primitive)];
    else
      for (const auto& entry : p.attributes) semantics.push_back(entry.first);
    for (const std::string& semantic : semantics) {
      if (semantic == "POSITION" || p.attributes.count(semantic) == 0) continue;
      const int accessor = p.attributes.at(semantic);
      Values v;
      st = reader.read(accessor, where(in) + " " + semantic, v);
      if (!st.ok()) return st;
      if (v.count != converted[t].positions.count)
        return malformed(name, where(in) + " " + semantic + " has " + std::to_string(v.count) + " values for " +
                                   std::to_string(converted[t].positions.count) + " positions");
      Candidate c;
      std::string why;
      if (!convertAttribute(semantic, v, p.attributes, c, why)) {
        notes.add(MeshNoticeKind::kPropertiesDropped, v.count,
                  plural(v.count, "value", "values") + " of " + semantic + " (" + where(in) + ") not read: " + why);
        continue;
      }
      // Names are unique in a wfc::Mesh: "_normal" (read as "normal") beside
      // NORMAL keeps its glTF name; a name still taken is dropped.
      auto taken = [&](const std::string& n) {
        for (const Candidate& o : converted[t].attributes)
          if (o.attribute.name == n) return true;
        return false;
      };
      if (taken(c.attribute.name)) c.attribute.name = semantic;
      if (taken(c.attribute.name)) {
        notes.add(MeshNoticeKind::kPropertiesDropped, v.count,
                  plural(v.count, "value", "values") + " of " + semantic + " (" + where(in) +
                      ") not read: another attribute has its name");
        continue;
      }
      converted[t].attributes.push_back(std::move(c));
    }
  }
  // The kept set: each of the first primitive's attributes that every other
  // primitive has alike.
  std::vector<Candidate> kept;
  if (!triangles.empty()) {
    for (const Candidate& c : converted[0].attributes) {
      bool everywhere = true;
      for (size_t t = 1; t < triangles.size() && everywhere; ++t) {
        if (same_as[t] >= 0) continue;
        bool found = false;
        for (const Candidate& o : converted[t].attributes)
          found = found || (o.attribute.name == c.attribute.name && o.attribute.kind == c.attribute.kind &&
                            o.attribute.type == c.attribute.type && o.attribute.components == c.attribute.components);
        everywhere = found;
      }
      if (everywhere) kept.push_back(c);
    }
  }
  auto isKept = [&](const Candidate& c) {
    for (const Candidate& k : kept)
      if (k.attribute.name == c.attribute.name) return true;
    return false;
  };
  for (size_t t = 0; t < triangles.size(); ++t)
    for (const Candidate& c : converted[t].attributes)
      if (!isKept(c)) {
        const uint64_t n = c.attribute.valueCount();
        notes.add(droppedKind(c.attribute.kind), n,
                  plural(n, "value", "values") + " of " + c.semantic + " (" + where(triangles[t]) +
                      ") dropped: not every triangle primitive has it as " + attributeTypeName(c.attribute.type) +
                      " x" + std::to_string(c.attribute.components));
      }

  // The merged mesh.
  Mesh mesh;
  for (const Candidate& k : kept) {
    VertexAttribute a = k.attribute;
    a.data.clear();
    mesh.attributes.push_back(std::move(a));
  }
  // The kept texture and colour sets renumbered without gaps, as the writer
  // numbers them: a set dropped above (TEXCOORD_0 not VEC2, or not alike in
  // every primitive) must not leave "texcoord1" alone, which would be
  // written back as TEXCOORD_0 and read back as "texcoord". (The data below
  // is matched to kept[k] by its own name, so only the mesh's names change.)
  for (AttributeKind kind : {AttributeKind::kTexCoord, AttributeKind::kColor}) {
    const std::string base = kind == AttributeKind::kTexCoord ? "texcoord" : "color";
    std::vector<std::pair<long, size_t>> sets;  // (set number, index in mesh.attributes)
    for (size_t k = 0; k < mesh.attributes.size(); ++k) {
      const VertexAttribute& a = mesh.attributes[k];
      if (a.kind != kind || a.name.compare(0, base.size(), base) != 0) continue;
      const std::string rest = a.name.substr(base.size());
      if (rest.empty()) sets.emplace_back(0, k);
      else if (rest.size() < 6 && rest[0] != '0' && std::all_of(rest.begin(), rest.end(), ::isdigit))
        sets.emplace_back(std::stol(rest), k);
    }
    std::sort(sets.begin(), sets.end());
    // Ranks only go down, so a set's new name is never a later set's; it can
    // only be another attribute's (a generic "texcoord" from "_texcoord"),
    // and then the set keeps its name.
    for (size_t r = 0; r < sets.size(); ++r) {
      const std::string renamed = base + (r == 0 ? "" : std::to_string(r));
      bool taken = false;
      for (size_t k = 0; k < mesh.attributes.size(); ++k)
        taken = taken || (k != sets[r].second && mesh.attributes[k].name == renamed);
      if (!taken) mesh.attributes[sets[r].second].name = renamed;
    }
  }
  std::vector<size_t> base(triangles.size(), 0);
  for (size_t t = 0; t < triangles.size(); ++t) {
    if (same_as[t] >= 0) {
      base[t] = base[size_t(same_as[t])];
      continue;
    }
    const Instance& in = triangles[t];
    const Values& pos = converted[t].positions;
    base[t] = mesh.vertexCount();
    if (pos.count > std::numeric_limits<uint32_t>::max() - mesh.vertexCount())
      return Status::failure(Error::kUnrepresentable, name + ": more than 2^32 - 1 vertices in the merged scene");
    const std::vector<uint8_t> floats = asFloats(pos);
    const size_t first = mesh.positions.size();
    mesh.positions.resize(first + pos.count * 3);
    std::memcpy(mesh.positions.data() + first, floats.data(), floats.size());
    if (!in.is_identity) {
      const Matrix& m = in.matrix;
      for (size_t i = first; i < mesh.positions.size(); i += 3) {
        const double x = mesh.positions[i], y = mesh.positions[i + 1], z = mesh.positions[i + 2];
        for (int r = 0; r < 3; ++r) mesh.positions[i + size_t(r)] = float(m[r] * x + m[4 + r] * y + m[8 + r] * z + m[12 + r]);
      }
    }
    for (size_t i = first; i < mesh.positions.size(); ++i)
      if (!std::isfinite(mesh.positions[i]))
        return invalidMesh(name, where(in) + " POSITION " + std::to_string((i - first) / 3) +
                                     " has a NaN or infinite coordinate" + (in.is_identity ? "" : " (after its node's transform)"));
    for (size_t k = 0; k < kept.size(); ++k) {
      for (const Candidate& c : converted[t].attributes) {
        if (c.attribute.name != kept[k].attribute.name) continue;
        std::vector<uint8_t> data = c.attribute.data;
        const bool direction = c.attribute.kind == AttributeKind::kNormal || c.semantic == "TANGENT";
        if (!in.is_identity && direction) {
          // Normals by the inverse transpose, tangents by the matrix (their
          // handedness flips with a mirroring one); both renormalised, a zero
          // vector left zero.
          const std::array<double, 9> n = cofactors(in.matrix);
          const Matrix& m = in.matrix;
          const bool tangent = c.semantic == "TANGENT";
          const size_t stride = tangent ? 4 : 3;
          for (size_t i = 0; i + stride <= data.size() / 4; i += stride) {
            float v[4];
            std::memcpy(v, data.data() + i * 4, stride * 4);
            double r[3];
            for (int row = 0; row < 3; ++row)
              r[row] = tangent ? m[row] * v[0] + m[4 + row] * v[1] + m[8 + row] * v[2]
                               : n[row] * v[0] + n[3 + row] * v[1] + n[6 + row] * v[2];
            const double length = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
            if (length > 0 && std::isfinite(length))
              for (int row = 0; row < 3; ++row) v[row] = float(r[row] / length);
            if (tangent && determinant3(m) < 0) v[3] = -v[3];
            std::memcpy(data.data() + i * 4, v, stride * 4);
          }
        }
        std::vector<uint8_t>& into = mesh.attributes[k].data;
        into.insert(into.end(), data.begin(), data.end());
      }
    }
  }

  // Faces.
  for (size_t t = 0; t < triangles.size(); ++t) {
    const Instance& in = triangles[t];
    const tinygltf::Primitive& p = model.meshes[size_t(in.mesh)].primitives[size_t(in.primitive)];
    const size_t vertices = converted[same_as[t] >= 0 ? size_t(same_as[t]) : t].positions.count;
    Values idx;
    size_t n = vertices;
    if (p.indices >= 0) {
      Status st = reader.read(p.indices, where(in) + " indices", idx);
      if (!st.ok()) return st;
      if (idx.components != 1 || idx.component_type == TINYGLTF_COMPONENT_TYPE_FLOAT ||
          idx.component_type == TINYGLTF_COMPONENT_TYPE_BYTE || idx.component_type == TINYGLTF_COMPONENT_TYPE_SHORT)
        return malformed(name, where(in) + " indices are not SCALAR unsigned byte, short or int");
      n = idx.count;
    }
    std::vector<uint32_t> corner(n);
    for (size_t i = 0; i < n; ++i) {
      corner[i] = p.indices >= 0 ? idx.index(i) : uint32_t(i);
      if (corner[i] >= vertices)
        return invalidMesh(name, where(in) + " index " + std::to_string(corner[i]) + " (at " + std::to_string(i) +
                                     ") is out of range for " + std::to_string(vertices) + " vertices");
    }
    const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
    const bool flip = !in.is_identity && determinant3(in.matrix) < 0;
    auto face = [&](uint32_t a, uint32_t b, uint32_t c) {
      const uint32_t o = uint32_t(base[t]);
      mesh.triangles.push_back(o + a);
      mesh.triangles.push_back(o + (flip ? c : b));
      mesh.triangles.push_back(o + (flip ? b : c));
    };
    // Section 3.7.2.1's triangle lists, strips and fans.
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      if (n % 3 != 0)
        return malformed(name, where(in) + " has " + std::to_string(n) + " corners, not a multiple of 3 (TRIANGLES)");
      for (size_t i = 0; i + 2 < n; i += 3) face(corner[i], corner[i + 1], corner[i + 2]);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      for (size_t i = 0; i + 2 < n; ++i)
        face(corner[i], corner[i + 1 + i % 2], corner[i + 2 - i % 2]);
    } else {
      for (size_t i = 1; i + 1 < n; ++i) face(corner[i], corner[i + 1], corner[0]);
    }
    if (mesh.triangles.size() / 3 > std::numeric_limits<uint32_t>::max())
      return Status::failure(Error::kUnrepresentable, name + ": more than 2^32 - 1 triangles in the merged scene");
  }

  // Strips and fans of fewer than 3 indices draw nothing: vertices without a
  // face are no triangle mesh (and no glTF that writeMesh could give back).
  if (mesh.triangles.empty() && !mesh.positions.empty())
    return malformed(name, "the glTF's triangle primitives draw no triangle (" +
                               plural(mesh.positions.size() / 3, "vertex", "vertices") +
                               ", no face), and wfc codes triangle meshes");

  // What a wfc::Mesh has no place for.
  if (line_primitives)
    notes.add(MeshNoticeKind::kLinesDropped, line_primitives,
              plural(line_primitives, "line primitive", "line primitives") + " of the scene dropped");
  if (point_primitives)
    notes.add(MeshNoticeKind::kPointsDropped, point_primitives,
              plural(point_primitives, "point primitive", "point primitives") + " of the scene dropped");
  if (targets)
    notes.add(MeshNoticeKind::kMorphTargetsDropped, targets,
              plural(targets, "morph target", "morph targets") + " (on " +
                  plural(target_primitives, "primitive", "primitives") + ") dropped: the base shape is read");
  if (!model.materials.empty())
    notes.add(MeshNoticeKind::kMaterialsDropped, model.materials.size(),
              plural(model.materials.size(), "material", "materials") + " dropped");
  const uint64_t textures = model.textures.size() + model.images.size();
  if (textures)
    notes.add(MeshNoticeKind::kTexturesDropped, textures,
              plural(model.textures.size(), "texture", "textures") + " and " +
                  plural(model.images.size(), "image", "images") + " dropped (texture coordinates are kept)");
  if (!model.skins.empty())
    notes.add(MeshNoticeKind::kSkinsDropped, model.skins.size(),
              plural(model.skins.size(), "skin", "skins") + " dropped (JOINTS_n and WEIGHTS_n are kept as values)");
  if (!model.animations.empty())
    notes.add(MeshNoticeKind::kAnimationsDropped, model.animations.size(),
              plural(model.animations.size(), "animation", "animations") + " dropped");
  if (gpu_instanced)
    notes.add(MeshNoticeKind::kPropertiesDropped, gpu_instanced,
              plural(gpu_instanced, "node's", "nodes'") +
                  " EXT_mesh_gpu_instancing instances not expanded: each such mesh is read once, at its node");
  const uint64_t unused = uint64_t(std::count(mesh_used.begin(), mesh_used.end(), false));
  if (unused)
    notes.add(MeshNoticeKind::kMeshesNotInScene, unused,
              plural(unused, "mesh", "meshes") + " that the scene does not draw not read");
  out = std::move(mesh);
  notices = std::move(notes.list);
  return Status::success();
}

}  // namespace

Status readGltf(const std::string& bytes, bool binary, const std::string& name, const std::string* folder, Mesh& out,
                std::vector<MeshNotice>& notices) {
  gltf::Document doc;
  Status st = gltf::loadDocument(bytes, binary, name, folder, /*wfc_primitives=*/true, doc);
  if (!st.ok()) return st;
  try {
    st = gltf::expandWfcPrimitives(doc.model, name);
    if (!st.ok()) return st;
    return buildMesh(doc.model, doc.order, name, out, notices);
  } catch (const std::bad_alloc&) {
    return malformed(name, "glTF: out of memory while reading it");
  } catch (const std::exception& e) {
    return malformed(name, std::string("glTF: ") + e.what());
  }
}

}  // namespace wfc::detail

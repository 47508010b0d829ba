// A glTF rewritten with its triangle primitives as wfc streams: the
// WFC_mesh_compression extension (format-spec/gltf-extension.md; the rules
// are cited by section number below), wfc/gltf_compression.h says what is
// kept and what is left. The data flow: the document (gltf_document) ->
// which primitives can carry a stream (planPrimitive) -> their meshes,
// encoded -> the JSON rewritten (accessors, the extension objects) -> one
// buffer of the buffer views still named plus the streams -> GLB or .gltf.
#include "wfc/gltf_compression.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "file_errors.h"
#include "wfc/verify.h"
#include "gltf_accessors.h"
#include "gltf_container.h"
#include "gltf_document.h"

namespace wfc {
namespace {

using detail::gltf::AccessorReader;
using detail::gltf::Json;
using detail::gltf::Values;

constexpr const char* kExtension = "WFC_mesh_compression";
constexpr int kUnsignedByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int kUnsignedShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
constexpr int kUnsignedInt = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
constexpr int kTriangles = 4;

int intOf(const Json& o, const char* key, int fallback) {
  auto it = o.find(key);
  return it != o.end() && it->is_number_integer() ? it->get<int>() : fallback;
}

// How often each accessor is named: by primitives (attributes, indices,
// targets), skins and animation samplers. A primitive compresses only
// accessors it alone names (section 3.5).
std::vector<uint32_t> accessorUses(const Json& root) {
  const size_t count = root.contains("accessors") ? root["accessors"].size() : 0;
  std::vector<uint32_t> uses(count, 0);
  auto use = [&](const Json& v) {
    if (v.is_number_unsigned() && v.get<uint64_t>() < count) ++uses[v.get<size_t>()];
  };
  if (root.contains("meshes"))
    for (const Json& mesh : root["meshes"])
      for (const Json& p : mesh["primitives"]) {
        for (const auto& kv : p["attributes"].items()) use(kv.value());
        if (p.contains("indices")) use(p["indices"]);
        if (p.contains("targets"))
          for (const Json& t : p["targets"])
            for (const auto& kv : t.items()) use(kv.value());
      }
  if (root.contains("skins"))
    for (const Json& s : root["skins"])
      if (s.is_object() && s.contains("inverseBindMatrices")) use(s["inverseBindMatrices"]);
  if (root.contains("animations"))
    for (const Json& a : root["animations"])
      if (a.is_object() && a.contains("samplers"))
        for (const Json& s : a["samplers"])
          if (s.is_object()) {
            if (s.contains("input")) use(s["input"]);
            if (s.contains("output")) use(s["output"]);
          }
  return uses;
}

// The wfc attribute of a glTF vertex attribute, its bytes as they are: the
// accessor keeps its componentType (section 3.4), so nothing is converted.
bool streamAttribute(const std::string& semantic, const Values& v, VertexAttribute& out, std::string& why) {
  // (A glTF vertex attribute is never UNSIGNED_INT: that is for indices.)
  if (!detail::gltf::attributeTypeOf(v.component_type, out.type) || out.type == AttributeType::kUint32)
    return (why = semantic + " has componentType " + std::to_string(v.component_type)), false;
  if (semantic.size() > 255) return (why = "an attribute name longer than 255 bytes"), false;
  out.name = semantic;
  out.components = uint32_t(v.components);
  out.data = v.bytes;
  if (semantic == "NORMAL" && out.type == AttributeType::kFloat32 && v.components == 3)
    out.kind = AttributeKind::kNormal;
  else if (semantic.compare(0, 9, "TEXCOORD_") == 0)
    out.kind = AttributeKind::kTexCoord;
  else if (semantic.compare(0, 6, "COLOR_") == 0)
    out.kind = AttributeKind::kColor;
  else
    out.kind = AttributeKind::kGeneric;  // quantized normals too: a wfc normal is float32
  return true;
}

// One primitive that gets a stream.
struct Plan {
  uint32_t mesh = 0, primitive = 0;
  std::vector<uint8_t> stream;
  std::vector<std::pair<std::string, uint32_t>> map;  // semantic -> stream attribute (section 2)
  bool new_indices = false;                           // a non-indexed primitive gets an indices accessor
  int index_type = kUnsignedInt;
  uint64_t triangles = 0, vertices = 0;
  bool float_positions = true;  // false: the POSITION accessor becomes float (section 3.3)
  std::array<double, 3> lo{}, hi{};
  Status verify_failure;  // options.verify: what did not decode as encoded
};

// Whether primitive p of mesh m can carry a stream, and its mesh if so.
// false with why when it stays as it is.
bool planPrimitive(const detail::gltf::Document& doc, const std::vector<uint32_t>& uses, uint32_t m, uint32_t p,
                   const GltfCompressOptions& options, Plan& plan, std::string& why) {
  const Json& prim = doc.root["meshes"][m]["primitives"][p];
  const tinygltf::Primitive& tp = doc.model.meshes[m].primitives[p];
  plan.mesh = m;
  plan.primitive = p;
  const int mode = intOf(prim, "mode", kTriangles);
  if (mode != kTriangles) {
    static const char* const kModes[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP", "TRIANGLES", "TRIANGLE_STRIP",
                                         "TRIANGLE_FAN"};
    return (why = std::string("mode ") + (mode >= 0 && mode <= 6 ? kModes[mode] : std::to_string(mode).c_str()) +
                  ", not TRIANGLES"),
           false;
  }
  if (prim.contains("extensions") && !prim["extensions"].empty()) return (why = "it has extensions of its own"), false;
  const Json& attributes = prim["attributes"];
  if (!attributes.contains("POSITION")) return (why = "no POSITION"), false;
  const Json& accessors = doc.root["accessors"];
  std::vector<int> mine;
  for (const auto& kv : attributes.items()) mine.push_back(kv.value().get<int>());
  if (prim.contains("indices")) mine.push_back(prim["indices"].get<int>());
  for (int a : mine) {
    if (a < 0 || size_t(a) >= uses.size()) return (why = "accessor " + std::to_string(a) + " does not exist"), false;
    if (uses[size_t(a)] != 1) return (why = "accessor " + std::to_string(a) + " is shared (section 3.5)"), false;
    if (accessors[size_t(a)].contains("sparse")) return (why = "a sparse accessor (section 3)"), false;
  }
  const bool has_targets = prim.contains("targets") && !prim["targets"].empty();
  AccessorReader reader(doc.model, "glTF");

  Values positions;
  Status st = reader.read(tp.attributes.at("POSITION"), "POSITION", positions);
  if (!st.ok()) return (why = st.message), false;
  if (positions.components != 3) return (why = "POSITION is not VEC3"), false;
  plan.vertices = positions.count;
  plan.float_positions = positions.component_type == kFloat && !positions.normalized;
  if (!plan.float_positions && options.fallback)
    return (why = "quantized positions: the fallback could not keep them (section 3.3)"), false;
  Mesh mesh;
  mesh.positions.resize(positions.count * 3);
  if (plan.float_positions) {
    std::memcpy(mesh.positions.data(), positions.bytes.data(), positions.bytes.size());
  } else {
    for (size_t i = 0; i < positions.count; ++i)
      for (int c = 0; c < 3; ++c) mesh.positions[3 * i + size_t(c)] = float(positions.value(i, c));
  }
  for (int c = 0; c < 3; ++c) {
    plan.lo[size_t(c)] = std::numeric_limits<double>::infinity();
    plan.hi[size_t(c)] = -std::numeric_limits<double>::infinity();
  }
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    plan.lo[i % 3] = std::min(plan.lo[i % 3], double(mesh.positions[i]));
    plan.hi[i % 3] = std::max(plan.hi[i % 3], double(mesh.positions[i]));
  }

  if (tp.indices >= 0) {
    Values indices;
    st = reader.read(tp.indices, "indices", indices);
    if (!st.ok()) return (why = st.message), false;
    if (indices.components != 1) return (why = "indices are not SCALAR"), false;
    if (options.fallback && indices.component_type == kUnsignedByte)
      return (why = "unsigned byte indices: the fallback could not keep them (section 3.2)"), false;
    mesh.triangles.resize(indices.count);
    for (size_t i = 0; i < indices.count; ++i) {
      mesh.triangles[i] = indices.index(i);
      if (mesh.triangles[i] >= positions.count)
        return (why = "index " + std::to_string(mesh.triangles[i]) + " out of range"), false;
    }
  } else {
    if (options.fallback) return (why = "no indices: the fallback could not say them (section 3.2)"), false;
    if (positions.count > std::numeric_limits<uint32_t>::max()) return (why = "too many vertices"), false;
    mesh.triangles.resize(positions.count);
    for (size_t i = 0; i < positions.count; ++i) mesh.triangles[i] = uint32_t(i);
    plan.new_indices = true;
  }
  if (mesh.triangles.size() % 3 != 0) return (why = "an index count that is not a multiple of 3"), false;
  plan.triangles = mesh.triangles.size() / 3;
  plan.index_type = plan.vertices <= 65536 ? kUnsignedShort : kUnsignedInt;
  if (tp.indices >= 0) {
    const int original = intOf(accessors[size_t(tp.indices)], "componentType", kUnsignedInt);
    // With a fallback the accessor keeps its type; without, the smallest
    // type the extension allows that holds every index (section 3.2).
    if (options.fallback) plan.index_type = original;
  }

  const std::vector<std::string>& order = doc.order[m][p];
  for (const std::string& semantic : order) {
    if (semantic == "POSITION") continue;
    Values values;
    st = reader.read(tp.attributes.at(semantic), semantic, values);
    if (!st.ok()) return (why = st.message), false;
    if (values.count != positions.count)
      return (why = semantic + " has " + std::to_string(values.count) + " values for " +
                    std::to_string(positions.count) + " vertices"),
             false;
    VertexAttribute a;
    if (!streamAttribute(semantic, values, a, why)) return false;
    plan.map.emplace_back(semantic, uint32_t(mesh.attributes.size()));
    mesh.attributes.push_back(std::move(a));
  }

  EncodeOptions encode = options.encode;
  if (has_targets) encode.keep_order = true;  // section 3.6
  st = wfc::encode(mesh, encode, plan.stream);
  if (!st.ok()) return (why = "the encoder refused it: " + st.message), false;
  if (options.verify) {
    Mesh decoded;
    st = wfc::decode(plan.stream.data(), plan.stream.size(), DecodeLimits{}, decoded);
    if (st.ok()) st = verifyDecoded(mesh, encode, decoded);
    if (!st.ok()) {
      plan.verify_failure = Status::failure(st.code, "mesh " + std::to_string(m) + " primitive " + std::to_string(p) +
                                                         ": the stream does not decode to the primitive: " + st.message);
      return false;
    }
  }
  return true;
}

// Calls f(value) on every "bufferView" member anywhere in the JSON whose
// value is an index: accessors, sparse accessors, images, extensions.
template <typename F>
void forEachBufferViewIndex(Json& j, F&& f) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.key() == "bufferView" && it->is_number_unsigned()) f(*it);
      else forEachBufferViewIndex(*it, f);
    }
  } else if (j.is_array()) {
    for (Json& v : j) forEachBufferViewIndex(v, f);
  }
}

void addExtensionName(Json& root, const char* list) {
  Json& names = root[list];
  if (!names.is_array()) names = Json::array();
  for (const Json& n : names)
    if (n == kExtension) return;
  names.push_back(kExtension);
}


}  // namespace

Status compressGltf(const std::string& bytes, bool binary, const std::string& name, const std::string* folder,
                    const GltfCompressOptions& options, std::string& out, GltfCompressReport& report) {
  report = GltfCompressReport{};
  report.input_bytes = bytes.size();
  detail::gltf::Document doc;
  Status st = detail::gltf::loadDocument(bytes, binary, name, folder, /*wfc_primitives=*/false, doc);
  if (!st.ok()) return st;
  try {
    Json& root = doc.root;
    const std::vector<uint32_t> uses = accessorUses(root);

    std::vector<Plan> plans;
    const size_t mesh_count = root.contains("meshes") ? root["meshes"].size() : 0;
    for (uint32_t m = 0; m < mesh_count; ++m) {
      const size_t primitive_count = root["meshes"][m]["primitives"].size();
      for (uint32_t p = 0; p < primitive_count; ++p) {
        GltfPrimitiveReport r;
        r.mesh = m;
        r.primitive = p;
        for (const auto& kv : doc.model.meshes[m].primitives[p].attributes) {
          const tinygltf::Accessor& a = doc.model.accessors[size_t(kv.second)];
          r.accessor_bytes += uint64_t(a.count) * uint64_t(tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType))) *
                              uint64_t(tinygltf::GetNumComponentsInType(uint32_t(a.type)));
        }
        Plan plan;
        r.compressed = planPrimitive(doc, uses, m, p, options, plan, r.why_not);
        if (!plan.verify_failure.ok())
          return Status::failure(plan.verify_failure.code, name + ": " + plan.verify_failure.message);
        r.vertices = plan.vertices;
        r.triangles = plan.triangles;
        if (r.compressed) {
          r.stream_bytes = plan.stream.size();
          plans.push_back(std::move(plan));
        }
        report.primitives.push_back(std::move(r));
      }
    }

    // The accessors of compressed primitives: no data without a fallback
    // (section 3), the stream's index type and count, float positions.
    Json& accessors = root["accessors"];
    for (const Plan& plan : plans) {
      Json& prim = root["meshes"][plan.mesh]["primitives"][plan.primitive];
      if (plan.new_indices) {
        Json indices = Json::object();
        indices["componentType"] = plan.index_type;
        indices["count"] = 3 * plan.triangles;
        indices["type"] = "SCALAR";
        accessors.push_back(std::move(indices));
        prim["indices"] = accessors.size() - 1;
      }
      if (options.fallback) continue;
      std::vector<size_t> mine;
      for (const auto& kv : prim["attributes"].items()) mine.push_back(kv.value().get<size_t>());
      mine.push_back(prim["indices"].get<size_t>());
      for (size_t a : mine) {
        accessors[a].erase("bufferView");
        accessors[a].erase("byteOffset");
      }
      accessors[prim["indices"].get<size_t>()]["componentType"] = plan.index_type;
      if (!plan.float_positions) {
        Json& position = accessors[prim["attributes"]["POSITION"].get<size_t>()];
        position["componentType"] = kFloat;
        position.erase("normalized");
        position["min"] = {plan.lo[0], plan.lo[1], plan.lo[2]};
        position["max"] = {plan.hi[0], plan.hi[1], plan.hi[2]};
      }
    }

    // One buffer: the buffer views still named, each at its old offset
    // modulo 4 (accessor alignment counts from the buffer's start), then
    // the streams.
    const size_t view_count = root.contains("bufferViews") ? root["bufferViews"].size() : 0;
    std::vector<bool> named(view_count, false);
    bool dangling = false;
    forEachBufferViewIndex(root, [&](Json& v) {
      if (v.get<uint64_t>() < view_count) named[v.get<size_t>()] = true;
      else dangling = true;
    });
    if (dangling) return detail::malformed(name, "glTF names a bufferView that does not exist");
    std::string bin;
    std::vector<int64_t> new_index(view_count, -1);
    Json views = Json::array();
    for (size_t i = 0; i < view_count; ++i) {
      if (!named[i]) continue;
      Json view = root["bufferViews"][i];
      const tinygltf::BufferView& tv = doc.model.bufferViews[i];
      if (tv.buffer < 0 || size_t(tv.buffer) >= doc.model.buffers.size())
        return detail::malformed(name, "bufferViews[" + std::to_string(i) + "] names a buffer that does not exist");
      const std::vector<unsigned char>& data = doc.model.buffers[size_t(tv.buffer)].data;
      if (tv.byteOffset > data.size() || data.size() - tv.byteOffset < tv.byteLength)
        return detail::malformed(name, "bufferViews[" + std::to_string(i) + "] runs past the end of its buffer");
      while (bin.size() % 4 != tv.byteOffset % 4) bin.push_back('\0');
      view["buffer"] = 0;
      view["byteOffset"] = bin.size();
      bin.append(reinterpret_cast<const char*>(data.data()) + tv.byteOffset, tv.byteLength);
      new_index[i] = int64_t(views.size());
      views.push_back(std::move(view));
    }
    forEachBufferViewIndex(root, [&](Json& v) { v = new_index[v.get<size_t>()]; });
    for (const Plan& plan : plans) {
      while (bin.size() % 4 != 0) bin.push_back('\0');
      Json view = Json::object();
      view["buffer"] = 0;
      view["byteOffset"] = bin.size();
      view["byteLength"] = plan.stream.size();
      bin.append(reinterpret_cast<const char*>(plan.stream.data()), plan.stream.size());
      Json extension = Json::object();
      extension["bufferView"] = views.size();
      extension["attributes"] = Json::object();
      for (const auto& [semantic, index] : plan.map) extension["attributes"][semantic] = index;
      root["meshes"][plan.mesh]["primitives"][plan.primitive]["extensions"][kExtension] = std::move(extension);
      views.push_back(std::move(view));
    }
    while (bin.size() % 4 != 0) bin.push_back('\0');
    if (views.empty()) root.erase("bufferViews");
    else root["bufferViews"] = std::move(views);
    if (bin.empty()) {
      root.erase("buffers");
    } else {
      Json buffer = Json::object();
      buffer["byteLength"] = bin.size();
      if (!options.binary) buffer["uri"] = "data:application/octet-stream;base64," + detail::base64(bin);
      root["buffers"] = Json::array({std::move(buffer)});
    }
    if (!plans.empty()) {
      addExtensionName(root, "extensionsUsed");
      if (!options.fallback) addExtensionName(root, "extensionsRequired");
    }
    std::string json = root.dump();
    out = options.binary ? detail::glbContainer(std::move(json), std::move(bin)) : json + "\n";
    report.output_bytes = out.size();
    return Status::success();
  } catch (const std::bad_alloc&) {
    return detail::malformed(name, "glTF: out of memory while compressing it");
  } catch (const std::exception& e) {
    return detail::malformed(name, std::string("glTF: ") + e.what());
  }
}

}  // namespace wfc

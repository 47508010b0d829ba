// WFC_mesh_compression primitives read back (gltf_wfc_primitives.h): each
// stream decoded and checked against its primitive's accessors
// (format-spec/gltf-extension.md 3 and 4), then given to those accessors as
// buffer views of a buffer appended to the model. The C++ counterpart of
// web/src/GLTFWfcExtension.js.
#include "gltf_wfc_primitives.h"

#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "file_errors.h"
#include "gltf_accessors.h"

namespace wfc::detail::gltf {
namespace {

constexpr const char* kExtension = "WFC_mesh_compression";

}  // namespace

Status expandWfcPrimitives(tinygltf::Model& model, const std::string& name) {
  std::vector<unsigned char> data;  // the new buffer: every decoded array
  std::set<int> claimed;            // accessors given data (extension 3.5)
  const int buffer = int(model.buffers.size());
  // Gives accessor `index` the bytes as a buffer view of the new buffer.
  auto serve = [&](int index, const void* bytes, size_t size) {
    while (data.size() % 4) data.push_back(0);
    tinygltf::BufferView view;
    view.buffer = buffer;
    view.byteOffset = data.size();
    view.byteLength = size;
    const unsigned char* p = static_cast<const unsigned char*>(bytes);
    data.insert(data.end(), p, p + size);
    model.bufferViews.push_back(view);
    tinygltf::Accessor& a = model.accessors[size_t(index)];
    a.bufferView = int(model.bufferViews.size()) - 1;
    a.byteOffset = 0;
  };
  for (size_t m = 0; m < model.meshes.size(); ++m) {
    for (size_t k = 0; k < model.meshes[m].primitives.size(); ++k) {
      tinygltf::Primitive& p = model.meshes[m].primitives[k];
      auto found = p.extensions.find(kExtension);
      if (found == p.extensions.end()) continue;
      const std::string where =
          "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(k) + "] (" + kExtension + ")";
      auto fail = [&](const std::string& why) { return malformed(name, where + ": " + why); };
      const tinygltf::Value& ext = found->second;
      // (tinygltf drops an empty JSON object: no map is an empty one.)
      const tinygltf::Value& map = ext.IsObject() ? ext.Get("attributes") : ext;
      if (!ext.IsObject() || !ext.Get("bufferView").IsInt() ||
          !(map.IsObject() || map.Type() == tinygltf::NULL_TYPE))
        return fail("needs an integer bufferView and an attributes object");
      if (p.mode >= 0 && p.mode != TINYGLTF_MODE_TRIANGLES) return fail("mode " + std::to_string(p.mode) + ", not TRIANGLES");
      const int view_index = ext.Get("bufferView").GetNumberAsInt();
      if (view_index < 0 || size_t(view_index) >= model.bufferViews.size()) return fail("its bufferView does not exist");
      const tinygltf::BufferView& view = model.bufferViews[size_t(view_index)];
      if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size() ||
          view.byteOffset > model.buffers[size_t(view.buffer)].data.size() ||
          model.buffers[size_t(view.buffer)].data.size() - view.byteOffset < view.byteLength)
        return fail("its bufferView runs past its buffer");
      const unsigned char* stream = model.buffers[size_t(view.buffer)].data.data() + view.byteOffset;
      Mesh mesh;
      Status st = decode(stream, view.byteLength, DecodeLimits{}, mesh);
      if (!st.ok()) return Status::failure(st.code, name + ": " + where + ": " + st.message);
      if (!p.targets.empty()) {
        StreamInfo info;
        if (!readInfo(stream, view.byteLength, info).ok() || !info.keep_order)
          return fail("morph targets, but the stream does not keep the vertex order (extension 3.6)");
      }
      const uint64_t vertices = mesh.vertexCount();
      auto accessorOf = [&](int index, const std::string& what, tinygltf::Accessor*& out) -> Status {
        if (index < 0 || size_t(index) >= model.accessors.size()) return fail(what + ": no such accessor");
        out = &model.accessors[size_t(index)];
        if (out->sparse.isSparse) return fail(what + ": a sparse accessor (extension 3)");
        if (!claimed.insert(index).second) return fail(what + ": accessor " + std::to_string(index) + " is used twice");
        return Status::success();
      };

      tinygltf::Accessor* indices = nullptr;
      st = accessorOf(p.indices, "indices", indices);
      if (!st.ok()) return st;
      if (indices->type != TINYGLTF_TYPE_SCALAR || (indices->componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                                                    indices->componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
        return fail("indices must be SCALAR unsigned short or unsigned int");
      if (indices->count != mesh.triangles.size())
        return fail("indices count " + std::to_string(indices->count) + ", the stream has " +
                    std::to_string(mesh.triangleCount()) + " triangles");
      if (indices->componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
        if (vertices > 65536) return fail("unsigned short indices for " + std::to_string(vertices) + " vertices");
        std::vector<uint16_t> narrow(mesh.triangles.begin(), mesh.triangles.end());
        serve(p.indices, narrow.data(), 2 * narrow.size());
      } else {
        serve(p.indices, mesh.triangles.data(), 4 * mesh.triangles.size());
      }

      auto position = p.attributes.find("POSITION");
      tinygltf::Accessor* pos = nullptr;
      st = accessorOf(position == p.attributes.end() ? -1 : position->second, "POSITION", pos);
      if (!st.ok()) return st;
      if (pos->type != TINYGLTF_TYPE_VEC3 || pos->componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || pos->normalized)
        return fail("POSITION must be VEC3 float");
      if (pos->count != vertices)
        return fail("POSITION count " + std::to_string(pos->count) + ", the stream has " + std::to_string(vertices) +
                    " vertices");
      serve(position->second, mesh.positions.data(), 4 * mesh.positions.size());

      for (const auto& entry : p.attributes)
        if (entry.first != "POSITION" && !(map.IsObject() && map.Has(entry.first)))
          return fail("attribute " + entry.first + " is not in the extension's map");
      std::set<int> used;
      for (const std::string& semantic : map.IsObject() ? map.Keys() : std::vector<std::string>()) {
        auto attribute = p.attributes.find(semantic);
        if (attribute == p.attributes.end()) return fail("the map names " + semantic + ", which the primitive lacks");
        const tinygltf::Value& slot = map.Get(semantic);
        const int a = slot.IsInt() ? slot.GetNumberAsInt() : -1;
        if (a < 0 || size_t(a) >= mesh.attributes.size())
          return fail(semantic + ": stream attribute " + std::to_string(a) + " does not exist");
        if (!used.insert(a).second) return fail("stream attribute " + std::to_string(a) + " is mapped twice");
        const VertexAttribute& values = mesh.attributes[size_t(a)];
        tinygltf::Accessor* accessor = nullptr;
        st = accessorOf(attribute->second, semantic, accessor);
        if (!st.ok()) return st;
        if (componentsOf(accessor->type) != int(values.components) ||
            componentTypeOf(values.type) != accessor->componentType)
          return fail(semantic + ": the accessor's type is not the stream attribute's (" +
                      std::to_string(values.components) + " x " + attributeTypeName(values.type) + ")");
        if (accessor->count != vertices) return fail(semantic + ": count is not the stream's vertex count");
        serve(attribute->second, values.data.data(), values.data.size());
      }
    }
  }
  if (!data.empty()) {
    tinygltf::Buffer decoded;
    decoded.name = kExtension;
    decoded.data = std::move(data);
    model.buffers.push_back(std::move(decoded));
  }
  return Status::success();
}

}  // namespace wfc::detail::gltf

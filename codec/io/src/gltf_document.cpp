// tinygltf's loading of a checked glTF (gltf_document.h).
#include "gltf_document.h"

#include <limits>
#include <string>

#include "file_errors.h"
#include "gltf_container.h"

namespace wfc::detail::gltf {
namespace {

// A file whose meshes another decoder must read first (extensionsRequired),
// said before tinygltf fails on their accessors without data.
Status checkNotRequiredCompressed(const Json& root, const std::string& name, bool wfc_primitives) {
  if (!root.contains("extensionsRequired")) return Status::success();
  for (const Json& n : root["extensionsRequired"]) {
    const std::string ext = n.get<std::string>();
    std::string what;
    if (ext == "KHR_draco_mesh_compression")
      what = "Draco-compressed (KHR_draco_mesh_compression), which wfc does not decode: decompress it first "
             "(e.g. gltf-transform copy, or draco_transcoder's decoder)";
    else if (ext == "EXT_meshopt_compression" || ext == "KHR_meshopt_compression")
      what = "meshoptimizer-compressed (" + ext + "), which wfc does not decode: decompress it first (e.g. gltfpack "
             "-noq, or gltf-transform copy)";
    else if (ext == "WFC_mesh_compression" && !wfc_primitives)
      what = "already wfc-compressed (WFC_mesh_compression)";
    if (!what.empty()) return Status::failure(Error::kUnsupportedFileFormat, name + ": the glTF is " + what);
  }
  return Status::success();
}

// tinygltf 2.7 refuses an indices accessor without a bufferView, which
// glTF allows and WFC_mesh_compression primitives have (no fallback): such
// an accessor is pointed at the primitive's own stream view, which
// gltf_wfc_primitives.cpp then replaces by the decoded indices before
// anything reads it. True when root changed.
bool pointWfcIndicesAtTheirStreams(Json& root) {
  if (!root.contains("meshes") || !root.contains("accessors")) return false;
  bool changed = false;
  for (Json& mesh : root["meshes"])
    for (Json& p : mesh["primitives"]) {
      if (!p.contains("extensions") || !p["extensions"].is_object() || !p["extensions"].contains("WFC_mesh_compression"))
        continue;
      const Json& ext = p["extensions"]["WFC_mesh_compression"];
      if (!ext.is_object() || !ext.contains("bufferView") || !ext["bufferView"].is_number_unsigned()) continue;
      if (!p.contains("indices") || !p["indices"].is_number_unsigned()) continue;
      const size_t index = p["indices"].get<size_t>();
      if (index >= root["accessors"].size()) continue;
      Json& accessor = root["accessors"][index];
      if (accessor.contains("bufferView")) continue;
      accessor["bufferView"] = ext["bufferView"];
      changed = true;
    }
  return changed;
}

}  // namespace

Status loadDocument(const std::string& bytes, bool binary, const std::string& name, const std::string* folder,
                    bool wfc_primitives, Document& doc) {
  try {
    std::string json;
    if (binary) {
      Status st = checkGlb(bytes, name, json);
      if (!st.ok()) return st;
    } else {
      json = bytes;
    }
    if (json.size() > std::numeric_limits<unsigned int>::max()) return malformed(name, "glTF JSON larger than 4 GiB");
    Json& root = doc.root;
    Status st = checkJson(json, name, root, doc.order);
    if (!st.ok()) return st;
    st = checkNotRequiredCompressed(root, name, wfc_primitives);
    if (!st.ok()) return st;
    FileAccess access;
    if (folder) {
      access.allowed = true;
      access.folder = folder->empty() ? "./" : *folder + (folder->back() == '/' ? "" : "/");
    }
    st = checkBufferUris(root, binary, name, access);
    if (!st.ok()) return st;
    std::string embedded;
    if (!binary) {
      // tinygltf's base64 decoder counts in int.
      if (json.size() > size_t(std::numeric_limits<int>::max()))
        return malformed(name, "glTF JSON larger than 2 GiB");
      bool done = false;
      st = embedFirstDataUri(root, name, embedded, done);
      if (!st.ok()) return st;
      binary = done;
    }
    if (wfc_primitives && pointWfcIndicesAtTheirStreams(root)) {
      // The changed JSON is what tinygltf reads.
      if (binary) {
        // The BIN chunk of what tinygltf would have read, under the changed JSON.
        std::string unused, bin;
        st = checkGlb(embedded.empty() ? bytes : embedded, name, unused, &bin);
        if (!st.ok()) return st;
        embedded = glbContainer(root.dump(), std::move(bin));
      } else {
        json = root.dump();
      }
    }
    const std::string& input = embedded.empty() ? bytes : embedded;

    tinygltf::TinyGLTF loader;
    restrictLoader(loader, access);
    tinygltf::Model& model = doc.model;
    std::string err, warn;
    // The base directory tinygltf joins buffer URIs to, without the slash
    // (it adds one).
    const std::string base = !access.allowed      ? std::string()
                             : access.folder == "/" ? access.folder
                                                    : access.folder.substr(0, access.folder.size() - 1);
    const bool ok =
        binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(input.data()),
                                             unsigned(input.size()), base)
               : loader.LoadASCIIFromString(&model, &err, &warn, json.data(), unsigned(json.size()), base);
    if (!ok) {
      while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
      for (char& c : err)
        if (c == '\n') c = ';';
      return malformed(name, "glTF: " + (err.empty() ? std::string("tinygltf refused it") : err));
    }
    return Status::success();
  } catch (const std::bad_alloc&) {
    return malformed(name, "glTF: out of memory while reading it");
  } catch (const std::exception& e) {
    return malformed(name, std::string("glTF: ") + e.what());
  } catch (...) {
    return malformed(name, "glTF: unreadable");
  }
}

}  // namespace wfc::detail::gltf

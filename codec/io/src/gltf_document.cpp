// tinygltf's loading of a checked glTF (gltf_document.h).
#include "gltf_document.h"

#include <limits>
#include <string>

#include "file_errors.h"

namespace wfc::detail::gltf {
namespace {

// A file whose meshes another decoder must read first (extensionsRequired),
// said before tinygltf fails on their accessors without data.
Status checkNotRequiredCompressed(const Json& root, const std::string& name) {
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
    else if (ext == "WFC_mesh_compression")
      what = "wfc-compressed (WFC_mesh_compression): its primitives are wfc streams, which three.js reads with "
             "web/src/GLTFWfcExtension.js; wfc's mesh reader does not read its own extension back yet";
    if (!what.empty()) return Status::failure(Error::kUnsupportedFileFormat, name + ": the glTF is " + what);
  }
  return Status::success();
}

}  // namespace

Status loadDocument(const std::string& bytes, bool binary, const std::string& name, const std::string* folder,
                    Document& doc) {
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
    st = checkNotRequiredCompressed(root, name);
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

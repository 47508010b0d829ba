// tinygltf's loading of a checked glTF (gltf_document.h).
#include "gltf_document.h"

#include <limits>
#include <string>

#include "file_errors.h"

namespace wfc::detail::gltf {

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

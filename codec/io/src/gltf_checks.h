// What tinygltf (gltf_library.h) would trust, checked before it runs
// (gltf_reader.cpp calls these in this order):
//   - the GLB container: tinygltf 2.7 lets a BIN chunk run 8 bytes past
//     the file's end;
//   - the JSON's nesting depth (tinygltf copies "extras" and "extensions"
//     recursively: a deep array would overflow the stack) and the types of
//     the properties the reader uses (tinygltf silently takes a default for
//     an optional property of the wrong type: "byteOffset": "12" would read
//     from offset 0);
//   - buffer URIs: the GLB's BIN chunk, data: URIs, or files in the
//     .gltf's own folder (never "..", an absolute path or another scheme),
//     and only when read from a file: a glTF read from bytes has no folder;
//   - a .gltf's data: URI buffer 0, decoded here (tinygltf's decoder is
//     slow) into the GLB the file is equivalent to.
// And the loader's file and image callbacks: files in the folder only, no
// image decoding.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gltf_library.h"
#include "wfc/wfc.h"

namespace wfc::detail::gltf {

// Ordered: a primitive's attributes are read in the order the file lists
// them (tinygltf keeps them in a std::map, sorted by name).
using Json = nlohmann::ordered_json;

// [mesh][primitive]: the attribute semantics in the file's order.
using AttributeOrder = std::vector<std::vector<std::vector<std::string>>>;

// The GLB container (glTF 2.0 section 4.4), strictly; json gets its JSON
// chunk, and bin, when given, its BIN chunk ("" without one).
Status checkGlb(const std::string& bytes, const std::string& name, std::string& json, std::string* bin = nullptr);

// Parses the JSON (depth-limited) into root and checks the types of what the
// reader uses; order gets each primitive's attribute order.
Status checkJson(const std::string& json, const std::string& name, Json& root, AttributeOrder& order);

struct FileAccess {
  std::string folder;  // with its trailing '/', or "" when read from bytes
  bool allowed = false;
};

// Every buffer URI: a data: URI, or a file the access allows; only a GLB's
// first buffer may have none.
Status checkBufferUris(const Json& root, bool binary, const std::string& name, const FileAccess& access);

// When a .gltf's buffer 0 is a data: URI: glb gets the equivalent GLB
// (that buffer as its BIN chunk) and done is true.
Status embedFirstDataUri(Json& root, const std::string& name, std::string& glb, bool& done);

// The loader opens files through access only (it must outlive the load)
// and decodes no image.
void restrictLoader(tinygltf::TinyGLTF& loader, FileAccess& access);

}  // namespace wfc::detail::gltf

// A glTF 2.0 file (.gltf JSON or .glb binary) checked (gltf_checks.h) and
// parsed by tinygltf, with every buffer's bytes loaded: what the glTF reader
// and the glTF compressor start from.
#pragma once

#include <string>

#include "gltf_checks.h"
#include "gltf_library.h"
#include "wfc/wfc.h"

namespace wfc::detail::gltf {

struct Document {
  Json root;              // the JSON as checked (a .gltf's data: URI buffer 0 without its uri: decoded)
  AttributeOrder order;   // each primitive's attribute semantics in the file's order
  tinygltf::Model model;  // the same, parsed, buffers loaded
};

// Parses bytes (binary: a GLB) into doc. folder: where buffer URIs may name
// files (the .gltf's own folder), or null for bytes alone. Errors:
// kMalformedFile; kUnsupportedFileFormat for a file that requires another
// codec's extension (Draco, meshopt), or wfc's own unless wfc_primitives.
Status loadDocument(const std::string& bytes, bool binary, const std::string& name, const std::string* folder,
                    bool wfc_primitives, Document& doc);

}  // namespace wfc::detail::gltf

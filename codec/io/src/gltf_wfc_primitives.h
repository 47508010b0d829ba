// glTF primitives compressed as wfc streams (WFC_mesh_compression,
// format-spec/gltf-extension.md), read back by wfc's own glTF reader.
#pragma once

#include <string>

#include "gltf_library.h"
#include "wfc/wfc.h"

namespace wfc::detail::gltf {

// Decodes every WFC_mesh_compression primitive of model and gives its
// accessors the decoded arrays (buffer views of a buffer appended to the
// model), so that the reader then reads them as any accessor. Errors: the
// stream's own (corrupt_stream, checksum_mismatch, ...), or kMalformedFile
// where the primitive breaks the extension's rules (3, 4), each naming the
// primitive.
Status expandWfcPrimitives(tinygltf::Model& model, const std::string& name);

}  // namespace wfc::detail::gltf

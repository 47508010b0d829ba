// The two containers of glTF 2.0 bytes, for the writers of glTF
// (gltf_writer.cpp, gltf_compress.cpp): base64 for data: URIs, and the GLB.
#pragma once

#include <string>

namespace wfc::detail {

// RFC 4648 base64 with padding, as data: URIs carry buffers.
std::string base64(const std::string& bytes);

// A GLB (glTF 2.0 section 4.4): the 12-byte header, the JSON chunk padded
// with spaces, the BIN chunk padded with zeros (left out when bin is empty).
std::string glbContainer(std::string json, std::string bin);

}  // namespace wfc::detail

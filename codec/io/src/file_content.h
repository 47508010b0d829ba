// What a file's bytes are, by their signature: for messages that say what a
// file is ("a Draco stream, not a wfc stream") and for refusing bytes that
// are not the format asked for (mesh_file.cpp).
#pragma once

#include <cstddef>
#include <string>

#include "wfc/mesh_io.h"

namespace wfc::detail {

struct FileContent {
  // "a Draco stream", "an OBJ file", "binary data"...; "" when nothing is known.
  std::string description;
  // The description is one of our formats, and which.
  bool is_mesh_format = false;
  MeshFileFormat format = MeshFileFormat::kPly;
  // Byte offset of the first byte no text has (NUL or another control
  // character), within the first kTextProbeBytes; npos when there is none.
  size_t first_binary_byte = std::string::npos;
};

// How far text formats are checked for binary bytes (as git does: a NUL in
// the first 8000 bytes makes a file binary).
constexpr size_t kTextProbeBytes = 8000;

FileContent identifyFileContent(const std::string& bytes);

}  // namespace wfc::detail

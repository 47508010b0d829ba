// Errors of the mesh-file readers: the file's name first, then where and why.
#pragma once

#include <string>

#include "wfc/wfc.h"

namespace wfc::detail {

// A file that cannot be parsed as its format (kMalformedFile).
inline Status malformed(const std::string& name, const std::string& why) {
  return Status::failure(Error::kMalformedFile, name + ": " + why);
}

// A file that parses but breaks the mesh rules (kInvalidMesh).
inline Status invalidMesh(const std::string& name, const std::string& why) {
  return Status::failure(Error::kInvalidMesh, name + ": " + why);
}

}  // namespace wfc::detail

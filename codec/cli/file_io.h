// Whole-file reads and atomic writes for the CLI ("-" is stdin / stdout).
#pragma once

#include <string>

#include "wfc/wfc.h"

namespace wfc {

Status readAll(const std::string& path, std::string& bytes);
// Writes to a temporary file beside path, then renames it over path, so a
// failure never leaves a partial file. "-" writes to stdout.
Status writeAtomically(const std::string& path, const std::string& bytes);
// Whether two paths name one file (the same device and inode: through
// another spelling, a symbolic or a hard link). "-" is no file.
bool sameFile(const std::string& a, const std::string& b);

}  // namespace wfc

// Whole-file reads and atomic writes for the CLI ("-" is stdin / stdout).
#pragma once

#include <string>

#include "wfc/wfc.h"

namespace wfc {

Status readAll(const std::string& path, std::string& bytes);
// Writes to a temporary file beside path, then renames it over path, so a
// failure never leaves a partial file. "-" writes to stdout.
Status writeAtomically(const std::string& path, const std::string& bytes);

}  // namespace wfc

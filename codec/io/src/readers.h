// The readers and writers of each mesh-file format, behind mesh_file.cpp's
// dispatch (wfc/mesh_io.h). name is the file's name in messages.
#pragma once

#include <string>
#include <vector>

#include "wfc/mesh_io.h"
#include "wfc/wfc.h"

namespace wfc::detail {

// STL's fixed sizes (binary): an 80-byte header and a facet count, then
// per facet a normal, three corners and a 2-byte attribute count.
constexpr size_t kStlHeaderBytes = 84;
constexpr size_t kStlFacetBytes = 50;

// notices gets what the reader skipped, dropped or changed (wfc/mesh_io.h).
Status readPly(const std::string& bytes, const std::string& name, Mesh& out, std::vector<MeshNotice>& notices);
Status readObj(const std::string& bytes, const std::string& name, Mesh& out, std::vector<MeshNotice>& notices);
Status readOff(const std::string& bytes, const std::string& name, Mesh& out, std::vector<MeshNotice>& notices);
Status readStl(const std::string& bytes, const std::string& name, Mesh& out, std::vector<MeshNotice>& notices);

// The mesh is valid (mesh_file.cpp checks it first).
void writePly(const Mesh& mesh, std::string& bytes);
void writePlyAscii(const Mesh& mesh, std::string& bytes);
void writeStlAscii(const Mesh& mesh, std::string& bytes);
void writeObj(const Mesh& mesh, std::string& bytes);
void writeOff(const Mesh& mesh, std::string& bytes);
void writeStl(const Mesh& mesh, std::string& bytes);

}  // namespace wfc::detail

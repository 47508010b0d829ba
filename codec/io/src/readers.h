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
// glTF (binary: GLB). folder: where buffer URIs may name files (the .gltf's
// own folder, "" for the current one); null when read from bytes, which
// makes an external buffer an error.
Status readGltf(const std::string& bytes, bool binary, const std::string& name, const std::string* folder, Mesh& out,
                std::vector<MeshNotice>& notices);

// Where a writer puts each attribute of a mesh (wfc/mesh_io.h, writeMesh).
struct AttributePlan {
  std::vector<size_t> written;  // attribute indices, in the mesh's order
  // PLY: each written attribute's property names, one per component.
  std::vector<std::vector<std::string>> ply_names;
  // OBJ and OFF: the attribute of each place the format has, or -1.
  int normal = -1;
  int texcoord = -1;
  int color = -1;
  // glTF: each written attribute's attribute semantic (NORMAL, TEXCOORD_0,
  // COLOR_0, _NAME), in written's order.
  std::vector<std::string> gltf_names;
  // Left out (drop_unrepresentable_attributes), and why.
  std::vector<size_t> dropped;
  std::vector<std::string> dropped_why;
};

// Plans the attributes of a valid mesh: kUnrepresentable for the first one
// format cannot hold (or, for PLY, would read back as another attribute),
// unless drop, which leaves it out.
Status planAttributes(const Mesh& mesh, MeshFileFormat format, bool drop, AttributePlan& plan);

// The mesh is valid (mesh_file.cpp checks it first) and the plan its own.
void writePly(const Mesh& mesh, const AttributePlan& plan, std::string& bytes);
void writePlyAscii(const Mesh& mesh, const AttributePlan& plan, std::string& bytes);
void writeStlAscii(const Mesh& mesh, std::string& bytes);
void writeObj(const Mesh& mesh, const AttributePlan& plan, std::string& bytes);
void writeOff(const Mesh& mesh, const AttributePlan& plan, std::string& bytes);
void writeStl(const Mesh& mesh, std::string& bytes);
// glTF: one mesh, one TRIANGLES primitive; binary a GLB, else a .gltf with
// its buffer in a data: URI.
void writeGltf(const Mesh& mesh, const AttributePlan& plan, bool binary, std::string& bytes);
// Where each attribute goes in glTF (gltf_writer.cpp); planAttributes' rules.
bool planGltf(const Mesh& mesh, const std::vector<bool>& refused, AttributePlan& plan, size_t& culprit,
              std::string& why);

}  // namespace wfc::detail

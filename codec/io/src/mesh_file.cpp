// wfc/mesh_io.h: the format from a path's extension, reading a file's bytes,
// and the dispatch to each format's reader and writer (readers.h).
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

#include <sys/stat.h>

#include "file_content.h"
#include "file_errors.h"
#include "readers.h"
#include "wfc/mesh_io.h"

namespace wfc {
namespace {

Status checkWritable(const Mesh& mesh, MeshFileFormat format) {
  if (mesh.positions.size() % 3 != 0 || mesh.triangles.size() % 3 != 0)
    return Status::failure(Error::kInvalidMesh, "mesh arrays are not multiples of 3");
  if (mesh.vertexCount() > std::numeric_limits<uint32_t>::max() ||
      mesh.triangleCount() > std::numeric_limits<uint32_t>::max())
    return Status::failure(Error::kUnrepresentable, "more than 2^32 - 1 vertices or triangles");
  if (format == MeshFileFormat::kStl && mesh.triangleCount() > (std::numeric_limits<size_t>::max() - 84) / 50)
    return Status::failure(Error::kUnrepresentable, "too many triangles for STL");
  const bool gltf = format == MeshFileFormat::kGltf || format == MeshFileFormat::kGlb;
  if (gltf && mesh.triangleCount() == 0 && mesh.vertexCount() > 0)
    return Status::failure(Error::kUnrepresentable,
                           "a glTF triangle primitive needs triangles: vertices without faces are no glTF mesh");
  if (gltf) {
    // GLB's lengths are 32-bit; a bound over every attribute written.
    uint64_t bytes = 12 * uint64_t(mesh.vertexCount()) + 12 * uint64_t(mesh.triangleCount()) + (uint64_t(1) << 20);
    for (const VertexAttribute& a : mesh.attributes) bytes += 4 * uint64_t(a.data.size());
    if (bytes > std::numeric_limits<uint32_t>::max())
      return Status::failure(Error::kUnrepresentable, "the mesh is too large for glTF's 4 GiB buffer");
  }
  for (size_t i = 0; i < mesh.positions.size(); ++i)
    if (!std::isfinite(mesh.positions[i]))
      return Status::failure(Error::kInvalidMesh,
                             "vertex " + std::to_string(i / 3) + " has a NaN or infinite coordinate");
  for (size_t i = 0; i < mesh.triangles.size(); ++i)
    if (mesh.triangles[i] >= mesh.vertexCount())
      return Status::failure(Error::kInvalidMesh, "triangle " + std::to_string(i / 3) + ": vertex index " +
                                                      std::to_string(mesh.triangles[i]) + " out of range");
  // The rules of wfc.h's VertexAttribute, as encode() checks them.
  for (size_t i = 0; i < mesh.attributes.size(); ++i) {
    const VertexAttribute& a = mesh.attributes[i];
    const std::string which = "attribute " + std::to_string(i) + " ('" + a.name + "')";
    if (uint8_t(a.kind) > uint8_t(AttributeKind::kGeneric) || uint8_t(a.type) > uint8_t(AttributeType::kUint32))
      return Status::failure(Error::kInvalidMesh, which + ": unknown kind or type");
    if (a.components < 1 || a.components > 4)
      return Status::failure(Error::kInvalidMesh,
                             which + ": components must be 1..4, got " + std::to_string(a.components));
    if (a.kind == AttributeKind::kNormal && (a.components != 3 || a.type != AttributeType::kFloat32))
      return Status::failure(Error::kInvalidMesh, which + ": normals are 3 float32 components");
    if (a.data.size() != mesh.vertexCount() * a.components * attributeTypeSize(a.type))
      return Status::failure(Error::kInvalidMesh, which + ": " + std::to_string(a.data.size()) + " bytes for " +
                                                      std::to_string(mesh.vertexCount()) + " vertices");
  }
  return Status::success();
}

const char* formatName(MeshFileFormat format) {
  switch (format) {
    case MeshFileFormat::kPly: return "a PLY";
    case MeshFileFormat::kObj: return "an OBJ";
    case MeshFileFormat::kOff: return "an OFF";
    case MeshFileFormat::kStl: return "an STL";
    case MeshFileFormat::kGltf: return "a glTF (JSON)";
    case MeshFileFormat::kGlb: return "a binary glTF (GLB)";
  }
  return "a mesh";
}

// Bytes that are not the format at all are malformed before any reader
// runs: another format's signature, or binary bytes in a text format (which
// a reader would skip line by line into an empty mesh). A binary STL's free
// 80-byte header is no signature: its size decides (identifyFileContent).
Status checkContentIsFormat(const std::string& bytes, MeshFileFormat format, const std::string& name) {
  const detail::FileContent content = detail::identifyFileContent(bytes);
  if (content.is_mesh_format && content.format == format) return Status::success();
  if (format == MeshFileFormat::kStl && bytes.size() >= detail::kStlHeaderBytes) {
    uint32_t facets = 0;
    std::memcpy(&facets, bytes.data() + 80, 4);
    if (detail::kStlHeaderBytes + uint64_t(facets) * detail::kStlFacetBytes == bytes.size()) return Status::success();
  }
  const bool text_format = format == MeshFileFormat::kObj || format == MeshFileFormat::kOff;
  const bool binary = content.first_binary_byte != std::string::npos;
  std::string binary_at;
  if (binary) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02x", unsigned(static_cast<unsigned char>(bytes[content.first_binary_byte])));
    binary_at = "binary (byte " + std::to_string(content.first_binary_byte) + " is " + hex + ")";
  }
  const std::string not_format = std::string("not ") + formatName(format) + " file: ";
  // The STL and PLY readers tell a damaged file of their own best; text
  // formats hold no binary bytes.
  if (content.description == "binary data") {
    if (!text_format) return Status::success();
    return detail::malformed(name, not_format + "the bytes are " + binary_at + ", and " +
                                       (format == MeshFileFormat::kObj ? "OBJ" : "OFF") + " is a text format");
  }
  if (!content.description.empty()) {
    return detail::malformed(name, not_format + "the bytes are " + content.description +
                                       (binary && text_format ? ", " + binary_at : ""));
  }
  if (binary && text_format) {
    return detail::malformed(name, not_format + "the bytes are " + binary_at + ", and " +
                                       (format == MeshFileFormat::kObj ? "OBJ" : "OFF") + " is a text format");
  }
  return Status::success();
}

}  // namespace

bool meshFileFormatFromPath(const std::string& path, MeshFileFormat& format) {
  size_t slash = path.find_last_of("/\\");
  size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return false;
  std::string extension = path.substr(dot + 1);
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (extension == "ply") format = MeshFileFormat::kPly;
  else if (extension == "obj") format = MeshFileFormat::kObj;
  else if (extension == "off") format = MeshFileFormat::kOff;
  else if (extension == "stl") format = MeshFileFormat::kStl;
  else if (extension == "gltf") format = MeshFileFormat::kGltf;
  else if (extension == "glb") format = MeshFileFormat::kGlb;
  else return false;
  return true;
}

const char* meshNoticeName(MeshNoticeKind kind) {
  switch (kind) {
    case MeshNoticeKind::kUnknownLines: return "unknown_lines";
    case MeshNoticeKind::kSkippedHeaderLines: return "skipped_header_lines";
    case MeshNoticeKind::kNormalsDropped: return "normals_dropped";
    case MeshNoticeKind::kTextureCoordinatesDropped: return "texture_coordinates_dropped";
    case MeshNoticeKind::kColorsDropped: return "colors_dropped";
    case MeshNoticeKind::kPropertiesDropped: return "properties_dropped";
    case MeshNoticeKind::kGroupsDropped: return "groups_dropped";
    case MeshNoticeKind::kMaterialsDropped: return "materials_dropped";
    case MeshNoticeKind::kLinesDropped: return "lines_dropped";
    case MeshNoticeKind::kPointsDropped: return "points_dropped";
    case MeshNoticeKind::kFreeFormDropped: return "free_form_dropped";
    case MeshNoticeKind::kPrecisionNarrowed: return "precision_narrowed";
    case MeshNoticeKind::kAttributePrecisionNarrowed: return "attribute_precision_narrowed";
    case MeshNoticeKind::kMorphTargetsDropped: return "morph_targets_dropped";
    case MeshNoticeKind::kTexturesDropped: return "textures_dropped";
    case MeshNoticeKind::kSkinsDropped: return "skins_dropped";
    case MeshNoticeKind::kAnimationsDropped: return "animations_dropped";
    case MeshNoticeKind::kMeshesNotInScene: return "meshes_not_in_scene";
    case MeshNoticeKind::kVerticesSplit: return "vertices_split";
  }
  return "unknown_notice";
}

namespace {

// folder: where a glTF's buffer URIs may point (readMeshFile's), or null.
Status readMeshFrom(const std::string& bytes, MeshFileFormat format, const std::string& name, const std::string* folder,
                    Mesh& out, std::vector<MeshNotice>& notices) {
  out = Mesh();
  notices.clear();
  if (bytes.empty()) return detail::malformed(name, "empty file");
  Status status = checkContentIsFormat(bytes, format, name);
  if (!status.ok()) return status;
  Mesh mesh;
  switch (format) {
    case MeshFileFormat::kPly: status = detail::readPly(bytes, name, mesh, notices); break;
    case MeshFileFormat::kObj: status = detail::readObj(bytes, name, mesh, notices); break;
    case MeshFileFormat::kOff: status = detail::readOff(bytes, name, mesh, notices); break;
    case MeshFileFormat::kStl: status = detail::readStl(bytes, name, mesh, notices); break;
    case MeshFileFormat::kGltf: status = detail::readGltf(bytes, false, name, folder, mesh, notices); break;
    case MeshFileFormat::kGlb: status = detail::readGltf(bytes, true, name, folder, mesh, notices); break;
  }
  if (status.ok()) out = std::move(mesh);
  else notices.clear();
  return status;
}

}  // namespace

Status readMesh(const std::string& bytes, MeshFileFormat format, const std::string& name, Mesh& out,
                std::vector<MeshNotice>& notices) {
  return readMeshFrom(bytes, format, name, nullptr, out, notices);
}

Status readMesh(const std::string& bytes, MeshFileFormat format, const std::string& name, Mesh& out) {
  std::vector<MeshNotice> notices;
  return readMesh(bytes, format, name, out, notices);
}

Status readMeshFile(const std::string& path, Mesh& out) {
  std::vector<MeshNotice> notices;
  return readMeshFile(path, out, notices);
}

Status readMeshFile(const std::string& path, Mesh& out, std::vector<MeshNotice>& notices) {
  out = Mesh();
  notices.clear();
  MeshFileFormat format;
  if (!meshFileFormatFromPath(path, format))
    return Status::failure(Error::kUnsupportedFileFormat, unsupportedExtensionMessage(path));
  return readMeshFile(path, format, out, notices);
}

Status readMeshFile(const std::string& path, MeshFileFormat format, Mesh& out, std::vector<MeshNotice>& notices) {
  out = Mesh();
  notices.clear();
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) return Status::failure(Error::kIoError, path + ": cannot open: " + std::strerror(errno));
  struct stat info;
  if (fstat(fileno(file), &info) == 0 && S_ISDIR(info.st_mode)) {
    std::fclose(file);
    return Status::failure(Error::kIoError, path + ": is a directory, not a mesh file");
  }
  std::string bytes;
  char buffer[1 << 16];
  size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, file)) > 0) bytes.append(buffer, got);
  bool failed = std::ferror(file) != 0;
  int error = errno;
  std::fclose(file);
  if (failed) return Status::failure(Error::kIoError, path + ": cannot read: " + std::strerror(error));
  const size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  return readMeshFrom(bytes, format, path, &folder, out, notices);
}

Status writeMesh(const Mesh& mesh, MeshFileFormat format, const MeshWriteOptions& options, std::string& bytes,
                 std::vector<MeshNotice>& dropped) {
  bytes.clear();
  dropped.clear();
  Status status = checkWritable(mesh, format);
  if (!status.ok()) return status;
  detail::AttributePlan plan;
  status = detail::planAttributes(mesh, format, options.drop_unrepresentable_attributes, plan);
  if (!status.ok()) return status;
  switch (format) {
    case MeshFileFormat::kPly:
      options.ascii ? detail::writePlyAscii(mesh, plan, bytes) : detail::writePly(mesh, plan, bytes);
      break;
    case MeshFileFormat::kObj: detail::writeObj(mesh, plan, bytes); break;
    case MeshFileFormat::kOff: detail::writeOff(mesh, plan, bytes); break;
    case MeshFileFormat::kStl: options.ascii ? detail::writeStlAscii(mesh, bytes) : detail::writeStl(mesh, bytes); break;
    case MeshFileFormat::kGltf: detail::writeGltf(mesh, plan, false, bytes); break;
    case MeshFileFormat::kGlb: detail::writeGltf(mesh, plan, true, bytes); break;
  }
  // One notice per attribute left out, of the kind a reader would drop it as.
  for (size_t k = 0; k < plan.dropped.size(); ++k) {
    const VertexAttribute& a = mesh.attributes[plan.dropped[k]];
    MeshNotice notice;
    switch (a.kind) {
      case AttributeKind::kNormal: notice.kind = MeshNoticeKind::kNormalsDropped; break;
      case AttributeKind::kTexCoord: notice.kind = MeshNoticeKind::kTextureCoordinatesDropped; break;
      case AttributeKind::kColor: notice.kind = MeshNoticeKind::kColorsDropped; break;
      case AttributeKind::kGeneric: notice.kind = MeshNoticeKind::kPropertiesDropped; break;
    }
    notice.count = mesh.vertexCount();
    notice.message = std::to_string(notice.count) + " values of attribute '" + a.name + "' (" +
                     attributeKindName(a.kind) + " " + attributeTypeName(a.type) + " x" +
                     std::to_string(a.components) + ") not written: " + plan.dropped_why[k];
    dropped.push_back(std::move(notice));
  }
  return Status::success();
}

Status writeMesh(const Mesh& mesh, MeshFileFormat format, const MeshWriteOptions& options, std::string& bytes) {
  std::vector<MeshNotice> dropped;
  return writeMesh(mesh, format, options, bytes, dropped);
}

Status writeMesh(const Mesh& mesh, MeshFileFormat format, std::string& bytes) {
  return writeMesh(mesh, format, MeshWriteOptions{}, bytes);
}

}  // namespace wfc

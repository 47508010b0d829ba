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
  for (size_t i = 0; i < mesh.positions.size(); ++i)
    if (!std::isfinite(mesh.positions[i]))
      return Status::failure(Error::kInvalidMesh,
                             "vertex " + std::to_string(i / 3) + " has a NaN or infinite coordinate");
  for (size_t i = 0; i < mesh.triangles.size(); ++i)
    if (mesh.triangles[i] >= mesh.vertexCount())
      return Status::failure(Error::kInvalidMesh, "triangle " + std::to_string(i / 3) + ": vertex index " +
                                                      std::to_string(mesh.triangles[i]) + " out of range");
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
  else return false;
  return true;
}

Status readMesh(const std::string& bytes, MeshFileFormat format, const std::string& name, Mesh& out) {
  out = Mesh();
  if (bytes.empty()) return detail::malformed(name, "empty file");
  Mesh mesh;
  Status status;
  switch (format) {
    case MeshFileFormat::kPly: status = detail::readPly(bytes, name, mesh); break;
    case MeshFileFormat::kObj: status = detail::readObj(bytes, name, mesh); break;
    case MeshFileFormat::kOff: status = detail::readOff(bytes, name, mesh); break;
    case MeshFileFormat::kStl: status = detail::readStl(bytes, name, mesh); break;
  }
  if (status.ok()) out = std::move(mesh);
  return status;
}

Status readMeshFile(const std::string& path, Mesh& out) {
  out = Mesh();
  MeshFileFormat format;
  if (!meshFileFormatFromPath(path, format))
    return Status::failure(Error::kUnsupportedFileFormat, unsupportedExtensionMessage(path));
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
  return readMesh(bytes, format, path, out);
}

Status writeMesh(const Mesh& mesh, MeshFileFormat format, std::string& bytes) {
  bytes.clear();
  Status status = checkWritable(mesh, format);
  if (!status.ok()) return status;
  switch (format) {
    case MeshFileFormat::kPly: detail::writePly(mesh, bytes); break;
    case MeshFileFormat::kObj: detail::writeObj(mesh, bytes); break;
    case MeshFileFormat::kOff: detail::writeOff(mesh, bytes); break;
    case MeshFileFormat::kStl: detail::writeStl(mesh, bytes); break;
  }
  return Status::success();
}

}  // namespace wfc

// Mesh files in and out: PLY (ASCII and binary, faces as lists or tristrips),
// OBJ, OFF, STL (ASCII and binary), through OpenMesh's readers and writers.
//
// Loading keeps every face the file has, including faces OpenMesh's own mesh
// types would refuse (non-manifold "complex edges"), faces with a repeated
// vertex and duplicate faces, and every vertex, referenced or not.
// Polygons with more than three corners are fan-triangulated (v0, vi, vi+1).
// STL stores no indices: its corners are welded into one vertex exactly when
// their float positions are bitwise equal.
#pragma once

#include <string>

#include "wfc/wfc.h"

namespace wfc {

enum class MeshFileFormat { kPly, kObj, kOff, kStl };

// The format named by a path's extension (case-insensitive), or false.
bool meshFileFormatFromPath(const std::string& path, MeshFileFormat& format);

// Parse mesh bytes of the given format. name is used in error messages.
// Errors: kMalformedFile (broken or lying file), kInvalidMesh (index out of
// range, NaN or infinite coordinate, polygon with fewer than three corners).
Status readMesh(const std::string& bytes, MeshFileFormat format, const std::string& name, Mesh& out);

// Read a mesh file; the format comes from the extension. Errors as readMesh,
// plus kIoError and kUnsupportedFileFormat.
Status readMeshFile(const std::string& path, Mesh& out);

// Serialize a mesh (binary PLY and STL, ASCII OBJ and OFF) into bytes.
Status writeMesh(const Mesh& mesh, MeshFileFormat format, std::string& bytes);

}  // namespace wfc

// Mesh files in and out (the wfc::io library): PLY (ASCII and binary, faces
// as lists or tristrips), OBJ, OFF, STL (ASCII and binary). Readers and
// writers of our own, strict on untrusted input: every count is checked
// against the bytes before anything is allocated.
//
// Loading keeps every face the file has, including non-manifold ones that
// halfedge mesh types refuse, faces with a repeated vertex and duplicate
// faces, and every vertex, referenced or not.
// Polygons with more than three corners are fan-triangulated (v0, vi, vi+1).
// STL stores no indices: its corners are welded into one vertex exactly when
// their float positions are bitwise equal.
#pragma once

#include <string>

#include "wfc/wfc.h"

namespace wfc {

enum class MeshFileFormat { kPly, kObj, kOff, kStl };

// The format named by a path's extension (case-insensitive), or false.
WFC_API bool meshFileFormatFromPath(const std::string& path, MeshFileFormat& format);

// Parse mesh bytes of the given format. name is used in error messages.
// Errors: kMalformedFile (broken or lying file), kInvalidMesh (index out of
// range, NaN or infinite coordinate, polygon with fewer than three corners).
WFC_API Status readMesh(const std::string& bytes, MeshFileFormat format, const std::string& name, Mesh& out);

// Read a mesh file; the format comes from the extension. Errors as readMesh,
// plus kIoError and kUnsupportedFileFormat.
WFC_API Status readMeshFile(const std::string& path, Mesh& out);

// What the first bytes say a file is, when they are a format wfc knows of
// ("a Draco stream", "a binary glTF file", "a PLY file", "a wfc stream"...),
// or "" when they say nothing known. For messages.
WFC_API std::string describeFileContent(const std::string& bytes);

// "<path>: '.gltf' is glTF, which wfc does not read (supported: .ply .obj
// .off .stl)" and the like, for a path meshFileFormatFromPath refuses.
WFC_API std::string unsupportedExtensionMessage(const std::string& path);

// Serialize a mesh (binary PLY and STL, ASCII OBJ and OFF) into bytes. OBJ
// and OFF coordinates are the shortest decimals that read back exactly.
WFC_API Status writeMesh(const Mesh& mesh, MeshFileFormat format, std::string& bytes);

}  // namespace wfc

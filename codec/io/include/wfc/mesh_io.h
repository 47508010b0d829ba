// Mesh files in and out (the wfc::io library): PLY (ASCII and binary, faces
// as lists or tristrips), OBJ, OFF, STL (ASCII and binary), glTF 2.0 (.gltf
// and .glb). Readers and writers of our own, strict on untrusted input:
// every count is checked against the bytes before anything is allocated.
// glTF's JSON and buffers are parsed by tinygltf (never its image
// decoding), with the container, the JSON's depth and types, and every
// accessor, view, buffer and index checked by wfc before use.
//
// Loading keeps every face the file has, including non-manifold ones that
// halfedge mesh types refuse, faces with a repeated vertex and duplicate
// faces, and every vertex, referenced or not.
// Polygons with more than three corners are fan-triangulated (v0, vi, vi+1).
// STL stores no indices: its corners are welded into one vertex exactly when
// their float positions are bitwise equal.
//
// Per-vertex values become Mesh::attributes (wfc.h), named "normal",
// "texcoord" (further sets "texcoord1", ...), "color", and generic values by
// their file's name:
//   PLY  the vertex element's scalar properties (the rules in full:
//        codec/io/src/ply_header.h, plyVertexAttributes): nx ny nz (or
//        normal_x ...) float32 x3; red green blue [alpha] (or r g b [a],
//        diffuse_red ...) of one type, uchar -> uint8, ushort -> uint16,
//        float/double -> float32; u v, s t [p [q]], texture_u texture_v,
//        texture_s texture_t, sN tN float32; every other property generic
//        in its type (double -> float32), NAME_0 NAME_1 ... of one type as
//        one attribute. A set that does not fit (nx ny nz declared int, mixed
//        colour types) is generic per property.
//   OBJ  vn (float32 x3) and vt (float32 x2, x3 when a third value is not
//        0), per vertex. Where the corners of one v name different vt or vn
//        (texture seams, normal creases) the vertex is split, as glTF stores
//        it: each (v, vt, vn) the corners name is a vertex; v keeps its index
//        for the first pair its corners name, every other pair is a vertex
//        after the file's, a copy of v's position and colour (notice
//        kVerticesSplit, so --strict refuses it: the vertex count is not the
//        file's). A corner naming no vt (vn) gives its vertex 0s; a vertex
//        no corner names takes vt/vn i when the file pairs every vertex i
//        with its i-th (or no face names any and the counts are equal), 0s
//        otherwise. "v x y z r g b" (float32 x3) when every v line has it.
//   OFF  NOFF normals, COFF colours (3 or 4 values; uint8 when every value
//        is an integer 0..255, else float32), STOFF texture coordinates,
//        when every vertex has them.
// Non-finite attribute values are kept (the codec stores them as they are).
//
//   glTF one wfc::Mesh of every triangle primitive (TRIANGLES, and
//        TRIANGLE_STRIP and TRIANGLE_FAN as section 3.7.2.1 turns them into
//        triangles, degenerate ones kept) of every mesh the scene draws:
//        the "scene" property's, else the first scene (as three.js does),
//        else every mesh once; a mesh drawn by n nodes is there n times.
//        Node transforms are applied (T * R * S or the matrix, parents
//        first, in double, rounded to float32 once): positions by the
//        matrix, NORMAL by its inverse transpose and TANGENT by the matrix,
//        both renormalised; a mirroring transform reverses the winding so
//        the front face stays in front. Without a transform the floats are
//        the file's, bit for bit. Primitives of one node that share their
//        accessors share their vertices; otherwise each primitive brings
//        its own (no welding). Without indices the vertices are taken in
//        order. Attributes: NORMAL -> "normal" float32 x3; TEXCOORD_0,
//        TEXCOORD_n -> "texcoord", "texcoordN"; COLOR_0, COLOR_n -> "color",
//        "colorN" (VEC3 or VEC4); a float or normalized uint8/uint16
//        texture coordinate or colour keeps its type, any other integer
//        (KHR_mesh_quantization) becomes the float32 it means; TANGENT ->
//        generic "TANGENT" float32 x4; JOINTS_n, WEIGHTS_n and any other
//        name -> generic by that name in the accessor's component type
//        ("_NAME", an application's own, reads as NAME). POSITION of any
//        quantized type becomes float32 (normalized: c / max, clamped at
//        -1). Sparse accessors are applied; an accessor without bufferView
//        is zeros, up to as many elements as the file's buffers have bytes.
//        An attribute is kept when every triangle primitive has it with
//        the same type and components; otherwise it is dropped, named.
//        Buffers: the GLB BIN chunk, data: URIs, or files in the .gltf's
//        own folder (or below) when read by readMeshFile; absolute paths,
//        "..", other URI schemes, and any external file when reading from
//        bytes are kMalformedFile. Primitives compressed as wfc streams
//        (WFC_mesh_compression, what `wfc gltf` writes) are decoded and
//        checked against their accessors (format-spec/gltf-extension.md),
//        a damaged stream being that stream's error. Refused: Draco-
//        compressed primitives (KHR_draco_mesh_compression) and required
//        EXT_meshopt_compression, as kUnsupportedFileFormat saying so; a
//        scene that draws no triangle (only lines or points, or strips and
//        fans of fewer than 3 indices). Lines and points beside triangles,
//        morph targets (the base shape is read), materials, textures and
//        images (never opened), skins, animations, meshes the scene does
//        not draw and EXT_mesh_gpu_instancing instances (not expanded) are
//        notices.
//        Cameras, lights and extras carry no mesh data and are ignored.
//
// Nothing is dropped in silence: what a file holds that a wfc::Mesh has no
// place for (per-face values, vertex lists and other elements, values not every vertex has,
// groups, materials, lines, points), lines a reader skipped, and
// coordinates and attribute values that change when rounded to float32
// come back as MeshNotices, one per kind, with a count, the first line and
// why. Bytes that are not the format at all (binary bytes in a text format,
// another format's signature, a text with no statement of the format) are
// kMalformedFile, never an empty mesh.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "wfc/wfc.h"

namespace wfc {

enum class MeshFileFormat { kPly, kObj, kOff, kStl, kGltf, kGlb };

// The format named by a path's extension (case-insensitive), or false.
WFC_API bool meshFileFormatFromPath(const std::string& path, MeshFileFormat& format);

// What a reader skipped, dropped or changed. The values are stable (the
// names are what the CLI prints): new kinds are appended.
enum class MeshNoticeKind : int {
  kUnknownLines = 0,                // text lines that are no statement of the format, skipped
  kSkippedHeaderLines = 1,          // PLY header lines that are no keyword and that nothing depends on
  kNormalsDropped = 2,              // OBJ vn, PLY nx ny nz, OFF (N)OFF normals, STL facet normals
                                    // more than 5 degrees from their corners' (not given back)
  kTextureCoordinatesDropped = 3,   // OBJ vt, PLY u v s t (and texture_ names), OFF STOFF
  kColorsDropped = 4,               // vertex and face colours (PLY, OFF, OBJ "v x y z r g b"),
                                    // STL attribute words
  kPropertiesDropped = 5,           // any other per-vertex or per-face value, PLY elements of no use
  kGroupsDropped = 6,               // OBJ g, o, s
  kMaterialsDropped = 7,            // OBJ mtllib, usemtl
  kLinesDropped = 8,                // OBJ l
  kPointsDropped = 9,               // OBJ p
  kFreeFormDropped = 10,            // OBJ curves and surfaces (vp, cstype, curv, surf, ...)
  kPrecisionNarrowed = 11,          // coordinates that change when rounded to float32
  kAttributePrecisionNarrowed = 12, // attribute values (normals, colours, ...) that change when
                                    // rounded to float32: PLY doubles, text values
  kMorphTargetsDropped = 13,        // glTF morph targets (the base shape is read)
  kTexturesDropped = 14,            // glTF textures and images
  kSkinsDropped = 15,               // glTF skins (JOINTS_n and WEIGHTS_n are kept as values)
  kAnimationsDropped = 16,          // glTF animations
  kMeshesNotInScene = 17,           // glTF meshes that the scene read does not draw
  kVerticesSplit = 18,              // OBJ vertices added where the corners of one v name different
                                    // vt or vn (texture seams, normal creases): one vertex per
                                    // (v, vt, vn) its corners name, as glTF stores them
};

// Stable lower_snake_case name of a notice kind ("unknown_lines").
WFC_API const char* meshNoticeName(MeshNoticeKind kind);

// One kind of thing a reader skipped, dropped or changed, counted over the
// whole file.
struct MeshNotice {
  MeshNoticeKind kind = MeshNoticeKind::kUnknownLines;
  uint64_t count = 0;         // how many (lines, statements, values or records: message says which)
  uint64_t first_line = 0;    // 1-based line of the first one; 0 where there are no lines (binary data)
  double largest_change = 0;  // k(Attribute)PrecisionNarrowed: the largest absolute change of a value
  // The sentence, without the file's name and starting with the count:
  // "1 line not understood and skipped (first at line 4: 'F 1 2 3')".
  std::string message;
};

// Parse mesh bytes of the given format. name is used in error messages. A
// glTF read from bytes has no folder: its buffers must be in the GLB or in
// data: URIs.
// Errors: kMalformedFile (broken or lying file, or bytes that are not the
// format), kInvalidMesh (index out of range, NaN or infinite coordinate,
// polygon with fewer than three corners). notices (replaced) gets one entry
// per kind, in the order the kinds first occur; the overload without it
// discards them.
WFC_API Status readMesh(const std::string& bytes, MeshFileFormat format, const std::string& name, Mesh& out,
                        std::vector<MeshNotice>& notices);
WFC_API Status readMesh(const std::string& bytes, MeshFileFormat format, const std::string& name, Mesh& out);

// Read a mesh file; the format comes from the extension. Errors as readMesh,
// plus kIoError and kUnsupportedFileFormat.
WFC_API Status readMeshFile(const std::string& path, Mesh& out, std::vector<MeshNotice>& notices);
WFC_API Status readMeshFile(const std::string& path, Mesh& out);
// As above, in the given format whatever the extension.
WFC_API Status readMeshFile(const std::string& path, MeshFileFormat format, Mesh& out,
                            std::vector<MeshNotice>& notices);

// What the first bytes say a file is, when they are a format wfc knows of
// ("a Draco stream", "a binary glTF file", "a PLY file", "a wfc stream",
// "binary data"...), or "" when they say nothing known. For messages.
WFC_API std::string describeFileContent(const std::string& bytes);

// "<path>: '.drc' is a Draco stream, which wfc does not read (supported:
// .ply .obj .off .stl .gltf .glb)" and the like, for a path
// meshFileFormatFromPath refuses.
WFC_API std::string unsupportedExtensionMessage(const std::string& path);

struct MeshWriteOptions {
  // PLY and STL in their ASCII forms (shortest decimals that read back
  // exactly, as OBJ and OFF always are) instead of binary.
  bool ascii = false;
  // Write the mesh without the attributes the format cannot hold, instead
  // of refusing it (kUnrepresentable); the overload with notices lists them.
  bool drop_unrepresentable_attributes = false;
};

// Serialize a mesh (binary PLY and STL, ASCII OBJ and OFF, glTF; ASCII PLY
// and STL with options.ascii) into bytes. Text values are the shortest decimals that
// read back to the same float32 (NaN as "nan", without its payload).
//
// Attributes are written where the format has a place its reader reads
// back as the same attribute, bit for bit:
//   PLY  one normal -> nx ny nz float; one colour (3 or 4 of uint8,
//        uint16, float32) -> red green blue [alpha] uchar/ushort/float;
//        texture coordinate set k (2 to 4 float32) -> s t [p [q]], then
//        s1 t1 ... (as Blender writes them; most PLY readers take s t);
//        generic -> its name, NAME_0 .. NAME_3 for several components, in
//        its type. The names of normal, colour and texture attributes are
//        not stored: they read back as "normal", "color", "texcoord",
//        "texcoord1".
//   OBJ  a normal -> vn, a texture set of 2 or 3 float32 -> vt (one line
//        per vertex, in vertex order, faces "f a/a/a"); a colour of 3
//        components -> "v x y z r g b" (uint8 and uint16 scaled to 0..1, the
//        OBJ convention, so they read back as float32). A texture set of 3
//        whose third values are all 0 reads back with 2.
//   OFF  [ST][C][N]OFF: normal, a colour of 3 or 4 uint8 or float32, one
//        texture set of 2 float32.
//   STL  none.
//   glTF one scene, node, mesh and TRIANGLES primitive (uint16 indices
//        when there are at most 65535 vertices, uint32 otherwise), POSITION
//        with min and max; a normal -> NORMAL (only when every one is a
//        unit vector, within 0.0005, as glTF requires); texture sets of 2
//        float32, uint8 or uint16 -> TEXCOORD_0, _1, ... (integers as
//        normalized); colours of 3 or 4 float32, uint8, uint16 -> COLOR_0,
//        _1, ... (integers normalized; a set whose number would fall to
//        that of a set left out, which its name would then read back as,
//        is left out too); generic values of float32, int8,
//        uint8, int16, uint16 -> "_NAME" (read back as NAME). No float may be
//        NaN or infinite. Every element is padded to 4 bytes (byteStride),
//        as glTF requires; .glb is a GLB, .gltf holds its buffer in a data:
//        URI. A mesh with vertices but no triangles is kUnrepresentable.
//        Khronos' glTF-Validator reports no error and no warning
//        (tests/cli_gltf.sh).
// Any other attribute (generic values in OBJ or OFF, an alpha in OBJ, a
// second normal, colour or (OBJ, OFF) texture set, a PLY name that another
// attribute or reading rule takes, glTF's 32-bit integers, non-unit normals
// and non-finite floats) is kUnrepresentable, naming it (and
// saying when PLY holds it): nothing is lost in silence. With
// options.drop_unrepresentable_attributes it is left out instead, and the
// overload with notices lists each one left out.
WFC_API Status writeMesh(const Mesh& mesh, MeshFileFormat format, const MeshWriteOptions& options, std::string& bytes);
WFC_API Status writeMesh(const Mesh& mesh, MeshFileFormat format, std::string& bytes);
// As above; dropped (replaced) gets one notice per attribute that
// options.drop_unrepresentable_attributes left out.
WFC_API Status writeMesh(const Mesh& mesh, MeshFileFormat format, const MeshWriteOptions& options, std::string& bytes,
                         std::vector<MeshNotice>& dropped);

}  // namespace wfc

// glTF 2.0 files with their triangle primitives compressed as wfc streams:
// the WFC_mesh_compression extension (format-spec/gltf-extension.md), the
// counterpart of what draco_transcoder does with KHR_draco_mesh_compression.
// Part of wfc::io (it needs the glTF parser); the codec library itself stays
// free of file formats.
//
// Every primitive that can carry a wfc stream gets one; the rest of the file
// (nodes, materials, textures, skins, animations, other primitives, unknown
// extensions, extras) is kept as it was, member for member. A primitive is
// left as it was, and the report says why, when it is not TRIANGLES, uses a
// sparse accessor, shares an accessor with another primitive, a morph target,
// a skin or an animation, or when the encoder refuses its mesh (a NaN
// position, say). A primitive with morph targets is encoded with keep-order
// (extension 3.6), so that the targets still fit its vertices.
//
// The output is one GLB (or a .gltf with its buffer as a data: URI), with one
// buffer: the buffer views still used, copied from wherever the input had
// them (the GLB chunk, data: URIs, files beside the .gltf), and the streams.
// External images stay external (their URIs as they were, so the output
// belongs in the input's folder or needs the images beside it).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "wfc/wfc.h"

namespace wfc {

struct GltfCompressOptions {
  EncodeOptions encode;  // for every primitive; keep_order is set where morph targets need it
  // Keep the uncompressed accessors as the extension's fallback (a reader
  // without the extension still reads the file): no bytes saved, the
  // extension is then not in extensionsRequired. Primitives whose fallback
  // could not be what the stream decodes to (quantized positions, no
  // indices) are then left uncompressed.
  bool fallback = false;
  // The output as a GLB; false: a .gltf whose buffer is a data: URI.
  bool binary = true;
  // Decode every stream after encoding it and check it against its
  // primitive (wfc::verifyDecoded); a failure is that check's error.
  bool verify = false;
};

struct GltfPrimitiveReport {
  uint32_t mesh = 0;
  uint32_t primitive = 0;
  bool compressed = false;
  uint64_t vertices = 0;
  uint64_t triangles = 0;
  uint64_t accessor_bytes = 0;  // the bytes its accessors held in the input (packed)
  uint64_t stream_bytes = 0;    // the wfc stream, when compressed
  std::string why_not;          // when not compressed
};

struct GltfCompressReport {
  std::vector<GltfPrimitiveReport> primitives;  // every primitive of every mesh, in file order
  uint64_t input_bytes = 0;
  uint64_t output_bytes = 0;
};

// Compresses the glTF in bytes (binary: a GLB; else .gltf JSON). folder:
// where the .gltf's buffer URIs may name files, or null for bytes alone.
// name is for messages. Errors: kMalformedFile (not glTF, broken glTF),
// kUnsupportedFileFormat (already Draco-, meshopt- or wfc-compressed),
// kInvalidArgument (options). A file without any primitive to compress is
// written anyway (the report says why each was left).
WFC_API Status compressGltf(const std::string& bytes, bool binary, const std::string& name, const std::string* folder,
                            const GltfCompressOptions& options, std::string& out, GltfCompressReport& report);

}  // namespace wfc

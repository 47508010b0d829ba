// tinygltf (Debian's libtinygltf-dev 2.7, one header) as wfc::io uses it:
// the glTF JSON and its buffers only. Images are never decoded (no
// stb_image: a mesh reader has no use for pixels, and image decoders are
// where glTF loaders have had their memory bugs), external images are never
// opened, and tinygltf's own file functions are compiled out: the reader
// gives it file callbacks that open buffers beside the .gltf and nothing
// else (gltf_reader.cpp). gltf_library.cpp compiles the implementation once,
// with these same switches.
#pragma once

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_FS
#include <tiny_gltf.h>

// tinygltf's implementation, compiled once with gltf_library.h's switches
// (its warnings are tinygltf's: this file is built with them off).
// <fstream>: tinygltf 2.7's writer code needs it and includes it only with
// its file functions, which TINYGLTF_NO_FS leaves out.
#include <fstream>
#define TINYGLTF_IMPLEMENTATION
#include "gltf_library.h"

// Writes the demo page's default stream: the codec's built-in mesh (the
// trefoil knot tube of `wfc demo`) encoded with the default options, by this
// tree's encoder, so that the demo always has the current format version.
// web/build.sh compiles it to wasm and runs it in node (NODERAWFS).
#include <cstdio>
#include <vector>

#include "wfc/default_mesh.h"
#include "wfc/wfc.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_demo_stream OUT.wfc\n");
    return 2;
  }
  std::vector<uint8_t> stream;
  wfc::Status st = wfc::encode(wfc::defaultMesh(), wfc::EncodeOptions{}, stream);
  if (!st.ok()) {
    std::fprintf(stderr, "make_demo_stream: %s (%s)\n", st.message.c_str(), wfc::errorName(st.code));
    return 1;
  }
  std::FILE* f = std::fopen(argv[1], "wb");
  if (!f || std::fwrite(stream.data(), 1, stream.size(), f) != stream.size() || std::fclose(f) != 0) {
    std::fprintf(stderr, "make_demo_stream: cannot write %s\n", argv[1]);
    return 1;
  }
  return 0;
}

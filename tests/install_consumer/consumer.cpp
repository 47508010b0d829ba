// Encodes and decodes an octahedron through wfc::wfc alone and checks that
// the decoded mesh is the input (exit 0), else says why (exit 1).
#include <cstdio>
#include <vector>

#include "wfc/verify.h"
#include "wfc/wfc.h"

int main() {
  wfc::Mesh mesh;
  mesh.positions = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
  mesh.triangles = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  std::vector<uint8_t> stream;
  wfc::Status st = wfc::encode(mesh, wfc::EncodeOptions{}, stream);
  if (!st.ok()) return std::fprintf(stderr, "encode: %s\n", st.message.c_str()), 1;
  wfc::Mesh back;
  st = wfc::decode(stream.data(), stream.size(), wfc::DecodeLimits{}, back);
  if (!st.ok()) return std::fprintf(stderr, "decode: %s\n", st.message.c_str()), 1;
  st = wfc::verifyDecoded(mesh, wfc::EncodeOptions{}, back);
  if (!st.ok()) return std::fprintf(stderr, "verify: %s\n", st.message.c_str()), 1;
  std::printf("consumer: %zu triangles in %zu bytes, decoded exactly\n", back.triangleCount(), stream.size());
  return 0;
}

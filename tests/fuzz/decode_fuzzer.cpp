// libFuzzer target: decode arbitrary bytes. The decoder must return an error
// or a mesh that keeps the rules (indices in range, counts as declared).
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "wfc/wfc.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  wfc::DecodeLimits limits;
  // Keep hostile streams from spending the fuzzer's memory budget legally.
  limits.max_vertices = 1 << 20;
  limits.max_triangles = 1 << 21;
  limits.max_edges = 1 << 21;
  limits.max_stream_bytes = 64 << 20;
  wfc::Mesh mesh;
  wfc::Status st = wfc::decode(data, size, limits, mesh);
  if (!st.ok()) {
    if (!mesh.positions.empty() || !mesh.triangles.empty()) std::abort();
    return 0;
  }
  wfc::StreamInfo info;
  if (!wfc::readInfo(data, size, info).ok()) std::abort();
  if (mesh.vertexCount() != info.vertex_count || mesh.triangleCount() != info.triangle_count) std::abort();
  for (uint32_t v : mesh.triangles)
    if (v >= mesh.vertexCount()) std::abort();
  return 0;
}

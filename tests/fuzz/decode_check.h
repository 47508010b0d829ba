// What every decode fuzz target asserts about one input: the decoder returns
// an error and an empty mesh, or a mesh that keeps the rules (counts as the
// header declares, indices in range, finite coordinates), decodes the same way
// twice, and is itself a mesh the encoder carries losslessly. A broken rule
// aborts, which libFuzzer and the replay driver report.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "wfc/verify.h"
#include "wfc/wfc.h"

namespace wfc_fuzz {

// Keep hostile streams from spending the fuzzer's memory budget legally
// (libFuzzer's default -rss_limit_mb is 2048).
inline wfc::DecodeLimits fuzzLimits() {
  wfc::DecodeLimits limits;
  limits.max_vertices = 1 << 20;
  limits.max_triangles = 1 << 21;
  limits.max_edges = 1 << 21;
  limits.max_memory_bytes = uint64_t(512) << 20;
  return limits;
}

// Says which rule broke (and the codec's message, when there is one) before
// aborting, so that a crash report names its cause.
[[noreturn]] inline void fail(const char* rule, const wfc::Status* status = nullptr) {
  std::fprintf(stderr, "decode_check: %s%s%s\n", rule, status ? ": " : "",
               status ? status->message.c_str() : "");
  std::abort();
}

inline void checkDecode(const uint8_t* data, size_t size) {
  wfc::Mesh mesh;
  wfc::Status st = wfc::decode(data, size, fuzzLimits(), mesh);
  if (!st.ok()) {
    if (!mesh.positions.empty() || !mesh.triangles.empty()) std::abort();  // no partial output
    if (st.message.empty()) std::abort();                                // every error says where
    return;
  }
  wfc::StreamInfo info;
  if (!wfc::readInfo(data, size, info).ok()) std::abort();
  if (mesh.vertexCount() != info.vertex_count || mesh.triangleCount() != info.triangle_count) std::abort();
  if (mesh.positions.size() % 3 != 0 || mesh.triangles.size() % 3 != 0) std::abort();
  for (uint32_t v : mesh.triangles)
    if (v >= mesh.vertexCount()) std::abort();
  for (float x : mesh.positions)
    if (!std::isfinite(x)) std::abort();
  wfc::Mesh again;
  if (!wfc::decode(data, size, fuzzLimits(), again).ok() || again.positions != mesh.positions ||
      again.triangles != mesh.triangles)
    std::abort();
  // A decoded mesh is a valid input: lossless + keep-order must give it back
  // exactly. (Small meshes only, to keep executions fast.) The encoder may
  // refuse a graph above its own candidate limit (unrepresentable): a decoded
  // stream can carry edges no face uses, the encoder's edge set cannot.
  if (mesh.triangleCount() > 4096 || mesh.vertexCount() > 4096) return;
  wfc::EncodeOptions options;
  options.lossless_positions = true;
  options.keep_order = true;
  std::vector<uint8_t> stream;
  st = wfc::encode(mesh, options, stream);
  if (st.code == wfc::Error::kUnrepresentable) return;
  if (!st.ok()) fail("the encoder refused a decoded mesh", &st);
  wfc::Mesh back;
  st = wfc::decode(stream.data(), stream.size(), wfc::DecodeLimits{}, back);
  if (!st.ok()) fail("the re-encoded stream does not decode", &st);
  if (back.positions.size() != mesh.positions.size() || back.triangles != mesh.triangles)
    fail("the re-encoded stream decodes to other triangles");
  st = wfc::verifyDecoded(mesh, options, back);
  if (!st.ok()) fail("the re-encoded stream is outside the documented error", &st);
}

}  // namespace wfc_fuzz

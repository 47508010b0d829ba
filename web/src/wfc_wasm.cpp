// The WebAssembly face of the codec: a C ABI over wfc::decode and
// wfc::readInfo for web/src/wfc_api.js, which is the only caller. Nothing here
// decides anything about the format; it moves bytes and counts across the
// JS boundary.
//
// Memory: the caller mallocs the input, wfc_decode returns a heap-allocated
// Decoded that owns the mesh, the caller copies the arrays out (JS owns the
// copies) and frees both with free / wfc_result_free. wfc_heap_bytes() lets the
// tests count what is left allocated between decodes.
#include <emscripten/emscripten.h>
#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <new>
#include <string>

#include "common/default_limits.h"  // codec/src: defaultCandidateLimit
#include "wfc/wfc.h"

namespace {

struct Decoded {
  wfc::Mesh mesh;
  wfc::Status status;
};

// JS numbers are doubles: a limit arrives as one and is exact below 2^53.
// wfc_api.js checks them (numbers >= 0); 0 passes through as the codec's
// relative default for max_work and as "no cap" for max_candidates.
uint64_t toLimit(double v) {
  if (!(v >= 0)) return 0;
  if (v >= 18446744073709551615.0) return UINT64_MAX;
  return uint64_t(v);
}

// The last readInfo error, for wfc_info_message (one decoder is
// single-threaded: a worker has its own instance).
std::string g_info_message;

}  // namespace

extern "C" {

// Decodes size bytes at data under the given limits (DecodeLimits' fields, in
// its order). Never returns null unless the allocation of the result itself
// fails; a decode error is in the result.
EMSCRIPTEN_KEEPALIVE Decoded* wfc_decode(const uint8_t* data, uint32_t size, double max_vertices,
                                         double max_triangles, double max_edges, double max_memory_bytes,
                                         double max_candidates, double max_work) {
  Decoded* r = new (std::nothrow) Decoded;
  if (!r) return nullptr;
  wfc::DecodeLimits limits;
  limits.max_vertices = toLimit(max_vertices);
  limits.max_triangles = toLimit(max_triangles);
  limits.max_edges = toLimit(max_edges);
  limits.max_memory_bytes = toLimit(max_memory_bytes);
  limits.max_work = toLimit(max_work);
  // max_candidates caps the codec's default (4 * edge_count + 1024) instead
  // (common/default_limits.h, the one internal header used here) instead
  // of replacing it, so that the wasm default bounds the heap of a large
  // stream and a small stream keeps the native bound (and the native errors).
  // The edge count comes from the header, checked again by decode.
  const uint64_t cap = toLimit(max_candidates);
  if (cap != 0) {
    wfc::StreamInfo info;
    if (wfc::readInfo(data, size, info).ok())
      limits.max_candidates = std::min(cap, wfc::defaultCandidateLimit(info.edge_count));
    else
      limits.max_candidates = cap;
  }
  r->status = wfc::decode(data, size, limits, r->mesh);
  return r;
}

EMSCRIPTEN_KEEPALIVE int wfc_result_code(const Decoded* r) { return int(r->status.code); }
EMSCRIPTEN_KEEPALIVE const char* wfc_result_message(const Decoded* r) { return r->status.message.c_str(); }
EMSCRIPTEN_KEEPALIVE const float* wfc_result_positions(const Decoded* r) { return r->mesh.positions.data(); }
EMSCRIPTEN_KEEPALIVE uint32_t wfc_result_vertex_count(const Decoded* r) { return uint32_t(r->mesh.vertexCount()); }
EMSCRIPTEN_KEEPALIVE const uint32_t* wfc_result_indices(const Decoded* r) { return r->mesh.triangles.data(); }
EMSCRIPTEN_KEEPALIVE uint32_t wfc_result_triangle_count(const Decoded* r) { return uint32_t(r->mesh.triangleCount()); }
EMSCRIPTEN_KEEPALIVE void wfc_result_free(Decoded* r) { delete r; }

EMSCRIPTEN_KEEPALIVE const char* wfc_error_name(int code) { return wfc::errorName(wfc::Error(code)); }

// readInfo into out[0..kInfoFields): the order is wfc_api.js's infoFields
// (scalars, then stored and raw bytes per stream); returns the error code.
EMSCRIPTEN_KEEPALIVE int wfc_info(const uint8_t* data, uint32_t size, double* out) {
  wfc::StreamInfo info;
  wfc::Status st = wfc::readInfo(data, size, info);
  g_info_message = st.message;
  if (!st.ok()) return int(st.code);
  int k = 0;
  out[k++] = info.format_version;
  out[k++] = info.keep_order;
  out[k++] = info.lossless_positions;
  out[k++] = info.quantization_bits;
  out[k++] = double(int(info.reconstruction));
  out[k++] = double(info.vertex_count);
  out[k++] = double(info.triangle_count);
  out[k++] = double(info.edge_count);
  out[k++] = double(info.correction_count);
  for (float o : info.grid_origin) out[k++] = o;
  out[k++] = info.grid_step;
  out[k++] = double(info.header_bytes);
  out[k++] = double(info.total_bytes);
  for (int s = 0; s < wfc::StreamInfo::kStreamCount; ++s) out[k++] = double(info.stored_bytes[s]);
  for (int s = 0; s < wfc::StreamInfo::kStreamCount; ++s) out[k++] = double(info.raw_bytes[s]);
  return 0;
}

EMSCRIPTEN_KEEPALIVE int wfc_info_stream_count() { return wfc::StreamInfo::kStreamCount; }
EMSCRIPTEN_KEEPALIVE const char* wfc_info_stream_name(int s) { return wfc::StreamInfo{}.stream_names[s]; }
EMSCRIPTEN_KEEPALIVE const char* wfc_info_message() { return g_info_message.c_str(); }

// Bytes malloc has handed out and not had back (dlmalloc's uordblks): the
// leak check compares it before and after many decodes.
EMSCRIPTEN_KEEPALIVE double wfc_heap_bytes() { return double(mallinfo().uordblks); }

}  // extern "C"

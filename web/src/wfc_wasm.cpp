// The WebAssembly face of the codec: a C ABI over wfc::decode and
// wfc::readInfo for web/src/wfc_api.js, which is the only caller. Nothing here
// decides anything about the format; it moves bytes and counts across the
// JS boundary.
//
// Memory: the caller mallocs the input, wfc_decode returns a heap-allocated
// Decoded that owns the mesh (its attributes too), the caller copies the
// arrays out (JS owns the copies) and frees both with free / wfc_result_free;
// wfc_info likewise returns an Info for wfc_info_free. wfc_heap_bytes() lets
// the tests count what is left allocated between calls.
#include <emscripten/emscripten.h>
#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <new>

#include "common/default_limits.h"  // codec/src: defaultCandidateLimit
#include "wfc/wfc.h"

namespace {

struct Decoded {
  wfc::Mesh mesh;
  wfc::Status status;
};

struct Info {
  wfc::StreamInfo info;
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
EMSCRIPTEN_KEEPALIVE uint32_t wfc_result_attribute_count(const Decoded* r) { return uint32_t(r->mesh.attributes.size()); }

// Attribute i (stream order) into out[0..7): kind name, type name (C strings,
// static), components, name and its length (not terminated: a name is free
// text, format-spec 16.2), the values and their bytes. Pointers into r, valid
// until wfc_result_free.
EMSCRIPTEN_KEEPALIVE void wfc_result_attribute(const Decoded* r, uint32_t i, double* out) {
  const wfc::VertexAttribute& a = r->mesh.attributes[i];
  out[0] = double(uintptr_t(wfc::attributeKindName(a.kind)));
  out[1] = double(uintptr_t(wfc::attributeTypeName(a.type)));
  out[2] = a.components;
  out[3] = double(uintptr_t(a.name.data()));
  out[4] = double(a.name.size());
  out[5] = double(uintptr_t(a.data.data()));
  out[6] = double(a.data.size());
}

EMSCRIPTEN_KEEPALIVE void wfc_result_free(Decoded* r) { delete r; }

EMSCRIPTEN_KEEPALIVE const char* wfc_error_name(int code) { return wfc::errorName(wfc::Error(code)); }

// readInfo of size bytes at data. Never returns null unless the allocation of
// the result itself fails; an error is in the result.
EMSCRIPTEN_KEEPALIVE Info* wfc_info(const uint8_t* data, uint32_t size) {
  Info* r = new (std::nothrow) Info;
  if (!r) return nullptr;
  r->status = wfc::readInfo(data, size, r->info);
  return r;
}

EMSCRIPTEN_KEEPALIVE int wfc_info_code(const Info* r) { return int(r->status.code); }
EMSCRIPTEN_KEEPALIVE const char* wfc_info_message(const Info* r) { return r->status.message.c_str(); }

// The header's fields into out: the order is wfc_api.js's (kInfoScalars, then
// the grid, the sizes, stored and raw bytes per stream).
EMSCRIPTEN_KEEPALIVE void wfc_info_fields(const Info* r, double* out) {
  const wfc::StreamInfo& info = r->info;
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
}

EMSCRIPTEN_KEEPALIVE int wfc_info_stream_count() { return wfc::StreamInfo::kStreamCount; }
EMSCRIPTEN_KEEPALIVE const char* wfc_info_stream_name(int s) { return wfc::StreamInfo{}.stream_names[s]; }
EMSCRIPTEN_KEEPALIVE uint32_t wfc_info_attribute_count(const Info* r) { return uint32_t(r->info.attributes.size()); }

// Attribute i's descriptor into out[0..8): kind name, type name, components,
// name and its length (as wfc_result_attribute), coding name, bits, its
// stream's bytes. Pointers valid until wfc_info_free.
EMSCRIPTEN_KEEPALIVE void wfc_info_attribute(const Info* r, uint32_t i, double* out) {
  const wfc::StreamInfo::Attribute& a = r->info.attributes[i];
  out[0] = double(uintptr_t(wfc::attributeKindName(a.kind)));
  out[1] = double(uintptr_t(wfc::attributeTypeName(a.type)));
  out[2] = a.components;
  out[3] = double(uintptr_t(a.name.data()));
  out[4] = double(a.name.size());
  out[5] = double(uintptr_t(a.coding));
  out[6] = a.bits;
  out[7] = double(a.bytes);
}

EMSCRIPTEN_KEEPALIVE void wfc_info_free(Info* r) { delete r; }

// Bytes malloc has handed out and not had back (dlmalloc's uordblks): the
// leak check compares it before and after many decodes.
EMSCRIPTEN_KEEPALIVE double wfc_heap_bytes() { return double(mallinfo().uordblks); }

}  // extern "C"

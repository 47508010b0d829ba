// The malloc family is replaced in the executable; the dynamic linker binds
// every library's malloc calls (libstdc++, Draco, zstd, meshoptimizer,
// OpenMesh) to these, and they forward to glibc's own entry points. This
// counts more than replacing operator new would: zstd allocates its contexts
// with malloc, and they are a large part of an encoder's peak.
#include "memory_tracker.h"

#include <atomic>
#include <cerrno>
#include <cstddef>

#ifndef WFC_BENCH_NO_MEMORY_TRACKING
#include <malloc.h>

extern "C" {
void* __libc_malloc(size_t size);
void __libc_free(void* p);
void* __libc_calloc(size_t count, size_t size);
void* __libc_realloc(void* p, size_t size);
void* __libc_memalign(size_t alignment, size_t size);
void* __libc_valloc(size_t size);
void* __libc_pvalloc(size_t size);
}

namespace {

// Plain globals with relaxed atomics: the benchmark is single-threaded, the
// atomics only keep a stray library thread from corrupting the counts.
std::atomic<int64_t> g_live{0};
std::atomic<int64_t> g_peak{0};
std::atomic<int64_t> g_live_at_reset{0};

inline void counted(void* p) {
  if (!p) return;
  const int64_t n = int64_t(malloc_usable_size(p));
  const int64_t now = g_live.fetch_add(n, std::memory_order_relaxed) + n;
  int64_t peak = g_peak.load(std::memory_order_relaxed);
  while (now > peak && !g_peak.compare_exchange_weak(peak, now, std::memory_order_relaxed)) {
  }
}

inline void uncounted(void* p) {
  if (p) g_live.fetch_sub(int64_t(malloc_usable_size(p)), std::memory_order_relaxed);
}

}  // namespace

extern "C" {

void* malloc(size_t size) {
  void* p = __libc_malloc(size);
  counted(p);
  return p;
}

void free(void* p) {
  uncounted(p);
  __libc_free(p);
}

void* calloc(size_t count, size_t size) {
  void* p = __libc_calloc(count, size);
  counted(p);
  return p;
}

void* realloc(void* p, size_t size) {
  const int64_t old = p ? int64_t(malloc_usable_size(p)) : 0;
  void* q = __libc_realloc(p, size);
  // glibc: realloc(p, 0) frees p and returns null; a failed realloc keeps p.
  if (q || (p && size == 0)) g_live.fetch_sub(old, std::memory_order_relaxed);
  counted(q);
  return q;
}

void* reallocarray(void* p, size_t count, size_t size) {
  if (size != 0 && count > size_t(-1) / size) {
    errno = ENOMEM;
    return nullptr;
  }
  return realloc(p, count * size);
}

void* memalign(size_t alignment, size_t size) {
  void* p = __libc_memalign(alignment, size);
  counted(p);
  return p;
}

void* aligned_alloc(size_t alignment, size_t size) { return memalign(alignment, size); }

int posix_memalign(void** out, size_t alignment, size_t size) {
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = memalign(alignment, size);
  if (!p && size != 0) return ENOMEM;
  *out = p;
  return 0;
}

void* valloc(size_t size) {
  void* p = __libc_valloc(size);
  counted(p);
  return p;
}

void* pvalloc(size_t size) {
  void* p = __libc_pvalloc(size);
  counted(p);
  return p;
}

}  // extern "C"

namespace wfc_bench {

bool memoryTrackingEnabled() { return true; }
int64_t liveHeapBytes() { return g_live.load(std::memory_order_relaxed); }

void resetHeapPeak() {
  const int64_t now = g_live.load(std::memory_order_relaxed);
  g_live_at_reset.store(now, std::memory_order_relaxed);
  g_peak.store(now, std::memory_order_relaxed);
}

int64_t heapPeakSinceReset() {
  return g_peak.load(std::memory_order_relaxed) - g_live_at_reset.load(std::memory_order_relaxed);
}

}  // namespace wfc_bench

#else  // WFC_BENCH_NO_MEMORY_TRACKING

namespace wfc_bench {

bool memoryTrackingEnabled() { return false; }
int64_t liveHeapBytes() { return -1; }
void resetHeapPeak() {}
int64_t heapPeakSinceReset() { return -1; }

}  // namespace wfc_bench

#endif

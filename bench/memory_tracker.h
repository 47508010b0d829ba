// Heap accounting for the benchmark: how many bytes a measured call has live
// at its worst moment, over what was live when the call started.
//
// Counted: every malloc-family allocation in the process (malloc, calloc,
// realloc, memalign, posix_memalign, aligned_alloc, valloc, pvalloc), which
// includes operator new (libstdc++ allocates through malloc) and the zstd
// contexts that wfc, the meshopt peer and the baseline create, in the size
// the allocator hands out (malloc_usable_size). Not counted: stack, static
// data, code, and memory a library maps itself with mmap (none of the codecs
// measured here does).
#pragma once

#include <cstdint>

namespace wfc_bench {

// False when the counter is compiled out (sanitizer builds).
bool memoryTrackingEnabled();

// Bytes currently allocated.
int64_t liveHeapBytes();

// Starts a measurement: the peak becomes the current live count.
void resetHeapPeak();

// The highest live count since resetHeapPeak, minus the live count at that
// reset: the extra heap the measured call needed at its worst moment.
int64_t heapPeakSinceReset();

}  // namespace wfc_bench

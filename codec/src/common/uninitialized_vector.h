// An allocator whose value-less construct() default-initializes: a
// std::vector<uint32_t> built on it and resized is not zeroed first. For the
// decoder's large per-edge and per-candidate arrays that are written in full
// right after they are sized, where zeroing would be one more pass over
// memory that the kernel has just zeroed already.
#pragma once

#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace wfc {

template <class T>
struct DefaultInitAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  DefaultInitAllocator() = default;
  template <class U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}

  template <class U>
  void construct(U* p) noexcept(noexcept(::new (static_cast<void*>(p)) U)) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

// A vector whose resize(n) leaves new elements uninitialized (for trivial T).
template <class T>
using UninitializedVector = std::vector<T, DefaultInitAllocator<T>>;

}  // namespace wfc

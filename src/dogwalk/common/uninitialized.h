// A vector whose resize() leaves new elements of trivial types unwritten:
// for large per-thread buffers that are always written before they are read
// (the frame's chunk pool, the PNG rows, the hull's depth window, EXR's
// half rows and in-memory file), growing them then costs no pass of zeros
// over memory the next frame overwrites anyway; the pages are touched when
// first written, 2 MB at a time for buffers of 4 MB and more.
#pragma once

#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

// Under AddressSanitizer the big buffers stay on malloc, where it checks them.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DOGWALK_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define DOGWALK_ASAN 1
#endif
#if defined(__linux__) && !defined(DOGWALK_ASAN)
#define DOGWALK_HUGE_PAGES 1
#include <sys/mman.h>
#endif

namespace dogwalk {

// An allocator for buffers of megabytes that a thread keeps from frame to
// frame: from 4 MB up each is its own mapping, asked to be backed by 2 MB
// pages (madvise MADV_HUGEPAGE; Linux's transparent huge pages are
// "madvise" on Debian's kernels), so touching it the first time takes one
// page fault per 2 MB instead of one per 4 KB. Under a hypervisor a fault
// costs about a microsecond, which made the first frames of a 4K render
// spend a tenth of their time in faults. Smaller buffers come from malloc.
template <typename T>
struct LargeBufferAllocator {
  using value_type = T;
  static constexpr size_t kLarge = size_t{4} << 20;
  static constexpr size_t kHugePage = size_t{2} << 20;

  LargeBufferAllocator() = default;
  template <typename U>
  LargeBufferAllocator(const LargeBufferAllocator<U>&) noexcept {}

  T* allocate(size_t n) {
    const size_t bytes = n * sizeof(T);
#if defined(DOGWALK_HUGE_PAGES)
    if (bytes >= kLarge) {
      const size_t mapped = (bytes + kHugePage - 1) / kHugePage * kHugePage;
      void* p = ::mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (p == MAP_FAILED) throw std::bad_alloc();
      ::madvise(p, mapped, MADV_HUGEPAGE);  // advice: without it, 4 KB pages
      return static_cast<T*>(p);
    }
#endif
    return std::allocator<T>().allocate(n);
  }
  void deallocate(T* p, size_t n) noexcept {
    const size_t bytes = n * sizeof(T);
#if defined(DOGWALK_HUGE_PAGES)
    if (bytes >= kLarge) {
      ::munmap(p, (bytes + kHugePage - 1) / kHugePage * kHugePage);
      return;
    }
#endif
    std::allocator<T>().deallocate(p, n);
  }
  template <typename U>
  bool operator==(const LargeBufferAllocator<U>&) const noexcept {
    return true;
  }
};

template <typename T, typename Base = std::allocator<T>>
class DefaultInitAllocator : public Base {
  using Traits = std::allocator_traits<Base>;

 public:
  template <typename U>
  struct rebind {
    using other = DefaultInitAllocator<U, typename Traits::template rebind_alloc<U>>;
  };
  using Base::Base;
  // Value-initialisation (what resize(n) asks for) becomes default-initialisation.
  template <typename U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    Traits::construct(static_cast<Base&>(*this), p, std::forward<Args>(args)...);
  }
};

template <typename T>
using UninitializedVector = std::vector<T, DefaultInitAllocator<T, LargeBufferAllocator<T>>>;

}  // namespace dogwalk

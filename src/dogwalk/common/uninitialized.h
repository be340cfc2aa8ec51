// A vector whose resize() leaves new elements of trivial types unwritten:
// for large per-thread buffers that are always written before they are read
// (the frame's chunk pool, the PNG rows), growing them then costs no pass of
// zeros over memory the next frame overwrites anyway; the pages are touched
// when first written.
#pragma once

#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace dogwalk {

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
using UninitializedVector = std::vector<T, DefaultInitAllocator<T>>;

}  // namespace dogwalk

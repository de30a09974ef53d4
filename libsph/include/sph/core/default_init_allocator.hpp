#pragma once
/// @file An allocator whose value construction default-initialises: a std::vector of
/// integers or doubles grown by resize() is left unwritten instead of zero-filled. For
/// scratch buffers that are written right after they grow (the neighbour rows: zero-filling
/// each candidate run before the distance test overwrote it was 5 % of an impact's step).
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace sph {

template <class T, class Base = std::allocator<T>>
class DefaultInitAllocator : public Base {
  using Traits = std::allocator_traits<Base>;

 public:
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U, typename Traits::template rebind_alloc<U>>;
  };
  using Base::Base;
  DefaultInitAllocator() = default;
  template <class U, class B>
  DefaultInitAllocator(const DefaultInitAllocator<U, B>& other) noexcept : Base(other) {}

  /// construct(p) with no arguments default-initialises (no zeroing of trivial types).
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    Traits::construct(static_cast<Base&>(*this), p, std::forward<Args>(args)...);
  }
};

/// A vector whose resize() leaves new elements of trivial type unwritten.
template <class T>
using UninitialisedVector = std::vector<T, DefaultInitAllocator<T>>;

}  // namespace sph

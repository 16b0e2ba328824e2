// Arrays of a million values or more (build half: the timing grid's), on huge pages where the
// system gives them. A fresh 4 KB page costs a fault on first touch; on the virtual machine the
// timing benchmark runs on, the faults of the grid's arrays (about 8 MB each, a few dozen of
// them a build of 10⁴ keys) were 40% of the build's CPU. Allocations of at least kLargeBytes are
// aligned to 2 MB and marked for transparent huge pages (madvise, Linux), one fault per 2 MB;
// smaller ones, and other systems, use operator new.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace flightpath::detail {

template <class T>
struct LargeArrayAllocator {
  using value_type = T;
  static constexpr std::size_t kHugePage = std::size_t{2} << 20;
  static constexpr std::size_t kLargeBytes = std::size_t{4} << 20;

  LargeArrayAllocator() noexcept = default;
  template <class U>
  LargeArrayAllocator(const LargeArrayAllocator<U>&) noexcept {}  // NOLINT: rebinding.

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (bytes >= kLargeBytes) {
      const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
      void* p = std::aligned_alloc(kHugePage, rounded);
      if (!p) throw std::bad_alloc();
      madvise(p, rounded, MADV_HUGEPAGE);  // Advice only: without huge pages, 4 KB ones.
      return static_cast<T*>(p);
    }
#endif
    return static_cast<T*>(::operator new(bytes));
  }
  void deallocate(T* p, std::size_t n) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (n * sizeof(T) >= kLargeBytes) {
      std::free(p);
      return;
    }
#endif
    (void)n;
    ::operator delete(p);
  }
  template <class U>
  bool operator==(const LargeArrayAllocator<U>&) const noexcept {
    return true;
  }
  template <class U>
  bool operator!=(const LargeArrayAllocator<U>&) const noexcept {
    return false;
  }
};

/// A vector of values along the timing grid.
using LargeValues = std::vector<double, LargeArrayAllocator<double>>;

}  // namespace flightpath::detail

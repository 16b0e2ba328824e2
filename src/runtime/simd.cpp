// Run-time choice of the batch loops' instruction set (see lanes.hpp).
#include "flightpath/runtime/simd.hpp"

#include <atomic>

#include "runtime/lanes.hpp"

namespace flightpath {

namespace {

std::atomic<int> g_cap{static_cast<int>(SimdWidth::kAvx512)};

SimdWidth detect() noexcept {
#if FLIGHTPATH_SIMD_DISPATCH
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return SimdWidth::kAvx512;
  if (__builtin_cpu_supports("avx2")) return SimdWidth::kAvx2;
#endif
  return SimdWidth::kBaseline;
}

}  // namespace

SimdWidth simd_width_supported() noexcept {
  static const SimdWidth supported = detect();
  return supported;
}

SimdWidth simd_width() noexcept {
  const int cap = g_cap.load(std::memory_order_relaxed);
  const int have = static_cast<int>(simd_width_supported());
  return static_cast<SimdWidth>(have < cap ? have : cap);
}

SimdWidth set_simd_width_cap(SimdWidth cap) noexcept {
  return static_cast<SimdWidth>(g_cap.exchange(static_cast<int>(cap)));
}

}  // namespace flightpath

// Helpers for the runtime's batch kernels (internal): loops over runs of samples that the
// compiler turns into SIMD lanes. A loop vectorizes only without branches, and a floating-point
// operation (a comparison too) may trap, so the compiler evaluates one only where the source
// does: these take and return values (std::clamp returns a reference) and evaluate every
// comparison unconditionally, so both sides of a choice exist and it becomes a blend.
//
// Each batch kernel is written once, as an always-inline function of plain loops over arrays,
// and compiled three times by FLIGHTPATH_SIMD_VARIANTS: for the baseline (SSE2, two lanes),
// AVX2 (four) and AVX-512 (eight), chosen by simd_width() at each call. The runtime is built with
// -ffp-contract=off (the AVX-512 target includes FMA, which would otherwise fuse a·b + c and
// change the bits) and -fno-math-errno (so std::sqrt is the instruction in every lane; it sets
// no errno and gives the same value), so every width gives the baseline's bits. Functions the
// kernels call without inlining them stay baseline code.
#pragma once

#include "flightpath/runtime/simd.hpp"

// GCC and Clang on x86-64 compile the variants (target attributes, __builtin_cpu_supports).
#if !defined(FLIGHTPATH_SIMD_DISPATCH)
#if defined(__x86_64__) && defined(__GNUC__)
#define FLIGHTPATH_SIMD_DISPATCH 1
#else
#define FLIGHTPATH_SIMD_DISPATCH 0
#endif
#endif

#if FLIGHTPATH_SIMD_DISPATCH
#define FLIGHTPATH_INLINE_KERNEL inline __attribute__((always_inline))
#define FLIGHTPATH_TARGET_AVX2 __attribute__((target("avx2")))
#define FLIGHTPATH_TARGET_AVX512 __attribute__((target("avx512f")))
#else
#define FLIGHTPATH_INLINE_KERNEL inline
#define FLIGHTPATH_TARGET_AVX2
#define FLIGHTPATH_TARGET_AVX512
#endif

/// Defines `void name(Args...)` that runs the kernel `kernel<kLanes>` (an always-inline function
/// template taking the same arguments) compiled for the widest instruction set simd_width()
/// allows: kLanes is that width's doubles a vector (the AVX-512 variant uses 8, AVX2 4, the
/// baseline 1: a single query pays for no lanes it does not use). A kernel may pad a run of
/// samples to a multiple of kLanes so that no sample falls in a scalar remainder loop; the
/// padding lanes compute values nobody reads and change no other lane.
#define FLIGHTPATH_SIMD_VARIANTS(name, kernel)                         \
  template <class... Args>                                             \
  FLIGHTPATH_TARGET_AVX512 void name##_avx512(Args... args) noexcept { \
    kernel<8>(args...);                                                \
  }                                                                    \
  template <class... Args>                                             \
  FLIGHTPATH_TARGET_AVX2 void name##_avx2(Args... args) noexcept {     \
    kernel<4>(args...);                                                \
  }                                                                    \
  template <class... Args>                                             \
  void name(Args... args) noexcept {                                   \
    switch (::flightpath::simd_width()) {                              \
      case ::flightpath::SimdWidth::kAvx512:                           \
        return name##_avx512(args...);                                 \
      case ::flightpath::SimdWidth::kAvx2:                             \
        return name##_avx2(args...);                                   \
      case ::flightpath::SimdWidth::kBaseline:                         \
        break;                                                         \
    }                                                                  \
    kernel<1>(args...);                                                \
  }

namespace flightpath::detail {

/// std::clamp(x, lo, hi) by value: the same result for every x, NaN included.
constexpr double clamp_value(double x, double lo, double hi) noexcept {
  const bool below = x < lo, above = hi < x;
  const double upper = above ? hi : x;
  return below ? lo : upper;
}

/// m rounded up to a multiple of lanes (a power of two).
constexpr int padded(int m, int lanes) noexcept { return (m + lanes - 1) & ~(lanes - 1); }

/// std::max(0.0, x) by value: the same result for every x.
constexpr double max_zero(double x) noexcept { return 0.0 < x ? x : 0.0; }

}  // namespace flightpath::detail

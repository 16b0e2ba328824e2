// The SIMD width of the runtime's batch loops (runtime). The library is built for baseline
// x86-64; its batch loops (the trajectory job's stages) are also compiled for AVX2 and AVX-512
// and the widest the processor has is chosen at run time. Every width computes the same
// operations in the same order without fused multiply-adds, so the results are the same bits
// at every width; the cap exists so tests (and anyone comparing builds) can run them all.
#pragma once

namespace flightpath {

/// An instruction set the batch loops are compiled for, narrowest first.
enum class SimdWidth : int { kBaseline = 0, kAvx2 = 1, kAvx512 = 2 };

/// The width the batch loops run at: the widest the processor supports, at most the cap.
SimdWidth simd_width() noexcept;
/// The widest the processor supports (kBaseline off x86-64 or with another compiler).
SimdWidth simd_width_supported() noexcept;
/// Caps simd_width() at `cap` for the whole process (kAvx512, the default, means no cap);
/// returns the previous cap. Safe to call from any thread; a batch already running keeps the
/// width it started with, which changes no result.
SimdWidth set_simd_width_cap(SimdWidth cap) noexcept;

}  // namespace flightpath

// Helpers for the runtime's batch kernels (internal): loops over runs of samples that the
// compiler turns into SIMD lanes. A loop vectorizes only without branches, and a floating-point
// operation (a comparison too) may trap, so the compiler evaluates one only where the source
// does: these take and return values (std::clamp returns a reference) and evaluate every
// comparison unconditionally, so both sides of a choice exist and it becomes a blend.
#pragma once

namespace flightpath::detail {

/// std::clamp(x, lo, hi) by value: the same result for every x, NaN included.
constexpr double clamp_value(double x, double lo, double hi) noexcept {
  const bool below = x < lo, above = hi < x;
  const double upper = above ? hi : x;
  return below ? lo : upper;
}

/// std::max(0.0, x) by value: the same result for every x.
constexpr double max_zero(double x) noexcept { return 0.0 < x ? x : 0.0; }

}  // namespace flightpath::detail

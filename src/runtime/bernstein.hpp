// Evaluation of Bernstein sums in O(n) (internal, evaluate half), shared by curves and surfaces.
// de Casteljau costs n(n+1)/2 steps, 32 640 at degree 255; this form costs n.
#pragma once

#include <array>
#include <cstddef>

#include "flightpath/runtime/bezier_curve.hpp"

namespace flightpath {
namespace detail {

/// Every C(n, k), 0 ≤ k ≤ n ≤ kMaxBezierDegree, row after row, each the double nearest the exact
/// binomial: built in long double by C(n,k) = C(n,k-1)·(n-k+1)/k, whose 64-bit mantissa keeps the
/// rounding of 255 steps far below a double's half ulp. Held in static storage (no allocation).
struct BinomialTable {
  static constexpr size_t kSize =
      static_cast<size_t>(kMaxBezierDegree + 1) * (kMaxBezierDegree + 2) / 2;
  std::array<double, kSize> values{};
  BinomialTable() {
    size_t at = 0;
    for (int n = 0; n <= kMaxBezierDegree; ++n) {
      long double c = 1.0L;
      for (int k = 0; k <= n; ++k) {
        if (k > 0) c = c * (n - k + 1) / k;
        values[at++] = static_cast<double>(c);
      }
    }
  }
};

/// Row n of Pascal's triangle, C(n, 0..n), 0 ≤ n ≤ kMaxBezierDegree. Thread-safe (built once).
/// Does not allocate.
inline const double* binomial_row(int n) noexcept {
  static const BinomialTable table;
  return table.values.data() + static_cast<size_t>(n) * static_cast<size_t>(n + 1) / 2;
}

/// Σ_k C(n,k) u^k (1-u)^(n-k) q(k), k = 0..n, for u ∈ [0, 1]: the Horner-like scheme of Schumaker
/// and Volk (1986), with the powers of (1 - u) applied as running factors so that nothing
/// overflows or divides by 1 - u. Every weight is positive, so the rounding error is a few ulps
/// of max |q| times n, as for de Casteljau (the tests compare the two at degree 255). Mirrored
/// above u = 1/2 so that the running power stays the smaller of u and 1 - u.
template <class T, class Q>
T bernstein_sum(int n, double u, const Q& q) noexcept {
  if (n == 0) return q(0);
  const double* binom = binomial_row(n);
  const bool mirror = u > 0.5;
  const double a = mirror ? 1.0 - u : u;  // The running power's base, ≤ 1/2.
  const double b = mirror ? u : 1.0 - u;
  const auto at = [&](int k) -> T { return q(mirror ? n - k : k); };
  double power = 1.0;
  T acc = at(0) * b;
  for (int k = 1; k < n; ++k) {
    power *= a;
    acc = (acc + (power * binom[k]) * at(k)) * b;
  }
  return acc + (power * a) * at(n);
}

}  // namespace detail
}  // namespace flightpath

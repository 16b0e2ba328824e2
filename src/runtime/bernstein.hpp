// Evaluation of Bernstein sums in O(n) (internal, evaluate half), shared by curves and surfaces.
// de Casteljau costs n(n+1)/2 steps, 32 640 at degree 255; this form costs n.
#pragma once

#include <vector>

#include "flightpath/runtime/bezier_curve.hpp"

namespace flightpath {
namespace detail {

/// Row n of Pascal's triangle, C(n, 0..n), 0 ≤ n ≤ kMaxBezierDegree, each the double nearest the
/// exact binomial (built in long double, whose 64-bit mantissa keeps the sums exact to well below
/// a double's rounding). Thread-safe (built once).
inline const double* binomial_row(int n) noexcept {
  static const std::vector<double> table = [] {
    std::vector<double> t;
    t.reserve(static_cast<size_t>(kMaxBezierDegree + 1) * (kMaxBezierDegree + 2) / 2);
    std::vector<long double> row(1, 1.0L), next;
    for (int m = 0; m <= kMaxBezierDegree; ++m) {
      for (long double v : row) t.push_back(static_cast<double>(v));
      next.assign(row.size() + 1, 1.0L);
      for (size_t k = 1; k < row.size(); ++k) next[k] = row[k - 1] + row[k];
      row.swap(next);
    }
    return t;
  }();
  return table.data() + static_cast<size_t>(n) * static_cast<size_t>(n + 1) / 2;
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

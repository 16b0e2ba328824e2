// The small numerics every layer shares, each written once: Horner's rule, the cubic Hermite
// basis, Steffen's monotone slopes and a Newton iteration kept inside a bisection bracket.
// Header-only and std-only, so runtime, build and io may all use them.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace flightpath::detail {

/// Σ c[k] x^k for k < n, by Horner's rule.
template <class Coefficients>
inline double horner(const Coefficients& c, std::size_t n, double x) noexcept {
  double r = c[n - 1];
  for (std::size_t k = n - 1; k-- > 0;) r = r * x + c[k];
  return r;
}

/// d/dx Σ c[k] x^k for k < n.
template <class Coefficients>
inline double horner_derivative(const Coefficients& c, std::size_t n, double x) noexcept {
  if (n < 2) return 0.0;
  double r = static_cast<double>(n - 1) * c[n - 1];
  for (std::size_t k = n - 1; k-- > 1;) r = r * x + static_cast<double>(k) * c[k];
  return r;
}

/// The cubic Hermite interpolant on an interval of width h at fraction f ∈ [0, 1], from the end
/// values y0, y1 and end slopes m0, m1 (per unit of the interval's own variable).
inline double hermite(double y0, double y1, double m0, double m1, double h, double f) noexcept {
  const double g = 1.0 - f;
  return (1 + 2 * f) * g * g * y0 + f * g * g * h * m0 + f * f * (3 - 2 * f) * y1 +
         f * f * (f - 1) * h * m1;
}

/// Its derivative with respect to the interval's variable.
inline double hermite_derivative(double y0, double y1, double m0, double m1, double h,
                                 double f) noexcept {
  return (6 * f * (f - 1) * (y0 - y1) / h) + (1 - f) * (1 - 3 * f) * m0 + f * (3 * f - 2) * m1;
}

/// Steffen's slope (1990, eq. 11) at a node between intervals of widths h0, h1 > 0 with secants
/// d0, d1: (sign d0 + sign d1)·min(|d0|, |d1|, |p|/2), p the parabola's slope through the three
/// points. The interpolant is monotone between monotone data and has no overshoot; the slope
/// never exceeds |p| ≤ max(|d0|, |d1|) nor 2·min(|d0|, |d1|).
inline double steffen_slope(double h0, double h1, double d0, double d1) noexcept {
  if (d0 * d1 <= 0.0) return 0.0;
  const double p = (d0 * h1 + d1 * h0) / (h0 + h1);
  const double sign = d0 > 0 ? 1.0 : -1.0;
  return 2.0 * sign * std::min({std::abs(d0), std::abs(d1), 0.5 * std::abs(p)});
}

/// The root of an increasing f on [a, b] (f(a) ≤ 0 ≤ f(b)): Newton steps from x, each kept
/// inside the shrinking bisection bracket, so it converges even where the slope is steep or
/// vanishes. `f_df(x, &df)` returns f(x) and sets f'(x).
template <class F>
inline double bracketed_newton(F&& f_df, double a, double b, double x) noexcept {
  for (int it = 0; it < 100; ++it) {
    double df = 0.0;
    const double f = f_df(x, &df);
    if (f == 0.0) return x;
    if (f < 0.0)
      a = x;
    else
      b = x;
    double next = df > 0.0 ? x - f / df : 0.5 * (a + b);
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    if (std::abs(next - x) <= 1e-16 * (1.0 + std::abs(x)) || b - a <= 1e-16 * (1.0 + std::abs(x)))
      return next;
    x = next;
  }
  return x;
}

}  // namespace flightpath::detail

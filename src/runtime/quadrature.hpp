// Adaptive Gauss–Legendre quadrature shared by the arc-length code and the path measures
// (internal). No allocation, no recursion.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace flightpath {
namespace detail {

// 16-point Gauss–Legendre nodes and weights on [-1, 1] (Abramowitz & Stegun, table 25.4),
// positive half; exact for polynomials of degree ≤ 31.
constexpr std::array<double, 8> kGaussNodes = {
    0.0950125098376374401853193, 0.2816035507792589132304605, 0.4580167776572273863424194,
    0.6178762444026437484466718, 0.7554044083550030338951012, 0.8656312023878317438804679,
    0.9445750230732325760779884, 0.9894009349916499325961542};
constexpr std::array<double, 8> kGaussWeights = {
    0.1894506104550684962853967, 0.1826034150449235888667637, 0.1691565193950025381893121,
    0.1495959888165767320815017, 0.1246289712555338720524763, 0.0951585116824927848099251,
    0.0622535239386478928628438, 0.0271524594117540948517806};

template <class F>
double gauss16(const F& speed, double a, double b) noexcept {
  const double h = 0.5 * (b - a), m = 0.5 * (a + b);
  double sum = 0.0;
  for (size_t k = 0; k < kGaussNodes.size(); ++k)
    sum += kGaussWeights[k] * (speed(m - h * kGaussNodes[k]) + speed(m + h * kGaussNodes[k]));
  return sum * h;
}

// Adaptive refinement on an explicit stack (no recursion, no allocation): a piece is accepted
// when its two halves agree with the whole to 1e-15 relative to the total estimate, or to its
// share of `abs_tolerance` (0: relative only).
template <class F>
double adaptive_integral(const F& speed, double t0, double t1,
                         double abs_tolerance = 0.0) noexcept {
  if (!(t1 > t0)) return 0.0;
  struct Piece {
    double a, b, whole;
    int depth;
  };
  std::array<Piece, 64> stack;
  int top = 0;
  const double first = gauss16(speed, t0, t1);
  // A non-finite speed (a hand-made path with NaN points) would split every piece down to the
  // depth limit, 2^20 of them: give the non-finite value back at once.
  if (!std::isfinite(first)) return first;
  stack[top++] = {t0, t1, first, 0};
  double total = 0.0;
  const double scale = std::abs(first);
  while (top > 0) {
    const Piece p = stack[--top];
    const double m = 0.5 * (p.a + p.b);
    const double left = gauss16(speed, p.a, m), right = gauss16(speed, m, p.b);
    const double error = std::abs(left + right - p.whole);
    const double share = abs_tolerance * (p.b - p.a) / (t1 - t0);
    if (!(error > std::max(1e-15 * scale, share)) || p.depth >= 20 ||
        top + 2 > static_cast<int>(stack.size())) {
      total += left + right;
      continue;
    }
    stack[top++] = {m, p.b, right, p.depth + 1};
    stack[top++] = {p.a, m, left, p.depth + 1};
  }
  return total;
}

// The parameters in (0, 1) where a cubic's speed |B'|, B'(t) = (A·t + B)·t + C, has a minimum
// below 10⁻³ of its largest value at 0, ½ and 1 (a near-cusp), in increasing order, at most two
// (the minima of |B'|², a quartic): the sign changes from − to + of d|B'|²/dt = 2·B'·B'' on 64
// spans, halved to the rounding of t. Returns how many. A quadrature splits there: the speed is
// a V of width |B'|/|B''| at such a point, which a Gauss rule over an interval straddling it
// misjudges, and its error estimate with it (a red team's segment of 175 units measured 1.7·10⁻⁵
// short over [0.5, 0.5625], and its arc-length map failed, exit 1).
template <class V>
int speed_dips(const V& A, const V& B, const V& C, std::array<double, 2>* dips) noexcept {
  const auto speed = [&](double t) {
    double sum = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double d = (A[i] * t + B[i]) * t + C[i];
      sum += d * d;
    }
    return std::sqrt(sum);
  };
  const auto slope = [&](double t) {
    double sum = 0.0;
    for (int i = 0; i < 3; ++i) sum += ((A[i] * t + B[i]) * t + C[i]) * (2.0 * A[i] * t + B[i]);
    return sum;
  };
  const double top = std::max({speed(0.0), speed(0.5), speed(1.0)});
  constexpr int kSpans = 64;
  int count = 0;
  double t0 = 0.0, f0 = slope(0.0);
  for (int k = 1; k <= kSpans && count < 2; ++k) {
    const double t1 = static_cast<double>(k) / kSpans, f1 = slope(t1);
    if (f0 < 0.0 && f1 >= 0.0) {
      double lo = t0, hi = t1;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (slope(mid) < 0.0 ? lo : hi) = mid;
      }
      const double t = 0.5 * (lo + hi);
      if (t > 0.0 && t < 1.0 && speed(t) < 1e-3 * top) (*dips)[size_t(count++)] = t;
    }
    t0 = t1;
    f0 = f1;
  }
  return count;
}

// `integral(a, b, tolerance)` over [t0, t1] in parts split at the dips inside it, each with its
// share of the tolerance.
template <class I>
double split_at_dips(const I& integral, double t0, double t1, double abs_tolerance,
                     const std::array<double, 2>& dips, int count) noexcept {
  double total = 0.0, from = t0;
  for (int k = 0; k <= count; ++k) {
    const double to = k < count ? dips[size_t(k)] : t1;
    if (k < count && !(to > from && to < t1)) continue;
    total += integral(from, to, abs_tolerance * (to - from) / (t1 - t0));
    from = to;
  }
  return total;
}

}  // namespace detail

}  // namespace flightpath

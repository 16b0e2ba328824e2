// The numerics of the arc-length build (internal): a segment's speed |B'(t)| evaluated at many
// points at once, adaptive Gauss–Legendre on it, and its Chebyshev series integrated term by
// term. Eigen arrays of fixed size carry the batches, so that the speeds (square roots
// included) and the Clenshaw recurrences run in vector registers side by side.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

#include "flightpath/runtime/path.hpp"
#include "runtime/quadrature.hpp"

namespace flightpath::detail {

/// |B'(t)| on one segment of a path (which must outlive it). A cubic's B' = (3a t + 2b) t + c
/// is evaluated from its power-basis coefficients held here, not looked up at every point.
class SegmentSpeed {
 public:
  SegmentSpeed(const Path& path, int segment)
      : path_(&path), segment_(segment), cubic_(path.is_cubic(segment)) {
    if (!cubic_) return;
    const CubicSegment& c = path.cubic(segment);
    for (int i = 0; i < 3; ++i) {
      a3_[i] = 3.0 * c.a()[i];
      b2_[i] = 2.0 * c.b()[i];
      c_[i] = c.c()[i];
    }
    dip_count_ = speed_dips(a3_, b2_, c_, &dips_);
  }
  /// Where the speed dips to a near-cusp (speed_dips): quadratures split there.
  const std::array<double, 2>& dips() const { return dips_; }
  int dip_count() const { return dip_count_; }
  double operator()(double t) const {
    if (!cubic_) return path_->segment(segment_).derivative(t, 1).norm();
    const double x = (a3_[0] * t + b2_[0]) * t + c_[0];
    const double y = (a3_[1] * t + b2_[1]) * t + c_[1];
    const double z = (a3_[2] * t + b2_[2]) * t + c_[2];
    return std::sqrt(x * x + y * y + z * z);
  }
  /// The speed at M points at once.
  template <int M>
  Eigen::Array<double, M, 1> at(const Eigen::Array<double, M, 1>& t) const {
    Eigen::Array<double, M, 1> v;
    if (!cubic_) {
      for (int i = 0; i < M; ++i) v[i] = (*this)(t[i]);
      return v;
    }
    // One expression, which Eigen evaluates in a single pass over the points.
    v = (((a3_[0] * t + b2_[0]) * t + c_[0]).square() +
         ((a3_[1] * t + b2_[1]) * t + c_[1]).square() +
         ((a3_[2] * t + b2_[2]) * t + c_[2]).square())
            .sqrt();
    return v;
  }

 private:
  const Path* path_;
  int segment_;
  bool cubic_;
  double a3_[3] = {}, b2_[3] = {}, c_[3] = {};
  std::array<double, 2> dips_{};
  int dip_count_ = 0;
};

/// 16-point Gauss–Legendre (gauss16's points and weights) of the speed on R intervals
/// [a_r, b_r] at once.
template <int R>
std::array<double, R> gauss16_batch(const SegmentSpeed& speed, const std::array<double, R>& a,
                                    const std::array<double, R>& b) {
  using Rule = Eigen::Array<double, 8, 1>;
  const Eigen::Map<const Rule> x(kGaussNodes.data()), w(kGaussWeights.data());
  Eigen::Array<double, 16 * R, 1> t;
  for (int r = 0; r < R; ++r) {
    const double h = 0.5 * (b[r] - a[r]), m = 0.5 * (a[r] + b[r]);
    t.template segment<8>(16 * r) = m - h * x;
    t.template segment<8>(16 * r + 8) = m + h * x;
  }
  const Eigen::Array<double, 16 * R, 1> v = speed.at<16 * R>(t);
  std::array<double, R> out{};
  for (int r = 0; r < R; ++r)
    out[r] = 0.5 * (b[r] - a[r]) *
             (w * (v.template segment<8>(16 * r) + v.template segment<8>(16 * r + 8))).sum();
  return out;
}

/// ∫_t0^t1 |B'| by adaptive_integral's method (the same subdivision and acceptance test:
/// halves that agree with their whole to 1e-15 relative, or to their share of
/// `abs_tolerance`), each whole's halves evaluated together, and the first whole with them, on
/// an interval with no dip of the speed inside it (adaptive_length splits there first).
inline double adaptive_length_smooth(const SegmentSpeed& speed, double t0, double t1,
                                     double abs_tolerance) {
  if (!(t1 > t0)) return 0.0;
  struct Interval {
    double a, b, whole;
    int depth;
  };
  std::array<Interval, 64> stack;
  int top = 0;
  const double t_mid = 0.5 * (t0 + t1);
  const std::array<double, 3> first = gauss16_batch<3>(speed, {t0, t0, t_mid}, {t1, t_mid, t1});
  if (!std::isfinite(first[0])) return first[0];  // Not 2^20 subdivisions of a NaN.
  const double scale = std::abs(first[0]);
  double total = 0.0;
  // Accepts an interval from its halves, or stacks them.
  const auto settle = [&](const Interval& p, double m, double left, double right) {
    const double error = std::abs(left + right - p.whole);
    const double share = abs_tolerance * (p.b - p.a) / (t1 - t0);
    if (!(error > std::max(1e-15 * scale, share)) || p.depth >= 20 ||
        top + 2 > static_cast<int>(stack.size())) {
      total += left + right;
      return;
    }
    stack[top++] = {m, p.b, right, p.depth + 1};
    stack[top++] = {p.a, m, left, p.depth + 1};
  };
  settle({t0, t1, first[0], 0}, t_mid, first[1], first[2]);
  while (top > 0) {
    const Interval p = stack[--top];
    const double m = 0.5 * (p.a + p.b);
    const std::array<double, 2> halves = gauss16_batch<2>(speed, {p.a, m}, {m, p.b});
    settle(p, m, halves[0], halves[1]);
  }
  return total;
}

/// ∫_t0^t1 |B'|: adaptive_length_smooth on the parts between the speed's dips.
inline double adaptive_length(const SegmentSpeed& speed, double t0, double t1,
                              double abs_tolerance) {
  // Split at the speed's dips inside (t0, t1), each part with its share of the tolerance.
  for (int k = 0; k < speed.dip_count(); ++k)
    if (speed.dips()[size_t(k)] > t0 && speed.dips()[size_t(k)] < t1)
      return split_at_dips(
          [&](double a, double b, double tolerance) {
            return adaptive_length_smooth(speed, a, b, tolerance);
          },
          t0, t1, abs_tolerance, speed.dips(), speed.dip_count());
  return adaptive_length_smooth(speed, t0, t1, abs_tolerance);
}

/// The speed on [a, b] as a Chebyshev series, integrated term by term, so that S(t) - S(a)
/// costs O(kN) flops instead of an adaptive quadrature (Trefethen, "Approximation Theory and
/// Approximation Practice", ch. 3 and 19).
class SpeedSeries {
 public:
  static constexpr int kN = 32;

  /// Fits the series; false when its tail is above `tolerance` (world units over [a, b]): the
  /// series does not resolve the speed there.
  bool fit(const SegmentSpeed& speed, double a, double b, double tolerance) {
    a_ = a;
    b_ = b;
    // The speed at the Chebyshev points cos(π (j + ½) / N) and its discrete cosine transform
    // c_k = (2/N) Σ_j f_j cos(π k (j + ½) / N). The points are symmetric, cos(π k (N - 1 - j +
    // ½) / N) = (-1)^k cos(π k (j + ½) / N): the even terms transform the sums
    // f_j + f_{N-1-j}, the odd ones the differences, half the work each.
    constexpr int kHalf = kN / 2;
    using Half = Eigen::Matrix<double, kHalf, 1>;
    using Transform = Eigen::Matrix<double, kHalf, kHalf>;
    static const std::array<Transform, 2> kCos = [] {
      std::array<Transform, 2> m;
      for (int parity = 0; parity < 2; ++parity)
        for (int r = 0; r < kHalf; ++r)
          for (int j = 0; j < kHalf; ++j)
            m[parity](r, j) = 2.0 / kN * std::cos(M_PI * (2 * r + parity) * (j + 0.5) / kN);
      return m;
    }();
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    Eigen::Array<double, kN, 1> t;
    for (int j = 0; j < kHalf; ++j) {
      const double x = std::cos(M_PI * (j + 0.5) / kN);
      t[j] = mid + half * x;
      t[kN - 1 - j] = mid - half * x;
    }
    const Eigen::Array<double, kN, 1> v = speed.at<kN>(t);
    const Half head = v.head<kHalf>().matrix(), tail = v.tail<kHalf>().reverse().matrix();
    const Half even = kCos[0] * (head + tail), odd = kCos[1] * (head - tail);
    std::array<double, kN> c{};
    for (int r = 0; r < kHalf; ++r) {
      c[2 * r] = even[r];
      c[2 * r + 1] = odd[r];
    }
    // ∫ Σ' c_k T_k = Σ_{k≥1} (c_{k-1} - c_{k+1}) / (2k) T_k.
    coefficients_.fill(0.0);
    for (int k = 1; k <= kN; ++k) {
      const double prev = c[k - 1], next = k + 1 < kN ? c[k + 1] : 0.0;
      coefficients_[k] = (prev - next) / (2.0 * k);
    }
    // Drop the tail terms whose total contribution stays below a tenth of the tolerance: they
    // cost Clenshaw steps in every evaluation without changing S(t) measurably.
    terms_ = kN;
    for (double dropped = 0.0; terms_ > 1; --terms_) {
      dropped += std::abs(coefficients_[terms_]) * 0.5 * (b - a);
      if (dropped > 0.1 * tolerance) break;
    }
    offset_ = 0.0;
    for (int k = 1; k <= terms_; ++k) offset_ += (k % 2 ? -1.0 : 1.0) * coefficients_[k];
    return (std::abs(c[kN - 1]) + std::abs(c[kN - 2])) * (b - a) <= tolerance;
  }
  /// ∫_a^t |B'|, for t in [a, b].
  double integral(double t) const { return integrals<1>(Eigen::Array<double, 1, 1>(t))[0]; }
  /// The same at M points at once: M Clenshaw recurrences side by side, whose dependency
  /// chains overlap.
  template <int M>
  Eigen::Array<double, M, 1> integrals(const Eigen::Array<double, M, 1>& t) const {
    using Points = Eigen::Array<double, M, 1>;
    const Points x = ((t - a_) * (2.0 / (b_ - a_)) - 1.0).max(-1.0).min(1.0);
    const Points x2 = 2.0 * x;
    Points b1 = Points::Zero(), b2 = Points::Zero();
    for (int k = terms_; k >= 1; --k) {
      const Points b0 = x2 * b1 - b2 + coefficients_[k];
      b2 = b1;
      b1 = b0;
    }
    // Σ_{k≥1} C_k T_k(x) = x b1 - b2 (C_0 = 0).
    return 0.5 * (b_ - a_) * (x * b1 - b2 - offset_);
  }

 private:
  double a_ = 0.0, b_ = 1.0, offset_ = 0.0;
  int terms_ = kN;  // Terms 1..terms_ are evaluated.
  std::array<double, kN + 1> coefficients_{};
};

}  // namespace flightpath::detail

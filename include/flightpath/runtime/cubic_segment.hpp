// The cubic Bézier segment, the fast path of every flight path (evaluate half). Power basis
// p(t) = a t³ + b t² + c t + p0, with c = 3(p1 - p0), b = 3(p2 - p1) - c, a = p3 - p0 - c - b,
// from the seed note "Piecewise Cubic Bézier Curves" (Bourke 2000), evaluated by Horner.
#pragma once

#include <algorithm>
#include <array>

#include "flightpath/runtime/vec3.hpp"

namespace flightpath {

namespace detail {

/// One coordinate of a cubic in the power basis at t by Horner, ((a t + b) t + c) t + p0: the
/// one home of the position's arithmetic, for a single point and for runs of them alike.
constexpr double cubic_horner(double a, double b, double c, double p0, double t) noexcept {
  return ((a * t + b) * t + c) * t + p0;
}

/// One coordinate of a cubic's first derivative at t from its control polygon's differences
/// d_k = p_{k+1} − p_k: de Casteljau on the hodograph 3·(d0, d1, d2), exact at both ends.
constexpr double cubic_hodograph(double d0, double d1, double d2, double t) noexcept {
  const double v = 1.0 - t;
  return 3.0 * (v * (v * d0 + t * d1) + t * (v * d1 + t * d2));
}

}  // namespace detail

/// One cubic segment with its four Bézier control points and its power-basis coefficients.
/// Queries take t ∈ [0, 1] (not clamped: callers clamp) and do not allocate.
class CubicSegment {
 public:
  CubicSegment() noexcept : CubicSegment(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()) {}
  CubicSegment(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3) noexcept
      : points_{p0, p1, p2, p3},
        c_(3.0 * (p1 - p0)),
        b_(3.0 * (p2 - p1) - c_),
        a_(p3 - p0 - c_ - b_),
        extent_(std::max({(p1 - p0).norm(), (p2 - p0).norm(), (p3 - p0).norm()})) {}

  const std::array<Vec3, 4>& control_points() const noexcept { return points_; }
  /// The power-basis coefficients a (t³), b (t²), c (t).
  const Vec3& a() const noexcept { return a_; }
  const Vec3& b() const noexcept { return b_; }
  const Vec3& c() const noexcept { return c_; }

  /// p(t) by Horner in the power basis; exact at t = 0 and returns p3 at t = 1.
  Vec3 position(double t) const noexcept {
    if (t >= 1.0) return points_[3];
    const Vec3& p0 = points_[0];
    return Vec3(detail::cubic_horner(a_.x(), b_.x(), c_.x(), p0.x(), t),
                detail::cubic_horner(a_.y(), b_.y(), c_.y(), p0.y(), t),
                detail::cubic_horner(a_.z(), b_.z(), c_.z(), p0.z(), t));
  }
  /// p(t) by the Bernstein form (de Casteljau): slower, a reference for the power form.
  Vec3 position_bernstein(double t) const noexcept;
  /// dp/dt.
  Vec3 first_derivative(double t) const noexcept { return (3.0 * a_ * t + 2.0 * b_) * t + c_; }
  /// d²p/dt².
  Vec3 second_derivative(double t) const noexcept { return 6.0 * a_ * t + 2.0 * b_; }
  /// d³p/dt³ (constant).
  Vec3 third_derivative() const noexcept { return 6.0 * a_; }
  /// d^order p / dt^order (order 1..3; 0 is the position, above 3 it is 0) from the Bernstein
  /// form of the hodograph, Δ_k = p_{k+1} − p_k: exact at the ends (3·Δ_0 at t = 0, 3·Δ_2 at
  /// t = 1, so a zero-length handle gives exactly 0) and accurate relative to each term near
  /// them, where the power-basis sum leaves rounding of the size of the whole segment.
  Vec3 derivative_bernstein(double t, int order) const noexcept;
  /// derivative_bernstein(t, 1), inline.
  Vec3 hodograph(double t) const noexcept {
    const Vec3 d0 = points_[1] - points_[0], d1 = points_[2] - points_[1],
               d2 = points_[3] - points_[2];
    return Vec3(detail::cubic_hodograph(d0.x(), d1.x(), d2.x(), t),
                detail::cubic_hodograph(d0.y(), d1.y(), d2.y(), t),
                detail::cubic_hodograph(d0.z(), d1.z(), d2.z(), t));
  }
  /// The size of the segment, max_k |p_k − p_0| in world units: the scale against which a
  /// derivative counts as vanishing (see derivative_vanishes).
  double extent() const noexcept { return extent_; }
  /// True when the order-th derivative d (from derivative_bernstein) is zero up to rounding at
  /// this segment's scale: |d| ≤ 1e-12 · extent() · 3!/(3 − order)!.
  bool derivative_vanishes(const Vec3& d, int order) const noexcept {
    return norm_vanishes(d.norm(), order);
  }
  /// The same test given |d|.
  bool norm_vanishes(double norm, int order) const noexcept {
    // 3!/(3 - order)!: the factor the order-th hodograph carries over the control polygon.
    static constexpr double kFactor[4] = {1.0, 3.0, 6.0, 6.0};
    return norm == 0.0 || !(norm > 1e-12 * extent_ * kFactor[std::clamp(order, 0, 3)]);
  }
  /// |p'(t)| in world units per unit t.
  double speed(double t) const noexcept { return first_derivative(t).norm(); }
  /// Curvature |p' × p''| / |p'|³ in 1/world units, from the Bernstein-form derivatives. Where
  /// the speed vanishes (derivative_vanishes) it is 0: the curvature there has no finite limit
  /// unless the segment is straight near that point (a zero-length end handle or a cusp).
  double curvature(double t) const noexcept;

 private:
  std::array<Vec3, 4> points_;
  Vec3 c_, b_, a_;
  double extent_;  // Kept: every tangent and curvature query compares against it.
};

}  // namespace flightpath

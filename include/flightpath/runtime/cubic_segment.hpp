// The cubic Bézier segment, the fast path of every flight path (evaluate half). Power basis
// p(t) = a t³ + b t² + c t + p0, with c = 3(p1 - p0), b = 3(p2 - p1) - c, a = p3 - p0 - c - b,
// from the seed note "Piecewise Cubic Bézier Curves" (Bourke 2000), evaluated by Horner.
#pragma once

#include <array>

#include "flightpath/runtime/vec3.hpp"

namespace flightpath {

/// One cubic segment with its four Bézier control points and its power-basis coefficients.
/// Queries take t ∈ [0, 1] (not clamped: callers clamp) and do not allocate.
class CubicSegment {
 public:
  CubicSegment() noexcept : CubicSegment(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()) {}
  CubicSegment(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3) noexcept
      : points_{p0, p1, p2, p3},
        c_(3.0 * (p1 - p0)),
        b_(3.0 * (p2 - p1) - c_),
        a_(p3 - p0 - c_ - b_) {}

  const std::array<Vec3, 4>& control_points() const noexcept { return points_; }
  /// The power-basis coefficients a (t³), b (t²), c (t).
  const Vec3& a() const noexcept { return a_; }
  const Vec3& b() const noexcept { return b_; }
  const Vec3& c() const noexcept { return c_; }

  /// p(t) by Horner in the power basis; exact at t = 0 and returns p3 at t = 1.
  Vec3 position(double t) const noexcept {
    if (t >= 1.0) return points_[3];
    return ((a_ * t + b_) * t + c_) * t + points_[0];
  }
  /// p(t) by the Bernstein form (de Casteljau): slower, a reference for the power form.
  Vec3 position_bernstein(double t) const noexcept;
  /// dp/dt.
  Vec3 first_derivative(double t) const noexcept { return (3.0 * a_ * t + 2.0 * b_) * t + c_; }
  /// d²p/dt².
  Vec3 second_derivative(double t) const noexcept { return 6.0 * a_ * t + 2.0 * b_; }
  /// d³p/dt³ (constant).
  Vec3 third_derivative() const noexcept { return 6.0 * a_; }
  /// |p'(t)| in world units per unit t.
  double speed(double t) const noexcept { return first_derivative(t).norm(); }
  /// Curvature |p' × p''| / |p'|³ in 1/world units; 0 where the speed vanishes (a cusp or a
  /// degenerate segment has no finite curvature to report).
  double curvature(double t) const noexcept;

 private:
  std::array<Vec3, 4> points_;
  Vec3 c_, b_, a_;
};

}  // namespace flightpath

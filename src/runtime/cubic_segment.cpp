// The cubic segment's Bernstein reference evaluations and curvature.
#include "flightpath/runtime/cubic_segment.hpp"

#include <algorithm>
#include <limits>

namespace flightpath {

Vec3 CubicSegment::position_bernstein(double t) const noexcept {
  const double v = 1.0 - t;
  const Vec3 p01 = v * points_[0] + t * points_[1];
  const Vec3 p12 = v * points_[1] + t * points_[2];
  const Vec3 p23 = v * points_[2] + t * points_[3];
  const Vec3 p012 = v * p01 + t * p12;
  const Vec3 p123 = v * p12 + t * p23;
  return v * p012 + t * p123;
}

Vec3 CubicSegment::derivative_bernstein(double t, int order) const noexcept {
  const Vec3 d0 = points_[1] - points_[0], d1 = points_[2] - points_[1],
             d2 = points_[3] - points_[2];
  const double v = 1.0 - t;
  switch (order) {
    case 0:
      return position_bernstein(t);
    case 1:
      // de Casteljau on the hodograph 3·(Δ0, Δ1, Δ2): at t = 1 it returns 3·Δ2 exactly.
      return hodograph(t);
    case 2:
      return 6.0 * (v * (d1 - d0) + t * (d2 - d1));
    case 3:
      return 6.0 * ((d2 - d1) - (d1 - d0));
    default:
      return Vec3::Zero();
  }
}

double CubicSegment::curvature(double t) const noexcept {
  const Vec3 d1 = derivative_bernstein(t, 1);
  if (derivative_vanishes(d1, 1)) return 0.0;
  const Vec3 d2 = derivative_bernstein(t, 2);
  const double speed = d1.norm(), cross = d1.cross(d2).norm();
  // A cross product within its rounding (a few units of |p''| times the size of p''s Bernstein
  // terms) is a straight line: near a stop on one (a hairpin key's zero tangent) the quotient
  // would be that rounding over |p'|³, a curvature of hundreds on a line.
  const double v = 1.0 - t;
  const double terms = 3.0 * (v * v * (points_[1] - points_[0]).norm() +
                              2.0 * t * v * (points_[2] - points_[1]).norm() +
                              t * t * (points_[3] - points_[2]).norm());
  if (!(cross > 16.0 * std::numeric_limits<double>::epsilon() * terms * d2.norm())) return 0.0;
  return cross / (speed * speed * speed);
}

}  // namespace flightpath

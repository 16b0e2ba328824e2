// The cubic segment's Bernstein reference evaluation and curvature.
#include "flightpath/runtime/cubic_segment.hpp"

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

double CubicSegment::curvature(double t) const noexcept {
  const Vec3 d1 = first_derivative(t);
  const double speed = d1.norm();
  const double scale = (points_[3] - points_[0]).norm() + (points_[1] - points_[0]).norm() +
                       (points_[2] - points_[3]).norm();
  if (speed == 0.0 || !(speed > 1e-14 * scale)) return 0.0;
  return d1.cross(second_derivative(t)).norm() / (speed * speed * speed);
}

}  // namespace flightpath

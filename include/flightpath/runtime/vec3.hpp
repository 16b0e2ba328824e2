// The point and box types shared by every module (evaluate half, Eigen only).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>

namespace flightpath {

/// A point or vector in 3D world units.
using Vec3 = Eigen::Vector3d;

/// An axis-aligned box; empty when min > max on any axis.
struct Box3 {
  Vec3 min{Vec3::Constant(std::numeric_limits<double>::infinity())};
  Vec3 max{Vec3::Constant(-std::numeric_limits<double>::infinity())};

  /// Grows the box to contain p. Does not allocate.
  void extend(const Vec3& p) noexcept {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  /// True when p lies inside the box grown by tolerance on every side.
  bool contains(const Vec3& p, double tolerance = 0.0) const noexcept {
    return (p.array() >= min.array() - tolerance).all() &&
           (p.array() <= max.array() + tolerance).all();
  }
};

}  // namespace flightpath

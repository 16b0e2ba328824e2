// The nearest point on a path to a query point (evaluate half). There is no closed form (the
// seed notes as much); the search bounds every segment by its convex hull, subdivides what
// could still hold the minimum, and finishes with Newton's method.
#pragma once

#include "flightpath/runtime/path.hpp"

namespace flightpath {

struct ClosestPoint {
  double u = 0.0;         ///< Global parameter of the nearest point.
  double distance = 0.0;  ///< World units.
  Vec3 position = Vec3::Zero();
};

/// The global nearest point of `path` to `query` (to 1e-12 relative in distance). Where several
/// points are equally near, the one with the smallest u. Does not allocate.
ClosestPoint closest_point(const Path& path, const Vec3& query) noexcept;

}  // namespace flightpath

// Piecewise Bézier paths: segment lookup and the cubic fast path.
#include "flightpath/runtime/path.hpp"

#include <algorithm>
#include <cmath>

namespace flightpath {

Path::Path() : Path(std::vector<BezierCurve>{}, false) {}

Path::Path(std::vector<BezierCurve> segments, bool closed)
    : segments_(std::move(segments)), closed_(closed) {
  if (segments_.empty()) segments_.emplace_back();
  cubic_.resize(segments_.size());
  general_.assign(segments_.size(), -1);
  for (size_t i = 0; i < segments_.size(); ++i) {
    BezierCurve c = segments_[i];
    if (c.degree() > 3) {
      general_[i] = static_cast<std::int32_t>(i);
      continue;
    }
    // Elevation is exact and keeps the parametrization, so lines and quadratics share the
    // cubic fast path.
    while (c.degree() < 3) c = c.elevated();
    const auto& p = c.control_points();
    cubic_[i] = CubicSegment(p[0], p[1], p[2], p[3]);
  }
}

Vec3 Path::position(double u) const noexcept {
  int i;
  double t;
  locate(u, &i, &t);
  return position_on(i, t);
}

Vec3 Path::position_on(int i, double t) const noexcept {
  return is_cubic(i) ? cubic_[i].position(t) : segments_[i].position(t);
}

Vec3 Path::derivative(double u, int order) const noexcept {
  int i;
  double t;
  locate(u, &i, &t);
  return derivative_on(i, t, order);
}

Vec3 Path::derivative_on(int i, double t, int order) const noexcept {
  if (!is_cubic(i)) return segments_[i].derivative(t, order);
  const CubicSegment& c = cubic_[i];
  switch (order) {
    case 0:
      return c.position(t);
    case 1:
      return c.first_derivative(t);
    case 2:
      return c.second_derivative(t);
    case 3:
      return c.third_derivative();
    default:
      return Vec3::Zero();
  }
}

namespace {

// The direction of travel at local t of one segment from its first derivative that does not
// vanish at the segment's scale (l'Hôpital): if d^k B/dt^k is the first, B'(t + h) ≈ h^(k-1)/
// (k-1)! · d^k B/dt^k, so the path leaves t along +d^k B and arrives at t along (−1)^(k−1)·d^k B.
// `arriving` picks the one-sided limit from below t (used at the path's very end). False when
// every derivative vanishes (a segment of zero length). `vanishes` judges a derivative by its
// norm, which then normalizes it (one square root a query).
template <typename Derivative, typename Vanishes>
bool limit_direction(int degree, bool arriving, Derivative derivative, Vanishes vanishes,
                     Vec3* direction) {
  for (int order = 1; order <= degree; ++order) {
    const Vec3 d = derivative(order);
    const double norm = d.norm();
    if (norm == 0.0 || vanishes(norm, order) || !std::isfinite(norm)) continue;
    const Vec3 dir = d / norm;
    *direction = arriving && order % 2 == 0 ? Vec3(-dir) : dir;
    return true;
  }
  return false;
}

}  // namespace

bool Path::segment_direction(int i, double t, bool arriving, Vec3* direction) const noexcept {
  if (is_cubic(i)) {
    const CubicSegment& c = cubic_[static_cast<size_t>(i)];
    return limit_direction(
        3, arriving, [&](int order) { return c.derivative_bernstein(t, order); },
        [&](double norm, int order) { return c.norm_vanishes(norm, order); }, direction);
  }
  // Any degree: de Casteljau on the hodograph is exact at the ends as well.
  const BezierCurve& g = segments_[static_cast<size_t>(i)];
  const auto& p = g.control_points();
  double extent = 0.0;
  for (const Vec3& q : p) extent = std::max(extent, (q - p.front()).norm());
  const int n = g.degree();
  return limit_direction(
      n, arriving, [&](int order) { return g.derivative(t, order); },
      [&](double norm, int order) {
        double factor = 1.0;  // n!/(n - order)!, the order-th hodograph's factor.
        for (int r = 0; r < order; ++r) factor *= n - r;
        return !(norm > 1e-12 * extent * factor);
      },
      direction);
}

Vec3 Path::tangent(double u) const noexcept {
  int i;
  double t;
  locate(u, &i, &t);
  return tangent_on(i, t);
}

Vec3 Path::tangent_on(int i, double t) const noexcept {
  // Inside a segment the direction is the one the path leaves t along; at its end (t = 1), the
  // one it arrives along.
  const bool arriving = t >= 1.0;
  Vec3 dir;
  if (segment_direction(i, t, arriving, &dir)) return dir;
  // A zero-length segment takes the direction of its neighbours where they meet it: the one
  // before when arriving, the one after when leaving, else the other.
  const auto after = [&] {
    for (int j = i + 1; j < segment_count(); ++j)
      if (segment_direction(j, 0.0, false, &dir)) return true;
    return false;
  };
  const auto before = [&] {
    for (int j = i - 1; j >= 0; --j)
      if (segment_direction(j, 1.0, true, &dir)) return true;
    return false;
  };
  if (arriving ? (before() || after()) : (after() || before())) return dir;
  return Vec3::UnitX();
}

Vec3 Path::turn_at(int join) const noexcept {
  if (join <= 0 || join >= segment_count()) return Vec3::Zero();
  return tangent_on(join, 0.0) - tangent_on(join - 1, 1.0);
}

double Path::curvature(double u) const noexcept {
  int i;
  double t;
  locate(u, &i, &t);
  return is_cubic(i) ? cubic_[i].curvature(t) : segments_[i].curvature(t);
}

void Path::positions(Span<const double> u, Span<Vec3> out) const noexcept {
  const size_t n = std::min(u.size(), out.size());
  for (size_t k = 0; k < n; ++k) out[k] = position(u[k]);
}

Box3 Path::bounding_box() const {
  Box3 box;
  for (const BezierCurve& c : segments_) {
    const Box3 b = c.bounding_box();
    box.extend(b.min);
    box.extend(b.max);
  }
  return box;
}

}  // namespace flightpath

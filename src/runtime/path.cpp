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

void Path::locate(double u, int* segment, double* t) const noexcept {
  const int n = segment_count();
  if (!(u > 0.0)) {  // also catches NaN
    *segment = 0;
    *t = 0.0;
    return;
  }
  if (u >= n) {
    *segment = n - 1;
    *t = 1.0;
    return;
  }
  const double f = std::floor(u);
  *segment = static_cast<int>(f);
  *t = u - f;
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

Vec3 Path::tangent(double u) const noexcept {
  int i;
  double t;
  locate(u, &i, &t);
  return tangent_on(i, t);
}

Vec3 Path::tangent_on(int i, double t) const noexcept {
  // At a vanishing speed the direction of travel is that of the first non-zero derivative
  // (l'Hôpital); a zero-length segment borrows its neighbours' direction.
  for (int order = 1; order <= 3; ++order) {
    const Vec3 d = derivative_on(i, t, order);
    const double n = d.norm();
    if (n > 0.0 && std::isfinite(n)) {
      // Near t = 1 the limit of the second derivative points backwards along travel.
      const Vec3 dir = d / n;
      return (order == 2 && t > 0.5) ? Vec3(-dir) : dir;
    }
  }
  for (int j = i + 1; j < segment_count(); ++j) {
    const Vec3 d = segments_[j].control_points().back() - segments_[j].control_points().front();
    if (d.norm() > 0.0) return d.normalized();
  }
  for (int j = i - 1; j >= 0; --j) {
    const Vec3 d = segments_[j].control_points().back() - segments_[j].control_points().front();
    if (d.norm() > 0.0) return d.normalized();
  }
  return Vec3::UnitX();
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

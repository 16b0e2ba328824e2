// Piecewise Bézier paths: segment lookup and the cubic fast path.
#include "flightpath/runtime/path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

namespace {

// The direction of the line segment i lies on (from its first control point to the farthest
// one), or zero when its control points are not on one line to 16 units in the last place of
// their size, or all coincide.
Vec3 line_direction(const std::vector<Vec3>& p) {
  Vec3 d = Vec3::Zero();
  double size = 0.0;
  for (const Vec3& q : p) {
    size = std::max(size, q.cwiseAbs().maxCoeff());
    if ((q - p.front()).squaredNorm() > d.squaredNorm()) d = q - p.front();
  }
  if (!(d.squaredNorm() > 0.0)) return Vec3::Zero();
  const double off = 16.0 * std::numeric_limits<double>::epsilon() * size * d.norm();
  for (const Vec3& q : p)
    if (!((q - p.front()).cross(d).norm() <= off)) return Vec3::Zero();
  return d;
}

}  // namespace

bool Path::is_straight(int segment) const noexcept {
  if (segment < 0 || segment >= segment_count()) return false;
  const std::vector<Vec3>& p = segments_[static_cast<size_t>(segment)].control_points();
  const Vec3 d = line_direction(p);
  if (!(d.squaredNorm() > 0.0)) return false;
  for (size_t i = 1; i < p.size(); ++i)
    if ((p[i] - p[i - 1]).dot(d) < 0.0) return false;
  return true;
}

std::vector<double> Path::reversals() const {
  std::vector<double> u;
  for (int i = 0; i < segment_count(); ++i) {
    const std::vector<Vec3>& p = segments_[static_cast<size_t>(i)].control_points();
    const Vec3 d = line_direction(p);
    if (!(d.squaredNorm() > 0.0) || is_straight(i)) continue;
    // The derivative along the line in Bernstein form: its coefficients are the steps between
    // control points. Its sign changes are bracketed on 64 spans and halved to the rounding of
    // t (a polynomial of degree ≤ m − 1 changes sign at most m − 1 times; a touch without a
    // change is no reversal).
    const int m = static_cast<int>(p.size()) - 1;
    const auto along = [&](double t) {
      // de Casteljau on the m step coefficients.
      std::vector<double> b(static_cast<size_t>(m));
      for (int k = 0; k < m; ++k) b[size_t(k)] = (p[size_t(k) + 1] - p[size_t(k)]).dot(d);
      for (int r = m - 1; r > 0; --r)
        for (int k = 0; k < r; ++k) b[size_t(k)] = (1 - t) * b[size_t(k)] + t * b[size_t(k) + 1];
      return b[0];
    };
    constexpr int kSpans = 64;
    double t0 = 0.0, f0 = along(0.0);
    for (int k = 1; k <= kSpans; ++k) {
      const double t1 = static_cast<double>(k) / kSpans, f1 = along(t1);
      if ((f0 < 0.0 && f1 > 0.0) || (f0 > 0.0 && f1 < 0.0)) {
        double lo = t0, hi = t1;
        for (int it = 0; it < 80 && hi - lo > 4 * std::numeric_limits<double>::epsilon(); ++it) {
          const double mid = 0.5 * (lo + hi), fm = along(mid);
          if ((fm < 0.0) == (f0 < 0.0) && fm != 0.0)
            lo = mid;
          else
            hi = mid;
        }
        const double t = 0.5 * (lo + hi);
        if (t > 0.0 && t < 1.0) u.push_back(i + t);
      }
      if (f1 != 0.0) t0 = t1, f0 = f1;
    }
  }
  return u;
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

// Bézier curves of any degree: O(n) evaluation of the Bernstein sum (bernstein.hpp), hodographs
// formed on the fly, subdivision by de Casteljau, elevation and the convex-hull bounding box.
#include "flightpath/runtime/bezier_curve.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "runtime/bernstein.hpp"

namespace flightpath {
namespace {

using Buffer = std::array<Vec3, kMaxBezierDegree + 1>;

double clamp01(double u) noexcept { return std::isnan(u) ? 0.0 : std::clamp(u, 0.0, 1.0); }

}  // namespace

BezierCurve::BezierCurve() : points_(1, Vec3::Zero()) {}

BezierCurve::BezierCurve(std::vector<Vec3> control_points) : points_(std::move(control_points)) {
  if (points_.empty()) points_.push_back(Vec3::Zero());
  if (points_.size() > kMaxBezierDegree + 1) points_.resize(kMaxBezierDegree + 1);
}

Vec3 BezierCurve::position(double u) const noexcept {
  u = clamp01(u);
  if (u == 0.0) return points_.front();
  if (u == 1.0) return points_.back();
  const Vec3* p = points_.data();
  return detail::bernstein_sum<Vec3>(degree(), u, [p](int k) { return p[k]; });
}

Vec3 BezierCurve::derivative(double u, int order) const noexcept {
  u = clamp01(u);
  const int n = degree();
  if (order <= 0) return position(u);
  if (order > n) return Vec3::Zero();
  // The order-th hodograph has control points n!/(n-order)! Δ^order P_k; the differences of the
  // first three orders are formed inside the sum, higher ones in a buffer.
  const Vec3* p = points_.data();
  const int m = n - order;
  switch (order) {
    case 1:
      return n * detail::bernstein_sum<Vec3>(m, u, [p](int k) { return Vec3(p[k + 1] - p[k]); });
    case 2:
      return (n * (n - 1.0)) * detail::bernstein_sum<Vec3>(m, u, [p](int k) {
               return Vec3((p[k + 2] - p[k + 1]) - (p[k + 1] - p[k]));
             });
    case 3:
      return (n * (n - 1.0) * (n - 2.0)) * detail::bernstein_sum<Vec3>(m, u, [p](int k) {
               return Vec3(((p[k + 3] - p[k + 2]) - (p[k + 2] - p[k + 1])) -
                           ((p[k + 2] - p[k + 1]) - (p[k + 1] - p[k])));
             });
    default:
      break;
  }
  Buffer buf;
  std::copy(points_.begin(), points_.end(), buf.begin());
  double factor = 1.0;
  for (int r = 0; r < order; ++r) {
    factor *= n - r;
    for (int k = 0; k < n - r; ++k) buf[k] = buf[k + 1] - buf[k];
  }
  const Vec3* q = buf.data();
  return factor * detail::bernstein_sum<Vec3>(m, u, [q](int k) { return q[k]; });
}

double BezierCurve::curvature(double u) const noexcept {
  const Vec3 d1 = derivative(u, 1);
  const Vec3 d2 = derivative(u, 2);
  const double speed = d1.norm();
  const Box3 hull = control_box();
  const double scale = std::max(hull.max.cwiseAbs().maxCoeff(), hull.min.cwiseAbs().maxCoeff());
  if (!(speed > 1e-14 * scale) || speed == 0.0) return 0.0;
  // A cross product within its rounding is a straight line (as CubicSegment::curvature; the
  // size of p''s terms bounded by degree × the longest leg of the control polygon).
  double leg = 0.0;
  for (std::size_t k = 0; k + 1 < points_.size(); ++k)
    leg = std::max(leg, (points_[k + 1] - points_[k]).norm());
  const double cross = d1.cross(d2).norm();
  if (!(cross > 16.0 * std::numeric_limits<double>::epsilon() * degree() * leg * d2.norm()))
    return 0.0;
  return cross / (speed * speed * speed);
}

BezierCurve BezierCurve::derivative_curve(int order) const {
  const int n = degree();
  if (order <= 0) return *this;
  if (order > n) return BezierCurve();
  std::vector<Vec3> q = points_;
  double factor = 1.0;
  for (int r = 0; r < order; ++r) {
    factor *= n - r;
    for (int k = 0; k < n - r; ++k) q[k] = q[k + 1] - q[k];
  }
  q.resize(static_cast<size_t>(n - order + 1));
  for (Vec3& p : q) p *= factor;
  return BezierCurve(std::move(q));
}

std::pair<BezierCurve, BezierCurve> BezierCurve::split(double u) const {
  u = clamp01(u);
  const int n = degree();
  std::vector<Vec3> left(static_cast<size_t>(n + 1)), right(static_cast<size_t>(n + 1));
  std::vector<Vec3> buf = points_;
  // The left half takes the first point of each de Casteljau level, the right half the last.
  for (int r = 0; r <= n; ++r) {
    left[r] = buf[0];
    right[n - r] = buf[n - r];
    for (int k = 0; k < n - r; ++k) buf[k] = (1.0 - u) * buf[k] + u * buf[k + 1];
  }
  return {BezierCurve(std::move(left)), BezierCurve(std::move(right))};
}

BezierCurve BezierCurve::elevated() const {
  const int n = degree();
  if (n >= kMaxBezierDegree) return *this;
  std::vector<Vec3> q(static_cast<size_t>(n + 2));
  q.front() = points_.front();
  q.back() = points_.back();
  // Q_k = k/(n+1) P_{k-1} + (1 - k/(n+1)) P_k (Farin, "Curves and Surfaces for CAGD", 5.1).
  for (int k = 1; k <= n; ++k) {
    const double a = static_cast<double>(k) / (n + 1);
    q[k] = a * points_[k - 1] + (1.0 - a) * points_[k];
  }
  return BezierCurve(std::move(q));
}

Box3 BezierCurve::control_box() const noexcept {
  Box3 box;
  for (const Vec3& p : points_) box.extend(p);
  return box;
}

namespace {

// Minimum of the 1D Bernstein polynomial with coefficients c over its interval: by the convex
// hull property the polynomial lies within [min c, max c] and equals c.front() and c.back() at
// the ends, so a piece whose coefficient minimum is an end coefficient is settled; other pieces
// are halved (branch and bound), down to a width where the hull is tighter than `tolerance`.
double bernstein_min(std::vector<double> c, double best, double tolerance, int depth) {
  const double lo = *std::min_element(c.begin(), c.end());
  best = std::min({best, c.front(), c.back()});
  if (lo >= best - tolerance || depth > 60) return best;
  const size_t n = c.size() - 1;
  std::vector<double> left(n + 1), right(n + 1);
  for (size_t r = 0; r <= n; ++r) {
    left[r] = c[0];
    right[n - r] = c[n - r];
    for (size_t k = 0; k < n - r; ++k) c[k] = 0.5 * (c[k] + c[k + 1]);
  }
  best = std::min(best, left.back());
  best = bernstein_min(std::move(left), best, tolerance, depth + 1);
  return bernstein_min(std::move(right), best, tolerance, depth + 1);
}

}  // namespace

Box3 BezierCurve::bounding_box() const {
  Box3 box;
  const Box3 hull = control_box();
  const double extent = std::max((hull.max - hull.min).maxCoeff(), 1e-300);
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> c(points_.size());
    for (size_t k = 0; k < c.size(); ++k) c[k] = points_[k][axis];
    box.min[axis] = bernstein_min(c, c.front(), 1e-13 * extent, 0);
    for (double& x : c) x = -x;
    box.max[axis] = -bernstein_min(c, c.front(), 1e-13 * extent, 0);
  }
  return box;
}

}  // namespace flightpath

// Bézier curves of any degree in 3D (evaluate half): position by de Casteljau, derivatives,
// subdivision, degree elevation and a tight bounding box. Source: the seed note "Bézier curves"
// (Bourke 1989/1996); de Casteljau replaces its factorial blending, which divides by 1 - u and
// loses precision at high degree.
#pragma once

#include <utility>
#include <vector>

#include "flightpath/runtime/vec3.hpp"

namespace flightpath {

/// The largest degree evaluated without allocation (evaluation uses a stack buffer).
inline constexpr int kMaxBezierDegree = 255;

/// A Bézier curve B(u) = Σ_k C(n,k) u^k (1-u)^(n-k) P_k, u ∈ [0, 1], of degree n ≥ 0.
/// Immutable after construction; queries are const, noexcept and thread-safe.
class BezierCurve {
 public:
  /// A degree-0 curve at the origin.
  BezierCurve();
  /// Takes n + 1 ≥ 1 control points, n ≤ kMaxBezierDegree (an empty list becomes one point at
  /// the origin; a longer list is truncated — validate input before, as the reader does).
  explicit BezierCurve(std::vector<Vec3> control_points);

  int degree() const noexcept { return static_cast<int>(points_.size()) - 1; }
  const std::vector<Vec3>& control_points() const noexcept { return points_; }

  /// B(u) by de Casteljau; u is clamped to [0, 1]; exact at both ends. Does not allocate.
  Vec3 position(double u) const noexcept;
  /// The order-th derivative d^k B / du^k at u (order 0 is position; above the degree it is 0).
  /// Does not allocate.
  Vec3 derivative(double u, int order = 1) const noexcept;
  /// Curvature |B' × B''| / |B'|³ in 1/world units; 0 where the speed vanishes.
  double curvature(double u) const noexcept;

  /// The hodograph of the given order: a Bézier curve of degree n - order (degree 0 at the
  /// origin when order > n). Allocates.
  BezierCurve derivative_curve(int order = 1) const;
  /// The two halves [0, u] and [u, 1], each reparametrized to [0, 1]. Allocates.
  std::pair<BezierCurve, BezierCurve> split(double u) const;
  /// The same curve written with one more control point (degree n + 1). Allocates.
  BezierCurve elevated() const;
  /// The tightest axis-aligned box around B([0, 1]), to within 1e-12 of the curve's extent
  /// (convex-hull subdivision). Allocates.
  Box3 bounding_box() const;
  /// The box around the control points (contains the curve: convex hull property).
  Box3 control_box() const noexcept;

 private:
  std::vector<Vec3> points_;
};

}  // namespace flightpath

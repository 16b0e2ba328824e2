// Tensor-product Bézier patches: each row's Bernstein sum in v, then the column's in u (O(n) sums,
// bernstein.hpp); tessellation reduces the rows once per column of the grid.
#include "flightpath/runtime/bezier_surface.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "flightpath/runtime/bezier_curve.hpp"
#include "runtime/bernstein.hpp"

namespace flightpath {
namespace {

using Buffer = std::array<Vec3, kMaxBezierDegree + 1>;

// The Bernstein sum of b[0..n] at u, or of its first hodograph (n Δb, degree n - 1) when
// `derivative` is set (n ≥ 1).
Vec3 sum(const Vec3* b, int n, double u, bool derivative) noexcept {
  if (!derivative) return detail::bernstein_sum<Vec3>(n, u, [b](int k) { return b[k]; });
  if (n == 0) return Vec3::Zero();
  return n * detail::bernstein_sum<Vec3>(n - 1, u, [b](int k) { return Vec3(b[k + 1] - b[k]); });
}

double clamp01(double u) noexcept { return std::isnan(u) ? 0.0 : std::clamp(u, 0.0, 1.0); }

}  // namespace

BezierSurface::BezierSurface(int rows, int columns, std::vector<Vec3> points)
    : rows_(rows), columns_(columns), points_(std::move(points)) {
  if (rows_ < 1 || columns_ < 1 || rows_ > kMaxBezierDegree + 1 ||
      columns_ > kMaxBezierDegree + 1 ||
      points_.size() != static_cast<size_t>(rows_) * static_cast<size_t>(columns_)) {
    rows_ = columns_ = 1;
    points_.assign(1, Vec3::Zero());
  }
}

namespace {

// Row i reduced along v: Σ_j B_j(v) P_ij, or its v-derivative.
Vec3 row_value(const std::vector<Vec3>& pts, int cols, int i, double v, bool dv) noexcept {
  return sum(pts.data() + static_cast<std::ptrdiff_t>(i) * cols, cols - 1, v, dv);
}

// The (du, dv)-th partial derivative, du, dv ∈ {0, 1}: each row is reduced along v first, then
// the column of row values along u.
Vec3 partial(const std::vector<Vec3>& pts, int rows, int cols, double u, double v, bool du,
             bool dv) noexcept {
  Buffer column;
  for (int i = 0; i < rows; ++i) column[i] = row_value(pts, cols, i, v, dv);
  return sum(column.data(), rows - 1, u, du);
}

double control_scale(const std::vector<Vec3>& pts) noexcept {
  double scale = 0.0;
  for (const Vec3& p : pts) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  return scale;
}

// The threshold below which ∂B/∂u × ∂B/∂v counts as vanishing.
double degenerate_below(double scale) noexcept { return 1e-12 * std::max(scale * scale, 1e-300); }

}  // namespace

Vec3 BezierSurface::position(double u, double v) const noexcept {
  return partial(points_, rows_, columns_, clamp01(u), clamp01(v), false, false);
}
Vec3 BezierSurface::derivative_u(double u, double v) const noexcept {
  return partial(points_, rows_, columns_, clamp01(u), clamp01(v), true, false);
}
Vec3 BezierSurface::derivative_v(double u, double v) const noexcept {
  return partial(points_, rows_, columns_, clamp01(u), clamp01(v), false, true);
}

Vec3 BezierSurface::normal(double u, double v) const noexcept {
  u = clamp01(u);
  v = clamp01(v);
  Vec3 n = derivative_u(u, v).cross(derivative_v(u, v));
  const double eps = degenerate_below(control_scale(points_));
  // A collapsed edge or corner has a zero cross product; the normal there is the limit of the
  // normals just inside the patch, taken a small step towards the centre (the direction of the
  // limit does not depend on the step for polynomial patches, up to O(step)).
  for (double step = 1e-6; n.norm() <= eps && step <= 0.25; step *= 16.0) {
    const double uu = u + (u < 0.5 ? step : -step);
    const double vv = v + (v < 0.5 ? step : -step);
    n = derivative_u(uu, vv).cross(derivative_v(uu, vv));
  }
  const double len = n.norm();
  if (!(len > eps)) return Vec3::UnitZ();
  return n / len;
}

void BezierSurface::tessellate(int ri, int rj, std::vector<Vec3>* positions,
                               std::vector<Vec3>* normals) const {
  ri = std::max(ri, 2);
  rj = std::max(rj, 2);
  positions->resize(static_cast<size_t>(ri) * static_cast<size_t>(rj));
  normals->resize(positions->size());
  const double eps = degenerate_below(control_scale(points_));
  // Per grid column v_j the rows are reduced once (values and v-derivatives), then every vertex of
  // the column sums them along u: the same operations in the same order as position(u, v), so
  // the results are identical, at rows·columns + ri·rows work per column instead of ri times it.
  Buffer rows_at, rows_dv;
  for (int j = 0; j < rj; ++j) {
    const double v = j / static_cast<double>(rj - 1);
    for (int i = 0; i < rows_; ++i) {
      rows_at[i] = row_value(points_, columns_, i, v, false);
      rows_dv[i] = row_value(points_, columns_, i, v, true);
    }
    for (int i = 0; i < ri; ++i) {
      const double u = i / static_cast<double>(ri - 1);
      const size_t k = static_cast<size_t>(i) * static_cast<size_t>(rj) + static_cast<size_t>(j);
      (*positions)[k] = sum(rows_at.data(), rows_ - 1, u, false);
      const Vec3 n =
          sum(rows_at.data(), rows_ - 1, u, true).cross(sum(rows_dv.data(), rows_ - 1, u, false));
      const double len = n.norm();
      (*normals)[k] = len > eps ? Vec3(n / len) : normal(u, v);
    }
  }
}

}  // namespace flightpath

// Tensor-product Bézier patches: evaluation by de Casteljau over rows then the column.
#include "flightpath/runtime/bezier_surface.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "flightpath/runtime/bezier_curve.hpp"

namespace flightpath {
namespace {

using Buffer = std::array<Vec3, kMaxBezierDegree + 1>;

Vec3 de_casteljau(Buffer& b, int n, double u) noexcept {
  for (int r = 1; r <= n; ++r)
    for (int k = 0; k <= n - r; ++k) b[k] = (1.0 - u) * b[k] + u * b[k + 1];
  return b[0];
}

// Differentiates b[0..n] `order` ≤ n times in place (hodograph) and returns the new degree.
int hodograph(Buffer& b, int n, int order) noexcept {
  double factor = 1.0;
  for (int r = 0; r < order; ++r, --n) {
    factor *= n;
    for (int k = 0; k < n; ++k) b[k] = b[k + 1] - b[k];
  }
  for (int k = 0; k <= n; ++k) b[k] *= factor;
  return n;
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

// The (du, dv)-th partial derivative: each row is reduced along v first, then the column of
// row values along u.
Vec3 partial(const std::vector<Vec3>& pts, int rows, int cols, double u, double v, int du,
             int dv) noexcept {
  if (du >= rows || dv >= cols) return Vec3::Zero();
  Buffer row, column;
  for (int i = 0; i < rows; ++i) {
    std::copy_n(pts.begin() + static_cast<std::ptrdiff_t>(i) * cols, cols, row.begin());
    const int n = hodograph(row, cols - 1, dv);
    column[i] = de_casteljau(row, n, v);
  }
  const int m = hodograph(column, rows - 1, du);
  return de_casteljau(column, m, u);
}

}  // namespace

Vec3 BezierSurface::position(double u, double v) const noexcept {
  return partial(points_, rows_, columns_, clamp01(u), clamp01(v), 0, 0);
}
Vec3 BezierSurface::derivative_u(double u, double v) const noexcept {
  return partial(points_, rows_, columns_, clamp01(u), clamp01(v), 1, 0);
}
Vec3 BezierSurface::derivative_v(double u, double v) const noexcept {
  return partial(points_, rows_, columns_, clamp01(u), clamp01(v), 0, 1);
}

Vec3 BezierSurface::normal(double u, double v) const noexcept {
  u = clamp01(u);
  v = clamp01(v);
  Vec3 n = derivative_u(u, v).cross(derivative_v(u, v));
  double scale = 0.0;
  for (const Vec3& p : points_) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  const double eps = 1e-12 * std::max(scale * scale, 1e-300);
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
  for (int i = 0; i < ri; ++i) {
    const double u = i / static_cast<double>(ri - 1);
    for (int j = 0; j < rj; ++j) {
      const double v = j / static_cast<double>(rj - 1);
      const size_t k = static_cast<size_t>(i) * static_cast<size_t>(rj) + static_cast<size_t>(j);
      (*positions)[k] = position(u, v);
      (*normals)[k] = normal(u, v);
    }
  }
}

}  // namespace flightpath

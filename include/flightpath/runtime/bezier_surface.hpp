// Tensor-product Bézier surface patches (evaluate half), from the seed note "Bézier Surface"
// (Bourke 1996): B(u,v) = Σ_i Σ_j P_ij B_i^Ni(u) B_j^Nj(v), u, v ∈ [0, 1].
#pragma once

#include <vector>

#include "flightpath/runtime/vec3.hpp"

namespace flightpath {

/// An immutable Bézier patch over an (Ni+1)×(Nj+1) control grid, rows i, columns j (the seed's
/// inp[i][j]); Ni, Nj ≤ kMaxBezierDegree. Queries clamp u, v to [0, 1] and do not allocate.
class BezierSurface {
 public:
  /// A flat grid: `points` row-major, rows × columns entries (rows, columns ≥ 1).
  /// A wrong size gives a single point at the origin; validate before, as the reader does.
  BezierSurface(int rows, int columns, std::vector<Vec3> points);

  int degree_u() const noexcept { return rows_ - 1; }
  int degree_v() const noexcept { return columns_ - 1; }
  /// Control point P_ij, 0 ≤ i < rows, 0 ≤ j < columns.
  const Vec3& control_point(int i, int j) const noexcept {
    return points_[static_cast<size_t>(i * columns_ + j)];
  }

  /// B(u, v).
  Vec3 position(double u, double v) const noexcept;
  /// ∂B/∂u and ∂B/∂v at (u, v).
  Vec3 derivative_u(double u, double v) const noexcept;
  Vec3 derivative_v(double u, double v) const noexcept;
  /// Unit normal ∂B/∂u × ∂B/∂v, normalized. Where that cross product vanishes (a collapsed
  /// edge or corner), the limit from inside the patch is used; a fully degenerate patch (a point
  /// or a line) reports +Z.
  Vec3 normal(double u, double v) const noexcept;

  /// Positions and normals on an RI×RJ grid (RI, RJ ≥ 2), vertex (i, j) at u = i/(RI-1),
  /// v = j/(RJ-1), row-major (i outer). Allocates the output vectors.
  void tessellate(int ri, int rj, std::vector<Vec3>* positions, std::vector<Vec3>* normals) const;

 private:
  int rows_ = 1, columns_ = 1;
  std::vector<Vec3> points_;
};

}  // namespace flightpath

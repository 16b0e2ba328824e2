// BezierSurface against the seed's double sum, its edge curves and its degenerate corners.
#include "flightpath/runtime/bezier_surface.hpp"

#include <gtest/gtest.h>

#include "flightpath/runtime/bezier_curve.hpp"
#include "test_util.hpp"

namespace flightpath {
namespace {

BezierSurface random_surface(std::mt19937_64& rng, int rows, int cols) {
  return BezierSurface(rows, cols, test::random_points(rng, rows * cols));
}

TEST(BezierSurface, MatchesTheSeedDoubleSum) {
  std::mt19937_64 rng(21);
  const int ni = 5, nj = 4;
  const BezierSurface s = random_surface(rng, ni + 1, nj + 1);
  for (double u : {0.0, 0.13, 0.5, 0.9, 1.0}) {
    for (double v : {0.0, 0.31, 0.75, 1.0}) {
      Vec3 expected = Vec3::Zero();
      for (int ki = 0; ki <= ni; ++ki)
        for (int kj = 0; kj <= nj; ++kj)
          expected += s.control_point(ki, kj) * test::seed_bezier_blend(ki, u, ni) *
                      test::seed_bezier_blend(kj, v, nj);
      EXPECT_LT((s.position(u, v) - expected).norm(), 1e-14);
    }
  }
}

TEST(BezierSurface, EdgesAreTheBezierCurvesOfTheEdgeControlPoints) {
  std::mt19937_64 rng(22);
  const int rows = 4, cols = 6;
  const BezierSurface s = random_surface(rng, rows, cols);
  std::vector<Vec3> first_row, last_row, first_col, last_col;
  for (int j = 0; j < cols; ++j) first_row.push_back(s.control_point(0, j));
  for (int j = 0; j < cols; ++j) last_row.push_back(s.control_point(rows - 1, j));
  for (int i = 0; i < rows; ++i) first_col.push_back(s.control_point(i, 0));
  for (int i = 0; i < rows; ++i) last_col.push_back(s.control_point(i, cols - 1));
  for (double t = 0; t <= 1.0; t += 0.125) {
    EXPECT_LT((s.position(0, t) - BezierCurve(first_row).position(t)).norm(), 1e-14);
    EXPECT_LT((s.position(1, t) - BezierCurve(last_row).position(t)).norm(), 1e-14);
    EXPECT_LT((s.position(t, 0) - BezierCurve(first_col).position(t)).norm(), 1e-14);
    EXPECT_LT((s.position(t, 1) - BezierCurve(last_col).position(t)).norm(), 1e-14);
  }
  EXPECT_EQ(s.position(0, 0), s.control_point(0, 0));  // Corners interpolate.
  EXPECT_EQ(s.position(1, 1), s.control_point(rows - 1, cols - 1));
}

TEST(BezierSurface, PartialDerivativesMatchFiniteDifferences) {
  std::mt19937_64 rng(23);
  const BezierSurface s = random_surface(rng, 4, 3);
  const double h = 1e-6;
  for (double u : {0.2, 0.6}) {
    for (double v : {0.3, 0.8}) {
      const Vec3 fu = (s.position(u + h, v) - s.position(u - h, v)) / (2 * h);
      const Vec3 fv = (s.position(u, v + h) - s.position(u, v - h)) / (2 * h);
      EXPECT_LT((s.derivative_u(u, v) - fu).norm(), 1e-7);
      EXPECT_LT((s.derivative_v(u, v) - fv).norm(), 1e-7);
      const Vec3 n = s.normal(u, v);
      EXPECT_NEAR(n.norm(), 1.0, 1e-14);
      EXPECT_NEAR(n.dot(fu), 0.0, 1e-6);
      EXPECT_NEAR(n.dot(fv), 0.0, 1e-6);
    }
  }
}

TEST(BezierSurface, StaysInsideTheControlBox) {
  std::mt19937_64 rng(24);
  const BezierSurface s = random_surface(rng, 6, 5);
  Box3 box;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 5; ++j) box.extend(s.control_point(i, j));
  std::vector<Vec3> pos, nor;
  s.tessellate(30, 20, &pos, &nor);
  for (const Vec3& p : pos) EXPECT_TRUE(box.contains(p, 1e-14));
}

TEST(BezierSurface, CollapsedEdgeStillGetsTheLimitNormal) {
  // A cone-like patch: the whole first row collapses to the apex (0, 0, 1); the patch is the
  // upper side of a surface over the unit square, so the normal at the apex points up-ish and
  // equals the limit of nearby normals.
  std::vector<Vec3> pts;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      pts.push_back(i == 0 ? Vec3(0, 0, 1) : Vec3(i * (j - 1.0), i * 1.0, 1 - 0.5 * i));
  const BezierSurface s(3, 3, pts);
  EXPECT_EQ(s.derivative_v(0, 0.5), Vec3::Zero());  // Truly degenerate there.
  const Vec3 n = s.normal(0, 0.5);
  EXPECT_NEAR(n.norm(), 1.0, 1e-12);
  const Vec3 inside = s.normal(1e-4, 0.5);
  EXPECT_GT(n.dot(inside), 0.999);
  // A fully collapsed patch (one point) reports +Z, never NaN.
  const BezierSurface point(2, 2, std::vector<Vec3>(4, Vec3(1, 2, 3)));
  EXPECT_EQ(point.normal(0.5, 0.5), Vec3::UnitZ());
}

TEST(BezierSurface, TessellationGridIsRowMajorAtUniformParameters) {
  std::mt19937_64 rng(25);
  const BezierSurface s = random_surface(rng, 3, 4);
  std::vector<Vec3> pos, nor;
  s.tessellate(5, 7, &pos, &nor);
  ASSERT_EQ(pos.size(), 35u);
  EXPECT_EQ(pos[2 * 7 + 3], s.position(2 / 4.0, 3 / 6.0));
}

}  // namespace
}  // namespace flightpath

// The comparison measures against closed forms and an independent dense summation.
#include "flightpath/build/quality.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace flightpath {
namespace {

TEST(Quality, StraightLineHasNoCurvatureDeviationOrOvershoot) {
  const std::vector<Vec3> keys = {Vec3(0, 0, 0), Vec3(3, 0, 0)};
  const Path path({BezierCurve({keys[0], Vec3(1, 0, 0), Vec3(2, 0, 0), keys[1]})});
  const PathQuality q = measure_quality(path, keys);
  EXPECT_NEAR(q.length, 3.0, 1e-14);
  EXPECT_EQ(q.max_curvature, 0.0);
  EXPECT_EQ(q.bending_energy, 0.0);
  EXPECT_NEAR(q.max_deviation, 0.0, 1e-15);
  EXPECT_NEAR(q.overshoot, 0.0, 1e-15);
  EXPECT_EQ(q.cusps + q.loops + q.inflections, 0);
}

TEST(Quality, OvershootOfAStraightSegmentThatRunsPastItsKey) {
  // Handles push the curve past x = 1: x(t) = 3·1.5 t(1-t)² ... peaks beyond the end key.
  const std::vector<Vec3> keys = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
  const Path path({BezierCurve({keys[0], Vec3(0, 0, 0), Vec3(2, 0, 0), keys[1]})});
  // x(t) = 6t²(1-t) + t³ = 6t² - 5t³; max at t = 0.8: x = 3.84 - 2.56 = 1.28.
  EXPECT_NEAR(measure_quality(path, keys).overshoot, 0.28, 1e-4);
}

TEST(Quality, CircleLikeLoopAgainstDenseSummation) {
  // Four quarter arcs of radius 2 with the standard handle 4/3·tan(π/8): curvature ≈ 1/2 and
  // bending energy ≈ 2π·2·(1/2)² = π; checked against a trapezoid sum on 20000 points.
  const double r = 2.0, k = 4.0 / 3.0 * std::tan(M_PI / 8) * r;
  std::vector<BezierCurve> arcs;
  std::vector<Vec3> keys;
  for (int i = 0; i < 4; ++i) {
    const double a0 = i * M_PI / 2, a1 = (i + 1) * M_PI / 2;
    const Vec3 p0(r * std::cos(a0), r * std::sin(a0), 0), p3(r * std::cos(a1), r * std::sin(a1), 0);
    const Vec3 t0(-std::sin(a0), std::cos(a0), 0), t1(-std::sin(a1), std::cos(a1), 0);
    arcs.emplace_back(std::vector<Vec3>{p0, p0 + k * t0, p3 - k * t1, p3});
    keys.push_back(p0);
  }
  const Path path(arcs, true);
  const PathQuality q = measure_quality(path, keys);
  double length = 0, energy = 0;
  const int m = 20000;
  for (int j = 0; j < m; ++j) {
    const double u0 = 4.0 * j / m, u1 = 4.0 * (j + 1) / m;
    const double f0 = path.speed(u0), f1 = path.speed(u1);
    const double k0 = path.curvature(u0), k1 = path.curvature(u1);
    length += 0.5 * (f0 + f1) * (u1 - u0);
    energy += 0.5 * (k0 * k0 * f0 + k1 * k1 * f1) * (u1 - u0);
  }
  EXPECT_NEAR(q.length, length, 1e-7);
  EXPECT_NEAR(q.bending_energy, energy, 1e-7);
  EXPECT_NEAR(q.length, 2 * M_PI * r, 2e-3);
  EXPECT_NEAR(q.bending_energy, M_PI, 2e-2);
  EXPECT_NEAR(q.max_curvature, 1 / r, 5e-3);  // The cubic arc's curvature varies by 0.8%.
  EXPECT_EQ(q.loops + q.cusps + q.inflections, 0);
}

TEST(Quality, DetectsALoopAndACusp) {
  // (0,0) (2,1) (-1,1) (1,0) crosses itself at t = 0.5 ± √0.15 (closed form).
  const std::vector<Vec3> keys = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
  const Path loop({BezierCurve({keys[0], Vec3(2, 1, 0), Vec3(-1, 1, 0), keys[1]})});
  EXPECT_EQ(measure_quality(loop, keys).loops, 1);
  const double t = 0.5 + std::sqrt(0.15);
  EXPECT_LT((loop.position(t) - loop.position(1 - t)).norm(), 1e-12);
  // x = 0, 1, 1, 0 moves out and straight back: x(t) = 3t(1 - t), speed 0 at t = 1/2.
  const Path cusp({BezierCurve({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 0)})});
  EXPECT_EQ(measure_quality(cusp, {Vec3(0, 0, 0), Vec3(0, 1e-9, 0)}).cusps, 1);
  const Path arc({BezierCurve({Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0), Vec3(1, 0, 0)})});
  const PathQuality qa = measure_quality(arc, keys);
  EXPECT_EQ(qa.loops + qa.cusps, 0);
}

}  // namespace
}  // namespace flightpath

// The cubic fast path against the Bernstein form and the seed's CubicBezier.
#include "flightpath/runtime/cubic_segment.hpp"

#include <gtest/gtest.h>

#include "flightpath/runtime/bezier_curve.hpp"
#include "test_util.hpp"

namespace flightpath {
namespace {

TEST(CubicSegment, PowerBasisAgreesWithBernsteinTo1e15Relative) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const auto p = test::random_points(rng, 4, trial % 2 ? 1.0 : 1e6);
    const CubicSegment c(p[0], p[1], p[2], p[3]);
    double scale = 0;
    for (const Vec3& q : p) scale = std::max(scale, q.norm());
    for (int s = 0; s <= 64; ++s) {
      const double t = s / 64.0;
      EXPECT_LE((c.position(t) - c.position_bernstein(t)).norm(), 2e-15 * scale);  // ~1.1e-15 seen.
    }
  }
}

TEST(CubicSegment, MatchesSeedCubicBezierCoefficients) {
  const Vec3 p0(0, 0, 1), p1(0.5, 0, 1), p2(1, 0, 0.5), p3(1, 0, 0);  // The seed's example 1.
  const CubicSegment c(p0, p1, p2, p3);
  const Vec3 cc = 3 * (p1 - p0), b = 3 * (p2 - p1) - cc, a = p3 - p0 - cc - b;
  EXPECT_EQ(c.a(), a);
  EXPECT_EQ(c.b(), b);
  EXPECT_EQ(c.c(), cc);
  EXPECT_EQ(c.position(0.0), p0);
  EXPECT_EQ(c.position(1.0), p3);
}

TEST(CubicSegment, DerivativesMatchTheGeneralCurve) {
  std::mt19937_64 rng(12);
  const auto p = test::random_points(rng, 4);
  const CubicSegment c(p[0], p[1], p[2], p[3]);
  const BezierCurve g(p);
  for (double t : {0.0, 0.2, 0.5, 0.77, 1.0}) {
    EXPECT_LT((c.first_derivative(t) - g.derivative(t, 1)).norm(), 1e-14);
    EXPECT_LT((c.second_derivative(t) - g.derivative(t, 2)).norm(), 1e-13);
    EXPECT_LT((c.third_derivative() - g.derivative(t, 3)).norm(), 1e-13);
    EXPECT_NEAR(c.curvature(t), g.curvature(t), 1e-12 * (1 + g.curvature(t)));
  }
}

TEST(CubicSegment, BernsteinDerivativesAreExactAtTheEnds) {
  std::mt19937_64 rng(13);
  for (int trial = 0; trial < 200; ++trial) {
    const auto p = test::random_points(rng, 4, trial % 2 ? 1.0 : 1e6);
    const CubicSegment c(p[0], p[1], p[2], p[3]);
    const BezierCurve g(p);
    // The end-point forms, computed from the control points alone.
    EXPECT_EQ(c.derivative_bernstein(0.0, 1), 3.0 * (p[1] - p[0]));
    EXPECT_EQ(c.derivative_bernstein(1.0, 1), 3.0 * (p[3] - p[2]));
    double scale = 0;
    for (const Vec3& q : p) scale = std::max(scale, q.norm());
    for (double t : {0.0, 0.1, 0.5, 0.9, 1.0})
      for (int order = 1; order <= 3; ++order)
        EXPECT_LE((c.derivative_bernstein(t, order) - g.derivative(t, order)).norm(),
                  1e-13 * scale);
  }
}

TEST(CubicSegment, CurvatureOfAStraightSegmentIsZeroAndOfADegeneratePointToo) {
  const CubicSegment line(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0));
  EXPECT_EQ(line.curvature(0.4), 0.0);
  const CubicSegment point(Vec3(1, 1, 1), Vec3(1, 1, 1), Vec3(1, 1, 1), Vec3(1, 1, 1));
  EXPECT_EQ(point.curvature(0.5), 0.0);
  EXPECT_EQ(point.speed(0.5), 0.0);
}

TEST(CubicSegment, CurvatureOfALineNearAStopIsZeroNotRoundingOverTheSpeedCubed) {
  // A closed two-key Catmull–Rom loop: each segment a line from rest to rest (p0 = p1, p2 = p3)
  // in a direction of no special axis, where p' × p'' is rounding alone. At t = 2·10⁻¹⁰ that
  // rounding over |p'|³ read 399 (a lateral acceleration twice a limit the motion held).
  const Vec3 a(0.15909298075699688, 0.13546687125831666, -0.1723452069721013),
      b(0.1583216604197645, 0.16898827521201837, 0.037124256347796876);
  const CubicSegment line(b, b, a, a);
  for (const double t : {2e-10, 1e-7, 1e-3, 0.5, 1.0 - 1e-7})
    EXPECT_EQ(line.curvature(t), 0.0) << t;
  const BezierCurve general({b, b, a, a});
  for (const double t : {2e-10, 1e-7, 0.5}) EXPECT_EQ(general.curvature(t), 0.0) << t;
  // A curved segment keeps its curvature near its stop: the quarter circle's Bézier with a
  // zero-length first handle, against the curvature of its own derivatives in long double.
  const CubicSegment bend(Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0));
  for (const double t : {1e-7, 1e-3, 0.5}) {
    const long double v = 1.0L - t;
    const long double dx = 6.0L * t * v, dy = 3.0L * t * t;  // p' = 3(2t(1 − t) e_x + t² e_y).
    const long double ddx = 6.0L - 12.0L * t, ddy = 6.0L * t;
    const long double speed = std::sqrt(dx * dx + dy * dy);
    const long double exact = std::abs(dx * ddy - dy * ddx) / (speed * speed * speed);
    EXPECT_NEAR(bend.curvature(t) / static_cast<double>(exact), 1.0, 1e-9) << t;
  }
}

}  // namespace
}  // namespace flightpath

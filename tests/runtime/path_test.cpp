// Path: segment lookup, the cubic fast path and mixed-degree chains.
#include "flightpath/runtime/path.hpp"

#include <gtest/gtest.h>

#include "test_util.hpp"

namespace flightpath {
namespace {

Path seed_example_2() {
  return Path({BezierCurve({Vec3(0, 0, 1), Vec3(0.5, 0, 1), Vec3(1, 0, 0.5), Vec3(1, 0, 0)}),
               BezierCurve({Vec3(1, 0, 0), Vec3(1, 0, -0.5), Vec3(2, 0, 0), Vec3(2, 0, 0.5)})});
}

TEST(Path, GlobalParameterCoversOneUnitPerSegment) {
  const Path p = seed_example_2();
  EXPECT_EQ(p.segment_count(), 2);
  EXPECT_EQ(p.position(0.0), Vec3(0, 0, 1));
  EXPECT_EQ(p.position(1.0), Vec3(1, 0, 0));
  EXPECT_EQ(p.position(2.0), Vec3(2, 0, 0.5));
  EXPECT_EQ(p.position(-5.0), Vec3(0, 0, 1));  // Clamped.
  EXPECT_EQ(p.position(7.0), Vec3(2, 0, 0.5));
  EXPECT_LT((p.position(1.5) - p.segment(1).position(0.5)).norm(), 1e-15);
  int i;
  double t;
  p.locate(2.0, &i, &t);
  EXPECT_EQ(i, 1);
  EXPECT_EQ(t, 1.0);
}

TEST(Path, LowDegreesUseTheCubicFastPathWithoutChangingTheCurve) {
  std::mt19937_64 rng(31);
  const auto q = test::random_points(rng, 3);
  const auto h = test::random_points(rng, 6);
  std::vector<Vec3> high = h;
  high.front() = q.back();
  const Path p({BezierCurve({q[0], q[1]}), BezierCurve({q[1], q[2]}), BezierCurve(high)});
  EXPECT_TRUE(p.is_cubic(0));
  EXPECT_FALSE(p.is_cubic(2));
  for (double u = 0; u <= 3.0; u += 0.0625) {
    int i;
    double t;
    p.locate(u, &i, &t);
    EXPECT_LT((p.position(u) - p.segment(i).position(t)).norm(), 1e-15);
    EXPECT_LT((p.derivative(u, 1) - p.segment(i).derivative(t, 1)).norm(), 1e-14);
  }
}

TEST(Path, TangentIsDefinedWhereTheSpeedVanishes) {
  // Collapsed handles: p1 = p0 and p2 = p3, so the speed is zero at both ends.
  const Path p({BezierCurve({Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(1, 1, 0)})});
  EXPECT_EQ(p.speed(0.0), 0.0);
  EXPECT_LT((p.tangent(0.0) - Vec3(1, 1, 0).normalized()).norm(), 1e-15);
  EXPECT_LT((p.tangent(1.0) - Vec3(1, 1, 0).normalized()).norm(), 1e-15);
  const Path point;
  EXPECT_EQ(point.tangent(0.0), Vec3::UnitX());
}

TEST(Path, BatchPositionsEqualSingleQueries) {
  const Path p = seed_example_2();
  std::vector<double> u = {0.0, 0.3, 1.0, 1.7, 2.0};
  std::vector<Vec3> out(u.size());
  p.positions(u, out);
  for (size_t k = 0; k < u.size(); ++k) EXPECT_EQ(out[k], p.position(u[k]));
}

}  // namespace
}  // namespace flightpath

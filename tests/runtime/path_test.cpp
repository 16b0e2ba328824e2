// Path: segment lookup, the cubic fast path and mixed-degree chains.
#include "flightpath/runtime/path.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "runtime/path_lines.hpp"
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

// The limit direction where the speed vanishes, from the control points alone: a cubic that
// arrives at p3 with p2 = p3 arrives along p3 − p1 (B'(1 − h) = 6h(p3 − p1) + O(h²)); with
// p1 = p2 = p3 along p3 − p0; one that leaves p0 with p1 = p0 leaves along p2 − p0. In general
// the first control point that differs from the end one gives the direction.
TEST(Path, TangentAtAClampedEndIsTheLimitDirectionOnRandomSegments) {
  std::mt19937_64 rng(17);
  double worst = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double scale = std::pow(10.0, (trial % 7) - 3);
    auto p = test::random_points(rng, 4, scale);
    // Far from the origin too: the power-basis sum at t = 1 then leaves more rounding.
    const Vec3 offset = (trial % 3 == 0 ? 1e4 * scale : 0.0) * Vec3(1, -2, 3);
    for (Vec3& q : p) q += offset;
    p[2] = p[3];                      // Clamped end.
    if (trial % 4 == 1) p[1] = p[0];  // Clamped start too.
    const Path path({BezierCurve({p[0], p[1], p[2], p[3]})});
    const Vec3 arrive = (p[3] - p[1]).normalized();
    const Vec3 leave = (trial % 4 == 1 ? p[2] - p[0] : p[1] - p[0]).normalized();
    worst =
        std::max({worst, (path.tangent(1.0) - arrive).norm(), (path.tangent(0.0) - leave).norm()});
    // Just inside the end the ordinary direction agrees with the limit (continuity).
    EXPECT_LT((path.tangent(1.0 - 1e-9) - arrive).norm(), 1e-6) << trial;
  }
  EXPECT_LT(worst, 1e-14);
}

TEST(Path, TangentUsesTheNextNonVanishingDerivativeAtAnyDegree) {
  const Vec3 a(0, 0, 0), b(1, 2, 0), c(3, 1, 1);
  // p1 = p2 = p3: B'(1) = B''(1) = 0 and B'(1 − h) ∝ h²(p3 − p0), arriving along c − a.
  const Path cubic({BezierCurve({a, c, c, c})});
  EXPECT_LT((cubic.tangent(1.0) - (c - a).normalized()).norm(), 1e-15);
  // A degree-6 segment whose last four points coincide arrives along p6 − p2.
  const Path high({BezierCurve({a, b, b, c, c, c, c})});
  EXPECT_FALSE(high.is_cubic(0));
  EXPECT_LT((high.tangent(1.0) - (c - b).normalized()).norm(), 1e-15);
  EXPECT_LT((high.tangent(0.0) - (b - a).normalized()).norm(), 1e-15);
  // A hairpin at a join: the second segment leaves its start with p1 = p0, along p2 − p0.
  const Path hairpin({BezierCurve({a, b, c, c}), BezierCurve({c, c, b, a})});
  EXPECT_LT((hairpin.tangent(1.0) - (b - c).normalized()).norm(), 1e-15);
  EXPECT_LT((hairpin.tangent(0.999999) - (c - b).normalized()).norm(), 1e-5);
  // A zero-length segment takes the direction its neighbour leaves (or arrives) along.
  const Path gap({BezierCurve({a, b, c, c}), BezierCurve({c, c, c, c}), BezierCurve({c, a, b, b})});
  EXPECT_LT((gap.tangent(1.5) - (a - c).normalized()).norm(), 1e-15);
  const Path gap_end({BezierCurve({a, b, c, c}), BezierCurve({c, c, c, c})});
  EXPECT_LT((gap_end.tangent(2.0) - (c - b).normalized()).norm(), 1e-15);
}

TEST(Path, TheTurnAtAJoinIsTheStepInDirection) {
  const Vec3 a(0, 0, 0), b(1, 2, 0), c(3, 1, 1);
  // A hairpin: arrives along c − b, leaves along b − c, a step of 2 (the velocity reverses).
  const Path hairpin({BezierCurve({a, b, c, c}), BezierCurve({c, c, b, a})});
  EXPECT_LT((hairpin.turn_at(1) - 2.0 * (b - c).normalized()).norm(), 1e-15);
  EXPECT_TRUE(hairpin.is_corner(1));
  // Two lines at a right angle: |T⁺ − T⁻| = √2.
  const Path bend(
      {BezierCurve({a, Vec3(10, 0, 0)}), BezierCurve({Vec3(10, 0, 0), Vec3(10, 10, 0)})});
  EXPECT_NEAR(bend.turn_at(1).norm(), std::sqrt(2.0), 1e-15);
  EXPECT_TRUE(bend.is_corner(1));
  // A C¹ join (mirrored handles) and the ends, which are no joins, do not turn.
  const Path smooth(
      {BezierCurve({a, b, c - Vec3(1, 0, 0), c}), BezierCurve({c, c + Vec3(1, 0, 0), b, a})});
  EXPECT_LT(smooth.turn_at(1).norm(), 1e-15);
  EXPECT_FALSE(smooth.is_corner(1));
  EXPECT_FALSE(hairpin.is_corner(0));
  EXPECT_FALSE(hairpin.is_corner(2));
}

// A segment on a line runs straight or turns back where its derivative along the line changes
// sign: the quadratic 0 → 10 → 0 at t = 1/2, the cubic 0, 10, −10, 0 (steps 10, −20, 10: the
// derivative 60t² − 60t + 10) at (3 ∓ √3)/6; slanted and at 10¹² the same, to the rounding of
// t; a repeated key's zero handle on a line is straight, a curve neither.
TEST(Path, ASegmentOnALineRunsStraightOrTurnsBackWhereItsDerivativeChangesSign) {
  const Vec3 x(1, 0, 0), slant = Vec3(3, -7, 2).normalized();
  for (const Vec3& dir : {x, slant}) {
    for (const double offset : {0.0, 1e12}) {
      const Vec3 o = Vec3::Constant(offset);
      const Path out_and_back({BezierCurve({o, o + 10 * dir, o})});
      const std::vector<double> once = detail::reversals(out_and_back);
      ASSERT_EQ(once.size(), 1u);
      EXPECT_NEAR(once[0], 0.5, 1e-12);
      EXPECT_FALSE(detail::runs_straight(out_and_back, 0));
      const Path twice(
          {BezierCurve({o, o + 10 * dir, o - 10 * dir, o}), BezierCurve({o, o + dir})});
      const std::vector<double> both = detail::reversals(twice);
      ASSERT_EQ(both.size(), 2u);
      EXPECT_NEAR(both[0], (3 - std::sqrt(3.0)) / 6, 1e-12);
      EXPECT_NEAR(both[1], (3 + std::sqrt(3.0)) / 6, 1e-12);
      EXPECT_TRUE(detail::runs_straight(twice, 1));
      const Path held({BezierCurve({o, o + 3 * dir, o + 10 * dir, o + 10 * dir})});
      EXPECT_TRUE(detail::runs_straight(held, 0));
      EXPECT_TRUE(detail::reversals(held).empty());
    }
  }
  const Path curve({BezierCurve({Vec3(0, 0, 0), Vec3(10, 10, 0), Vec3(0, 10, 0), Vec3(10, 0, 0)})});
  EXPECT_FALSE(detail::runs_straight(curve, 0));
  EXPECT_TRUE(detail::reversals(curve).empty());  // Its cusp at t = 1/2 is off a line.
  // Two reversals 0.008 apart in t (a reviewer's: steps 10, −10.956, 12, both inside one of the
  // 64 spans the search sampled, so neither was found): the derivative 3·(b₀(1−t)² + 2b₁t(1−t) +
  // b₂t²) has the roots of 43.912t² − 41.912t + 10 = 0.
  const Path wiggle(
      {BezierCurve({Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(-0.956, 0, 0), Vec3(11.044, 0, 0)})});
  const std::vector<double> pair = detail::reversals(wiggle);
  ASSERT_EQ(pair.size(), 2u);
  const double a = 43.912, b = -41.912, c = 10.0, root = std::sqrt(b * b - 4 * a * c);
  EXPECT_NEAR(pair[0], (-b - root) / (2 * a), 1e-12);
  EXPECT_NEAR(pair[1], (-b + root) / (2 * a), 1e-12);
}

TEST(Path, CurvatureAtAVanishingSpeedIsZeroNotRoundingNoise) {
  // At a clamped end the speed is exactly 0 in the Bernstein form; the power-basis sum would
  // leave ~1e-15 and a curvature of ~1e30.
  std::mt19937_64 rng(19);
  for (int trial = 0; trial < 200; ++trial) {
    auto p = test::random_points(rng, 4, 100.0);
    p[2] = p[3];
    const CubicSegment c(p[0], p[1], p[2], p[3]);
    EXPECT_EQ(c.curvature(1.0), 0.0);
    EXPECT_EQ(c.derivative_bernstein(1.0, 1), Vec3::Zero());
  }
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

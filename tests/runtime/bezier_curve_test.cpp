// BezierCurve against the seed's formulas, exact references and its defining properties.
#include "flightpath/runtime/bezier_curve.hpp"

#include <gtest/gtest.h>

#include "test_util.hpp"

namespace flightpath {
namespace {

using test::random_points;
using test::seed_bezier_blend;

TEST(BezierCurve, MatchesSeedBlendingFunctionAtLowDegrees) {
  std::mt19937_64 rng(1);
  for (int n = 0; n <= 8; ++n) {
    const std::vector<Vec3> p = random_points(rng, n + 1);
    const BezierCurve curve(p);
    for (int s = 0; s <= 16; ++s) {
      const double u = s / 16.0;
      Vec3 expected = Vec3::Zero();
      for (int k = 0; k <= n; ++k) expected += seed_bezier_blend(k, u, n) * p[k];
      EXPECT_LT((curve.position(u) - expected).norm(), 1e-14) << "n=" << n << " u=" << u;
    }
  }
}

TEST(BezierCurve, MatchesSeedBezier3AndBezier4ClosedForms) {
  std::mt19937_64 rng(2);
  const std::vector<Vec3> p = random_points(rng, 4);
  const BezierCurve quad({p[0], p[1], p[2]});
  const BezierCurve cubic(p);
  for (int s = 0; s <= 20; ++s) {
    const double mu = s / 20.0, mum1 = 1 - mu;
    // Bezier3 and Bezier4 from the seed, term by term.
    const Vec3 b3 = p[0] * mum1 * mum1 + 2 * p[1] * mum1 * mu + p[2] * mu * mu;
    const Vec3 b4 = mum1 * mum1 * mum1 * p[0] + 3 * mu * mum1 * mum1 * p[1] +
                    3 * mu * mu * mum1 * p[2] + mu * mu * mu * p[3];
    EXPECT_LT((quad.position(mu) - b3).norm(), 1e-15);
    EXPECT_LT((cubic.position(mu) - b4).norm(), 1e-15);
  }
}

TEST(BezierCurve, InterpolatesEndPointsExactly) {
  std::mt19937_64 rng(3);
  for (int n : {0, 1, 2, 3, 7, 40, 60}) {
    const std::vector<Vec3> p = random_points(rng, n + 1, 100.0);
    const BezierCurve curve(p);
    EXPECT_EQ(curve.position(0.0), p.front());
    EXPECT_EQ(curve.position(1.0), p.back());  // The seed's general routine cannot do this.
  }
}

TEST(BezierCurve, DegreeZeroAndOneAreAPointAndALine) {
  const BezierCurve point({Vec3(1, 2, 3)});
  EXPECT_EQ(point.position(0.3), Vec3(1, 2, 3));
  EXPECT_EQ(point.derivative(0.3), Vec3::Zero());
  const BezierCurve line({Vec3(0, 0, 0), Vec3(2, 4, 6)});
  EXPECT_LT((line.position(0.25) - Vec3(0.5, 1, 1.5)).norm(), 1e-15);
  EXPECT_LT((line.derivative(0.7) - Vec3(2, 4, 6)).norm(), 1e-15);
}

// Exact reference for degree 60: Σ C(60,k) u^k (1-u)^(60-k) P_k in long double with a dyadic u
// (so 1 - u is exact) and exact binomials (C(60,30) < 2^64 fits a long double mantissa).
TEST(BezierCurve, Degree60AgainstLongDoubleReference) {
  std::mt19937_64 rng(4);
  const int n = 60;
  const std::vector<Vec3> p = random_points(rng, n + 1, 10.0);
  const BezierCurve curve(p);
  std::vector<long double> binom(n + 1);
  binom[0] = 1;
  for (int k = 1; k <= n; ++k) binom[k] = binom[k - 1] * (n - k + 1) / k;
  double worst = 0.0, worst_seed = 0.0;
  for (int s = 1; s < 64; ++s) {
    const long double u = s / 64.0L;
    for (int axis = 0; axis < 3; ++axis) {
      long double ref = 0, seed = 0;
      for (int k = 0; k <= n; ++k) {
        ref += binom[k] * std::pow(u, k) * std::pow(1 - u, n - k) * p[k][axis];
        seed += seed_bezier_blend(k, static_cast<double>(u), n) * p[k][axis];
      }
      worst = std::max(worst, std::abs(static_cast<double>(ref) - curve.position(u)[axis]));
      worst_seed = std::max(worst_seed, std::abs(static_cast<double>(ref - seed)));
    }
  }
  EXPECT_LT(worst, 1e-14);  // Control points are O(10): a few ulps.
  RecordProperty("seed_formula_error", std::to_string(worst_seed));
}

TEST(BezierCurve, DerivativesMatchFiniteDifferencesAndHodograph) {
  std::mt19937_64 rng(5);
  for (int n : {1, 2, 3, 5, 12}) {
    const BezierCurve c(random_points(rng, n + 1));
    const BezierCurve d1 = c.derivative_curve(1), d2 = c.derivative_curve(2);
    EXPECT_EQ(d1.degree(), n - 1);
    for (double u : {0.1, 0.37, 0.5, 0.83}) {
      const double h = 1e-5;
      const Vec3 fd = (c.position(u + h) - c.position(u - h)) / (2 * h);
      EXPECT_LT((c.derivative(u, 1) - fd).norm(), 1e-8 * (1 + fd.norm()));
      EXPECT_LT((c.derivative(u, 1) - d1.position(u)).norm(), 1e-12);
      if (n >= 2) {
        EXPECT_LT((c.derivative(u, 2) - d2.position(u)).norm(), 1e-11);
        const Vec3 fd2 = (c.derivative(u + h, 1) - c.derivative(u - h, 1)) / (2 * h);
        EXPECT_LT((c.derivative(u, 2) - fd2).norm(), 1e-6 * (1 + fd2.norm()));
      }
    }
    EXPECT_EQ(c.derivative(0.5, n + 1), Vec3::Zero());
  }
}

TEST(BezierCurve, SplitHalvesReEvaluateTheOriginal) {
  std::mt19937_64 rng(6);
  for (int n : {1, 3, 6, 20}) {
    const BezierCurve c(random_points(rng, n + 1));
    for (double at : {0.25, 0.5, 0.9}) {
      const auto [left, right] = c.split(at);
      for (int s = 0; s <= 10; ++s) {
        const double t = s / 10.0;
        EXPECT_LT((left.position(t) - c.position(at * t)).norm(), 1e-14);
        EXPECT_LT((right.position(t) - c.position(at + (1 - at) * t)).norm(), 1e-14);
      }
    }
  }
}

TEST(BezierCurve, DegreeElevationLeavesTheCurveUnchanged) {
  std::mt19937_64 rng(7);
  for (int n : {0, 1, 3, 10}) {
    const BezierCurve c(random_points(rng, n + 1));
    BezierCurve e = c.elevated();
    EXPECT_EQ(e.degree(), n + 1);
    e = e.elevated();
    for (int s = 0; s <= 20; ++s)
      EXPECT_LT((e.position(s / 20.0) - c.position(s / 20.0)).norm(), 1e-14);
  }
}

TEST(BezierCurve, StaysInsideTheConvexHullOfItsControlPoints) {
  // The curve is a convex combination of the control points: every point lies in their box
  // and on the inner side of every supporting plane through the extreme control point.
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<Vec3> p = random_points(rng, 2 + trial % 9);
    const BezierCurve c(p);
    const std::vector<Vec3> dirs = random_points(rng, 16);
    for (int s = 0; s <= 50; ++s) {
      const Vec3 x = c.position(s / 50.0);
      for (const Vec3& d : dirs) {
        double hi = -1e300;
        for (const Vec3& q : p) hi = std::max(hi, q.dot(d));
        EXPECT_LE(x.dot(d), hi + 1e-14);
      }
    }
  }
}

TEST(BezierCurve, BoundingBoxIsTightAndContainsTheCurve) {
  std::mt19937_64 rng(9);
  for (int n : {1, 2, 3, 5, 9}) {
    const BezierCurve c(random_points(rng, n + 1));
    const Box3 box = c.bounding_box();
    Box3 dense;
    for (int s = 0; s <= 20000; ++s) dense.extend(c.position(s / 20000.0));
    EXPECT_TRUE(box.contains(dense.min, 1e-12));
    EXPECT_TRUE(box.contains(dense.max, 1e-12));
    // Dense sampling reaches within O(h²) of the true extremes.
    EXPECT_LT((box.min - dense.min).cwiseAbs().maxCoeff(), 1e-7);
    EXPECT_LT((box.max - dense.max).cwiseAbs().maxCoeff(), 1e-7);
  }
  // A closed form: the parabola (0,0) (1,2) (2,0) peaks at y = 1.
  const Box3 b = BezierCurve({Vec3(0, 0, 0), Vec3(1, 2, 0), Vec3(2, 0, 0)}).bounding_box();
  EXPECT_NEAR(b.max.y(), 1.0, 1e-12);
  EXPECT_NEAR(b.min.y(), 0.0, 1e-15);
}

TEST(BezierCurve, CurvatureOfAQuadraticAtItsVertex) {
  // y = x² as the Bézier (−1,1) (0,−1) (1,1): B(u) = (2u − 1, (2u − 1)²); κ at x = 0 is 2.
  const BezierCurve c({Vec3(-1, 1, 0), Vec3(0, -1, 0), Vec3(1, 1, 0)});
  EXPECT_NEAR(c.curvature(0.5), 2.0, 1e-14);
}

}  // namespace
}  // namespace flightpath

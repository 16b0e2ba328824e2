// Tangent strategies: interpolation, continuity, hand-computed handles, independent
// formulations (Barry–Goldman for Catmull–Rom, a dense solve for the natural spline) and the
// degenerate keyframe sets.
#include "flightpath/build/tangents.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "flightpath/runtime/arc_length.hpp"
#include "test_util.hpp"

namespace flightpath {
namespace {

std::vector<Keyframe> keys_of(const std::vector<Vec3>& p) {
  std::vector<Keyframe> k(p.size());
  for (size_t i = 0; i < p.size(); ++i) k[i].position = p[i];
  return k;
}

Path build(const std::vector<Vec3>& p, TangentStrategy s, bool closed = false, double alpha = 0.5,
           EndCondition ends = EndCondition::kNatural) {
  TangentOptions o;
  o.strategy = s;
  o.alpha = alpha;
  o.ends = ends;
  Result<Path> r = build_path(keys_of(p), closed, o);
  EXPECT_TRUE(r.ok());
  return r.ok() ? r.value() : Path();
}

const Vec3& cp(const Path& path, int segment, int k) {
  return path.segment(segment).control_points()[static_cast<size_t>(k)];
}

double scale_of(const std::vector<Vec3>& p) {
  double s = 0;
  for (const Vec3& x : p) s = std::max(s, x.cwiseAbs().maxCoeff());
  return s;
}

void expect_finite(const Path& path) {
  for (int i = 0; i < path.segment_count(); ++i) {
    for (const Vec3& q : path.segment(i).control_points()) ASSERT_TRUE(q.allFinite());
    for (int k = 0; k <= 16; ++k) {
      const double u = i + k / 16.0;
      ASSERT_TRUE(path.position(u).allFinite());
      ASSERT_TRUE(path.tangent(u).allFinite());
      ASSERT_TRUE(std::isfinite(path.curvature(u)));
    }
    ASSERT_TRUE(std::isfinite(segment_arc_length(path, i)));
  }
}

TEST(Tangents, EveryStrategyInterpolatesTheKeys) {
  std::mt19937_64 rng(41);
  for (TangentStrategy s : all_strategies()) {
    for (bool closed : {false, true}) {
      const auto p = test::random_points(rng, 7, 10.0);
      const Path path = build(p, s, closed);
      EXPECT_EQ(path.segment_count(), closed ? 7 : 6);
      for (size_t i = 0; i < p.size(); ++i)
        EXPECT_LT((path.position(static_cast<double>(i)) - p[i]).norm(), 1e-12 * scale_of(p))
            << strategy_name(s);
      if (closed) {
        EXPECT_LT((path.position(path.u_max()) - p[0]).norm(), 1e-12 * scale_of(p));
      }
    }
  }
}

// At every join (and the seam of a closed path) the incoming and outgoing derivatives point the
// same way (G1); `c1` also asks for equal length (C1 in u).
void expect_joins(const Path& path, bool c1, const char* name) {
  const int n = path.segment_count();
  const int joins = path.closed() ? n : n - 1;
  for (int j = 0; j < joins; ++j) {
    const int a = j, b = (j + 1) % n;
    const Vec3 in = path.segment(a).derivative(1.0, 1), out = path.segment(b).derivative(0.0, 1);
    ASSERT_GT(in.norm(), 0.0) << name;
    EXPECT_GT(in.normalized().dot(out.normalized()), 1.0 - 1e-12) << name << " join " << j;
    if (c1) {
      EXPECT_LT((in - out).norm(), 1e-12 * (1 + in.norm())) << name << " join " << j;
    }
  }
}

TEST(Tangents, JoinsAreG1AndC1WherePromised) {
  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 10; ++trial) {
    const auto p = test::random_points(rng, 6, 5.0);
    for (bool closed : {false, true}) {
      expect_joins(build(p, TangentStrategy::kNaive, closed), true, "naive");
      expect_joins(build(p, TangentStrategy::kCross, closed), true, "cross");
      expect_joins(build(p, TangentStrategy::kBisect, closed), true, "bisect");
      expect_joins(build(p, TangentStrategy::kBisectLimited, closed), true, "bisect-limited");
      expect_joins(build(p, TangentStrategy::kCatmullRom, closed, 0.0), true, "uniform CR");
      expect_joins(build(p, TangentStrategy::kCatmullRom, closed, 0.5), false, "centripetal CR");
      expect_joins(build(p, TangentStrategy::kCatmullRom, closed, 1.0), false, "chordal CR");
      expect_joins(build(p, TangentStrategy::kKochanekBartels, closed), true, "KB");
      expect_joins(build(p, TangentStrategy::kNatural, closed, 0.0), true, "natural");
      expect_joins(build(p, TangentStrategy::kNatural, closed, 0.5), false, "natural a=.5");
    }
  }
}

TEST(Tangents, NaturalSplineIsC2AtEveryJoinAndFlatAtTheEnds) {
  std::mt19937_64 rng(43);
  for (double alpha : {0.0, 0.5, 1.0}) {
    for (bool closed : {false, true}) {
      const auto p = test::random_points(rng, 8, 3.0);
      const Path path = build(p, TangentStrategy::kNatural, closed, alpha);
      const int n = path.segment_count();
      std::vector<double> h(static_cast<size_t>(n));
      for (int i = 0; i < n; ++i)
        h[i] = alpha == 0 ? 1.0 : std::pow((cp(path, i, 3) - cp(path, i, 0)).norm(), alpha);
      const int joins = closed ? n : n - 1;
      for (int j = 0; j < joins; ++j) {
        const int a = j, b = (j + 1) % n;
        // Second derivative with respect to the knot parameter: d²B/du² / h².
        const Vec3 in = path.segment(a).derivative(1.0, 2) / (h[a] * h[a]);
        const Vec3 out = path.segment(b).derivative(0.0, 2) / (h[b] * h[b]);
        EXPECT_LT((in - out).norm(), 1e-10 * (1 + in.norm())) << alpha << " join " << j;
        const Vec3 d_in = path.segment(a).derivative(1.0, 1) / h[a];
        const Vec3 d_out = path.segment(b).derivative(0.0, 1) / h[b];
        EXPECT_LT((d_in - d_out).norm(), 1e-11 * (1 + d_in.norm()));
      }
      if (!closed) {
        EXPECT_LT(path.segment(0).derivative(0.0, 2).norm(), 1e-11);
        EXPECT_LT(path.segment(n - 1).derivative(1.0, 2).norm(), 1e-11);
      }
    }
  }
}

TEST(Tangents, NaturalSplineAgreesWithADenseSolve) {
  // The C2 conditions written as a dense (n x n) system for the key derivatives D_i on uniform
  // knots, solved by LU: D_{i-1} + 4 D_i + D_{i+1} = 3 (p_{i+1} - p_{i-1}), natural or cyclic.
  std::mt19937_64 rng(44);
  for (bool closed : {false, true}) {
    const int n = 9;
    const auto p = test::random_points(rng, n, 2.0);
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    Eigen::MatrixXd rhs(n, 3);
    for (int i = 0; i < n; ++i) {
      if (closed || (i > 0 && i < n - 1)) {
        a(i, (i + n - 1) % n) += 1;
        a(i, i) += 4;
        a(i, (i + 1) % n) += 1;
        rhs.row(i) = 3 * (p[(i + 1) % n] - p[(i + n - 1) % n]).transpose();
      } else if (i == 0) {
        a(0, 0) = 2, a(0, 1) = 1;
        rhs.row(0) = 3 * (p[1] - p[0]).transpose();
      } else {
        a(i, i - 1) = 1, a(i, i) = 2;
        rhs.row(i) = 3 * (p[i] - p[i - 1]).transpose();
      }
    }
    const Eigen::MatrixXd d = a.partialPivLu().solve(rhs);
    const Path path = build(p, TangentStrategy::kNatural, closed, 0.0);
    for (int i = 0; i < path.segment_count(); ++i) {
      const Vec3 expected = p[i] + d.row(i).transpose() / 3.0;
      EXPECT_LT((cp(path, i, 1) - expected).norm(), 1e-13) << closed << " " << i;
    }
  }
}

// Barry & Goldman's pyramid: the non-uniform Catmull–Rom point at knot t in [t1, t2].
Vec3 barry_goldman(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3, double t0,
                   double t1, double t2, double t3, double t) {
  const Vec3 a1 = (t1 - t) / (t1 - t0) * p0 + (t - t0) / (t1 - t0) * p1;
  const Vec3 a2 = (t2 - t) / (t2 - t1) * p1 + (t - t1) / (t2 - t1) * p2;
  const Vec3 a3 = (t3 - t) / (t3 - t2) * p2 + (t - t2) / (t3 - t2) * p3;
  const Vec3 b1 = (t2 - t) / (t2 - t0) * a1 + (t - t0) / (t2 - t0) * a2;
  const Vec3 b2 = (t3 - t) / (t3 - t1) * a2 + (t - t1) / (t3 - t1) * a3;
  return (t2 - t) / (t2 - t1) * b1 + (t - t1) / (t2 - t1) * b2;
}

TEST(Tangents, CatmullRomAgreesWithBarryGoldmanPyramid) {
  std::mt19937_64 rng(45);
  for (double alpha : {0.0, 0.5, 1.0}) {
    const auto p = test::random_points(rng, 6, 4.0);
    const Path path = build(p, TangentStrategy::kCatmullRom, false, alpha);
    std::vector<double> knot(p.size(), 0.0);
    for (size_t i = 1; i < p.size(); ++i)
      knot[i] = knot[i - 1] + std::pow((p[i] - p[i - 1]).norm(), alpha);
    for (int seg = 1; seg + 2 < static_cast<int>(p.size()); ++seg) {
      for (double t : {0.0, 0.2, 0.5, 0.7, 1.0}) {
        const double kt = knot[seg] + t * (knot[seg + 1] - knot[seg]);
        const Vec3 ref = barry_goldman(p[seg - 1], p[seg], p[seg + 1], p[seg + 2], knot[seg - 1],
                                       knot[seg], knot[seg + 1], knot[seg + 2], kt);
        EXPECT_LT((path.position(seg + t) - ref).norm(), 1e-12) << alpha << " " << seg << " " << t;
      }
    }
  }
}

TEST(Tangents, FaqHandlesEqualHandComputedValues) {
  // Keys (0,0,0) (2,0,0) (2,1,0): a = (-2,0,0), b = (0,1,0), chord (2,1,0), |chord| = √5.
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0)};
  const double h = std::sqrt(5.0) / 6.0;
  // naive: along the chord.
  const Vec3 chord = Vec3(2, 1, 0) / std::sqrt(5.0);
  EXPECT_LT((cp(build(p, TangentStrategy::kNaive), 1, 1) - (p[1] + h * chord)).norm(), 1e-15);
  // cross: n = a + b = (-2, 1, 0), w = a × b = (0, 0, -2), d ∥ w × n = (2, 4, 0).
  const Vec3 d_cross = Vec3(2, 4, 0).normalized();
  EXPECT_LT((cp(build(p, TangentStrategy::kCross), 1, 1) - (p[1] + h * d_cross)).norm(), 1e-15);
  // bisect: n = (-1, 1, 0), d ∥ w × n = (2, 2, 0).
  const Vec3 d_bis = Vec3(1, 1, 0).normalized();
  EXPECT_LT((cp(build(p, TangentStrategy::kBisect), 1, 1) - (p[1] + h * d_bis)).norm(), 1e-15);
  EXPECT_LT((cp(build(p, TangentStrategy::kBisect), 0, 2) - (p[1] - h * d_bis)).norm(), 1e-15);
  // bisect-limited: h = min(√5/6 ≈ 0.373, ½·min(2, 1) = 0.5) is not capped here...
  EXPECT_LT((cp(build(p, TangentStrategy::kBisectLimited), 1, 1) - (p[1] + h * d_bis)).norm(),
            1e-15);
  // ...but is with a short neighbour: keys (0,0,0) (2,0,0) (2,0.2,0): cap ½·0.2 = 0.1.
  const std::vector<Vec3> q = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 0.2, 0)};
  const Vec3 d_q = (Vec3(0, 0.2, 0).normalized() - Vec3(-1, 0, 0)).normalized();
  EXPECT_LT((cp(build(q, TangentStrategy::kBisectLimited), 1, 1) - (q[1] + 0.1 * d_q)).norm(),
            1e-15);
  // Natural ends: h1 = (p0 + h2) / 2 on the first segment.
  const Path naive = build(p, TangentStrategy::kNaive);
  EXPECT_LT((cp(naive, 0, 1) - 0.5 * (cp(naive, 0, 0) + cp(naive, 0, 2))).norm(), 1e-15);
  EXPECT_LT((cp(naive, 1, 2) - 0.5 * (cp(naive, 1, 3) + cp(naive, 1, 1))).norm(), 1e-15);
  // Clamped ends: zero-length end handles.
  const Path clamped = build(p, TangentStrategy::kNaive, false, 0.5, EndCondition::kClamped);
  EXPECT_EQ(cp(clamped, 0, 1), p[0]);
  EXPECT_EQ(cp(clamped, 1, 2), p[2]);
}

TEST(Tangents, KochanekBartelsHandlesAndItsReductionToNaive) {
  std::vector<Keyframe> k = keys_of({Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(3, 1, 0)});
  TangentOptions o;
  o.strategy = TangentStrategy::kKochanekBartels;
  const Path plain = build_path(k, false, o).value();
  const Path naive = build({k[0].position, k[1].position, k[2].position}, TangentStrategy::kNaive);
  EXPECT_LT((cp(plain, 1, 1) - cp(naive, 1, 1)).norm(), 1e-15);
  k[1].tension = 0.5;
  k[1].continuity = 0.5;
  k[1].bias = -0.5;
  const Path tcb = build_path(k, false, o).value();
  // TS = (1-t)(1+c)(1+b)/2 (p1-p0) + (1-t)(1-c)(1-b)/2 (p2-p1); TD with c negated.
  const Vec3 back(1, 1, 0), ahead(2, 0, 0);
  const Vec3 ts = 0.5 * 1.5 * 0.5 / 2 * back + 0.5 * 0.5 * 1.5 / 2 * ahead;
  const Vec3 td = 0.5 * 0.5 * 0.5 / 2 * back + 0.5 * 1.5 * 1.5 / 2 * ahead;
  EXPECT_LT((cp(tcb, 1, 1) - (k[1].position + ts / 3)).norm(), 1e-15);
  EXPECT_LT((cp(tcb, 0, 2) - (k[1].position - td / 3)).norm(), 1e-15);
}

TEST(Tangents, KeyTangentsOverrideAndMakeCorners) {
  std::vector<Keyframe> k = keys_of({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 1, 0)});
  k[1].tangent_in = Vec3(3, 0, 0);
  k[1].tangent_out = Vec3(0, 3, 0);
  k[0].tangent = Vec3(0, 0, 6);
  for (TangentStrategy s : all_strategies()) {
    TangentOptions o;
    o.strategy = s;
    const Path path = build_path(k, false, o).value();
    EXPECT_EQ(cp(path, 0, 2), Vec3(0, 0, 0)) << strategy_name(s);  // p1 - tangent_in/3
    EXPECT_EQ(cp(path, 1, 1), Vec3(1, 1, 0)) << strategy_name(s);  // p1 + tangent_out/3
    EXPECT_EQ(cp(path, 0, 1), Vec3(0, 0, 2)) << strategy_name(s);  // p0 + tangent/3
  }
}

TEST(Tangents, OneKeyIsAPointPathAndTwoKeysAStraightSegment) {
  for (TangentStrategy s : all_strategies()) {
    const Path point = build({Vec3(1, 2, 3)}, s);
    EXPECT_EQ(point.segment_count(), 1);
    EXPECT_EQ(point.position(0.5), Vec3(1, 2, 3));
    EXPECT_EQ(segment_arc_length(point, 0), 0.0);
    expect_finite(point);
    const Path line = build({Vec3(0, 0, 0), Vec3(3, 0, 0)}, s);
    EXPECT_NEAR(segment_arc_length(line, 0), 3.0, 1e-14) << strategy_name(s);
    for (double u : {0.25, 0.5, 0.75})
      EXPECT_LT((line.position(u) - Vec3(3 * u, 0, 0)).norm(), 1e-15) << strategy_name(s);
  }
}

TEST(Tangents, CollinearKeysGiveAStraightPath) {
  // The FAQ's special case: a × b vanishes; the path stays on the line, moving forward.
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(3, 3, 3), Vec3(3.5, 3.5, 3.5)};
  for (TangentStrategy s : all_strategies()) {
    const Path path = build(p, s);
    expect_finite(path);
    for (double u = 0; u <= 3; u += 0.05) {
      const Vec3 x = path.position(u);
      EXPECT_LT((x - Vec3::Constant(x.x())).norm(), 1e-14) << strategy_name(s);
    }
  }
}

TEST(Tangents, HairpinAndRepeatedKeysNeverProduceNaN) {
  const std::vector<std::vector<Vec3>> cases = {
      {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 0), Vec3(0, 1, 0)},  // hairpin
      {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3(2, 1, 0)},  // repeated key
      {Vec3(1, 1, 1), Vec3(1, 1, 1), Vec3(1, 1, 1)},                 // all identical
      {Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0)},  // repeated ends
  };
  for (const auto& p : cases) {
    for (TangentStrategy s : all_strategies()) {
      for (bool closed : {false, true}) {
        const Path path = build(p, s, closed);
        SCOPED_TRACE(std::string(strategy_name(s)) + (closed ? " closed" : " open"));
        expect_finite(path);
        for (size_t i = 0; i < p.size() && static_cast<int>(i) <= path.segment_count(); ++i)
          if (!(closed && p.back() == p.front() && i + 1 == p.size())) {
            EXPECT_LT((path.position(static_cast<double>(i)) - p[i]).norm(), 1e-14);
          }
      }
    }
  }
}

TEST(Tangents, CatmullRomAtARepeatedKeyStopsExactly) {
  // The derivative next to a repeated key is zero in exact arithmetic (two terms cancel, the
  // third is 0/0); computed, it left a handle of 4.4e-16 on a path of 10⁻³ units, a hook of
  // curvature 5·10²⁶ that a jerk-limited timing crawled for 10¹² s.
  const std::vector<Vec3> p = {Vec3(-0.001, -0.001, 0), Vec3(-0.001, 0.001, 0),
                               Vec3(0, -0.001, 0.001), Vec3(0, -0.001, 0.001),
                               Vec3(0.001, 0, 0.001)};
  for (const double alpha : {0.0, 0.5, 1.0}) {
    const Path path = build(p, TangentStrategy::kCatmullRom, false, alpha);
    EXPECT_EQ(cp(path, 1, 2), p[2]) << alpha;  // The handle into the repeated key.
    EXPECT_EQ(cp(path, 3, 1), p[3]) << alpha;  // The handle out of its copy.
  }
}

TEST(Tangents, ScaleInvariantFrom1eMinus9To1e9) {
  std::mt19937_64 rng(46);
  const auto p = test::random_points(rng, 6, 1.0);
  for (TangentStrategy s : all_strategies()) {
    const Path unit = build(p, s);
    for (double scale : {1e-9, 1e9}) {
      std::vector<Vec3> q;
      for (const Vec3& x : p) q.push_back(scale * x);
      const Path scaled = build(q, s);
      expect_finite(scaled);
      for (double u = 0; u <= 5; u += 0.125)
        EXPECT_LT((scaled.position(u) - scale * unit.position(u)).norm(), 1e-13 * scale)
            << strategy_name(s) << " " << scale;
    }
  }
}

TEST(Tangents, ClosedPathRepeatingTheFirstKeyHasNoZeroLengthSeam) {
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 0, 0)};
  const Path path = build(p, TangentStrategy::kCatmullRom, true);
  EXPECT_EQ(path.segment_count(), 3);
  expect_joins(path, false, "closed CR");
}

// Clamped ends have zero-length end handles, so the speed vanishes at the first and last key;
// the tangent there must be the limit direction, as close to the key as one looks. Two
// independent references: the control points (a cubic with p2 = p3 arrives along p3 − p1) and
// the secant of the positions just before the end.
TEST(Tangents, ClampedEndsGiveTheLimitTangentAtTheFirstAndLastKey) {
  // The example: catmull-rom, clamped; the last tangent was [0, 0, -1] (rounding noise
  // of the power-basis derivative normalized).
  TangentOptions o;
  o.strategy = TangentStrategy::kCatmullRom;
  o.ends = EndCondition::kClamped;
  const Path example =
      build_path(keys_of({Vec3(0, 0, 0), Vec3(10, 0, 2), Vec3(12, 5, 6), Vec3(0, 9, 3)}), false, o)
          .value();
  EXPECT_LT((example.tangent(3.0) - Vec3(-0.932, 0.180, -0.314)).norm(), 2e-3);
  std::mt19937_64 rng(47);
  double worst = 0.0;
  for (int trial = 0; trial < 600; ++trial) {
    const int n = 3 + trial % 6;
    const auto p = test::random_points(rng, n, trial % 2 ? 1.0 : 1e5);
    TangentOptions t;
    t.strategy = trial % 3 == 0 ? TangentStrategy::kNatural : TangentStrategy::kCatmullRom;
    t.alpha = 0.5 * ((trial / 3) % 3);
    t.ends = EndCondition::kClamped;
    const Path path = build_path(keys_of(p), false, t).value();
    SCOPED_TRACE("trial " + std::to_string(trial));
    const int last = path.segment_count() - 1;
    ASSERT_EQ(cp(path, last, 2), cp(path, last, 3));  // Clamped: zero-length handle.
    const Vec3 arrive = (cp(path, last, 3) - cp(path, last, 1)).normalized();
    const Vec3 leave = (cp(path, 0, 2) - cp(path, 0, 0)).normalized();
    worst = std::max(
        {worst, (path.tangent(path.u_max()) - arrive).norm(), (path.tangent(0.0) - leave).norm()});
    const double h = 1e-6;
    const Vec3 secant_end =
        (path.position(path.u_max()) - path.position(path.u_max() - h)).normalized();
    const Vec3 secant_start = (path.position(h) - path.position(0.0)).normalized();
    EXPECT_LT((path.tangent(path.u_max()) - secant_end).norm(), 1e-3);
    EXPECT_LT((path.tangent(0.0) - secant_start).norm(), 1e-3);
  }
  EXPECT_LT(worst, 1e-13);
}

// The natural spline with a key's own tangent: that key is fixed, every other key stays C2 in
// the knot parameter, measured from the Bézier points: on segment j (interval h_j) the second
// derivative is 6(P2 − 2P1 + P0)/h_j² at its start and 6(P3 − 2P2 + P1)/h_j² at its end.
TEST(Tangents, NaturalWithAKeyTangentStaysC2AtEveryOtherKey) {
  std::mt19937_64 rng(48);
  for (int trial = 0; trial < 60; ++trial) {
    const double alpha = trial % 2 ? 0.5 : 1.0;
    const bool closed = trial % 3 == 0;
    const int n = 5 + trial % 4;
    auto k = keys_of(test::random_points(rng, n, 4.0));
    const size_t fixed = static_cast<size_t>(trial % n);
    const Vec3 given = test::random_points(rng, 1, 6.0)[0];
    const int kind = trial % 5;  // 0..2: tangent, 3: tangent_in only, 4: tangent_out only.
    if (kind < 3) k[fixed].tangent = given;
    if (kind == 3) k[fixed].tangent_in = given;
    if (kind == 4) k[fixed].tangent_out = given;
    TangentOptions o;
    o.strategy = TangentStrategy::kNatural;
    o.alpha = alpha;
    const Path path = build_path(k, closed, o).value();
    SCOPED_TRACE("trial " + std::to_string(trial));
    const int segments = path.segment_count();
    std::vector<double> h(static_cast<size_t>(segments));
    for (int j = 0; j < segments; ++j)
      h[j] = std::pow((cp(path, j, 3) - cp(path, j, 0)).norm(), alpha);
    const auto second_start = [&](int j) {
      return Vec3(6.0 * (cp(path, j, 2) - 2.0 * cp(path, j, 1) + cp(path, j, 0)) / (h[j] * h[j]));
    };
    const auto second_end = [&](int j) {
      return Vec3(6.0 * (cp(path, j, 3) - 2.0 * cp(path, j, 2) + cp(path, j, 1)) / (h[j] * h[j]));
    };
    const auto first_start = [&](int j) {
      return Vec3(3.0 * (cp(path, j, 1) - cp(path, j, 0)) / h[j]);
    };
    const auto first_end = [&](int j) {
      return Vec3(3.0 * (cp(path, j, 3) - cp(path, j, 2)) / h[j]);
    };
    // The fixed side(s) have handles at ±given/3.
    if (kind != 4 && (closed || fixed > 0)) {
      const int j = static_cast<int>((fixed + segments - 1) % segments);
      EXPECT_LT((cp(path, j, 2) - (k[fixed].position - given / 3.0)).norm(), 1e-13);
    }
    if (kind != 3 && (closed || fixed + 1 < static_cast<size_t>(n))) {
      EXPECT_LT((cp(path, static_cast<int>(fixed), 1) - (k[fixed].position + given / 3.0)).norm(),
                1e-13);
    }
    const int keys = closed ? n : n;
    for (int i = 0; i < keys; ++i) {
      const bool has_prev = closed || i > 0, has_next = closed || i + 1 < n;
      const int a = (i + segments - 1) % segments, b = i % segments;
      const double tol = 1e-9;
      const auto close = [&](const Vec3& x, const Vec3& y) {
        return (x - y).norm() <= tol * (1.0 + x.norm() + y.norm());
      };
      if (static_cast<size_t>(i) == fixed) {
        // The free side of a half-fixed key ends the spline naturally.
        if (kind == 3 && has_next) {
          EXPECT_TRUE(close(second_start(b), Vec3::Zero())) << "free side of key " << i;
        }
        if (kind == 4 && has_prev) {
          EXPECT_TRUE(close(second_end(a), Vec3::Zero())) << "free side of key " << i;
        }
        continue;
      }
      if (has_prev && has_next) {
        EXPECT_TRUE(close(first_end(a), first_start(b))) << "C1 at key " << i;
        EXPECT_TRUE(close(second_end(a), second_start(b)))
            << "C2 at key " << i << ": " << second_end(a).transpose() << " | "
            << second_start(b).transpose();
      } else if (has_next) {
        EXPECT_TRUE(close(second_start(b), Vec3::Zero())) << "natural start";
      } else {
        EXPECT_TRUE(close(second_end(a), Vec3::Zero())) << "natural end";
      }
    }
  }
}

// `scale` multiplies the strategy's handle lengths for every strategy (closed forms: with
// alpha 0, catmull-rom and kochanek-bartels with t = c = b = 0 have the handle
// scale·(p_{i+1} − p_{i−1})/6; the natural spline's handles scale with it).
TEST(Tangents, ScaleMultipliesTheHandlesOfEveryStrategy) {
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0.5), Vec3(2, 1.5, 0),
                               Vec3(3, 0, 1)};
  for (TangentStrategy s : all_strategies()) {
    TangentOptions one, more;
    one.strategy = more.strategy = s;
    one.alpha = more.alpha = 0.0;
    more.scale = 1.25;
    const Path a = build_path(keys_of(p), false, one).value();
    const Path b = build_path(keys_of(p), false, more).value();
    for (int i = 1; i + 1 < static_cast<int>(p.size()); ++i) {
      const Vec3 out_a = cp(a, i, 1) - p[i], out_b = cp(b, i, 1) - p[i];
      const Vec3 in_a = p[i] - cp(a, i - 1, 2), in_b = p[i] - cp(b, i - 1, 2);
      EXPECT_LT((out_b - 1.25 * out_a).norm(), 1e-14) << strategy_name(s) << " key " << i;
      EXPECT_LT((in_b - 1.25 * in_a).norm(), 1e-14) << strategy_name(s) << " key " << i;
      if (s == TangentStrategy::kCatmullRom || s == TangentStrategy::kKochanekBartels ||
          s == TangentStrategy::kNaive) {
        EXPECT_LT((out_b - 1.25 * (p[i + 1] - p[i - 1]) / 6.0).norm(), 1e-15) << strategy_name(s);
      }
    }
    // A key's own tangent is a Hermite derivative: scale leaves it alone.
    auto k = keys_of(p);
    k[2].tangent = Vec3(3, 0, 0);
    EXPECT_EQ(cp(build_path(k, false, more).value(), 2, 1), p[2] + Vec3(1, 0, 0))
        << strategy_name(s);
  }
}

TEST(Tangents, NoKeysIsAnError) {
  Result<Path> r = build_path({}, false, {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidInput);
  EXPECT_EQ(r.error().to_string(), "option keyframes: expected at least 1 keyframe, got 0");
}

}  // namespace
}  // namespace flightpath

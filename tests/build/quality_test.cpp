// The comparison measures against closed forms and an independent dense summation.
#include "flightpath/build/quality.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "flightpath/build/tangents.hpp"
#include "flightpath/io/document.hpp"
#include "quality_reference.hpp"
#include "test_util.hpp"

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

// A key where the curvature jumps (a G1 join): segment 0 bends hardest at its end, segment 1 is
// straight. The end curvature of a cubic is (2/3)|Δ1 × Δ2|/|Δ2|³ (closed form); the largest
// curvature is that one-sided value at the key, which a sampling that evaluates the key on the
// next segment never sees.
TEST(Quality, MaxCurvatureCountsTheOneSidedValuesAtKeys) {
  const Vec3 p0(0, 0, 0), p1(1, 0, 0), p2(2, 0, 0), p3(2.3, 0.3, 0);
  const Vec3 dir = (p3 - p2).normalized();
  const Path path(
      {BezierCurve({p0, p1, p2, p3}), BezierCurve({p3, p3 + dir, p3 + 2 * dir, p3 + 3 * dir})});
  const Vec3 d1 = p2 - p1, d2 = p3 - p2;
  const double end_curvature = 2.0 / 3.0 * d1.cross(d2).norm() / std::pow(d2.norm(), 3);
  const PathQuality q = measure_quality(path, {p0, p3, p3 + 3 * dir});
  EXPECT_NEAR(q.max_curvature, end_curvature, 1e-12 * end_curvature);
  EXPECT_GT(end_curvature,
            test::reference_curvature(path.segment(0).control_points(), 255.0 / 256));
}

// An S-curve is judged on the segment's own polynomial up to its end key: keys turning left
// all the way, segment 0 turning left throughout, segment 1 starting with a right turn.
TEST(Quality, SCurvesAreJudgedOnEachSegmentsOwnPolynomial) {
  const Vec3 k0(0, 0, 0), k1(4, 0, 0), k2(6, 2, 0);
  // Segment 0 turns left from k0 to k1 (curvature 0.15 to 0.48); segment 1 leaves k1 in the
  // same direction but bends right first (curvature −0.48 at k1) before turning up to k2.
  const Path path({BezierCurve({k0, Vec3(1, -0.5, 0), Vec3(3, -0.5, 0), k1}),
                   BezierCurve({k1, Vec3(5, 0.5, 0), Vec3(5, -0.5, 0), k2})});
  const std::vector<Vec3> keys = {k0, k1, k2};
  const PathQuality q = measure_quality(path, keys);
  EXPECT_EQ(q.inflections, test::reference_s_curves(path, keys, 256));
  EXPECT_EQ(q.inflections, 1);  // Segment 1 only: segment 0 curves left from its start to k1.
}

// The FAQ's troublesome cases, every strategy, against the independent Bernstein evaluation:
// the largest curvature (dense grid 8× finer, one-sided at the keys, peaks refined), the
// S-curve count on the same rule, and the figures the issue measured independently.
TEST(Quality, FaqExamplesAgreeWithAnIndependentDenseEvaluation) {
  std::map<std::string, std::map<std::string, PathQuality>> all;
  for (const char* name : {"faq_unequal_wide", "faq_short_hop"}) {
    const std::string text =
        test::read_file(test::source_path(std::string("examples/") + name + ".json"));
    const Document doc = read_document(text, name).value();
    std::vector<Vec3> keys;
    for (const Keyframe& k : doc.keyframes) keys.push_back(k.position);
    for (TangentStrategy s : all_strategies()) {
      TangentOptions o = doc.tangents;
      o.strategy = s;
      const Path path = build_path(doc.keyframes, doc.closed, o).value();
      const PathQuality q = measure_quality(path, keys, 256);
      SCOPED_TRACE(std::string(name) + " " + std::string(strategy_name(s)));
      const double ref = test::reference_max_curvature(path, 256);
      EXPECT_NEAR(q.max_curvature, ref, 1e-7 * ref);
      EXPECT_EQ(q.inflections, test::reference_s_curves(path, keys, 256));
      // Bending energy ∫κ²|B'| dt by Simpson on 2·10^4 intervals a segment.
      double energy = 0.0;
      for (int i = 0; i < path.segment_count(); ++i) {
        const auto& p = path.segment(i).control_points();
        const int m = 20000;
        for (int j = 0; j <= m; ++j) {
          const double t = double(j) / m, k = test::reference_curvature(p, t);
          const double w = (j == 0 || j == m) ? 1.0 : (j % 2 ? 4.0 : 2.0);
          energy += w * k * k * test::reference_speed(p, t) / (3.0 * m);
        }
      }
      EXPECT_NEAR(q.bending_energy, energy, 1e-6 * energy);
      all[name][std::string(strategy_name(s))] = q;
    }
  }
  // Independently measured (issue 17): S-curves on faq_unequal_wide naive 2, bisect 1,
  // bisect-limited 1; cross on faq_short_hop 0; bisect-limited's largest curvature 4.2164.
  EXPECT_EQ(all["faq_unequal_wide"]["naive"].inflections, 2);
  EXPECT_EQ(all["faq_unequal_wide"]["bisect"].inflections, 1);
  EXPECT_EQ(all["faq_unequal_wide"]["bisect-limited"].inflections, 1);
  EXPECT_EQ(all["faq_short_hop"]["cross"].inflections, 0);
  EXPECT_NEAR(all["faq_unequal_wide"]["bisect-limited"].max_curvature, 4.2164, 5e-5);
  // What the README's "Tangent strategies" section says of these two tables.
  for (const auto& [name, rows] : all) {
    SCOPED_TRACE(name);
    EXPECT_EQ(rows.at("catmull-rom").inflections + rows.at("catmull-rom").loops, 0);
    EXPECT_EQ(rows.at("bisect-limited").loops, 0);
    for (const auto& [strategy, q] : rows) {
      if (strategy != "natural") {
        EXPECT_LE(rows.at("catmull-rom").bending_energy, q.bending_energy) << strategy;
      }
    }
  }
  EXPECT_EQ(all["faq_unequal_wide"]["naive"].loops, 1);
  EXPECT_EQ(all["faq_unequal_wide"]["bisect"].loops, 1);
  EXPECT_LT(all["faq_short_hop"]["natural"].bending_energy,
            all["faq_short_hop"]["catmull-rom"].bending_energy);
  EXPECT_LT(all["faq_unequal_wide"]["catmull-rom"].bending_energy,
            all["faq_unequal_wide"]["natural"].bending_energy);
}

// A random walk (uniform steps in [−1, 1]³, centripetal Catmull–Rom): the large-document
// benchmark's hard case, sharp turns and near-stops at many keys.
Path random_walk_path(int keys, std::vector<Vec3>* positions,
                      TangentStrategy strategy = TangentStrategy::kCatmullRom) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> step(-1.0, 1.0);
  std::vector<Keyframe> frames(static_cast<size_t>(keys));
  Vec3 p = Vec3::Zero();
  for (Keyframe& k : frames) {
    p += Vec3(step(rng), step(rng), step(rng));
    k.position = p;
    positions->push_back(p);
  }
  TangentOptions o;
  o.strategy = strategy;
  o.alpha = 0.5;
  return build_path(frames, false, o).value();
}

// The work of compare is linear: the evaluations a segment do not grow with the path (two walks
// of 4000 and 16 000 keys at compare's 16 samples a segment), and stay below the 250 a segment
// that the cost model's kCompareWorkPerSegment assumes; the previous rule (Gauss–Legendre
// halves agreeing to 1e-15, golden-section peaks of 60 steps) took about 400 a segment here
// (265 for the energy, 17 on the grid, 2 peaks of 62).
TEST(Quality, EvaluationsPerSegmentDoNotGrowWithThePath) {
  double per_segment[2];
  for (int k = 0; k < 2; ++k) {
    std::vector<Vec3> keys;
    const Path path = random_walk_path(k == 0 ? 4000 : 16000, &keys);
    const PathQuality q = measure_quality(path, keys, 16);
    per_segment[k] = static_cast<double>(q.evaluations) / path.segment_count();
  }
  EXPECT_LT(per_segment[0], 250.0);
  EXPECT_LT(per_segment[1], 250.0);
  EXPECT_NEAR(per_segment[1], per_segment[0], 0.05 * per_segment[0]);
}

// ∫ κ² |B'| dt by adaptive Simpson with Richardson's correction, summed in long double, on the
// explicit Bernstein derivatives (shares nothing with quality.cpp): pieces are split until
// their two estimates agree to 1e-15 of the segment's mean value per unit width, or are
// narrower than 1e-7 (where the remaining error, of order width⁵, is far below that).
long double simpson_bending(const std::vector<Vec3>& p, long double a, long double b,
                            long double fa, long double fm, long double fb, long double whole,
                            long double tolerance) {
  const auto f = [&](long double t) {
    const double k = test::reference_curvature(p, static_cast<double>(t));
    return static_cast<long double>(k) * k * test::reference_speed(p, static_cast<double>(t));
  };
  const long double m = 0.5L * (a + b), lm = 0.5L * (a + m), rm = 0.5L * (m + b);
  const long double flm = f(lm), frm = f(rm);
  const long double left = (m - a) / 6 * (fa + 4 * flm + fm),
                    right = (b - m) / 6 * (fm + 4 * frm + fb);
  if (b - a < 1e-7L || std::abs(left + right - whole) <= 15 * tolerance * (b - a))
    return left + right + (left + right - whole) / 15;
  return simpson_bending(p, a, m, fa, flm, fm, left, tolerance) +
         simpson_bending(p, m, b, fm, frm, fb, right, tolerance);
}

// The bending energy of every strategy's path on a 40-key random walk against the Simpson
// reference: within 1e-13 of the total (the rule's halves agree to 1e-11 of each segment's
// whole, and are far more exact than that).
TEST(Quality, BendingEnergyOfARandomWalkAgreesWithALongDoubleReference) {
  for (TangentStrategy s : all_strategies()) {
    std::vector<Vec3> keys;
    const Path path = random_walk_path(40, &keys, s);
    const PathQuality q = measure_quality(path, keys, 16);
    long double energy = 0.0L;
    for (int i = 0; i < path.segment_count(); ++i) {
      const std::vector<Vec3>& p = path.segment(i).control_points();
      const auto f = [&](double t) {
        const double k = test::reference_curvature(p, t);
        return static_cast<long double>(k) * k * test::reference_speed(p, t);
      };
      const long double fa = f(0.0), fm = f(0.5), fb = f(1.0), whole = (fa + 4 * fm + fb) / 6;
      long double mean = 0.0L;  // A first estimate of the segment's mean value.
      for (int j = 0; j <= 64; ++j) mean += f(j / 64.0) / 65;
      energy += simpson_bending(p, 0.0L, 1.0L, fa, fm, fb, whole, 1e-15L * mean);
    }
    SCOPED_TRACE(std::string(strategy_name(s)));
    EXPECT_NEAR(q.bending_energy, static_cast<double>(energy), 1e-13 * static_cast<double>(energy));
  }
}

}  // namespace
}  // namespace flightpath

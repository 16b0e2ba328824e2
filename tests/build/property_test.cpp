// Property tests over thousands of random keyframe sets: duplicates, collinear runs, hairpins,
// extreme scales, open and closed, every strategy, every frame mode. Whatever the input, the
// pipeline's output is finite, interpolates the keys, is continuous as promised, monotone in s
// and in time, and its quaternions are unit. Then the README's promises checked the way a user
// would: the tangent is the limit direction where the speed vanishes, `compare` measures equal
// an independent dense evaluation, and every timing limit given holds or is rejected.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flightpath/build/plan.hpp"
#include "flightpath/build/quality.hpp"
#include "quality_reference.hpp"

namespace flightpath {
namespace {

std::vector<Keyframe> random_keys(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> count(1, 9), kind(0, 5);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  const double scales[] = {1e-9, 1e-3, 1.0, 1e3, 1e9};
  const double scale = scales[std::uniform_int_distribution<int>(0, 4)(rng)];
  std::vector<Keyframe> keys(static_cast<size_t>(count(rng)));
  Vec3 p(d(rng), d(rng), d(rng));
  for (size_t i = 0; i < keys.size(); ++i) {
    switch (kind(rng)) {
      case 0:  // A duplicate of the previous key.
        break;
      case 1:  // Collinear with the previous two.
        if (i >= 2) p = keys[i - 1].position / scale * 2 - keys[i - 2].position / scale;
        break;
      case 2:  // A hairpin: straight back.
        if (i >= 2) p = keys[i - 2].position / scale;
        break;
      default:
        p += Vec3(d(rng), d(rng), d(rng));
    }
    keys[i].position = p * scale;
  }
  return keys;
}

// 2000 sets in 4 shards of 500, each its own test (they run in parallel, and each stays well
// inside the test timeout under the sanitizers).
constexpr int kShards = 4, kTrials = 500;

class Properties : public ::testing::TestWithParam<int> {};

TEST_P(Properties, RandomKeyframeSetsGiveFiniteMonotoneInterpolatingOutput) {
  std::mt19937_64 rng(2026 + static_cast<unsigned>(GetParam()));
  const auto& strategies = all_strategies();
  const FrameOptions::Mode modes[] = {FrameOptions::Mode::kNone, FrameOptions::Mode::kFrenet,
                                      FrameOptions::Mode::kRmf, FrameOptions::Mode::kUp,
                                      FrameOptions::Mode::kBank};
  int checked = 0;
  for (int trial = GetParam() * kTrials; trial < (GetParam() + 1) * kTrials; ++trial) {
    Document doc;
    doc.keyframes = random_keys(rng);
    doc.closed = trial % 3 == 0;
    doc.tangents.strategy = strategies[static_cast<size_t>(trial) % strategies.size()];
    doc.frames.mode = modes[trial % 5];
    doc.timed = true;
    doc.timing.duration = 5.0;
    doc.timing.ease = trial % 2 ? TimingOptions::Ease::kInOut : TimingOptions::Ease::kNone;
    doc.sampling.mode =
        trial % 4 == 0 ? SamplingOptions::Mode::kTime : SamplingOptions::Mode::kArcLength;
    doc.sampling.count = 40;
    doc.sampling.fps = 8;
    SCOPED_TRACE("trial " + std::to_string(trial));
    Result<Plan> plan = build_plan(doc);
    ASSERT_TRUE(plan.ok()) << plan.error().to_string();
    const Path& path = plan.value().path();
    // Keys interpolated (relative to the scale).
    double scale = 0;
    for (const Keyframe& k : doc.keyframes)
      scale = std::max(scale, k.position.cwiseAbs().maxCoeff());
    for (size_t i = 0; i < plan.value().keyframe_u().size(); ++i)
      EXPECT_LE((path.position(plan.value().keyframe_u()[i]) -
                 doc.keyframes[i % doc.keyframes.size()].position)
                    .norm(),
                1e-12 * std::max(scale, 1e-300));
    // G1 at joins with a non-zero direction on both sides.
    for (int j = 0; j + 1 < path.segment_count(); ++j) {
      const Vec3 a = path.segment(j).derivative(1.0, 1), b = path.segment(j + 1).derivative(0.0, 1);
      if (a.norm() > 1e-9 * scale && b.norm() > 1e-9 * scale) {
        EXPECT_GT(a.normalized().dot(b.normalized()), 1 - 1e-9);
      }
    }
    // What each strategy promises beyond G1, at every join (and a closed path's seam) between
    // segments of non-negligible length: uniform Catmull–Rom (naive) is C1 in u; non-uniform
    // Catmull–Rom is C1, and the natural spline C2, in the knot parameter, whose interval over
    // segment j is h_j = |p_{j+1} − p_j|^alpha (README, "Tangent strategies").
    const int n_seg = path.segment_count();
    std::vector<double> chord(static_cast<size_t>(n_seg)), h(static_cast<size_t>(n_seg));
    for (int j = 0; j < n_seg; ++j) {
      const auto& cp = path.segment(j).control_points();
      chord[j] = (cp.back() - cp.front()).norm();
      h[j] = std::pow(chord[j], doc.tangents.alpha);
    }
    const int joins = path.closed() ? n_seg : n_seg - 1;
    for (int j = 0; j < joins && n_seg > 1; ++j) {
      const int k = (j + 1) % n_seg;
      if (chord[j] <= 1e-6 * scale || chord[k] <= 1e-6 * scale) continue;
      const TangentStrategy st = doc.tangents.strategy;
      const bool knots = st == TangentStrategy::kCatmullRom || st == TangentStrategy::kNatural;
      const double hj = knots ? h[j] : 1.0, hk = knots ? h[k] : 1.0;
      // Relative, with a floor at the path's own scale: collinear runs and hairpins give
      // derivatives that are zero up to rounding.
      const double hmin = std::min(hj, hk);
      const auto close = [](const Vec3& x, const Vec3& y, double floor) {
        return (x - y).norm() <= 1e-8 * std::max(x.norm(), y.norm()) + floor;
      };
      if (st == TangentStrategy::kNaive || knots) {
        EXPECT_TRUE(close(path.segment(j).derivative(1.0, 1) / hj,
                          path.segment(k).derivative(0.0, 1) / hk, 1e-9 * scale / hmin))
            << "C1 at join " << j;
      }
      if (st == TangentStrategy::kNatural) {
        EXPECT_TRUE(close(path.segment(j).derivative(1.0, 2) / (hj * hj),
                          path.segment(k).derivative(0.0, 2) / (hk * hk),
                          1e-9 * scale / (hmin * hmin)))
            << "C2 at join " << j;
      }
    }
    Result<Samples> samples = sample_plan(plan.value(), doc.sampling, 100000);
    ASSERT_TRUE(samples.ok()) << samples.error().to_string();
    const Samples& s = samples.value();
    for (size_t k = 0; k < s.size(); ++k) {
      ASSERT_TRUE(s.position[k].allFinite());
      ASSERT_TRUE(s.tangent[k].allFinite());
      ASSERT_TRUE(std::isfinite(s.curvature[k]) && std::isfinite(s.u[k]) && std::isfinite(s.s[k]));
      if (k > 0) {
        EXPECT_GE(s.s[k], s.s[k - 1]);
        EXPECT_GE(s.u[k], s.u[k - 1]);
        EXPECT_GE(s.time[k], s.time[k - 1]);
      }
      EXPECT_GE(s.speed[k], 0.0);
      ASSERT_TRUE(std::isfinite(s.acceleration[k]));
      if (!s.orientation.empty()) {
        EXPECT_NEAR(s.orientation[k].norm(), 1.0, 1e-9);
        // No sign jumps: the orientation is a continuous function of s, so a query just
        // before each sample gives nearly the same quaternion, in the same hemisphere.
        if (s.s[k] > 0) {
          const double before = std::max(0.0, s.s[k] - 1e-7 * plan.value().length());
          const Eigen::Quaterniond q = plan.value().trajectory().orientation_at_distance(before);
          if (q.angularDistance(s.orientation[k]) < 1e-3) {  // Not a hairpin's reversal.
            EXPECT_GT(q.coeffs().dot(s.orientation[k].coeffs()), 0.0) << k;
          }
        }
      }
    }
    ++checked;
  }
  EXPECT_EQ(checked, kTrials);
}

INSTANTIATE_TEST_SUITE_P(Shards, Properties, ::testing::Range(0, kShards));

// Where a cubic segment's speed vanishes at an end (a zero-length handle: clamped ends, hairpin
// keys, repeated keys), the direction of travel is, from the control points alone, towards the
// first control point that differs from the end point (leaving) or from the last one that
// differs (arriving). Differences are taken as zero only when exactly zero; ends whose nearest
// distinct point is within 1e-9 of the segment's size are ambiguous and skipped.
TEST(PropertiesOfTangents, TangentIsTheLimitDirectionWhereTheSpeedVanishes) {
  std::mt19937_64 rng(77);
  int checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    TangentOptions o;
    o.strategy = all_strategies()[static_cast<size_t>(trial) % all_strategies().size()];
    o.ends = trial % 2 ? EndCondition::kClamped : EndCondition::kNatural;
    o.alpha = 0.5 * (trial % 3);
    const std::vector<Keyframe> keys = random_keys(rng);
    const Result<Path> built = build_path(keys, trial % 5 == 0, o);
    ASSERT_TRUE(built.ok());
    const Path& path = built.value();
    SCOPED_TRACE("trial " + std::to_string(trial));
    for (int i = 0; i < path.segment_count(); ++i) {
      const std::vector<Vec3>& p = path.segment(i).control_points();
      if (p.size() != 4) continue;
      double extent = 0.0;
      for (const Vec3& q : p) extent = std::max(extent, (q - p[0]).norm());
      if (extent == 0.0) continue;
      const auto limit = [&](bool leaving, Vec3* dir) {
        for (int k = 1; k <= 3; ++k) {
          const Vec3 d = leaving ? Vec3(p[k] - p[0]) : Vec3(p[3] - p[3 - k]);
          if (d == Vec3::Zero()) continue;
          if (d.norm() <= 1e-9 * extent) return false;
          *dir = d.normalized();
          return true;
        }
        return false;
      };
      Vec3 dir;
      // Leaving the segment's start (at u = i the path uses the segment that starts there).
      if (p[1] == p[0] && limit(true, &dir)) {
        EXPECT_LT((path.tangent(i) - dir).norm(), 1e-9) << "leaving segment " << i;
        ++checked;
      }
      // Arriving at the path's very end.
      if (i + 1 == path.segment_count() && p[3] == p[2] && limit(false, &dir)) {
        EXPECT_LT((path.tangent(path.u_max()) - dir).norm(), 1e-9) << "arriving at the end";
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);  // 3227 at this seed.
}

// `compare` on random keyframe sets against the independent Bernstein evaluation of
// quality_reference.hpp: the largest curvature (a grid 8× finer, one-sided at every key, peaks
// refined) and the S-curve count. Paths whose speed comes near zero somewhere are left out of
// the curvature comparison: the curvature is unbounded there and any sampling only gives a
// lower bound.
TEST(PropertiesOfCompare, MeasuresEqualAnIndependentDenseEvaluation) {
  std::mt19937_64 rng(78);
  int compared = 0;
  for (int trial = 0; trial < 300; ++trial) {
    TangentOptions o;
    o.strategy = all_strategies()[static_cast<size_t>(trial) % all_strategies().size()];
    o.ends = trial % 4 == 1 ? EndCondition::kClamped : EndCondition::kNatural;
    std::vector<Keyframe> keys(static_cast<size_t>(3 + trial % 5));
    std::uniform_real_distribution<double> d(-5.0, 5.0);
    for (Keyframe& k : keys) k.position = Vec3(d(rng), d(rng), d(rng));
    const bool closed = trial % 3 == 0;
    const Path path = build_path(keys, closed, o).value();
    std::vector<Vec3> positions;
    for (const Keyframe& k : keys) positions.push_back(k.position);
    const int m = 64;
    const PathQuality q = measure_quality(path, positions, m);
    SCOPED_TRACE("trial " + std::to_string(trial));
    EXPECT_EQ(q.inflections, test::reference_s_curves(path, positions, m));
    bool vanishing = false;
    for (int i = 0; i < path.segment_count() && !vanishing; ++i) {
      const auto& p = path.segment(i).control_points();
      double extent = 0.0;
      for (const Vec3& x : p) extent = std::max(extent, (x - p[0]).norm());
      for (int k = 0; k <= 8 * m && !vanishing; ++k)
        vanishing = test::reference_speed(p, double(k) / (8 * m)) < 1e-3 * extent;
    }
    if (vanishing) continue;
    const double ref = test::reference_max_curvature(path, m);
    EXPECT_NEAR(q.max_curvature, ref, 1e-7 * ref);
    ++compared;
  }
  EXPECT_GT(compared, 100);  // 250 at this seed.
}

// Random timing requests on random paths: speed, duration, limits alone or keyframe times, any
// easing, ease_time or ease_fraction, max_speed and max_accel in any combination. Each plan
// either fails with an invalid-input error naming a timing option or a key, or honours every
// limit given at 10^4 times (the timeline's exact speed and acceleration, and the same from
// distances by central differences), starts and ends at rest when eased or under max_accel,
// and passes every key at its time.
TEST(PropertiesOfTiming, EveryLimitGivenIsHonouredOrRejected) {
  std::mt19937_64 rng(79);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int honoured = 0, rejected = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Document doc;
    const int n = 2 + trial % 5;
    doc.keyframes.resize(static_cast<size_t>(n));
    Vec3 p = Vec3::Zero();
    for (Keyframe& k : doc.keyframes) {
      k.position = p;
      p += Vec3(1 + 9 * unit(rng), 4 * unit(rng) - 2, unit(rng) - 0.5);
    }
    doc.timed = true;
    TimingOptions& o = doc.timing;
    const int mode = trial % 4;  // speed, duration, limits alone, keyframe times.
    if (mode == 0) o.speed = 0.5 + 10 * unit(rng);
    if (mode == 1) o.duration = 1 + 20 * unit(rng);
    if (mode == 3) {
      double t = 0.0;
      for (Keyframe& k : doc.keyframes) {
        k.time = t;
        t += 0.3 + 4 * unit(rng);
      }
    }
    o.ease = static_cast<TimingOptions::Ease>(trial / 4 % 4);
    if (unit(rng) < 0.3) o.ease_time = 0.1 + 3 * unit(rng);
    if (unit(rng) < 0.3) o.ease_fraction = 0.05 + 0.45 * unit(rng);
    if (mode == 2 || unit(rng) < 0.5) o.max_speed = 1 + 15 * unit(rng);
    if (unit(rng) < 0.6) o.max_accel = 0.2 + 10 * unit(rng);
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Result<Plan> plan = build_plan(doc);
    if (!plan.ok()) {
      EXPECT_EQ(plan.error().code, ErrorCode::kInvalidInput) << plan.error().to_string();
      const std::string where = plan.error().location.to_string();
      EXPECT_TRUE(where.rfind("option timing", 0) == 0 || where.find("time") != std::string::npos)
          << plan.error().to_string();
      ++rejected;
      continue;
    }
    ASSERT_TRUE(plan.value().timed());
    const Timeline& tl = plan.value().timeline();
    const double D = tl.duration(), L = plan.value().length(), t0 = tl.start_time();
    ASSERT_GT(D, 0.0);
    const double h = 1e-5 * D;
    for (int k = 0; k <= 10000; ++k) {
      const double t = t0 + D * k / 10000;
      const double v = tl.speed_at(t), a = tl.acceleration_at(t);
      ASSERT_GE(v, 0.0);
      if (o.max_speed) {
        ASSERT_LE(v, *o.max_speed * (1 + 1e-9)) << "t " << t;
      }
      if (o.max_accel) {
        ASSERT_LE(std::abs(a), *o.max_accel * (1 + 1e-9)) << "t " << t;
      }
      if (k == 0 || k == 10000) continue;
      bool near_boundary = false;
      for (const auto& piece : tl.pieces())
        near_boundary = near_boundary || std::abs(t - piece.t_start) < 2 * h;
      if (near_boundary) continue;
      const double s0 = tl.distance_at(t - h), s1 = tl.distance_at(t), s2 = tl.distance_at(t + h);
      ASSERT_GE(s2, s0);
      if (o.max_speed) {
        ASSERT_LE((s2 - s0) / (2 * h), *o.max_speed * (1 + 1e-6));
      }
      if (o.max_accel) {
        ASSERT_LE(std::abs(s2 - 2 * s1 + s0) / (h * h),
                  *o.max_accel * (1 + 1e-3) + 1e-9 * L / (h * h));
      }
    }
    const bool in = o.ease == TimingOptions::Ease::kIn || o.ease == TimingOptions::Ease::kInOut;
    const bool out = o.ease == TimingOptions::Ease::kOut || o.ease == TimingOptions::Ease::kInOut;
    if (in || o.max_accel) {
      EXPECT_EQ(tl.speed_at(t0), 0.0);
    }
    if (out || o.max_accel) {
      EXPECT_NEAR(tl.speed_at(t0 + D), 0.0, 1e-9 * L / D);
    }
    if (in) {
      EXPECT_NEAR(tl.acceleration_at(t0), 0.0, 1e-9 * L / (D * D));
    }
    if (out) {
      EXPECT_NEAR(tl.acceleration_at(t0 + D), 0.0, 1e-9 * L / (D * D));
    }
    if (mode == 3) {
      for (size_t i = 0; i < doc.keyframes.size(); ++i) {
        EXPECT_NEAR(tl.distance_at(*doc.keyframes[i].time), plan.value().keyframe_s()[i], 1e-9 * L);
      }
    }
    EXPECT_NEAR(tl.distance_at(t0 + D), L, 1e-9 * L);
    ++honoured;
  }
  // Both outcomes occur often enough for the property to mean something (284 and 116 at this
  // seed).
  EXPECT_GT(honoured, 150);
  EXPECT_GT(rejected, 20);
}

}  // namespace
}  // namespace flightpath

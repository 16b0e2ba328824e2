// Property tests over thousands of random keyframe sets: duplicates, collinear runs, hairpins,
// extreme scales, open and closed, every strategy, every frame mode. Whatever the input, the
// pipeline's output is finite, interpolates the keys, is continuous as promised, monotone in s
// and in time, and its quaternions are unit.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flightpath/build/plan.hpp"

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
    const Path& path = *plan.value().path;
    // Keys interpolated (relative to the scale).
    double scale = 0;
    for (const Keyframe& k : doc.keyframes)
      scale = std::max(scale, k.position.cwiseAbs().maxCoeff());
    for (size_t i = 0; i < plan.value().keyframe_u.size(); ++i)
      EXPECT_LE((path.position(plan.value().keyframe_u[i]) -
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
          const double before = std::max(0.0, s.s[k] - 1e-7 * plan.value().length);
          const Eigen::Quaterniond q = plan.value().trajectory->orientation_at_distance(before);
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

}  // namespace
}  // namespace flightpath

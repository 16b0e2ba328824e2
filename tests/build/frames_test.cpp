// The frame track against independent references: RMF against dense parallel transport
// (Bishop's rotation method), `up` against the analytic level frame and `frenet` against the
// analytic binormal on a path of very unequal segments, no flips, continuity under refinement
// (the step of the up axis shrinks with the sample spacing: no staircase), banking whose roll
// rate stays within its limit across curvature jumps, key roll, and closed loops whose frames
// close with the least twist (the holonomy, measured independently).
#include "flightpath/build/frames.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flightpath/build/arc_length_build.hpp"
#include "flightpath/build/plan.hpp"
#include "flightpath/build/timeline_build.hpp"
#include "flightpath/io/document.hpp"

namespace flightpath {
namespace {

using Quat = Eigen::Quaterniond;

Vec3 up_of(const Quat& q) { return q * Vec3::UnitY(); }
Vec3 forward_of(const Quat& q) { return q * -Vec3::UnitZ(); }
double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// Cubic Hermite arcs through points of a parametric curve (p, dp/da) at a_i = a0 + i·h.
template <class P, class D>
std::vector<BezierCurve> hermite_arcs(P p, D d, double a0, double a1, int n) {
  std::vector<BezierCurve> segs;
  const double h = (a1 - a0) / n;
  for (int i = 0; i < n; ++i) {
    const double s = a0 + i * h, e = s + h;
    segs.emplace_back(std::vector<Vec3>{p(s), p(s) + d(s) * h / 3, p(e) - d(e) * h / 3, p(e)});
  }
  return segs;
}

std::shared_ptr<const Path> helix(double r = 2.0, int turns = 3) {
  const double c = 1.0 / (2 * M_PI);
  return std::make_shared<const Path>(
      hermite_arcs([&](double a) { return Vec3(r * std::cos(a), r * std::sin(a), c * a); },
                   [&](double a) { return Vec3(-r * std::sin(a), r * std::cos(a), c); }, 0.0,
                   2 * M_PI * turns, 8 * turns));
}

struct Built {
  std::shared_ptr<const ArcLengthMap> map;
  FrameTrack track;
  Timeline timeline;
  FrameTrackReport report;
};

Built build(std::shared_ptr<const Path> path, FrameOptions::Mode mode, double speed = 0.0,
            std::vector<double> key_s = {}, std::vector<double> key_roll = {}) {
  Built b;
  b.map = std::make_shared<const ArcLengthMap>(build_arc_length_map(std::move(path)).value());
  if (speed > 0) {
    TimingOptions t;
    t.speed = speed;
    b.timeline = build_timeline(b.map->length(), {}, {}, t).value();
  }
  FrameOptions o;
  o.mode = mode;
  b.track = build_frame_track(*b.map, b.timeline, key_s, key_roll, o, &b.report).value();
  return b;
}

Quat frame_at(const Built& b, double s) {
  return b.track.orientation(s, b.map->position_at_distance(s), b.map->tangent_at_distance(s));
}

std::vector<Quat> frames(const Built& b, int n) {
  std::vector<Quat> q(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k)
    q[static_cast<size_t>(k)] = frame_at(b, b.map->length() * k / (n - 1));
  return q;
}

void expect_unit_continuous_and_aligned(const Built& b, const std::vector<Quat>& q,
                                        double max_step_angle) {
  for (size_t k = 0; k < q.size(); ++k) {
    EXPECT_NEAR(q[k].norm(), 1.0, 1e-12);
    const double s = b.map->length() * k / (q.size() - 1);
    EXPECT_GT(forward_of(q[k]).dot(b.map->tangent_at_distance(s)), 1 - 1e-9);  // -Z along travel.
    if (k > 0) {
      EXPECT_GE(q[k].coeffs().dot(q[k - 1].coeffs()), 0.0);            // No sign jumps.
      EXPECT_LT(q[k].angularDistance(q[k - 1]), max_step_angle) << k;  // No flips.
    }
  }
}

// Bishop's rotation method at n steps: the up vector carried by the least rotation between
// consecutive tangents, compared with `up` (a function of s) at every `every`-th step.
template <class Up>
double worst_against_transport(const ArcLengthMap& map, Vec3 r, int n, int every, Up up) {
  Vec3 t_prev = map.tangent_at_distance(0.0);
  double worst = 0.0;
  for (int k = 1; k <= n; ++k) {
    const double s = map.length() * k / n;
    const Vec3 t = map.tangent_at_distance(s);
    r = (Quat::FromTwoVectors(t_prev, t) * r).normalized();
    t_prev = t;
    if (k % every == 0) worst = std::max(worst, angle_between(up(s), r));
  }
  return worst;
}

TEST(FrameTrack, RmfMatchesDenseParallelTransportOnAHelix) {
  const Built b = build(helix(), FrameOptions::Mode::kRmf);
  const double worst = worst_against_transport(*b.map, up_of(frame_at(b, 0.0)), 400000, 997,
                                               [&](double s) { return up_of(frame_at(b, s)); });
  EXPECT_LT(worst, 1e-6);
  expect_unit_continuous_and_aligned(b, frames(b, 200), 0.2);
}

void expect_no_flips(std::shared_ptr<const Path> path, int samples, double max_step) {
  for (auto mode : {FrameOptions::Mode::kRmf, FrameOptions::Mode::kFrenet, FrameOptions::Mode::kUp,
                    FrameOptions::Mode::kBank}) {
    const Built b = build(path, mode, 3.0);
    expect_unit_continuous_and_aligned(b, frames(b, samples), max_step);
  }
}

TEST(FrameTrack, NoFlipsOnHelixVerticalClimbAndInflection) {
  expect_no_flips(helix(), 400, 0.2);
  // Level flight, a vertical climb straight up, then level again.
  expect_no_flips(
      std::make_shared<const Path>(std::vector<BezierCurve>{
          BezierCurve({Vec3(0, 0, 0), Vec3(3, 0, 0), Vec3(4, 0, 0), Vec3(4, 0, 1)}),
          BezierCurve({Vec3(4, 0, 1), Vec3(4, 0, 4), Vec3(4, 0, 6), Vec3(4, 0, 9)}),
          BezierCurve({Vec3(4, 0, 9), Vec3(4, 0, 10), Vec3(5, 0, 10), Vec3(8, 0, 10)})}),
      600, 0.1);
  // An S: curvature changes sign (inflection) and passes a straight stretch.
  expect_no_flips(std::make_shared<const Path>(std::vector<BezierCurve>{
                      BezierCurve({Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 2, 0), Vec3(4, 2, 0)}),
                      BezierCurve({Vec3(4, 2, 0), Vec3(5, 2, 0), Vec3(6, 2, 0), Vec3(7, 2, 0)}),
                      BezierCurve({Vec3(7, 2, 0), Vec3(9, 2, 0), Vec3(9, 0, 0), Vec3(11, 0, 0)})}),
                  600, 0.1);
}

// A 2 km straight, then a helix of radius 5: segments of very unequal length. Every mode
// against its analytic definition at 20 000 points, joins included.
TEST(FrameTrack, ExactOnVeryUnequalSegments) {
  std::vector<BezierCurve> segs = hermite_arcs(
      [](double a) { return Vec3(5 * std::cos(a), 5 * std::sin(a), 0.8 * a); },
      [](double a) { return Vec3(-5 * std::sin(a), 5 * std::cos(a), 0.8); }, 0.0, 6 * M_PI, 24);
  const Vec3 start = segs.front().control_points().front(), dir(0, 5, 0.8);
  const Vec3 far = start - 2000 * dir.normalized();
  segs.insert(segs.begin(),
              BezierCurve({far, far + (start - far) / 3, far + 2 * (start - far) / 3, start}));
  const auto path = std::make_shared<const Path>(std::move(segs));
  const Built up = build(path, FrameOptions::Mode::kUp);
  const Built frenet = build(path, FrameOptions::Mode::kFrenet);
  const Built rmf = build(path, FrameOptions::Mode::kRmf);
  const ArcLengthMap& map = *up.map;
  double worst_up = 0, worst_frenet = 0;
  for (int k = 0; k <= 20000; ++k) {
    const double s = map.length() * k / 20000;
    const Vec3 t = map.tangent_at_distance(s);
    const Vec3 level = (Vec3::UnitZ() - Vec3::UnitZ().dot(t) * t).normalized();
    worst_up = std::max(worst_up, angle_between(up_of(frame_at(up, s)), level));
    const double u = map.parameter_at(s);
    const Vec3 b = path->derivative(u, 1).cross(path->derivative(u, 2));
    if (b.norm() > 1e-9 && u > 1.0)  // The helix: the straight has no binormal.
      worst_frenet =
          std::max(worst_frenet, angle_between(up_of(frame_at(frenet, s)), b.normalized()));
  }
  EXPECT_LT(worst_up, 1e-6);
  EXPECT_LT(worst_frenet, 1e-6);
  const double worst_rmf =
      worst_against_transport(*rmf.map, up_of(frame_at(rmf, 0.0)), 2000000, 1999,
                              [&](double s) { return up_of(frame_at(rmf, s)); });
  EXPECT_LT(worst_rmf, 1e-6);
}

Document climb(bool closed, FrameOptions::Mode mode) {
  Document doc = read_document(
                     R"({"keyframes": [[0,0,0], [4,0,0], [5,0,1], [5,0,6], [5,1,8], [5,4,9]],
                         "tangents": "bisect-limited", "timing": {"speed": 5}})",
                     "climb")
                     .value();
  doc.closed = closed;
  doc.frames.mode = mode;
  return doc;
}

double largest_up_step(const Trajectory& tr, int n) {
  double worst = 0;
  Vec3 prev = up_of(tr.state_at_distance(0).orientation);
  for (int k = 1; k < n; ++k) {
    const Vec3 up = up_of(tr.state_at_distance(tr.length() * k / (n - 1)).orientation);
    worst = std::max(worst, angle_between(prev, up));
    prev = up;
  }
  return worst;
}

// The climb that turns vertical (issue 11): in every mode, ten times more samples make the
// largest step of the up axis about ten times smaller (no staircase, no snap at any key).
TEST(FrameTrack, EveryModeIsContinuousUnderRefinement) {
  for (bool closed : {false, true})
    for (auto mode :
         {FrameOptions::Mode::kUp, FrameOptions::Mode::kBank, FrameOptions::Mode::kRmf}) {
      for (bool roll : {false, true}) {
        Document doc = climb(closed, mode);
        if (roll) doc.keyframes[2].roll = 30, doc.keyframes[0].roll = -20;
        const Plan plan = build_plan(doc).value();
        const double coarse = largest_up_step(plan.trajectory(), 2000);
        const double fine = largest_up_step(plan.trajectory(), 20000);
        EXPECT_LT(fine, coarse / 5)
            << "closed " << closed << " mode " << static_cast<int>(mode) << " roll " << roll;
        EXPECT_LT(coarse, 0.05);
      }
    }
}

// Banking: the roll (about the tangent, from the level frame) never changes faster than
// max_roll_rate, though the curvature jumps at every key of this path.
TEST(FrameTrack, BankRollRateStaysWithinItsLimit) {
  Document doc = climb(false, FrameOptions::Mode::kBank);
  doc.keyframes =
      read_document(R"([[0,0,0],[10,0,0],[10,10,0],[20,10,0],[20,0,0]])", "z").value().keyframes;
  doc.timing.speed = 8;
  const Plan plan = build_plan(doc).value();
  const Trajectory& tr = plan.trajectory();
  const double rate = doc.frames.max_roll_rate_degrees * M_PI / 180;
  const int n = 40000;
  double prev_roll = 0, prev_time = 0, worst = 0, peak = 0;
  for (int k = 0; k <= n; ++k) {
    const double t = tr.start_time() + tr.duration() * k / n;
    const TrajectoryState st = tr.state_at_time(t);
    const Vec3 level = (Vec3::UnitZ() - st.tangent.z() * st.tangent).normalized();
    const Vec3 up = up_of(st.orientation);
    const double roll = std::atan2(level.cross(up).dot(st.tangent), level.dot(up));
    if (k > 0) worst = std::max(worst, std::abs(roll - prev_roll) / (t - prev_time));
    peak = std::max(peak, std::abs(roll));
    prev_roll = roll;
    prev_time = t;
  }
  EXPECT_LT(worst, rate * 1.02);
  EXPECT_GT(peak, 0.1);  // It does bank.
}

TEST(FrameTrack, UpModeStaysLevelAndBankLeansIntoTurns) {
  const double r = 10, k = 4.0 / 3.0 * std::tan(M_PI / 8) * r;
  std::vector<BezierCurve> arcs;
  for (int i = 0; i < 4; ++i) {
    const double a0 = i * M_PI / 2, a1 = (i + 1) * M_PI / 2;
    const Vec3 p0(r * std::cos(a0), r * std::sin(a0), 0), p3(r * std::cos(a1), r * std::sin(a1), 0);
    const Vec3 t0(-std::sin(a0), std::cos(a0), 0), t1(-std::sin(a1), std::cos(a1), 0);
    arcs.emplace_back(std::vector<Vec3>{p0, p0 + k * t0, p3 - k * t1, p3});
  }
  const auto path = std::make_shared<const Path>(std::move(arcs), true);
  for (const Quat& q : frames(build(path, FrameOptions::Mode::kUp), 100))
    EXPECT_GT(up_of(q).z(), 1 - 1e-9);
  // v²/r = 10 = g·tan(φ) with g = 9.81: φ ≈ 45.5°, capped at 45°.
  const Built banked = build(path, FrameOptions::Mode::kBank, 10.0);
  for (int i = 0; i < 100; ++i) {
    const double s = banked.map->length() * i / 99;
    const Vec3 up = up_of(frame_at(banked, s));
    const Vec3 x = banked.map->position_at_distance(s);
    EXPECT_NEAR(std::acos(std::clamp(up.z(), -1.0, 1.0)) * 180 / M_PI, 45.0, 0.5);
    EXPECT_GT(up.dot(Vec3(-x.x(), -x.y(), 0).normalized()), 0.5);  // Leans in.
  }
  FrameOptions o;
  o.mode = FrameOptions::Mode::kBank;
  const Result<FrameTrack> untimed = build_frame_track(*banked.map, Timeline(), {}, {}, o);
  ASSERT_FALSE(untimed);
  EXPECT_EQ(untimed.error().location.to_string(), "option frames.mode");
}

TEST(FrameTrack, KeyRollTurnsTheFrameAboutTheTangent) {
  const auto line = std::make_shared<const Path>(std::vector<BezierCurve>{
      BezierCurve({Vec3(0, 0, 0), Vec3(1, 0, 0)}), BezierCurve({Vec3(1, 0, 0), Vec3(2, 0, 0)})});
  const Built b = build(line, FrameOptions::Mode::kUp, 0.0, {0.0, 1.0, 2.0}, {0.0, 90.0, 0.0});
  EXPECT_NEAR(up_of(frame_at(b, 0.0)).z(), 1.0, 1e-12);
  // Travel +X, roll +90° right-handed about the tangent: up turns from +Z to −Y.
  EXPECT_NEAR(up_of(frame_at(b, 1.0)).y(), -1.0, 1e-12);
  EXPECT_NEAR(up_of(frame_at(b, 2.0)).z(), 1.0, 1e-12);
  const Vec3 between = up_of(frame_at(b, 1.5));
  EXPECT_GT(between.z(), 0.0);  // Partly rolled, smoothly.
  EXPECT_LT(between.z(), 1.0);
}

std::shared_ptr<const Path> orbit() {
  // 16 keys at a = k·2π/16 on [cos a, sin a, 0.2 sin 2a] (issue 16), as Hermite arcs.
  return std::make_shared<const Path>(
      hermite_arcs([](double a) { return Vec3(std::cos(a), std::sin(a), 0.2 * std::sin(2 * a)); },
                   [](double a) { return Vec3(-std::sin(a), std::cos(a), 0.4 * std::cos(2 * a)); },
                   0.0, 2 * M_PI, 16),
      true);
}

// The gentle orbit's RMF closes by itself (its holonomy is 0 by symmetry): the frame must not
// be turned at all, and must arrive where it started.
TEST(FrameTrack, GentleOrbitNeedsNoCorrection) {
  const Built b = build(orbit(), FrameOptions::Mode::kRmf);
  EXPECT_LT(std::abs(b.report.seam_twist), 1e-6);
  EXPECT_LT(angle_between(up_of(frame_at(b, 0.0)), up_of(frame_at(b, b.map->length()))), 1e-9);
  EXPECT_GT(up_of(frame_at(b, 0.0)).z(), 0.9);  // Not upside down.
  EXPECT_GT(up_of(frame_at(b, b.map->length())).z(), 0.9);
  const double worst = worst_against_transport(*b.map, up_of(frame_at(b, 0.0)), 400000, 997,
                                               [&](double s) { return up_of(frame_at(b, s)); });
  EXPECT_LT(worst, 1e-6);
}

// A knotted loop with strong torsion (holonomy about −2.2 rad): the applied seam twist equals minus
// the holonomy of the RMF, measured independently by dense parallel transport around the loop.
TEST(FrameTrack, SeamTwistIsMinusTheHolonomy) {
  const auto path = std::make_shared<const Path>(
      hermite_arcs(
          [](double a) {  // A trefoil knot.
            return Vec3(std::sin(a) + 2 * std::sin(2 * a), std::cos(a) - 2 * std::cos(2 * a),
                        -std::sin(3 * a));
          },
          [](double a) {
            return Vec3(std::cos(a) + 4 * std::cos(2 * a), -std::sin(a) + 4 * std::sin(2 * a),
                        -3 * std::cos(3 * a));
          },
          0.0, 2 * M_PI, 24),
      true);
  const Built b = build(path, FrameOptions::Mode::kRmf);
  const ArcLengthMap& map = *b.map;
  const int n = 1000000;
  const Vec3 t0 = map.tangent_at_distance(0.0);
  const Vec3 r0 = (Vec3::UnitZ() - Vec3::UnitZ().dot(t0) * t0).normalized();
  Vec3 r = r0, t_prev = t0;
  for (int k = 1; k <= n; ++k) {
    const Vec3 t = map.tangent_at_distance(map.length() * k / n);
    r = (Quat::FromTwoVectors(t_prev, t) * r).normalized();
    t_prev = t;
  }
  const double holonomy = std::atan2(r0.cross(r).dot(t0), r0.dot(r));
  EXPECT_GT(std::abs(holonomy), 0.05);  // The test means something.
  EXPECT_NEAR(b.report.seam_twist, -holonomy, 1e-6);
  EXPECT_LT(angle_between(up_of(frame_at(b, 0.0)), up_of(frame_at(b, map.length()))), 1e-9);
}

// 200 random closed loops, every strategy and mode: the frame closes, and the twist added to
// close it is at most half a turn.
TEST(FrameTrack, RandomClosedLoopsClose) {
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> coord(-10, 10);
  const std::vector<TangentStrategy> strategies = all_strategies();
  for (int trial = 0; trial < 200; ++trial) {
    Document doc;
    const int keys = 3 + trial % 6;
    for (int k = 0; k < keys; ++k) {
      Keyframe key;
      key.position = Vec3(coord(rng), coord(rng), coord(rng));
      key.roll = trial % 3 == 0 ? coord(rng) * 5 : 0.0;
      doc.keyframes.push_back(key);
    }
    doc.closed = true;
    doc.tangents.strategy = strategies[static_cast<size_t>(trial) % strategies.size()];
    doc.timed = true;
    doc.timing.speed = 4;
    const FrameOptions::Mode modes[] = {FrameOptions::Mode::kRmf, FrameOptions::Mode::kUp,
                                        FrameOptions::Mode::kBank, FrameOptions::Mode::kFrenet};
    doc.frames.mode = modes[trial % 4];
    const Plan plan = build_plan(doc).value();
    const Trajectory& tr = plan.trajectory();
    const Quat a = tr.state_at_distance(0).orientation,
               b = tr.state_at_distance(tr.length()).orientation;
    EXPECT_LT(a.angularDistance(b), 1e-9) << trial;
    FrameTrackReport report;
    build_frame_track(tr.map(), tr.timeline(), plan.keyframe_s(), plan.keyframe_roll(), doc.frames,
                      &report);
    EXPECT_LE(std::abs(report.seam_twist), M_PI) << trial;
  }
}

// Key roll on a closed loop interpolates periodically across the seam (no 40° snap).
TEST(FrameTrack, KeyRollIsPeriodicOnClosedPaths) {
  Document doc = read_document(
                     R"({"keyframes": [{"position": [10,0,0], "roll": 40}, [0,10,0], [-10,0,0],
                                       [0,-10,0]], "closed": true, "frames": {"mode": "up"}})",
                     "loop")
                     .value();
  const Plan plan = build_plan(doc).value();
  const Trajectory& tr = plan.trajectory();
  const double coarse = largest_up_step(tr, 2000), fine = largest_up_step(tr, 20000);
  EXPECT_LT(fine, coarse / 5);
  // Just before the seam the roll is already close to key 0's 40°.
  const TrajectoryState end = tr.state_at_distance(tr.length() * 0.999);
  const Vec3 level = (Vec3::UnitZ() - end.tangent.z() * end.tangent).normalized();
  EXPECT_NEAR(angle_between(level, up_of(end.orientation)) * 180 / M_PI, 40.0, 1.0);
}

}  // namespace
}  // namespace flightpath

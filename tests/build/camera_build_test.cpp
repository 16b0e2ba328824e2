// The camera rig, built from documents and checked against references that do not use it: the
// aim point (fixed, the look_at keys, the target's own plan, the camera's own path later) from
// independent evaluations, the −Z axis through it, levelness, continuity under refinement, and
// the lens channels against their closed forms.
#include "flightpath/build/camera_build.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "flightpath/build/plan.hpp"
#include "flightpath/io/document.hpp"

namespace flightpath {
namespace {

Document parse(const std::string& json) {
  Result<Document> doc = read_document(json, "test");
  EXPECT_TRUE(doc) << (doc ? "" : doc.error().to_string());
  return doc.value();
}

Plan plan_of(const std::string& json) {
  const Document doc = parse(json);
  Result<Plan> plan = build_plan(doc);
  EXPECT_TRUE(plan) << (plan ? "" : locate(plan.error(), doc).to_string());
  return plan.value();
}

std::string error_of(const std::string& json) {
  const Document doc = parse(json);
  Result<Plan> plan = build_plan(doc);
  EXPECT_FALSE(plan);
  return plan ? "" : locate(plan.error(), doc).to_string();
}

Vec3 view_axis(const Eigen::Quaterniond& q) { return q * Vec3(0, 0, -1); }
Vec3 up_axis(const Eigen::Quaterniond& q) { return q * Vec3(0, 1, 0); }

// The sine of the angle between the view axis and the direction to p.
double miss(const TrajectoryState& st, const Vec3& p) {
  const Vec3 to = (p - st.position).normalized();
  return view_axis(st.orientation).cross(to).norm() +
         std::max(0.0, -view_axis(st.orientation).dot(to));
}

// The largest angle between consecutive orientations over `times`.
double max_step(const Trajectory& tr, double t0, double t1, int n) {
  double worst = 0.0;
  Eigen::Quaterniond prev = tr.state_at_time(t0).orientation;
  for (int k = 1; k <= n; ++k) {
    const Eigen::Quaterniond q = tr.state_at_time(t0 + (t1 - t0) * k / n).orientation;
    worst = std::max(worst, prev.angularDistance(q));
    prev = q;
  }
  return worst;
}

const char* kOrbit =
    R"({"keyframes": [[10, 0, 2], [0, 10, 4], [-10, 0, 2], [0, -10, 0], [10, 0, 2]],
  "closed": true, "timing": {"duration": 8}, "camera": {"look_at": [1, 2, 0.5]}})";

TEST(CameraBuild, FixedPointIsOnTheViewAxisEverywhereAndTheCameraIsLevel) {
  const Plan plan = plan_of(kOrbit);
  const Trajectory& tr = plan.trajectory();
  ASSERT_TRUE(tr.has_aim());
  ASSERT_TRUE(tr.has_frames());
  const Vec3 p(1, 2, 0.5), up(0, 0, 1);
  for (int k = 0; k <= 4000; ++k) {
    const TrajectoryState st = tr.state_at_time(8.0 * k / 4000);
    EXPECT_LT(miss(st, p), 1e-12) << k;
    EXPECT_EQ((st.aim - p).norm(), 0.0) << k;
    // Level: +Y in the plane of the view axis and the world up, on the sky's side.
    const Vec3 d = view_axis(st.orientation), y = up_axis(st.orientation);
    EXPECT_LT(std::abs(y.dot(d.cross(up).normalized())), 1e-12) << k;
    EXPECT_GT(y.dot(up), 0.0) << k;
  }
  // Untimed, the clock is the distance: the same aim.
  const Plan still = plan_of(R"({"keyframes": [[10, 0, 2], [0, 10, 4], [-10, 0, 2]],
    "camera": {"look_at": [1, 2, 0.5]}})");
  for (int k = 0; k <= 500; ++k) {
    const TrajectoryState st = still.trajectory().state_at_distance(still.length() * k / 500);
    EXPECT_LT(miss(st, p), 1e-12) << k;
  }
}

TEST(CameraBuild, PerKeyTargetsAreHitAtTheirKeysAndFollowACurveSmoothBetween) {
  const Plan plan = plan_of(R"({"keyframes": [
      {"position": [0, 0, 2], "time": 0, "look_at": [5, 5, 0]},
      {"position": [10, 0, 2], "time": 3, "look_at": [5, -5, 1]},
      {"position": [20, 5, 3], "time": 5, "look_at": [15, 10, 0]},
      {"position": [30, 0, 2], "time": 9, "look_at": [40, 0, 0]}]})");
  const Trajectory& tr = plan.trajectory();
  const Vec3 targets[] = {{5, 5, 0}, {5, -5, 1}, {15, 10, 0}, {40, 0, 0}};
  const double times[] = {0, 3, 5, 9};
  for (int k = 0; k < 4; ++k) {
    const TrajectoryState st = tr.state_at_time(times[k]);
    EXPECT_LT((st.aim - targets[k]).norm(), 1e-12) << k;
    EXPECT_LT(miss(st, targets[k]), 1e-12) << k;
  }
  // Smooth across the inner keys: the aim curve arrives and leaves along one direction (G1, as
  // the strategy's own path is), so the aim never jumps nor turns a corner.
  for (int k = 1; k < 3; ++k) {
    const double h = 1e-6;
    const Vec3 a = tr.state_at_time(times[k] - h).aim, b = tr.state_at_time(times[k]).aim,
               c = tr.state_at_time(times[k] + h).aim;
    const Vec3 left = (b - a).normalized(), right = (c - b).normalized();
    EXPECT_LT((left - right).norm(), 1e-5) << k;
    EXPECT_LT((c - a).norm(), 1e-4) << k;
  }
  // Between the keys the view axis passes through the aim point.
  for (int k = 0; k <= 900; ++k) {
    const TrajectoryState st = tr.state_at_time(9.0 * k / 900);
    EXPECT_LT(miss(st, st.aim), 1e-12) << k;
  }
}

TEST(CameraBuild, LookAheadLooksAtThePathPointThatMuchLaterClampedAtTheEnd) {
  const std::string keys = R"("keyframes": [[0, 0, 0], [10, 5, 2], [20, -5, 4], [30, 0, 1]],
                              "timing": {"duration": 12, "ease": "in-out"})";
  const Plan plan = plan_of("{" + keys + R"(, "camera": {"look_ahead": 1.5}})");
  const Plan bare = plan_of("{" + keys + "}");  // The same path, without a camera.
  const Trajectory& tr = plan.trajectory();
  int checked = 0;
  for (int k = 0; k <= 1200; ++k) {
    const double t = 12.0 * k / 1200;
    const TrajectoryState st = tr.state_at_time(t);
    const Vec3 ahead = bare.trajectory().position_at_time(std::min(t + 1.5, 12.0));
    EXPECT_LT((st.aim - ahead).norm(), 1e-9) << t;
    EXPECT_TRUE(st.orientation.coeffs().allFinite()) << t;
    if ((ahead - st.position).norm() > 1e-3) {
      EXPECT_LT(miss(st, ahead), 1e-12) << t;
      ++checked;
    }
  }
  EXPECT_GT(checked, 1150);
}

TEST(CameraBuild, AimingStraightDownNeverFlipsAndRefinesToContinuity) {
  // A flight over the aim point: the view passes straight down at t = 5.
  const Plan plan = plan_of(R"({"keyframes": [[-10, 0, 5], [10, 0, 5]],
    "timing": {"duration": 10}, "camera": {"look_at": [0, 0, 0]}})");
  const Trajectory& tr = plan.trajectory();
  const TrajectoryState over = tr.state_at_time(5.0);
  EXPECT_LT((view_axis(over.orientation) - Vec3(0, 0, -1)).norm(), 1e-9);
  for (int k = 0; k <= 10000; ++k) {
    const TrajectoryState st = tr.state_at_time(10.0 * k / 10000);
    ASSERT_TRUE(st.orientation.coeffs().allFinite()) << k;
    EXPECT_LT(miss(st, Vec3::Zero()), 1e-12) << k;
  }
  const double coarse = max_step(tr, 4.0, 6.0, 2000), fine = max_step(tr, 4.0, 6.0, 20000);
  EXPECT_LT(coarse, 0.25);
  EXPECT_GT(coarse / fine, 7.0) << coarse << " " << fine;
  EXPECT_LT(coarse / fine, 13.0) << coarse << " " << fine;
  // Away from the pass the camera is level again.
  for (double t : {1.0, 9.0}) {
    const Eigen::Quaterniond q = tr.state_at_time(t).orientation;
    EXPECT_LT(std::abs(up_axis(q).dot(view_axis(q).cross(Vec3::UnitZ()).normalized())), 1e-12);
    EXPECT_GT(up_axis(q).z(), 0.0);
  }
}

TEST(CameraBuild, ATargetPassingThroughTheCameraStaysFiniteAndContinuous) {
  // Camera and target on one line, in opposite directions: they meet at the origin at t = 5.
  const Plan plan = plan_of(R"({"keyframes": [[-10, 0, 0], [10, 0, 0]],
    "timing": {"duration": 10},
    "camera": {"target": {"keyframes": [[10, 0, 0], [-10, 0, 0]]}, "focus_distance": "auto"}})");
  const Trajectory& tr = plan.trajectory();
  const auto& holds = tr.camera()->parts().holds;
  ASSERT_EQ(holds.size(), 1u);
  EXPECT_LE(holds[0].x0, 5.0);
  EXPECT_GE(holds[0].x1, 5.0);
  for (int k = 0; k <= 10000; ++k) {
    const TrajectoryState st = tr.state_at_time(10.0 * k / 10000);
    ASSERT_TRUE(st.orientation.coeffs().allFinite() && st.aim.allFinite()) << k;
    EXPECT_NEAR(st.orientation.norm(), 1.0, 1e-12);
    EXPECT_NEAR(st.focus_distance, std::abs(20.0 - 4.0 * st.time), 1e-9) << k;
  }
  // Before and after: toward the target; through the hold: a continuous turn.
  EXPECT_LT((view_axis(tr.state_at_time(4.0).orientation) - Vec3::UnitX()).norm(), 1e-12);
  EXPECT_LT((view_axis(tr.state_at_time(6.0).orientation) + Vec3::UnitX()).norm(), 1e-12);
  const double w = holds[0].x1 - holds[0].x0;
  const double t0 = holds[0].x0 - w, t1 = holds[0].x1 + w;
  const double coarse = max_step(tr, t0, t1, 300), fine = max_step(tr, t0, t1, 3000);
  EXPECT_GT(coarse / fine, 7.0) << coarse << " " << fine;
}

// Red team finding 10: where the aim point meets the camera the view is its limit from before:
// the look-ahead's clamped end looks along the direction of travel (the step into the last
// sample shrinks with the sampling interval; it was 0.56 rad at every rate, the end turned to
// the first node's direction), and a camera flying through a fixed look-at point still looks
// where it came from at the point itself (it showed the middle of the 180° turn, a 90° step).
TEST(CameraBuild, WhereTheAimPointMeetsTheCameraTheViewIsTheLimitFromBefore) {
  const Plan ahead = plan_of(R"({"keyframes": [{"position": [0, 0, 0], "time": 0},
    {"position": [5, 1, 0], "time": 1}, {"position": [10, 0, 0], "time": 2}],
    "camera": {"look_ahead": 0.5}})");
  const Trajectory& tr = ahead.trajectory();
  const TrajectoryState end = tr.state_at_time(2.0);
  EXPECT_LT((view_axis(end.orientation) - end.tangent).norm(), 1e-5);
  const auto step_into_end = [&](double dt) {
    return tr.state_at_time(2.0 - dt).orientation.angularDistance(end.orientation);
  };
  const double coarse = step_into_end(1e-3), fine = step_into_end(1e-5);
  EXPECT_LT(coarse, 0.01);
  EXPECT_GT(coarse / fine, 20.0) << coarse << " " << fine;

  const Plan through = plan_of(R"({"keyframes": [{"position": [1, 0, 0], "time": 0},
    {"position": [0, 0, 0], "time": 1}, {"position": [-1, 0, 0], "time": 2}],
    "camera": {"look_at": [0, 0, 0]}})");
  const Trajectory& fly = through.trajectory();
  const Eigen::Quaterniond at = fly.state_at_time(1.0).orientation;
  EXPECT_LT((view_axis(at) + Vec3::UnitX()).norm(), 0.01);
  EXPECT_LT(fly.state_at_time(1.0 - 1e-4).orientation.angularDistance(at), 0.01);
  // Leaving, it looks back at the point: the 180° turn is inherent to looking at it.
  EXPECT_LT((view_axis(fly.state_at_time(1.0 + 1e-4).orientation) - Vec3::UnitX()).norm(), 1e-9);
}

TEST(CameraBuild, FocalLengthsBecomeFieldsOfViewAndKeyLensValuesAreMonotone) {
  EXPECT_NEAR(CameraTrack::fov_of_focal_length(50, 24), 2 * std::atan(12.0 / 50) * 180 / M_PI,
              1e-12);
  EXPECT_NEAR(CameraTrack::fov_of_focal_length(12, 24), 90.0, 1e-12);
  const Plan plan = plan_of(R"({"keyframes": [
      {"position": [0, 0, 0], "time": 0, "fov": 60, "focus_distance": 2},
      {"position": [4, 0, 0], "time": 1, "fov": 30},
      {"position": [8, 1, 0], "time": 2, "focal_length": 44.785, "focus_distance": 9},
      {"position": [12, 0, 0], "time": 6, "fov": 10, "focus_distance": 9}],
    "camera": {"sensor": 24}})");
  const Trajectory& tr = plan.trajectory();
  ASSERT_TRUE(tr.has_fov() && tr.has_focus());
  EXPECT_FALSE(tr.has_aim());
  const double third = CameraTrack::fov_of_focal_length(44.785, 24);
  EXPECT_NEAR(third, 30.0, 1e-3);
  EXPECT_EQ(tr.state_at_time(0).fov, 60.0);
  EXPECT_EQ(tr.state_at_time(1).fov, 30.0);
  EXPECT_NEAR(tr.state_at_time(2).fov, third, 1e-12);
  EXPECT_EQ(tr.state_at_time(6).fov, 10.0);
  double prev_fov = 61, prev_focus = 0;
  for (int k = 0; k <= 6000; ++k) {
    const TrajectoryState st = tr.state_at_time(6.0 * k / 6000);
    EXPECT_LE(st.fov, prev_fov + 1e-12) << st.time;  // Never rises between falling keys.
    EXPECT_GE(st.fov, 10.0);
    EXPECT_GE(st.focus_distance, prev_focus - 1e-12) << st.time;
    EXPECT_LE(st.focus_distance, 9.0 + 1e-12) << st.time;  // No overshoot past the last 9.
    if (st.time >= 2.0) {
      EXPECT_NEAR(st.focus_distance, 9.0, 1e-12);
    }
    prev_fov = st.fov;
    prev_focus = st.focus_distance;
  }
  // Between keys 1 and 2 the values are within [third, 30] (nearly flat data stays flat).
  for (int k = 0; k <= 100; ++k) {
    const double f = tr.state_at_time(1.0 + k / 100.0).fov;
    EXPECT_GE(f, std::min(third, 30.0) - 1e-12);
    EXPECT_LE(f, std::max(third, 30.0) + 1e-12);
  }
  // One value all along.
  const Plan fixed =
      plan_of(R"({"keyframes": [[0, 0, 0], [1, 0, 0]], "camera": {"focal_length": 50}})");
  EXPECT_NEAR(fixed.trajectory().state_at_distance(0.5).fov,
              CameraTrack::fov_of_focal_length(50, 24), 1e-12);
}

TEST(CameraBuild, WithoutACameraNothingChanges) {
  const Plan plan = plan_of(R"({"keyframes": [[0, 0, 0], [1, 0, 0], [2, 1, 0]]})");
  EXPECT_FALSE(plan.trajectory().camera());
  EXPECT_FALSE(plan.trajectory().has_frames());
  const Samples s = sample_plan(plan, {}, 1000).value();
  EXPECT_TRUE(s.aim.empty() && s.fov.empty() && s.focus_distance.empty());
}

TEST(CameraBuild, BuildErrorsNameTheField) {
  EXPECT_EQ(error_of(R"({"keyframes": [{"position": [0, 0, 0], "time": 0},
      {"position": [1, 0, 0], "time": 2}],
      "camera": {"target": {"keyframes": [[0, 1, 0], [1, 1, 0]]}}})"),
            "/camera/target: needs its own timing (\"timing\" or keyframe times) when the "
            "keyframes have times");
  EXPECT_EQ(error_of(R"({"keyframes": [[0, 0, 0], [1, 0, 0]], "camera": {"look_ahead": 1}})"),
            "/camera/look_ahead: is followed in time: the path needs timing (\"timing\" or "
            "keyframe times)");
  EXPECT_EQ(error_of(R"({"keyframes": [{"position": [0, 0, 0], "look_at": [1, 1, 1]},
      [1, 0, 0]]})"),
            "/keyframes/1: missing \"look_at\": when one keyframe has a look_at, every keyframe "
            "must");
  EXPECT_EQ(
      error_of(R"({"keyframes": [[0, 0, 0], [1, 0, 0]], "camera": {"focus_distance": "auto"}})"),
      "/camera/focus_distance: \"auto\" focuses on the aim point: give look_at, target, "
      "look_ahead or the keys' look_at");
  EXPECT_EQ(error_of(R"({"keyframes": [[0, 0, 0], [1, 0, 0]], "timing": {"duration": 1},
      "camera": {"target": {"keyframes": [{"position": [0, 1, 0], "time": 1},
                                          {"position": [1, 1, 0], "time": 1.5}],
                            "timing": {"max_speed": 1}}}})"),
            "/camera/target/keyframes/1/time: reaching this key at 1.5 s needs a speed of 2, above "
            "max_speed 1");
}

}  // namespace
}  // namespace flightpath

// Timelines: keyframe times hit, speed never negative, easing from and to rest, limits held
// between samples, and the closed forms of constant speed and the trapezoid.
#include "flightpath/build/timeline_build.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace flightpath {
namespace {

// Dense checks between samples: s non-decreasing, speed ≥ 0, speed and acceleration within
// limits, and speed the derivative of distance (central differences).
void expect_well_behaved(const Timeline& tl, double max_speed, double max_accel) {
  const int n = 20000;
  double previous = tl.distance_at(0.0);
  for (int k = 1; k <= n; ++k) {
    const double t = tl.duration() * k / n;
    const double s = tl.distance_at(t);
    ASSERT_GE(s, previous - 1e-12);
    previous = s;
    EXPECT_GE(tl.speed_at(t), 0.0);
    EXPECT_LE(tl.speed_at(t), max_speed * (1 + 1e-9));
    EXPECT_LE(std::abs(tl.acceleration_at(t)), max_accel * (1 + 1e-9));
    // Away from piece boundaries (where the acceleration may jump), speed is ds/dt.
    bool near_boundary = false;
    for (const auto& p : tl.pieces())
      near_boundary = near_boundary || std::abs(t - p.t_start) < 1e-4 * tl.duration();
    if (k < n && !near_boundary) {
      const double h = 1e-6 * tl.duration();
      const double fd = (tl.distance_at(t + h) - tl.distance_at(t - h)) / (2 * h);
      EXPECT_NEAR(tl.speed_at(t), fd, 1e-5 * (1 + fd));
    }
  }
}

TEST(Timeline, ConstantSpeedAndDuration) {
  TimingOptions o;
  o.speed = 2.0;
  const Timeline a = build_timeline(10.0, {}, {}, o).value();
  EXPECT_DOUBLE_EQ(a.duration(), 5.0);
  EXPECT_DOUBLE_EQ(a.distance_at(2.5), 5.0);
  EXPECT_DOUBLE_EQ(a.speed_at(1.0), 2.0);
  EXPECT_EQ(a.acceleration_at(1.0), 0.0);
  TimingOptions d;
  d.duration = 4.0;
  const Timeline b = build_timeline(10.0, {}, {}, d).value();
  EXPECT_DOUBLE_EQ(b.speed_at(2.0), 2.5);
  EXPECT_DOUBLE_EQ(b.time_at_distance(5.0), 2.0);
}

TEST(Timeline, EasingStartsAndEndsAtRest) {
  for (auto ease :
       {TimingOptions::Ease::kIn, TimingOptions::Ease::kOut, TimingOptions::Ease::kInOut}) {
    TimingOptions o;
    o.duration = 10.0;
    o.ease = ease;
    const Timeline tl = build_timeline(30.0, {}, {}, o).value();
    EXPECT_NEAR(tl.duration(), 10.0, 1e-12);
    EXPECT_NEAR(tl.distance_at(10.0), 30.0, 1e-12);
    const bool in = ease != TimingOptions::Ease::kOut, out = ease != TimingOptions::Ease::kIn;
    if (in) {
      EXPECT_EQ(tl.speed_at(0.0), 0.0);
      EXPECT_NEAR(tl.acceleration_at(0.0), 0.0, 1e-12);  // Smooth start: no jolt.
    }
    if (out) {
      EXPECT_NEAR(tl.speed_at(10.0), 0.0, 1e-12);
      EXPECT_NEAR(tl.acceleration_at(10.0), 0.0, 1e-12);
    }
    // Cruise speed: L / (D - R/2 per ramp), R = D/4.
    const double ramps = (in ? 1 : 0) + (out ? 1 : 0);
    EXPECT_NEAR(tl.speed_at(5.0), 30.0 / (10.0 - 0.5 * 2.5 * ramps), 1e-12);
    expect_well_behaved(tl, 1e9, 1e9);
  }
}

TEST(Timeline, KeyframeTimesAreHitExactlyAndSpeedNeverNegative) {
  // Very uneven keys, including a repeated key (a hold: zero distance in 1 s).
  const std::vector<double> s = {0.0, 10.0, 10.5, 10.5, 40.0, 41.0};
  const std::vector<double> t = {0.0, 1.0, 4.0, 5.0, 6.0, 20.0};
  const Timeline tl = build_timeline(41.0, s, t, {}).value();
  for (size_t i = 0; i < s.size(); ++i) {
    EXPECT_NEAR(tl.distance_at(t[i]), s[i], 1e-9 * 41.0);
    // Time from distance is exact where the speed is not zero (here: all but the hold's ends).
    if (i != 2 && i != 3) {
      EXPECT_NEAR(tl.time_at_distance(s[i]), t[i], 1e-9);
    }
    EXPECT_NEAR(tl.distance_at(tl.time_at_distance(s[i])), s[i], 1e-9);
  }
  EXPECT_EQ(tl.speed_at(4.5), 0.0);  // The hold.
  // No overshoot: between keys the distance stays within the two keys' distances.
  for (size_t i = 0; i + 1 < s.size(); ++i)
    for (int k = 0; k <= 100; ++k) {
      const double d = tl.distance_at(t[i] + (t[i + 1] - t[i]) * k / 100);
      EXPECT_GE(d, s[i] - 1e-12);
      EXPECT_LE(d, s[i + 1] + 1e-12);
    }
  expect_well_behaved(tl, 1e9, 1e9);
}

TEST(Timeline, LimitsGiveTheTrapezoidAndRejectInfeasibleKeys) {
  TimingOptions o;
  o.max_speed = 4.0;
  o.max_accel = 2.0;
  const Timeline tl = build_timeline(20.0, {}, {}, o).value();
  // Accelerate 2 s to 4 (4 units), cruise 12 units in 3 s, brake 2 s: 7 s in all.
  EXPECT_NEAR(tl.duration(), 7.0, 1e-12);
  EXPECT_NEAR(tl.speed_at(3.0), 4.0, 1e-12);
  EXPECT_NEAR(tl.acceleration_at(1.0), 2.0, 1e-12);
  expect_well_behaved(tl, 4.0, 2.0);
  // A short path never reaches max_speed: a triangle.
  const Timeline tri = build_timeline(2.0, {}, {}, o).value();
  EXPECT_NEAR(tri.duration(), 2.0, 1e-12);
  expect_well_behaved(tri, 4.0, 2.0);
  // Keyframe times needing speed 10 > max_speed 4 name the key.
  const Result<Timeline> bad = build_timeline(20.0, {0.0, 10.0, 20.0}, {0.0, 1.0, 6.0}, o);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().location.to_string(), "key 1 time");
  EXPECT_NE(bad.error().message.find("above max_speed 4"), std::string::npos);
  // Duration too short for the speed limit.
  TimingOptions d;
  d.duration = 1.0;
  d.max_speed = 4.0;
  EXPECT_EQ(build_timeline(20.0, {}, {}, d).error().location.to_string(), "option timing.duration");
}

TEST(Timeline, EasingWithAccelerationLimitStaysWithinIt) {
  TimingOptions o;
  o.speed = 5.0;
  o.max_accel = 3.0;
  o.ease = TimingOptions::Ease::kInOut;
  const Timeline tl = build_timeline(50.0, {}, {}, o).value();
  expect_well_behaved(tl, 5.0, 3.0);
  EXPECT_NEAR(tl.speed_at(tl.duration() / 2), 5.0, 1e-12);
}

}  // namespace
}  // namespace flightpath

// Timelines: keyframe times hit, speed never negative, easing from and to rest, limits held
// between samples, and the closed forms of constant speed and the trapezoid.
#include "flightpath/build/timeline_build.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

namespace flightpath {
namespace {

// Speed and acceleration from distance_at alone (central first and second differences), away
// from the pieces' boundaries: an independent check that a limit holds between samples.
struct Measured {
  double max_speed = 0, max_accel = 0, min_speed = 1e300;
};
Measured measure_by_differences(const Timeline& tl, int samples = 10000) {
  Measured m;
  const double D = tl.duration(), h = 1e-5 * D;
  for (int k = 1; k < samples; ++k) {
    const double t = tl.start_time() + D * k / samples;
    bool near_boundary = false;
    for (const auto& p : tl.pieces())
      near_boundary = near_boundary || std::abs(t - p.t_start) < 2 * h;
    if (near_boundary) continue;
    const double a = tl.distance_at(t - h), b = tl.distance_at(t), c = tl.distance_at(t + h);
    m.max_speed = std::max(m.max_speed, (c - a) / (2 * h));
    m.min_speed = std::min(m.min_speed, (c - a) / (2 * h));
    m.max_accel = std::max(m.max_accel, std::abs(c - 2 * b + a) / (h * h));
  }
  return m;
}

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

// max_accel without easing: the motion starts and ends at rest and ramps at max_accel. Over a
// duration D the cruise speed v solves L = v·(D − v/A) (smaller root); with L = 5, A = 1, D = 6:
// v = 1, ramps of 1 s covering 0.5 each (closed form).
TEST(Timeline, MaxAccelWithoutEasingStartsAndStopsAtRest) {
  TimingOptions o;
  o.duration = 6.0;
  o.max_accel = 1.0;
  const Timeline tl = build_timeline(5.0, {}, {}, o).value();
  EXPECT_NEAR(tl.duration(), 6.0, 1e-12);
  EXPECT_NEAR(tl.distance_at(6.0), 5.0, 1e-12);
  EXPECT_EQ(tl.speed_at(0.0), 0.0);
  EXPECT_NEAR(tl.speed_at(6.0), 0.0, 1e-12);
  EXPECT_NEAR(tl.speed_at(3.0), 1.0, 1e-12);
  EXPECT_NEAR(tl.acceleration_at(0.5), 1.0, 1e-12);
  EXPECT_NEAR(tl.distance_at(1.0), 0.5, 1e-12);
  const Measured m = measure_by_differences(tl);
  EXPECT_LE(m.max_accel, 1.0 + 1e-4);
  EXPECT_LE(m.max_speed, 1.0 + 1e-6);
  // The case: 3 s is too short; the fastest motion within max_accel 1 over 5 units
  // is the triangle of 2·√5 ≈ 4.4721 s.
  o.duration = 3.0;
  const Result<Timeline> bad = build_timeline(5.0, {}, {}, o);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().location.to_string(), "option timing.duration");
  EXPECT_NE(bad.error().message.find("max_accel 1"), std::string::npos) << bad.error().message;
  EXPECT_NE(bad.error().message.find("4.473 s"), std::string::npos) << bad.error().message;
  o.duration = 4.473;  // The figure the message gives is feasible.
  ASSERT_TRUE(build_timeline(5.0, {}, {}, o).ok());
  // A cruise speed with max_accel: ramps of v/A at both ends.
  TimingOptions v;
  v.speed = 2.0;
  v.max_accel = 4.0;
  const Timeline cruise = build_timeline(10.0, {}, {}, v).value();
  EXPECT_NEAR(cruise.duration(), 0.5 + 4.5 + 0.5, 1e-12);  // 0.5 units each ramp, 9 cruising.
  EXPECT_EQ(cruise.speed_at(0.0), 0.0);
  EXPECT_NEAR(cruise.speed_at(cruise.duration()), 0.0, 1e-12);
  EXPECT_LE(measure_by_differences(cruise).max_accel, 4.0 * (1 + 1e-4));
  // Too short a path to reach that speed and stop within the limit: an error naming both.
  v.speed = 20.0;
  const Result<Timeline> fast = build_timeline(10.0, {}, {}, v);
  ASSERT_FALSE(fast.ok());
  EXPECT_EQ(fast.error().location.to_string(), "option timing.speed");
  EXPECT_NE(fast.error().message.find("max_accel 4"), std::string::npos);
}

// Limits alone with easing on a path too short to reach max_speed: the peak speed drops until
// the two smoothstep ramps (each 1.5·v/A s covering 0.75·v²/A) fit: v = √(L·A/1.5).
TEST(Timeline, EasedLimitsOnAShortPathLowerThePeakSpeed) {
  TimingOptions o;
  o.max_speed = 10.0;
  o.max_accel = 1.0;
  o.ease = TimingOptions::Ease::kInOut;
  const Result<Timeline> r = build_timeline(5.0, {}, {}, o);
  ASSERT_TRUE(r.ok()) << r.error().to_string();
  const Timeline& tl = r.value();
  const double v = std::sqrt(5.0 / 1.5);  // 1.826
  EXPECT_NEAR(tl.speed_at(tl.duration() / 2), v, 1e-12);
  EXPECT_NEAR(tl.duration(), 2 * 1.5 * v, 1e-12);
  EXPECT_NEAR(tl.distance_at(tl.duration()), 5.0, 1e-12);
  const Measured m = measure_by_differences(tl);
  EXPECT_LE(m.max_accel, 1.0 + 1e-4);
  EXPECT_GT(m.max_accel, 0.99);  // The ramps use the limit.
  // Ease in only: the end stops at rest at a constant max_accel.
  o.ease = TimingOptions::Ease::kIn;
  const Timeline in = build_timeline(5.0, {}, {}, o).value();
  EXPECT_NEAR(in.speed_at(in.duration()), 0.0, 1e-12);
  EXPECT_NEAR(in.acceleration_at(in.duration()), -1.0, 1e-12);
  EXPECT_LE(measure_by_differences(in).max_accel, 1.0 + 1e-4);
}

// Easing with keyframe times: a ramp of ease_time seconds from rest (zero speed and
// acceleration at the key) inside the end key interval, every key still hit at its time, no
// backing up; different ease times give different motions.
TEST(Timeline, EaseWithKeyTimesHonoursTheRampAndHitsEveryKey) {
  const std::vector<double> s = {0.0, 10.0, 21.0, 30.0, 41.0, 51.0};
  const std::vector<double> t = {0.0, 3.0, 5.5, 8.0, 11.0, 14.0};
  std::vector<double> at_one_second;
  for (double ease_time : {0.5, 1.5, 3.0}) {
    for (auto ease :
         {TimingOptions::Ease::kIn, TimingOptions::Ease::kOut, TimingOptions::Ease::kInOut}) {
      TimingOptions o;
      o.ease = ease;
      o.ease_time = ease_time;
      const Result<Timeline> r = build_timeline(51.0, s, t, o);
      ASSERT_TRUE(r.ok()) << r.error().to_string();
      const Timeline& tl = r.value();
      SCOPED_TRACE(std::to_string(ease_time) + " " + std::to_string(int(ease)));
      for (size_t i = 0; i < s.size(); ++i) EXPECT_NEAR(tl.distance_at(t[i]), s[i], 1e-9);
      const bool in = ease != TimingOptions::Ease::kOut, out = ease != TimingOptions::Ease::kIn;
      // Zero speed and acceleration at an eased end, from distances alone: s(δ) ∝ δ³ (a
      // doubled δ gives 8× the distance; zero speed with an acceleration would give 4×).
      const double d = 1e-3 * ease_time;
      if (in) {
        EXPECT_NEAR(tl.distance_at(2 * d) / tl.distance_at(d), 8.0, 0.05);
        EXPECT_EQ(tl.speed_at(0.0), 0.0);
        EXPECT_EQ(tl.acceleration_at(0.0), 0.0);
        EXPECT_EQ(tl.pieces().front().dt, ease_time);  // The ramp lasts ease_time.
      }
      if (out) {
        EXPECT_NEAR((51.0 - tl.distance_at(14.0 - 2 * d)) / (51.0 - tl.distance_at(14.0 - d)), 8.0,
                    0.05);
        EXPECT_NEAR(tl.speed_at(14.0), 0.0, 1e-12);
        EXPECT_NEAR(tl.acceleration_at(14.0), 0.0, 1e-9);
        EXPECT_NEAR(tl.pieces().back().dt, ease_time, 1e-12);
      }
      // No backing up, no overshoot between keys.
      for (size_t i = 0; i + 1 < s.size(); ++i)
        for (int k = 0; k <= 200; ++k) {
          const double x = tl.distance_at(t[i] + (t[i + 1] - t[i]) * k / 200);
          EXPECT_GE(x, s[i] - 1e-9);
          EXPECT_LE(x, s[i + 1] + 1e-9);
        }
      EXPECT_GE(measure_by_differences(tl).min_speed, -1e-6);
      if (ease == TimingOptions::Ease::kInOut) at_one_second.push_back(tl.distance_at(1.0));
    }
  }
  EXPECT_NE(at_one_second[0], at_one_second[1]);
  EXPECT_NE(at_one_second[1], at_one_second[2]);
  // ease_fraction with key times is of the end interval: 0.25 of 3 s here.
  TimingOptions f;
  f.ease = TimingOptions::Ease::kInOut;
  const Timeline tf = build_timeline(51.0, s, t, f).value();
  EXPECT_NEAR(tf.pieces().front().dt, 0.75, 1e-15);
  // A ramp longer than its key interval does not fit: an error naming ease_time.
  f.ease_time = 3.5;
  const Result<Timeline> bad = build_timeline(51.0, s, t, f);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().location.to_string(), "option timing.ease_time");
}

TEST(Timeline, EasedKeyTimesKeepAbsoluteTimes) {
  TimingOptions o;
  o.ease = TimingOptions::Ease::kInOut;
  o.ease_time = 1.0;
  const Timeline tl = build_timeline(20.0, {0.0, 8.0, 20.0}, {2.0, 5.0, 9.0}, o).value();
  EXPECT_EQ(tl.start_time(), 2.0);
  EXPECT_NEAR(tl.end_time(), 9.0, 1e-15);
  EXPECT_EQ(tl.pieces().front().t_start, 2.0);
  EXPECT_EQ(tl.pieces().front().dt, 1.0);
  EXPECT_EQ(tl.speed_at(2.0), 0.0);
  EXPECT_NEAR(tl.distance_at(5.0), 8.0, 1e-12);
  EXPECT_NEAR(tl.speed_at(9.0), 0.0, 1e-12);
}

TEST(Timeline, KeyTimesUnderMaxAccelStartAndStopAtRest) {
  TimingOptions o;
  o.max_accel = 50.0;
  const Timeline tl = build_timeline(30.0, {0.0, 10.0, 30.0}, {0.0, 2.0, 5.0}, o).value();
  EXPECT_EQ(tl.speed_at(0.0), 0.0);
  EXPECT_NEAR(tl.speed_at(5.0), 0.0, 1e-12);
  EXPECT_LE(measure_by_differences(tl).max_accel, 50.0 * (1 + 1e-4));
  o.max_accel = 1.0;  // Too low for these times: the key is named.
  const Result<Timeline> bad = build_timeline(30.0, {0.0, 10.0, 30.0}, {0.0, 2.0, 5.0}, o);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().location.to_string(), "key 1 time");
}

}  // namespace
}  // namespace flightpath

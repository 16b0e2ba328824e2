// The jerk-limited solve of mode fastest: on a straight run its grid motion approaches the
// textbook double-S (rest to rest within V, A and J), every limit it was given holds at the
// speeds it returns (recomputed here from the speeds alone), and a turn's cap is met.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "build/jerk_limited_speeds.hpp"

namespace flightpath {
namespace {

using timing_detail::SpeedGrid;
using timing_detail::Values;

// Nodes on [0, L] at L·(3u² − 2u³), u = k/N: closer together near both ends, where the motion
// starts and stops (a cell's time from rest grows as its length to the third).
SpeedGrid run(double L, int N, double cap) {
  SpeedGrid g;
  for (int k = 0; k <= N; ++k) {
    const double u = static_cast<double>(k) / N;
    g.s.push_back(L * (3 * u * u - 2 * u * u * u));
    g.node_cap.push_back(cap);
  }
  g.cell_cap.assign(static_cast<std::size_t>(N), cap);
  return g;
}

// A start that leaves rest as a jerk-limited launch does, v = (J/2)·(6·d/J)^(2/3) at a distance
// d from the nearer end, a half of it, under the caps.
Values launch(const SpeedGrid& g, double J) {
  Values v(g.s.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double d = std::min(g.s[i] - g.s.front(), g.s.back() - g.s[i]);
    v[i] = std::min(g.node_cap[i], 0.25 * J * std::cbrt(36.0 * d * d / (J * J)));
  }
  return v;
}

double motion_time(const SpeedGrid& g, const Values& v) {
  double t = 0.0;
  for (std::size_t i = 0; i + 1 < g.s.size(); ++i)
    t += 2.0 * (g.s[i + 1] - g.s[i]) / (v[i] + v[i + 1]);
  return t;
}

// Every limit, from the speeds alone: caps, |a| ≤ A in each cell, and each node's step in
// acceleration within J times its share of the time (half its cells') and J·share_cap.
void expect_within(const SpeedGrid& g, const Values& v, const JerkStepLimits& l) {
  const std::size_t n = g.s.size();
  const auto accel = [&](std::size_t i) {  // Cell i's; 0 outside the motion.
    return i + 1 < n ? (v[i + 1] * v[i + 1] - v[i] * v[i]) / (2 * (g.s[i + 1] - g.s[i])) : 0.0;
  };
  EXPECT_EQ(v.front(), 0.0);
  EXPECT_EQ(v.back(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_LE(v[i], g.node_cap[i] * (1 + 1e-12)) << i;
    if (i + 1 < n) {
      ASSERT_LE(std::abs(accel(i)), l.A * (1 + 1e-9)) << i;
    }
    double share = 0.0;
    if (i > 0) share += (g.s[i] - g.s[i - 1]) / (v[i - 1] + v[i]);
    if (i + 1 < n) share += (g.s[i + 1] - g.s[i]) / (v[i] + v[i + 1]);
    const double before = i > 0 ? accel(i - 1) : 0.0;
    ASSERT_LE(std::abs(accel(i) - before), l.J * std::min(share, l.share_cap) * (1 + 1e-9)) << i;
  }
}

// Rest to rest over L within V, A and J when both V and A are reached (Biagiotti & Melchiorri,
// Trajectory Planning for Automatic Machines and Robots, §3.4): ramps of A/J + V/A, then cruise.
double double_s_time(double L, double V, double A, double J) {
  const double ramp = A / J + V / A;
  EXPECT_GE(L, V * ramp);
  return L / V + ramp;
}

TEST(JerkLimitedSpeeds, AStraightRunApproachesTheTextbookDoubleS) {
  const JerkStepLimits limits{3.0, 3.2, 0.02};
  const double reference = double_s_time(30.0, 8.0, 3.0, 3.2);
  for (int N : {1600, 6400}) {
    const SpeedGrid g = run(30.0, N, 8.0);
    JerkSolveReport report;
    const Values v = jerk_limited_node_speeds(g, launch(g, 3.2), limits, 200, &report);
    ASSERT_TRUE(report.within_limits);
    expect_within(g, v, limits);
    const double t = motion_time(g, v);
    EXPECT_NEAR(report.final_time, t, 1e-9 * t);
    EXPECT_LT(report.final_time, report.initial_time);
    // Never faster than the continuous optimum, and closer to it on the finer grid (1600
    // nodes: 7.391 s, 6400: 7.3542 s, the double-S 7.35417 s).
    EXPECT_GE(t, reference * (1 - 1e-6)) << N;
    EXPECT_LE(t, reference * (N == 1600 ? 1.01 : 1.001)) << N << " " << t << " " << reference;
    EXPECT_GT(report.iterations, 0);
    EXPECT_LT(report.iterations, 200);
  }
}

TEST(JerkLimitedSpeeds, ACapOnAStretchHoldsAndCostsOnlyTheRampsAroundIt) {
  // A cap of 2 over [14, 16] in a run capped at 8.
  SpeedGrid g = run(30.0, 1600, 8.0);
  for (std::size_t i = 0; i + 1 < g.s.size(); ++i)
    if (g.s[i + 1] > 14.0 && g.s[i] < 16.0) g.cell_cap[i] = 2.0;
  for (std::size_t i = 0; i < g.s.size(); ++i)
    if ((i > 0 && g.cell_cap[i - 1] < 8.0) || (i + 1 < g.s.size() && g.cell_cap[i] < 8.0))
      g.node_cap[i] = 2.0;
  const JerkStepLimits limits{3.0, 3.2, 0.02};
  JerkSolveReport report;
  const Values v = jerk_limited_node_speeds(g, launch(g, 3.2), limits, 200, &report);
  ASSERT_TRUE(report.within_limits);
  expect_within(g, v, limits);
  for (std::size_t i = 0; i < g.s.size(); ++i)
    if (g.s[i] >= 14.0 && g.s[i] <= 16.0) {
      EXPECT_LE(v[i], 2.0 * (1 + 1e-12)) << g.s[i];
    }
  // Without a jerk limit the fastest motion is two triangles of ±A around the stretch at 2:
  // peaks of sqrt(A·14 + 2) and 8.5 s. The jerk limit adds at most A/J to each of its four
  // ramps (the double-S's ramp against the trapezoid's).
  const double peak = std::sqrt(3.0 * 14.0 + 2.0), without = 2 * ((2 * peak - 2) / 3.0) + 1.0;
  EXPECT_NEAR(without, 8.5, 0.05);
  EXPECT_GE(report.final_time, without);
  EXPECT_LE(report.final_time, without + 4 * 3.0 / 3.2);
}

}  // namespace
}  // namespace flightpath

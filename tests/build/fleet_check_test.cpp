// The fleet check against closed forms (straight crossing paths, a near miss between frames,
// parallel translated paths, hand-computed peaks of speed, acceleration and altitude) and,
// on random small fleets, against a brute-force minimum over 10^5 time samples per pair.
#include "flightpath/build/fleet_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <vector>

#include "flightpath/build/fleet.hpp"

namespace flightpath {
namespace {

// A straight path from a to b at constant speed, starting at t = 0.
Document straight(const Vec3& a, const Vec3& b, double speed) {
  Document doc;
  Keyframe k0, k1;
  k0.position = a, k1.position = b;
  doc.keyframes = {k0, k1};
  doc.timed = true;
  doc.timing.speed = speed;
  return doc;
}

Fleet build(std::vector<Document> docs, unsigned workers = 0) {
  FleetSpec spec;
  for (std::size_t i = 0; i < docs.size(); ++i)
    spec.paths.push_back({"p" + std::to_string(i), std::move(docs[i])});
  Result<Fleet> fleet = build_fleet(spec, workers);
  EXPECT_TRUE(fleet) << (fleet ? "" : fleet.error().to_string());
  return std::move(fleet).value();
}

// Limits loose enough that only the separation is judged.
SafetyOptions loose() {
  SafetyOptions s;
  s.max_speed_horizontal = s.max_speed_up = s.max_speed_down = 1e6;
  s.max_accel = 1e9;
  s.max_altitude = 1e6;
  return s;
}

TEST(FleetCheck, StraightCrossingPathsMatchTheClosedForm) {
  // A(t) = (−10 + 10t, 0, 5), B(t) = (1, −12 + 10t, 6): Δ = (10t − 11, 12 − 10t, −1), closest
  // at t = 1.15 where Δ = (0.5, 0.5, −1), d = √1.5; |Δ|² < 9 for 10t ∈ 11.5 ± √60/4.
  const Fleet fleet =
      build({straight({-10, 0, 5}, {10, 0, 5}, 10), straight({1, -12, 6}, {1, 8, 6}, 10)});
  for (double t : {0.3, 1.15, 1.9}) {  // The premise: both move as the formulas say.
    EXPECT_NEAR((fleet.trajectories[0]->position_at_time(t) - Vec3(-10 + 10 * t, 0, 5)).norm(), 0,
                1e-9);
    EXPECT_NEAR((fleet.trajectories[1]->position_at_time(t) - Vec3(1, -12 + 10 * t, 6)).norm(), 0,
                1e-9);
  }
  const SafetyOptions safety = loose();
  const double tol = safety.tolerance * safety.separation;
  Result<FleetReport> report = check_fleet(fleet, safety);
  ASSERT_TRUE(report) << report.error().to_string();
  const Approach& m = report.value().min_separation;
  const double exact = std::sqrt(1.5);
  EXPECT_TRUE(m.certified);
  EXPECT_LE(m.lower_bound, exact + 1e-9);
  EXPECT_GE(m.value, exact - 1e-9);
  EXPECT_LE(m.value - m.lower_bound, tol);
  EXPECT_NEAR(m.time, 1.15, 1e-3);
  EXPECT_EQ(m.a, 0u);
  EXPECT_EQ(m.b, 1u);
  EXPECT_NEAR((m.positions[0] - m.positions[1]).norm(), m.value, 1e-12);
  ASSERT_EQ(report.value().pairs_within.size(), 1u);
  const PairWithin& p = report.value().pairs_within[0];
  ASSERT_EQ(p.intervals.size(), 1u);
  const double half = std::sqrt(60.0) / 4;
  EXPECT_NEAR(p.intervals[0][0], (11.5 - half) / 10, 1e-5);
  EXPECT_NEAR(p.intervals[0][1], (11.5 + half) / 10, 1e-5);
  EXPECT_TRUE(report.value().violated());
}

TEST(FleetCheck, NearMissBetweenFramesIsFoundWhereA24FpsCheckSeesNone) {
  // Head-on at 10 m/s each, 2.98 m apart sideways, meeting at t* = 5 + 1/48 s: halfway between
  // two frames at 24 fps, where the pair is already 0.42 m apart along x (d ≥ 3.009).
  const double meet = 5 + 1.0 / 48;
  const Fleet fleet = build({straight({-50, 0, 10}, {50, 0, 10}, 10),
                             straight({-50 + 20 * meet, 2.98, 10}, {-60, 2.98, 10}, 10)});
  const Approach frames = frame_check(fleet, 24);
  EXPECT_GT(frames.value, 3.0);
  Result<FleetReport> report = check_fleet(fleet, loose());
  ASSERT_TRUE(report);
  const Approach& m = report.value().min_separation;
  EXPECT_NEAR(m.value, 2.98, 3e-6);
  EXPECT_LE(m.lower_bound, 2.98 + 1e-9);
  EXPECT_NEAR(m.time, meet, 1e-3);
  ASSERT_EQ(report.value().pairs_within.size(), 1u);
  EXPECT_TRUE(report.value().violated());
}

// A wavy timed path through `keys` offset by `offset`.
Document wavy(const Vec3& offset, double t0) {
  Document doc;
  const Vec3 keys[] = {{0, 0, 5}, {6, 3, 7}, {12, -2, 6}, {20, 4, 9}, {26, 0, 5}};
  for (int k = 0; k < 5; ++k) {
    Keyframe key;
    key.position = keys[k] + offset;
    key.time = t0 + 3.0 * k;
    doc.keyframes.push_back(key);
  }
  // From rest and back to rest: no step in velocity at either end.
  doc.timed = true;
  doc.timing.ease = TimingOptions::Ease::kInOut;
  return doc;
}

TEST(FleetCheck, ParallelCurvedPathsFarApartRaiseNoAlarm) {
  // Sixteen copies of one curved timed path, translated on a 6 m grid: every pair keeps its
  // offset, so the minimum over all pairs and times is exactly 6.
  std::vector<Document> docs;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) docs.push_back(wavy({0, 6.0 * i, 6.0 * j}, 0));
  const Fleet fleet = build(docs);
  SafetyOptions safety = loose();
  Result<FleetReport> report = check_fleet(fleet, safety);
  ASSERT_TRUE(report);
  const Approach& m = report.value().min_separation;
  const double tol = safety.tolerance * safety.separation;
  EXPECT_TRUE(m.certified);
  EXPECT_NEAR(m.value, 6.0, 1e-9);
  EXPECT_GE(m.lower_bound, 6.0 - tol - 1e-9);
  EXPECT_TRUE(report.value().pairs_within.empty());
  EXPECT_FALSE(report.value().violated());
}

TEST(FleetCheck, PeaksMatchHandComputedValues) {
  // 0: a climb from z = 0 to 30 at 3 m/s (t 0..10); the geofence tops out at z = 15 (t = 5).
  // 1: level at z = 10 along x at 12 m/s, ramping at a constant 5 m/s² from and to rest.
  Document climb = straight({0, 0, 0}, {0, 0, 30}, 3);
  Document level = straight({0, 50, 10}, {300, 50, 10}, 12);
  level.timing.max_accel = 5;
  const Fleet fleet = build({climb, level});
  SafetyOptions safety;
  safety.min_altitude = 2.5;
  safety.geofence = SafetyOptions::Box{Vec3(-100, -100, -1), Vec3(400, 100, 15)};
  Result<FleetReport> report = check_fleet(fleet, safety);
  ASSERT_TRUE(report);
  const PathReport& c = report.value().paths[0];
  EXPECT_NEAR(c.peak_speed_up, 3.0, 1e-9);
  EXPECT_NEAR(c.peak_speed_down, 0.0, 1e-9);
  EXPECT_NEAR(c.peak_speed_horizontal, 0.0, 1e-9);
  EXPECT_NEAR(c.min_altitude, 0.0, 1e-9);
  EXPECT_NEAR(c.max_altitude, 30.0, 1e-9);
  std::map<std::string, Violation> cv;
  for (const Violation& v : c.violations) cv[v.kind] = v;
  ASSERT_EQ(cv.count("speed_up"), 1u);
  EXPECT_NEAR(cv["speed_up"].value, 3.0, 1e-9);
  ASSERT_EQ(cv.count("min_altitude"), 1u);
  EXPECT_NEAR(cv["min_altitude"].last, 2.5 / 3, 1e-6);  // Below 2.5 m until z = 2.5.
  ASSERT_EQ(cv.count("geofence"), 1u);
  EXPECT_NEAR(cv["geofence"].first, 5.0, 1e-6);
  EXPECT_NEAR(cv["geofence"].value, 15.0, 1e-9);
  EXPECT_EQ(cv.count("max_altitude"), 0u);
  // It starts and stops at 3 m/s: a step in velocity at each end.
  ASSERT_EQ(cv.count("start_speed"), 1u);
  EXPECT_NEAR(cv["start_speed"].value, 3.0, 1e-9);
  EXPECT_EQ(cv["end_speed"].time, fleet.trajectories[0]->end_time());
  EXPECT_EQ(cv.count("accel"), 0u);
  const PathReport& l = report.value().paths[1];
  EXPECT_NEAR(l.peak_speed_horizontal, 12.0, 1e-9);
  EXPECT_NEAR(l.peak_accel, 5.0, 1e-9);
  EXPECT_NEAR(l.min_altitude, 10.0, 1e-9);
  std::map<std::string, Violation> lv;
  for (const Violation& v : l.violations) lv[v.kind] = v;
  ASSERT_EQ(lv.count("speed_horizontal"), 1u);
  // The speed reaches 10 m/s after 2 s of the 5 m/s² ramp.
  EXPECT_NEAR(lv["speed_horizontal"].first, fleet.trajectories[1]->start_time() + 2.0, 1e-6);
  ASSERT_EQ(lv.count("accel"), 1u);
  EXPECT_NEAR(lv["accel"].value, 5.0, 1e-9);
  EXPECT_EQ(lv.count("speed_up"), 0u);
  EXPECT_EQ(lv.count("start_speed"), 0u);  // The ramp starts from rest.
  EXPECT_EQ(lv.count("end_speed"), 0u);
  // The certified bounds: at or above the exact peaks, within 1e-6 of the limit of them.
  for (const PathReport* p : {&c, &l}) EXPECT_TRUE(p->uncertified.empty());
  EXPECT_GE(c.bound_speed_up, 3.0 - 1e-12);
  EXPECT_LE(c.bound_speed_up, 3.0 + 2e-6);
  EXPECT_GE(c.bound_max_altitude, 30.0 - 1e-12);
  EXPECT_LE(c.bound_max_altitude, 30.0 + 150e-6);
  EXPECT_LE(c.bound_min_altitude, 0.0 + 1e-12);
  EXPECT_GE(c.bound_min_altitude, -3e-6);
  EXPECT_GE(c.bound_geofence, 15.0 - 1e-12);
  EXPECT_GE(l.bound_speed_horizontal, 12.0 - 1e-12);
  EXPECT_LE(l.bound_speed_horizontal, 12.0 + 10e-6);
  EXPECT_GE(l.bound_accel, 5.0 - 1e-12);
  EXPECT_LE(l.bound_accel, 5.0 + 4e-6);
  EXPECT_LE(l.bound_speed_up, 2e-6);
  // The first and last times over a limit come with certified brackets around the exact times.
  struct Crossing {
    const Violation& v;
    bool first;
    double exact;
  };
  for (const Crossing& x :
       {Crossing{cv["min_altitude"], false, 2.5 / 3}, Crossing{cv["geofence"], true, 5.0},
        Crossing{lv["speed_horizontal"], true, fleet.trajectories[1]->start_time() + 2.0},
        Crossing{lv["speed_horizontal"], false, fleet.trajectories[1]->end_time() - 2.0}}) {
    const double near = x.first ? x.v.first_lower : x.v.last_upper;
    const double over = x.first ? x.v.first : x.v.last;
    EXPECT_LE(std::min(near, over), x.exact + 1e-12) << x.v.kind;
    EXPECT_GE(std::max(near, over), x.exact - 1e-12) << x.v.kind;
    EXPECT_LE(std::fabs(over - near), 2e-6) << x.v.kind;
  }
}

TEST(FleetCheck, PeakBoundsHoldAgainstDenseSamplesOnCurvedPaths) {
  // Curved timed paths whose peaks fall between any fixed samples: each certified bound is at
  // or above the largest of 2·10^5 samples of the same quantity, the attained peak at or below
  // it, and the two within the tolerance (1e-6 of the larger of the limit and the peak).
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coord(-20, 20), gap(1, 4);
  SafetyOptions safety;  // Default limits: 10, 2, 2 m/s, 4 m/s², 150 m.
  safety.min_altitude = 1.0;
  std::vector<Document> docs;
  for (int i = 0; i < 6; ++i) {
    Document doc;
    double t = 0;
    for (int k = 0; k < 5; ++k) {
      Keyframe key;
      key.position = Vec3(coord(rng), coord(rng), 0.5 * coord(rng) + 15);
      key.time = t;
      t += gap(rng);
      doc.keyframes.push_back(key);
    }
    doc.timed = true;
    doc.timing.ease = i % 2 ? TimingOptions::Ease::kInOut : TimingOptions::Ease::kNone;
    docs.push_back(doc);
  }
  const Fleet fleet = build(docs);
  Result<FleetReport> report = check_fleet(fleet, safety);
  ASSERT_TRUE(report);
  for (std::size_t i = 0; i < docs.size(); ++i) {
    const Trajectory& tr = *fleet.trajectories[i];
    double h = 0, up = 0, down = 0, acc = 0, lo = 1e300, hi = -1e300;
    constexpr int kSamples = 200000;
    for (int k = 0; k <= kSamples; ++k) {
      const double t = tr.start_time() + tr.duration() * k / kSamples;
      const TrajectoryState st = tr.state_at_time(t);
      const bool moving = t > tr.start_time() && t < tr.end_time();
      const double v = moving ? st.speed : 0.0;
      h = std::max(h, v * std::hypot(st.tangent.x(), st.tangent.y()));
      up = std::max(up, v * st.tangent.z());
      down = std::max(down, -v * st.tangent.z());
      if (moving) acc = std::max(acc, std::hypot(st.acceleration, st.lateral_accel));
      lo = std::min(lo, st.position.z());
      hi = std::max(hi, st.position.z());
    }
    const PathReport& p = report.value().paths[i];
    EXPECT_TRUE(p.uncertified.empty()) << i;
    const struct {
      const char* name;
      double attained, bound, sampled, limit;
    } q[] = {{"h", p.peak_speed_horizontal, p.bound_speed_horizontal, h, 10},
             {"up", p.peak_speed_up, p.bound_speed_up, up, 2},
             {"down", p.peak_speed_down, p.bound_speed_down, down, 2},
             {"accel", p.peak_accel, p.bound_accel, acc, 4},
             {"high", p.max_altitude, p.bound_max_altitude, hi, 150},
             {"low", -p.min_altitude, -p.bound_min_altitude, -lo, 1}};
    for (const auto& x : q) {
      EXPECT_GE(x.bound, x.sampled - 1e-12) << i << " " << x.name;
      EXPECT_GE(x.attained, x.sampled - 1e-6 * std::max({1.0, x.limit, std::fabs(x.attained)}))
          << i << " " << x.name;
      EXPECT_LE(x.attained, x.bound) << i << " " << x.name;
      EXPECT_LE(x.bound - x.attained,
                1e-6 * std::max({1.0, x.limit, std::fabs(x.attained)}) + 1e-12)
          << i << " " << x.name;
    }
    EXPECT_LT(p.intervals, 50000u) << i;
  }
}

TEST(FleetCheck, ReportDoesNotDependOnTheThreadCount) {
  std::vector<Document> docs;
  for (int i = 0; i < 6; ++i) docs.push_back(wavy({1.3 * i, 0.7 * (i % 3), 0}, 0.5 * i));
  const Fleet one = build(docs, 1), two = build(docs, 2);
  for (std::size_t i = 0; i < docs.size(); ++i)
    EXPECT_EQ(one.trajectories[i]->position_at_time(4.321),
              two.trajectories[i]->position_at_time(4.321));
  Result<FleetReport> a = check_fleet(one, SafetyOptions{}, 1),
                      b = check_fleet(two, SafetyOptions{}, 2);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a.value().min_separation.value, b.value().min_separation.value);
  EXPECT_EQ(a.value().min_separation.lower_bound, b.value().min_separation.lower_bound);
  EXPECT_EQ(a.value().min_separation.time, b.value().min_separation.time);
  ASSERT_EQ(a.value().pairs_within.size(), b.value().pairs_within.size());
  for (std::size_t k = 0; k < a.value().pairs_within.size(); ++k)
    EXPECT_EQ(a.value().pairs_within[k].intervals, b.value().pairs_within[k].intervals);
}

TEST(FleetCheck, CertifiedBoundHoldsAgainstBruteForceOnRandomFleets) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> coord(-6, 6), gap(0.5, 3), start(0, 4);
  const SafetyOptions safety = loose();
  const double tol = safety.tolerance * safety.separation;
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<Document> docs;
    for (int i = 0; i < 4; ++i) {
      Document doc;
      double t = start(rng);
      const int keys = 3 + static_cast<int>(rng() % 4);
      for (int k = 0; k < keys; ++k) {
        Keyframe key;
        key.position = Vec3(coord(rng), coord(rng), coord(rng) + 10);
        key.time = t;
        t += gap(rng);
        doc.keyframes.push_back(key);
      }
      docs.push_back(doc);
    }
    const Fleet fleet = build(docs);
    Result<FleetReport> report = check_fleet(fleet, safety);
    ASSERT_TRUE(report);
    const Approach& m = report.value().min_separation;
    double brute = std::numeric_limits<double>::infinity();
    constexpr int kSamples = 100000;
    for (std::size_t i = 0; i < 4; ++i)
      for (std::size_t j = i + 1; j < 4; ++j)
        for (int k = 0; k <= kSamples; ++k) {
          const double t = fleet.start_time + (fleet.end_time - fleet.start_time) * k / kSamples;
          brute = std::min(brute, (fleet.trajectories[i]->position_at_time(t) -
                                   fleet.trajectories[j]->position_at_time(t))
                                      .norm());
        }
    EXPECT_TRUE(m.certified) << trial;
    EXPECT_LE(m.lower_bound, brute) << trial;
    EXPECT_GE(m.value, brute - tol) << trial;
    EXPECT_LE(m.value, brute + tol) << trial;
    EXPECT_LE(m.value - m.lower_bound, tol) << trial;
  }
}

TEST(FleetCheck, ACrowdedFleetLosesNoPairInTheHalvingBroadPhase) {
  // 24 paths in a 12 m box: at the coarse levels every sphere meets more than 8 others, so the
  // broad phase keeps paths without looking further; no pair that comes within 3 m (by 2·10^4
  // samples) may be missing, and the minimum must hold against the samples.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coord(-6, 6);
  std::vector<Document> docs;
  for (int i = 0; i < 24; ++i) {
    Document doc;
    for (int k = 0; k < 3; ++k) {
      Keyframe key;
      key.position = Vec3(coord(rng), coord(rng), coord(rng) + 10);
      key.time = 2.0 * k;
      doc.keyframes.push_back(key);
    }
    docs.push_back(doc);
  }
  const Fleet fleet = build(docs);
  const SafetyOptions safety = loose();
  Result<FleetReport> report = check_fleet(fleet, safety);
  ASSERT_TRUE(report) << report.error().to_string();
  std::map<std::pair<std::size_t, std::size_t>, double> within;
  for (const PairWithin& p : report.value().pairs_within)
    within[{p.closest.a, p.closest.b}] = p.closest.lower_bound;
  double brute_min = std::numeric_limits<double>::infinity();
  std::size_t close_pairs = 0;
  for (std::size_t i = 0; i < docs.size(); ++i)
    for (std::size_t j = i + 1; j < docs.size(); ++j) {
      double brute = std::numeric_limits<double>::infinity();
      for (int k = 0; k <= 20000; ++k) {
        const double t = 4.0 * k / 20000;
        brute = std::min(brute, (fleet.trajectories[i]->position_at_time(t) -
                                 fleet.trajectories[j]->position_at_time(t))
                                    .norm());
      }
      brute_min = std::min(brute_min, brute);
      const auto at = within.find({i, j});
      if (brute < safety.separation) {
        ++close_pairs;
        ASSERT_NE(at, within.end()) << i << "-" << j << " at " << brute;
        EXPECT_LE(at->second, brute) << i << "-" << j;
      }
    }
  EXPECT_GT(close_pairs, 10u);  // The premise: a crowd.
  const Approach& m = report.value().min_separation;
  EXPECT_LE(m.lower_bound, brute_min);
  EXPECT_LE(m.value, brute_min + safety.tolerance * safety.separation);
}

// A straight path from a (at t0) to b (at t1): the key times set the clock.
Document timed_line(const Vec3& a, const Vec3& b, double t0, double t1) {
  Document doc;
  Keyframe k0, k1;
  k0.position = a, k1.position = b;
  k0.time = t0, k1.time = t1;
  doc.keyframes = {k0, k1};
  doc.timed = true;
  return doc;
}

TEST(FleetCheck, TenKilometrePathsCertifyWithinABoundedWork) {
  // 10 km in 1000 s at 10 m/s. The bound is of the evaluated composition, so it tightens to the
  // rounding of positions (about 1e-10 m here) as intervals shrink, instead of stopping at the
  // map's error (1e-10 L = 1e-6 m per path, above the 3e-6 tolerance for four of them).
  struct Case {
    const char* name;
    std::vector<Document> docs;
    double closest, time;
  };
  const std::vector<Case> cases = {
      // Side by side, 50 m apart the whole time: every time is a closest approach.
      {"parallel",
       {timed_line({0, 0, 10}, {10000, 0, 10}, 0, 1000),
        timed_line({0, 50, 10}, {10000, 50, 10}, 0, 1000)},
       50.0,
       -1},
      // Apart in opposite directions: closest at the start, d(t) = √((20t)² + 50²).
      {"opposite",
       {timed_line({0, 0, 10}, {10000, 0, 10}, 0, 1000),
        timed_line({0, 50, 10}, {-10000, 50, 10}, 0, 1000)},
       50.0,
       0.0},
      // Crossing 4 m apart vertically at t = 500.
      {"crossing",
       {timed_line({-5000, 0, 10}, {5000, 0, 10}, 0, 1000),
        timed_line({0, -5000, 14}, {0, 5000, 14}, 0, 1000)},
       4.0,
       500.0},
      // The first two end at t = 1000 and hold still 50 m apart while a third, far away, flies
      // on to t = 2000.
      {"holding still",
       {timed_line({0, 0, 10}, {10000, 0, 10}, 0, 1000),
        timed_line({0, 50, 10}, {10000, 50, 10}, 0, 1000),
        timed_line({0, 10000, 10}, {10000, 10000, 10}, 0, 2000)},
       50.0,
       -1},
  };
  const SafetyOptions safety = loose();
  const double tol = safety.tolerance * safety.separation;
  for (const Case& c : cases) {
    const Fleet fleet = build(c.docs);
    // The premise: the first path moves at 10 m/s along x.
    EXPECT_NEAR(
        (fleet.trajectories[0]->position_at_time(250) - c.docs[0].keyframes[0].position).norm(),
        2500, 1e-6)
        << c.name;
    Result<FleetReport> report = check_fleet(fleet, safety);
    ASSERT_TRUE(report) << c.name;
    const Approach& m = report.value().min_separation;
    EXPECT_TRUE(m.certified) << c.name << ": " << m.reason;
    EXPECT_LE(m.value - m.lower_bound, tol) << c.name;
    EXPECT_LE(m.lower_bound, c.closest + 1e-9) << c.name;
    EXPECT_NEAR(m.value, c.closest, tol) << c.name;
    if (c.time >= 0) {
      EXPECT_NEAR(m.time, c.time, 1e-3) << c.name;
    }
    EXPECT_LT(report.value().rounding, 1e-8) << c.name;
    // Counting work, not time: the refinement had hit 2·10^7 intervals uncertified.
    EXPECT_LT(report.value().work.pair_intervals, 20000u) << c.name;
  }
}

TEST(FleetCheck, AMeetingAtExtremeExtentsIsNeverMissedAndNotCalledCertified) {
  // Two paths 2·10^15 m long (the documented coordinate limit) cross at the origin at t = 500:
  // the true minimum is 0, but positions there are rounded by metres. The bound must stay
  // below 0, the pair must be reported within the separation, and nothing certified.
  const Fleet fleet = build({timed_line({-1e15, 0, 0}, {1e15, 0, 0}, 0, 1000),
                             timed_line({0, -1e15, 0}, {0, 1e15, 0}, 0, 1000)});
  Result<FleetReport> report = check_fleet(fleet, loose());
  ASSERT_TRUE(report);
  const FleetReport& r = report.value();
  const Approach& m = r.min_separation;
  EXPECT_LE(m.lower_bound, 0.0);
  EXPECT_LE(m.lower_bound, m.value);
  EXPECT_FALSE(m.certified);
  EXPECT_EQ(m.reason, "rounding");
  EXPECT_GT(8 * r.rounding, loose().tolerance * loose().separation);
  ASSERT_EQ(r.pairs_within.size(), 1u);
  EXPECT_FALSE(r.pairs_within[0].closest.certified);
  EXPECT_TRUE(r.violated());
  EXPECT_LT(r.work.pair_intervals, 100000u);
}

TEST(FleetCheck, TheCostFollowsTheGeometryNotTheClock) {
  // Two 10 m paths crossing 1 m apart at T/2, the same motion on clocks of 10 s and of 10^7 s
  // (the times scaled by 10^6): the broad phase halves where the paths are close, so the work
  // is the same to within a few intervals; a window of fixed seconds would grow with T.
  const SafetyOptions safety = loose();
  std::size_t work[2] = {0, 0};
  int k = 0;
  for (double T : {10.0, 1e7}) {
    const Fleet fleet = build(
        {timed_line({0, 0, 10}, {10, 0, 10}, 0, T), timed_line({10, 1, 10}, {0, 1, 10}, 0, T)});
    Result<FleetReport> report = check_fleet(fleet, safety);
    ASSERT_TRUE(report) << report.error().to_string();
    const Approach& m = report.value().min_separation;
    EXPECT_TRUE(m.certified) << T << ": " << m.reason;
    EXPECT_NEAR(m.value, 1.0, 3e-6) << T;
    EXPECT_LE(m.lower_bound, 1.0 + 1e-12) << T;
    EXPECT_NEAR(m.time, T / 2, 1e-3 * T) << T;
    ASSERT_EQ(report.value().pairs_within.size(), 1u) << T;
    work[k++] = report.value().work.total();
  }
  EXPECT_LT(work[0], 5000u);
  EXPECT_LE(work[1], work[0] * 3 / 2 + 100) << work[0];
  // The red team's show of 10^15 s over 2·10^15 m: the clock cannot resolve the meeting and the
  // positions are rounded by metres, so nothing is certified, but it answers at once.
  const Fleet huge = build({timed_line({-1e15, 0, 10}, {1e15, 0, 10}, 0, 1e15),
                            timed_line({1e15, 1, 10}, {-1e15, 1, 10}, 0, 1e15)});
  Result<FleetReport> report = check_fleet(huge, safety);
  ASSERT_TRUE(report) << report.error().to_string();
  EXPECT_LE(report.value().min_separation.lower_bound, 1.0);
  EXPECT_FALSE(report.value().min_separation.certified);
  ASSERT_EQ(report.value().pairs_within.size(), 1u);
  EXPECT_LT(report.value().work.total(), 100000u);
}

TEST(FleetCheck, ANanosecondShowIsCertifiedOnItsOwnTimeScale) {
  // The same crossing in 1 ns: intervals were halved only down to 1e-12 s, where the paths
  // move 1 cm, so the bound stopped 4.8e-5 m from the value ("cannot be halved further").
  const Fleet fleet = build(
      {timed_line({0, 0, 10}, {10, 0, 10}, 0, 1e-9), timed_line({10, 1, 10}, {0, 1, 10}, 0, 1e-9)});
  Result<FleetReport> report = check_fleet(fleet, loose());
  ASSERT_TRUE(report) << report.error().to_string();
  const Approach& m = report.value().min_separation;
  EXPECT_TRUE(m.certified) << m.reason;
  EXPECT_NEAR(m.value, 1.0, 3e-6);
  EXPECT_LE(m.lower_bound, 1.0 + 1e-12);
  EXPECT_NEAR(m.time, 0.5e-9, 1e-12);
}

TEST(FleetCheck, ACrowdPastTheWorkLimitIsAnErrorNotAHang) {
  // 200 parallel paths 1 mm apart: every pair is within the separation for the whole show.
  std::vector<Document> docs;
  for (int i = 0; i < 200; ++i)
    docs.push_back(timed_line({i * 1e-3, 0, 10}, {i * 1e-3, 5, 10}, 0, 10));
  const Fleet fleet = build(docs);
  SafetyOptions safety = loose();
  safety.max_work = 10'000;
  Result<FleetReport> report = check_fleet(fleet, safety);
  ASSERT_FALSE(report);
  EXPECT_EQ(report.error().code, ErrorCode::kLimitExceeded);
  EXPECT_EQ(report.error().location.name, "safety.max_work");
  EXPECT_NE(report.error().message.find("more than 10000 units of work"), std::string::npos)
      << report.error().message;
  // Past the limit the answer is the same on any thread count.
  Result<FleetReport> one = check_fleet(fleet, safety, 1);
  ASSERT_FALSE(one);
  EXPECT_EQ(one.error().message, report.error().message);
  // Within a limit the same fleet is checked in full (every pair within, 1 mm the minimum).
  std::vector<Document> few(docs.begin(), docs.begin() + 20);
  safety.max_work = SafetyOptions::kDefaultMaxWork;
  Result<FleetReport> small = check_fleet(build(few), safety);
  ASSERT_TRUE(small) << small.error().to_string();
  EXPECT_EQ(small.value().pairs_within.size(), 190u);
  EXPECT_NEAR(small.value().min_separation.value, 1e-3, 3e-6);
  EXPECT_LE(small.value().min_separation.lower_bound, 1e-3 + 1e-12);
}

TEST(FleetCheck, ACrowdMovingTogetherCostsItsPairsOnce) {
  // The red team's moving crowd: parallel paths 1 mm apart, each flying 100 m in 10 s. Halved
  // until each window's motion is a quarter of the separation, it swept every pair in each of
  // 128 windows (2.5·10^6 units for 200 paths, 2.4 GB for 1000). Their bounds are exact on the
  // whole show, so the first window is the only one: every pair once.
  std::vector<Document> docs;
  const int n = 200;
  for (int i = 0; i < n; ++i)
    docs.push_back(timed_line({i * 1e-3, 0, 10}, {i * 1e-3, 100, 10}, 0, 10));
  const Fleet fleet = build(docs);
  Result<FleetReport> report = check_fleet(fleet, loose());
  ASSERT_TRUE(report) << report.error().to_string();
  const FleetReport& r = report.value();
  const std::size_t pairs = n * (n - 1) / 2;
  ASSERT_EQ(r.pairs_within.size(), pairs);
  for (const PairWithin& p : r.pairs_within) {
    ASSERT_EQ(p.intervals.size(), 1u);
    EXPECT_EQ(p.intervals[0][0], 0.0);
    EXPECT_EQ(p.intervals[0][1], 10.0);
  }
  EXPECT_TRUE(r.min_separation.certified);
  EXPECT_NEAR(r.min_separation.value, 1e-3, 1e-9);
  EXPECT_LE(r.min_separation.lower_bound, 1e-3 + 1e-12);
  EXPECT_LT(r.work.total(), 2 * (pairs + n) + 1000) << r.work.total();
}

// A straight segments path from a to b as one Bézier of `degree` with evenly spaced control
// points (the same curve and parametrization at every degree), over [0, T].
Document line_of_degree(const Vec3& a, const Vec3& b, int degree, double T) {
  Document doc;
  doc.kind = DocumentKind::kSegments;
  std::vector<Vec3> points;
  for (int i = 0; i <= degree; ++i) points.push_back(a + (b - a) * (double(i) / degree));
  doc.segments = {points};
  doc.timed = true;
  doc.timing.duration = T;
  return doc;
}

TEST(FleetCheck, ABoundOnAHighDegreePathCountsItsCost) {
  // The red team's degree-255 fleets ran for minutes inside the default work limit: a bound
  // there costs about 30 cubic bounds (de Casteljau's d(d+1)/2 steps). The same two crossing
  // lines as cubics and as degree-255 curves: the same answer, the work counted 33 times a
  // bound, so the limit stays a limit on time.
  const SafetyOptions safety = loose();
  std::size_t work[2] = {0, 0};
  int k = 0;
  for (int degree : {3, 255}) {
    const Fleet fleet = build({line_of_degree({0, 0, 10}, {10, 0, 10}, degree, 10),
                               line_of_degree({10, 1, 10}, {0, 1, 10}, degree, 10)});
    Result<FleetReport> report = check_fleet(fleet, safety);
    ASSERT_TRUE(report) << report.error().to_string();
    EXPECT_TRUE(report.value().min_separation.certified) << degree;
    EXPECT_NEAR(report.value().min_separation.value, 1.0, 3e-6) << degree;
    work[k++] = report.value().work.total();
  }
  EXPECT_GE(work[1], 25 * work[0]) << work[0] << " " << work[1];
  // And so a limit that checks the cubics refuses the degree-255 curves.
  SafetyOptions tight = safety;
  tight.max_work = 2 * work[0];
  const Fleet high = build({line_of_degree({0, 0, 10}, {10, 0, 10}, 255, 10),
                            line_of_degree({10, 1, 10}, {0, 1, 10}, 255, 10)});
  Result<FleetReport> refused = check_fleet(high, tight);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().location.name, "safety.max_work");
}

TEST(FleetCheck, OptionsOutOfRangeAreErrorsAtTheirName) {
  const Fleet fleet = build({straight({0, 0, 5}, {10, 0, 5}, 2)});
  SafetyOptions s;
  s.separation = -1;
  Result<FleetReport> r = check_fleet(fleet, s);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().location.name, "safety.separation");
}

TEST(FleetBuild, DuplicateIdsAndUntimedPathsAreRefusedNamingThePath) {
  FleetSpec spec;
  spec.paths.push_back({"a", straight({0, 0, 0}, {1, 0, 0}, 1)});
  spec.paths.push_back({"a", straight({0, 5, 0}, {1, 5, 0}, 1)});
  std::size_t failed = 99;
  Result<Fleet> r = build_fleet(spec, 0, &failed);
  ASSERT_FALSE(r);
  EXPECT_EQ(failed, 1u);
  EXPECT_NE(r.error().message.find("duplicate id"), std::string::npos);
  spec.paths[1].id = "b";
  spec.paths[1].document.timed = false;
  spec.paths[1].document.timing = TimingOptions{};
  r = build_fleet(spec, 0, &failed);
  ASSERT_FALSE(r);
  EXPECT_EQ(failed, 1u);
}

// n paths on concentric arcs `gap` apart (radius r + i·gap), every one turning through 60° on
// the same five key times over `seconds`, from rest to rest: each pair keeps its offset (about
// (j − i)·gap, what Catmull–Rom's scaled copies of one curve keep) while both accelerate. The
// generator of tests/bench/curved_crowd.py, in C++.
std::vector<Document> curved_crowd(int n, double r, double seconds, double gap) {
  std::vector<Document> docs;
  for (int i = 0; i < n; ++i) {
    Document doc;
    for (int k = 0; k < 5; ++k) {
      const double angle = std::acos(-1.0) / 3 * k / 4;
      Keyframe key;
      key.position = Vec3((r + i * gap) * std::cos(angle), (r + i * gap) * std::sin(angle), 10);
      key.time = seconds * k / 4;
      doc.keyframes.push_back(key);
    }
    doc.timed = true;
    doc.timing.ease = TimingOptions::Ease::kInOut;
    docs.push_back(doc);
  }
  return docs;
}

// The same crowd on parallel straight lines `gap` apart, on the same key times.
std::vector<Document> straight_crowd(int n, double length, double seconds, double gap) {
  std::vector<Document> docs;
  for (int i = 0; i < n; ++i) {
    Document doc;
    for (int k = 0; k < 5; ++k) {
      Keyframe key;
      key.position = Vec3(i * gap, length * k / 4, 10);
      key.time = seconds * k / 4;
      doc.keyframes.push_back(key);
    }
    doc.timed = true;
    doc.timing.ease = TimingOptions::Ease::kInOut;
    docs.push_back(doc);
  }
  return docs;
}

TEST(FleetCheck, ACurvedCrowdCostsItsPairsAsAStraightOneDoes) {
  // Concentric arcs 1 mm apart, 50 m out, turning together at up to 18 m/s and 58 m/s², the
  // separation 1.5 mm (neighbours within it, the next ones 2 mm apart) or 0.9 mm (no pair
  // within, every neighbour near it). The second-order bound adds the two paths'
  // accelerations, (A_a + A_b)h²/8, and closed the 1e-9 m tolerance only on windows of about
  // 10^-5 s, and the broad phase halved every window of fewer than 64 paths, or with a pair
  // not certified, to a quarter of the separation's motion (2·10^5 windows of 4 s: 1.9·10^7
  // units for 50 paths, 3.9·10^7 for 100; 300 refused past the work limit, and 3.2·10^7 units
  // at 0.9 mm). The third order sees the relative motion alone, the broad phase leaves what is
  // wholly inside or outside to the branch and bound: the pairs cost about what the same crowd
  // on straight parallel lines costs.
  const int sizes[] = {8, 16, 24};
  std::vector<Fleet> curved, straight;
  for (int n : sizes) {
    curved.push_back(build(curved_crowd(n, 50, 4, 1e-3)));
    straight.push_back(build(straight_crowd(n, 50 * std::acos(-1.0) / 3, 4, 1e-3)));
  }
  // Dense samples of every neighbouring pair of the 8 (the others are twice as far).
  double brute = std::numeric_limits<double>::infinity();
  constexpr int kSamples = 40000;
  const Fleet& eight = curved[0];
  for (std::size_t i = 0; i + 1 < 8; ++i)
    for (int k = 0; k <= kSamples; ++k) {
      const double t = eight.start_time + (eight.end_time - eight.start_time) * k / kSamples;
      brute = std::min(brute, (eight.trajectories[i]->position_at_time(t) -
                               eight.trajectories[i + 1]->position_at_time(t))
                                  .norm());
    }
  for (const double separation : {1.5e-3, 0.9e-3}) {
    SafetyOptions safety = loose();
    safety.separation = separation;
    safety.max_work = 2'000'000;
    const double tol = safety.tolerance * safety.separation;
    std::vector<std::size_t> work;
    for (std::size_t s = 0; s < 3; ++s) {
      const int n = sizes[s];
      Result<FleetReport> report = check_fleet(curved[s], safety);
      ASSERT_TRUE(report) << n << ": " << report.error().to_string();
      const FleetReport& r = report.value();
      work.push_back(r.work.total());
      Result<FleetReport> line = check_fleet(straight[s], safety);
      ASSERT_TRUE(line) << line.error().to_string();
      // Its pairs cost what the straight crowd's cost, or less (whose distances are constant,
      // so every neighbour's bound is refined over the whole show, not near one minimum).
      EXPECT_LE(work[s], line.value().work.total()) << n << " " << separation;
      // Neighbours within (or none), the minimum between two of them, certified.
      EXPECT_EQ(r.pairs_within.size(), separation > 1e-3 ? static_cast<std::size_t>(n - 1) : 0u)
          << n;
      const Approach& m = r.min_separation;
      EXPECT_TRUE(m.certified) << n;
      EXPECT_LE(m.value - m.lower_bound, tol) << n;
      EXPECT_EQ(m.b, m.a + 1) << n;
      if (n == 8) {
        EXPECT_LE(m.lower_bound, brute);
        EXPECT_LE(m.value, brute + tol);
        EXPECT_GE(m.value, brute - tol);
      }
      if (n == 16 && separation > 1e-3) {  // The trials decide per window: one thread agrees.
        Result<FleetReport> one = check_fleet(curved[s], safety, 1);
        ASSERT_TRUE(one);
        EXPECT_EQ(one.value().min_separation.value, m.value);
        EXPECT_EQ(one.value().min_separation.lower_bound, m.lower_bound);
        EXPECT_EQ(one.value().work.total(), r.work.total());
      }
    }
    // No more than the pairs' growth (28, 120, 276 pairs): O(n²).
    EXPECT_LE(work[1] * 28, work[0] * 120) << separation;
    EXPECT_LE(work[2] * 120, work[1] * 276) << separation;
  }
}

TEST(FleetCheck, PairsTheRoundingCannotResolveAreSettledAtOnce) {
  // Two parallel paths 10^14 m out, one unit of their coordinates (2^-6 m) apart, flying 10^6 m
  // at 1e-9 m/s (10^15 s), against a separation of 1 cm: the positions' rounding (1.4 m at this
  // size) is above what the separation asks. Every window's bound stays undecided, so the broad
  // phase halved to a quarter of the rounding's reach (4·10^6 windows, 10^7 units; 10^7 m ran
  // past the work limit after 70 s and 2.7 GB). A bound within the tolerance (the rounding
  // floor) of its value both ways is settled: the window is not halved, the pair is reported
  // within (its bound is below the separation, not certified: a meeting is never dropped).
  const double x = 1e14, unit = 1.0 / 64;
  const Fleet fleet = build({straight({x, x, x}, {x + 1e6, x, x}, 1e-9),
                             straight({x, x + unit, x}, {x + 1e6, x + unit, x}, 1e-9)});
  SafetyOptions safety = loose();
  safety.separation = 0.01;
  safety.max_altitude = 1e15;
  safety.max_work = 10'000;
  Result<FleetReport> report = check_fleet(fleet, safety);
  ASSERT_TRUE(report) << report.error().to_string();
  const FleetReport& r = report.value();
  EXPECT_GT(8 * r.rounding, safety.separation);
  const Approach& m = r.min_separation;
  EXPECT_FALSE(m.certified);
  EXPECT_EQ(m.reason, "rounding");
  EXPECT_EQ(m.value, unit);  // The computed positions keep their one unit.
  EXPECT_LE(m.lower_bound, unit);
  ASSERT_EQ(r.pairs_within.size(), 1u);
  EXPECT_FALSE(r.pairs_within[0].closest.certified);
  EXPECT_TRUE(r.violated());
  EXPECT_LT(r.work.total(), 100u);
}

// A hairpin passed at speed reverses the velocity in no time, which bounds on the pieces never
// see (each side is a straight at constant speed): a "corner" step of 2v at the key's time. The
// same path timed under max_accel stops there: no step.
TEST(FleetCheck, ACornerPassedAtSpeedIsAStepInVelocity) {
  const auto hairpin = [](bool accel_limited) {
    Document doc;
    Keyframe a, b, c;
    a.position = Vec3(0, 0, 5), b.position = Vec3(10, 0, 5), c.position = Vec3(0, 0, 5);
    doc.keyframes = {a, b, c};
    doc.timed = true;
    if (accel_limited) {
      doc.timing.max_speed = 5.0;
      doc.timing.max_accel = 2.0;
    } else {
      doc.timing.speed = 5.0;
    }
    return doc;
  };
  SafetyOptions s = loose();
  s.max_accel = 4.0;
  const auto corners = [&](bool accel_limited) {
    std::vector<Violation> found;
    const Fleet fleet =
        build({hairpin(accel_limited), straight(Vec3(0, 50, 5), Vec3(10, 50, 5), 5)});
    const Result<FleetReport> report = check_fleet(fleet, s);
    EXPECT_TRUE(report) << (report ? "" : report.error().to_string());
    for (const Violation& v : report.value().paths[0].violations)
      if (v.kind == "corner") found.push_back(v);
    return found;
  };
  const std::vector<Violation> at_speed = corners(false);
  ASSERT_EQ(at_speed.size(), 1u);
  EXPECT_NEAR(at_speed[0].value, 10.0, 1e-9);
  EXPECT_NEAR(at_speed[0].time, 2.0, 1e-9);
  EXPECT_TRUE(corners(true).empty());
}

}  // namespace
}  // namespace flightpath

// Timing under physical limits: the lateral limit on a circle (sqrt(a·R)), the textbook S-curve
// under max_accel and max_jerk, a tight turn that never breaks any limit (on the exact pieces
// and on 10^5 samples), key speed limits and windows, mode fastest against a brute-force
// dynamic program, and one clear error for each bad request.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "build/timing_limits.hpp"
#include "detail/numerics.hpp"
#include "flightpath/build/arc_length_build.hpp"
#include "flightpath/build/plan.hpp"
#include "flightpath/build/tangents.hpp"
#include "flightpath/build/timeline_build.hpp"
#include "flightpath/io/document.hpp"

namespace flightpath {
namespace {

// A path of cubic Hermite arcs along p(a) with derivative d(a), n segments over [a0, a1].
template <class P, class D>
std::shared_ptr<const ArcLengthMap> hermite_map(P p, D d, double a0, double a1, int n) {
  std::vector<BezierCurve> segs;
  const double h = (a1 - a0) / n;
  for (int i = 0; i < n; ++i) {
    const double s = a0 + i * h, e = s + h;
    segs.emplace_back(std::vector<Vec3>{p(s), p(s) + d(s) * h / 3, p(e) - d(e) * h / 3, p(e)});
  }
  return std::make_shared<const ArcLengthMap>(
      build_arc_length_map(std::make_shared<const Path>(std::move(segs), false)).value());
}

std::shared_ptr<const ArcLengthMap> keyed_map(const std::vector<Vec3>& points) {
  std::vector<Keyframe> keys;
  for (const Vec3& p : points) {
    keys.emplace_back();
    keys.back().position = p;
  }
  Path path = build_path(keys, false, {}).value();
  return std::make_shared<const ArcLengthMap>(
      build_arc_length_map(std::make_shared<const Path>(std::move(path))).value());
}

std::vector<double> joins(const ArcLengthMap& map) {
  std::vector<double> s;
  for (int i = 0; i < map.path().segment_count(); ++i) s.push_back(map.distance_at(i));
  s.push_back(map.length());
  return s;
}

// Speed, acceleration and jerk of a piece at τ (the polynomial's own derivatives).
double piece_speed(const Timeline::Piece& p, double x) {
  const auto& c = p.c;
  return (((4 * c[4] * x + 3 * c[3]) * x + 2 * c[2]) * x + c[1]) / p.dt;
}
double piece_accel(const Timeline::Piece& p, double x) {
  const auto& c = p.c;
  return ((12 * c[4] * x + 6 * c[3]) * x + 2 * c[2]) / (p.dt * p.dt);
}
double piece_jerk(const Timeline::Piece& p, double x) {
  return (24 * p.c[4] * x + 6 * p.c[3]) / (p.dt * p.dt * p.dt);
}

// Every limit on every piece: speed ≥ 0 and ≤ max_speed, |a| ≤ max_accel, |j| ≤ max_jerk at
// 65 points a piece (the polynomials are of degree ≤ 3 in their derivatives; the builder checks
// their exact extremes, this is the independent view), and the lateral acceleration
// v(t)²·κ(s(t)) from the path's own curvature on `samples` times.
void expect_within_limits(const Timeline& tl, const ArcLengthMap& map, const TimingOptions& o,
                          int samples = 100000) {
  const double slack = 1e-9;
  for (const Timeline::Piece& p : tl.pieces()) {
    for (int k = 0; k <= 64; ++k) {
      const double x = k / 64.0;
      ASSERT_GE(piece_speed(p, x), -slack * o.max_speed.value_or(1.0));
      if (o.max_speed) {
        ASSERT_LE(piece_speed(p, x), *o.max_speed * (1 + slack));
      }
      if (o.max_accel) {
        ASSERT_LE(std::abs(piece_accel(p, x)), *o.max_accel * (1 + slack));
      }
      if (o.max_jerk) {
        ASSERT_LE(std::abs(piece_jerk(p, x)), *o.max_jerk * (1 + slack));
      }
    }
  }
  if (!o.max_lateral_accel) return;
  double worst = 0.0;
  for (int k = 0; k <= samples; ++k) {
    const double t = tl.start_time() + tl.duration() * k / samples;
    const double v = tl.speed_at(t), s = tl.distance_at(t);
    worst = std::max(worst, v * v * map.curvature_at_distance(s));
  }
  EXPECT_LE(worst, *o.max_lateral_accel * (1 + 1e-6));
}

TEST(TimingLimits, CircleMovesAtSqrtOfLateralAccelTimesRadius) {
  const double R = 10.0, a = 2.0;
  const auto map = hermite_map([&](double t) { return Vec3(R * std::cos(t), R * std::sin(t), 0); },
                               [&](double t) { return Vec3(-R * std::sin(t), R * std::cos(t), 0); },
                               0.0, 2 * M_PI, 256);
  // The cubic arcs' own curvature departs from 1/R by this much (measured densely).
  double spread = 0.0;
  for (int k = 0; k <= 100000; ++k)
    spread =
        std::max(spread, std::abs(map->curvature_at_distance(map->length() * k / 1e5) * R - 1));
  ASSERT_LT(spread, 1e-4);
  TimingOptions o;
  o.max_speed = 100.0;
  o.max_accel = 1.0;
  o.max_lateral_accel = a;
  TimingReport report;
  const Timeline tl = build_timeline(*map, joins(*map), {}, o, {}, &report).value();
  EXPECT_GT(report.grid_cells, 256 * 8 - 1);
  const double cruise = std::sqrt(a * R);
  // Accelerating at 1 to sqrt(aR) takes aR/2 = 10 units; in the middle it cruises.
  for (double f : {0.3, 0.5, 0.7}) {
    const double t = tl.time_at_distance(f * map->length());
    EXPECT_NEAR(tl.speed_at(t), cruise, 2 * spread * cruise) << f;
    EXPECT_LE(tl.speed_at(t), cruise * (1 + spread));
  }
  // Trapezoid: start and stop at rest within max_accel, cruise at sqrt(aR) in between.
  const double L = map->length();
  EXPECT_NEAR(tl.duration(), L / cruise + cruise / 1.0, 1e-3 * tl.duration());
  expect_within_limits(tl, *map, o);
}

// The double-S (Biagiotti & Melchiorri 2008, §3.4) for a rest-to-rest move of length L under
// V, A, J: phases jerk (Tj), constant acceleration (Ta − 2Tj), [cruise Tv], mirrored.
struct DoubleS {
  double Tj, Ta, Tv;
};
DoubleS textbook(double L, double V, double A, double J) {
  DoubleS d{};
  if (V * J >= A * A) {
    d.Tj = A / J;
    d.Ta = d.Tj + V / A;
  } else {
    d.Tj = std::sqrt(V / J);
    d.Ta = 2 * d.Tj;
  }
  d.Tv = L / V - d.Ta;  // Both ramps together cover V·Ta.
  if (d.Tv < 0) {       // V not reached (eq. 3.27 with v0 = v1 = 0).
    d.Tv = 0;
    d.Tj = A / J;
    const double delta = std::pow(A, 4) / (J * J) + 4 * A * L;
    d.Ta = (A * A / J + std::sqrt(delta)) / (2 * A);
    if (d.Ta < 2 * d.Tj) {  // Nor A: the peak acceleration is (J²·L/2)^(1/3).
      d.Tj = std::cbrt(L / (2 * J));
      d.Ta = 2 * d.Tj;
    }
  }
  return d;
}

TEST(TimingLimits, StraightLineFollowsTheTextbookSCurve) {
  struct Case {
    double L, V, A, J;
  };
  for (const Case c : {Case{100, 10, 5, 20}, Case{100, 10, 5, 1}, Case{10, 10, 5, 20},
                       Case{1, 10, 5, 20}, Case{0.1, 10, 5, 20}, Case{250, 3, 0.5, 0.1}}) {
    TimingOptions o;
    o.max_speed = c.V;
    o.max_accel = c.A;
    o.max_jerk = c.J;
    const Timeline tl = build_timeline(c.L, {}, {}, o).value();
    const DoubleS d = textbook(c.L, c.V, c.A, c.J);
    std::vector<double> phases;
    for (const Timeline::Piece& p : tl.pieces())
      if (p.dt > 1e-12) phases.push_back(p.dt);
    std::vector<double> expected;
    for (double T : {d.Tj, d.Ta - 2 * d.Tj, d.Tj, d.Tv, d.Tj, d.Ta - 2 * d.Tj, d.Tj})
      if (T > 1e-12) expected.push_back(T);
    ASSERT_EQ(phases.size(), expected.size()) << c.L << " " << c.J;
    for (size_t k = 0; k < phases.size(); ++k)
      EXPECT_NEAR(phases[k], expected[k], 1e-9)
          << "case L=" << c.L << " J=" << c.J << " phase " << k;
    EXPECT_NEAR(tl.duration(), 2 * d.Ta + d.Tv, 1e-9);
    EXPECT_NEAR(tl.length(), c.L, 1e-9 * c.L);
    // Acceleration is continuous: each piece starts where the last ended.
    for (size_t k = 1; k < tl.pieces().size(); ++k)
      EXPECT_NEAR(piece_accel(tl.pieces()[k], 0.0), piece_accel(tl.pieces()[k - 1], 1.0),
                  1e-9 * c.A);
    const auto straight = keyed_map({Vec3(0, 0, 0), Vec3(c.L, 0, 0)});
    expect_within_limits(tl, *straight, o, 1000);
  }
}

TEST(TimingLimits, EaseKeepsItsMeaningUnderAJerkLimit) {
  // A smoothstep ramp's jerk peaks at 6·v/R²: the default ramp is the shortest within both
  // limits, and an ease_time too short for the jerk is an error naming it.
  TimingOptions o;
  o.speed = 4.0;
  o.max_accel = 10.0;
  o.max_jerk = 2.0;
  o.ease = TimingOptions::Ease::kInOut;
  const Timeline tl = build_timeline(100.0, {}, {}, o).value();
  EXPECT_NEAR(tl.pieces().front().dt, std::sqrt(6 * 4.0 / 2.0), 1e-12);
  EXPECT_NEAR(piece_accel(tl.pieces().front(), 0.0), 0.0, 1e-12);
  o.ease_time = 1.0;
  const Result<Timeline> bad = build_timeline(100.0, {}, {}, o);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().location.to_string(), "option timing.ease_time");
  EXPECT_NE(bad.error().message.find("max_jerk 2"), std::string::npos) << bad.error().message;
}

// A straight run into one tight turn and out again.
std::shared_ptr<const ArcLengthMap> tight_turn() {
  return keyed_map({Vec3(0, 0, 0), Vec3(15, 0, 0), Vec3(30, 0, 0), Vec3(31, 1, 0), Vec3(31, 16, 0),
                    Vec3(31, 31, 0)});
}

TEST(TimingLimits, TightTurnSlowsToTheBoundAndNeverExceedsAnyLimit) {
  const auto map = tight_turn();
  double kappa_max = 0.0, s_turn = 0.0;
  for (int k = 0; k <= 200000; ++k) {
    const double s = map->length() * k / 2e5, kappa = map->curvature_at_distance(s);
    if (kappa > kappa_max) kappa_max = kappa, s_turn = s;
  }
  for (bool jerk : {false, true}) {
    TimingOptions o;
    o.max_speed = 8.0;
    o.max_accel = 3.0;
    o.max_lateral_accel = 2.0;
    if (jerk) o.max_jerk = 4.0;
    const Timeline tl = build_timeline(*map, joins(*map), {}, o, {}).value();
    expect_within_limits(tl, *map, o);
    const double bound = std::sqrt(2.0 / kappa_max);
    const double at_turn = tl.speed_at(tl.time_at_distance(s_turn));
    EXPECT_LE(at_turn, bound * (1 + 1e-6));
    // At the bound without jerk (the grid's margin is its cells' curvature spread, under 5%);
    // the jerk window rounds the dip.
    EXPECT_GE(at_turn, bound * (jerk ? 0.7 : 0.95)) << jerk;
    // And at max_speed on the first straight (the jerk window delays the ramp).
    if (!jerk) {
      EXPECT_NEAR(tl.speed_at(tl.time_at_distance(14.0)), 8.0, 1e-9);
    }
  }
}

// The jerk solve's grid (timing_limits' coarsened): runs of equal caps merge up to dt_max at the
// given speeds, a cell longer than that is split into equal times, a point cap (a key's) and a
// change of cap beyond the spread end a run, and every merged cap is the least it covers.
TEST(TimingLimits, TheJerkSolvesGridMergesRunsWithinTheirTimeAndCaps) {
  timing_detail::SpeedGrid g;
  for (int i = 0; i <= 100; ++i) {
    g.s.push_back(0.1 * i);
    g.node_cap.push_back(i == 50 ? 1.0 : i < 70 ? 4.0 : 3.0);
  }
  for (int i = 0; i < 100; ++i) g.cell_cap.push_back(i < 70 ? 4.0 : 3.0);
  g.s.push_back(20.0);  // A last cell of 10 units.
  g.node_cap.push_back(3.0);
  g.cell_cap.push_back(3.0);
  const timing_detail::Values v(g.s.size(), 2.0);  // 0.05 s a cell of 0.1, 5 s the last.
  const timing_detail::SpeedGrid c = timing_detail::coarsened(g, v, 0.3, 1.02);
  ASSERT_EQ(c.cell_cap.size() + 1, c.s.size());
  const auto has_node = [&](double s) {
    return std::any_of(c.s.begin(), c.s.end(), [&](double x) { return std::abs(x - s) < 1e-12; });
  };
  EXPECT_TRUE(has_node(5.0));   // The point cap.
  EXPECT_TRUE(has_node(7.0));   // Where the caps change from 4 to 3.
  EXPECT_TRUE(has_node(10.0));  // The long cell's start.
  for (std::size_t i = 0; i + 1 < c.s.size(); ++i) {
    EXPECT_LE((c.s[i + 1] - c.s[i]) / 2.0, 0.3 * (1 + 1e-12)) << i;  // Each run within dt_max.
    // The merged cap is the least over what it covers, and the node caps under their cells.
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j + 1 < g.s.size(); ++j)
      if (g.s[j] < c.s[i + 1] && g.s[j + 1] > c.s[i]) least = std::min(least, g.cell_cap[j]);
    for (std::size_t j = 0; j < g.s.size(); ++j)
      if (g.s[j] > c.s[i] && g.s[j] < c.s[i + 1]) least = std::min(least, g.node_cap[j]);
    EXPECT_EQ(c.cell_cap[i], least) << i;
    EXPECT_LE(c.node_cap[i], c.cell_cap[i]);
    EXPECT_LE(c.node_cap[i + 1], c.cell_cap[i]);
  }
  // 10 units at 2 are 5 s: 17 parts of 0.294 s; 100 cells of 0.05 s in runs of up to 6.
  EXPECT_LT(c.s.size(), 20u + 17u + 4u);
  EXPECT_GT(c.s.size(), 17u + 17u);
}

// Mode fastest under a jerk limit solves for the grid's jerk-limited motion (an interior-point
// method, jerk_limited_speeds.hpp) and keeps it when faster than the averaged motion, whose
// window of 2·A/J erodes every turn: on the tight turn 15.58 s against 20.73 s, on a walk of
// 30 keys with a key speed limit on every 10th key 74.53 s against 95.04 s (the default mode's
// motions: 24.73 s and 127.1 s). Every limit holds on the exact pieces and on 10⁵ samples, and
// each key's cap.
TEST(TimingLimits, FastestUnderAJerkLimitSolvesForTheJerkLimitedMotion) {
  std::vector<Vec3> walk{Vec3(0, 0, 0)};
  std::vector<KeyTiming> walk_keys(1);
  std::uint64_t state = 1;
  const auto uniform = [&] {  // A fixed sequence in [−1, 1) (splitmix64).
    state += 0x9e3779b97f4a7c15ULL;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-52 - 1.0;
  };
  for (int k = 1; k < 30; ++k) {
    walk.push_back(walk.back() + 10.0 * Vec3(uniform(), uniform(), uniform()));
    walk_keys.emplace_back();
    if (k % 10 == 0) walk_keys.back().max_speed = 6.0;
  }
  struct Case {
    std::shared_ptr<const ArcLengthMap> map;
    std::vector<KeyTiming> keys;
    TimingOptions o;
    double gain;  // The least the solve must gain on the default mode's motion.
  };
  TimingOptions turn;
  turn.max_speed = 8.0;
  turn.max_accel = 3.0;
  turn.max_lateral_accel = 2.0;
  turn.max_jerk = 4.0;
  TimingOptions walking;
  walking.max_speed = 20.0;
  walking.max_accel = 5.0;
  walking.max_lateral_accel = 8.0;
  walking.max_jerk = 10.0;
  const std::vector<Case> cases{{tight_turn(), {}, turn, 0.2},
                                {keyed_map(walk), walk_keys, walking, 0.2}};
  for (const Case& c : cases) {
    const std::vector<double> S = joins(*c.map);
    TimingOptions o = c.o;
    const double plain = build_timeline(*c.map, S, {}, o, c.keys).value().duration();
    o.mode = TimingOptions::Mode::kFastest;
    TimingReport report;
    const Result<Timeline> fast = build_timeline(*c.map, S, {}, o, c.keys, &report);
    ASSERT_TRUE(fast.ok()) << fast.error().message;
    const Timeline& tl = fast.value();
    std::printf(
        "jerk-limited solve: %.6f s against %.6f s unsolved, %.6f s in the default mode, "
        "%d iterations\n",
        tl.duration(), report.forward_backward_duration, plain, report.interior_point_iterations);
    EXPECT_LE(tl.duration(), (1 - c.gain) * report.forward_backward_duration);
    EXPECT_LE(tl.duration(), plain);
    EXPECT_GT(report.interior_point_iterations, 0);
    expect_within_limits(tl, *c.map, o);
    for (std::size_t k = 0; k < c.keys.size(); ++k)
      if (c.keys[k].max_speed) {
        EXPECT_LE(tl.speed_at(tl.time_at_distance(S[k])), *c.keys[k].max_speed * (1 + 1e-9));
      }
  }
}

// A red team's walk (a stop where it turns back on a line, keys nearly repeated) whose caps
// change faster than the averaging's window of 2·A/J follows: the averaged motion breaks the
// lateral limit after every attempt and the default mode refuses it (exit 3). Mode fastest
// plans it with the jerk-limited solve, whose window is an eighth of that, from the
// forward–backward speeds (lowering the caps around what still breaks, a few times), within
// every limit.
TEST(TimingLimits, AMotionTheAveragingCannotKeepIsSolvedInModeFastest) {
  const std::string json = R"json({"keyframes": [
      {"position": [-35.22352177090488, 18.34139653640073, 27.440120389389758], "max_speed": 1},
      {"position": [-26.583840500951464, 22.441433609943985, 31.85611650295666], "max_speed": 1},
      {"position": [-38.701016303643826, 22.441433609943985, 31.85611650295666]},
      {"position": [-32.921465580934964, 28.515480577457332, 32.856643199595744]},
      {"position": [-43.49538499265458, 22.52760367121243, 39.890834530311096]},
      {"position": [-15.838094789823362, 22.52760367121243, 39.890834530311096]},
      {"position": [-37.83085911622169, 22.52760367121243, 39.890834530311096]},
      {"position": [-49.36624836512101, 34.81105470933919, 39.1671500673614]}],
    "timing": {"max_speed": 1.2945801319328836, "max_jerk": 3.6579364540916917,
               "max_accel": 0.37396773838207953, "max_lateral_accel": 0.005915928408362684}})json";
  Result<Document> doc = read_document(json, "refused.json");
  ASSERT_TRUE(doc.ok()) << doc.error().to_string();
  const Result<Plan> refused = build_plan(doc.value());
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().code, ErrorCode::kInvalidInput);
  EXPECT_EQ(refused.error().location.to_string(), "option timing.max_jerk");
  doc.value().timing.mode = TimingOptions::Mode::kFastest;
  const Result<Plan> plan = build_plan(doc.value());
  ASSERT_TRUE(plan.ok()) << plan.error().to_string();
  EXPECT_GT(plan.value().timing_report().interior_point_iterations, 0);
  expect_within_limits(plan.value().timeline(), plan.value().trajectory().map(),
                       plan.value().timing(), 100000);
  const Timeline& tl = plan.value().timeline();
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_LE(tl.speed_at(tl.time_at_distance(
                  plan.value().trajectory().map().distance_at(static_cast<double>(k)))),
              1.0 + 1e-9);
  }
}

// Each averaged piece starts no lower than the last one ends as evaluated: a red team's walk
// with every key capped at 10⁻⁹, near rest at its end, read s one ulp back after reaching L
// (and u back from 7) at 2522.5 samples a second.
TEST(TimingLimits, TheAveragedMotionNeverStepsBack) {
  const std::string json = R"json({"keyframes": [
      {"position": [0.0, 0.0, 0.0], "max_speed": 1e-09},
      {"position": [6.888437030500963, 5.159088058806049, 0.0], "max_speed": 1e-09},
      {"position": [5.299868647117863, 0.337423064665316, 0.0], "max_speed": 1e-09},
      {"position": [5.525363074490034, -1.5638941863263973, 0.0], "max_speed": 1e-09},
      {"position": [11.201334855185486, -5.497639664747848, 0.0], "max_speed": 1e-09},
      {"position": [10.733273938232603, -3.8299988756472247, 0.0], "max_speed": 1e-09},
      {"position": [18.895531642139307, -3.7362617592994196, 0.0], "max_speed": 1e-09},
      {"position": [14.532288530133384, 1.379822323845059, 0.0], "max_speed": 1e-09}],
    "timing": {"mode": "fastest", "max_speed": 5, "max_accel": 2, "max_jerk": 3,
               "max_lateral_accel": 1}})json";
  const Result<Document> doc = read_document(json, "steps_back.json");
  ASSERT_TRUE(doc.ok()) << doc.error().to_string();
  const Result<Plan> plan = build_plan(doc.value());
  ASSERT_TRUE(plan.ok()) << plan.error().to_string();
  const Timeline& tl = plan.value().timeline();
  const double fps = 2522.4950858828392;
  double last = 0.0;
  for (double k = 0; k / fps <= tl.duration(); ++k) {
    const double s = tl.distance_at(tl.start_time() + k / fps);
    ASSERT_GE(s, last) << k;
    last = s;
  }
  // And at every piece's boundary, from either side.
  for (std::size_t i = 1; i < tl.pieces().size(); ++i) {
    const Timeline::Piece& a = tl.pieces()[i - 1];
    EXPECT_GE(tl.pieces()[i].c[0], detail::horner(a.c, 5, 1.0)) << i;
  }
}

// The jerk averaging's window reaches from each place as far as the motion travels in it: into
// the tight turn the motion brakes, and the reach there is far less than its speed times the
// window (the erosion used 1.5·v·w + A·w²/2, which spread the turn's cap back along the
// straight). The time the jerk limit adds to the motion without one (12.66 s): 16.13 s with
// that erosion, 15.38 s with the motion's reach; every limit still holds on the exact pieces and
// on 10⁵ samples.
TEST(TimingLimits, TheJerkWindowErodesATightTurnOnlyAsFarAsTheMotionReaches) {
  const auto map = tight_turn();
  TimingOptions o;
  o.max_speed = 8.0;
  o.max_accel = 3.0;
  o.max_lateral_accel = 2.0;
  const double without = build_timeline(*map, joins(*map), {}, o, {}).value().duration();
  o.max_jerk = 4.0;
  const Timeline tl = build_timeline(*map, joins(*map), {}, o, {}).value();
  expect_within_limits(tl, *map, o);
  std::printf("tight turn: %.6f s without max_jerk, %.6f s with\n", without, tl.duration());
  // 16.13 s before the erosion by the motion's reach, 15.38 s before the dwells at dips.
  EXPECT_LT(tl.duration() - without, 12.5);
}

TEST(TimingLimits, KeySpeedLimitsHoldAtTheirKeys) {
  const auto map = keyed_map({Vec3(0, 0, 0), Vec3(20, 0, 0), Vec3(40, 0, 0)});
  const std::vector<double> S = joins(*map);
  TimingOptions o;
  o.max_speed = 6.0;
  o.max_accel = 1.0;
  std::vector<KeyTiming> keys(3);
  keys[1].max_speed = 2.0;
  const Timeline tl = build_timeline(*map, S, {}, o, keys).value();
  EXPECT_NEAR(tl.speed_at(tl.time_at_distance(S[1])), 2.0, 1e-9);
  // The fastest within A: v² = 4 + 2·A·|s − 20| on either side, capped at 6.
  EXPECT_NEAR(tl.speed_at(tl.time_at_distance(14.0)), std::sqrt(4.0 + 2.0 * 6.0), 1e-9);
  expect_within_limits(tl, *map, o);
  // With keyframe times the key's limit is checked.
  o.max_accel.reset();
  const Result<Timeline> keyed = build_timeline(*map, S, {0.0, 2.0, 4.0}, o, keys);
  ASSERT_FALSE(keyed.ok());
  EXPECT_EQ(keyed.error().location.to_string(), "key 1 time");
}

// A key's max_speed of 1 mm/s halfway along a straight of 20 under max_jerk: the motion stops
// and goes within seconds. No motion can beat two rest-to-rest double-S over 10 (the key is
// passed at 10⁻³, which saves far less than 10⁻³ of it); the planned one adds at most its window
// 2·A/J of averaging and a dwell of two windows at the key, one on each side of it (it once slowed
// the 1.8 m around the key to 1 mm/s: 1257.6 s in mode fastest, 7502.9 s in the default mode).
TEST(TimingLimits, AKeysSpeedLimitUnderAJerkLimitSlowsOnlyItsNeighbourhood) {
  const auto map = keyed_map({Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(20, 0, 0)});
  const std::vector<double> S = joins(*map);
  const double V = 5.0, A = 2.0, J = 3.0, c = 1e-3;
  const DoubleS half = textbook(10.0, V, A, J);
  const double stop_and_go = 2.0 * (2.0 * half.Ta + half.Tv), w = 2.0 * A / J;
  for (bool fastest : {false, true}) {
    TimingOptions o;
    o.max_speed = V;
    o.max_accel = A;
    o.max_jerk = J;
    if (fastest) o.mode = TimingOptions::Mode::kFastest;
    std::vector<KeyTiming> keys(3);
    keys[1].max_speed = c;
    const Timeline tl = build_timeline(*map, S, {}, o, keys).value();
    EXPECT_GE(tl.duration(), stop_and_go * (1 - 1e-3)) << fastest;
    EXPECT_LE(tl.duration(), stop_and_go + 3.0 * w) << fastest;
    EXPECT_LE(tl.speed_at(tl.time_at_distance(S[1])), c * (1 + 1e-9)) << fastest;
    expect_within_limits(tl, *map, o, 1000);
  }
}

// On a grid whose cells are longer than a ramp (a key's max_speed that does not bind puts the
// motion on the grid), the end cells accelerate at max_accel and then cruise: the trapezoid's
// L/V + V/A exactly (each cell once ran at constant acceleration from node to node, 1.25 s
// slower at each end here).
TEST(TimingLimits, GridCellsLongerThanARampKeepTheTrapezoid) {
  const auto map = keyed_map({Vec3(0, 0, 0), Vec3(100, 0, 0), Vec3(200, 0, 0)});
  const std::vector<double> S = joins(*map);
  TimingOptions o;
  o.max_speed = 5.0;
  o.max_accel = 2.0;
  std::vector<KeyTiming> keys(3);
  keys[1].max_speed = 10.0;
  for (auto mode : {TimingOptions::Mode::kDefault, TimingOptions::Mode::kFastest}) {
    o.mode = mode;
    const Result<Timeline> tl = build_timeline(*map, S, {}, o, keys);
    ASSERT_TRUE(tl.ok()) << tl.error().message;
    EXPECT_NEAR(tl.value().duration(), map->length() / 5.0 + 5.0 / 2.0, 1e-9 * 42.5);
    expect_within_limits(tl.value(), *map, o, 1000);
  }
}

TEST(TimingLimits, KeyedTimesAreCheckedAgainstTheLateralLimit) {
  const auto map = tight_turn();
  TimingOptions o;
  o.max_lateral_accel = 0.5;
  const std::vector<double> S = joins(*map);
  const Result<Timeline> bad = build_timeline(*map, S, {0.0, 1.5, 3.0, 4.0, 5.5, 7.0}, o, {});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("above max_lateral_accel 0.5"), std::string::npos)
      << bad.error().message;
  EXPECT_TRUE(build_timeline(*map, S, {0.0, 30.0, 60.0, 90.0, 120.0, 150.0}, o, {}).ok());
}

// The brute-force reference for one window: on a fine grid, the fastest motion to key k ending
// at speed v (a forward pass capped at v there) and from it; the best over v of
// max(time_min, T1(v)) + T2(v) (arriving early, the motion can always wait by slowing down).
double brute_force_with_window(double L, double s_key, double V, double A, double time_min) {
  const int n = 4000;
  const double ds = L / n;
  const int k = static_cast<int>(std::lround(s_key / ds));
  const auto fastest = [&](int first, int last, double v_first, double v_last) {
    std::vector<double> w(static_cast<size_t>(last - first + 1), V * V);
    w.front() = v_first * v_first;
    w.back() = v_last * v_last;
    for (size_t i = 0; i + 1 < w.size(); ++i) w[i + 1] = std::min(w[i + 1], w[i] + 2 * A * ds);
    for (size_t i = w.size() - 1; i-- > 0;) w[i] = std::min(w[i], w[i + 1] + 2 * A * ds);
    double t = 0.0;
    for (size_t i = 0; i + 1 < w.size(); ++i) t += 2 * ds / (std::sqrt(w[i]) + std::sqrt(w[i + 1]));
    return t;
  };
  double best = 1e300;
  for (int j = 1; j <= 2000; ++j) {
    const double v = V * j / 2000.0;
    best = std::min(best, std::max(time_min, fastest(0, k, 0.0, v)) + fastest(k, n, v, 0.0));
  }
  return best;
}

TEST(TimingLimits, FastestMeetsWindowsAndMatchesABruteForceProgram) {
  const auto map = keyed_map({Vec3(0, 0, 0), Vec3(20, 0, 0), Vec3(50, 0, 0)});
  const std::vector<double> S = joins(*map);
  TimingOptions o;
  o.max_speed = 5.0;
  o.max_accel = 1.0;
  o.mode = TimingOptions::Mode::kFastest;
  // Without windows the forward–backward motion is the fastest: the solve keeps it.
  TimingReport plain;
  const Result<Timeline> fb_result = build_timeline(*map, S, {}, o, {}, &plain);
  ASSERT_TRUE(fb_result.ok()) << fb_result.error().message;
  const Timeline& fb = fb_result.value();
  EXPECT_NEAR(fb.duration(), plain.forward_backward_duration, 1e-9 * fb.duration());
  // Key 1 no earlier than 9 s (the fastest motion passes it at about 6.5 s).
  std::vector<KeyTiming> keys(3);
  keys[1].time_min = 9.0;
  TimingReport report;
  const Result<Timeline> result = build_timeline(*map, S, {}, o, keys, &report);
  ASSERT_TRUE(result.ok()) << result.error().message;
  const Timeline& tl = result.value();
  EXPECT_GE(tl.time_at_distance(S[1]), 9.0 - 1e-6);
  EXPECT_GE(tl.duration(), report.forward_backward_duration * (1 - 1e-12));
  EXPECT_GT(report.iterations, 0);
  EXPECT_LE(report.final_cost, report.initial_cost * (1 + 1e-9) + 1e3);
  const double reference = brute_force_with_window(S[2], S[1], 5.0, 1.0, 9.0);
  EXPECT_NEAR(tl.duration(), reference, 0.01 * reference);
  expect_within_limits(tl, *map, o, 1000);
  // A window no motion can meet names the key and the limit.
  keys[1] = {};
  keys[1].time_max = 2.0;
  const Result<Timeline> bad = build_timeline(*map, S, {}, o, keys);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().location.to_string(), "key 1 time_max");
  // Default mode checks windows and says so.
  o.mode = TimingOptions::Mode::kDefault;
  keys[1] = {};
  keys[1].time_min = 9.0;
  const Result<Timeline> early = build_timeline(*map, S, {}, o, keys);
  ASSERT_FALSE(early.ok());
  EXPECT_EQ(early.error().location.to_string(), "key 1 time_min");
  keys[1] = {};
  keys[1].time_max = 100.0;
  EXPECT_TRUE(build_timeline(*map, S, {}, o, keys).ok());
}

// A straight line under max_jerk (and max_accel or not): mode fastest is the double-S itself,
// never slower than the default mode's; along a path with a tight turn, the same motion.
TEST(TimingLimits, FastestIsNeverSlowerThanTheDefault) {
  const auto line = keyed_map({Vec3(0, 0, 0), Vec3(10, 0, 0)});
  for (double J : {1e2, 1e4, 1e6, 1e8}) {
    for (bool accel : {false, true}) {
      TimingOptions o;
      o.max_speed = 10.0;
      if (accel) o.max_accel = 1e3;
      o.max_jerk = J;
      const double plain = build_timeline(*line, joins(*line), {}, o, {}).value().duration();
      o.mode = TimingOptions::Mode::kFastest;
      const Timeline fast = build_timeline(*line, joins(*line), {}, o, {}).value();
      EXPECT_LE(fast.duration(), plain * (1 + 1e-12)) << J << " " << accel;
      // Rest to rest over 10 at most 10: 1 s of cruise plus one ramp's time, the ramp 2·sqrt(V/J)
      // (jerk alone) or A/J + V/A.
      const DoubleS d = textbook(10.0, 10.0, accel ? 1e3 : std::sqrt(10.0 * J), J);
      EXPECT_NEAR(fast.duration(), 2 * d.Ta + d.Tv, 1e-9) << J << " " << accel;
      expect_within_limits(fast, *line, o, 1000);
    }
  }
  const auto map = tight_turn();
  for (double J : {0.5, 4.0, 100.0}) {
    TimingOptions o;
    o.max_speed = 8.0;
    o.max_accel = 3.0;
    o.max_lateral_accel = 2.0;
    o.max_jerk = J;
    const double plain = build_timeline(*map, joins(*map), {}, o, {}).value().duration();
    o.mode = TimingOptions::Mode::kFastest;
    const Timeline fast = build_timeline(*map, joins(*map), {}, o, {}).value();
    EXPECT_LE(fast.duration(), plain * (1 + 1e-12)) << J;
    expect_within_limits(fast, *map, o, 10000);
  }
}

// The time of the fastest motion over a straight of length d from speed v0 to v1 under V and A
// (accelerate, cruise, brake; or a triangle when V is not reached).
double trapezoid_time(double d, double v0, double v1, double V, double A) {
  const double ramps = (2 * V * V - v0 * v0 - v1 * v1) / (2 * A);
  if (d >= ramps) return (2 * V - v0 - v1) / A + (d - ramps) / V;
  const double peak = std::sqrt(A * d + 0.5 * (v0 * v0 + v1 * v1));
  return (2 * peak - v0 - v1) / A;
}

// Two quarter circles of radius R joined by a straight of length Ls: under max_jerk the time on
// the straight is at most what averaging over w = 2A/J seconds can add to the motion planned
// within caps eroded by D = V·w: the window (each place is reached at most w later), the two
// eroded ends at the turn's speed, and the trapezoid between them (A = max_accel, or
// sqrt(V·J) without it).
TEST(TimingLimits, AJerkLimitAddsOnlyItsRampsOnAStraightBetweenTwoTurns) {
  const double R = 5.0, Ls = 200.0, k = 0.5522847498307936 * R;
  std::vector<BezierCurve> segs;
  segs.emplace_back(
      std::vector<Vec3>{Vec3(-R, R, 0), Vec3(-R, R - k, 0), Vec3(-k, 0, 0), Vec3(0, 0, 0)});
  segs.emplace_back(
      std::vector<Vec3>{Vec3(0, 0, 0), Vec3(Ls / 3, 0, 0), Vec3(2 * Ls / 3, 0, 0), Vec3(Ls, 0, 0)});
  segs.emplace_back(std::vector<Vec3>{Vec3(Ls, 0, 0), Vec3(Ls + k, 0, 0), Vec3(Ls + R, R - k, 0),
                                      Vec3(Ls + R, R, 0)});
  const ArcLengthMap map =
      build_arc_length_map(std::make_shared<const Path>(std::move(segs), false)).value();
  const double a_lat = 2.0, V = 10.0;
  // The cubic arcs' curvature is within 0.03% of 1/R; the grid's bound within 5% above it.
  const double v_turn = 0.95 * std::sqrt(a_lat * R * (1 - 3e-4));
  for (double J : {1.0, 5.0, 100.0}) {
    for (bool accel : {false, true}) {
      TimingOptions o;
      o.max_speed = V;
      o.max_lateral_accel = a_lat;
      o.max_jerk = J;
      if (accel) o.max_accel = 2.0;
      const double A = accel ? 2.0 : std::sqrt(V * J);
      const Timeline tl = build_timeline(map, joins(map), {}, o, {}).value();
      const double on_straight =
          tl.time_at_distance(map.distance_at(2)) - tl.time_at_distance(map.distance_at(1));
      const double w = 2 * A / J, D = V * w;
      ASSERT_LT(2 * D, Ls);
      const double bound = w + 2 * D / v_turn + trapezoid_time(Ls - 2 * D, v_turn, v_turn, V, A);
      EXPECT_LE(on_straight, bound) << J << " " << accel;
      // And no faster than the same trapezoid at the turn's true speed without a jerk limit.
      const double vt = std::sqrt(a_lat * R * (1 + 3e-4));
      EXPECT_GE(on_straight, trapezoid_time(Ls, vt, vt, V, A) * (1 - 1e-9)) << J << " " << accel;
      expect_within_limits(tl, map, o, 20000);
    }
  }
}

// Any valid limits give a timeline within them or an invalid-input error naming an option,
// never an internal error: max_jerk from 10⁻⁶ to 10¹² times max_accel.
TEST(TimingLimits, EveryJerkToAccelRatioIsBuiltOrRefusedClearly) {
  const auto line = keyed_map({Vec3(0, 0, 0), Vec3(10, 0, 0)});
  const auto turn = tight_turn();
  for (int e = -6; e <= 12; ++e) {
    for (int variant = 0; variant < 3; ++variant) {
      TimingOptions o;
      o.max_speed = 2.0;
      o.max_accel = 1.0;
      o.max_jerk = std::pow(10.0, e);
      if (variant > 0) o.max_lateral_accel = 1.0;
      if (variant == 2) o.mode = TimingOptions::Mode::kFastest;
      const ArcLengthMap& map = variant == 0 ? *line : *turn;
      const Result<Timeline> tl = build_timeline(map, joins(map), {}, o, {});
      if (!tl) {
        EXPECT_EQ(tl.error().code, ErrorCode::kInvalidInput) << e << " " << variant;
        EXPECT_EQ(tl.error().location.to_string().rfind("option timing.", 0), 0u)
            << tl.error().location.to_string();
        continue;
      }
      expect_within_limits(tl.value(), map, o, 2000);
      EXPECT_NEAR(tl.value().length(), map.length(), 1e-9 * map.length()) << e << " " << variant;
    }
  }
}

// A window met only by waiting, with another key's window trivial (met by any motion): the
// trivial one does not constrain the solve, and the result is the one-window optimum.
TEST(TimingLimits, AWaitingWindowIsMetBesideATrivialOne) {
  const auto map = keyed_map({Vec3(0, 0, 0), Vec3(20, 0, 0), Vec3(50, 0, 0)});
  const std::vector<double> S = joins(*map);
  TimingOptions o;
  o.max_speed = 5.0;
  o.max_accel = 1.0;
  o.mode = TimingOptions::Mode::kFastest;
  const double reference = brute_force_with_window(S[2], S[1], 5.0, 1.0, 9.0);
  for (int trivial = 0; trivial < 2; ++trivial) {
    std::vector<KeyTiming> keys(3);
    keys[1].time_min = 9.0;
    if (trivial == 0) keys[2].time_max = 1000.0;
    if (trivial == 1) keys[2].time_min = 0.0;
    const Result<Timeline> tl = build_timeline(*map, S, {}, o, keys);
    ASSERT_TRUE(tl.ok()) << tl.error().message;
    EXPECT_GE(tl.value().time_at_distance(S[1]), 9.0 - 1e-12 * tl.value().duration());
    EXPECT_NEAR(tl.value().duration(), reference, 0.01 * reference);
    expect_within_limits(tl.value(), *map, o, 1000);
  }
  // Two waiting windows: both met.
  std::vector<KeyTiming> keys(3);
  keys[1].time_min = 9.0;
  keys[2].time_min = 18.0;
  const Result<Timeline> both = build_timeline(*map, S, {}, o, keys);
  ASSERT_TRUE(both.ok()) << both.error().message;
  EXPECT_GE(both.value().time_at_distance(S[1]), 9.0 - 1e-12 * both.value().duration());
  EXPECT_GE(both.value().duration(), 18.0 - 1e-12 * both.value().duration());
}

// A window of a nanosecond under a jerk limit (whose averaging delays every key): met on the
// final timeline to 10⁻¹² of the duration, as the check states.
TEST(TimingLimits, ANanosecondWindowIsMet) {
  const auto map = keyed_map({Vec3(0, 0, 0), Vec3(20, 0, 0), Vec3(50, 0, 0)});
  const std::vector<double> S = joins(*map);
  TimingOptions o;
  o.max_speed = 5.0;
  o.max_accel = 1.0;
  o.max_jerk = 2.0;
  o.mode = TimingOptions::Mode::kFastest;
  std::vector<KeyTiming> keys(3);
  keys[1].time_min = 9.0;
  keys[1].time_max = 9.0 + 1e-9;
  const Result<Timeline> tl = build_timeline(*map, S, {}, o, keys);
  ASSERT_TRUE(tl.ok()) << tl.error().message;
  const double t = tl.value().time_at_distance(S[1]), slack = 1e-12 * tl.value().duration();
  EXPECT_GE(t, 9.0 - slack);
  EXPECT_LE(t, 9.0 + 1e-9 + slack);
  expect_within_limits(tl.value(), *map, o, 1000);
}

// Windows met only by waiting under a jerk limit (found by a red team: a nanosecond window, a
// tenth of a second, two windows, a lateral limit beside them; and a second window whose waiting
// once braked into the first key): each key is reached inside its window on the exact pieces
// (the distance at the window's ends brackets the key's, to 10⁻¹² of the duration) and no limit
// is exceeded. The solve's model (constant acceleration between nodes) once differed from the
// timeline's cells (accelerating to the cap, then cruising), so the shift it was corrected by
// never settled.
TEST(TimingLimits, WaitingWindowsUnderAJerkLimitAreMet) {
  const std::vector<std::string> documents = {
      R"json({"keyframes": [{"position": [-17.64964414405377, 6.116397097381988, 2.7309973233714935]})json"
      R"json(, {"position": [-10.935338830209478, 15.019646857929516, 1.062659826455249], "time_min":)json"
      R"json( 22.345958623736912, "time_max": 22.345958624736912}, {"position": [0.8945066143571978, )json"
      R"json(14.15772028739488, 2.448319779690169]}], "timing": {"max_speed": 0.8336003290600122, "ma)json"
      R"json(x_accel": 6.6202233094273035, "max_jerk": 147.6235261407194, "mode": "fastest"}})json",
      R"json({"keyframes": [{"position": [-1.6347307235732664, -9.228820902343152, 5.479963094662489])json"
      R"json(}, {"position": [18.284651258409077, -19.771634821984282, 7.836552326153898], "time_min")json"
      R"json(: 12.787889658816606, "time_max": 17.787889658816606}, {"position": [12.81943647701928, )json"
      R"json(15.447183233040327, 7.4050341183319635]}, {"position": [12.365596034899184, 0.7471313409)json"
      R"json(20081, 5.61357864778379], "time_min": 27.78996059066802, "time_max": 27.88996059066802},)json"
      R"json( {"position": [-2.956372812473994, -17.755068099170384, 8.700101551766398]}], "timing": )json"
      R"json({"max_speed": 4.36514493180738, "max_accel": 0.6306074980127987, "max_jerk": 12.05698456)json"
      R"json(1231541, "mode": "fastest"}})json",
      R"json({"keyframes": [{"position": [-1.6347307235732664, -9.228820902343152, 5.479963094662489])json"
      R"json(}, {"position": [18.284651258409077, -19.771634821984282, 7.836552326153898], "time_min")json"
      R"json(: 12.787889658816606, "time_max": 17.787889658816606}, {"position": [12.81943647701928, )json"
      R"json(15.447183233040327, 7.4050341183319635]}, {"position": [12.365596034899184, 0.7471313409)json"
      R"json(20081, 5.61357864778379], "time_min": 27.78996059066802, "time_max": 27.78996059166802},)json"
      R"json( {"position": [-2.956372812473994, -17.755068099170384, 8.700101551766398]}], "timing": )json"
      R"json({"max_speed": 4.36514493180738, "max_accel": 0.6306074980127987, "max_jerk": 12.05698456)json"
      R"json(1231541, "mode": "fastest"}})json",
      R"json({"keyframes": [{"position": [-17.64964414405377, 6.116397097381988, 2.7309973233714935]})json"
      R"json(, {"position": [-10.935338830209478, 15.019646857929516, 1.062659826455249], "time_min":)json"
      R"json( 22.345958623736912, "time_max": 22.345958624736912}, {"position": [0.8945066143571978, )json"
      R"json(14.15772028739488, 2.448319779690169]}], "timing": {"max_speed": 0.8336003290600122, "ma)json"
      R"json(x_accel": 6.6202233094273035, "max_lateral_accel": 3.762198001215275, "max_jerk": 147.62)json"
      R"json(35261407194, "mode": "fastest"}})json",
      R"json({"keyframes": [{"position": [3.9231200497196106, 14.619732767003711, 15.71173496103934]})json"
      R"json(, {"position": [-2.9822369062323375, 7.024013509500101, 1.779052589125211], "time_min": )json"
      R"json(70.503299636605, "time_max": 70.50429963660501}, {"position": [17.78940951491161, 11.926)json"
      R"json(429713415558, 9.032740018574323], "time_min": 241.99611057791776}, {"position": [12.5612)json"
      R"json(94985056527, 19.926398091406426, -9.737552581038958]}], "timing": {"max_speed": 0.252771)json"
      R"json(00857349516, "max_accel": 3.115771689539769, "mode": "fastest", "max_jerk": 11.037008909)json"
      R"json(621822, "max_lateral_accel": 1.2753065954729017}})json",
  };
  for (const std::string& json : documents) {
    const Result<Document> doc = read_document(json, "window.json");
    ASSERT_TRUE(doc.ok()) << doc.error().message;
    const Result<Plan> plan = build_plan(doc.value());
    ASSERT_TRUE(plan.ok()) << locate(plan.error(), doc.value()).where << ": "
                           << plan.error().message;
    const Timeline& tl = plan.value().timeline();
    const double slack = 1e-12 * tl.duration();
    int windows = 0;
    for (std::size_t k = 0; k < doc.value().keyframes.size(); ++k) {
      const Keyframe& key = doc.value().keyframes[k];
      const double s = plan.value().keyframe_s()[k];
      if (key.time_min) {
        EXPECT_LE(tl.distance_at(*key.time_min - slack), s) << k;
        ++windows;
      }
      if (key.time_max) {
        EXPECT_GE(tl.distance_at(*key.time_max + slack), s) << k;
        ++windows;
      }
    }
    EXPECT_GE(windows, 2);
    expect_within_limits(tl, plan.value().trajectory().map(), plan.value().timing(), 20000);
  }
  // A window no motion meets (before the fastest arrival) still names the key and the limit.
  Result<Document> early = read_document(documents[0], "window.json");
  ASSERT_TRUE(early.ok());
  early.value().keyframes[1].time_min = 1.0;
  early.value().keyframes[1].time_max = 1.0 + 1e-9;
  const Result<Plan> refused = build_plan(early.value());
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(locate(refused.error(), early.value()).where, "/keyframes/1/time_max");
  EXPECT_NE(refused.error().message.find("after time_max 1.000000001"), std::string::npos)
      << refused.error().message;
}

// Two random paths in the default mode under max_jerk and max_lateral_accel where lowering the
// caps around the one cell the averaged motion broke, 3 percent a time, did not hold within its
// attempts (exit 1, "breaks a limit it was built to hold"): past them every cap is lowered.
TEST(TimingLimits, LoweringTheCapsAroundABrokenCellFallsBackToLoweringThemAll) {
  const std::vector<std::string> documents = {
      R"json({"keyframes": [{"position": [-2.6388489682145106, 7.387057149342645, -12.545335932958865)json"
      R"json(]}, {"position": [1.682828546033754, 9.474927751554812, -10.145090143411522]}, {"positio)json"
      R"json(n": [-7.715028736137723, 16.000052054456233, -1.625653428823128]}, {"position": [-0.2112)json"
      R"json(5879088622668, -9.213103309799994, 14.926037455260214]}, {"position": [14.59040904724590)json"
      R"json(6, 1.0608327979056007, 0.7371535127634452]}, {"position": [-10.78208947260061, 4.2605658)json"
      R"json(23747868, -7.029667195522805]}, {"position": [-19.55741418099535, 14.912019893669267, 4.)json"
      R"json(147630484373735]}], "timing": {"max_speed": 4.142190488400828, "max_accel": 2.6144655732)json"
      R"json(522843, "max_jerk": 313.9257186972229, "max_lateral_accel": 1.6222416561586916}})json",
      R"json({"keyframes": [{"position": [3.2687430575914043, 1.8102154380945805, -18.57478432591959])json"
      R"json(}, {"position": [-16.543415891878706, 3.7435072944468217, -15.85497234259348]}, {"positi)json"
      R"json(on": [-17.422451928007693, 17.98494347684987, 11.618664338546036]}, {"position": [-6.147)json"
      R"json(799339227458, 5.192009050343334, -7.091336964363997]}, {"position": [14.517972534861116,)json"
      R"json( 12.531539920794614, 16.106600382210033]}, {"position": [-4.4049924224788395, 14.1235355)json"
      R"json(37347777, 13.794362851928916]}, {"position": [14.115940754656663, -19.408397087389208, 1)json"
      R"json(5.091392387946193]}], "timing": {"max_speed": 8.369361650552637, "max_accel": 1.49731588)json"
      R"json(94819263, "max_jerk": 39.10113335763479, "max_lateral_accel": 0.3673918486904739}})json",
  };
  for (const std::string& json : documents) {
    const Result<Document> doc = read_document(json, "jerk.json");
    ASSERT_TRUE(doc.ok()) << doc.error().message;
    const Result<Plan> plan = build_plan(doc.value());
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    expect_within_limits(plan.value().timeline(), plan.value().trajectory().map(),
                         plan.value().timing(), 20000);
  }
}

// Windows no motion can meet are refused before any solve, from the forward–backward motion
// (the fastest within the caps everywhere) and the earlier windows' time_min: a red team's
// document with max_lateral_accel ran past a minute in the solves before it was refused, and
// windows out of order were blamed on the wrong key.
TEST(TimingLimits, WindowsNoMotionMeetsAreRefusedBeforeAnySolve) {
  const auto refusal = [](const std::string& json) {
    const Result<Document> doc = read_document(json, "windows.json");
    EXPECT_TRUE(doc.ok());
    const Result<Plan> plan = build_plan(doc.value());
    EXPECT_FALSE(plan.ok());
    if (plan.ok()) return std::string();
    return locate(plan.error(), doc.value()).where + ": " + plan.error().message;
  };
  const std::string hang =
      R"json({"keyframes": [{"position": [22.66, 11.483, 36.28]}, {"position": [16.891, 23.81, 35.5],)json"
      R"json( "time_min": 0.7052242863195023, "time_max": 0.705224291245573}, {"position": [32.512, 3)json"
      R"json(8.071, 7.462], "time_min": 9.366376507396652, "time_max": 9.366376507396652}, {"position)json"
      R"json(": [24.185, 36.926, 25.391], "max_speed": 0.41792204125250887}, {"position": [2.58, 3.24)json"
      R"json(6, 5.726], "max_speed": 2.1220805395686524}, {"position": [1.183, 15.026, 19.179], "time)json"
      R"json(_min": 153.68037198103434, "time_max": 153.68037198103434}], "timing": {"mode": "fastest)json"
      R"json(", "max_speed": 66.71764777764267, "max_accel": 1.0547547781522613, "max_lateral_accel":)json"
      R"json( 0.5518872577134907, "max_jerk": 165.9477841892046}, "tangents": {"strategy": "bisect-li)json"
      R"json(mited"}})json";
  ;
  EXPECT_EQ(refusal(hang).rfind("/keyframes/1/time_max: the fastest motion within the limits "
                                "passes this key at ",
                                0),
            0u)
      << refusal(hang);
  // Key 2's window closes at 14 s, key 1's opens at 100 s: key 2 is named, with the earlier
  // window's part in it.
  const std::string out_of_order = R"json({"keyframes": [{"position": [0, 0, 0]},
      {"position": [20, 0, 0], "time_min": 100, "time_max": 100},
      {"position": [20, 20, 0], "time_min": 14, "time_max": 14}, {"position": [0, 20, 0]}],
      "timing": {"mode": "fastest", "max_speed": 50, "max_accel": 2, "max_lateral_accel": 1.5}})json";
  const std::string message = refusal(out_of_order);
  EXPECT_EQ(message.rfind("/keyframes/2/time_max: the fastest motion that meets the earlier "
                          "windows passes this key at 1",
                          0),
            0u)
      << message;
}

// The solves of a windowed fastest timing share one budget of work (an iteration costs about
// n³ on n nodes, the hinges making the normal equations dense): a nanosecond window on a
// lateral-limited path took 7 s of solves before; it now stops within the budget and still
// meets the window or refuses it.
TEST(TimingLimits, TheWindowedSolvesShareOneBudget) {
  const std::string json =
      R"json({"keyframes": [{"position": [-13.670033224352425, 9.118555134117067, 16.669685317344978])json"
      R"json(}, {"position": [-12.994675646690252, -12.638702027328108, 5.155280269831671]}, {"positi)json"
      R"json(on": [14.38009574385734, 9.558247306239235, -1.6893128686125216]}, {"position": [-15.579)json"
      R"json(520247443934, 4.564928751196934, -1.7776322450689719]}, {"position": [12.151045261715083)json"
      R"json(, 2.8761471423811393, 9.359370513144071], "time_min": 44.39646994201614, "time_max": 44.)json"
      R"json(396469943016136}], "timing": {"max_speed": 8.753788136511178, "max_accel": 1.78638732939)json"
      R"json(42103, "mode": "fastest", "max_lateral_accel": 0.3179070525531886}})json";
  ;
  const Result<Document> doc = read_document(json, "budget.json");
  ASSERT_TRUE(doc.ok());
  const Result<Plan> plan = build_plan(doc.value());
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  const TimingReport& report = plan.value().timing_report();
  const double nodes = report.grid_cells + 1.0;  // The solve's grid has at least these nodes.
  EXPECT_GT(report.iterations, 0);
  EXPECT_LE(report.iterations * nodes * nodes * nodes, 1.5e10);
  const Timeline& tl = plan.value().timeline();
  const Keyframe& key = doc.value().keyframes[4];
  const double s = plan.value().keyframe_s()[4], slack = 1e-12 * tl.duration();
  EXPECT_LE(tl.distance_at(*key.time_min - slack), s);
  EXPECT_GE(tl.distance_at(*key.time_max + slack), s);
  expect_within_limits(tl, plan.value().trajectory().map(), plan.value().timing(), 20000);
}

// Windows on every key of a long path: refused up front (the waiting start's work is windows
// times cells), at the first windowed key, not left to run.
TEST(TimingLimits, TooManyWindowsForTheGridAreRefusedUpFront) {
  std::vector<Vec3> points;
  for (int k = 0; k < 500; ++k) points.emplace_back(10.0 * k, 8.0 * (k % 2), 3.0 * (k % 3));
  const auto map = keyed_map(points);
  const std::vector<double> S = joins(*map);
  TimingOptions o;
  o.max_speed = 20.0;
  o.max_accel = 5.0;
  o.max_lateral_accel = 8.0;
  o.mode = TimingOptions::Mode::kFastest;
  std::vector<KeyTiming> keys(S.size());
  for (size_t k = 1; k < keys.size(); ++k) keys[k].time_min = 1000.0 + k;
  TimingReport report;
  const Result<Timeline> tl = build_timeline(*map, S, {}, o, keys, &report);
  ASSERT_GT(double(report.grid_cells) * double(S.size() - 1), 2e7);
  ASSERT_FALSE(tl.ok());
  EXPECT_EQ(tl.error().code, ErrorCode::kLimitExceeded);
  EXPECT_EQ(tl.error().location.to_string(), "key 1 time_min");
}

TimingOptions fastest_from_limits(TimingOptions o) {
  o.mode = TimingOptions::Mode::kFastest;
  return o;
}

TEST(TimingLimits, BadRequestsGetOneClearErrorEach) {
  const auto map = tight_turn();
  const std::vector<double> S = joins(*map);
  TimingOptions o;
  o.max_speed = 5.0;
  o.max_lateral_accel = 1.0;
  std::vector<KeyTiming> keys(S.size());
  keys[2].time_min = 5.0;
  keys[2].time_max = 4.0;
  const auto where = [&](const TimingOptions& opt, const std::vector<double>& T,
                         const std::vector<KeyTiming>& k) {
    const Result<Timeline> r = build_timeline(*map, S, T, opt, k);
    return r.ok() ? std::string("ok") : r.error().location.to_string();
  };
  EXPECT_EQ(where(o, {}, keys), "key 2 time_min");
  keys[2].time_max.reset();
  EXPECT_EQ(where(o, {0, 1, 2, 3, 4, 5}, keys), "key 2 time_min");  // Windows with key times.
  TimingOptions dur = o;
  dur.duration = 10.0;
  dur.max_speed.reset();
  EXPECT_EQ(where(dur, {}, {}), "option timing.duration");
  TimingOptions none;
  none.max_lateral_accel = 1.0;
  EXPECT_EQ(where(none, {}, {}), "option timing");
  TimingOptions fastest = o;
  fastest.mode = TimingOptions::Mode::kFastest;
  fastest.speed = 2.0;
  EXPECT_EQ(where(fastest, {}, {}), "option timing.speed");
  TimingOptions jerk_keyed;
  jerk_keyed.max_jerk = 1.0;
  EXPECT_EQ(where(jerk_keyed, {0, 10, 20, 30, 40, 50}, {}), "option timing.max_jerk");
  // The motion starts at the first key at 0 s: a time_min there is refused in every mode, not
  // sent to mode fastest, which refused it citing other windows (a red team's).
  std::vector<KeyTiming> first(S.size());
  first[0].time_min = 5.0;
  EXPECT_EQ(where(o, {}, first), "key 0 time_min");
  EXPECT_EQ(where(fastest_from_limits(o), {}, first), "key 0 time_min");
  first[0].time_min = 0.0;  // Met: the motion starts there at 0.
  EXPECT_EQ(where(o, {}, first), "ok");
}

TEST(TimingLimits, PlanReportsEveryKeyTimeAndSamplesCarryTheLimits) {
  Document doc;
  for (const Vec3& p : {Vec3(0, 0, 0), Vec3(30, 0, 0), Vec3(31, 1, 0), Vec3(31, 31, 0)}) {
    doc.keyframes.emplace_back();
    doc.keyframes.back().position = p;
  }
  doc.kind = DocumentKind::kKeyframes;
  doc.timed = true;
  doc.timing.max_speed = 8.0;
  doc.timing.max_accel = 3.0;
  doc.timing.max_lateral_accel = 2.0;
  doc.timing.max_jerk = 4.0;
  doc.keyframes[1].max_speed = 3.0;
  const Plan plan = build_plan(doc).value();
  ASSERT_EQ(plan.keyframe_time().size(), 4u);
  for (size_t k = 0; k < 4; ++k)
    EXPECT_NEAR(plan.keyframe_time()[k], plan.timeline().time_at_distance(plan.keyframe_s()[k]),
                1e-9);
  SamplingOptions sampling;
  sampling.mode = SamplingOptions::Mode::kTime;
  sampling.fps = 100.0;
  const Samples samples = sample_plan(plan, sampling, 1 << 20).value();
  ASSERT_EQ(samples.lateral_accel.size(), samples.size());
  ASSERT_EQ(samples.jerk.size(), samples.size());
  for (size_t k = 0; k < samples.size(); ++k) {
    EXPECT_NEAR(samples.lateral_accel[k],
                samples.speed[k] * samples.speed[k] * samples.curvature[k], 1e-12);
    EXPECT_LE(samples.lateral_accel[k], 2.0 * (1 + 1e-6));
    EXPECT_LE(std::abs(samples.jerk[k]), 4.0 * (1 + 1e-9));
  }
}

// What a user sees: one line, at the JSON pointer of the field that is wrong.
std::string plan_error(const std::string& json) {
  Result<Document> doc = read_document(json, "test.json");
  if (!doc) return doc.error().where + ": " + doc.error().message;
  Result<Plan> plan = build_plan(doc.value());
  if (plan) return "ok";
  const Error e = locate(plan.error(), doc.value());
  return e.where + ": " + e.message;
}

TEST(TimingLimits, BadDocumentsNameThePointer) {
  const std::string keys =
      R"("keyframes": [[0, 0, 0], {"position": [20, 0, 0], "time_min": 5, "time_max": 4}, )"
      R"([50, 0, 0]])";
  EXPECT_EQ(plan_error("{" + keys + R"(, "timing": {"max_speed": 5}})"),
            "/keyframes/1/time_min: expected at most time_max (4), got 5");
  EXPECT_EQ(plan_error(R"({"keyframes": [{"position": [0, 0, 0], "time": 0},
      {"position": [20, 0, 0], "time": 4, "time_max": 9}, {"position": [50, 0, 0], "time": 8}],
      "timing": {"max_accel": 10}})"),
            "/keyframes/1/time_max: a window needs timing from limits; this key has a time");
  EXPECT_EQ(plan_error(R"({"keyframes": [[0, 0, 0], [20, 0, 0], [50, 5, 0]],
      "timing": {"duration": 20, "max_lateral_accel": 1}})"),
            "/timing/duration: not supported with max_lateral_accel or a key's max_speed (give "
            "\"speed\" or \"max_speed\")");
  EXPECT_EQ(plan_error(R"({"keyframes": [[0, 0, 0], [20, 0, 0], [50, 5, 0]],
      "timing": {"speed": 2, "mode": "fastest"}})"),
            "/timing/speed: mode \"fastest\" needs timing from limits alone, not timing.speed");
  EXPECT_EQ(plan_error(R"({"keyframes": [{"position": [0, 0, 0], "time": 0},
      {"position": [20, 0, 0], "time": 4}], "timing": {"max_jerk": 1}})"),
            "/timing/max_jerk: not supported with keyframe times (their interpolation steps the "
            "acceleration at each key)");
}

TEST(TimingLimits, SteffenSlopesAreSteffens) {
  // Steffen (1990) eq. 11: (sign d0 + sign d1)·min(|d0|, |d1|, |p|/2).
  EXPECT_DOUBLE_EQ(detail::steffen_slope(1, 1, 1, 3), 2.0);   // p = 2: 2·min(1, 3, 1).
  EXPECT_DOUBLE_EQ(detail::steffen_slope(1, 1, 2, 2), 2.0);   // A line keeps its slope.
  EXPECT_DOUBLE_EQ(detail::steffen_slope(1, 3, 1, 4), 1.75);  // p = 7/4: 2·min(1, 4, 7/8).
  EXPECT_DOUBLE_EQ(detail::steffen_slope(1, 1, -1, -3), -2.0);
  EXPECT_DOUBLE_EQ(detail::steffen_slope(1, 1, 1, -1), 0.0);  // An extremum is flat.
  EXPECT_DOUBLE_EQ(detail::steffen_slope(2, 1, 0.0, 5.0), 0.0);
}

// The plan of a JSON document (which must build).
Plan plan_of(const std::string& json) {
  const Result<Document> doc = read_document(json, "test.json");
  EXPECT_TRUE(doc.ok()) << doc.error().to_string();
  Result<Plan> plan = build_plan(doc.value());
  EXPECT_TRUE(plan.ok()) << plan.error().to_string();
  return std::move(plan).value();
}

// A corner (a hairpin between equal neighbours, tangent_in ≠ tangent_out, segments meeting at an
// angle) passed at speed turns the velocity in no time. Under an acceleration limit the motion
// stops there: a hairpin of 10 and back at max_accel 2, max_speed 5 is two rest-to-rest
// triangles of 2·sqrt(10/2) s each (the top speed sqrt(2·2·5) < 5); it went through at 5.
TEST(TimingLimits, ACornerUnderAnAccelerationLimitIsPassedAtRest) {
  const double triangles = 4.0 * std::sqrt(5.0);
  for (const std::string body :
       {R"("keyframes": [[0, 0, 0], [10, 0, 0], [0, 0, 0]])",
        R"("keyframes": [[0, 0, 0], {"position": [10, 0, 0], "tangent_in": [10, 0, 0],
           "tangent_out": [0, 10, 0]}, [10, 10, 0]])",
        R"("segments": [[[0, 0, 0], [10, 0, 0]], [[10, 0, 0], [10, 10, 0]]])"}) {
    for (const std::string limits : {R"("max_speed": 5, "max_accel": 2)",
                                     R"("max_speed": 5, "max_accel": 2, "mode": "fastest")",
                                     R"("max_speed": 5, "max_accel": 2, "max_lateral_accel": 1)"}) {
      const Plan plan = plan_of("{" + body + R"(, "timing": {)" + limits + "}}");
      const Timeline& tl = plan.timeline();
      const double s1 = plan.keyframe_s()[1];
      EXPECT_NEAR(s1, 10.0, 1e-9);
      EXPECT_LE(tl.speed_at(tl.time_at_distance(s1)), 5e-9 * (1 + 1e-9)) << body << limits;
      EXPECT_NEAR(tl.duration(), triangles, 1e-6) << body << limits;
      expect_within_limits(tl, plan.trajectory().map(), plan.timing(), 20000);
    }
    // Under a jerk limit the motion dwells at the corner (a window each side, as at a key's
    // max_speed) and passes it at 1e-9 of its bound.
    const Plan jerk =
        plan_of("{" + body + R"(, "timing": {"max_speed": 5, "max_accel": 2, "max_jerk": 3}})");
    const Timeline& tl = jerk.timeline();
    EXPECT_LE(tl.speed_at(tl.time_at_distance(jerk.keyframe_s()[1])), 5e-9 * (1 + 1e-9)) << body;
    expect_within_limits(tl, jerk.trajectory().map(), jerk.timing(), 20000);
  }
  // A smooth join is no corner: the same limits on a straight of 20 give one trapezoid,
  // 20/5 + 5/2 s.
  const Plan straight = plan_of(R"({"keyframes": [[0, 0, 0], [10, 0, 0], [20, 0, 0]],
                  "timing": {"max_speed": 5, "max_accel": 2}})");
  EXPECT_NEAR(straight.timeline().duration(), 6.5, 1e-9);
  // Key times cannot stop at a corner: an error at the key, naming the angle.
  const Result<Document> keyed = read_document(
      R"({"keyframes": [{"position": [0, 0, 0], "time": 0}, {"position": [10, 0, 0], "time": 4},
          {"position": [0, 0, 0], "time": 8}], "timing": {"max_accel": 20}})",
      "keyed.json");
  ASSERT_TRUE(keyed.ok());
  const Result<Plan> refused = build_plan(keyed.value());
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().location.to_string(), "key 1 time");
  EXPECT_NE(refused.error().message.find("corner of 180 degrees"), std::string::npos)
      << refused.error().message;
}

// The lateral limit holds between the grid's curvature samples: each cell is capped by an upper
// bound of the curvature over it (Bernstein hulls of B' and B' × B''), halved further near a
// cusp. On these single cubics (one a near-cusp, one from a closed Kochanek–Bartels loop) the
// sampled grid missed the peak and the lateral acceleration reached 79, 5.7e8 and 12 times the
// limit. Checked here on 10^6 points a segment in u, the curvature from the path itself.
TEST(TimingLimits, TheLateralLimitHoldsAtNarrowCurvaturePeaks) {
  for (const std::string json :
       {R"({"segments": [[[0, 0, 0], [10, 10, 0], [0, 11, 0], [10, 0, 0]]],
            "timing": {"max_speed": 5, "max_accel": 100, "max_lateral_accel": 1}})",
        R"({"segments": [[[0, 0, 0], [10, 10, 0], [0, 10.03, 0], [10, 0, 0]]],
            "timing": {"max_speed": 5, "max_accel": 100, "max_lateral_accel": 1}})",
        R"({"keyframes": [[2.2891233023292017, -0.4484305608543302, 5.356271760051694],
            [-7.350371090132302, 2.2024858439390655, 1.6419957461453087],
            [8.65586472130326, -0.17658154552582062, 7.6308146218347055],
            [-8.113991465689203, 7.004487039673851, 7.556436273947266],
            [4.940350818642827, -3.605633966989588, -3.868082049392352]], "closed": true,
            "tangents": {"strategy": "kochanek-bartels"},
            "timing": {"max_speed": 0.9318852686809549, "max_accel": 5.8516308070925405,
                       "max_lateral_accel": 6.465677320329763}})"}) {
    const Plan plan = plan_of(json);
    const ArcLengthMap& map = plan.trajectory().map();
    const Timeline& tl = plan.timeline();
    const double limit = *plan.timing().max_lateral_accel;
    double worst = 0.0;
    const int n = map.path().segment_count(), per = 1000000 / n;
    for (int k = 0; k <= n * per; ++k) {
      const double u = static_cast<double>(k) / per;
      const double v = tl.speed_at(tl.time_at_distance(map.distance_at(u)));
      worst = std::max(worst, v * v * map.path().curvature(u));
    }
    EXPECT_LE(worst, limit * (1 + 1e-6)) << json;
    // And at the top of each curvature peak the points bracket (ternary search on the path's
    // curvature in u): the peak at 10.03 is 3·10⁻¹¹ units wide, narrower than the map's accuracy
    // in s, and 10⁶ points step over its top.
    const auto lateral_at = [&](double u) {
      const double v = tl.speed_at(tl.time_at_distance(map.distance_at(u)));
      return v * v * map.path().curvature(u);
    };
    double worst_in_time = 0.0;
    for (int k = 1; k < n * per; ++k) {
      const double u = static_cast<double>(k) / per, h = 1.0 / per;
      const Path& path = map.path();
      if (!(path.curvature(u) >= path.curvature(u - h) &&
            path.curvature(u) >= path.curvature(u + h)))
        continue;
      double a = u - h, b = u + h;
      for (int it = 0; it < 200 && b - a > 1e-16; ++it) {
        const double m1 = a + (b - a) / 3, m2 = b - (b - a) / 3;
        (path.curvature(m1) < path.curvature(m2) ? a : b) =
            path.curvature(m1) < path.curvature(m2) ? m1 : m2;
      }
      worst_in_time = std::max(worst_in_time, lateral_at(0.5 * (a + b)));
    }
    EXPECT_LE(worst_in_time, limit * (1 + 1e-6)) << json;  // at the peaks' tops
    EXPECT_GT(worst, 0.5 * limit) << json;  // The limit binds: the bound is not loose.
  }
}

// Two paths 10⁻⁹ units long under extreme limits (a red team's): the motion holds every cap, but
// the clock cannot say where: after 3·10⁶ s in a cell capped at 7·10⁻²¹ (a closed two-key loop,
// at its hairpin) the rest of the loop at speed 10 passes within one tick of 0.5 µs, and ramps of
// 10⁻¹⁴ s at 10⁻⁶ s resolve to 10⁻⁸ of themselves. The caps are checked by distance along the
// path, which resolves them; checked by time both ended in "breaks a limit it was built to hold".
TEST(TimingLimits, LimitsOnPathsOfANanometreAreCheckedByDistanceNotTime) {
  for (const std::string json :
       {R"({"keyframes": [[-5.381911390657803e-10, -1.7199123082642422e-10, 4.6386366101991277e-10],
                          [7.100106188737889e-10, 8.912999871366499e-10, 6.023741965642278e-10]],
            "closed": true, "tangents": {"strategy": "catmull-rom"},
            "timing": {"max_speed": 10, "max_accel": 1e15, "max_lateral_accel": 1,
                       "mode": "fastest"}})",
        R"({"keyframes": [[4.5371506192636305e-10, 1.0745251151938051e-10, -8.820664296498749e-11],
                          [6.720682143417001e-10, 9.272357831014717e-10, 5.06113484196592e-10],
                          [5.528197776650214e-10, 5.121629245265054e-10, -8.458234910779862e-11],
                          [5.528197776650214e-10, 5.121629245265054e-10, -8.458234910779862e-11]],
            "tangents": {"strategy": "bisect-limited"},
            "timing": {"max_speed": 3, "max_accel": 1e6, "max_lateral_accel": 1e-9,
                       "mode": "fastest"}})"}) {
    const Plan plan = plan_of(json);
    expect_within_limits(plan.timeline(), plan.trajectory().map(), plan.timing(), 100000);
    EXPECT_GT(plan.timeline().duration(), 0.0) << json;
  }
}

// Documents a random search found ending in "breaks a limit it was built to hold", each for one
// cause: (1) the jerk-averaged brake into a cell near a cusp overshot it by 11 units in the last
// place of s (the check's resolution was 8); (2) a hairpin under a jerk limit: the averaging's
// rounding left an acceleration of 5·10⁻²⁰ that a piece of 4.6·10¹⁸ s (a cap of 10⁻¹⁸ at the
// hairpin) made 5.6·10¹⁷ units long; (3) cells of speeds near 10⁻¹⁷ joined into one piece as
// if on one line, their slopes within 10⁻¹² of max_accel but not of each other; (4) a ramp within
// rounding of a point next to cells one unit in the last place wide, checked without them.
TEST(TimingLimits, ExtremeLimitsAtCuspsAndHairpinsBuildWithinThem) {
  for (
      const std::string json : {
          R"({"segments": [[[0, 0, 0], [10, 10, 0], [0, 10.000003188054299, 0],
                             [10, 0, 1.5376722257788363e-06]]],
               "timing": {"max_speed": 0.023168420342076237, "max_accel": 0.002463696627293644,
                          "max_lateral_accel": 2.4545262296291926e-08,
                          "max_jerk": 2.885272413293012, "mode": "fastest"}})",
          R"({"keyframes": [[-1.087164540151923, 0.2870720706634749, 1.2369833682952436],
                             [0.4624188261222643, -0.08493438855718208, -0.9481480994115968],
                             [-1.087164540151923, 0.2870720706634749, 1.2369833682952436],
                             [0.9559582860710387, -0.5768206716908455, -0.9872477455437907],
                             [1.1725168154818966, 0.08580987463805421, 0.9683990258355878]],
               "tangents": {"strategy": "kochanek-bartels"},
               "timing": {"max_speed": 0.11253403553915603, "max_lateral_accel": 3.503857480255274e-09,
                          "max_jerk": 22.465601310417146}})",
          R"({"keyframes": [[0.49789699366266177, -4.92694142785836, 1.7463475297927342],
                             [-2.262685256532502, 4.5379682897205385, 22.482549241910576],
                             [0.49789699366266177, -4.92694142785836, 1.7463475297927342],
                             [-3.6488905768450035, -21.640392748032, -12.212229915616728],
                             [3.7566308463823774, 21.33339251014634, 2.4908279229578905]],
               "tangents": {"strategy": "bisect"},
               "timing": {"max_speed": 0.030700431483609982, "max_accel": 0.004405154304799655,
                          "max_lateral_accel": 0.00015313909937481905, "max_jerk": 6.300500875996255}})",
          R"({"keyframes": [[-5.787052167310412e-10, 4.265025731578295e-11, -1.4644267739041847e-09],
                             [-1.741664158067796e-09, 9.339876720971144e-11, -2.4017608933744714e-10],
                             [3.012090109072887e-09, -7.522916263135501e-10, 1.013026180360588e-09],
                             [3.012090109072887e-09, -7.522916263135501e-10, 1.013026180360588e-09]],
               "closed": true, "tangents": {"strategy": "bisect-limited"},
               "timing": {"max_speed": 14.92186006257466, "max_accel": 0.21910581375951615,
                          "max_lateral_accel": 2.716949894870118e-08}})"}) {
    const Plan plan = plan_of(json);
    expect_within_limits(plan.timeline(), plan.trajectory().map(), plan.timing(), 100000);
    EXPECT_LE(plan.timeline().length(), plan.trajectory().map().length() * (1 + 1e-12)) << json;
  }
}

// A red team's documents. (1) A window on a key where the motion stops (a hairpin, a corner)
// in mode fastest: the stop's cap sat below the solve's floor, Ceres took the equal bounds for
// infeasible ones and the solve failed (exit 1). Arriving at rest at 20 s, the way back is the
// rest-to-rest triangle of 2·sqrt(10/2) s.
TEST(TimingLimits, AWindowWhereTheMotionStopsIsMetInModeFastest) {
  for (const std::string key :
       {R"({"position": [10, 0, 0], "time_min": 20, "time_max": 20.1}, [0, 0, 0])",
        R"({"position": [10, 0, 0], "tangent_in": [1, 0, 0], "tangent_out": [0, 1, 0],
            "time_min": 20, "time_max": 20.1}, [10, 10, 0])"}) {
    const Plan plan =
        plan_of(R"({"keyframes": [[0, 0, 0], )" + key +
                R"(], "timing": {"max_speed": 5, "max_accel": 2, "mode": "fastest"}})");
    const double t1 = plan.trajectory().keys()[1].time;
    EXPECT_GE(t1, 20.0 - 1e-9) << key;
    EXPECT_LE(t1, 20.1) << key;
    EXPECT_NEAR(plan.timeline().end_time() - t1, 2.0 * std::sqrt(5.0), 1e-6) << key;
    expect_within_limits(plan.timeline(), plan.trajectory().map(), plan.timing(), 20000);
  }
}

// (2) A repeated key: the stretch between it and its segment's join, a unit in the last place
// long, split into cells of no length capped by a bound at a point (a tiny handle's start), and
// a run of cells joined on slopes that were noise there: the last 10 straight units took 10¹²
// s. Turning 90° there, the motion stops (two rest-to-rest triangles, 4·sqrt(5) s); straight
// on, it slows at most to a stop.
TEST(TimingLimits, ARepeatedKeyNeitherCrawlsNorRunsForever) {
  const std::string limits =
      R"(, "timing": {"max_speed": 5, "max_accel": 2, "max_lateral_accel": 1}})";
  const Plan turn =
      plan_of(R"({"keyframes": [[0, 0, 0], [10, 0, 0], [10, 0, 0], [10, 10, 0]])" + limits);
  EXPECT_NEAR(turn.timeline().duration(), 4.0 * std::sqrt(5.0), 1e-6);
  expect_within_limits(turn.timeline(), turn.trajectory().map(), turn.timing(), 20000);
  const Plan line =
      plan_of(R"({"keyframes": [[0, 0, 0], [10, 0, 0], [10, 0, 0], [20, 0, 0]])" + limits);
  // Straight on, the segments run along their chords: no curvature, no cap at the zero handle
  // (it took 8.68 s while the bound read the cross product's rounding as a tight turn). Along
  // any direction, whose coordinates round off the line, the time is the trapezoid's.
  EXPECT_NEAR(line.timeline().duration(), 20.0 / 5.0 + 5.0 / 2.0, 1e-9);
  const Plan slanted = plan_of(
      R"({"keyframes": [[0.1, 0.2, 0.3], [3.1, 7.2, 1.3], [3.1, 7.2, 1.3], [6.1, 14.2, 2.3]])" +
      limits);
  EXPECT_NEAR(slanted.timeline().duration(), 2.0 * std::sqrt(59.0) / 5.0 + 5.0 / 2.0, 1e-9);
  expect_within_limits(slanted.timeline(), slanted.trajectory().map(), slanted.timing(), 20000);
  // (3) At 10¹² units with a repeated key, rounding kept every bound loose and the halving went
  // on (2 GB after 60 s): at most 4096 cells a stretch between cuts.
  const Plan huge = plan_of(R"({"keyframes": [[0, 0, 0], [0, 0, 0], [1e12, 0, 0], [1e12, 1e12, 0]],
      "tangents": {"strategy": "bisect-limited"},
      "timing": {"max_speed": 1e12, "max_lateral_accel": 1e13}})");
  EXPECT_LE(huge.timing_report().grid_cells, 4096 * 6);
  // (4) A millimetre path with a repeated key under both a lateral and a jerk limit: 2.7·10¹² s
  // (a Catmull–Rom handle of rounding at the repeated key, a hook the erosion spread over the
  // window's reach), then 571 s before the dips in the caps became dwells; 81.5 s under the jerk
  // limit alone, 59.5 s under the lateral one.
  const Plan mm = plan_of(R"({"keyframes": [[-0.001, -0.001, 0], [-0.001, 0.001, 0],
      [0, -0.001, 0.001], [0, -0.001, 0.001], [0.001, 0, 0.001]],
      "timing": {"max_speed": 1e-4, "max_lateral_accel": 1e-4, "max_jerk": 1e-5}})");
  EXPECT_LT(mm.timeline().duration(), 2.0 * 81.5);
  expect_within_limits(mm.timeline(), mm.trajectory().map(), mm.timing(), 20000);
  expect_within_limits(huge.timeline(), huge.trajectory().map(), huge.timing(), 20000);
}

// (4) Under a jerk limit the last 10⁻¹⁵ units take 10⁻⁵ s: the last key's time (and the sample
// at the end) read the first time the distance rounds to the length, 1.5·10⁻⁵ s before the end.
TEST(TimingLimits, TheLastKeyIsReachedWhenTheMotionEnds) {
  const Plan plan = plan_of(R"({"keyframes": [[0, 0, 0], [10, 0, 0]],
      "timing": {"max_speed": 5, "max_accel": 2, "max_jerk": 3}})");
  EXPECT_EQ(plan.trajectory().keys().back().time, plan.timeline().end_time());
  EXPECT_EQ(plan.timeline().time_at_distance(plan.trajectory().map().length()),
            plan.timeline().end_time());
}

// A third red team's documents under max_jerk and max_lateral_accel together, near a repeated
// key or at 10¹² units, where the averaged motion still broke a cap after every attempt: exit 1
// ("please report it"); now refused as a limit of the planner, naming max_jerk, as `validate`
// does (exit 3). Without the jerk limit each builds within its limits.
// A red team's exit 1: the brake to rest at the last key (from 10⁻⁴ at 10⁵ units/s², 5·10⁻¹⁴
// units long) lies within the resolution of s = 10, and the key's max_speed 10⁻⁵ was read at its
// start, the cruise's speed. The motion is the trapezoid, 10/10⁻⁴ + 10⁻⁴/10⁵ s.
TEST(TimingLimits, AKeySpeedAtABrakeShorterThanTheResolutionIsMet) {
  const Plan plan = plan_of(R"({"keyframes": [{"position": [0, 0, 0]},
      {"position": [10, 0, 0], "max_speed": 1e-5}],
      "timing": {"max_speed": 1e-4, "max_accel": 1e5}})");
  EXPECT_NEAR(plan.timeline().duration(), 1e5 + 1e-9, 1e-9 * 1e5);
  expect_within_limits(plan.timeline(), plan.trajectory().map(), plan.timing(), 20000);
}

// A red team's key of max_speed 1.9·10⁻⁸ after a brake at 799 units/s²: within a few units in
// the last place of s the motion is flat for microseconds, and the key's time (the first time s
// rounded to it) read 1.556·10⁻⁶ there, 81 times the cap. A key is reached at its node now.
TEST(TimingLimits, AKeyIsReachedAtTheNodeWhereItsCapHolds) {
  const Plan plan = plan_of(R"({"keyframes": [
      [5.060588286547061, -4.1598853447864155, -6.2479192884647805],
      [5.060586273306743, -4.1598860152916854, -6.247917713411389],
      {"position": [-2.35679934065897, -2.0665580290333434, -11.165828235883561],
       "max_speed": 1.922001823953405e-08},
      [6.919897804798008, -11.890543515764689, -8.480078539106794],
      [6.919897756721307, -11.890543559765439, -8.48007838925941]],
      "tangents": {"strategy": "naive"}, "timing": {"max_speed": 9.37219582644134,
      "max_accel": 798.9340564979657, "max_lateral_accel": 20.93114211110557}})");
  const double t = plan.trajectory().keys()[2].time;
  EXPECT_LE(plan.timeline().speed_at(t), 1.922001823953405e-08 * (1 + 1e-9));
  expect_within_limits(plan.timeline(), plan.trajectory().map(), plan.timing(), 20000);
}

// A segment on a line that turns back (0 → 10 → 0) reverses the velocity with no curvature to
// slow it, and was passed at 0.27: under max_accel 1 it is two rest-to-rest triangles of 5
// units, 4·√5 s; under a jerk limit too it stops there. With key times it is an error.
TEST(TimingLimits, ASegmentThatTurnsBackOnItsLineIsPassedAtRest) {
  const std::string out_and_back = R"({"segments": [[[0, 0, 0], [10, 0, 0], [0, 0, 0]]], )";
  const Plan triangles = plan_of(out_and_back + R"("timing": {"max_speed": 5, "max_accel": 1}})");
  // (The stop is to 10⁻⁹ of the speed bound, as at a corner: 10⁻⁸ s less than at rest.)
  EXPECT_NEAR(triangles.timeline().duration(), 4.0 * std::sqrt(5.0), 1e-7);
  for (const std::string limits : {R"("max_speed": 5, "max_accel": 1, "max_jerk": 1})",
                                   R"("max_speed": 5, "max_lateral_accel": 1, "max_jerk": 1})"}) {
    const Plan plan = plan_of(out_and_back + R"("timing": {)" + limits + "}");
    const Timeline& tl = plan.timeline();
    const double at = tl.time_at_distance(5.0);
    EXPECT_LE(tl.speed_at(at), 1e-8 * 5) << limits;
    expect_within_limits(tl, plan.trajectory().map(), plan.timing(), 20000);
  }
  // At 10¹², where the side step of 10⁻³ is rounding, the same.
  const Plan far = plan_of(
      R"({"segments": [[[1e12, 0, 0], [1000000000010, 0.001, 0], [1e12, 0, 0]]],
          "timing": {"max_speed": 5, "max_accel": 1, "max_lateral_accel": 1, "max_jerk": 1}})");
  EXPECT_LE(far.timeline().speed_at(far.timeline().time_at_distance(far.timeline().length() / 2)),
            1e-8 * 5);
  // Keys whose tangents make their segment run out and back along the x axis (steps 10, −19,
  // 10), timed: the times cannot stop there, an error at the second key's time.
  const Result<Document> keyed = read_document(
      R"({"keyframes": [{"position": [0, 0, 0], "time": 0, "tangent_out": [30, 0, 0]},
                        {"position": [1, 0, 0], "time": 4, "tangent_in": [30, 0, 0]}],
          "timing": {"max_accel": 100}})",
      "test.json");
  ASSERT_TRUE(keyed.ok()) << keyed.error().to_string();
  const Result<Plan> refused = build_plan(keyed.value());
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(locate(refused.error(), keyed.value()).where, "/keyframes/1/time");
  EXPECT_NE(refused.error().message.find("turns back on itself"), std::string::npos);
}

// A document under both max_jerk and max_lateral_accel builds within every limit (checked on
// `samples` times too) and takes at most `factor` times the slower motion under one of the two
// alone (a different build: the lateral caps without averaging, or the jerk-limited ramps
// without caps).
void expect_both_limits_within(const std::string& json, double factor, int samples) {
  const Result<Document> doc = read_document(json, "test.json");
  ASSERT_TRUE(doc.ok()) << doc.error().to_string();
  const Result<Plan> plan = build_plan(doc.value());
  ASSERT_TRUE(plan.ok()) << plan.error().to_string() << "\n" << json;
  expect_within_limits(plan.value().timeline(), plan.value().trajectory().map(),
                       plan.value().timing(), samples);
  double slower = 0.0;
  for (bool jerk : {false, true}) {
    Document one = doc.value();
    (jerk ? one.timing.max_lateral_accel : one.timing.max_jerk).reset();
    const Result<Plan> alone = build_plan(one);
    ASSERT_TRUE(alone.ok()) << alone.error().to_string();
    slower = std::max(slower, alone.value().timeline().duration());
  }
  EXPECT_LE(plan.value().timeline().duration(), factor * slower) << json;
}

// Red teams' documents under max_jerk with max_lateral_accel, where the caps dip far below what
// the motion around them reaches within a jerk window: a near-cusp (its curvature is 1.7·10¹⁷ in
// a cell of 10⁻¹⁰ units), near-repeated keys, a near-zero handle at a closed loop's first key,
// coordinates of 10¹² and of 10⁻⁹. Eroding every cap within the window's reach to such a dip
// crawled for up to 5.9·10⁹ s; three were refused (exit 3). Each now builds within every limit
// and takes at most 5 times as long as the slower motion under one of the two limits alone (a
// different build: the lateral caps without averaging, or the jerk-limited ramps without caps).
TEST(TimingLimits, DipsInTheLateralCapsUnderAJerkLimitAreDwellsNotCrawls) {
  for (const std::string json :
       {R"({"segments": [[[0, 0, 0], [10, 10, 0], [0, 10.001, 0], [10, 0, 0]]],
            "timing": {"max_speed": 5, "max_lateral_accel": 1, "max_jerk": 3}})",
        R"({"keyframes": [[-0.7644, 0.62575, 0.42947], [-0.7644, 0.62575, 0.4294699],
            [0.7, 0.5, 0.7]], "tangents": {"strategy": "catmull-rom"}, "closed": true,
            "timing": {"max_speed": 9, "max_lateral_accel": 0.7, "max_jerk": 4}})",
        R"({"keyframes": [[0.5103, 0.66849, 0.03952], [0.5103, 0.6685, 0.03952],
            [-0.03, 0.5, -0.9]], "tangents": {"strategy": "bisect-limited"},
            "timing": {"max_speed": 3, "max_lateral_accel": 0.02, "max_jerk": 0.05}})",
        R"({"keyframes": [[0.8, 0.03, 0.9], [0.3241, -0.3022657, -0.140011],
            [0.3241, -0.3022659, -0.14001]], "tangents": {"strategy": "kochanek-bartels"},
            "closed": true, "timing": {"max_speed": 30, "max_accel": 0.005,
            "max_lateral_accel": 0.01, "max_jerk": 40}})",
        R"({"keyframes": [[8e11, -8e11, -1e11], [-8e9, 7e11, -1.078e11],
            [-8e9, 6.531192e11, -1.07829269e11], [-8e9, 6.5312e11, -107828741437.09668]],
            "tangents": {"strategy": "bisect"}, "timing": {"max_speed": 1e13,
            "max_accel": 2e11, "max_lateral_accel": 7e9, "max_jerk": 6e14}})",
        R"({"keyframes": [[9.01085e-10, 3.1735e-10, -3.28623636e-10],
            [9.01085e-10, 3.1735e-10, -3.286236359653623e-10], [3e-10, -5e-10, -4e-10]],
            "tangents": {"strategy": "catmull-rom"}, "timing": {"max_speed": 1e-08,
            "max_accel": 1e-09, "max_lateral_accel": 1e-09, "max_jerk": 2e-06}})"}) {
    expect_both_limits_within(json, 5.0, 100000);
  }
}

// Without max_accel the motion under a jerk limit was planned within sqrt(max_speed·max_jerk),
// whatever the path: for a bound of 10⁴ on 30 units, an acceleration of 100 averaged over
// windows of 200 s (123.5 s where either limit alone takes 10 s), and a loop of 10⁻⁹ units under
// a bound of 10¹⁵ took 10¹² s. The planning speed is now at most the fastest a jerk-limited
// motion gets on the whole path, (J·L²/4)^(1/3); each takes at most 3 times the slower motion
// under one of the two limits alone.
TEST(TimingLimits, AnUnreachableSpeedBoundDoesNotStretchTheJerkWindow) {
  for (const std::string json :
       {R"({"keyframes": [[0, 0, 0], [10, 0, 0], [10, 10, 0], [0, 10, 1]],
            "timing": {"max_speed": 1e4, "max_jerk": 1, "max_lateral_accel": 1}})",
        R"({"keyframes": [[0, 0, 0], [1e-09, 0, 0], [1e-09, 1e-09, 0]], "closed": true,
            "tangents": "catmull-rom", "timing": {"max_speed": 1e15, "max_accel": 1e15,
            "max_lateral_accel": 1, "max_jerk": 1e-09}})"}) {
    expect_both_limits_within(json, 3.0, 20000);
  }
}

// The natural spline at a repeated key: its derivative there came out as 10⁻¹³ of the chords
// in a direction of rounding, a hook the lateral caps crawled for 1.5·10⁹ s (and a baked file
// that did not read back). The handles there are zero; at max_speed 5 with no acceleration
// limit the 20 units take 4 s.
TEST(TimingLimits, ANaturalSplineStopsAtARepeatedKeyWithoutAHook) {
  const Plan plan = plan_of(R"({"keyframes": [[0, 0, 0], [10, 0, 0], [10, 0, 0], [10, 10, 0]],
      "tangents": {"strategy": "natural"}, "timing": {"max_speed": 5, "max_lateral_accel": 1}})");
  const Path& path = plan.trajectory().path();
  EXPECT_EQ(path.segment(0).control_points()[2], Vec3(10, 0, 0));
  EXPECT_EQ(path.segment(2).control_points()[1], Vec3(10, 0, 0));
  EXPECT_NEAR(plan.timeline().duration(), 4.0, 1e-6);
  expect_within_limits(plan.timeline(), plan.trajectory().map(), plan.timing(), 20000);
}

}  // namespace
}  // namespace flightpath

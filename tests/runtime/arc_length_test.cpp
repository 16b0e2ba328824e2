// Arc length: the quadrature against closed forms, and the ArcLengthMap against an independent
// reference (adaptive Gauss–Kronrod 7-15, written here) on hard paths.
#include "flightpath/runtime/arc_length.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "flightpath/build/arc_length_build.hpp"
#include "flightpath/build/tangents.hpp"
#include "test_util.hpp"

namespace flightpath {
namespace {

TEST(ArcLength, StraightSegmentWithUnevenHandlesHasItsChordLength) {
  // Seed example 5's first segment: a straight line with handles at 1/4 and 3/4.
  const Path p({BezierCurve({Vec3(0, 0, 1), Vec3(0.25, 0, 1), Vec3(0.75, 0, 1), Vec3(1, 0, 1)})});
  EXPECT_NEAR(segment_arc_length(p, 0), 1.0, 1e-15);
}

TEST(ArcLength, QuadraticAgainstItsClosedForm) {
  // B(u) = (2u - 1, (2u - 1)²) is y = x² for x ∈ [-1, 1]; its length is √5 + asinh(2)/2.
  const BezierCurve c({Vec3(-1, 1, 0), Vec3(0, -1, 0), Vec3(1, 1, 0)});
  const double exact = std::sqrt(5.0) + std::asinh(2.0) / 2.0;
  EXPECT_NEAR(curve_arc_length(c), exact, 1e-14 * exact);
  const Path p({c});
  EXPECT_NEAR(segment_arc_length(p, 0), exact, 1e-14 * exact);
  EXPECT_NEAR(segment_arc_length(p, 0, 0.0, 0.5), exact / 2, 1e-14 * exact);
}

TEST(ArcLength, CuspSegmentAgainstClosedForm) {
  // x = 0, 1, 1, 0: x(u) = 3u(1 - u) goes out to 3/4 and back; the length is 1.5.
  const Path p({BezierCurve({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 0)})});
  EXPECT_NEAR(segment_arc_length(p, 0), 1.5, 1e-13);
}

// ---- independent reference: adaptive Gauss–Kronrod (7-point Gauss, 15-point Kronrod) ----

constexpr double kXgk[8] = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
constexpr double kWgk[8] = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr double kWg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                           0.381830050505118944950369775488975,
                           0.417959183673469387755102040816327};

template <class F>
double gauss_kronrod(const F& f, double a, double b, double tol, int depth = 0) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  const double fc = f(c);
  double kronrod = kWgk[7] * fc, gauss = kWg[3] * fc;
  for (int j = 0; j < 7; ++j) {
    const double x = h * kXgk[j];
    const double fsum = f(c - x) + f(c + x);
    kronrod += kWgk[j] * fsum;
    if (j % 2 == 1) gauss += kWg[j / 2] * fsum;
  }
  kronrod *= h;
  gauss *= h;
  // Rounding makes a purely absolute tolerance unreachable on long pieces; accept a piece at a
  // few ulps of its own value too.
  if (std::abs(kronrod - gauss) <= std::max(tol, 4e-16 * std::abs(kronrod)) || depth > 30)
    return kronrod;
  return gauss_kronrod(f, a, c, tol / 2, depth + 1) + gauss_kronrod(f, c, b, tol / 2, depth + 1);
}

// Reference arc length between global parameters u0 ≤ u1, split at segment boundaries.
double reference_length(const Path& path, double u0, double u1) {
  double total = 0.0;
  const auto speed = [&](double u) { return path.speed(u); };
  for (int i = static_cast<int>(std::floor(u0)); i < path.segment_count() && i < u1; ++i) {
    const double a = std::max(u0, static_cast<double>(i)), b = std::min(u1, i + 1.0);
    if (b > a) total += gauss_kronrod(speed, a, b, 1e-15 * (1 + path.speed(0.5 * (a + b))));
  }
  return total;
}

std::shared_ptr<const Path> keys_path(const std::vector<Vec3>& p,
                                      TangentStrategy s = TangentStrategy::kCatmullRom) {
  std::vector<Keyframe> keys(p.size());
  for (size_t i = 0; i < p.size(); ++i) keys[i].position = p[i];
  TangentOptions o;
  o.strategy = s;
  return std::make_shared<const Path>(build_path(keys, false, o).value());
}

// A random walk through `keys` keyframes, uniform steps in [-1, 1]³, centripetal Catmull–Rom:
// sharp turns everywhere, where the speed nearly stops and t(s) behaves like a square root.
std::shared_ptr<const Path> random_walk(int keys, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<Vec3> p(static_cast<size_t>(keys));
  Vec3 at = Vec3::Zero();
  for (Vec3& x : p) x = at += test::random_points(rng, 1)[0];
  return keys_path(p);
}

struct Case {
  const char* name;
  std::shared_ptr<const Path> path;
};

std::vector<Case> hard_cases() {
  std::mt19937_64 rng(51);
  std::vector<Case> cases;
  cases.push_back({"random catmull-rom", keys_path(test::random_points(rng, 12, 5.0))});
  cases.push_back({"random walk", random_walk(200, 53)});
  // Near-cusp: the speed almost vanishes inside the segment (handles nearly cancel).
  cases.push_back(
      {"near cusp", std::make_shared<const Path>(std::vector<BezierCurve>{BezierCurve(
                        {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1e-7, 0), Vec3(0, 2e-7, 0)})})});
  // Widely unequal segments: 1e-3 next to 1e3.
  cases.push_back({"unequal", keys_path({Vec3(0, 0, 0), Vec3(1e3, 0, 0), Vec3(1e3, 1e-3, 0),
                                         Vec3(1e3, 1e-3, 1e3)})});
  // Zero-length segments: repeated keys.
  cases.push_back({"repeated keys", keys_path({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0),
                                               Vec3(1, 0, 0), Vec3(2, 1, 0)})});
  // A high-degree explicit segment after a cubic.
  auto high = test::random_points(rng, 21, 2.0);
  high.front() = Vec3(3, 0, 0);
  cases.push_back(
      {"degree 20", std::make_shared<const Path>(std::vector<BezierCurve>{
                        BezierCurve({Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(2, -1, 0), Vec3(3, 0, 0)}),
                        BezierCurve(high)})});
  return cases;
}

// Red teams' segments with a near-cusp: the speed dips to 3·10⁻⁴ (of 470) in a V of width
// 1.5·10⁻⁷ in t, which the adaptive Gauss rule over an interval straddling it misjudged: the
// length over [0.5, 0.5625] came out 1.7·10⁻⁵ short, and the arc-length map failed (exit 1).
// The reference: Gauss–Kronrod split at the speed's minimum, found here by ternary search.
TEST(ArcLength, ANearCuspIsMeasuredAcrossItsSpeedDip) {
  const Path kb({BezierCurve({Vec3(0.79279999999999995, -1.7012, 8.4100300000000008),
                              Vec3(-58.737733333333331, -38.836866666666666, -10.153301666666657),
                              Vec3(-118.26826666666666, -75.972533333333331, -28.716633333333313),
                              Vec3(10.446400000000001, 4.3208000000000002, 11.420299999999999)})});
  const auto speed = [&](double u) { return kb.speed(u); };
  double lo = 0.55, hi = 0.57;
  for (int k = 0; k < 200; ++k) {
    const double a = lo + (hi - lo) / 3, b = hi - (hi - lo) / 3;
    (speed(a) < speed(b) ? hi : lo) = speed(a) < speed(b) ? b : a;
  }
  const double dip = 0.5 * (lo + hi);
  ASSERT_LT(speed(dip), 1e-3);
  const double reference =
      gauss_kronrod(speed, 0.5, dip, 1e-14) + gauss_kronrod(speed, dip, 0.5625, 1e-14);
  EXPECT_NEAR(segment_arc_length(kb, 0, 0.5, 0.5625), reference, 1e-12 * reference);
  const double whole =
      gauss_kronrod(speed, 0.0, dip, 1e-13) + gauss_kronrod(speed, dip, 1.0, 1e-13);
  EXPECT_NEAR(segment_arc_length(kb, 0), whole, 1e-12 * whole);
  const Result<ArcLengthMap> map = build_arc_length_map(std::make_shared<const Path>(kb));
  ASSERT_TRUE(map.ok()) << map.error().message;
  EXPECT_NEAR(map.value().length(), whole, 1e-12 * whole);
  // A cubic folding back to 3.8·10⁻⁸ from its start (a red team's, also at 10⁻⁹ of its size).
  for (const double scale : {1.0, 1e-9}) {
    const Path folded({BezierCurve(
        {Vec3(0, 0, 0), scale * Vec3(6.358598805648357, 6.445385425129867, -0.16987175668740132),
         scale * Vec3(-0.20094721617181374, -0.2036898848194111, 0.005368361434639811),
         scale * Vec3(-9.815336729082802e-09, -3.1249024040236366e-08, 1.7462630177531975e-08)})});
    EXPECT_TRUE(build_arc_length_map(std::make_shared<const Path>(folded)).ok()) << scale;
  }
}

TEST(ArcLengthMap, LengthMatchesGaussKronrodTo1e12) {
  for (const Case& c : hard_cases()) {
    ArcLengthReport report;
    const Result<ArcLengthMap> map = build_arc_length_map(c.path, {}, &report);
    ASSERT_TRUE(map.ok()) << c.name;
    const double ref = reference_length(*c.path, 0.0, c.path->u_max());
    EXPECT_NEAR(map.value().length(), ref, 1e-12 * ref) << c.name;
    EXPECT_LE(report.max_relative_error, 1e-12) << c.name;
    EXPECT_GT(report.nodes_solved, 0) << c.name;
  }
}

TEST(ArcLengthMap, EqualArcLengthSamplesAreEquallySpacedTo1e10) {
  for (const Case& c : hard_cases()) {
    const ArcLengthMap map = build_arc_length_map(c.path).value();
    const double L = map.length();
    const int n = 501;
    std::vector<double> u(n);
    map.uniform_parameters(u);
    EXPECT_EQ(u.front(), 0.0);
    EXPECT_EQ(u.back(), c.path->u_max());
    double worst_gap = 0.0, worst_s = 0.0, s = 0.0;
    for (int k = 1; k < n; ++k) {
      ASSERT_GE(u[k], u[k - 1]) << c.name;  // Monotone.
      const double gap = reference_length(*c.path, u[k - 1], u[k]);
      s += gap;
      worst_gap = std::max(worst_gap, std::abs(gap - L / (n - 1)));
      worst_s = std::max(worst_s, std::abs(s - L * k / (n - 1)));
    }
    EXPECT_LE(worst_gap, 1e-10 * L) << c.name;
    EXPECT_LE(worst_s, 1e-10 * L) << c.name;
  }
}

TEST(ArcLengthMap, DistanceAndParameterAreInverse) {
  for (const Case& c : hard_cases()) {
    const ArcLengthMap map = build_arc_length_map(c.path).value();
    const double L = map.length();
    for (int k = 0; k <= 200; ++k) {
      const double s = L * k / 200;
      EXPECT_NEAR(map.distance_at(map.parameter_at(s)), s, 1e-10 * L) << c.name << " " << s;
      const double u = c.path->u_max() * k / 200;
      EXPECT_NEAR(map.distance_at(u), reference_length(*c.path, 0.0, u), 1e-10 * L) << c.name;
    }
    EXPECT_EQ(map.parameter_at(-1.0), 0.0);
    EXPECT_EQ(map.parameter_at(2 * L), c.path->u_max());
    EXPECT_EQ(map.parameter_at(std::nan("")), 0.0);
  }
}

TEST(ArcLengthMap, BatchQueriesEqualSingleQueriesInAnyOrder) {
  const ArcLengthMap map = build_arc_length_map(hard_cases()[0].path).value();
  std::mt19937_64 rng(52);
  std::uniform_real_distribution<double> d(-1.0, map.length() + 1.0);
  std::vector<double> s(3000);
  for (double& x : s) x = d(rng);
  std::sort(s.begin(), s.begin() + 1500);  // Half sorted, half random.
  std::vector<double> u(s.size());
  map.parameters_at(s, u);
  for (size_t k = 0; k < s.size(); ++k) EXPECT_EQ(u[k], map.parameter_at(s[k]));
  std::vector<Vec3> pos(101);
  map.uniform_positions(pos);
  for (size_t k = 0; k < pos.size(); ++k)
    EXPECT_LT((pos[k] - map.position_at_distance(map.length() * k / 100)).norm(), 1e-12);
}

TEST(ArcLengthMap, ConcurrentQueriesAgreeWithSerialOnes) {
  const ArcLengthMap map = build_arc_length_map(hard_cases()[0].path).value();
  std::vector<double> s(20000), serial(s.size()), a(s.size()), b(s.size());
  for (size_t k = 0; k < s.size(); ++k) s[k] = map.length() * k / (s.size() - 1);
  map.parameters_at(s, serial);
  std::thread t1([&] { map.parameters_at(s, a); });
  std::thread t2([&] {
    for (size_t k = 0; k < s.size(); ++k) b[k] = map.parameter_at(s[k]);
  });
  t1.join();
  t2.join();
  EXPECT_EQ(a, serial);
  EXPECT_EQ(b, serial);
}

TEST(ArcLengthMap, SameMapBitForBitWhateverTheThreadCount) {
  const auto path = random_walk(700, 54);
  ArcLengthOptions options;
  options.threads = 1;
  ArcLengthReport one;
  const ArcLengthMap reference = build_arc_length_map(path, options, &one).value();
  for (int threads : {2, 3, 7}) {
    options.threads = threads;
    ArcLengthReport report;
    const ArcLengthMap map = build_arc_length_map(path, options, &report).value();
    ASSERT_EQ(map.intervals().size(), reference.intervals().size()) << threads;
    EXPECT_EQ(map.length(), reference.length());
    for (size_t k = 0; k < map.intervals().size(); ++k) {
      const ArcLengthMap::Interval &a = map.intervals()[k], &b = reference.intervals()[k];
      ASSERT_EQ(a.s_start, b.s_start) << threads << " " << k;
      ASSERT_EQ(a.inv_half_width, b.inv_half_width) << threads << " " << k;
      ASSERT_EQ(a.segment, b.segment) << threads << " " << k;
      ASSERT_EQ(a.coefficients, b.coefficients) << threads << " " << k;
    }
    EXPECT_EQ(report.nodes_solved, one.nodes_solved);
    EXPECT_EQ(report.solver_iterations, one.solver_iterations);
  }
}

TEST(ArcLengthMap, RandomWalkSolvesEachNodeOnceFromCloseGuesses) {
  // The work of the hard case, counted: pieces are split before their nodes are solved, so
  // almost every solved node ends in the map (6 interior nodes an interval), and the solver
  // starts from the speed series' forward interpolant, so that most nodes need no iteration.
  ArcLengthReport report;
  const ArcLengthMap map = build_arc_length_map(random_walk(500, 55), {}, &report).value();
  EXPECT_GT(report.intervals, 4 * 499);  // Sharp turns: several intervals a segment.
  EXPECT_GE(report.nodes_solved, 6 * report.intervals);
  EXPECT_LE(report.nodes_solved, 6 * report.intervals * 102 / 100);
  EXPECT_GT(report.solver_iterations, 0);
  EXPECT_LE(report.solver_iterations, report.nodes_solved / 2);
  EXPECT_EQ(report.nodes_polished, 0);
  EXPECT_LE(report.max_relative_error, 1e-12);
  EXPECT_LE(report.refinement_rounds, 2);
  // The achieved error, against the independent reference at every interval's start and
  // middle (in order, so that the reference distance accumulates).
  double worst = 0.0, u_before = 0.0, s_reference = 0.0;
  for (const ArcLengthMap::Interval& iv : map.intervals()) {
    for (double f : {0.0, 0.5}) {
      const double s = iv.s_start + f * 2.0 / iv.inv_half_width, u = map.parameter_at(s);
      s_reference += reference_length(map.path(), u_before, u);
      u_before = u;
      worst = std::max(worst, std::abs(s_reference - s));
    }
  }
  EXPECT_LE(worst, 1e-11 * map.length());
}

TEST(ArcLengthMap, PointPathHasLengthZero) {
  const ArcLengthMap map =
      build_arc_length_map(
          std::make_shared<const Path>(std::vector<BezierCurve>{BezierCurve({Vec3(1, 2, 3)})}))
          .value();
  EXPECT_EQ(map.length(), 0.0);
  EXPECT_EQ(map.position_at_distance(5.0), Vec3(1, 2, 3));
  std::vector<Vec3> pos(3);
  map.uniform_positions(pos);
  for (const Vec3& p : pos) EXPECT_EQ(p, Vec3(1, 2, 3));
}

}  // namespace
}  // namespace flightpath

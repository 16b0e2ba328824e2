// Trajectory: its state at a time is its parts' (timeline, arc-length map, path, frame track)
// composed; batch jobs equal single queries bit for bit and refuse unequal spans; the timeline's
// inverse against an independent bisection; key intervals.
#include "flightpath/runtime/trajectory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "flightpath/build/plan.hpp"
#include "flightpath/io/document.hpp"
#include "flightpath/runtime/simd.hpp"

namespace flightpath {
namespace {

Plan timed_plan() {
  Document doc = read_document(R"({"keyframes": [
      {"position": [0,0,0], "time": 2}, {"position": [10,0,2], "time": 4, "roll": 20},
      {"position": [12,5,6], "time": 7}, {"position": [0,9,3], "time": 9}],
      "frames": {"mode": "up"}})",
                               "t")
                     .value();
  return build_plan(doc).value();
}

TEST(Trajectory, StateAtATimeIsItsPartsComposed) {
  const Plan plan = timed_plan();
  const Trajectory& tr = plan.trajectory();
  EXPECT_EQ(tr.start_time(), 2.0);  // Key times are kept absolute.
  EXPECT_EQ(tr.end_time(), 9.0);
  for (int k = 0; k <= 200; ++k) {
    const double t = 2.0 + 7.0 * k / 200;
    const TrajectoryState st = tr.state_at_time(t);
    const double s = tr.timeline().distance_at(t);
    EXPECT_EQ(st.s, s);
    EXPECT_EQ(st.time, t);
    EXPECT_EQ(st.u, tr.map().parameter_at(s));
    EXPECT_EQ(st.position, tr.path().position(st.u));
    EXPECT_EQ(st.speed, tr.timeline().speed_at(t));
    EXPECT_NEAR(st.lateral_accel, st.speed * st.speed * st.curvature,
                1e-12 * (1 + st.lateral_accel));
    EXPECT_GT((st.orientation * -Vec3::UnitZ()).dot(st.tangent), 1 - 1e-12);
    EXPECT_EQ(tr.position_at_time(t), st.position);
  }
  // Each key is passed at its time.
  const double key_time[] = {2, 4, 7, 9};
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(tr.state_at_time(key_time[i]).s, tr.keys()[i].s, 1e-9 * tr.length());
}

TEST(Trajectory, TimeAtDistanceInvertsTheTimelineLikeABisection) {
  const Plan plan = timed_plan();
  const Timeline& tl = plan.trajectory().timeline();
  for (int k = 0; k <= 500; ++k) {
    const double s = tl.length() * k / 500;
    double a = tl.start_time(), b = tl.end_time();
    for (int it = 0; it < 200; ++it) {  // The earliest time with distance ≥ s.
      const double m = 0.5 * (a + b);
      (tl.distance_at(m) < s ? a : b) = m;
    }
    EXPECT_NEAR(tl.time_at_distance(s), b, 1e-9) << s;
  }
}

TEST(Trajectory, KeyIntervals) {
  const Plan plan = timed_plan();
  const Trajectory& tr = plan.trajectory();
  ASSERT_EQ(tr.keys().size(), 4u);
  EXPECT_EQ(tr.key_interval_at_distance(0.0), 0);
  EXPECT_EQ(tr.key_interval_at_distance(tr.keys()[1].s), 1);
  EXPECT_EQ(tr.key_interval_at_distance(0.5 * (tr.keys()[1].s + tr.keys()[2].s)), 1);
  EXPECT_EQ(tr.key_interval_at_distance(tr.length()), 2);  // The last interval at the end.
  EXPECT_EQ(tr.state_at_distance(tr.keys()[2].s + 1e-6).key_interval, 2);
}

TEST(TrajectorySamplingJob, EqualsSingleQueriesAndValidatesItsSpans) {
  const Plan plan = timed_plan();
  const Trajectory& tr = plan.trajectory();
  std::vector<double> times(301);
  for (size_t k = 0; k < times.size(); ++k) times[k] = 2.0 + 7.0 * k / 300;
  std::vector<Vec3> positions(times.size());
  std::vector<Eigen::Quaterniond> orientations(times.size());
  std::vector<double> speeds(times.size());
  std::vector<TrajectoryState> states(times.size());
  TrajectorySamplingJob job;
  EXPECT_FALSE(job.validate());  // No trajectory.
  job.trajectory = &tr;
  EXPECT_FALSE(job.validate());  // No input.
  job.times = times;
  job.positions = positions;
  job.orientations = orientations;
  job.speeds = speeds;
  job.states = states;
  ASSERT_TRUE(job.validate());
  ASSERT_TRUE(job.run());
  for (size_t k = 0; k < times.size(); ++k) {
    const TrajectoryState one = tr.state_at_time(times[k]);
    EXPECT_EQ(positions[k], one.position);
    EXPECT_EQ(orientations[k].coeffs(), one.orientation.coeffs());
    EXPECT_EQ(speeds[k], one.speed);
    EXPECT_EQ(states[k].s, one.s);
  }
  // Unequal spans are a validation error, not a silent cut; nothing is written.
  TrajectorySamplingJob shorter = job;
  shorter.speeds = Span<double>(speeds.data(), speeds.size() - 1);
  EXPECT_FALSE(shorter.validate());
  positions.assign(positions.size(), Vec3::Zero());
  EXPECT_FALSE(shorter.run());
  EXPECT_EQ(positions[10], Vec3::Zero());
  TrajectorySamplingJob both = job;  // Times and distances at once: ambiguous.
  both.distances = times;
  EXPECT_FALSE(both.validate());
  // Unsorted input gives the same as single queries too.
  std::vector<double> shuffled = {8.0, 2.5, 6.0, 2.0, 9.0, 3.3};
  std::vector<TrajectoryState> out(shuffled.size());
  TrajectorySamplingJob any;
  any.trajectory = &tr;
  any.times = shuffled;
  any.states = out;
  ASSERT_TRUE(any.run());
  for (size_t k = 0; k < shuffled.size(); ++k)
    EXPECT_EQ(out[k].position, tr.state_at_time(shuffled[k]).position);
}

// A timed, framed random walk of 40 keys: about 1300 frame nodes, many blocks of samples.
Plan walk_plan(FrameOptions::Mode mode) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> step(-1.0, 1.0);
  Document doc;
  doc.keyframes.resize(40);
  Vec3 x = Vec3::Zero();
  for (auto& k : doc.keyframes) {
    x += Vec3(step(rng), step(rng), step(rng)) * 3.0;
    k.position = x;
  }
  doc.keyframes[7].roll = 40;
  doc.timed = true;
  doc.timing.speed = 10;
  doc.timing.ease = TimingOptions::Ease::kInOut;
  doc.frames.mode = mode;
  return build_plan(doc).value();
}

// The pose-only job (the blocked fast path) gives single queries' bits: state_at_time and
// pose_at_time alike, for sorted times across many blocks and nodes, and for unsorted, repeated,
// out-of-range and NaN times.
TEST(TrajectorySamplingJob, PoseBatchEqualsSingleQueriesBitForBit) {
  for (auto mode : {FrameOptions::Mode::kUp, FrameOptions::Mode::kBank, FrameOptions::Mode::kRmf,
                    FrameOptions::Mode::kNone}) {
    const Plan plan = walk_plan(mode);
    const Trajectory& tr = plan.trajectory();
    std::vector<double> times(3001);
    for (size_t k = 0; k < times.size(); ++k)
      times[k] = tr.start_time() + tr.duration() * k / (times.size() - 1);
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> any(tr.start_time() - 1, tr.end_time() + 1);
    for (int k = 0; k < 200; ++k) times.push_back(any(rng));
    times.push_back(std::numeric_limits<double>::quiet_NaN());
    times.push_back(times[17]);
    std::vector<Vec3> positions(times.size());
    std::vector<Eigen::Quaterniond> orientations(times.size());
    std::vector<double> speeds(times.size());
    TrajectorySamplingJob job;
    job.trajectory = &tr;
    job.times = times;
    job.positions = positions;
    job.orientations = orientations;
    job.speeds = speeds;
    ASSERT_TRUE(job.run());
    Trajectory::Cursor cursor;
    for (size_t k = 0; k < times.size(); ++k) {
      const TrajectoryState one = tr.state_at_time(times[k]);
      ASSERT_EQ(positions[k], one.position) << k;
      ASSERT_EQ(orientations[k].coeffs(), one.orientation.coeffs()) << k;
      ASSERT_EQ(speeds[k], one.speed) << k;
      Vec3 x;
      Eigen::Quaterniond q;
      double v;
      tr.pose_at_time(times[k], &cursor, &x, &q, &v);
      ASSERT_EQ(x, one.position) << k;
      ASSERT_EQ(q.coeffs(), one.orientation.coeffs()) << k;
      ASSERT_EQ(v, one.speed) << k;
      if (mode != FrameOptions::Mode::kNone) {
        ASSERT_NEAR(q.norm(), 1.0, 1e-15);
        ASSERT_GT((q * -Vec3::UnitZ()).dot(one.tangent), 1 - 1e-15);  // −Z along the tangent.
      }
    }
  }
}

// The batch loops run at every SIMD width the processor has (simd.hpp) and each gives the
// baseline build's bits: the pose job (sorted, unsorted, out-of-range and NaN times; every frame
// mode), the single queries, and the timeline, map and frame-track batch stages.
TEST(TrajectorySamplingJob, EveryWidthGivesTheBaselineBits) {
  struct Output {
    std::vector<Vec3> positions;
    std::vector<Eigen::Quaterniond> orientations, frames;
    std::vector<double> speeds, s, v, u;
    std::vector<TrajectoryState> single;
  };
  const SimdWidth previous = set_simd_width_cap(SimdWidth::kBaseline);
  EXPECT_EQ(simd_width(), SimdWidth::kBaseline);
  for (auto mode : {FrameOptions::Mode::kUp, FrameOptions::Mode::kBank, FrameOptions::Mode::kRmf,
                    FrameOptions::Mode::kNone}) {
    const Plan plan = walk_plan(mode);
    const Trajectory& tr = plan.trajectory();
    std::vector<double> times(20001);
    for (size_t k = 0; k < times.size(); ++k)
      times[k] = tr.start_time() + tr.duration() * k / (times.size() - 1);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> any(tr.start_time() - 1, tr.end_time() + 1);
    for (int k = 0; k < 500; ++k) times.push_back(any(rng));
    times.push_back(std::numeric_limits<double>::quiet_NaN());
    const size_t n = times.size();
    const auto run = [&](SimdWidth width) {
      set_simd_width_cap(width);
      Output o;
      o.positions.resize(n);
      o.orientations.resize(n);
      o.speeds.resize(n);
      TrajectorySamplingJob job;
      job.trajectory = &tr;
      job.times = times;
      job.positions = o.positions;
      job.orientations = o.orientations;
      job.speeds = o.speeds;
      EXPECT_TRUE(job.run());
      for (size_t k = 0; k < n; k += 97) o.single.push_back(tr.state_at_time(times[k]));
      o.s.resize(n);
      o.v.resize(n);
      o.u.resize(n);
      std::size_t piece = 0, interval = 0, node = 0;
      tr.timeline().distances_at(times, &piece, o.s, o.v);
      for (double& x : o.s) x = std::isnan(x) ? 0.0 : x;
      tr.map().parameters_at(o.s, &interval, o.u);
      std::vector<Vec3> t(n);
      for (size_t k = 0; k < n; ++k) t[k] = tr.state_at_distance(o.s[k]).tangent;
      o.frames.resize(n);
      tr.frames().orientations(o.s, o.positions, t, &node, o.frames);
      return o;
    };
    const Output base = run(SimdWidth::kBaseline);
    for (int w = 1; w <= static_cast<int>(simd_width_supported()); ++w) {
      const Output o = run(static_cast<SimdWidth>(w));
      EXPECT_EQ(simd_width(), static_cast<SimdWidth>(w));
      for (size_t k = 0; k < n; ++k) {
        ASSERT_EQ(o.positions[k], base.positions[k]) << w << " " << k;
        ASSERT_EQ(o.orientations[k].coeffs(), base.orientations[k].coeffs()) << w << " " << k;
        ASSERT_EQ(o.speeds[k], base.speeds[k]) << w << " " << k;
        ASSERT_EQ(o.s[k], base.s[k]) << w << " " << k;
        ASSERT_EQ(o.v[k], base.v[k]) << w << " " << k;
        ASSERT_EQ(o.u[k], base.u[k]) << w << " " << k;
        ASSERT_EQ(o.frames[k].coeffs(), base.frames[k].coeffs()) << w << " " << k;
      }
      for (size_t k = 0; k < base.single.size(); ++k) {
        ASSERT_EQ(o.single[k].position, base.single[k].position) << w << " " << k;
        ASSERT_EQ(o.single[k].tangent, base.single[k].tangent) << w << " " << k;
        ASSERT_EQ(o.single[k].orientation.coeffs(), base.single[k].orientation.coeffs())
            << w << " " << k;
        ASSERT_EQ(o.single[k].speed, base.single[k].speed) << w << " " << k;
      }
    }
  }
  set_simd_width_cap(previous);
}

// The frame-node cursor's work per sample is O(1): sorted times search only where they skip more
// than a few nodes (where the grid was refined for a tight turn), so ten times more samples
// search no more often, and at 100 samples a node not at all; sparse sorted times (each many
// nodes past the last) do search, so the count counts.
TEST(TrajectorySamplingJob, SortedPosesStepThroughTheNodesWithoutSearching) {
  const Plan plan = walk_plan(FrameOptions::Mode::kUp);
  const Trajectory& tr = plan.trajectory();
  const std::size_t nodes = tr.frames().nodes().size();
  ASSERT_GT(nodes, 1000u);
  const auto searches = [&](std::size_t n) {
    std::vector<double> times(n);
    for (size_t k = 0; k < n; ++k) times[k] = tr.start_time() + tr.duration() * k / (n - 1);
    std::vector<Vec3> positions(n);
    std::vector<Eigen::Quaterniond> orientations(n);
    Trajectory::Cursor cursor;
    tr.poses_at_times(times, &cursor, positions, orientations, {});
    EXPECT_GE(cursor.node, nodes - 2);  // It walked to the end.
    return cursor.node_searches;
  };
  const std::size_t coarse = searches(10 * nodes);
  EXPECT_LE(coarse, 2u);
  EXPECT_LE(searches(100 * nodes), coarse);
  EXPECT_EQ(searches(100 * nodes), 0u);
  EXPECT_GT(searches(nodes / 20), nodes / 40);
}

// The batch stages the pose job runs give their single queries' bits: the timeline's distances
// and speeds are motion_at's (sorted runs through many pieces, unsorted, out of range, NaN; with
// and without speeds), the map's parameters are parameter_at's (ends, beyond them, NaN), and the
// cursors end where the single queries' do.
TEST(TrajectorySamplingJob, BatchStagesEqualTheirSingleQueries) {
  // Key times on every key of a walk: a timeline of many pieces.
  std::mt19937_64 walk(6);
  std::uniform_real_distribution<double> step(-1.0, 1.0), pause(0.5, 2.0);
  Document doc;
  doc.keyframes.resize(30);
  Vec3 at = Vec3::Zero();
  double time = 1.0;
  for (auto& k : doc.keyframes) {
    at += Vec3(step(walk), step(walk), step(walk)) * 3.0;
    k.position = at;
    k.time = time;
    time += pause(walk);
  }
  doc.timed = true;
  const Plan plan = build_plan(doc).value();
  const Trajectory& tr = plan.trajectory();
  const Timeline& tl = tr.timeline();
  ASSERT_GT(tl.pieces().size(), 10u);
  std::vector<double> times(5001);
  for (size_t k = 0; k < times.size(); ++k)
    times[k] = tr.start_time() + tr.duration() * k / (times.size() - 1);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> any(tr.start_time() - 1, tr.end_time() + 1);
  for (int k = 0; k < 300; ++k) times.push_back(any(rng));
  times.push_back(std::numeric_limits<double>::quiet_NaN());
  times.push_back(tr.end_time());
  times.push_back(tr.start_time());
  std::vector<double> s(times.size()), v(times.size()), s_only(times.size());
  std::size_t piece = 0, piece_only = 0, single = 0;
  tl.distances_at(times, &piece, s, v);
  tl.distances_at(times, &piece_only, s_only, {});
  for (size_t k = 0; k < times.size(); ++k) {
    const Timeline::Motion m = tl.motion_at(times[k], &single);
    ASSERT_EQ(s[k], m.s) << k;
    ASSERT_EQ(v[k], m.speed) << k;
    ASSERT_EQ(s_only[k], m.s) << k;
    if (!std::isnan(times[k])) {
      ASSERT_EQ(s[k], tl.distance_at(times[k])) << k;
      ASSERT_EQ(v[k], tl.speed_at(times[k])) << k;
    }
  }
  EXPECT_EQ(piece, single);
  EXPECT_EQ(piece_only, single);

  const ArcLengthMap& map = tr.map();
  std::vector<double> d(s.begin(), s.end());
  d.push_back(0.0);
  d.push_back(-1.0);
  d.push_back(map.length());
  d.push_back(2 * map.length());
  d.push_back(std::numeric_limits<double>::quiet_NaN());
  std::vector<double> u(d.size());
  std::size_t interval = 0, single_interval = 0;
  map.parameters_at(d, &interval, u);
  for (size_t k = 0; k < d.size(); ++k) {
    ASSERT_EQ(u[k], map.parameter_at(d[k], &single_interval)) << k;
    ASSERT_EQ(u[k], map.parameter_at(d[k])) << k;
  }
  EXPECT_EQ(interval, single_interval);
}

// The located point (segment, t) is the floor's split of u, and the job's positions are the
// Bernstein form's (de Casteljau on the control points, an independent evaluation) to a few
// ulps of the path's size.
TEST(TrajectorySamplingJob, PositionsAgreeWithDeCasteljau) {
  const Plan plan = walk_plan(FrameOptions::Mode::kRmf);
  const Trajectory& tr = plan.trajectory();
  const Path& path = tr.path();
  for (double u : {0.0, 0.25, 1.0, 1.5, 7.0, 7.999999999999999, path.u_max() - 1e-13, path.u_max(),
                   path.u_max() + 3, -2.0}) {
    int segment;
    double t;
    path.locate(u, &segment, &t);
    const double cu = std::clamp(u, 0.0, path.u_max());
    const double f = std::min(std::floor(cu), path.u_max() - 1);
    EXPECT_EQ(segment, static_cast<int>(f)) << u;
    EXPECT_EQ(t, cu - f) << u;
  }
  double scale = 0.0;
  for (int i = 0; i < path.segment_count(); ++i)
    for (const Vec3& p : path.segment(i).control_points()) scale = std::max(scale, p.norm());
  std::vector<double> times(20001);
  for (size_t k = 0; k < times.size(); ++k)
    times[k] = tr.start_time() + tr.duration() * k / (times.size() - 1);
  std::vector<Vec3> positions(times.size());
  std::vector<TrajectoryState> states(times.size());
  TrajectorySamplingJob job;
  job.trajectory = &tr;
  job.times = times;
  job.positions = positions;
  ASSERT_TRUE(job.run());
  job.positions = {};
  job.states = states;
  ASSERT_TRUE(job.run());
  for (size_t k = 0; k < times.size(); ++k) {
    int segment;
    double t;
    path.locate(states[k].u, &segment, &t);
    const Vec3 reference = path.segment(segment).position(t);  // de Casteljau.
    ASSERT_LE((positions[k] - reference).norm(), 2e-15 * scale)
        << k;  // As CubicSegment's own test.
    ASSERT_EQ(positions[k], states[k].position) << k;
  }
}

}  // namespace
}  // namespace flightpath

// The runtime queries never allocate: operator new is replaced with a counting version for this
// test program, and the count must not move while the queries run.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "flightpath/build/arc_length_build.hpp"
#include "flightpath/build/plan.hpp"
#include "flightpath/build/tangents.hpp"
#include "flightpath/runtime/closest_point.hpp"
#include "flightpath/runtime/simd.hpp"
#include "flightpath/runtime/trajectory.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// The replacements pair malloc with free on purpose; GCC cannot see that they match.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace flightpath {
namespace {

TEST(RuntimeAllocations, QueriesDoNotAllocate) {
  std::vector<Keyframe> keys(8);
  for (size_t i = 0; i < keys.size(); ++i)
    keys[i].position = Vec3(std::cos(i * 0.9) * 4, std::sin(i * 1.3) * 3, 0.5 * i);
  auto path = std::make_shared<const Path>(build_path(keys, false, {}).value());
  std::vector<Vec3> high(41);
  for (size_t k = 0; k < high.size(); ++k) high[k] = Vec3(k, std::sin(k), 0);
  const BezierCurve degree40(high);
  const ArcLengthMap map = build_arc_length_map(path).value();
  std::vector<double> s(1000), u(1000);
  for (size_t k = 0; k < s.size(); ++k) s[k] = map.length() * k / 999.0;
  std::vector<Vec3> positions(1000);

  const long before = g_allocations.load();
  double sink = 0.0;
  for (int k = 0; k <= 100; ++k) {
    const double uu = path->u_max() * k / 100.0, ss = map.length() * k / 100.0;
    sink += path->position(uu).x() + path->derivative(uu, 2).y() + path->tangent(uu).z();
    sink += path->curvature(uu) + path->speed(uu);
    sink += map.parameter_at(ss) + map.distance_at(uu) + map.position_at_distance(ss).x();
    sink += map.tangent_at_distance(ss).y() + map.curvature_at_distance(ss);
    sink += segment_arc_length(*path, k % 7, 0.0, 0.5);
    sink += degree40.position(k / 100.0).y() + degree40.derivative(k / 100.0, 3).x();
    sink += closest_point(*path, Vec3(k * 0.1, 1.0, 2.0)).distance;
  }
  map.parameters_at(s, u);
  map.uniform_parameters(u);
  map.uniform_positions(positions);
  path->positions(u, positions);
  const long after = g_allocations.load();
  EXPECT_EQ(after - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
  // Every Trajectory query and its batch job, on a timed, framed, rolled trajectory.
  Document doc;
  doc.keyframes = keys;
  doc.keyframes[3].roll = 30;
  doc.timed = true;
  doc.timing.speed = 3;
  doc.frames.mode = FrameOptions::Mode::kBank;
  const Plan plan = build_plan(doc).value();
  const Trajectory& tr = plan.trajectory();
  std::vector<double> times(1000);
  for (size_t k = 0; k < times.size(); ++k) times[k] = tr.start_time() + tr.duration() * k / 999.0;
  std::vector<Eigen::Quaterniond> orientations(1000);
  std::vector<double> speeds(1000);
  std::vector<TrajectoryState> states(1000);
  TrajectorySamplingJob by_time;
  by_time.trajectory = &tr;
  by_time.times = times;
  by_time.positions = positions;
  by_time.orientations = orientations;
  by_time.speeds = speeds;
  by_time.states = states;
  TrajectorySamplingJob by_distance = by_time;
  by_distance.times = {};
  by_distance.distances = s;
  const long trajectory_before = g_allocations.load();
  for (int k = 0; k <= 100; ++k) {
    const double t = tr.start_time() + tr.duration() * k / 100.0, ss = tr.length() * k / 100.0;
    const TrajectoryState a = tr.state_at_time(t), b = tr.state_at_distance(ss);
    sink += a.position.x() + a.orientation.w() + a.speed + b.curvature + b.key_interval;
    sink += tr.position_at_time(t).y() + tr.orientation_at_time(t).x() +
            tr.orientation_at_distance(ss).y() + tr.distance_at_time(t) +
            tr.key_interval_at_distance(ss);
    sink += tr.timeline().time_at_distance(ss) + tr.timeline().jerk_at(t) +
            tr.frames().twist_at(ss) + tr.frames().up(ss, a.position, a.tangent).z();
  }
  EXPECT_TRUE(by_time.validate() && by_time.run());
  EXPECT_TRUE(by_distance.validate() && by_distance.run());
  TrajectorySamplingJob poses = by_time;  // The pose-only fast path (blocked stages).
  poses.states = {};
  EXPECT_TRUE(poses.validate() && poses.run());
  // At every SIMD width the processor has (the width's choice itself included).
  const SimdWidth widest = set_simd_width_cap(SimdWidth::kBaseline);
  for (int w = 0; w <= static_cast<int>(simd_width_supported()); ++w) {
    set_simd_width_cap(static_cast<SimdWidth>(w));
    sink += static_cast<int>(simd_width());
    EXPECT_TRUE(poses.run());
  }
  set_simd_width_cap(widest);
  Trajectory::Cursor pose_cursor;
  Vec3 pose_position;
  Eigen::Quaterniond pose_orientation;
  double pose_speed;
  tr.pose_at_time(tr.end_time(), &pose_cursor, &pose_position, &pose_orientation, &pose_speed);
  std::size_t node = 0;
  tr.frames().orientations(s, positions, positions, &node, orientations);
  std::size_t piece = 0, interval = 0;
  tr.timeline().distances_at(times, &piece, u, speeds);
  tr.map().parameters_at(s, &interval, u);
  EXPECT_EQ(g_allocations.load() - trajectory_before, 0);
  EXPECT_TRUE(std::isfinite(sink));
  // The camera rig's queries, for each aim source (and the lens channels), allocate nothing.
  std::vector<Plan> rigs;
  for (int source = 0; source < 4; ++source) {
    Document cam = doc;
    cam.camera.given = true;
    cam.camera.focus_auto = true;
    if (source == 0) cam.camera.look_at = Vec3(1, 2, 3);
    if (source == 1)
      for (Keyframe& k : cam.keyframes) k.look_at = k.position + Vec3(0, 0, -5);
    if (source == 2) {
      cam.camera.target.emplace();
      cam.camera.target->keyframes = {keys[0], keys[4]};
    }
    if (source == 3) cam.camera.look_ahead = 0.5;
    cam.keyframes[2].fov = 40;
    cam.keyframes[5].focal_length = 50;
    rigs.push_back(build_plan(cam).value());
  }
  const long camera_before = g_allocations.load();
  for (const Plan& rig : rigs) {
    const Trajectory& ct = rig.trajectory();
    Trajectory::Cursor cursor;
    TrajectoryState st;
    Vec3 position;
    Eigen::Quaterniond q;
    double speed;
    for (int k = 0; k <= 100; ++k) {
      const double t = ct.start_time() + ct.duration() * k / 100.0, ss = ct.length() * k / 100.0;
      const TrajectoryState a = ct.state_at_time(t), b = ct.state_at_distance(ss);
      sink += a.aim.x() + a.fov + a.focus_distance + b.orientation.w() +
              ct.orientation_at_time(t).x() + ct.orientation_at_distance(ss).y();
      ct.fill_state_at_time(t, &cursor, &st);
      ct.pose_at_time(t, &cursor, &position, &q, &speed);
      sink += st.aim.y() + q.z() + ct.camera()->parts().fov.at(t);
    }
    by_time.trajectory = &ct;
    EXPECT_TRUE(by_time.run());
  }
  EXPECT_EQ(g_allocations.load() - camera_before, 0);
  EXPECT_TRUE(std::isfinite(sink));
  // The counter works: building does allocate.
  const long build_before = g_allocations.load();
  (void)build_arc_length_map(path);
  EXPECT_GT(g_allocations.load(), build_before);
}

}  // namespace
}  // namespace flightpath

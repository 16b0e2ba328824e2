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
  EXPECT_EQ(g_allocations.load() - trajectory_before, 0);
  EXPECT_TRUE(std::isfinite(sink));
  // The counter works: building does allocate.
  const long build_before = g_allocations.load();
  (void)build_arc_length_map(path);
  EXPECT_GT(g_allocations.load(), build_before);
}

}  // namespace
}  // namespace flightpath

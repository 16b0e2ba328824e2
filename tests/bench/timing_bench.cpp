// Mode "fastest" with every path limit on (max_speed, max_accel, max_lateral_accel, max_jerk and
// a key speed limit on every 10th key) for random walks of 10^3 and 10^4 keys, no windows: the
// timeline build alone (the arc-length map is built once, outside the loop), with the grid's
// cells, the Ceres and interior-point iterations (the jerk-limited solve, on grids of up to
// 2·10^5 nodes), the motion's duration before the solves and after, and the time split (grid,
// solves, whole build) as counters. And
// windows (time_min 10% after the default motion passes every 5th key) on walks of 8 keys (a
// grid the Ceres solve takes, up to 1000 nodes), 20 and 1000 keys, and on every 500th key of
// 10^4 (over 1000 nodes: met by the waiting start alone).
//   build/tests/bench/timing_bench --benchmark_min_time=1
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <random>

#include "flightpath/build/arc_length_build.hpp"
#include "flightpath/build/tangents.hpp"
#include "flightpath/build/timeline_build.hpp"

namespace {

using flightpath::Vec3;

struct Case {
  std::shared_ptr<const flightpath::ArcLengthMap> map;
  std::vector<double> key_s;
  std::vector<flightpath::KeyTiming> keys;
  flightpath::TimingOptions options;
};

const Case& walk(int n) {
  static std::map<int, Case> cases;
  auto it = cases.find(n);
  if (it != cases.end()) return it->second;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> step(-1.0, 1.0);
  std::vector<flightpath::Keyframe> keys(static_cast<size_t>(n));
  Vec3 x = Vec3::Zero();
  for (auto& k : keys) {
    x += Vec3(step(rng), step(rng), step(rng)) * 10.0;
    k.position = x;
  }
  Case c;
  c.map = std::make_shared<const flightpath::ArcLengthMap>(
      flightpath::build_arc_length_map(
          std::make_shared<const flightpath::Path>(flightpath::build_path(keys, false, {}).value()))
          .value());
  for (int i = 0; i < c.map->path().segment_count(); ++i) c.key_s.push_back(c.map->distance_at(i));
  c.key_s.push_back(c.map->length());
  c.options.max_speed = 20.0;
  c.options.max_accel = 5.0;
  c.options.max_lateral_accel = 8.0;
  c.options.max_jerk = 10.0;
  c.options.mode = flightpath::TimingOptions::Mode::kFastest;
  c.keys.resize(c.key_s.size());
  for (size_t k = 10; k < c.keys.size(); k += 10) c.keys[k].max_speed = 6.0;
  flightpath::TimingOptions plain = c.options;
  plain.mode = flightpath::TimingOptions::Mode::kDefault;
  const auto built = flightpath::build_timeline(*c.map, c.key_s, {}, plain, c.keys);
  if (!built) {
    std::fprintf(stderr, "timing_bench: %s\n", built.error().message.c_str());
    std::exit(1);
  }
  const flightpath::Timeline& fb = built.value();
  (void)fb;
  return cases.emplace(n, std::move(c)).first->second;
}

void BM_FastestTiming(benchmark::State& state) {
  const Case& c = walk(static_cast<int>(state.range(0)));
  flightpath::TimingReport report;
  double duration = 0.0;
  for (auto _ : state) {
    auto tl = flightpath::build_timeline(*c.map, c.key_s, {}, c.options, c.keys, &report);
    if (!tl) state.SkipWithError(tl.error().message.c_str());
    if (tl) duration = tl.value().duration();
    benchmark::DoNotOptimize(tl);
  }
  state.counters["cells"] = report.grid_cells;
  state.counters["ceres_iterations"] = report.iterations;
  state.counters["ip_iterations"] = report.interior_point_iterations;
  state.counters["fb_duration_s"] = report.forward_backward_duration;
  state.counters["duration_s"] = duration;
  state.counters["grid_s"] = report.grid_seconds;
  state.counters["solve_s"] = report.solve_seconds;
  state.counters["build_s"] = report.seconds;
}
BENCHMARK(BM_FastestTiming)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_FastestTimingWindows(benchmark::State& state) {
  Case c = walk(static_cast<int>(state.range(0)));
  flightpath::TimingOptions plain = c.options;
  plain.mode = flightpath::TimingOptions::Mode::kDefault;
  const flightpath::Timeline fb =
      flightpath::build_timeline(*c.map, c.key_s, {}, plain, c.keys).value();
  const size_t every = static_cast<size_t>(state.range(1));
  for (size_t k = every; k < c.keys.size(); k += every)
    c.keys[k].time_min = 1.1 * fb.time_at_distance(c.key_s[k]);
  flightpath::TimingReport report;
  for (auto _ : state) {
    auto tl = flightpath::build_timeline(*c.map, c.key_s, {}, c.options, c.keys, &report);
    if (!tl) state.SkipWithError(tl.error().message.c_str());
    benchmark::DoNotOptimize(tl);
  }
  state.counters["cells"] = report.grid_cells;
  state.counters["ceres_iterations"] = report.iterations;
  state.counters["solve_s"] = report.solve_seconds;
  state.counters["build_s"] = report.seconds;
  state.counters["windows"] = static_cast<double>((c.keys.size() - 1) / every);
}
BENCHMARK(BM_FastestTimingWindows)
    ->Args({8, 5})
    ->Args({20, 5})
    ->Args({1000, 5})
    ->Args({10000, 500})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

// Benchmarks of the runtime queries and of the arc-length build.
//   build/tests/bench/flightpath_bench --benchmark_filter=Sampling
// Ratios within one run are what to compare; the machines are shared and noisy.
#include <benchmark/benchmark.h>

#include <random>

#include "flightpath/build/arc_length_build.hpp"
#include "flightpath/build/tangents.hpp"

namespace {

using flightpath::Vec3;

// A random walk: uniform steps in [-1, 1]³.
std::shared_ptr<const flightpath::Path> random_path(int segments, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> step(-1.0, 1.0);
  std::vector<flightpath::Keyframe> keys(static_cast<size_t>(segments) + 1);
  Vec3 p = Vec3::Zero();
  for (auto& k : keys) {
    p += Vec3(step(rng), step(rng), step(rng));
    k.position = p;
  }
  flightpath::TangentOptions options;  // Centripetal Catmull–Rom.
  return std::make_shared<const flightpath::Path>(
      flightpath::build_path(keys, false, options).value());
}

constexpr int kPoints = 1'000'000;

// Plain evaluation: Horner at 10^6 given parameters (uniform in u).
void BM_Sampling_PlainHornerAtParameters(benchmark::State& state) {
  const auto path = random_path(1000, 1);
  std::vector<double> u(kPoints);
  for (int k = 0; k < kPoints; ++k) u[k] = path->u_max() * k / (kPoints - 1);
  std::vector<Vec3> out(kPoints);
  for (auto _ : state) {
    path->positions(u, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kPoints);
}
BENCHMARK(BM_Sampling_PlainHornerAtParameters)->Unit(benchmark::kMillisecond);

// Constant speed: 10^6 positions equally spaced in arc length.
void BM_Sampling_ConstantSpeed(benchmark::State& state) {
  const auto path = random_path(1000, 1);
  const flightpath::ArcLengthMap map = flightpath::build_arc_length_map(path).value();
  std::vector<Vec3> out(kPoints);
  for (auto _ : state) {
    map.uniform_positions(out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kPoints);
}
BENCHMARK(BM_Sampling_ConstantSpeed)->Unit(benchmark::kMillisecond);

// Random-access lookups s → position (binary search each time).
void BM_Query_PositionAtDistanceRandom(benchmark::State& state) {
  const auto path = random_path(1000, 1);
  const flightpath::ArcLengthMap map = flightpath::build_arc_length_map(path).value();
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> d(0.0, map.length());
  std::vector<double> s(4096);
  for (double& x : s) x = d(rng);
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(map.position_at_distance(s[k++ & 4095]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Query_PositionAtDistanceRandom);

// Building the map: time and bytes per segment, for 10^3, 10^4, 10^5 segments of a random walk
// (sharp turns where the speed nearly stops at the keys: the hard case), on all cores (threads
// 0) and on one; the work counted as nodes solved and solver iterations.
//   build/tests/bench/flightpath_bench --benchmark_filter=Build
void BM_Build_ArcLengthMap(benchmark::State& state) {
  const auto path = random_path(static_cast<int>(state.range(0)), 3);
  flightpath::ArcLengthOptions options;
  options.threads = static_cast<int>(state.range(1));
  flightpath::ArcLengthReport report;
  for (auto _ : state) {
    auto map = flightpath::build_arc_length_map(path, options, &report);
    benchmark::DoNotOptimize(map.ok());
  }
  const double segments = report.segments;
  state.counters["bytes_per_segment"] = static_cast<double>(report.bytes) / segments;
  state.counters["intervals_per_segment"] = report.intervals / segments;
  state.counters["nodes_per_segment"] = report.nodes_solved / segments;
  state.counters["iterations_per_node"] =
      static_cast<double>(report.solver_iterations) / report.nodes_solved;
  state.counters["max_rel_error"] = report.max_relative_error;
  state.counters["us_per_segment"] = report.seconds * 1e6 / segments;
}
BENCHMARK(BM_Build_ArcLengthMap)
    ->ArgNames({"segments", "threads"})
    ->Args({1000, 0})
    ->Args({10000, 0})
    ->Args({100000, 0})
    ->Args({10000, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();

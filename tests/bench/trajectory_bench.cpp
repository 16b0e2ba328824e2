// Benchmarks of the engine runtime: Trajectory state at a time (position + orientation + speed)
// per call and as a sorted batch job, against plain Horner position evaluation on the same
// path in the same run.
//   build/tests/bench/trajectory_bench --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <random>

#include "flightpath/build/plan.hpp"

namespace {

using flightpath::Vec3;

// A timed, framed random walk of 1000 segments (the sampling benchmark's path).
const flightpath::Plan& plan() {
  static const flightpath::Plan p = [] {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> step(-1.0, 1.0);
    flightpath::Document doc;
    doc.keyframes.resize(1001);
    Vec3 x = Vec3::Zero();
    for (auto& k : doc.keyframes) {
      x += Vec3(step(rng), step(rng), step(rng)) * 3.0;
      k.position = x;
    }
    doc.timed = true;
    doc.timing.speed = 10;
    doc.timing.ease = flightpath::TimingOptions::Ease::kInOut;
    doc.frames.mode = flightpath::FrameOptions::Mode::kUp;
    return flightpath::build_plan(doc).value();
  }();
  return p;
}

constexpr int kPoints = 1'000'000;

void BM_Trajectory_PlainHornerPositions(benchmark::State& state) {
  const flightpath::Path& path = plan().trajectory().path();
  std::vector<double> u(kPoints);
  for (int k = 0; k < kPoints; ++k) u[k] = path.u_max() * k / (kPoints - 1);
  std::vector<Vec3> out(kPoints);
  for (auto _ : state) {
    path.positions(u, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kPoints);
}
BENCHMARK(BM_Trajectory_PlainHornerPositions)->Unit(benchmark::kMillisecond);

// The batch job at 10^6 sorted times: position + orientation (+ speed), cursors walking.
void run_job(benchmark::State& state, bool with_speed) {
  const flightpath::Trajectory& tr = plan().trajectory();
  std::vector<double> times(kPoints);
  for (int k = 0; k < kPoints; ++k) times[k] = tr.start_time() + tr.duration() * k / (kPoints - 1);
  std::vector<Vec3> positions(kPoints);
  std::vector<Eigen::Quaterniond> orientations(kPoints);
  std::vector<double> speeds(kPoints);
  flightpath::TrajectorySamplingJob job;
  job.trajectory = &tr;
  job.times = times;
  job.positions = positions;
  job.orientations = orientations;
  if (with_speed) job.speeds = speeds;
  for (auto _ : state) {
    job.run();
    benchmark::DoNotOptimize(positions.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kPoints);
}
void BM_Trajectory_JobPositionOrientationSortedTimes(benchmark::State& state) {
  run_job(state, false);
}
BENCHMARK(BM_Trajectory_JobPositionOrientationSortedTimes)->Unit(benchmark::kMillisecond);
void BM_Trajectory_JobPositionOrientationSpeedSortedTimes(benchmark::State& state) {
  run_job(state, true);
}
BENCHMARK(BM_Trajectory_JobPositionOrientationSpeedSortedTimes)->Unit(benchmark::kMillisecond);

// One call per random time, as an engine asking for one object's state each frame.
void BM_Trajectory_StateAtRandomTime(benchmark::State& state) {
  const flightpath::Trajectory& tr = plan().trajectory();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> t(tr.start_time(), tr.end_time());
  std::vector<double> times(4096);
  for (double& x : times) x = t(rng);
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tr.state_at_time(times[k++ & 4095]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Trajectory_StateAtRandomTime);

}  // namespace

BENCHMARK_MAIN();

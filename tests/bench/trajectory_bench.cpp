// Benchmarks of the engine runtime: Trajectory state at a time (position + orientation + speed)
// per call and as a sorted batch job (at the widest SIMD width the processor has, and held to
// the baseline's), against plain Horner position evaluation on the same path in the same run.
//   build/tests/bench/trajectory_bench --benchmark_min_time=0.5 --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <random>

#include "flightpath/build/plan.hpp"
#include "flightpath/runtime/simd.hpp"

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
  std::vector<Vec3> out(kPoints, Vec3::Zero());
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
  // Outputs written once before timing: the first iteration must not pay the page faults.
  std::vector<Vec3> positions(kPoints, Vec3::Zero());
  std::vector<Eigen::Quaterniond> orientations(kPoints, Eigen::Quaterniond::Identity());
  std::vector<double> speeds(kPoints, 0.0);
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

// The same job with the batch loops held to the baseline build's two SIMD lanes (no AVX2 or
// AVX-512 variants): what a processor without them runs, with the same bits.
void BM_Trajectory_JobPositionOrientationSortedTimesBaselineLanes(benchmark::State& state) {
  const flightpath::SimdWidth previous =
      flightpath::set_simd_width_cap(flightpath::SimdWidth::kBaseline);
  run_job(state, false);
  flightpath::set_simd_width_cap(previous);
}
BENCHMARK(BM_Trajectory_JobPositionOrientationSortedTimesBaselineLanes)
    ->Unit(benchmark::kMillisecond);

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

// Where a state's time goes: each stage of the sorted batch alone over the same 10^6 samples
// (inputs precomputed), through the batch call the job makes: time → distance and speed
// (timeline), distance → parameter (arc-length map) and the frame at (s, position, tangent)
// (frame track); parameter → position is the Horner row itself.
struct StageInputs {
  std::vector<double> times, s, u, speed;
  std::vector<Vec3> x, t;
  std::vector<Eigen::Quaterniond> q;
  StageInputs() {
    const flightpath::Trajectory& tr = plan().trajectory();
    times.resize(kPoints);
    s.resize(kPoints);
    u.resize(kPoints);
    speed.resize(kPoints);
    x.resize(kPoints);
    t.resize(kPoints);
    q.assign(kPoints, Eigen::Quaterniond::Identity());
    std::size_t piece = 0, interval = 0;
    for (int k = 0; k < kPoints; ++k) {
      times[k] = tr.start_time() + tr.duration() * k / (kPoints - 1);
      s[k] = tr.timeline().motion_at(times[k], &piece).s;
      u[k] = tr.map().parameter_at(s[k], &interval);
      int segment;
      double local;
      tr.path().locate(u[k], &segment, &local);
      x[k] = tr.path().position_on(segment, local);
      t[k] = tr.path().tangent_on(segment, local);
    }
  }
};
StageInputs& inputs() {
  static StageInputs in;
  return in;
}

void BM_Stage_TimelineDistanceAndSpeed(benchmark::State& state) {
  StageInputs& in = inputs();
  const flightpath::Timeline& timeline = plan().trajectory().timeline();
  for (auto _ : state) {
    std::size_t piece = 0;
    timeline.distances_at(in.times, &piece, in.s, in.speed);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kPoints);
}
BENCHMARK(BM_Stage_TimelineDistanceAndSpeed)->Unit(benchmark::kMillisecond);

void BM_Stage_MapParameters(benchmark::State& state) {
  StageInputs& in = inputs();
  const flightpath::ArcLengthMap& map = plan().trajectory().map();
  for (auto _ : state) {
    std::size_t interval = 0;
    map.parameters_at(in.s, &interval, in.u);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kPoints);
}
BENCHMARK(BM_Stage_MapParameters)->Unit(benchmark::kMillisecond);

void BM_Stage_FrameTrackOrientations(benchmark::State& state) {
  StageInputs& in = inputs();
  const flightpath::FrameTrack& frames = plan().trajectory().frames();
  for (auto _ : state) {
    std::size_t node = 0;
    frames.orientations(in.s, in.x, in.t, &node, in.q);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kPoints);
}
BENCHMARK(BM_Stage_FrameTrackOrientations)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

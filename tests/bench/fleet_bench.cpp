// Fleet benchmark: plan + certified check of N drones with 50 timed keys each over a 300 s show,
// against the plain all-pairs check at 24 fps (what a frame-based tool does, with no guarantee
// between frames), with the peak memory and the check's work counters. One run per size (the
// machine is shared):
//   build/tests/bench/fleet_bench 100 1000 5000 [--no-frames]
// The frame check is left out above 2000 paths (its cost grows as the square: 5000 paths would
// take about ten minutes).
// Drones sit on an 8 m grid and wander ±2.5 m around their place while the whole fleet turns
// on a 50 m circle, so pairs stay near each other for the whole show.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include "flightpath/build/fleet.hpp"
#include "flightpath/build/fleet_check.hpp"

namespace {

using flightpath::Vec3;

flightpath::FleetSpec make_spec(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> wiggle(-2.5, 2.5);
  const int side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(n))));
  flightpath::FleetSpec spec;
  for (int i = 0; i < n; ++i) {
    const Vec3 home(8.0 * (i % side), 8.0 * ((i / side) % side), 20.0 + 8.0 * (i / (side * side)));
    flightpath::Document doc;
    for (int k = 0; k < 50; ++k) {
      const double t = 300.0 * k / 49;
      const double a = 2 * M_PI * t / 300;
      flightpath::Keyframe key;
      key.position = home + Vec3(50 * std::cos(a), 50 * std::sin(a), 0) +
                     Vec3(wiggle(rng), wiggle(rng), wiggle(rng));
      key.time = t;
      doc.keyframes.push_back(key);
    }
    spec.paths.push_back({"d" + std::to_string(i), std::move(doc)});
  }
  return spec;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double peak_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
  bool frames = true;
  for (int a = 1; a < argc; ++a)
    if (std::strcmp(argv[a], "--no-frames") == 0) frames = false;
  std::printf(
      "| paths | plan s | check s | plan + check s | min separation (bound, value) | "
      "pair intervals | work | 24 fps all-pairs s | 24 fps min | peak MiB |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (int a = 1; a < argc; ++a) {
    if (std::strcmp(argv[a], "--no-frames") == 0) continue;
    const int n = std::atoi(argv[a]);
    const flightpath::FleetSpec spec = make_spec(n, 7);
    auto t0 = std::chrono::steady_clock::now();
    flightpath::Result<flightpath::Fleet> fleet = flightpath::build_fleet(spec);
    if (!fleet) {
      std::fprintf(stderr, "build failed: %s\n", fleet.error().to_string().c_str());
      return 1;
    }
    const double plan_s = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    flightpath::Result<flightpath::FleetReport> report =
        flightpath::check_fleet(fleet.value(), flightpath::SafetyOptions{});
    const double check_s = seconds_since(t0);
    if (!report) return 1;
    const double mem = peak_mib();
    double frame_s = 0, frame_min = 0;
    const bool frames_here = frames && n <= 2000;
    if (frames_here) {
      t0 = std::chrono::steady_clock::now();
      frame_min = flightpath::frame_check(fleet.value(), 24).value;
      frame_s = seconds_since(t0);
    }
    const auto& m = report.value().min_separation;
    std::printf("| %d | %.2f | %.2f | %.2f | %.6f, %.6f | %zu | %zu | %s | %s | %.0f |\n", n,
                plan_s, check_s, plan_s + check_s, m.lower_bound, m.value,
                report.value().work.pair_intervals, report.value().work.total(),
                frames_here ? std::to_string(frame_s).c_str() : "-",
                frames_here ? std::to_string(frame_min).c_str() : "-", mem);
    const flightpath::CheckWork& w = report.value().work;
    std::fprintf(stderr,
                 "%d paths: %zu windows, %zu path bounds, %zu candidates, %zu pair intervals, "
                 "%zu peak intervals\n",
                 n, w.windows, w.path_evaluations, w.candidates, w.pair_intervals,
                 w.peak_intervals);
    std::fflush(stdout);
  }
  return 0;
}

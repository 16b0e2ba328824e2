// Plays a flightpath asset (`flightpath plan doc.json --format fpb -o path.fpb`) at 60 frames a
// second, as a game loop would, and prints each frame's time, position, orientation
// (quaternion x y z w) and speed. Built against flightpath::runtime only.
#include <cstdio>
#include <fstream>
#include <iterator>
#include <vector>

#include "flightpath/runtime/trajectory_asset.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: engine_playback ASSET.fpb\n");
    return 2;
  }
  std::ifstream file(argv[1], std::ios::binary);
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(file)),
                                         std::istreambuf_iterator<char>());
  const auto asset = flightpath::load_trajectory_asset(bytes);
  if (!asset) {
    std::fprintf(stderr, "engine_playback: %s\n", asset.error().to_string().c_str());
    return 3;
  }
  const flightpath::Trajectory& trajectory = *asset.value().trajectory;
  if (!trajectory.timed()) {
    std::fprintf(stderr, "engine_playback: the asset is not timed\n");
    return 3;
  }
  // The frame clock: t_k = start + k/60 up to the end, the end itself last.
  constexpr double kFps = 60.0;
  std::vector<double> times;
  for (long k = 0;; ++k) {
    const double elapsed = static_cast<double>(k) / kFps;
    if (elapsed >= trajectory.duration()) break;
    times.push_back(trajectory.start_time() + elapsed);
  }
  times.push_back(trajectory.end_time());
  // One batch job over the whole clip (an engine would run one per frame or per block).
  std::vector<flightpath::TrajectoryState> states(times.size());
  flightpath::TrajectorySamplingJob job;
  job.trajectory = &trajectory;
  job.times = times;
  job.states = states;
  if (!job.run()) return 1;
  for (const flightpath::TrajectoryState& s : states) {
    const auto& q = s.orientation;
    std::printf("%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", s.time, s.position.x(),
                s.position.y(), s.position.z(), q.x(), q.y(), q.z(), q.w(), s.speed);
  }
  return 0;
}

// Builds a timed, banked flight path through three keyframes with the installed library (the
// README's C++ example), bakes it into a binary asset, loads it back and plays it.
#include <cstdio>

#include <flightpath/flightpath.hpp>

int main() {
  flightpath::Document doc;  // or read_document(json, name)
  for (flightpath::Vec3 p :
       {flightpath::Vec3(0, 0, 0), flightpath::Vec3(10, 0, 2), flightpath::Vec3(12, 5, 6)})
    doc.keyframes.push_back({p});
  doc.timed = true;
  doc.timing.speed = 3;
  doc.frames.mode = flightpath::FrameOptions::Mode::kBank;
  auto plan = flightpath::build_plan(doc);  // Result<Plan>: value or Error
  if (!plan) {
    std::puts(locate(plan.error(), doc).to_string().c_str());
    return 1;
  }
  const flightpath::Trajectory& tr = plan.value().trajectory();  // immutable, thread-safe
  const flightpath::TrajectoryState st = tr.state_at_time(1.5);  // const noexcept
  std::printf("t=1.5 s: position (%.6f, %.6f, %.6f), speed %.3f\n", st.position.x(),
              st.position.y(), st.position.z(), st.speed);
  const std::string bytes =
      flightpath::save_trajectory_asset({plan.value().shared_trajectory(), "", {}});

  // An engine's side: load and play with a job over caller-owned spans.
  auto asset = flightpath::load_trajectory_asset(flightpath::Span<const unsigned char>(
      reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()));
  if (!asset) return 1;
  std::vector<double> times = {0.0, 1.5, tr.end_time()};
  std::vector<flightpath::Vec3> positions(times.size());
  std::vector<Eigen::Quaterniond> rotations(times.size());
  flightpath::TrajectorySamplingJob job;
  job.trajectory = asset.value().trajectory.get();
  job.times = times;
  job.positions = positions;
  job.orientations = rotations;
  if (!job.validate() || !job.run()) return 1;
  // The loaded asset answers with the same bits as the built trajectory; keys are interpolated.
  return positions[1] == st.position && (positions[2] - doc.keyframes[2].position).norm() < 1e-12
             ? 0
             : 1;
}

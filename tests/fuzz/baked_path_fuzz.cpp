// libFuzzer target: load_baked_path must return an error or a usable map for any bytes, never
// throw or crash; a map it accepts answers finite positions at every distance, in order along
// the path, and saves back to a document that loads to the same map. load_baked_trajectory
// (version 2: timeline, frames, keys) must likewise fail cleanly or give a trajectory whose
// queries read only what it holds (the sanitizers check) and that saves back to the same text.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "flightpath/io/baked_path.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto asset = flightpath::load_baked_trajectory(text, "fuzz.baked");
  if (asset.ok()) {
    const flightpath::Trajectory& tr = *asset.value().trajectory;
    flightpath::Trajectory::Cursor cursor;
    flightpath::TrajectoryState state;
    for (int k = 0; k <= 16; ++k) {
      tr.fill_state_at_time(tr.start_time() + tr.duration() * k / 16, &cursor, &state);
      (void)tr.state_at_distance(tr.length() * k / 16);
    }
    const std::string saved = flightpath::save_baked_trajectory(asset.value());
    const auto again = flightpath::load_baked_trajectory(saved, "saved.baked");
    if (!again.ok() || flightpath::save_baked_trajectory(again.value()) != saved) __builtin_trap();
  } else if (asset.error().message.empty()) {
    __builtin_trap();
  }
  const auto map = flightpath::load_baked_path(text, "fuzz.baked");
  if (!map.ok()) {
    if (map.error().message.empty()) __builtin_trap();  // Errors always say why.
    return 0;
  }
  const flightpath::ArcLengthMap& m = map.value();
  const double length = m.length();
  double previous_u = 0.0;
  for (int k = 0; k <= 64; ++k) {
    const double s = length * k / 64;
    const double u = m.parameter_at(s);
    if (!std::isfinite(u) || u < previous_u || u > m.path().u_max()) __builtin_trap();
    previous_u = u;
    if (!m.position_at_distance(s).allFinite() || !m.tangent_at_distance(s).allFinite())
      __builtin_trap();
  }
  const std::string saved = flightpath::save_baked_path(m);
  const auto again = flightpath::load_baked_path(saved, "saved.baked");
  if (!again.ok() || flightpath::save_baked_path(again.value()) != saved) __builtin_trap();
  return 0;
}

// libFuzzer target: load_baked_path must return an error or a usable map for any bytes, never
// throw or crash; a map it accepts answers finite positions at every distance, in order along
// the path, and saves back to a document that loads to the same map.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "flightpath/io/baked_path.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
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

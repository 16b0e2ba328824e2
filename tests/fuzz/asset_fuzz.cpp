// libFuzzer target: the binary asset loader must never crash or read out of bounds, whatever
// the bytes. The checksum is recomputed first (half the time), so that mutations reach the
// table checks behind it; whatever loads is queried.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "detail/fpb_format.hpp"
#include "flightpath/runtime/trajectory_asset.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fpb = flightpath::detail::fpb;
  std::vector<unsigned char> bytes(data, data + size);
  if (size >= fpb::kHeaderSize && (size & 1) == 0) {
    const std::uint64_t sum =
        fpb::checksum(bytes.data() + fpb::kHeaderSize, size - fpb::kHeaderSize);
    for (int i = 0; i < 8; ++i)
      bytes[24 + static_cast<std::size_t>(i)] = static_cast<unsigned char>(sum >> (8 * i));
  }
  const auto asset = flightpath::load_trajectory_asset(bytes);
  if (!asset) {
    if (asset.error().message.empty()) __builtin_trap();  // Errors always say why.
    return 0;
  }
  // Whatever loads is queried (the sanitizers catch any bad read). Finite answers for hostile
  // tables with huge finite values are not guaranteed yet: the loader bounds coordinates and
  // times, not every coefficient.
  const flightpath::Trajectory& tr = *asset.value().trajectory;
  double sink = 0.0;
  for (int k = 0; k <= 16; ++k) {
    const auto a = tr.state_at_distance(tr.length() * k / 16);
    const auto b = tr.state_at_time(tr.start_time() + tr.duration() * k / 16);
    sink += a.position.x() + a.orientation.w() + b.speed;
  }
  volatile double keep = sink;
  (void)keep;
  return 0;
}

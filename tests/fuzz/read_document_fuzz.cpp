// libFuzzer target: the document reader must never crash, hang or accept what it reports badly.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "flightpath/io/document.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  flightpath::ReadLimits limits;
  limits.max_samples = 100000;
  limits.max_keyframes = 10000;
  const auto doc = flightpath::read_document(text, "fuzz.json", limits);
  if (!doc.ok() && doc.error().message.empty()) __builtin_trap();  // Errors always say why.
  return 0;
}

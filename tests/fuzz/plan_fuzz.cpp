// libFuzzer target: the whole plan pipeline (read, tangents, arc length, timing, frames, sample,
// write) must never crash, and never write a NaN or an infinity; without frames, the streamed
// writer must give the same bytes as the materialized one.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string_view>

#include "flightpath/build/plan.hpp"
#include "flightpath/io/document.hpp"
#include "flightpath/io/writers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  flightpath::ReadLimits limits;
  limits.max_samples = 20000;
  limits.max_keyframes = 200;
  auto doc = flightpath::read_document(text, "fuzz.json", limits);
  if (!doc.ok() || doc.value().kind == flightpath::DocumentKind::kSurface) return 0;
  auto plan = flightpath::build_plan(doc.value());
  if (!plan.ok()) return 0;
  auto samples = flightpath::sample_plan(plan.value(), doc.value().sampling, 20000);
  if (!samples.ok()) return 0;
  std::ostringstream out;
  flightpath::write_plan_json(plan.value(), samples.value(), {}, out);
  const std::string json = out.str();
  if (json.find("nan") != std::string::npos || json.find("inf") != std::string::npos)
    __builtin_trap();
  if (plan.value().frames().mode == flightpath::FrameOptions::Mode::kNone) {
    auto sampler = flightpath::make_plan_sampler(plan.value(), doc.value().sampling, 20000);
    if (!sampler.ok()) __builtin_trap();
    std::ostringstream streamed;
    if (!flightpath::write_plan_json(plan.value(), sampler.value(), {}, streamed).ok() ||
        streamed.str() != json)
      __builtin_trap();
  }
  return 0;
}

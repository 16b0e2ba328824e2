// Benchmarks of the document reader: keyframe lists of growing size, to show the time is
// linear in the number of keyframe objects (the fitted complexity and its RMS are printed).
//   build/tests/bench/read_document_bench
// Ratios within one run are what to compare; the machines are shared and noisy.
#include <benchmark/benchmark.h>

#include <string>

#include "flightpath/io/document.hpp"
#include "io/document_detail.hpp"

namespace {

// n keyframe objects with a position and a time, as a hostile-but-valid document would have.
std::string keyframe_objects(int n) {
  std::string text = "{\"keyframes\": [";
  for (int i = 0; i < n; ++i) {
    text += i ? ",\n" : "\n";
    text += "{\"position\": [" + std::to_string(i) + ", " + std::to_string(i % 7) +
            ", 1], \"time\": " + std::to_string(i) + "}";
  }
  return text + "]}";
}

void BM_Read_KeyframeObjects(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::string text = keyframe_objects(n);
  flightpath::io_detail::ReadWork work;
  for (auto _ : state) {
    auto doc = flightpath::io_detail::read_document(text, "bench.json", {}, &work);
    if (!doc.ok()) state.SkipWithError(doc.error().to_string().c_str());
    benchmark::DoNotOptimize(doc);
  }
  state.SetComplexityN(n);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
  state.counters["values_per_key"] = static_cast<double>(work.parsed + work.checked) / n;
}
BENCHMARK(BM_Read_KeyframeObjects)
    ->Arg(50'000)
    ->Arg(100'000)
    ->Arg(200'000)
    ->Arg(400'000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

}  // namespace

BENCHMARK_MAIN();

// Formatting many rows of text on worker threads while the caller's thread writes them, in
// order. Shortest round-trip number formatting dominates writing 10^6 samples; it is
// independent per row, so blocks of rows are formatted in parallel and written as they finish.
#pragma once

#include <cstddef>
#include <functional>
#include <ostream>
#include <string>

#include "flightpath/build/plan.hpp"
#include "flightpath/io/writers.hpp"
#include "flightpath/runtime/error.hpp"
#include "flightpath/runtime/sampling.hpp"

namespace flightpath::detail {

/// Appends the text of rows [first, last) to `out`. Called concurrently for distinct ranges.
using FormatRows = std::function<void(std::size_t first, std::size_t last, std::string& out)>;

/// Writes rows [0, count) to `out` in blocks of `block` rows, formatted by `format` on up to
/// hardware_concurrency() threads; memory stays bounded by a window of a few blocks per thread.
/// Small counts are formatted on the calling thread. An exception thrown by `format` is
/// rethrown here after the workers stop.
void write_rows(std::ostream& out, std::size_t count, std::size_t block, const FormatRows& format);

/// Appends the text of the samples in `block`, the first being sample `index` of the whole.
using FormatSamples =
    std::function<void(const Samples& block, std::size_t index, std::string& out)>;

/// Whether `fields` (SampleField bits) ask for no more than u, s and position, which
/// PlanSampler::positions_only() fills at a fraction of the cost.
inline bool positions_only(unsigned fields) {
  return (fields & ~(kFieldU | kFieldS | kFieldPosition)) == 0;
}

/// write_rows over a sampler's samples: each block is sampled and checked on the worker that
/// formats it. Errors: kInternal when a sample is not finite (writing stops there).
Result<bool> write_sampled_rows(std::ostream& out, const PlanSampler& sampler, std::size_t block,
                                const FormatSamples& format);

}  // namespace flightpath::detail

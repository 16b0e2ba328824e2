// Splitting independent work over the machine's cores (build half only: the runtime's queries
// never start threads).
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace flightpath::detail {

/// The threads worth starting: the hardware's, at least 1 and at most 8.
inline unsigned worker_count() noexcept {
  return std::min(std::max(1u, std::thread::hardware_concurrency()), 8u);
}

/// Calls fn(worker, lo, hi) on `workers` contiguous ranges that cover [0, n), the first on the
/// calling thread and the others on threads of their own; returns when all have returned.
/// `fn` must not throw.
template <class F>
void for_each_range(std::size_t n, unsigned workers, const F& fn) {
  workers = std::max(1u, workers);
  const auto range = [&](unsigned w) { fn(w, n * w / workers, n * (w + 1) / workers); };
  std::vector<std::thread> threads;
  threads.reserve(workers - 1);
  for (unsigned w = 1; w < workers; ++w) threads.emplace_back(range, w);
  range(0);
  for (std::thread& t : threads) t.join();
}

}  // namespace flightpath::detail

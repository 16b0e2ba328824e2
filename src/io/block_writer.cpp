#include "io/block_writer.hpp"

#include "detail/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <limits>
#include <mutex>
#include <new>
#include <thread>
#include <vector>

namespace flightpath::detail {
namespace {

void write_text(std::ostream& out, std::string& text) {
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  text.clear();
}

}  // namespace

void write_rows(std::ostream& out, std::size_t count, std::size_t block, const FormatRows& format) {
  block = std::max<std::size_t>(block, 1);
  const std::size_t blocks = (count + block - 1) / block;
  const unsigned workers = worker_count();
  if (workers < 2 || blocks < 4) {
    std::string text;
    for (std::size_t b = 0; b < blocks; ++b) {
      format(b * block, std::min(count, (b + 1) * block), text);
      write_text(out, text);
    }
    return;
  }
  // Block b is formatted into slot b % window once block b - window has been written, so at
  // most `window` blocks of text exist at a time.
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  const std::size_t window = 2 * static_cast<std::size_t>(workers);
  struct Slot {
    std::string text;
    std::size_t ready = kNone;  // The block whose text the slot holds, once formatted.
  };
  std::vector<Slot> slots(window);
  std::mutex mutex;
  std::condition_variable changed;
  std::size_t next = 0, written = 0;
  bool failed = false;
  std::exception_ptr error;
  const auto work = [&] {
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      changed.wait(lock, [&] { return failed || next >= blocks || next < written + window; });
      if (failed || next >= blocks) return;
      const std::size_t b = next++;
      Slot& slot = slots[b % window];
      lock.unlock();
      try {
        format(b * block, std::min(count, (b + 1) * block), slot.text);
      } catch (...) {
        lock.lock();
        if (!error) error = std::current_exception();
        failed = true;
        changed.notify_all();
        return;
      }
      lock.lock();
      slot.ready = b;
      changed.notify_all();
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(workers);
  for (unsigned w = 0; w < workers; ++w) threads.emplace_back(work);
  for (std::size_t b = 0; b < blocks; ++b) {
    Slot& slot = slots[b % window];
    {
      std::unique_lock<std::mutex> lock(mutex);
      changed.wait(lock, [&] { return failed || slot.ready == b; });
      if (failed) break;
    }
    write_text(out, slot.text);  // Only this thread touches a ready slot until it is released.
    std::lock_guard<std::mutex> lock(mutex);
    slot.ready = kNone;
    written = b + 1;
    changed.notify_all();
  }
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

namespace {

struct NotFinite {
  std::size_t index;
};

bool finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

bool finite(const std::vector<Vec3>& v) {
  for (const Vec3& x : v)
    if (!x.allFinite()) return false;
  return true;
}

}  // namespace

Result<bool> write_sampled_rows(std::ostream& out, const PlanSampler& sampler, std::size_t block,
                                const FormatSamples& format) {
  try {
    write_rows(
        out, sampler.size(), block, [&](std::size_t first, std::size_t last, std::string& text) {
          thread_local Samples samples;  // Reused by each worker across its blocks.
          sampler.sample(first, last, &samples);
          if (!finite(samples.u) || !finite(samples.s) || !finite(samples.position) ||
              !finite(samples.tangent) || !finite(samples.curvature) || !finite(samples.time) ||
              !finite(samples.speed) || !finite(samples.acceleration) ||
              !finite(samples.lateral_accel) || !finite(samples.jerk))
            throw NotFinite{first};
          format(samples, first, text);
        });
  } catch (const NotFinite& e) {
    return Error{ErrorCode::kInternal, "",
                 "a sample near " + std::to_string(e.index) + " is not finite (a bug)"};
  } catch (const std::bad_alloc&) {
    return Error{ErrorCode::kInternal, "", "out of memory while writing the samples"};
  }
  return true;
}

}  // namespace flightpath::detail

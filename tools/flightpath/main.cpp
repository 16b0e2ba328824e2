// flightpath: keyframes to smooth flight paths. A thin main over run_cli().
#include <csignal>
#include <iostream>

#include "cli.hpp"

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#endif

namespace {

// A plan of 10^4 keys touches some 20 MB of fresh heap, about 4400 page faults one 4 KiB page at
// a time; on a virtual machine a fault costs ~20 µs, so they were half the fixed cost of a run
// (0.15 s of CPU time before its first sample, 0.08 s without them). The heap instead grows
// from brk in one 64 MiB step (address space only: untouched pages cost nothing), in
// transparent huge pages where the kernel gives them on request (its `madvise` mode), and every
// thread allocates from it; blocks below 32 MiB stay in it instead of being mapped and unmapped
// each time.
void prepare_heap() {
#if defined(__linux__) && defined(__GLIBC__)
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21, kPage = 4096;
  mallopt(M_ARENA_MAX, 1);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
  mallopt(M_TOP_PAD, 64 << 20);
  // The heap's free top spans [top, brk). A block that ends a page short of the next huge page
  // boundary past brk makes malloc grow the heap by 64 MiB more (the pad), and is kept (never
  // touched: address space only), so that later blocks come from that boundary on. No page at
  // or above the boundary may be touched before the madvise, or it stays in 4 KiB pages.
  const auto brk_end = reinterpret_cast<std::uintptr_t>(sbrk(0));
  const std::uintptr_t top = brk_end - mallinfo2().keepcost;
  const std::uintptr_t start = (brk_end + 2 * kPage + kHuge - 1) & ~(kHuge - 1);
  void* const below = malloc(start - top - kPage);
  const auto end = reinterpret_cast<std::uintptr_t>(sbrk(0));
  if (reinterpret_cast<std::uintptr_t>(below) > start || end <= start + kHuge) {
    free(below);  // Not a brk heap as described (a sanitizer's allocator, say): left alone.
    return;
  }
  (void)madvise(reinterpret_cast<void*>(start), end - start, MADV_HUGEPAGE);  // Best effort.
  static void* volatile kept = below;  // Held for the life of the process.
  (void)kept;
#endif
}

}  // namespace

int main(int argc, char** argv) {
  prepare_heap();
  std::ios::sync_with_stdio(false);
  // A reader that leaves early (`| head`) makes the next write fail with EPIPE, which the
  // writers report as an I/O error (exit 4, one line), instead of ending the process silently.
  std::signal(SIGPIPE, SIG_IGN);
  std::vector<std::string> args(argv + 1, argv + argc);
  return flightpath::run_cli(args, std::cin, std::cout, std::cerr);
}

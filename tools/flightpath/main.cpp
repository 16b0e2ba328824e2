// flightpath: keyframes to smooth flight paths. A thin main over run_cli().
#include <csignal>
#include <iostream>

#include "cli.hpp"

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  // A reader that leaves early (`| head`) makes the next write fail with EPIPE, which the
  // writers report as an I/O error (exit 4, one line), instead of ending the process silently.
  std::signal(SIGPIPE, SIG_IGN);
  std::vector<std::string> args(argv + 1, argv + argc);
  return flightpath::run_cli(args, std::cin, std::cout, std::cerr);
}

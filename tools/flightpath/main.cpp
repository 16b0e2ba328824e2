// flightpath: keyframes to smooth flight paths. A thin main over run_cli().
#include <iostream>

#include "cli.hpp"

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  std::vector<std::string> args(argv + 1, argv + argc);
  return flightpath::run_cli(args, std::cin, std::cout, std::cerr);
}

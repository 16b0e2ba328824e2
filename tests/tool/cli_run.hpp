// Running the command-line tool in-process for the tool's tests: arguments and standard input
// in, exit code and both output streams out.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"

namespace flightpath::test {

struct CliRun {
  int code;
  std::string out, err;
};

inline CliRun run(const std::vector<std::string>& args, const std::string& stdin_text = "") {
  std::istringstream in(stdin_text);
  std::ostringstream out, err;
  const int code = run_cli(args, in, out, err);
  return {code, out.str(), err.str()};
}

}  // namespace flightpath::test

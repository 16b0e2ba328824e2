// The command-line tool as a function, so that tests run it in-process.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "flightpath/runtime/error.hpp"

namespace flightpath {

/// Exit codes (README "Commands").
enum ExitCode : int {
  kExitOk = 0,
  kExitInternal = 1,
  kExitUsage = 2,
  kExitInvalidInput = 3,
  kExitIo = 4,
  kExitViolation = 5,  ///< `check`: a safety limit is violated (the report is written).
};

/// The exit code of an error (every command maps errors the same way).
int exit_code_for(ErrorCode code);

/// Runs `flightpath args...` (args excludes the program name), reading standard input from
/// `in` and writing to `out` and `err`. Returns the exit code. Never throws.
int run_cli(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
            std::ostream& err);

}  // namespace flightpath

// The fleet commands of the tool: `flightpath check` and the fleet branch of `flightpath plan`.
// The tool's own input and output (bounded reads, atomic writes) come in as functions, so these
// files add commands without a second copy of them.
#pragma once

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>

#include "flightpath/build/document_spec.hpp"
#include "flightpath/runtime/error.hpp"

namespace CLI {
class App;
class Validator;
}  // namespace CLI

namespace flightpath {

/// How the tool reads the whole input and writes the whole output.
struct CommandIo {
  std::string source;                         ///< The input's name in messages.
  std::function<Result<std::string>()> read;  ///< The whole input.
  /// Writes through `emit` to the output (standard output or the -o file, atomically).
  std::function<Result<bool>(const std::function<Result<bool>(std::ostream&)>&)> write;
};

/// A count flag's check, shared by the tool's commands: a whole number from lo to hi, written
/// as an integer or in exponent form (1e15), rewritten as the integer CLI11 then reads. CLI11's
/// own Range lets an integer past 2^63 through as the largest one.
CLI::Validator whole_number(long long lo, long long hi);

struct CheckCommand {
  std::string input, output;
  std::string format = "table";
  double frame_check_fps = 0.0;  ///< > 0: also the plain all-pairs check at these frames.
  std::string strategy;  ///< Overrides every path's tangent strategy, as `plan --strategy` does.
  std::optional<long long> max_work;  ///< Overrides safety.max_work.
};

/// Adds `check` to `app`, its options stored in `*options`.
CLI::App* add_check_command(CLI::App* app, CheckCommand* options);

/// Runs `flightpath check`: 0 when every limit holds, 5 when one is violated (the report is
/// written in full), 3 for invalid input, 4 for I/O.
int run_check(const CheckCommand& options, const CommandIo& io, std::ostream& err);

/// `flightpath plan` on a fleet document `text`: JSON with one entry per path (each the
/// single-path output document) or CSV with an id column. `format` is "json" or "csv";
/// `precision` as for the single-path writers; `overrides` (the command line's sampling,
/// strategy and closed flags) is applied to every path before it is built. A non-empty
/// `split_dir` writes one CSV per path instead, `split_dir/ID.csv` with time_ms,x,y,z.
int run_plan_fleet(const std::string& text, const std::string& format, int precision,
                   const std::string& split_dir,
                   const std::function<Result<bool>(Document*)>& overrides, const CommandIo& io,
                   std::ostream& err);

/// `flightpath validate` on a fleet document: what `plan` and `check` would refuse is refused
/// (every path read, built and its sampling checked); "SOURCE: valid (N paths)" otherwise.
int run_validate_fleet(const std::string& text, const CommandIo& io, std::ostream& err);

}  // namespace flightpath

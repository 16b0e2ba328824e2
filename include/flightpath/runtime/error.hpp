// Errors returned by the builders as values (build half): a code from a closed list, where it
// happened, and a message. No exception crosses the library boundary.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace flightpath {

/// The closed list of failure kinds. The command-line tool maps them to exit codes.
enum class ErrorCode {
  kSyntax,         ///< The input is not well-formed JSON (exit 3).
  kInvalidInput,   ///< The document parses but is wrong (exit 3).
  kLimitExceeded,  ///< A request beyond a resource limit, such as a sample count (exit 3).
  kSolverFailed,   ///< A numerical build could not reach a usable result (exit 1).
  kIo,             ///< A file could not be read or written (exit 4).
  kInternal,       ///< A bug or an unexpected exception from a dependency (exit 1).
};

/// A failure: `where` is a JSON pointer (`/keyframes/2/time`), `FILE:LINE:COLUMN` for a JSON
/// syntax error, or a file name for I/O; `message` names the expectation and the finding.
struct Error {
  ErrorCode code = ErrorCode::kInternal;
  std::string where;
  std::string message;

  /// "WHERE: WHAT", or "WHAT" when where is empty.
  std::string to_string() const;
};

/// Either a value or an Error. Builders return it instead of throwing.
template <class T>
class Result {
 public:
  Result(T value) : storage_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : storage_(std::move(error)) {}  // NOLINT: implicit by design
  bool ok() const noexcept { return storage_.index() == 0; }
  explicit operator bool() const noexcept { return ok(); }
  /// Precondition: ok().
  const T& value() const& { return std::get<0>(storage_); }
  T& value() & { return std::get<0>(storage_); }
  T&& value() && { return std::get<0>(std::move(storage_)); }
  /// Precondition: !ok().
  const Error& error() const { return std::get<1>(storage_); }

 private:
  std::variant<T, Error> storage_;
};

}  // namespace flightpath

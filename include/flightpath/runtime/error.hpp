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

/// What a builder's error is about, in the caller's own terms: key 3's time, segment 7, the
/// option `timing.max_accel`. The io layer turns it into a JSON pointer of the document the
/// caller wrote (io/document.hpp, locate()).
struct Location {
  enum class Kind {
    kNone,     ///< The whole request.
    kKey,      ///< Keyframe `index`; `name` a member of it ("time"), or empty.
    kSegment,  ///< Segment `index` of the path (from key `index` to key `index` + 1).
    kOption,   ///< An option, dotted from the document's top ("timing.max_accel").
  };
  Kind kind = Kind::kNone;
  int index = -1;
  std::string name;

  static Location key(int index, std::string member = {}) {
    return {Kind::kKey, index, std::move(member)};
  }
  static Location segment(int index) { return {Kind::kSegment, index, {}}; }
  static Location option(std::string dotted) { return {Kind::kOption, -1, std::move(dotted)}; }
  /// "key 3 time", "segment 7", "option timing.max_accel"; empty for kNone.
  std::string to_string() const;
};

/// A failure: `where` is a JSON pointer (`/keyframes/2/time`), `FILE:LINE:COLUMN` for a JSON
/// syntax error, or a file name for I/O; builders leave it empty and set `location` instead;
/// `message` names the expectation and the finding.
struct Error {
  Error() = default;
  Error(ErrorCode code_, std::string where_, std::string message_, Location location_ = {})
      : code(code_),
        where(std::move(where_)),
        message(std::move(message_)),
        location(std::move(location_)) {}

  ErrorCode code = ErrorCode::kInternal;
  std::string where;
  std::string message;
  Location location;

  /// A builder's error: what it is about, in the caller's terms.
  static Error at(ErrorCode code, Location location, std::string message) {
    return Error{code, {}, std::move(message), std::move(location)};
  }
  /// "WHERE: WHAT"; the location's description when where is empty; "WHAT" when neither is set.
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

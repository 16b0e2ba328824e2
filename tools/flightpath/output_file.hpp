// Output files for the tool (`-o`): written whole or not at all, through a temporary file that no
// one can predict or plant, removed on every failure and when SIGINT, SIGTERM or SIGHUP ends the
// process.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>

#include "flightpath/runtime/error.hpp"

namespace flightpath {

/// Writes what `emit` produces to `path`:
/// - a regular file (or a name that does not exist yet) is replaced atomically: a temporary file
///   made by mkstemp (O_EXCL: never an existing file or a planted symlink) in the same folder,
///   given the mode (and, where permitted, the owner) of the file it replaces, then rename(2);
/// - a symlink stays a symlink: the file it resolves to is replaced;
/// - anything else that is not a folder (a device such as /dev/null, a FIFO) is written directly;
/// - a read-only file is refused, even for root.
/// An emit that fails returns its error and nothing is replaced. Errors: kIo (with `path` as the
/// place), or the emit's own. Not thread-safe (one output at a time: the signal handler knows one
/// temporary file).
Result<bool> write_file_atomically(const std::string& path,
                                   const std::function<Result<bool>(std::ostream&)>& emit);

}  // namespace flightpath

// The fleet document (io): {"fleet": {"defaults": {...}, "paths": [{"id": ..., ...}, ...],
// "safety": {...}, "sampling": {...}}}, read into the build layer's FleetSpec and SafetyOptions.
// Each path is a keyframes or segments document of its own, read by read_document() after the
// defaults are merged in (a path's own top-level field wins over the default of that name), so
// every error points into the fleet: /fleet/paths/17/keyframes/3/time.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "flightpath/build/fleet.hpp"
#include "flightpath/build/fleet_check.hpp"
#include "flightpath/io/document.hpp"
#include "flightpath/runtime/error.hpp"

namespace flightpath {

struct FleetDocument {
  FleetSpec spec;
  SafetyOptions safety;
  /// Per path, the top-level keys it took from `defaults` (or `sampling` from the fleet's).
  std::vector<std::vector<std::string>> inherited;
};

/// Whether `text` is a JSON object whose first key is "fleet" (a cheap look at the text, for
/// choosing the reader; the reader itself checks everything).
bool looks_like_fleet(std::string_view text) noexcept;

/// Parses and validates a fleet document. Errors: kSyntax at SOURCE:LINE:COLUMN; kInvalidInput
/// and kLimitExceeded at a JSON pointer into the fleet (unknown keys with "did you mean",
/// duplicate or missing ids, defaults that are not document fields, each path's own errors).
Result<FleetDocument> read_fleet_document(std::string_view text, std::string_view source_name,
                                          const ReadLimits& limits = {});

/// A builder's error about path `path` (or about the whole fleet when `path` is the path count,
/// or about the safety options) with its JSON pointer into the fleet document. A field the path
/// inherited points into `defaults` and names the path.
Error locate_fleet_error(Error error, const FleetDocument& document, std::size_t path);

}  // namespace flightpath

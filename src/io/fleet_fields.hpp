// The fleet document's own keys (io, private): one table for the fleet reader
// (fleet_document.cpp) and the schema (schema.cpp). A path's fields are the document's own
// (fields.hpp); this table holds what only a fleet has.
#pragma once

#include <string>
#include <vector>

#include "flightpath/build/fleet_check.hpp"

namespace flightpath::io_detail {

/// {"fleet": {...}}'s keys, and the keys of a path that cannot be defaults.
const std::vector<std::string>& fleet_root_keys();
const std::vector<std::string>& fleet_keys();
const std::vector<std::string>& fleet_own_keys();

/// A key of `safety`. kPositive: a number > 0; kNumber: any number; kTolerance: within
/// [kToleranceMin, kToleranceMax]; kCount: a whole number ≥ 1; kBox: {"min": [x, y, z], "max": [x,
/// y, z]}. Every number is within ±kMaxCoordinate. `set` stores a checked number (not for kBox).
struct SafetyField {
  enum class Kind { kPositive, kNumber, kTolerance, kCount, kBox };
  std::string key;
  Kind kind = Kind::kPositive;
  std::string doc;
  void (*set)(SafetyOptions&, double) = nullptr;
};
inline constexpr double kToleranceMin = 1e-12, kToleranceMax = 0.5;

/// In reading order (max_altitude before min_altitude, which must lie below it).
const std::vector<SafetyField>& safety_fields();

}  // namespace flightpath::io_detail

// Fleets (build half): many timed paths on one clock, built together on worker threads. A
// path's key times are absolute seconds; before its first key a path holds its first position
// and after its last key its last one. The io layer reads a fleet document into a FleetSpec
// (io/fleet_document.hpp); library callers may fill it directly.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "flightpath/build/document_spec.hpp"
#include "flightpath/build/limits.hpp"
#include "flightpath/build/plan.hpp"
#include "flightpath/runtime/error.hpp"
#include "flightpath/runtime/trajectory.hpp"

namespace flightpath {

/// One path of a fleet: its unique id and its keyframes or segments document.
struct FleetPathSpec {
  std::string id;
  Document document;
};

/// What a fleet document asks for: the paths, in document order.
struct FleetSpec {
  std::vector<FleetPathSpec> paths;
};

/// A built fleet: one plan per path, in the spec's order, and the fleet's clock.
struct Fleet {
  std::vector<std::string> ids;
  std::vector<Plan> plans;
  /// The trajectories of `plans`, shared with them (what the checker reads).
  std::vector<std::shared_ptr<const Trajectory>> trajectories;
  /// The earliest start and the latest end over all paths, seconds; both 0 for an empty fleet.
  double start_time = 0.0, end_time = 0.0;
};

/// Builds every path with build_plan() on `workers` threads (0: detail::worker_count()). The
/// result does not depend on the thread count: each path is built on its own, into its own
/// slot. Errors: kInvalidInput when the fleet is empty, an id is empty or repeated, or a path is
/// not timed or not a keyframes or segments document; otherwise the first failing path's own
/// error (in document order). Before anything is built, the work of building every path's
/// segments (document_build_work, summed over the paths) is checked against `limits.max_work`:
/// kLimitExceeded at the segment of highest degree of the path where the sum passes it, since one
/// document may ask for up to the whole limit. `*failed_path` (when not null) receives the index
/// of the path the error is about, or the path count for an error about the whole fleet.
Result<Fleet> build_fleet(const FleetSpec& spec, unsigned workers = 0,
                          std::size_t* failed_path = nullptr, const WorkLimits& limits = {});

}  // namespace flightpath

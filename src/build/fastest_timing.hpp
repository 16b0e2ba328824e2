// Mode "fastest" (build, internal): the least total time through the speed limit grid within
// max_accel and the key time windows, solved with Ceres from the forward–backward motion.
#pragma once

#include <vector>

#include "build/timing_limits.hpp"
#include "flightpath/build/timeline_build.hpp"
#include "flightpath/runtime/error.hpp"

namespace flightpath {

/// The node speeds of the grid's motion (constant acceleration in each cell) that minimize the
/// total time with every node under its cap, every cell within max_accel and each windowed key
/// (at distance key_s[k]) reached within its window. `warm` are the forward–backward speeds (the
/// fastest motion without windows, where the solve starts). The result satisfies the caps and
/// max_accel exactly (the solver's speeds are taken as caps of a last forward–backward pass,
/// which only slows it); windows are met to the solver's tolerance and checked by the caller.
/// Grids of more than 1000 nodes are not solved: the waiting start is returned. `report` (may
/// be null) adds the iterations and receives the costs. `work_left` (may be null) is a budget
/// shared by the caller's solves, in units of one node cubed per iteration: each solve spends
/// from it and stops when it is spent. Errors: kSolverFailed; kLimitExceeded (at the first
/// windowed key) when windows times cells exceed 2·10⁷.
Result<timing_detail::Values> fastest_node_speeds(const timing_detail::SpeedGrid& grid,
                                                  const std::vector<double>& key_s,
                                                  const std::vector<KeyTiming>& keys,
                                                  const TimingOptions& options,
                                                  const timing_detail::Values& warm,
                                                  TimingReport* report, double* work_left);

}  // namespace flightpath

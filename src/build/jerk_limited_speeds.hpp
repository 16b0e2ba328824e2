// Mode "fastest" under a jerk limit (build, internal): the node speeds of the least-time motion on
// a grid in s whose acceleration changes at most as fast as a jerk limit allows, solved as a
// nearly convex problem by a primal–dual interior-point method.
#pragma once

#include "build/timing_limits.hpp"
#include "flightpath/build/timeline_build.hpp"

namespace flightpath {

/// The solve's request: accelerations within A, and the acceleration's step at each node at most
/// J times the node's share of the time (half its two cells', an end's half its one cell's) and
/// at most J·share_cap. Then the steps over any w seconds add up to at most J·(w + 2·share_cap)
/// (the shares of the nodes in the window cover it and a share beyond each end), and the
/// motion averaged over w (average_acceleration) has jerk at most that over w.
struct JerkStepLimits {
  double A, J, share_cap;
};

/// What the solve did: its iterations, and the grid motion's times before and after.
struct JerkSolveReport {
  int iterations = 0;
  double initial_time = 0.0, final_time = 0.0;
  bool within_limits = false;  ///< Whether the iterations reached speeds within every limit.
};

/// The node speeds, from rest to rest, of the grid's motion (constant acceleration in each cell:
/// v² linear in s) of least total time Σ 2·Δs/(v_i + v_{i+1}) with every node under its cap and
/// its cells' caps and above a millionth of the largest (a stop's cap below that is kept), every
/// cell within A and every node's step within the limits. `start` need only be within the caps
/// (it is clamped into them): the iterations begin outside the other limits and end inside. In
/// squared speeds x = v² the time is convex and every limit linear but the steps' shares, which
/// are convex: each iteration bounds a step by J times the share's tangent plane at the current
/// speeds, which lies below the share. Primal–dual interior-point iterations from an infeasible
/// start (each an O(n) pentadiagonal solve), at most `max_iterations`, until the duality gap is
/// 10⁻⁶ of the time and every limit holds to 10⁻⁹ of its scale. Returns `start` when they do
/// not get there (report.within_limits false).
timing_detail::Values jerk_limited_node_speeds(const timing_detail::SpeedGrid& grid,
                                               const timing_detail::Values& start,
                                               const JerkStepLimits& limits, int max_iterations,
                                               JerkSolveReport* report);

}  // namespace flightpath

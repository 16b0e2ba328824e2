// Timing under path limits (build, internal): the speed limit curve on a grid in s (lateral
// acceleration over the path's curvature, key speed limits, a speed bound), the forward–backward
// pass within max_accel that gives the fastest motion under it, its exact timeline pieces, and
// the jerk filter that turns acceleration steps into constant-jerk ramps.
#pragma once

#include <vector>

#include "detail/large_array.hpp"
#include "flightpath/build/timeline_build.hpp"
#include "flightpath/runtime/arc_length.hpp"
#include "flightpath/runtime/timeline.hpp"

namespace flightpath::timing_detail {

/// Values along the grid (one per node or cell): large arrays (see large_array.hpp).
using Values = detail::LargeValues;

/// Nodes s_0 = 0 < ... < s_N = L (every segment join and key distance among them); cell i is
/// [s_i, s_{i+1}]. `cell_cap` the largest speed the lateral limit allows anywhere in the cell
/// (from its curvature bound), `node_cap` the largest speed at each node (the adjacent cells'
/// caps, the speed bound, a key's max_speed there).
struct SpeedGrid {
  Values s, node_cap, cell_cap, cell_curvature;
  /// The smallest cell cap over the cells meeting [s0, s1].
  double min_cell_cap(double s0, double s1) const noexcept;
};

/// The grid for a path of length L. `map` may be null (a straight path: no lateral limit).
/// `key_s` and `key_cap` (infinity where a key has none) give the key speed limits; `bound` is
/// the speed bound everywhere.
SpeedGrid speed_grid(const ArcLengthMap* map, double L, const std::vector<double>& key_s,
                     const std::vector<double>& key_cap, double bound,
                     const std::optional<double>& max_lateral_accel);

/// The largest speeds at the nodes, each at most the node's cap times `scale`, reachable within
/// acceleration A (may be infinite) from the start and to the end, starting and/or ending at rest
/// when asked: the forward–backward pass of time-optimal path parametrization (v² grows at most
/// by 2·A·Δs over a cell, both ways).
Values forward_backward(const SpeedGrid& grid, double A, bool rest_start, bool rest_end,
                        double scale);

/// The grid with node i's cap lowered to the least cap (node or cell) within distance D[i] of it,
/// and each cell's to the least within the larger D of its two nodes of any of its points: a
/// motion under these caps, averaged over a window in which it travels at most D around a place,
/// stays under the original caps there (each averaged speed is a mean of speeds whose places
/// lie within D of the averaged place).
/// With `point_caps` false a node whose cap is below both its cells' (a key's max_speed) keeps its
/// own cap but lowers no other: such a cap is met by with_dwells() instead.
SpeedGrid eroded(const SpeedGrid& grid, const Values& D, bool point_caps = true);
/// A stretch [a, b] of the path (a = b: a key) whose cap is met by a dwell, not by erosion.
struct DwellZone {
  double a, b, cap;
};
/// The grid with the caps within r = c·w (a little more) of each zone [a, b] of cap c lowered to
/// c, nodes added at a − r and b + r. A motion under these caps takes at least w seconds from
/// a − r to a and from b to b + r, so the averaged motion (a mean of positions and speeds over w
/// seconds) is inside [a, b] only while its whole window lies within the zone: its speed there is
/// at most c. The distance is c·w, millimetres at a cap of millimetres per second, where eroding
/// by the distance a faster motion travels in w seconds slows metres. Zones may overlap.
SpeedGrid with_dwells(const SpeedGrid& grid, const std::vector<DwellZone>& zones, double w);
/// The zones of the keys at distances key_s with a cap (key_cap finite).
std::vector<DwellZone> key_zones(const std::vector<double>& key_s,
                                 const std::vector<double>& key_cap);
/// The zones that meet the caps of `grid` better than erosion by D (indexed by its nodes) does,
/// for a motion planned within acceleration A and averaged over windows of at most w seconds,
/// starting from `zones` (the keys'). A cell whose dwell reach 1.01·cap·w is under a quarter of
/// how far erosion would spread its cap (to the farthest node whose window of D reaches it: a
/// narrow dip in the caps, such as a near-cusp's, that the motion around it passes far faster),
/// lowest caps first, is covered by a zone already (the motion braking at A into it is slow
/// enough there that a window's mean speed stays within 0.9 of the cell's cap), joins a nearby
/// zone of a lower cap, or gets its own. All the zones are returned, and in `met` every cell a
/// zone covers: erosion is to leave them to the zones (eroded() reading them as uncapped; their
/// own nodes keep their caps, which it spreads no further without point caps).
std::vector<DwellZone> dwell_zones(const SpeedGrid& grid, const Values& D, double w, double A,
                                   std::vector<DwellZone> zones, std::vector<std::size_t>* met);

/// The grid with each cell longer than 3·D split at D from both ends (the new nodes capped by
/// the cell): eroded by at most D, only the end parts lose speed, the middle keeps the cell's cap.
/// With `as_motion` the node caps are a motion's node speeds at constant acceleration in each
/// cell (v² linear in s, each cell capped by its faster node): the new nodes and parts are capped
/// by that motion, so the split grid's fastest motion is the same.
SpeedGrid split_ends(const SpeedGrid& grid, double D, bool as_motion = false);
/// Whether split_ends(grid, D / 3) would split any cell.
bool has_cells_longer_than(const SpeedGrid& grid, double length);

/// The grid with runs of cells merged, for a solve on fewer nodes, and its cells longer than
/// dt_max at node speeds v (constant acceleration in each cell) split into equal times (at most
/// 64 parts, the new nodes capped by their cell): a run ends at a node whose cap is below its
/// cells' (a key's, a stop), where the cell caps over it would spread by more than the factor
/// `spread`, or where it would take more than dt_max. A merged cell is capped by the least cap
/// over its run (cells and inner nodes) and a node by its merged cells' too, so a motion under
/// the merged grid is under the grid.
SpeedGrid coarsened(const SpeedGrid& grid, const Values& v, double dt_max, double spread);

/// The grid with nodes added where the fastest motion through its nodes at speeds v within A
/// (grid_pieces') changes its acceleration inside a cell (the ends of a peak at the cell's cap or
/// where accelerating and braking meet) and at each distance of `extra` inside a cell, each
/// capped by its cell: that motion is then constant acceleration between nodes, the model of the
/// fastest timing's solve, which so starts from it exactly.
SpeedGrid motion_nodes(const SpeedGrid& grid, const Values& v, double A, std::vector<double> extra);

/// The fastest motion through the nodes at speeds v (from the forward–backward pass within A)
/// under each cell's cap, from time t0: in each cell constant acceleration ±A, or A up to a peak
/// (the cap, or where the two curves meet), cruise, −A down (exactly the pass's v²(s) between
/// the nodes). With A infinite or `lines`, constant acceleration from node to node (the fastest
/// timing's model).
std::vector<Timeline::Piece> grid_pieces(const SpeedGrid& grid, const Values& v, double A,
                                         double t0, bool lines = false);

/// For each node, the farthest from it the fastest motion through the nodes at speeds v
/// (grid_pieces(grid, v, A, 0, lines), at rest before its start and after its end) gets in w
/// seconds, forward or back: max(s(t_i + w) − s_i, s_i − s(t_i − w)). A motion slower at every
/// place travels less in w seconds; a point inside a cell reaches no farther than the cell's
/// nodes' windows together. So these distances bound how far any window of w seconds of a
/// motion under the same or lower caps reaches from a place, as eroded() needs: in a tight turn
/// the motion braking into it reaches far less than its speed times w.
Values motion_reach(const SpeedGrid& grid, const Values& v, double A, double w, bool lines);

/// The acceleration of `pieces` (degree ≤ 2, from rest to rest) averaged over a sliding window
/// of w seconds: each acceleration step becomes a ramp of jerk step/w, speed and distance are
/// averaged alike (so they stay within the bounds they had over every window). The result
/// starts at `pieces`' start time and lasts w longer; cubic pieces.
std::vector<Timeline::Piece> average_acceleration(const std::vector<Timeline::Piece>& pieces,
                                                  double w);

/// The largest acceleration step between consecutive pieces of degree ≤ 2 (and at both ends,
/// from and to zero).
double largest_acceleration_step(const std::vector<Timeline::Piece>& pieces);

}  // namespace flightpath::timing_detail

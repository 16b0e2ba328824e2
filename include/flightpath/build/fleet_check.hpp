// The safety check of a fleet (build half): the certified minimum centre-to-centre distance
// over all pairs and all times, every pair that comes within the separation distance with the
// time intervals it spends there, and each path's peak speeds, acceleration, altitudes and
// geofence exits, all on the built polynomials. README "Fleets" explains the bound.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "flightpath/build/fleet.hpp"
#include "flightpath/runtime/error.hpp"
#include "flightpath/runtime/vec3.hpp"

namespace flightpath {

/// The limits a fleet is checked against. Defaults follow Skybrush Studio's safety check
/// (proximity 3 m, horizontal speed 10 m/s, vertical 2 m/s, acceleration 4 m/s², altitude up to
/// 150 m); z is up. Unset optional limits are not checked.
struct SafetyOptions {
  double separation = 3.0;             ///< Smallest allowed centre-to-centre distance, m.
  double tolerance = 1e-6;             ///< Of `separation`: bound and attained value this close.
  double max_speed_horizontal = 10.0;  ///< m/s.
  double max_speed_up = 2.0;           ///< m/s.
  double max_speed_down = 2.0;         ///< m/s (a positive number).
  double max_accel = 4.0;              ///< Magnitude of the acceleration vector, m/s².
  std::optional<double> min_altitude;  ///< m; the ground is usually below it, so off by default.
  double max_altitude = 150.0;         ///< m.
  /// An axis-aligned box every path must stay inside.
  struct Box {
    Vec3 min = Vec3::Zero(), max = Vec3::Zero();
  };
  std::optional<Box> geofence;
  /// The check's work limit, in units of one bound of a path or of a pair on a time interval
  /// (CheckWork::total(); about 1 µs each on two cores, a 1000-path show of 300 s needs
  /// 5.5·10^6): past it check_fleet() fails with kLimitExceeded at
  /// Location::option("safety.max_work") rather than run on.
  std::size_t max_work = kDefaultMaxWork;
  static constexpr std::size_t kDefaultMaxWork = 50'000'000;
};

/// The closest approach of a pair (or of the whole fleet): `value` is the distance at `time`
/// (attained), `lower_bound` ≤ the distance at every time of the fleet's clock (rounding of the
/// positions included), and value − lower_bound ≤ the tolerance when `certified`.
struct Approach {
  double lower_bound = 0.0, value = 0.0, time = 0.0;
  std::size_t a = 0, b = 0;  ///< Path indices, a < b.
  std::array<Vec3, 2> positions{Vec3::Zero(), Vec3::Zero()};
  bool certified = true;
  /// Why not certified: "rounding" (the positions at the fleet's coordinates are rounded by
  /// more than the tolerance: FleetReport::rounding) or "clock
  /// resolution" (time intervals could not be halved further). Empty when certified.
  std::string reason;
};

/// A pair that comes closer than the separation: its closest approach and the time intervals
/// during which it is closer, each end bracketed to the time the pair takes to close the
/// distance tolerance.
struct PairWithin {
  Approach closest;
  std::vector<std::array<double, 2>> intervals;
};

/// A limit one path exceeds: the peak and when, and the first and last times it is exceeded.
/// `first` and `last` are times where the value is over the limit (attained); the certified
/// bounds hold the quantity within the limit before `first_lower` and after `last_upper`, so the
/// true first time over lies in [first_lower, first] and the last in [last, last_upper] (each
/// at most 1e-6 s wide unless a bound stays open there, e.g. the accel at a hover key).
/// `kind` is "speed_horizontal", "speed_up", "speed_down", "accel", "min_altitude",
/// "max_altitude", "geofence" (value: the largest distance outside the box), or "start_speed" /
/// "end_speed" (the path starts or stops moving at `value` m/s: a step in velocity, limit 0),
/// or "corner" (the path turns a corner at speed: its velocity steps by `value` m/s, limit 0).
struct Violation {
  std::string kind;
  double limit = 0.0, value = 0.0, time = 0.0;
  double first = 0.0, last = 0.0;
  double first_lower = 0.0, last_upper = 0.0;
};

/// One path's peaks on the exact polynomials: the attained values (at times found by dense
/// sampling refined by search and by the bounds' refinement) and certified bounds of the same
/// quantities: the horizontal speed never exceeds bound_speed_horizontal, the altitude stays
/// within [bound_min_altitude, bound_max_altitude], and so on. Unless `uncertified` names it,
/// a bound is within 1e-6 of the larger of its limit and its peak (of 1 when both are below 1)
/// of the attained peak. A limit is violated when the attained peak exceeds it, or when that
/// quantity's bound is uncertified, finite and above it.
struct PathReport {
  double peak_speed_horizontal = 0.0, peak_speed_up = 0.0, peak_speed_down = 0.0;
  double peak_accel = 0.0, min_altitude = 0.0, max_altitude = 0.0;
  double bound_speed_horizontal = 0.0, bound_speed_up = 0.0, bound_speed_down = 0.0;
  double bound_accel = 0.0, bound_min_altitude = 0.0, bound_max_altitude = 0.0;
  /// The largest distance outside the geofence the bounds allow (negative: inside), when set.
  double bound_geofence = 0.0;
  /// The quantities (Violation kinds) whose bound did not close to the tolerance: the work
  /// limit, or a key where the path stops with a zero tangent on a curved segment (P' = 0 makes
  /// the curvature bound infinite there). Empty: every bound is certified.
  std::vector<std::string> uncertified;
  std::size_t intervals = 0;  ///< Time intervals bounded (the work of the bounds).
  std::vector<Violation> violations;
};

/// Counters of the check's work (to compare sizes without timing them).
struct CheckWork {
  std::size_t windows = 0;           ///< Broad-phase time windows, every level of the halving.
  std::size_t candidates = 0;        ///< Pair windows the broad phase could not clear.
  std::size_t pair_intervals = 0;    ///< Pair intervals bounded in the narrow phase.
  std::size_t path_evaluations = 0;  ///< Per-path bounds of the broad phase's windows.
  std::size_t peak_intervals = 0;    ///< Intervals of the per-path peaks' bounds, all paths.
  std::size_t total() const noexcept {
    return path_evaluations + candidates + pair_intervals + peak_intervals;
  }
};

struct FleetReport {
  Approach min_separation;
  std::vector<PairWithin> pairs_within;
  std::vector<PathReport> paths;  ///< One per path, in the fleet's order.
  CheckWork work;
  /// The largest bound on the rounding of one path's evaluated positions, m: the refinement
  /// works to max(tolerance, 8·rounding), and no result is certified below that.
  double rounding = 0.0;
  /// True when some limit is violated (a pair within the separation, a path's limit).
  bool violated() const noexcept;
};

/// Checks `fleet` against `safety` on `workers` threads (0: detail::worker_count()); the report
/// does not depend on the thread count. A fleet of one path has no pair: min_separation's
/// bound and value are then infinite. Errors: kInvalidInput for options out of range
/// (Location::option("safety.NAME")).
Result<FleetReport> check_fleet(const Fleet& fleet, const SafetyOptions& safety,
                                unsigned workers = 0);

/// The plain reference: the smallest distance over all pairs at the times
/// start + k/fps (k = 0, 1, ... up to the end, the end included), all pairs at every frame.
/// What a frame-based check sees; it gives no guarantee between frames.
Approach frame_check(const Fleet& fleet, double fps);

}  // namespace flightpath

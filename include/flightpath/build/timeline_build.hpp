// Building timelines (build half): constant speed, easing ramps, limits and keyframe times
// turned into the polynomial pieces of a runtime Timeline.
#pragma once

#include <optional>
#include <vector>

#include "flightpath/runtime/arc_length.hpp"
#include "flightpath/runtime/error.hpp"
#include "flightpath/runtime/timeline.hpp"

namespace flightpath {

/// How a path is timed (the document's `timing`). With keyframe times these are only limits and the
/// easing of the end key intervals.
struct TimingOptions {
  std::optional<double> speed;     ///< Cruise speed, world units per second (> 0).
  std::optional<double> duration;  ///< Total seconds (> 0).
  enum class Ease { kNone, kIn, kOut, kInOut };
  Ease ease = Ease::kNone;
  /// Seconds of each easing ramp. Default: ease_fraction of the duration (with keyframe times,
  /// of the first or last key interval); with a speed or limits alone and max_accel, the
  /// shortest smoothstep ramp within max_accel.
  std::optional<double> ease_time;
  /// Of the duration, per ramp (with keyframe times: of the first or last key interval, the
  /// one the ramp lies in); 0 < f ≤ 0.5.
  double ease_fraction = 0.25;
  std::optional<double> max_speed;  ///< World units per second.
  /// World units per second². With it the motion starts and ends at rest within the limit: an
  /// end that is not eased ramps at a constant max_accel (with keyframe times, the end key
  /// interval starts or stops at rest).
  std::optional<double> max_accel;
  /// World units per second²: the speed never exceeds sqrt(max_lateral_accel / κ(s)) (the path
  /// slows into tight turns). Needs the path's curvature (the build_timeline overload with a
  /// map) and a speed bound (speed or max_speed).
  std::optional<double> max_lateral_accel;
  /// World units per second³. Like max_accel it makes the motion start and end at rest; ramps
  /// become S-curves (constant-jerk phases, acceleration continuous).
  std::optional<double> max_jerk;
  /// kDefault: the rules above; kFastest: the least total time within every limit and window,
  /// solved with Ceres (needs limits alone: no speed, duration, ease or keyframe times).
  enum class Mode { kDefault, kFastest };
  Mode mode = Mode::kDefault;
};

/// What a key asks of the timing beside the path-wide options (the keyframe's own fields).
struct KeyTiming {
  std::optional<double> max_speed;  ///< World units per second at the key.
  std::optional<double> time_min;   ///< The key is passed no earlier than this, seconds.
  std::optional<double> time_max;   ///< ... and no later than this.
};

/// How a timeline under limits was built (the counterpart of ArcLengthReport).
struct TimingReport {
  int grid_cells = 0;  ///< Cells of the grid in s the speed limit is taken on.
  int iterations = 0;  ///< Ceres iterations (mode fastest with key windows), else 0.
  /// Interior-point iterations of the jerk-limited solve (mode fastest under max_jerk), else 0.
  int interior_point_iterations = 0;
  double initial_cost = 0;  ///< Ceres cost of the warm start (mode fastest with windows).
  double final_cost = 0;    ///< Ceres cost at the end (mode fastest with windows).
  /// Seconds of the motion before any solve: the forward–backward pass's (averaged under a jerk
  /// limit).
  double forward_backward_duration = 0;
  /// Wall seconds of the build: the grid (curvature sampled), the solves (mode fastest: every
  /// windowed round, and the jerk-limited one) and the whole call.
  double grid_seconds = 0, solve_seconds = 0, seconds = 0;
};

/// Times a path of length L (world units). `key_distance` are the keyframes' distances along the
/// path and `key_time` their times (both empty, or equal sizes with strictly increasing times).
/// With times the path passes key i at key_time[i], speed varying smoothly (monotone cubic
/// Hermite of s over t, Steffen 1990: no backing up, no overshoot in s); easing puts a ramp from
/// rest (speed and acceleration zero at the key) of ease_time seconds inside the first and/or
/// last key interval, the rest of that interval chosen for the least acceleration energy.
/// Without times: constant speed or duration, or limits alone (the fastest motion within them),
/// with smoothstep easing ramps and, under max_accel, constant-acceleration ramps at the ends
/// that are not eased. Every limit given holds on the exact pieces (peak speed and acceleration
/// of each polynomial), or the call fails: keyframe times naming the key, a duration too short
/// naming the shortest feasible one. Errors: kInvalidInput with a location in timing or a key.
Result<Timeline> build_timeline(double length, const std::vector<double>& key_distance,
                                const std::vector<double>& key_time, const TimingOptions& options);

/// The same with the path's curvature (from `map`, whose length is the path's) and per-key
/// limits (`key_limits` empty, or one per key distance). Without keyframe times, when
/// max_lateral_accel, a key's max_speed or window, or mode fastest is given, the speed limit
/// v(s) = min(speed bound, key limits, sqrt(max_lateral_accel/κ)) is taken on a grid in s (κ
/// sampled densely in each cell, the cell's largest value plus its spread), and a
/// forward–backward pass within max_accel gives the fastest motion under it (constant
/// acceleration in each cell); under max_jerk that motion's acceleration is averaged over a
/// window of (largest acceleration step)/max_jerk seconds, then checked again on the exact
/// pieces. With keyframe times the limits are checked on the keyed timeline. `report` (may be
/// null) receives the grid and solver figures.
Result<Timeline> build_timeline(const ArcLengthMap& map, const std::vector<double>& key_distance,
                                const std::vector<double>& key_time, const TimingOptions& options,
                                const std::vector<KeyTiming>& key_limits,
                                TimingReport* report = nullptr);

}  // namespace flightpath

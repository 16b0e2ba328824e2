// Building timelines (build half): constant speed, easing ramps, limits and keyframe times
// turned into the polynomial pieces of a runtime Timeline.
#pragma once

#include <optional>
#include <vector>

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

}  // namespace flightpath

// Building timelines (build half): constant speed, easing ramps, limits and keyframe times
// turned into the polynomial pieces of a runtime Timeline.
#pragma once

#include <optional>
#include <vector>

#include "flightpath/runtime/error.hpp"
#include "flightpath/runtime/timeline.hpp"

namespace flightpath {

/// How a path is timed (DESIGN.md `timing`). With keyframe times these are only limits.
struct TimingOptions {
  std::optional<double> speed;     ///< Cruise speed, world units per second (> 0).
  std::optional<double> duration;  ///< Total seconds (> 0).
  enum class Ease { kNone, kIn, kOut, kInOut };
  Ease ease = Ease::kNone;
  /// Seconds of each easing ramp; default ease_fraction of the duration (or, with max_accel,
  /// the shortest ramp within it).
  std::optional<double> ease_time;
  double ease_fraction = 0.25;      ///< Of the duration, per ramp (0 < f ≤ 0.5).
  std::optional<double> max_speed;  ///< World units per second.
  std::optional<double> max_accel;  ///< World units per second².
};

/// Times a path of length L (world units). `key_distance` are the keyframes' distances along the
/// path and `key_time` their times (both empty, or equal sizes with strictly increasing times):
/// with times the path passes key i at key_time[i], speed varying smoothly (monotone cubic
/// Hermite of s over t, Steffen 1990: no backing up, no overshoot in s); otherwise constant
/// speed or duration with optional easing. Limits are checked on the whole curve (not only at
/// samples); keyframe times they make infeasible are an error naming the key. Errors:
/// kInvalidInput with a pointer into /timing or /keyframes.
Result<Timeline> build_timeline(double length, const std::vector<double>& key_distance,
                                const std::vector<double>& key_time, const TimingOptions& options);

}  // namespace flightpath

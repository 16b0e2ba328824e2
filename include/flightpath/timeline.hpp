// Timing (evaluate half, with its builder): distance along the path as a function of time.
// A Timeline is a chain of polynomial pieces s(t) of degree ≤ 4, continuous in s and in speed,
// never decreasing in s.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "flightpath/error.hpp"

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

/// s(t) for t in [0, duration()]: queries clamp t, are const noexcept, allocation-free and
/// thread-safe.
class Timeline {
 public:
  /// One piece: s(t) = Σ c_k τ^k with τ = (t - t_start)/dt ∈ [0, 1].
  struct Piece {
    double t_start = 0.0, dt = 1.0;
    std::array<double, 5> c{};
  };

  Timeline() = default;
  /// Pieces in time order, each starting where the previous ends.
  explicit Timeline(std::vector<Piece> pieces);

  double duration() const noexcept { return duration_; }
  double length() const noexcept { return length_; }
  /// Distance along the path at time t (seconds), world units.
  double distance_at(double t) const noexcept;
  /// ds/dt, world units per second (never negative).
  double speed_at(double t) const noexcept;
  /// d²s/dt², world units per second².
  double acceleration_at(double t) const noexcept;
  /// The earliest time at which the distance reaches s (inverse of distance_at), seconds.
  double time_at_distance(double s) const noexcept;
  const std::vector<Piece>& pieces() const noexcept { return pieces_; }

 private:
  const Piece& piece_at(double t, double* tau) const noexcept;
  std::vector<Piece> pieces_;
  double duration_ = 0.0, length_ = 0.0;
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

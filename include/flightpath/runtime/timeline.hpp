// Timing (runtime): distance along the path as a function of time, evaluated from polynomial
// pieces built by build_timeline() (build/timeline_build.hpp) or loaded from an asset. A
// Timeline is a chain of polynomial pieces s(t) of degree ≤ 4, continuous in s and in speed,
// never decreasing in s. Times are absolute seconds: a path whose first key is at 2 s starts at
// start_time() = 2.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "flightpath/runtime/span.hpp"

namespace flightpath {

/// s(time) for time in [start_time(), end_time()]: queries clamp time, are const noexcept,
/// allocation-free and thread-safe.
class Timeline {
 public:
  /// One piece: s(t) = Σ c_k τ^k with τ = (t - t_start)/dt ∈ [0, 1].
  struct Piece {
    double t_start = 0.0, dt = 1.0;
    std::array<double, 5> c{};
  };

  /// A path that is not timed: no pieces, zero duration.
  Timeline() = default;
  /// Pieces in time order, each starting where the previous ends (dt > 0).
  explicit Timeline(std::vector<Piece> pieces);

  bool empty() const noexcept { return pieces_.empty(); }
  /// Seconds at which the motion starts and ends (absolute, as the keys gave them).
  double start_time() const noexcept { return start_; }
  double end_time() const noexcept { return start_ + duration_; }
  double duration() const noexcept { return duration_; }
  /// The distance reached at the end, world units.
  double length() const noexcept { return length_; }
  /// Distance along the path at time t (seconds), world units.
  double distance_at(double t) const noexcept;
  /// ds/dt, world units per second (never negative).
  double speed_at(double t) const noexcept;
  /// d²s/dt², world units per second².
  double acceleration_at(double t) const noexcept;
  /// d³s/dt³, world units per second³.
  double jerk_at(double t) const noexcept;
  /// The earliest time at which the distance reaches s (the inverse of distance_at), seconds:
  /// a binary search over the pieces, then Newton inside a bracket. O(log pieces). At s ≥
  /// length(), the end of the last piece that moves: a stop that creeps over the last units in
  /// the last place is part of reaching the end, a hold after it is not. Within 4 units in the
  /// last place of a piece's end (or start), that end (the slower of the two when both): the
  /// node the motion reaches there, where near a stop s(t) rounds to s for microseconds.
  double time_at_distance(double s) const noexcept;
  /// The index of the piece holding time t (clamped).
  std::size_t piece_index(double t) const noexcept;
  /// Distance, speed, acceleration and jerk at time t from one piece lookup, starting the search
  /// from piece `*hint` and leaving the piece used there (sorted times: O(1) a step).
  struct Motion {
    double s = 0.0, speed = 0.0, acceleration = 0.0, jerk = 0.0;
  };
  Motion motion_at(double t, std::size_t* hint) const noexcept;
  /// The distance at each t[k] into s[k] and, unless `speed` is empty, the speed into speed[k]:
  /// motion_at's bits without its acceleration and jerk (spans of t's size; `*hint` as for
  /// motion_at). Times running inside one piece share its lookup and are computed together.
  /// Does not allocate.
  void distances_at(Span<const double> t, std::size_t* hint, Span<double> s,
                    Span<double> speed) const noexcept;
  const std::vector<Piece>& pieces() const noexcept { return pieces_; }

 private:
  const Piece& piece_at(double t, double* tau) const noexcept;
  std::size_t walk_to(double t, std::size_t from) const noexcept;
  std::vector<Piece> pieces_;
  std::vector<double> end_distance_;  // Distance at the end of each piece (non-decreasing).
  double start_ = 0.0, duration_ = 0.0, length_ = 0.0;
};

}  // namespace flightpath

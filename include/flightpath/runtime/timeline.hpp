// Timing (runtime): distance along the path as a function of time, evaluated from polynomial
// pieces built by build_timeline() (build/timeline_build.hpp) or loaded from an asset.
// A Timeline is a chain of polynomial pieces s(t) of degree ≤ 4, continuous in s and in speed,
// never decreasing in s.
#pragma once

#include <array>
#include <vector>

namespace flightpath {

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

}  // namespace flightpath

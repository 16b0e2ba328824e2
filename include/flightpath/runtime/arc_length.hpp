// Arc length (evaluate half): quadrature of segment lengths, and the immutable ArcLengthMap
// that turns distance along the path into the curve parameter and back at run time. The map is
// built offline by build_arc_length_map() (arc_length_build.hpp, with Ceres) or loaded from a
// baked file (baked_path.hpp); its queries need neither.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "flightpath/runtime/path.hpp"
#include "flightpath/runtime/span.hpp"

namespace flightpath {

/// Length of segment `segment` of `path` between local parameters t0 ≤ t1 in [0, 1], in world
/// units: 16-point Gauss–Legendre on each piece, pieces halved until halving changes the sum by
/// less than 1e-15 relative (at most 2^20 pieces). Does not allocate.
double segment_arc_length(const Path& path, int segment, double t0 = 0.0, double t1 = 1.0) noexcept;

/// Length of a single Bézier curve between t0 ≤ t1, as above. Does not allocate.
double curve_arc_length(const BezierCurve& curve, double t0 = 0.0, double t1 = 1.0) noexcept;

/// The map s ↔ u of a path. Between consecutive distances s_j < s_{j+1} (an interval, inside
/// one segment) the local parameter is a degree-7 polynomial in x = 2(s - s_j)/(s_{j+1} - s_j)
/// - 1 that interpolates the exact inverse at the eight Chebyshev–Lobatto points; the builder
/// refines intervals until the achieved error, measured between the nodes, is within its
/// tolerance. Immutable; every query is const, noexcept, allocation-free and thread-safe. The
/// map shares ownership of its path.
class ArcLengthMap {
 public:
  /// Degree of the per-interval polynomial t(x).
  static constexpr int kDegree = 7;
  /// One interval: where it starts in s, 2/(its width in s), its segment and the polynomial
  /// coefficients of t(x), lowest degree first.
  struct Interval {
    double s_start = 0.0;
    double inv_half_width = 0.0;
    std::int32_t segment = 0;
    std::array<double, kDegree + 1> coefficients{};
  };

  /// An empty map of a point path at the origin.
  ArcLengthMap();
  /// Assembles a map from its tables; for the builder and the baked-path loader. `intervals`
  /// are sorted by s_start and cover [0, length]; segments of zero length have none.
  ArcLengthMap(std::shared_ptr<const Path> path, double length, std::vector<Interval> intervals);

  /// The path the map belongs to.
  const Path& path() const noexcept { return *path_; }
  const std::shared_ptr<const Path>& shared_path() const noexcept { return path_; }
  /// Total arc length L in world units.
  double length() const noexcept { return length_; }
  /// The intervals (for saving and for reports).
  const std::vector<Interval>& intervals() const noexcept { return intervals_; }

  /// The global parameter u at distance s (world units, clamped to [0, L]). O(log intervals).
  double parameter_at(double s) const noexcept;
  /// The same, starting the search from interval `*hint` and leaving the interval used there:
  /// sorted queries walk forward in O(1) a step.
  double parameter_at(double s, std::size_t* hint) const noexcept;
  /// The distance from the start at global parameter u (clamped to [0, segment_count()]).
  /// O(log intervals).
  double distance_at(double u) const noexcept;
  /// Position, unit tangent and curvature at distance s.
  Vec3 position_at_distance(double s) const noexcept;
  Vec3 tangent_at_distance(double s) const noexcept;
  double curvature_at_distance(double s) const noexcept;

  /// u at each s[k] (any order; sorted input is walked in O(1) per query). Writes
  /// min(s.size(), u.size()) values. Caller owns both spans. Does not allocate.
  void parameters_at(Span<const double> s, Span<double> u) const noexcept;
  /// parameter_at(s[k], hint) at each s[k] into u[k], the same bits (spans of equal size):
  /// distances running inside one interval share its lookup and are computed together. Does
  /// not allocate.
  void parameters_at(Span<const double> s, std::size_t* hint, Span<double> u) const noexcept;
  /// The parameters of u.size() ≥ 2 points equally spaced in arc length, both ends included:
  /// s_k = k·L/(N-1). Caller owns the span. Does not allocate.
  void uniform_parameters(Span<double> u) const noexcept;
  /// Positions of positions.size() ≥ 2 points equally spaced in arc length, both ends
  /// included. Caller owns the span. Does not allocate.
  void uniform_positions(Span<Vec3> positions) const noexcept;

 private:
  size_t interval_index(double s) const noexcept;
  size_t walk_to(double s, size_t from) const noexcept;
  double local_parameter(size_t interval, double s) const noexcept;

  std::shared_ptr<const Path> path_;
  double length_ = 0.0;
  std::vector<double> starts_;  // intervals_[j].s_start, contiguous for the binary search.
  std::vector<Interval> intervals_;
  std::vector<std::int32_t> first_interval_;  // Per segment, then one past the end.
};

}  // namespace flightpath

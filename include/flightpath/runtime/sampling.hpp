// Sampled trajectories (evaluate half): the samples every writer emits.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

#include "flightpath/runtime/arc_length.hpp"
#include "flightpath/runtime/path.hpp"
#include "flightpath/runtime/span.hpp"

namespace flightpath {

/// Samples along a path, one entry per sample in each array (structure of arrays).
struct Samples {
  std::vector<double> u;             ///< Global curve parameter, non-decreasing.
  std::vector<double> s;             ///< Arc length from the start, world units, non-decreasing.
  std::vector<Vec3> position;        ///< World position.
  std::vector<Vec3> tangent;         ///< Unit direction of travel.
  std::vector<double> curvature;     ///< 1/world units.
  std::vector<double> time;          ///< Seconds (empty when the path is not timed).
  std::vector<double> speed;         ///< World units per second (with time).
  std::vector<double> acceleration;  ///< World units per second² (with time).
  std::vector<Eigen::Quaterniond> orientation;  ///< Unit [x, y, z, w] (empty without frames).

  // The motion against its limits, with time.
  std::vector<double> lateral_accel;  ///< speed²·curvature, world units per second².
  std::vector<double> jerk;           ///< d³s/dt³, world units per second³.

  std::size_t size() const noexcept { return u.size(); }
};

/// `per_segment` ≥ 1 samples per segment at t = k/per_segment, k = 0..per_segment-1, then the
/// end of the path once (the seed's "sampled 20 times"): segment_count()·per_segment + 1
/// samples. Allocates the result.
Samples sample_by_parameter(const Path& path, int per_segment);

/// Fills every field of `samples` from its `u` (which must be non-decreasing): s by quadrature,
/// position, tangent, curvature. Allocates the result arrays.
void fill_samples_at_parameters(const Path& path, Samples* samples);

/// Fills every field of `samples` from its `s` (non-decreasing distances in [0, L]): u through
/// the map, then position, tangent, curvature. Allocates the result arrays.
void fill_samples_at_distances(const ArcLengthMap& map, Samples* samples);

/// The allocation-free batch form over spans of equal size, for callers that split the work
/// (an engine's job system, the plan's worker threads): u through the map for each s (sorted
/// runs are fastest), then position, tangent and curvature at u.
void samples_at_distances(const ArcLengthMap& map, Span<const double> s, Span<double> u,
                          Span<Vec3> position, Span<Vec3> tangent, Span<double> curvature) noexcept;

}  // namespace flightpath

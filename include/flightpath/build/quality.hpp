// Quality measures of a flight path against its keyframes (build half), for comparing tangent
// strategies: the swerves, S-curves, loops and overshoot the seed FAQ warns of.
#pragma once

#include <vector>

#include "flightpath/runtime/path.hpp"

namespace flightpath {

struct PathQuality {
  double length = 0.0;  ///< Arc length, world units.
  /// Largest curvature, 1/world units: each segment on its own polynomial at the dense sampling
  /// (both ends included, so a key counts with the one-sided values of both its segments), the
  /// segment's largest interior sample refined to the local maximum. Points where the speed
  /// vanishes (a zero-length handle, a cusp) have no finite curvature and count as 0.
  double max_curvature = 0.0;
  double bending_energy = 0.0;  ///< ∫ κ² ds over the path, 1/world units.
  /// Largest distance of the path from the keyframe polyline (each segment from the chord
  /// between its two keys), world units.
  double max_deviation = 0.0;
  /// Largest distance the path runs past a segment's end keys along that segment's chord
  /// (overshooting the next key, or backing up behind the previous one), world units.
  double overshoot = 0.0;
  int cusps = 0;  ///< Segments whose speed nearly vanishes inside (below 1e-3 of mean).
  int loops = 0;  ///< Segments that cross themselves.
  /// Segments that turn against the keyframe polygon's turn (S-curves), judged on the segment's
  /// own polynomial from its start key to its end key.
  int inflections = 0;
  /// The work done: curvature evaluations (the integrand of the bending energy, the grid and the
  /// peak refinements), for the cost model of `flightpath compare`.
  long long evaluations = 0;
};

/// Measures `path` (segment i joining keys[i] and keys[i+1], wrapping when closed) on a dense
/// sampling of `samples_per_segment` points per segment (≥ 8), the length by the arc-length
/// quadrature (segment_arc_length) and the bending energy by adaptive Gauss–Legendre. Runs on
/// every core, with the same result on any number. Allocates.
PathQuality measure_quality(const Path& path, const std::vector<Vec3>& keys,
                            int samples_per_segment = 256);

}  // namespace flightpath

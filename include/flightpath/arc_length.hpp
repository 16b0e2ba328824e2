// Arc length of Bézier segments by adaptive Gauss–Legendre quadrature (evaluate half).
#pragma once

#include "flightpath/path.hpp"

namespace flightpath {

/// Length of segment `segment` of `path` between local parameters t0 ≤ t1 in [0, 1], in world
/// units: 16-point Gauss–Legendre on each piece, pieces halved until halving changes the sum by
/// less than 1e-15 relative (at most 2^20 pieces). Does not allocate.
double segment_arc_length(const Path& path, int segment, double t0 = 0.0, double t1 = 1.0) noexcept;

/// Length of a single Bézier curve between t0 ≤ t1, as above. Does not allocate.
double curve_arc_length(const BezierCurve& curve, double t0 = 0.0, double t1 = 1.0) noexcept;

}  // namespace flightpath

// Segments that lie on a line (internal; the build's timing reads them): the straight ones, whose
// curvature is 0 however small their derivative gets, and the places where one turns back on
// itself, where the direction of travel reverses with no curvature on either side.
#pragma once

#include <vector>

#include "flightpath/runtime/path.hpp"

namespace flightpath::detail {

/// Segment i lies on a line and runs along it without turning back: its control points on the
/// line through its first and farthest ones to 16 units in the last place of their size, each
/// step along the line's direction (a repeated key's zero handle on a straight line).
bool runs_straight(const Path& path, int segment) noexcept;

/// The parameters u inside segments where the path turns back on itself: a segment on a line
/// (as above) whose derivative along the line changes sign, an out-and-back. (A cusp off a line
/// has a curvature that grows without bound instead, which the lateral caps already read.)
/// Allocates.
std::vector<double> reversals(const Path& path);

}  // namespace flightpath::detail

// Arc-length quadrature against closed forms.
#include "flightpath/arc_length.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace flightpath {
namespace {

TEST(ArcLength, StraightSegmentWithUnevenHandlesHasItsChordLength) {
  // Seed example 5's first segment: a straight line with handles at 1/4 and 3/4.
  const Path p({BezierCurve({Vec3(0, 0, 1), Vec3(0.25, 0, 1), Vec3(0.75, 0, 1), Vec3(1, 0, 1)})});
  EXPECT_NEAR(segment_arc_length(p, 0), 1.0, 1e-15);
}

TEST(ArcLength, QuadraticAgainstItsClosedForm) {
  // B(u) = (2u - 1, (2u - 1)²) is y = x² for x ∈ [-1, 1]; its length is
  // √5 + asinh(2)/2 (∫√(1 + 4x²) dx).
  const BezierCurve c({Vec3(-1, 1, 0), Vec3(0, -1, 0), Vec3(1, 1, 0)});
  const double exact = std::sqrt(5.0) + std::asinh(2.0) / 2.0;
  EXPECT_NEAR(curve_arc_length(c), exact, 1e-14 * exact);
  const Path p({c});
  EXPECT_NEAR(segment_arc_length(p, 0), exact, 1e-14 * exact);
  // Half the curve by symmetry.
  EXPECT_NEAR(segment_arc_length(p, 0, 0.0, 0.5), exact / 2, 1e-14 * exact);
}

TEST(ArcLength, CuspSegmentAgainstClosedForm) {
  // p1 = p2 opposite the chord: B(u) = (3u - 3u², 0, 0)·... moves to x = 3/4 and back.
  // Control points 0, 1, 1, 0 on x: x(u) = 3u(1-u), so the length is 2 · 3/4 = 1.5.
  const Path p({BezierCurve({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 0)})});
  EXPECT_NEAR(segment_arc_length(p, 0), 1.5, 1e-13);
}

}  // namespace
}  // namespace flightpath

// Arc length by adaptive 16-point Gauss–Legendre quadrature.
#include "flightpath/arc_length.hpp"

#include "quadrature.hpp"

namespace flightpath {

double segment_arc_length(const Path& path, int segment, double t0, double t1) noexcept {
  if (path.is_cubic(segment)) {
    const CubicSegment& c = path.cubic(segment);
    return detail::adaptive_integral([&c](double t) { return c.speed(t); }, t0, t1);
  }
  return curve_arc_length(path.segment(segment), t0, t1);
}

double curve_arc_length(const BezierCurve& curve, double t0, double t1) noexcept {
  return detail::adaptive_integral([&curve](double t) { return curve.derivative(t, 1).norm(); }, t0,
                                   t1);
}

}  // namespace flightpath

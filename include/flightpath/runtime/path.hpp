// A flight path: a chain of Bézier segments sharing end points (evaluate half). The global
// parameter u covers [i, i + 1] on segment i, so u runs over [0, segment_count()].
#pragma once

#include <cstdint>
#include <vector>

#include "flightpath/runtime/bezier_curve.hpp"
#include "flightpath/runtime/cubic_segment.hpp"
#include "flightpath/runtime/span.hpp"
#include "flightpath/runtime/vec3.hpp"

namespace flightpath {

/// An immutable piecewise Bézier path. Segments of degree ≤ 3 are evaluated through the cubic
/// power-basis fast path (lower degrees are elevated exactly); higher degrees by de Casteljau.
/// All queries are const, noexcept, allocation-free and thread-safe; u is clamped to
/// [0, segment_count()].
class Path {
 public:
  /// A single point at the origin (one degree-0 segment).
  Path();
  /// Takes the segments in order (at least one; an empty list gives the point path at the
  /// origin). Consecutive segments are expected to share end points (the reader checks it).
  /// `closed` records that the last segment ends where the first begins.
  explicit Path(std::vector<BezierCurve> segments, bool closed = false);

  int segment_count() const noexcept { return static_cast<int>(segments_.size()); }
  bool closed() const noexcept { return closed_; }
  /// The largest parameter, segment_count().
  double u_max() const noexcept { return static_cast<double>(segments_.size()); }
  /// Segment i in its own degree, 0 ≤ i < segment_count().
  const BezierCurve& segment(int i) const noexcept { return segments_[static_cast<size_t>(i)]; }
  /// True when segment i is evaluated by the cubic fast path (degree ≤ 3).
  bool is_cubic(int i) const noexcept { return general_[static_cast<size_t>(i)] < 0; }
  /// Segment i as a cubic; precondition is_cubic(i).
  const CubicSegment& cubic(int i) const noexcept { return cubic_[static_cast<size_t>(i)]; }

  /// Splits a global u into (segment index, local t ∈ [0, 1]); u = segment_count() maps to the
  /// end of the last segment.
  void locate(double u, int* segment, double* t) const noexcept {
    const int n = segment_count();
    if (!(u > 0.0)) {  // Also catches NaN.
      *segment = 0;
      *t = 0.0;
    } else if (u >= n) {
      *segment = n - 1;
      *t = 1.0;
    } else {
      // 0 < u < n: truncation is the floor, and u − ⌊u⌋ is exact.
      *segment = static_cast<int>(u);
      *t = u - *segment;
    }
  }

  /// Position at global u.
  Vec3 position(double u) const noexcept;
  /// d^order B / du^order at global u (order 1..3 use the fast path for cubics). At a join the
  /// segment that starts at u is used.
  Vec3 derivative(double u, int order = 1) const noexcept;
  /// |dB/du| in world units per unit u.
  double speed(double u) const noexcept { return derivative(u, 1).norm(); }
  /// Unit direction of travel at u. Where the speed vanishes (a zero-length handle at a clamped
  /// end, a hairpin key, a cusp; "vanishes" relative to the segment's size, so rounding does not
  /// count as speed) it is the limit direction, from the first derivative that does not vanish:
  /// the direction the path leaves u along, and at u = segment_count() the one it arrives
  /// along. A zero-length segment takes its neighbours' direction; +X for a point path.
  Vec3 tangent(double u) const noexcept;
  /// Curvature in 1/world units (0 where the speed vanishes: no finite limit there unless the
  /// path is straight near u).
  double curvature(double u) const noexcept;

  /// The same queries on segment i at its local t ∈ [0, 1]: at t = 1 this is the end of
  /// segment i (the left side of a join), where the global-u forms give the next segment's start;
  /// tangent_on(i, 1) is the direction the path arrives along there (a limit where the speed
  /// vanishes, as for tangent()).
  Vec3 position_on(int segment, double t) const noexcept;
  Vec3 derivative_on(int segment, double t, int order = 1) const noexcept;
  Vec3 tangent_on(int segment, double t) const noexcept;

  /// The turn at join k, 0 < k < segment_count(): the direction the path leaves the join along
  /// less the one it arrives along (T⁺ − T⁻). A motion passing the join at speed v steps its
  /// velocity by v·|T⁺ − T⁻| (2v at a hairpin); zero at a smooth join.
  Vec3 turn_at(int join) const noexcept;
  /// A corner: a join whose turn is more than rounding (|T⁺ − T⁻| > 1e-9). A motion within an
  /// acceleration limit passes it at rest.
  bool is_corner(int join) const noexcept { return turn_at(join).norm() > 1e-9; }

  /// Positions at each u[k] into out[k]; sizes must match (the shorter is used).
  /// Caller owns both spans. Does not allocate.
  void positions(Span<const double> u, Span<Vec3> out) const noexcept;

  /// The tight box around the whole path. Allocates.
  Box3 bounding_box() const;

 private:
  // The limit direction of travel on segment i at local t (see tangent()); false when every
  // derivative of the segment vanishes.
  bool segment_direction(int i, double t, bool arriving, Vec3* direction) const noexcept;

  std::vector<BezierCurve> segments_;
  std::vector<CubicSegment> cubic_;
  std::vector<std::int32_t> general_;  // -1: cubic fast path; else index into segments_.
  bool closed_ = false;
};

}  // namespace flightpath

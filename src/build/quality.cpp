// Path quality measures for `flightpath compare`.
#include "flightpath/build/quality.hpp"

#include <algorithm>
#include <cmath>

#include "flightpath/runtime/arc_length.hpp"
#include "runtime/quadrature.hpp"

namespace flightpath {
namespace {

double point_segment_distance(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((x - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (x - (a + t * ab)).norm();
}

// Closest distance between segments [p, q] and [r, s] (Lumelsky's clamped solution).
double segment_segment_distance(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s) {
  const Vec3 d1 = q - p, d2 = s - r, w = p - r;
  const double a = d1.dot(d1), e = d2.dot(d2), f = d2.dot(w);
  double t1 = 0.0, t2 = 0.0;
  if (a <= 0.0 && e <= 0.0) return w.norm();
  if (a <= 0.0) {
    t2 = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(w);
    if (e <= 0.0) {
      t1 = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), den = a * e - b * b;
      t1 = den > 0.0 ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
      t2 = (b * t1 + f) / e;
      if (t2 < 0.0) {
        t2 = 0.0;
        t1 = std::clamp(-c / a, 0.0, 1.0);
      } else if (t2 > 1.0) {
        t2 = 1.0;
        t1 = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p + t1 * d1) - (r + t2 * d2)).norm();
}

// One segment evaluated on its own polynomial, t ∈ [0, 1] with both ends one-sided: at a key
// the segment that ends there gives its own values, not the next one's (a G1 join has a jump
// in curvature, and both sides count).
struct SegmentEval {
  const Path& path;
  int i;
  Vec3 position(double t) const noexcept {
    return path.is_cubic(i) ? path.cubic(i).position(t) : path.segment(i).position(t);
  }
  Vec3 derivative(double t, int order) const noexcept {
    return path.is_cubic(i) ? path.cubic(i).derivative_bernstein(t, order)
                            : path.segment(i).derivative(t, order);
  }
  double curvature(double t) const noexcept {
    return path.is_cubic(i) ? path.cubic(i).curvature(t) : path.segment(i).curvature(t);
  }
  bool speed_vanishes(double t) const noexcept {
    if (!path.is_cubic(i)) return derivative(t, 1).norm() == 0.0;
    return path.cubic(i).derivative_vanishes(derivative(t, 1), 1);
  }
};

// The largest value of f on [a, b] near an interior sample that beat its neighbours: golden-
// section search (Kiefer 1953), 60 steps, bracket shrinking by 0.618 each.
template <class F>
double refine_maximum(const F& f, double a, double b, double best) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 60 && b - a > 1e-15; ++it) {
    if (f1 > f2) {
      b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = f(x1);
    } else {
      a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = f(x2);
    }
    best = std::max({best, f1, f2});
  }
  return best;
}

}  // namespace

PathQuality measure_quality(const Path& path, const std::vector<Vec3>& keys,
                            int samples_per_segment) {
  PathQuality q;
  const int n = path.segment_count();
  const int m = std::max(samples_per_segment, 8);
  const size_t nk = keys.size();
  std::vector<Vec3> pts(static_cast<size_t>(m) + 1);
  std::vector<double> kappa(static_cast<size_t>(m) + 1);
  for (int i = 0; i < n; ++i) {
    const SegmentEval seg{path, i};
    const double seg_len = segment_arc_length(path, i);
    q.length += seg_len;
    // Radii beyond 1e9 segment lengths are straight: the rounding of a straight segment's
    // curvature would otherwise drive the adaptive rule to its depth limit everywhere.
    const auto kappa2_speed = [&](double t) {
      const double k = seg.curvature(t);
      if (k * seg_len <= 1e-9) return 0.0;
      return k * k * seg.derivative(t, 1).norm();
    };
    if (seg_len > 0.0)
      q.bending_energy += detail::adaptive_integral(kappa2_speed, 0.0, 1.0, 1e-15 / seg_len);
    // Curvature on the grid t_k = k/m, both ends included. Each sample at least as large as its
    // neighbours is then refined to its local maximum between them (an end sample within its
    // one cell), where the grid could miss the top of a narrow peak; radii beyond 1e9 segment
    // lengths count as straight (rounding).
    double seg_max = 0.0;
    for (int k = 0; k <= m; ++k) {
      kappa[static_cast<size_t>(k)] = seg.curvature(static_cast<double>(k) / m);
      seg_max = std::max(seg_max, kappa[static_cast<size_t>(k)]);
    }
    const double grid_max = seg_max;
    if (grid_max * seg_len > 1e-9) {
      for (int k = 0; k <= m; ++k) {
        const int lo = std::max(k - 1, 0), hi = std::min(k + 1, m);
        const double here = kappa[static_cast<size_t>(k)];
        // A bracket end where the speed vanishes (curvature 0 by convention) borders a point of
        // unbounded curvature, not a peak: no refinement into it.
        if (here < 1e-3 * grid_max || here < kappa[static_cast<size_t>(lo)] ||
            here < kappa[static_cast<size_t>(hi)] ||
            seg.speed_vanishes(static_cast<double>(lo) / m) ||
            seg.speed_vanishes(static_cast<double>(hi) / m))
          continue;
        seg_max = refine_maximum([&](double t) { return seg.curvature(t); },
                                 static_cast<double>(lo) / m, static_cast<double>(hi) / m, seg_max);
      }
    }
    if (std::isfinite(seg_max)) q.max_curvature = std::max(q.max_curvature, seg_max);
    if (nk < 2 || seg_len == 0.0) continue;
    const Vec3& a = keys[static_cast<size_t>(i) % nk];
    const Vec3& b = keys[static_cast<size_t>(i + 1) % nk];
    const Vec3 chord = b - a;
    const double chord_len = chord.norm();
    const Vec3 dir = chord_len > 0.0 ? Vec3(chord / chord_len) : Vec3::Zero();
    // The keyframe polygon's turn at the segment's keys: a segment that bends against it where
    // both ends turn the same way (or the one end that has a neighbour) is an S-curve.
    Vec3 turn_start = Vec3::Zero(), turn_end = Vec3::Zero();
    if (path.closed() || i > 0)
      turn_start = (a - keys[(static_cast<size_t>(i) + nk - 1) % nk]).cross(chord);
    if (path.closed() || static_cast<size_t>(i) + 2 < nk)
      turn_end = chord.cross(keys[static_cast<size_t>(i + 2) % nk] - b);
    Vec3 polygon_turn = turn_start + turn_end;
    if (turn_start.dot(turn_end) < 0.0) polygon_turn = Vec3::Zero();
    const Vec3 axis =
        polygon_turn.squaredNorm() > 0.0 ? Vec3(polygon_turn.normalized()) : Vec3::Zero();
    double min_speed = 1e300;
    bool turned_against = false;
    for (int k = 0; k <= m; ++k) {
      const double t = static_cast<double>(k) / m;
      const Vec3 x = seg.position(t);
      pts[static_cast<size_t>(k)] = x;
      q.max_deviation = std::max(q.max_deviation, point_segment_distance(x, a, b));
      q.overshoot = std::max({q.overshoot, -(x - a).dot(dir), (x - b).dot(dir)});
      const Vec3 d1 = seg.derivative(t, 1);
      const double sp = d1.norm();
      if (k > 0 && k < m) min_speed = std::min(min_speed, sp);
      // Signed curvature about the polygon's turn axis, on this segment's own polynomial up to
      // and including its end key; radii beyond 1e6 chords count as straight.
      if (axis.squaredNorm() > 0.0 && kappa[static_cast<size_t>(k)] > 0.0 &&
          d1.cross(seg.derivative(t, 2)).dot(axis) / (sp * sp * sp) < -1e-6 / chord_len)
        turned_against = true;
    }
    if (min_speed < 1e-3 * seg_len) ++q.cusps;
    if (turned_against) ++q.inflections;
    // A crossing: two non-neighbouring pieces of the sampled segment closer than the sampling
    // could explain (1e-9 of the segment length).
    bool crossed = false;
    for (int k = 0; k < m && !crossed; ++k)
      for (int j = k + 2; j < m && !crossed; ++j)
        if (segment_segment_distance(pts[k], pts[k + 1], pts[j], pts[j + 1]) < 1e-9 * seg_len)
          crossed = true;
    if (crossed) ++q.loops;
  }
  return q;
}

}  // namespace flightpath

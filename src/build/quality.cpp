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

}  // namespace

PathQuality measure_quality(const Path& path, const std::vector<Vec3>& keys,
                            int samples_per_segment) {
  PathQuality q;
  const int n = path.segment_count();
  const int m = std::max(samples_per_segment, 8);
  const size_t nk = keys.size();
  for (int i = 0; i < n; ++i) {
    const double seg_len = segment_arc_length(path, i);
    q.length += seg_len;
    const auto kappa2_speed = [&](double t) {
      const double k = path.curvature(i + t);
      return k * k * path.speed(i + t);
    };
    q.bending_energy += detail::adaptive_integral(kappa2_speed, 0.0, 1.0);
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
    std::vector<Vec3> pts(static_cast<size_t>(m) + 1);
    double min_speed = 1e300;
    bool turned_against = false;
    for (int k = 0; k <= m; ++k) {
      const double u = i + static_cast<double>(k) / m;
      const Vec3 x = path.position(u);
      pts[static_cast<size_t>(k)] = x;
      q.max_curvature = std::max(q.max_curvature, path.curvature(u));
      q.max_deviation = std::max(q.max_deviation, point_segment_distance(x, a, b));
      q.overshoot = std::max({q.overshoot, -(x - a).dot(dir), (x - b).dot(dir)});
      if (k > 0 && k < m) min_speed = std::min(min_speed, path.speed(u));
      // Signed curvature about the polygon's turn axis; radii beyond 1e6 chords are straight.
      const Vec3 d1 = path.derivative(u, 1);
      const double sp = d1.norm();
      const Vec3 bend = d1.cross(path.derivative(u, 2));
      if (polygon_turn.squaredNorm() > 0.0 && sp > 0.0 &&
          bend.dot(polygon_turn.normalized()) / (sp * sp * sp) < -1e-6 / chord_len)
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

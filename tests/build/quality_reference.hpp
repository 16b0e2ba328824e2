// An independent reference for the path measures (tests only): Bézier derivatives from the
// explicit Bernstein basis of each segment's control points, curvature on a dense grid of each
// segment with both ends (the one-sided values at the keys), peaks refined by ternary search,
// and the S-curve rule of quality.hpp applied to those values. It shares no code with
// src/build/quality.cpp or the runtime's evaluators.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "flightpath/runtime/path.hpp"

namespace flightpath::test {

inline double binomial(int n, int k) {
  double b = 1.0;
  for (int j = 1; j <= k; ++j) b = b * (n - k + j) / j;
  return b;
}

// d^r/dt^r of the Bézier curve with control points p: n!/(n−r)! Σ_k Δ^r p_k · b_{k,n−r}(t).
inline Vec3 bernstein_derivative(const std::vector<Vec3>& p, int r, double t) {
  const int n = static_cast<int>(p.size()) - 1;
  if (r > n) return Vec3::Zero();
  std::vector<Vec3> d = p;
  double factor = 1.0;
  for (int j = 0; j < r; ++j) {
    factor *= n - j;
    for (int k = 0; k + 1 < static_cast<int>(d.size()); ++k) d[k] = d[k + 1] - d[k];
    d.pop_back();
  }
  const int m = n - r;
  Vec3 sum = Vec3::Zero();
  for (int k = 0; k <= m; ++k)
    sum += binomial(m, k) * std::pow(t, k) * std::pow(1.0 - t, m - k) * d[static_cast<size_t>(k)];
  return factor * sum;
}

// Curvature |B' × B''| / |B'|³; 0 where the speed is below 1e-12 of the segment's size times
// the degree (the documented convention for points of vanishing speed).
inline double reference_curvature(const std::vector<Vec3>& p, double t) {
  const Vec3 d1 = bernstein_derivative(p, 1, t), d2 = bernstein_derivative(p, 2, t);
  double extent = 0.0;
  for (const Vec3& q : p) extent = std::max(extent, (q - p.front()).norm());
  const double speed = d1.norm();
  if (!(speed > 1e-12 * extent * (static_cast<double>(p.size()) - 1))) return 0.0;
  return d1.cross(d2).norm() / (speed * speed * speed);
}

inline double reference_speed(const std::vector<Vec3>& p, double t) {
  return bernstein_derivative(p, 1, t).norm();
}

// The largest curvature of the path: `per_segment`·refine + 1 grid points a segment (both
// ends), every grid peak refined by ternary search between its neighbours (an end point within
// its one cell).
inline double reference_max_curvature(const Path& path, int per_segment, int refine = 8) {
  double best = 0.0;
  for (int i = 0; i < path.segment_count(); ++i) {
    const std::vector<Vec3>& p = path.segment(i).control_points();
    const int m = per_segment * refine;
    std::vector<double> k(static_cast<size_t>(m) + 1);
    for (int j = 0; j <= m; ++j) k[static_cast<size_t>(j)] = reference_curvature(p, double(j) / m);
    const double grid = *std::max_element(k.begin(), k.end());
    best = std::max(best, grid);
    for (int j = 0; j <= m; ++j) {
      const int lo = std::max(j - 1, 0), hi = std::min(j + 1, m);
      if (k[j] < k[lo] || k[j] < k[hi] || k[j] < 1e-3 * grid) continue;
      double a = double(lo) / m, b = double(hi) / m;
      if (reference_speed(p, a) == 0.0 || reference_speed(p, b) == 0.0) continue;
      for (int it = 0; it < 200 && b - a > 1e-15; ++it) {
        const double x1 = a + (b - a) / 3, x2 = b - (b - a) / 3;
        if (reference_curvature(p, x1) < reference_curvature(p, x2))
          a = x1;
        else
          b = x2;
      }
      best = std::max(best, reference_curvature(p, 0.5 * (a + b)));
    }
  }
  return best;
}

// Segments whose signed curvature about the keyframe polygon's turn axis falls below
// −1e-6/chord somewhere on the grid t = k/per_segment, k = 0..per_segment, of the segment's own
// polynomial (quality.hpp, `inflections`).
inline int reference_s_curves(const Path& path, const std::vector<Vec3>& keys, int per_segment) {
  const size_t nk = keys.size();
  int count = 0;
  for (int i = 0; i < path.segment_count(); ++i) {
    if (nk < 2) break;
    const std::vector<Vec3>& p = path.segment(i).control_points();
    const Vec3 a = keys[size_t(i) % nk], b = keys[size_t(i + 1) % nk], chord = b - a;
    Vec3 turn_start = Vec3::Zero(), turn_end = Vec3::Zero();
    if (path.closed() || i > 0) turn_start = (a - keys[(size_t(i) + nk - 1) % nk]).cross(chord);
    if (path.closed() || size_t(i) + 2 < nk) turn_end = chord.cross(keys[size_t(i + 2) % nk] - b);
    if (turn_start.dot(turn_end) < 0.0) continue;
    const Vec3 turn = turn_start + turn_end;
    if (turn.norm() == 0.0 || chord.norm() == 0.0) continue;
    const Vec3 axis = turn.normalized();
    bool against = false;
    for (int k = 0; k <= per_segment && !against; ++k) {
      const double t = double(k) / per_segment;
      if (reference_curvature(p, t) == 0.0) continue;
      const Vec3 d1 = bernstein_derivative(p, 1, t), d2 = bernstein_derivative(p, 2, t);
      const double s = d1.norm();
      against = d1.cross(d2).dot(axis) / (s * s * s) < -1e-6 / chord.norm();
    }
    count += against ? 1 : 0;
  }
  return count;
}

}  // namespace flightpath::test

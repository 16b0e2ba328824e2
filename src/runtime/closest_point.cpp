// Closest point by branch and bound over convex hulls, then Newton on (B - q)·B' = 0.
#include "flightpath/runtime/closest_point.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace flightpath {
namespace {

struct Best {
  double d2 = std::numeric_limits<double>::infinity();
  double u = 0.0;
  Vec3 p = Vec3::Zero();
  void offer(double u_new, const Vec3& x, const Vec3& q) {
    const double d2_new = (x - q).squaredNorm();
    if (d2_new < d2 || (d2_new == d2 && u_new < u)) {
      d2 = d2_new;
      u = u_new;
      p = x;
    }
  }
};

double box_distance2(const Vec3& q, const Vec3* pts, int count) {
  Vec3 lo = pts[0], hi = pts[0];
  for (int k = 1; k < count; ++k) {
    lo = lo.cwiseMin(pts[k]);
    hi = hi.cwiseMax(pts[k]);
  }
  const Vec3 d = (lo - q).cwiseMax(q - hi).cwiseMax(Vec3::Zero());
  return d.squaredNorm();
}

// Newton on f(t) = (B(t) - q)·B'(t) inside [a, b], keeping a bracket when f changes sign.
template <class Eval>
void newton(const Eval& eval, double a, double b, double t, int segment, const Vec3& q,
            Best* best) {
  for (int it = 0; it < 32; ++it) {
    Vec3 x, d1, d2;
    eval(t, &x, &d1, &d2);
    best->offer(segment + t, x, q);
    const double f = (x - q).dot(d1);
    const double df = d1.squaredNorm() + (x - q).dot(d2);
    if (!(df > 0.0)) break;
    const double next = std::clamp(t - f / df, a, b);
    if (std::abs(next - t) <= 1e-16) break;
    t = next;
  }
}

}  // namespace

ClosestPoint closest_point(const Path& path, const Vec3& q) noexcept {
  Best best;
  const int n = path.segment_count();
  // Seed the bound with the segments' ends and middles.
  for (int i = 0; i < n; ++i)
    for (double t : {0.0, 0.5, 1.0}) best.offer(i + t, path.position(i + t), q);

  struct Piece {
    std::array<Vec3, 4> p;
    double a, b;
  };
  std::array<Piece, 64> stack;
  constexpr double kLeaf = 1.0 / 256;
  for (int i = 0; i < n; ++i) {
    if (path.is_cubic(i)) {
      const CubicSegment& c = path.cubic(i);
      const auto eval = [&c](double t, Vec3* x, Vec3* d1, Vec3* d2) {
        *x = c.position(t);
        *d1 = c.first_derivative(t);
        *d2 = c.second_derivative(t);
      };
      int top = 0;
      stack[top++] = {c.control_points(), 0.0, 1.0};
      while (top > 0) {
        const Piece piece = stack[--top];
        // The piece lies in the box of its control points (convex hull property).
        if (box_distance2(q, piece.p.data(), 4) > best.d2) continue;
        const double m = 0.5 * (piece.a + piece.b);
        if (piece.b - piece.a <= kLeaf || top + 2 > static_cast<int>(stack.size())) {
          newton(eval, piece.a, piece.b, m, i, q, &best);
          continue;
        }
        // de Casteljau at the middle: the two halves' control points.
        const auto& p = piece.p;
        const Vec3 p01 = 0.5 * (p[0] + p[1]), p12 = 0.5 * (p[1] + p[2]), p23 = 0.5 * (p[2] + p[3]);
        const Vec3 p012 = 0.5 * (p01 + p12), p123 = 0.5 * (p12 + p23);
        const Vec3 mid = 0.5 * (p012 + p123);
        best.offer(i + m, c.position(m), q);
        stack[top++] = {{mid, p123, p23, p[3]}, m, piece.b};
        stack[top++] = {{p[0], p01, p012, mid}, piece.a, m};
      }
    } else {
      // Higher degrees: |B(t) - B(m)| ≤ M |t - m| with M = n·max|P_{k+1} - P_k| (the hodograph's
      // control polygon bounds the speed), so a piece is discarded when
      // |B(m) - q| - M·(b - a)/2 exceeds the best distance.
      const BezierCurve& c = path.segment(i);
      const auto& cp = c.control_points();
      double lip = 0.0;
      for (size_t k = 0; k + 1 < cp.size(); ++k) lip = std::max(lip, (cp[k + 1] - cp[k]).norm());
      lip *= c.degree();
      const auto eval = [&c](double t, Vec3* x, Vec3* d1, Vec3* d2) {
        *x = c.position(t);
        *d1 = c.derivative(t, 1);
        *d2 = c.derivative(t, 2);
      };
      struct Range {
        double a, b;
      };
      std::array<Range, 64> ranges;
      int top = 0;
      ranges[top++] = {0.0, 1.0};
      while (top > 0) {
        const Range r = ranges[--top];
        const double m = 0.5 * (r.a + r.b);
        const Vec3 x = c.position(m);
        best.offer(i + m, x, q);
        const double lower = (x - q).norm() - lip * 0.5 * (r.b - r.a);
        if (lower > 0.0 && lower * lower > best.d2) continue;
        if (r.b - r.a <= kLeaf / 4 || top + 2 > static_cast<int>(ranges.size())) {
          newton(eval, r.a, r.b, m, i, q, &best);
          continue;
        }
        ranges[top++] = {m, r.b};
        ranges[top++] = {r.a, m};
      }
    }
  }
  return {best.u, std::sqrt(best.d2), best.p};
}

}  // namespace flightpath

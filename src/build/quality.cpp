// Path quality measures for `flightpath compare`.
#include "flightpath/build/quality.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "detail/parallel.hpp"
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
  // The first two derivatives and the curvature at t, each the value the segment's own
  // derivative and curvature queries give (the same operations, so the same bits), from one
  // evaluation of the hodograph on a cubic.
  struct Local {
    Vec3 d1, d2;
    double kappa;
  };
  Local local(double t) const noexcept {
    if (!path.is_cubic(i)) {
      const BezierCurve& b = path.segment(i);
      return {b.derivative(t, 1), b.derivative(t, 2), b.curvature(t)};
    }
    const CubicSegment& c = path.cubic(i);
    Local l{c.hodograph(t), c.derivative_bernstein(t, 2), 0.0};
    const double speed = l.d1.norm();
    if (!c.norm_vanishes(speed, 1)) l.kappa = l.d1.cross(l.d2).norm() / (speed * speed * speed);
    return l;
  }
  double curvature(double t) const noexcept { return local(t).kappa; }
  bool speed_vanishes(double t) const noexcept {
    if (!path.is_cubic(i)) return path.segment(i).derivative(t, 1).norm() == 0.0;
    return path.cubic(i).derivative_vanishes(path.cubic(i).hodograph(t), 1);
  }
};

// The 16-point Gauss–Legendre rule on [a, b] (runtime/quadrature.hpp's nodes and order of
// summation), its 16 evaluations made in one batch call f(t, values, 16) so that they run side
// by side rather than one after another.
template <class F>
double gauss16_batch(const F& f, double a, double b) noexcept {
  constexpr int kHalf = static_cast<int>(detail::kGaussNodes.size());
  const double h = 0.5 * (b - a), m = 0.5 * (a + b);
  double t[2 * kHalf], y[2 * kHalf];
  for (int k = 0; k < kHalf; ++k)
    t[2 * k] = m - h * detail::kGaussNodes[k], t[2 * k + 1] = m + h * detail::kGaussNodes[k];
  f(t, y, 2 * kHalf);
  double sum = 0.0;
  for (int k = 0; k < kHalf; ++k) sum += detail::kGaussWeights[k] * (y[2 * k] + y[2 * k + 1]);
  return sum * h;
}

// ∫_0^1 f by adaptive Gauss–Legendre on an explicit stack, as detail::adaptive_integral, with a
// piece accepted when its halves agree with it to kHalvesAgreement of the whole (or its share
// of `abs_tolerance`). The halves are then far more exact than that agreement (the rule gains
// about 2^-32 a halving where the integrand is smooth): on a 1000-segment random walk, every
// strategy's total was within 1.2e-15 of a long-double reference, as with halves agreeing to
// 1e-15, at 0.7 of the evaluations (README, "Tangent strategies").
constexpr double kHalvesAgreement = 1e-11;
template <class F>
double adaptive_gauss(const F& f, double abs_tolerance) noexcept {
  struct Piece {
    double a, b, whole;
    int depth;
  };
  std::array<Piece, 64> stack;
  const double first = gauss16_batch(f, 0.0, 1.0);
  if (!std::isfinite(first)) return first;
  const double scale = std::abs(first);
  int top = 0;
  stack[top++] = {0.0, 1.0, first, 0};
  double total = 0.0;
  while (top > 0) {
    const Piece p = stack[--top];
    const double m = 0.5 * (p.a + p.b);
    const double left = gauss16_batch(f, p.a, m), right = gauss16_batch(f, m, p.b);
    const double error = std::abs(left + right - p.whole);
    if (!(error > std::max(kHalvesAgreement * scale, abs_tolerance * (p.b - p.a))) ||
        p.depth >= 20 || top + 2 > static_cast<int>(stack.size())) {
      total += left + right;
      continue;
    }
    stack[top++] = {m, p.b, right, p.depth + 1};
    stack[top++] = {p.a, m, left, p.depth + 1};
  }
  return total;
}

// The largest value of f on [a, b] near an interior sample that beat its neighbours: Brent's
// minimization of −f (Brent 1973, ch. 5: parabolic steps, golden sections when they fail) to
// a bracket of 1e-9 of the cell, where a smooth maximum's value has converged to rounding
// (its error goes as the square of the distance). Returns the largest value seen or `best`.
template <class F>
double refine_maximum(const F& f, double a, double b, double best) {
  constexpr double kGolden = 0.3819660112501051;  // (3 − √5)/2
  const double tol = 1e-9 * (b - a);
  double x = a + kGolden * (b - a), w = x, v = x;
  double fx = -f(x), fw = fx, fv = fx;
  best = std::max(best, -fx);
  double d = 0.0, e = 0.0;
  for (int it = 0; it < 100; ++it) {
    const double m = 0.5 * (a + b);
    if (std::abs(x - m) <= 2.0 * tol - 0.5 * (b - a)) break;
    bool golden = true;
    if (std::abs(e) > tol) {
      const double r = (x - w) * (fx - fv);
      double q = (x - v) * (fx - fw);
      double p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p;
      q = std::abs(q);
      if (std::abs(p) < std::abs(0.5 * q * e) && p > q * (a - x) && p < q * (b - x)) {
        e = d;
        d = p / q;
        const double u = x + d;
        if (u - a < 2.0 * tol || b - u < 2.0 * tol) d = x < m ? tol : -tol;
        golden = false;
      }
    }
    if (golden) {
      e = (x < m ? b : a) - x;
      d = kGolden * e;
    }
    const double u = std::abs(d) >= tol ? x + d : x + (d > 0.0 ? tol : -tol);
    const double fu = -f(u);
    best = std::max(best, -fu);
    if (fu <= fx) {
      (u < x ? b : a) = x;
      v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw, w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  return best;
}

// The measures of one segment, combined over the path in segment order.
struct SegmentQuality {
  double length = 0.0, max_curvature = 0.0, bending_energy = 0.0, max_deviation = 0.0,
         overshoot = 0.0;
  bool cusp = false, loop = false, inflection = false;
  long long evaluations = 0;
};

// Scratch arrays of one thread.
struct Scratch {
  std::vector<Vec3> pts;
  std::vector<SegmentEval::Local> local;
};

SegmentQuality measure_segment(const Path& path, int i, const std::vector<Vec3>& keys, int m,
                               Scratch* scratch) {
  SegmentQuality q;
  std::vector<Vec3>& pts = scratch->pts;
  std::vector<SegmentEval::Local>& local = scratch->local;
  const size_t nk = keys.size();
  const SegmentEval seg{path, i};
  const double seg_len = segment_arc_length(path, i);
  q.length = seg_len;
  long long evaluations = 0;
  // Radii beyond 1e9 segment lengths are straight: the rounding of a straight segment's
  // curvature would otherwise drive the adaptive rule to its depth limit everywhere.
  const auto kappa2_speed = [&](const double* t, double* y, int count) {
    evaluations += count;
    for (int j = 0; j < count; ++j) {
      const SegmentEval::Local l = seg.local(t[j]);
      y[j] = l.kappa * seg_len <= 1e-9 ? 0.0 : l.kappa * l.kappa * l.d1.norm();
    }
  };
  // On a cubic of a size well inside the double range the same integrand as
  // |B' × B''|² / |B'|⁵ with the straight and vanishing-speed tests squared, its differences
  // hoisted: one square root and one division an evaluation.
  if (seg_len > 0.0 && path.is_cubic(i) && path.cubic(i).extent() > 1e-30) {
    const CubicSegment& c = path.cubic(i);
    const auto& p = c.control_points();
    const Vec3 e0 = p[1] - p[0], e1 = p[2] - p[1], e2 = p[3] - p[2];
    const Vec3 f0 = e1 - e0, f1 = e2 - e1;
    const double vanishing = 1e-12 * c.extent() * 3.0;  // CubicSegment::norm_vanishes, order 1.
    const double vanishing2 = vanishing * vanishing, straight = 1e-18 / (seg_len * seg_len);
    const auto cubic_kappa2_speed = [&](const double* t, double* y, int count) {
      evaluations += count;
      for (int j = 0; j < count; ++j) {
        const double u = t[j], v = 1.0 - u;
        const Vec3 d1(detail::cubic_hodograph(e0.x(), e1.x(), e2.x(), u),
                      detail::cubic_hodograph(e0.y(), e1.y(), e2.y(), u),
                      detail::cubic_hodograph(e0.z(), e1.z(), e2.z(), u));
        const Vec3 d2 = 6.0 * (v * f0 + u * f1);
        const double s2 = d1.squaredNorm(), c2 = d1.cross(d2).squaredNorm();
        y[j] = !(s2 > vanishing2) || c2 <= straight * (s2 * s2 * s2)
                   ? 0.0
                   : c2 / (s2 * s2 * std::sqrt(s2));
      }
    };
    q.bending_energy = adaptive_gauss(cubic_kappa2_speed, 1e-15 / seg_len);
  } else if (seg_len > 0.0) {
    q.bending_energy = adaptive_gauss(kappa2_speed, 1e-15 / seg_len);
  }
  // Curvature on the grid t_k = k/m, both ends included. Each sample at least as large as its
  // neighbours is then refined to its local maximum between them (an end sample within its
  // one cell), where the grid could miss the top of a narrow peak; radii beyond 1e9 segment
  // lengths count as straight (rounding).
  double seg_max = 0.0;
  for (int k = 0; k <= m; ++k) {
    local[static_cast<size_t>(k)] = seg.local(static_cast<double>(k) / m);
    seg_max = std::max(seg_max, local[static_cast<size_t>(k)].kappa);
  }
  evaluations += m + 1;
  const auto kappa = [&](int k) { return local[static_cast<size_t>(k)].kappa; };
  const double grid_max = seg_max;
  if (grid_max * seg_len > 1e-9) {
    for (int k = 0; k <= m; ++k) {
      const int lo = std::max(k - 1, 0), hi = std::min(k + 1, m);
      const double here = kappa(k);
      // A bracket end where the speed vanishes (curvature 0 by convention) borders a point of
      // unbounded curvature, not a peak: no refinement into it.
      if (here < 1e-3 * grid_max || here < kappa(lo) || here < kappa(hi) ||
          seg.speed_vanishes(static_cast<double>(lo) / m) ||
          seg.speed_vanishes(static_cast<double>(hi) / m))
        continue;
      // An end sample whose curvature falls into its cell is the cell's maximum (the search
      // would close in on the end itself): the peak of a near-stop at a key.
      if (k == 0 || k == m) {
        ++evaluations;
        const double inside = seg.curvature(k == 0 ? 1e-6 / m : 1.0 - 1e-6 / m);
        if (inside <= here) continue;
      }
      seg_max = refine_maximum(
          [&](double t) {
            ++evaluations;
            return seg.curvature(t);
          },
          static_cast<double>(lo) / m, static_cast<double>(hi) / m, seg_max);
    }
  }
  q.evaluations = evaluations;
  if (std::isfinite(seg_max)) q.max_curvature = seg_max;
  if (nk < 2 || seg_len == 0.0) return q;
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
  for (int k = 0; k <= m; ++k) {
    const double t = static_cast<double>(k) / m;
    const Vec3 x = seg.position(t);
    pts[static_cast<size_t>(k)] = x;
    q.max_deviation = std::max(q.max_deviation, point_segment_distance(x, a, b));
    q.overshoot = std::max({q.overshoot, -(x - a).dot(dir), (x - b).dot(dir)});
    const SegmentEval::Local& l = local[static_cast<size_t>(k)];
    const double sp = l.d1.norm();
    if (k > 0 && k < m) min_speed = std::min(min_speed, sp);
    // Signed curvature about the polygon's turn axis, on this segment's own polynomial up to
    // and including its end key; radii beyond 1e6 chords count as straight.
    if (axis.squaredNorm() > 0.0 && l.kappa > 0.0 &&
        l.d1.cross(l.d2).dot(axis) / (sp * sp * sp) < -1e-6 / chord_len)
      q.inflection = true;
  }
  q.cusp = min_speed < 1e-3 * seg_len;
  // A crossing: two non-neighbouring pieces of the sampled segment closer than the sampling
  // could explain (1e-9 of the segment length). When the samples advance along the chord by
  // more than twice that at every step, no two non-neighbouring pieces come that close (their
  // projections on the chord are a whole step apart): the search over all pairs is skipped.
  bool advancing = chord_len > 0.0;
  for (int k = 0; k < m && advancing; ++k)
    advancing =
        (pts[static_cast<size_t>(k) + 1] - pts[static_cast<size_t>(k)]).dot(dir) > 2e-9 * seg_len;
  for (int k = 0; k < m && !advancing && !q.loop; ++k)
    for (int j = k + 2; j < m && !q.loop; ++j)
      if (segment_segment_distance(pts[k], pts[k + 1], pts[j], pts[j + 1]) < 1e-9 * seg_len)
        q.loop = true;
  return q;
}

}  // namespace

namespace {

// One segment's measures as a path's (its flags as counts of one).
PathQuality as_path_quality(const SegmentQuality& s) {
  PathQuality q;
  q.length = s.length;
  q.bending_energy = s.bending_energy;
  q.max_curvature = s.max_curvature;
  q.max_deviation = s.max_deviation;
  q.overshoot = s.overshoot;
  q.cusps = s.cusp;
  q.loops = s.loop;
  q.inflections = s.inflection;
  q.evaluations = s.evaluations;
  return q;
}

// Adds a part's measures to the whole: sums of the integrals and counts, maxima of the rest.
void accumulate(PathQuality* q, const PathQuality& p) {
  q->length += p.length;
  q->bending_energy += p.bending_energy;
  q->max_curvature = std::max(q->max_curvature, p.max_curvature);
  q->max_deviation = std::max(q->max_deviation, p.max_deviation);
  q->overshoot = std::max(q->overshoot, p.overshoot);
  q->cusps += p.cusps;
  q->loops += p.loops;
  q->inflections += p.inflections;
  q->evaluations += p.evaluations;
}

}  // namespace

PathQuality measure_quality(const Path& path, const std::vector<Vec3>& keys,
                            int samples_per_segment) {
  const int n = path.segment_count();
  const int m = std::max(samples_per_segment, 8);
  // Segments in blocks of a fixed size, on every core; the blocks' sums are added in order, so
  // the result does not depend on the number of threads.
  constexpr int kBlock = 4096;
  const int blocks = (n + kBlock - 1) / kBlock;
  std::vector<PathQuality> partial(static_cast<size_t>(blocks));
  const unsigned workers = std::min<unsigned>(detail::worker_count(), std::max(blocks, 1));
  detail::for_each_range(static_cast<size_t>(blocks), workers, [&](unsigned, size_t lo, size_t hi) {
    Scratch scratch{std::vector<Vec3>(static_cast<size_t>(m) + 1),
                    std::vector<SegmentEval::Local>(static_cast<size_t>(m) + 1)};
    for (size_t blk = lo; blk < hi; ++blk) {
      PathQuality& q = partial[blk];
      const int end = std::min(n, static_cast<int>(blk + 1) * kBlock);
      for (int i = static_cast<int>(blk) * kBlock; i < end; ++i) {
        accumulate(&q, as_path_quality(measure_segment(path, i, keys, m, &scratch)));
      }
    }
  });
  PathQuality q;
  for (const PathQuality& p : partial) accumulate(&q, p);
  return q;
}

}  // namespace flightpath

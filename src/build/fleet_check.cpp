// The fleet's safety check. The separation bound (README "Fleets"): a path's position is the
// composition p(t) = P_k(u_j(s(t))) of three polynomials: s(t) a timeline piece (degree ≤ 4),
// u_j(s) the arc-length map's interval polynomial (degree 7 in x = 2(s − s_j)/w_j − 1) and P_k
// the Bézier segment it lands in. The bounds are of that composition (what every output
// evaluates), not of an ideal arc-length curve, so the map's own error never enters them. On a
// time interval [t0, t1] of width h, centre tm:
//  - s(t) ∈ [s_min, s_max], ṡ ≤ V, |s̈| ≤ S from the convex hulls of the restricted
//    timeline polynomials' Bernstein coefficients;
//  - where [s_min, s_max] lies in one map interval j: u, u' and u'' are bounded the same way
//    on the x range, |P'| and |P''| on the u range (P'' is linear on a cubic; the hodograph's
//    hull otherwise), so |dp/ds| ≤ Λ = max|P'|·max|u'| and
//    |p̈| = |P''(u'ṡ)² + P'(u''ṡ² + u's̈)| ≤ A = max|P''|(Λ_u V)² + max|P'|(max|u''| V² +
//    max|u'| S). First order: every p(t) lies within ρ = Λ·max(s(tm) − s_min, s_max − s(tm))
//    of p(tm). Second order (ṗ continuous: no start or stop at speed inside), by Taylor,
//    d(t) ≥ min over |τ| ≤ h/2 of |Δp(tm) + Δṗ(tm) τ| − (A_i + A_j) h²/8. Both shrink with h
//    (the second quadratically), so the refinement converges to the rounding floor below.
//  - third order, inside one timeline piece as well (p̈ continuous): |p⃛| ≤ J from the same
//    hulls and u''', s⃛, and Δp lies within (J_i + J_j)h³/124 of the quadratic through its
//    values at t0, tm and t1, whose norm's square, a quartic, has a Bernstein hull. Only the
//    relative motion enters besides J: paths turning together (concentric arcs 1 mm apart)
//    certify on long windows, where the second order's (A_i + A_j)h²/8 asked for 10^-5 s.
//  - across map intervals only the first order holds, from the map's verified error ε (the
//    true arc length at the map's parameter is within ε of s): |p(a) − p(b)| ≤ |a − b| + 2ε.
// Every bound also carries the rounding of evaluating positions at the path's scale (its
// coordinates, lengths, times and parameter count times 64 machine epsilons, per path); the
// check refines to tolerance max(requested, 8 × the largest such term), and reports the result
// as not certified when that floor is above the requested tolerance. A broad phase over time
// windows (spheres of radius ρ, a sweep along the widest axis) keeps the pair windows that
// could come close; branch and bound halves them, best lower bound first, until the best
// attained value is within the tolerance of every remaining bound.
#include "flightpath/build/fleet_check.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <queue>

#include "detail/parallel.hpp"

namespace flightpath {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kUnit = std::numeric_limits<double>::epsilon();
// The rounding term's multiple of the unit roundoff (Horner and de Casteljau chains of the
// three polynomials each lose a few units; 64 covers them with a margin).
constexpr double kRoundingUnits = 64.0;
// The broad phase's leaf windows: halved until no path's distance along its curve strays more
// than this fraction of the threshold (or of the part of its radius no halving shrinks) from
// the window's centre.
constexpr double kLeafSpread = 0.25;
// Paths a sphere is compared with along the sweep axis, at a window that is still to be halved,
// before the path is kept without looking further (a crowd of large spheres costs n·this).
constexpr std::size_t kTouchScan = 8;
// A window where at least this many paths, and nine in ten of its paths, come within the
// threshold of another is swept before it is halved (a trial sweep, in broad_phase). Two: a
// pair or a small crowd moving together costs what a large one does (the trial costs at most
// the pairs the leaves would sweep, about twice over the levels).
constexpr std::size_t kDenseWindow = 2;
// The per-path peaks' bounds are refined to this fraction of the larger of the limit and the
// peak (of 1 m, m/s or m/s² when both are smaller), in at most this many intervals a quantity.
constexpr double kPeakTolerance = 1e-6;
constexpr std::size_t kMaxPeakIntervals = 20'000;
// The first and last times over a limit are certified to within this many seconds (or the
// clock's resolution), in at most kMaxPeakIntervals bounds each.
constexpr double kViolationWidth = 1e-6;

// p(τ) = Σ_{k≤n} c_k τ^k (n ≤ 7) restricted to τ ∈ [a, b] ⊂ [−1, 1]: the range of p over
// it, from the convex hull of the Bernstein coefficients of p(a + (b − a)σ), σ ∈ [0, 1],
// widened by the rounding of the conversion (every intermediate is at most 2^k |c_k|).
std::pair<double, double> poly_range(const double* c, int n, double a, double b) {
  static constexpr double kBinomial[8][8] = {
      {1, 0, 0, 0, 0, 0, 0, 0},    {1, 1, 0, 0, 0, 0, 0, 0},    {1, 2, 1, 0, 0, 0, 0, 0},
      {1, 3, 3, 1, 0, 0, 0, 0},    {1, 4, 6, 4, 1, 0, 0, 0},    {1, 5, 10, 10, 5, 1, 0, 0},
      {1, 6, 15, 20, 15, 6, 1, 0}, {1, 7, 21, 35, 35, 21, 7, 1}};
  const double w = b - a;
  double q[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  double scale = 0.0, two = 1.0;
  for (int k = 0; k <= n; ++k, two *= 2) scale += two * std::fabs(c[k]);
  // w^j by repeated products (at most 7 roundings, within the pad below; pow is most of the
  // check's time otherwise).
  double wpow = 1.0;
  for (int j = 0; j <= n; ++j, wpow *= w) {
    double sum = 0.0, apow = 1.0;
    for (int k = j; k <= n; ++k) {
      sum += kBinomial[k][j] * c[k] * apow;
      apow *= a;
    }
    q[j] = sum * wpow;
  }
  double lo = kInf, hi = -kInf;
  for (int i = 0; i <= n; ++i) {
    double bi = 0.0;
    for (int j = 0; j <= i; ++j) bi += kBinomial[i][j] / kBinomial[n][j] * q[j];
    lo = std::min(lo, bi), hi = std::max(hi, bi);
  }
  const double pad = 32 * kUnit * scale * (n + 1) + 1e-300;
  return {lo - pad, hi + pad};
}

double abs_max(const std::pair<double, double>& r) {
  return std::max(std::fabs(r.first), std::fabs(r.second));
}

double horner(const double* c, int n, double x) {
  double v = c[n];
  for (int k = n - 1; k >= 0; --k) v = v * x + c[k];
  return v;
}

// Calls fn(piece, a, e) for each timeline piece meeting [ta, tb), with [a, e] the part of its
// local parameter inside it (nonempty).
template <class F>
void for_each_piece_part(const Timeline& tl, double ta, double tb, const F& fn) {
  const auto& pieces = tl.pieces();
  for (std::size_t k = tl.piece_index(ta); k < pieces.size(); ++k) {
    const Timeline::Piece& piece = pieces[k];
    if (piece.t_start >= tb) break;
    const double a = std::clamp((ta - piece.t_start) / piece.dt, 0.0, 1.0);
    const double e = std::clamp((tb - piece.t_start) / piece.dt, 0.0, 1.0);
    if (e > a) fn(piece, a, e);
  }
}

// The check's work, shared by every phase and thread: one unit is one bound of a cubic path or
// of a pair of them on a time interval; a path of higher degree counts its weight a bound (what
// its de Casteljau evaluations cost against a cubic's), a pair the larger weight of its two.
// Spending past the limit stops every loop; the check then fails (whether it does depends only on
// the fleet, not on the threads: a loop stops only once the total is already over the limit).
struct Budget {
  std::size_t limit = 0;
  std::atomic<std::size_t> used{0};
  bool spend(std::size_t n) { return used.fetch_add(n, std::memory_order_relaxed) + n <= limit; }
  bool exhausted() const { return used.load(std::memory_order_relaxed) > limit; }
};

// What the check needs to know about one path once.
struct PathInfo {
  const Trajectory* tr = nullptr;
  double eps = 0.0;    // Bound on the map's error (the first order across map intervals).
  double round = 0.0;  // Bound on |computed p(t) − exact composition p(t)|, any t.
  double join = 0.0;   // Largest step in ṡ at a timeline piece join (the coefficients' rounding).
  bool jumps_at_start = false, jumps_at_end = false;  // Velocity steps from or to rest.
  std::vector<double> m2;      // Per segment: max |P''| over the segment (hull of its hodograph).
  std::vector<double> m3;      // Per segment: max |P'''| (hull of the third derivative's points).
  std::vector<double> starts;  // The map intervals' first distances.
  std::size_t weight = 1;      // Units of work a bound of this path counts (path_weight).
};

// A bound of a path costs about its state's evaluation, which de Casteljau makes d(d+1)/2 steps
// for degree d: measured, a bound on degree-255 segments takes about 30 times a cubic's, and
// up to degree 44 the rest of a bound's work hides the difference.
std::size_t path_weight(const Path& path) {
  std::size_t degree = 0;
  for (int i = 0; i < path.segment_count(); ++i)
    degree = std::max(degree, static_cast<std::size_t>(path.segment(i).degree()));
  return 1 + degree * (degree + 1) / 2000;
}

std::size_t pair_weight(const PathInfo& a, const PathInfo& b) {
  return std::max(a.weight, b.weight);
}

PathInfo make_info(const Trajectory& tr) {
  PathInfo info;
  info.tr = &tr;
  const Path& path = tr.path();
  info.weight = path_weight(path);
  const int n = path.segment_count();
  double extent = 0.0, m1 = 0.0;
  info.m2.assign(static_cast<std::size_t>(n), 0.0);
  info.m3.assign(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    const BezierCurve& seg = path.segment(i);
    for (const Vec3& p : seg.control_points()) extent = std::max(extent, p.cwiseAbs().maxCoeff());
    if (seg.degree() >= 1) {
      const BezierCurve first = seg.derivative_curve(1);
      for (const Vec3& p : first.control_points()) m1 = std::max(m1, p.norm());
    }
    if (seg.degree() >= 2) {
      const BezierCurve second = seg.derivative_curve(2);
      double m = 0.0;
      for (const Vec3& p : second.control_points()) m = std::max(m, p.norm());
      info.m2[static_cast<std::size_t>(i)] = m;
    }
    if (seg.degree() >= 3) {
      const BezierCurve third = seg.derivative_curve(3);
      double m = 0.0;
      for (const Vec3& p : third.control_points()) m = std::max(m, p.norm());
      info.m3[static_cast<std::size_t>(i)] = m * (1 + 1e-12);
    }
  }
  for (const ArcLengthMap::Interval& iv : tr.map().intervals()) info.starts.push_back(iv.s_start);
  // The build verifies the map to 1e-12·L; the bound takes 100 times that.
  info.eps = 1e-10 * tr.length() + 1e-300;
  // Rounding: of s(t) (its coefficients' size, and of τ at the clock's magnitude times the
  // speed), of u (its parameter count: global u = segment + local) and of P at the
  // coordinates' magnitude. Steps at piece joins: s's add to the pointwise term.
  const auto& pieces = tr.timeline().pieces();
  double s_scale = 0.0, speed = 0.0, s_step = 0.0;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const Timeline::Piece& p = pieces[k];
    double sum = 0.0, end = 0.0, rate_end = 0.0;
    for (int c = 0; c <= 4; ++c) {
      sum += std::fabs(p.c[static_cast<std::size_t>(c)]);
      end += p.c[static_cast<std::size_t>(c)];
      rate_end += c * p.c[static_cast<std::size_t>(c)];
    }
    s_scale = std::max(s_scale, sum);
    const double d1[4] = {p.c[1], 2 * p.c[2], 3 * p.c[3], 4 * p.c[4]};
    speed = std::max(speed, abs_max(poly_range(d1, 3, 0.0, 1.0)) / p.dt);
    if (k + 1 < pieces.size()) {
      const Timeline::Piece& q = pieces[k + 1];
      s_step = std::max(s_step, std::fabs(end - q.c[0]));
      info.join = std::max(info.join, std::fabs(rate_end / p.dt - q.c[1] / q.dt));
    }
  }
  const double clock = std::max(std::fabs(tr.start_time()), std::fabs(tr.end_time()));
  info.round =
      kRoundingUnits * kUnit * (extent + s_scale + tr.length() + clock * speed + m1 * (n + 2.0)) +
      4 * s_step + 1e-300;
  info.jumps_at_start = tr.timeline().speed_at(tr.start_time()) > 0.0;
  info.jumps_at_end = tr.timeline().speed_at(tr.end_time()) > 0.0;
  return info;
}

// One path on one time interval.
struct Bound {
  Vec3 p = Vec3::Zero();  // The computed position at the centre.
  Vec3 v = Vec3::Zero();  // ṗ at the centre (used with a finite accel only).
  double rho = 0.0;       // First-order radius, rounding included.
  double spread = 0.0;    // How far s strays from s(tm) on the interval (what halving shrinks).
  double vmax = 0.0;      // max ṡ.
  double accel = kInf;    // A; infinite where the second order is invalid.
  double extra = 0.0;     // What the second order adds for this path: rounding, steps.
  // The third order (bound_pair): the computed positions at t0 and t1, a bound J on |p⃛| over
  // the interval, infinite where p̈ is not continuous on it (a timeline piece join, a start or
  // stop, a map interval or segment change, the runtime's clamp of u), and how far a computed
  // position may lie from the smooth composition (rounding), with the path's speed bound Λ·V.
  Vec3 p0 = Vec3::Zero(), p1 = Vec3::Zero();
  double jerk = kInf;
  double err3 = 0.0;
  double speed = 0.0;
};

// With `second_order` false only the first-order part from the s range and ε (accel stays
// infinite): what the broad phase needs for every path, the rest being computed for the paths
// of swept pairs.
Bound bound_path(const PathInfo& info, double t0, double t1, bool second_order = true) {
  const Trajectory& tr = *info.tr;
  const Timeline& tl = tr.timeline();
  const ArcLengthMap& map = tr.map();
  const double L = tr.length();
  const double start = tr.start_time(), end = tr.end_time();
  const double tm = 0.5 * (t0 + t1), h = t1 - t0;
  Bound b;
  const double sm = tl.distance_at(tm);
  b.p = map.position_at_distance(sm);
  const bool moving_at_tm = tm > start && tm < end;
  double smin = sm, smax = sm, sddot = 0.0, sdddot = 0.0;
  int parts = 0;
  const double ta = std::max(t0, start), tb = std::min(t1, end);
  if (t0 <= start) smin = std::min(smin, 0.0);
  if (t1 >= end) smax = std::max(smax, L);
  if (ta < tb) {
    for_each_piece_part(tl, ta, tb, [&](const Timeline::Piece& piece, double a, double e) {
      const auto s = poly_range(piece.c.data(), 4, a, e);
      smin = std::min(smin, s.first), smax = std::max(smax, s.second);
      const double d1[4] = {piece.c[1], 2 * piece.c[2], 3 * piece.c[3], 4 * piece.c[4]};
      b.vmax = std::max(b.vmax, abs_max(poly_range(d1, 3, a, e)) / piece.dt);
      const double d2[3] = {2 * piece.c[2], 6 * piece.c[3], 12 * piece.c[4]};
      sddot = std::max(sddot, abs_max(poly_range(d2, 2, a, e)) / (piece.dt * piece.dt));
      if (second_order) {
        const double d3[2] = {6 * piece.c[3], 24 * piece.c[4]};
        sdddot =
            std::max(sdddot, abs_max(poly_range(d3, 1, a, e)) / (piece.dt * piece.dt * piece.dt));
      }
      ++parts;
    });
  }
  smin = std::clamp(smin, 0.0, L), smax = std::clamp(smax, 0.0, L);
  const double spread = std::max(sm - smin, smax - sm);
  b.spread = spread;
  b.rho = spread + 2 * info.eps + 2 * info.round;
  if (!second_order) return b;
  if (b.vmax == 0.0) {  // ṡ ≡ 0: s and so p hold still on the whole interval.
    b.rho = b.extra = b.err3 = 2 * info.round;
    b.accel = b.jerk = 0.0;
    b.p0 = b.p1 = b.p;
    return b;
  }
  const bool start_inside = t0 < start && start < t1, end_inside = t0 < end && end < t1;
  if ((start_inside && info.jumps_at_start) || (end_inside && info.jumps_at_end)) return b;
  // The map interval holding the whole s range, if one does.
  if (info.starts.empty()) return b;
  const auto at = std::upper_bound(info.starts.begin(), info.starts.end(), smin);
  const std::size_t j =
      at == info.starts.begin() ? 0 : static_cast<std::size_t>(at - info.starts.begin()) - 1;
  if (j + 1 < info.starts.size() && !(smax < info.starts[j + 1])) return b;
  const ArcLengthMap::Interval& iv = map.intervals()[j];
  const double w = iv.inv_half_width;
  const double dx = 8 * kUnit * (1.0 + smax * w);  // Rounding of x.
  const auto x_of = [&](double s) { return (s - iv.s_start) * w - 1.0; };
  const double xa = std::clamp(x_of(smin) - dx, -1.0, 1.0);
  const double xb = std::clamp(x_of(smax) + dx, -1.0, 1.0);
  const double xm = std::clamp(x_of(sm), -1.0, 1.0);
  const double* c = iv.coefficients.data();
  double d1[7], d2[6];
  for (int k = 0; k < 7; ++k) d1[k] = (k + 1) * c[k + 1];
  for (int k = 0; k < 6; ++k) d2[k] = (k + 1) * (k + 2) * c[k + 2];
  const auto ur = poly_range(c, 7, xa, xb);
  // The runtime clamps the local parameter to [0, 1] and maps s ≤ 0 and s ≥ L to the path's
  // ends: `over` is how far the polynomial strays from that (a step the bound adds).
  double over = std::max({0.0, -ur.first, ur.second - 1.0});
  if (smin <= 0.0) over = std::max(over, std::fabs(horner(c, 7, -1.0)));
  if (smax >= L) over = std::max(over, std::fabs(horner(c, 7, 1.0) - 1.0));
  if (over > 1e-9) return b;
  const double la = std::clamp(ur.first, 0.0, 1.0), lb = std::clamp(ur.second, 0.0, 1.0);
  const double u1 = abs_max(poly_range(d1, 6, xa, xb)) * w;
  const double u2 = abs_max(poly_range(d2, 5, xa, xb)) * w * w;
  const Path& path = tr.path();
  const int k = iv.segment;
  double m2 = info.m2[static_cast<std::size_t>(k)];
  // A cubic's P'' is linear in u: its largest norm on [la, lb] is at an end.
  if (path.segment(k).degree() <= 3)
    m2 = std::max(path.derivative_on(k, la, 2).norm(), path.derivative_on(k, lb, 2).norm()) *
         (1 + 1e-12);
  const double m1 =
      path.derivative_on(k, 0.5 * (la + lb), 1).norm() * (1 + 1e-12) + m2 * 0.5 * (lb - la);
  const double lip = m1 * u1;
  const double step = 2 * m1 * over;
  b.rho = std::min(b.rho, lip * spread * (1 + 1e-12) + 2 * info.round + step);
  const double V = b.vmax;
  b.accel = (m2 * (u1 * V) * (u1 * V) + m1 * (u2 * V * V + u1 * sddot)) * (1 + 1e-12);
  if (moving_at_tm) {
    const double um = std::clamp(horner(c, 7, xm), 0.0, 1.0);
    b.v = tl.speed_at(tm) * horner(d1, 6, xm) * w * path.derivative_on(k, um, 1);
  }
  b.extra = 2 * info.round + step + lip * info.join * h + 1e-12 * b.v.norm() * h;
  // p⃛ = P'''g'³ + 3P''g'g'' + P'g''' with g = u∘s: g' = u'ṡ, g'' = u''ṡ² + u's̈,
  // g''' = u'''ṡ³ + 3u''ṡs̈ + u's⃛. Only inside one timeline piece, with the path moving on the
  // whole interval (s̈ may step at a join, at the start and at the stop) and s strictly inside
  // (0, L), where the runtime does not clamp it. Where the runtime clamps u (by `over` ≤ 1e-9)
  // the bound is of the unclamped cubic, within `step` of it, its P' and P'' widened by what
  // P'' and the constant P''' add over that reach.
  if (parts == 1 && ta == t0 && tb == t1 && smin > 0.0 && smax < L &&
      (over == 0.0 || path.segment(k).degree() <= 3)) {
    double d3[5];
    for (int q = 0; q < 5; ++q) d3[q] = (q + 1) * (q + 2) * (q + 3) * c[q + 3];
    const double u3 = abs_max(poly_range(d3, 4, xa, xb)) * w * w * w;
    const double g1 = u1 * V, g2 = u2 * V * V + u1 * sddot;
    const double g3 = u3 * V * V * V + 3 * u2 * V * sddot + u1 * sdddot;
    const double m3 = info.m3[static_cast<std::size_t>(k)];
    const double m2e = m2 + m3 * over, m1e = m1 + m2e * over;
    b.jerk = (m3 * g1 * g1 * g1 + 3 * m2e * g1 * g2 + m1e * g3) * (1 + 1e-12);
    b.p0 = map.position_at_distance(tl.distance_at(t0));
    b.p1 = map.position_at_distance(tl.distance_at(t1));
    // tm is the rounded midpoint: Δp there may differ from Δp at the exact one by the speed
    // times half a unit of |tm|.
    b.speed = m1e * u1 * V * (1 + 1e-12);
    b.err3 = 2 * info.round + step + b.speed * kUnit * std::fabs(tm);
  }
  return b;
}

struct PairBound {
  double lb = 0.0, value = 0.0, ub = 0.0;
};

PairBound bound_pair(const Bound& a, const Bound& b, double h) {
  const Vec3 d = a.p - b.p;
  PairBound r;
  r.value = d.norm();
  r.lb = r.value - a.rho - b.rho;
  r.ub = r.value + a.rho + b.rho;
  if (std::isfinite(a.accel) && std::isfinite(b.accel)) {
    const Vec3 w = a.v - b.v;
    const double half = 0.5 * h;
    const double ww = w.squaredNorm();
    const double tau = ww > 0.0 ? std::clamp(-d.dot(w) / ww, -half, half) : 0.0;
    const double near = (d + w * tau).norm();
    const double far = std::max((d + w * half).norm(), (d - w * half).norm());
    const double rest = (a.accel + b.accel) * h * h / 8 + a.extra + b.extra +
                        4 * kUnit * (r.value + std::sqrt(ww) * half);
    r.lb = std::max(r.lb, near - rest);
    r.ub = std::min(r.ub, far + rest);
  }
  if (std::isfinite(a.jerk) && std::isfinite(b.jerk)) {
    // Third order, from the relative motion alone: Q(σ) = d + wσ + cσ², σ ∈ [−1, 1], the
    // quadratic through the computed Δp at t0, tm and t1. The smooth Δp differs from the
    // quadratic through its exact values by |ω(t)|/6·max|Δp⃛| (ω = (t − t0)(t − tm)(t − t1),
    // the divided difference is an average of Δp⃛), at most (J_a + J_b)h³/(72√3) ≤ …h³/124,
    // and that quadratic from Q by the Lebesgue constant 5/4 times the values' errors. Two
    // paths turning together (concentric arcs) keep Δp's three values close to a constant,
    // which the Bernstein hull of |Q|², a quartic in σ, sees; the sum of the accelerations
    // never enters.
    const Vec3 d0 = a.p0 - b.p0, d1 = a.p1 - b.p1;
    const Vec3 w = 0.5 * (d1 - d0), c = 0.5 * (d1 + d0) - d;
    const double q[5] = {d.squaredNorm(), 2 * d.dot(w), w.squaredNorm() + 2 * d.dot(c),
                         2 * w.dot(c), c.squaredNorm()};
    const auto range = poly_range(q, 4, -1.0, 1.0);
    const double size = d.norm() + w.norm() + c.norm();
    // The coefficients' rounding (products of the vectors' norms), and of d0, d, d1 and of w, c.
    const double qerr = 8 * kUnit * size * size;
    const double values = d0.norm() + r.value + d1.norm();
    const double rest = 1.25 * (a.err3 + b.err3 + 8 * kUnit * values) +
                        (a.jerk + b.jerk) * h * h * h / 124 + 4 * kUnit * size;
    const double near = std::sqrt(std::max(0.0, range.first - qerr));
    const double far = std::sqrt(std::max(0.0, range.second + qerr));
    r.lb = std::max(r.lb, near - rest);
    r.ub = std::min(r.ub, far + rest);
  }
  return r;
}

// A pair on a time interval, for the branch and bound.
struct Item {
  double lb = 0.0, t0 = 0.0, t1 = 0.0;
  std::uint32_t a = 0, b = 0;
  double value = 0.0, ub = kInf;  // The distance at the centre, and its upper bound.
};
struct ByLowerBound {
  bool operator()(const Item& x, const Item& y) const {
    if (x.lb != y.lb) return x.lb > y.lb;
    if (x.t0 != y.t0) return x.t0 > y.t0;
    if (x.a != y.a) return x.a > y.a;
    return x.b > y.b;
  }
};

// The best attained value so far, with a deterministic order among equal values.
struct Best {
  double value = kInf, time = 0.0;
  std::uint32_t a = 0, b = 0;
  void offer(double v, double t, std::uint32_t i, std::uint32_t j) {
    if (v < value || (v == value && (t < time || (t == time && (i < a || (i == a && j < b))))))
      value = v, time = t, a = i, b = j;
  }
  void offer(const Best& o) { offer(o.value, o.time, o.a, o.b); }
};

// Branch and bound over `items` (each with its lower bound): halves the item of lowest bound
// until every bound is within `tol` of the best attained value. `floor` is a lower bound for
// everything outside the items. Returns the best and sets `*lower`; stops early when `budget`
// runs out (the check then fails).
Best branch_and_bound(const std::vector<PathInfo>& info, std::vector<Item> items, Best best,
                      double floor, double tol, double clock, double* lower, Budget* budget,
                      std::size_t* evaluated) {
  // Intervals are halved down to 1e-12 of the time (of 1 s near t = 0, of the show's duration
  // when it is shorter: a show of a nanosecond has its own scale).
  const double scale = std::min(1.0, clock);
  double frontier = floor;
  std::priority_queue<Item, std::vector<Item>, ByLowerBound> heap(ByLowerBound{}, std::move(items));
  std::size_t count = 0;
  while (!heap.empty()) {
    const Item top = heap.top();
    if (top.lb >= best.value - tol) break;
    heap.pop();
    const double h = top.t1 - top.t0;
    const double mid = 0.5 * (top.t0 + top.t1);
    if (!(h > 1e-12 * std::max(scale, std::fabs(mid))) || !(mid > top.t0 && mid < top.t1)) {
      frontier = std::min(frontier, top.lb);  // Cannot be halved further.
      continue;
    }
    const PathInfo& ia = info[top.a];
    const PathInfo& ib = info[top.b];
    const std::size_t weight = pair_weight(ia, ib);
    if (!budget->spend(2 * weight)) break;
    for (int side = 0; side < 2; ++side) {
      const double t0 = side == 0 ? top.t0 : mid, t1 = side == 0 ? mid : top.t1;
      const Bound ba = bound_path(ia, t0, t1), bb = bound_path(ib, t0, t1);
      const PairBound pb = bound_pair(ba, bb, t1 - t0);
      count += weight;
      best.offer(pb.value, 0.5 * (t0 + t1), top.a, top.b);
      if (pb.lb < best.value - tol)
        heap.push(Item{pb.lb, t0, t1, top.a, top.b, pb.value, pb.ub});
      else
        frontier = std::min(frontier, pb.lb);
    }
  }
  if (!heap.empty()) frontier = std::min(frontier, heap.top().lb);
  *lower = std::min(frontier, best.value);
  *evaluated += count;
  return best;
}

// The broad phase of one window: every pair whose first-order bound is below `threshold`,
// with its full bound; `keep` says which to return.
struct WindowResult {
  Best best;
  double dropped = kInf;  // Smallest lower bound of the swept pairs not kept.
  std::vector<Item> kept;
  std::size_t swept = 0;   // Units of work of the swept pairs.
  bool unsettled = false;  // A trial sweep stopped at a pair that needs refining.
};

// Both of a pair window's bounds are within the tolerance of its value: halving may tighten
// them, but where the tolerance is the rounding floor it cannot decide anything more.
bool at_tolerance(double lb, double value, double ub, double tol) {
  return lb >= value - tol && ub <= value + tol;
}

// A pair's window needs no halving in the broad phase: wholly inside or wholly outside the
// separation, or its bounds within the tolerance of its value both ways. What the leaf keeps
// (every pair below the separation or the best value less the tolerance) the branch and bound
// refines, best first.
bool settled(const Item& it, double separation, double tol) {
  return it.ub < separation || it.lb >= separation || at_tolerance(it.lb, it.value, it.ub, tol);
}

// Sorts `paths` along the axis of widest spread of their spheres' centres (by the spheres'
// low ends): the order both sweeps below walk.
int sort_along_axis(const std::vector<Bound>& bounds, std::vector<std::uint32_t>* paths) {
  Vec3 lo = Vec3::Constant(kInf), hi = Vec3::Constant(-kInf);
  for (std::uint32_t i : *paths) lo = lo.cwiseMin(bounds[i].p), hi = hi.cwiseMax(bounds[i].p);
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  std::sort(paths->begin(), paths->end(), [&](std::uint32_t x, std::uint32_t y) {
    const double lx = bounds[x].p[axis] - bounds[x].rho, ly = bounds[y].p[axis] - bounds[y].rho;
    return lx != ly ? lx < ly : x < y;
  });
  return axis;
}

// The broad phase of one leaf window over `paths` (their first-order bounds in `*bounds`,
// indexed by path): every pair whose first-order bound is below `threshold`, with its full
// bound; the kept ones are those below the separation or the best value less the tolerance.
// A `trial` sweep stops at the first pair that is not settled.
WindowResult sweep_window(const std::vector<PathInfo>& info, double t0, double t1, double threshold,
                          double separation, double tol, std::vector<std::uint32_t> paths,
                          std::vector<Bound>* bounds, Budget* budget, bool trial = false) {
  const std::size_t n = paths.size();
  std::vector<char> full(info.size(), 0);
  const auto complete = [&](std::uint32_t i) {
    if (!full[i]) (*bounds)[i] = bound_path(info[i], t0, t1), full[i] = 1;
  };
  const int axis = sort_along_axis(*bounds, &paths);
  const auto low = [&](std::uint32_t i) { return (*bounds)[i].p[axis] - (*bounds)[i].rho; };
  WindowResult r;
  std::vector<Item> swept;
  const double h = t1 - t0, tm = 0.5 * (t0 + t1);
  for (std::size_t x = 0; x < n; ++x) {
    const std::uint32_t i = paths[x];
    const double reach = (*bounds)[i].p[axis] + (*bounds)[i].rho + threshold;
    for (std::size_t y = x + 1; y < n; ++y) {
      const std::uint32_t j = paths[y];
      if (low(j) >= reach) break;
      if (((*bounds)[i].p - (*bounds)[j].p).norm() - (*bounds)[i].rho - (*bounds)[j].rho >=
          threshold)
        continue;
      const std::size_t weight = pair_weight(info[i], info[j]);
      if (!budget->spend(weight)) return r;
      r.swept += weight;
      const std::uint32_t a = std::min(i, j), b = std::max(i, j);
      complete(a), complete(b);
      const PairBound pb = bound_pair((*bounds)[a], (*bounds)[b], h);
      r.best.offer(pb.value, tm, a, b);
      swept.push_back(Item{pb.lb, t0, t1, a, b, pb.value, pb.ub});
      if (trial && !settled(swept.back(), separation, tol)) {
        r.unsettled = true;
        return r;
      }
    }
  }
  for (const Item& item : swept) {
    if (item.lb < separation || item.lb < r.best.value - tol)
      r.kept.push_back(item);
    else
      r.dropped = std::min(r.dropped, item.lb);
  }
  std::sort(r.kept.begin(), r.kept.end(),
            [](const Item& x, const Item& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  return r;
}

// A window of the broad phase still to be looked at, with the paths that may come within the
// threshold of another one in it.
struct Window {
  double t0 = 0.0, t1 = 0.0;
  std::vector<std::uint32_t> paths;
};

// The paths of `paths` whose sphere comes within `threshold` of another's (first-order bounds in
// `bounds`), a superset: a path whose scan along the axis meets more than kTouchScan spheres
// before it is settled is kept, and so are the paths within its reach.
std::vector<std::uint32_t> touching(const std::vector<Bound>& bounds,
                                    std::vector<std::uint32_t> paths, double threshold) {
  const int axis = sort_along_axis(bounds, &paths);
  const std::size_t n = paths.size();
  std::vector<double> lows(n);
  for (std::size_t x = 0; x < n; ++x) lows[x] = bounds[paths[x]].p[axis] - bounds[paths[x]].rho;
  std::vector<char> keep(n, 0);
  std::size_t keep_to = 0;  // Every index below it is kept.
  for (std::size_t x = 0; x < n; ++x) {
    if (x < keep_to) keep[x] = 1;
    const Bound& bi = bounds[paths[x]];
    const double reach = bi.p[axis] + bi.rho + threshold;
    std::size_t scanned = 0;
    for (std::size_t y = x + 1; y < n && lows[y] < reach; ++y) {
      if (scanned++ == kTouchScan) {
        keep[x] = 1;
        const auto end =
            std::lower_bound(lows.begin() + static_cast<std::ptrdiff_t>(y), lows.end(), reach);
        keep_to = std::max(keep_to, static_cast<std::size_t>(end - lows.begin()));
        break;
      }
      const Bound& bj = bounds[paths[y]];
      if ((bi.p - bj.p).norm() - bi.rho - bj.rho < threshold) keep[x] = keep[y] = 1;
    }
  }
  std::vector<std::uint32_t> out;
  for (std::size_t x = 0; x < n; ++x)
    if (keep[x]) out.push_back(paths[x]);
  std::sort(out.begin(), out.end());
  return out;
}

// The broad phase: the show is halved, level by level, keeping in each half only the paths
// whose spheres come within the threshold of another's, until no kept path's distance strays
// more than kLeafSpread·threshold from the window's centre (or the window cannot be halved);
// each such leaf is swept for its pairs. The windows follow the motion where paths are close,
// not the clock: a show of 10^15 s costs what its geometry asks, and empty stretches and
// lonely paths drop out at the first level that separates them.
std::vector<WindowResult> broad_phase(const std::vector<PathInfo>& info, double t_begin,
                                      double t_end, double threshold, double separation, double tol,
                                      unsigned workers, Budget* budget, CheckWork* work) {
  std::vector<Window> level(1);
  level[0].t0 = t_begin, level[0].t1 = t_end;
  level[0].paths.resize(info.size());
  std::iota(level[0].paths.begin(), level[0].paths.end(), 0u);
  std::vector<WindowResult> results;
  struct Out {
    bool leaf = false;
    WindowResult result;
    std::vector<std::uint32_t> kept;
    std::size_t tried = 0;  // Units of a dense window's sweep that did not make it a leaf.
  };
  while (!level.empty() && !budget->exhausted()) {
    std::vector<Out> outs(level.size());
    std::size_t evaluations = 0;
    for (const Window& w : level)
      for (std::uint32_t i : w.paths) evaluations += info[i].weight;
    work->windows += level.size();
    work->path_evaluations += evaluations;
    if (!budget->spend(evaluations)) break;
    detail::for_each_range(
        level.size(), std::min<unsigned>(workers, static_cast<unsigned>(level.size())),
        [&](unsigned, std::size_t lo, std::size_t hi) {
          std::vector<Bound> bounds(info.size());
          for (std::size_t k = lo; k < hi && !budget->exhausted(); ++k) {
            const Window& w = level[k];
            // Halving stops where the motion is small against the threshold or against what
            // no halving shrinks (the map's error and the rounding in the first-order radius).
            bool small = true;
            for (std::uint32_t i : w.paths) {
              const Bound& b = bounds[i] = bound_path(info[i], w.t0, w.t1, false);
              small = small && b.spread <= kLeafSpread * std::max(threshold, b.rho - b.spread);
            }
            const double mid = 0.5 * (w.t0 + w.t1);
            const bool leaf = small || !(mid > w.t0 && mid < w.t1);
            if (leaf) {
              outs[k].leaf = true;
              outs[k].result = sweep_window(info, w.t0, w.t1, threshold, separation, tol, w.paths,
                                            &bounds, budget);
              continue;
            }
            outs[k].kept = touching(bounds, w.paths, threshold);
            // A crowd moving together (the red team's 1000 paths 1 mm apart at 10 m/s, or 300 on
            // concentric arcs) stays whole down to leaves as short as its motion asks, each
            // sweeping every pair: the pairs times 2^levels. Its pairs' bounds are tight on long
            // windows (parallel motion has Δṗ = 0, turning together a small third-order term),
            // so a dense window is swept first, and is a leaf when the sweep leaves nothing the
            // halving would decide (settled: each pair wholly inside or wholly outside the
            // separation, or at the tolerance both ways); what it keeps the branch and bound
            // refines. Otherwise the sweep stops at the first pair that is not, and the window
            // is halved.
            const std::size_t m = outs[k].kept.size();
            if (m >= kDenseWindow && 10 * m >= 9 * w.paths.size()) {
              WindowResult trial = sweep_window(info, w.t0, w.t1, threshold, separation, tol,
                                                outs[k].kept, &bounds, budget, true);
              if (!trial.unsettled)
                outs[k].leaf = true, outs[k].result = std::move(trial);
              else
                outs[k].tried = trial.swept;
            }
          }
        });
    std::vector<Window> next;
    for (std::size_t k = 0; k < level.size(); ++k) {
      Out& o = outs[k];
      work->candidates += o.tried;
      if (o.leaf) {
        results.push_back(std::move(o.result));
        continue;
      }
      if (o.kept.size() < 2) continue;
      const double mid = 0.5 * (level[k].t0 + level[k].t1);
      next.push_back(Window{level[k].t0, mid, o.kept});
      next.push_back(Window{mid, level[k].t1, std::move(o.kept)});
    }
    level = std::move(next);
  }
  return results;
}

// The time intervals a pair spends closer than `separation` inside [t0, t1], appended to
// `*leaves` as [enter, exit] pieces in time order.
void inside_leaves(const std::vector<PathInfo>& info, std::uint32_t a, std::uint32_t b, double t0,
                   double t1, double separation, double tol, bool rounding_limited,
                   std::vector<std::array<double, 2>>* leaves, std::size_t* evaluated,
                   Budget* budget, double lb, double ub) {
  // The window's own bounds are known (the broad phase computed them): a window wholly inside
  // or wholly outside needs no other.
  if (lb >= separation) return;
  if (ub < separation) {
    leaves->push_back({t0, t1});
    return;
  }
  std::vector<std::array<double, 2>> stack{{t0, t1}};
  while (!stack.empty()) {
    const auto [lo, hi] = stack.back();
    stack.pop_back();
    const std::size_t weight = pair_weight(info[a], info[b]);
    if (!budget->spend(weight)) return;
    const Bound ba = bound_path(info[a], lo, hi), bb = bound_path(info[b], lo, hi);
    const PairBound pb = bound_pair(ba, bb, hi - lo);
    *evaluated += weight;
    if (pb.lb >= separation) continue;
    if (pb.ub < separation) {
      leaves->push_back({lo, hi});
      continue;
    }
    const double closing = std::max(ba.vmax + bb.vmax, 1e-300);
    const double mid = 0.5 * (lo + hi);
    // At the time the pair needs to close the tolerance, or, where the tolerance is the
    // positions' rounding (two paths 10^14 m out), once the bounds are at it: halving further
    // cannot tell inside from outside.
    if (hi - lo <= tol / closing || !(mid > lo && mid < hi) ||
        (rounding_limited && at_tolerance(pb.lb, pb.value, pb.ub, tol))) {
      if (pb.value < separation || pb.lb < separation - tol) leaves->push_back({lo, hi});
      continue;
    }
    stack.push_back({mid, hi});  // The left half is taken first: leaves come in time order.
    stack.push_back({lo, mid});
  }
}

// Certified only when the bound is within the requested tolerance `tol` of the attained value;
// otherwise `reason` says why not (the rounding floor `rounding` of the positions above the
// tolerance, or the clock's resolution).
Approach make_approach(const Fleet& fleet, const Best& best, double lower, double tol,
                       double rounding) {
  Approach ap;
  ap.lower_bound = lower;
  ap.value = best.value;
  ap.time = best.time;
  ap.a = best.a, ap.b = best.b;
  ap.certified = best.value - lower <= tol;
  if (!ap.certified) ap.reason = rounding > tol ? "rounding" : "clock resolution";
  if (std::isfinite(best.value)) {
    ap.positions[0] = fleet.trajectories[best.a]->position_at_time(best.time);
    ap.positions[1] = fleet.trajectories[best.b]->position_at_time(best.time);
  }
  return ap;
}

// Golden-section search for the largest f on [lo, hi]; returns (t, f(t)).
template <class F>
std::pair<double, double> maximize(const F& f, double lo, double hi) {
  constexpr double kG = 0.6180339887498949;
  double x1 = hi - kG * (hi - lo), x2 = lo + kG * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int k = 0; k < 60 && hi - lo > 1e-12 * std::max(1.0, std::fabs(hi)); ++k) {
    if (f1 >= f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = hi - kG * (hi - lo), f1 = f(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = lo + kG * (hi - lo), f2 = f(x2);
    }
  }
  return f1 >= f2 ? std::make_pair(x1, f1) : std::make_pair(x2, f2);
}

// The time in [lo, hi] where `over` turns (bisection; `over(lo) != over(hi)`): the last time
// over or the first, whichever end is, so that the time returned is over.
template <class F>
double crossing(const F& over, double lo, double hi) {
  const bool at_lo = over(lo);
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi)) break;
    (over(mid) == at_lo ? lo : hi) = mid;
  }
  return at_lo ? lo : hi;  // The side that is over.
}

// The quantities of a path's state that have limits, each to be maximized (minima as maxima of
// the negation).
enum Q { kHorizontal, kUp, kDown, kAccel, kLow, kHigh, kFence, kCount };
using Values = std::array<double, kCount>;

// Control points of the Bézier `ctrl` (count ≤ 16) restricted to [a, b] ⊂ [0, 1], by two
// de Casteljau splits (at b, then the left part at a/b): their convex hull holds the curve on
// [a, b] and shrinks onto it as b − a does.
void restrict_curve(const std::vector<Vec3>& ctrl, double a, double b, Vec3* q) {
  const int n = static_cast<int>(ctrl.size()) - 1;
  for (int i = 0; i <= n; ++i) q[i] = ctrl[static_cast<std::size_t>(i)];
  for (int r = 1; r <= n; ++r)
    for (int i = n; i >= r; --i) q[i] = (1 - b) * q[i - 1] + b * q[i];
  const double c = b > 0 ? a / b : 0.0;
  for (int r = 1; r <= n; ++r)
    for (int i = 0; i <= n - r; ++i) q[i] = (1 - c) * q[i] + c * q[i + 1];
}

// Componentwise range of points, widened by `pad` on the axes where some point is not zero
// (de Casteljau keeps an all-zero coordinate exactly zero: a straight climb has P'_x ≡ 0).
void hull(const Vec3* q, int count, double pad, Vec3* lo, Vec3* hi) {
  *lo = *hi = q[0];
  for (int i = 1; i < count; ++i) *lo = lo->cwiseMin(q[i]), *hi = hi->cwiseMax(q[i]);
  for (int k = 0; k < 3; ++k)
    if ((*lo)[k] != 0.0 || (*hi)[k] != 0.0) (*lo)[k] -= pad, (*hi)[k] += pad;
}

// The range of a product of two ranges.
std::pair<double, double> product_range(double a0, double a1, double b0, double b1) {
  const double p[4] = {a0 * b0, a0 * b1, a1 * b0, a1 * b1};
  return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}

// Per segment, what the peak bounds restrict (degree ≤ 15; higher degrees are bounded by the
// whole segment's hulls, which holds but need not converge).
struct SegmentCurves {
  std::vector<Vec3> p, d1, d2;
};

// Upper bounds of every quantity of `q` over [t0, t1] on the model the report samples (speed
// ṡ along the unit tangent T = P'/|P'|, acceleration √(s̈² + (ṡ²κ)²), κ = |P' × P''|/|P'|³,
// the position P(u(s))): ṡ and s̈ from the timeline's hulls, the curve parameters from the
// map's hulls, and P, P', P'' from the hulls of their control points restricted to them, in
// interval arithmetic. Every bound shrinks onto the value as the interval does, except where
// P' vanishes (a cusp), where T is undefined.
Values peak_bounds(const PathInfo& info, const std::vector<SegmentCurves>& curves,
                   const SafetyOptions& safety, double t0, double t1) {
  const Trajectory& tr = *info.tr;
  const Timeline& tl = tr.timeline();
  const ArcLengthMap& map = tr.map();
  const double L = tr.length(), start = tr.start_time(), end = tr.end_time();
  Values ub;
  ub.fill(-kInf);
  // One curve parameter range [la, lb] of segment k, reached while ṡ ∈ [vlo, vhi], |s̈| ≤ amax.
  const auto fold = [&](int k, double la, double lb, double vlo, double vhi, double amax) {
    const SegmentCurves& c = curves[static_cast<std::size_t>(k)];
    Vec3 q[16], lo, hi;
    // The restricted control points' hull into lo, hi; the points in q (or the whole
    // segment's, beyond 16 points). Returns the points.
    const auto range = [&](const std::vector<Vec3>& ctrl) -> const Vec3* {
      const int count = static_cast<int>(ctrl.size());
      double scale = 0.0;
      for (const Vec3& p : ctrl) scale = std::max(scale, p.cwiseAbs().maxCoeff());
      const double pad = 64 * kUnit * scale + 1e-300;
      const Vec3* points = ctrl.data();
      if (count <= 16) restrict_curve(ctrl, la, lb, q), points = q;
      hull(points, count, pad, &lo, &hi);
      return points;
    };
    range(c.p);
    ub[kLow] = std::max(ub[kLow], -lo.z());
    ub[kHigh] = std::max(ub[kHigh], hi.z());
    if (safety.geofence)
      ub[kFence] = std::max(
          ub[kFence], (safety.geofence->min - lo).cwiseMax(hi - safety.geofence->max).maxCoeff());
    if (!(vhi > 0.0)) {
      for (int quantity : {kHorizontal, kUp, kDown, kAccel})
        ub[static_cast<std::size_t>(quantity)] =
            std::max(ub[static_cast<std::size_t>(quantity)], 0.0);
      return;
    }
    if (c.d1.empty()) {  // A point segment: T is undefined.
      ub[kHorizontal] = ub[kUp] = ub[kDown] = ub[kAccel] = kInf;
      return;
    }
    const Vec3* d1 = range(c.d1);
    const Vec3 d1lo = lo, d1hi = hi;
    double speed_hi = 0.0, speed_xy = 0.0;
    for (std::size_t i = 0; i < c.d1.size(); ++i) {
      speed_hi = std::max(speed_hi, d1[i].norm());
      speed_xy = std::max(speed_xy, std::hypot(d1[i].x(), d1[i].y()));
    }
    Vec3 d2lo = Vec3::Zero(), d2hi = Vec3::Zero();
    if (!c.d2.empty()) {
      range(c.d2);
      d2lo = lo, d2hi = hi;
    }
    const double d2max = d2lo.cwiseAbs().cwiseMax(d2hi.cwiseAbs()).norm();
    // min |P'| ≥ |P'(u_m)| − max|P''|·Δu/2.
    const double speed_lo = tr.path().derivative_on(k, 0.5 * (la + lb), 1).norm() * (1 - 1e-12) -
                            d2max * 0.5 * (lb - la);
    // Where P' may vanish (a key the path stops at, with a zero tangent), only |T| ≤ 1 and the
    // components that are exactly zero (a straight climb has P'_x = P'_y = 0) bound T.
    const bool regular = speed_lo > 0.0;
    speed_xy *= 1 + 1e-12, speed_hi *= 1 + 1e-12;
    ub[kHorizontal] = std::max(
        ub[kHorizontal],
        speed_xy == 0.0 ? 0.0 : vhi * (regular ? std::min(1.0, speed_xy / speed_lo) : 1.0));
    const double zhi = std::clamp(
        d1hi.z() >= 0 ? (regular ? d1hi.z() / speed_lo : 1.0) : d1hi.z() / speed_hi, -1.0, 1.0);
    const double zlo = std::clamp(
        d1lo.z() <= 0 ? (regular ? d1lo.z() / speed_lo : -1.0) : d1lo.z() / speed_hi, -1.0, 1.0);
    ub[kUp] = std::max(ub[kUp], zhi >= 0 ? vhi * zhi : vlo * zhi);
    ub[kDown] = std::max(ub[kDown], -zlo >= 0 ? vhi * -zlo : vlo * -zlo);
    // |P' × P''| componentwise: (y z'' − z y'', z x'' − x z'', x y'' − y x'').
    const auto cross = [&](int a, int b) {
      const auto p = product_range(d1lo[a], d1hi[a], d2lo[b], d2hi[b]);
      const auto m = product_range(d1lo[b], d1hi[b], d2lo[a], d2hi[a]);
      return std::max(std::fabs(p.first - m.second), std::fabs(p.second - m.first));
    };
    const double cr =
        std::sqrt(std::pow(cross(1, 2), 2) + std::pow(cross(2, 0), 2) + std::pow(cross(0, 1), 2)) *
        (1 + 1e-12);
    const double kappa = cr == 0.0 ? 0.0 : regular ? cr / (speed_lo * speed_lo * speed_lo) : kInf;
    ub[kAccel] = std::max(ub[kAccel], std::hypot(amax, vhi * vhi * kappa) * (1 + 1e-12));
  };
  // The curve parameters a distance range reaches, map interval by map interval.
  const auto fold_distances = [&](double smin, double smax, double vlo, double vhi, double amax) {
    const auto& ivs = map.intervals();
    if (ivs.empty()) return fold(0, 0.0, 0.0, vlo, vhi, amax);  // A point path.
    if (smin <= 0.0) fold(0, 0.0, 0.0, vlo, vhi, amax);
    if (smax >= L) fold(tr.path().segment_count() - 1, 1.0, 1.0, vlo, vhi, amax);
    smin = std::clamp(smin, 0.0, L), smax = std::clamp(smax, 0.0, L);
    const auto at = std::upper_bound(info.starts.begin(), info.starts.end(), smin);
    std::size_t j =
        at == info.starts.begin() ? 0 : static_cast<std::size_t>(at - info.starts.begin()) - 1;
    for (; j < ivs.size() && (ivs[j].s_start <= smax || j == 0); ++j) {
      const ArcLengthMap::Interval& iv = ivs[j];
      const double w = iv.inv_half_width, dx = 8 * kUnit * (1.0 + smax * w);
      const double xa = std::clamp((smin - iv.s_start) * w - 1.0 - dx, -1.0, 1.0);
      const double xb = std::clamp((smax - iv.s_start) * w - 1.0 + dx, -1.0, 1.0);
      const auto u = poly_range(iv.coefficients.data(), 7, xa, xb);
      fold(iv.segment, std::clamp(u.first, 0.0, 1.0), std::clamp(u.second, 0.0, 1.0), vlo, vhi,
           amax);
    }
  };
  // Held still before the start and after the end; in between, piece by piece: each piece's
  // speed and acceleration go with the distances it covers only (at a key both the piece and
  // the segment change, and the two sides' values are never mixed). s is non-decreasing, so
  // a piece covers [s(a), s(e)], evaluated as the timeline does.
  if (t0 <= start) fold_distances(0.0, 0.0, 0.0, 0.0, 0.0);
  if (t1 >= end) fold_distances(L, L, 0.0, 0.0, 0.0);
  const double ta = std::max(t0, start), tb = std::min(t1, end);
  if (ta < tb) {
    for_each_piece_part(tl, ta, tb, [&](const Timeline::Piece& piece, double a, double e) {
      const double d1[4] = {piece.c[1], 2 * piece.c[2], 3 * piece.c[3], 4 * piece.c[4]};
      const auto v = poly_range(d1, 3, a, e);
      const double d2[3] = {2 * piece.c[2], 6 * piece.c[3], 12 * piece.c[4]};
      const double amax = abs_max(poly_range(d2, 2, a, e)) / (piece.dt * piece.dt);
      fold_distances(horner(piece.c.data(), 4, a), horner(piece.c.data(), 4, e),
                     std::max(0.0, v.first) / piece.dt, std::max(0.0, v.second) / piece.dt, amax);
    });
  }
  return ub;
}

// The certified end of the stretch within `limit` that starts at `lo` (toward `hi`, or that ends
// at `hi` toward `lo` when `backward`): halving, nearest end first, clears every interval whose
// bound of quantity q is within the limit, until the first one that is not is narrower than
// `width`; returns that interval's near end (`hi`, or `lo` backward, when every interval
// clears). Stops, returning the near end of the interval it is at, after `max_count` bounds.
template <class B>
double clear_from(const B& bound_of, double lo, double hi, double limit, double width,
                  bool backward, std::size_t max_count, std::size_t* count) {
  std::vector<std::array<double, 2>> stack{{lo, hi}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    ++*count;
    if (bound_of(a, b) <= limit) continue;
    const double mid = 0.5 * (a + b);
    if (b - a <= width || !(mid > a && mid < b) || *count >= max_count) return backward ? b : a;
    if (backward) {
      stack.push_back({a, mid});
      stack.push_back({mid, b});
    } else {
      stack.push_back({mid, b});
      stack.push_back({a, mid});
    }
  }
  return backward ? lo : hi;
}

// Spends its work from `budget` as it goes and stops once it runs out (the check then fails);
// the report's `intervals` are in units of work.
PathReport check_path(const PathInfo& info, const SafetyOptions& safety, Budget* budget) {
  const Trajectory& tr = *info.tr;
  Trajectory::Cursor cursor;  // The samples come in time order: O(1) lookups.
  const auto values = [&](double t) {
    TrajectoryState s;
    tr.fill_state_at_time(t, &cursor, &s);
    const bool moving = t > tr.start_time() && t < tr.end_time();
    const double speed = moving ? s.speed : 0.0;
    Values v;
    v[kHorizontal] = speed * std::hypot(s.tangent.x(), s.tangent.y());
    v[kUp] = speed * s.tangent.z();
    v[kDown] = -speed * s.tangent.z();
    v[kAccel] = moving ? std::hypot(s.acceleration, s.lateral_accel) : 0.0;
    v[kLow] = -s.position.z();
    v[kHigh] = s.position.z();
    v[kFence] = -kInf;
    if (safety.geofence) {
      // How far outside the box (negative inside: the distance to its nearest face).
      const Vec3 below = safety.geofence->min - s.position,
                 above = s.position - safety.geofence->max;
      v[kFence] = below.cwiseMax(above).maxCoeff();
    }
    return v;
  };
  const auto value = [&](double t, int q) { return values(t)[static_cast<std::size_t>(q)]; };
  // Sample times: every timeline piece 8 to 64 times, every 0.1 s between, both ends of each.
  std::vector<double> times;
  for (const Timeline::Piece& p : tr.timeline().pieces()) {
    // Capped so that a long piece costs what a short one does: the bounds' refinement below
    // finds what sparse samples miss.
    const int steps = static_cast<int>(std::clamp(std::ceil(p.dt / 0.1), 8.0, 64.0));
    for (int k = 0; k < steps; ++k) times.push_back(p.t_start + p.dt * k / steps);
  }
  times.push_back(tr.end_time());
  std::vector<Values> v(times.size());
  for (std::size_t k = 0; k < times.size(); ++k) v[k] = values(times[k]);
  double peak[kCount], when[kCount];
  for (int q = 0; q < kCount; ++q) {
    const auto qi = static_cast<std::size_t>(q);
    std::size_t best = 0;
    for (std::size_t k = 1; k < times.size(); ++k)
      if (v[k][qi] > v[best][qi]) best = k;
    peak[q] = v[best][qi], when[q] = times[best];
    if (q == kFence && !safety.geofence) continue;
    const double lo = times[best > 0 ? best - 1 : 0];
    const double hi = times[std::min(best + 1, times.size() - 1)];
    if (hi > lo) {
      const auto [t, f] = maximize([&](double x) { return value(x, q); }, lo, hi);
      if (f > peak[q]) peak[q] = f, when[q] = t;
    }
  }
  const auto limit_of = [&](int q, double* limit) {
    switch (q) {
      case kHorizontal:
        *limit = safety.max_speed_horizontal;
        return true;
      case kUp:
        *limit = safety.max_speed_up;
        return true;
      case kDown:
        *limit = safety.max_speed_down;
        return true;
      case kAccel:
        *limit = safety.max_accel;
        return true;
      case kLow:
        if (!safety.min_altitude) return false;
        *limit = -*safety.min_altitude;
        return true;
      case kHigh:
        *limit = safety.max_altitude;
        return true;
      case kFence:
        *limit = 0.0;
        return safety.geofence.has_value();
    }
    return false;
  };
  // The certified bounds: per quantity, branch and bound over the timeline pieces (the path
  // holds still outside them, where the samples at both ends see it), halving the interval of
  // largest bound until every bound is within the tolerance of the attained peak.
  std::vector<SegmentCurves> curves(static_cast<std::size_t>(tr.path().segment_count()));
  for (int k = 0; k < tr.path().segment_count(); ++k) {
    const BezierCurve& seg = tr.path().segment(k);
    SegmentCurves& c = curves[static_cast<std::size_t>(k)];
    c.p = seg.control_points();
    if (seg.degree() >= 1) c.d1 = seg.derivative_curve(1).control_points();
    if (seg.degree() >= 2) c.d2 = seg.derivative_curve(2).control_points();
  }
  static const char* const kNames[kCount] = {
      "speed_horizontal", "speed_up",     "speed_down", "accel",
      "min_altitude",     "max_altitude", "geofence"};
  struct Node {
    double ub, t0, t1;
    bool operator<(const Node& o) const { return ub < o.ub; }
  };
  // Every piece's bounds of all quantities, once.
  std::vector<Node> initial;
  std::vector<Values> initial_ub;
  for (const Timeline::Piece& p : tr.timeline().pieces()) {
    initial.push_back(Node{0.0, p.t_start, p.t_start + p.dt});
    initial_ub.push_back(peak_bounds(info, curves, safety, p.t_start, p.t_start + p.dt));
  }
  PathReport r;
  r.intervals = initial.size();
  if (!budget->spend(initial.size() * info.weight)) return r;
  double bound[kCount];
  for (int q = 0; q < kCount; ++q) {
    const auto qi = static_cast<std::size_t>(q);
    bound[q] = peak[q];
    if (q == kFence && !safety.geofence) continue;
    double limit = 0.0;
    const double scale = std::max(limit_of(q, &limit) ? std::fabs(limit) : 0.0, std::fabs(peak[q]));
    const double tol = kPeakTolerance * std::max(1.0, scale);
    std::priority_queue<Node> heap;
    std::size_t count = 0;
    for (std::size_t k = 0; k < initial.size(); ++k)
      heap.push(Node{initial_ub[k][qi], initial[k].t0, initial[k].t1});
    double settled = -kInf;  // The largest bound of the intervals already set aside.
    while (!heap.empty()) {
      const Node top = heap.top();
      if (top.ub <= peak[q] + tol) break;
      const double mid = 0.5 * (top.t0 + top.t1);
      // Out of work, out of time resolution, or an unbounded tangent (P' = 0) that halving
      // does not resolve: the bound stays where it is, above the tolerance.
      if (count >= kMaxPeakIntervals || !(mid > top.t0 && mid < top.t1) ||
          (!std::isfinite(top.ub) &&
           top.t1 - top.t0 < 1e-9 * std::max(std::min(1.0, tr.duration()), std::fabs(mid)))) {
        r.uncertified.push_back(kNames[q]);
        break;
      }
      if (!budget->spend(2 * info.weight)) break;
      heap.pop();
      for (const auto& [a, b] : {std::pair{top.t0, mid}, std::pair{mid, top.t1}}) {
        const double f = value(0.5 * (a + b), q);
        if (f > peak[q]) peak[q] = f, when[q] = 0.5 * (a + b);
        const double ub = std::max(peak_bounds(info, curves, safety, a, b)[qi], f);
        ++count;
        if (ub > peak[q] + tol)
          heap.push(Node{ub, a, b});
        else
          settled = std::max(settled, ub);
      }
    }
    bound[q] = std::max({peak[q], settled, heap.empty() ? -kInf : heap.top().ub});
    r.intervals += count;
  }
  r.peak_speed_horizontal = peak[kHorizontal];
  r.peak_speed_up = std::max(0.0, peak[kUp]);
  r.peak_speed_down = std::max(0.0, peak[kDown]);
  r.peak_accel = peak[kAccel];
  r.min_altitude = -peak[kLow];
  r.max_altitude = peak[kHigh];
  r.bound_speed_horizontal = bound[kHorizontal];
  r.bound_speed_up = std::max(0.0, bound[kUp]);
  r.bound_speed_down = std::max(0.0, bound[kDown]);
  r.bound_accel = bound[kAccel];
  r.bound_min_altitude = -bound[kLow];
  r.bound_max_altitude = bound[kHigh];
  if (safety.geofence) r.bound_geofence = bound[kFence];
  for (int q = 0; q < kCount; ++q) {
    double limit = 0.0;
    // Violated when the attained peak is over the limit; the bound is then within the
    // tolerance of it, unless the quantity is named uncertified (that is reported, not counted
    // as a violation).
    if (!limit_of(q, &limit) || !(peak[q] > limit)) continue;
    const auto qi = static_cast<std::size_t>(q);
    const auto over = [&](double t) { return value(t, q) > limit; };
    std::size_t first = 0, last = 0;
    bool any = false;
    for (std::size_t k = 0; k < times.size(); ++k)
      if (v[k][qi] > limit) {
        if (!any) first = k;
        last = k, any = true;
      }
    Violation viol;
    viol.kind = kNames[q];
    viol.limit = q == kLow ? -limit : limit;
    viol.value = q == kLow ? -peak[q] : peak[q];
    viol.time = when[q];
    if (!any) {
      viol.first = viol.last = when[q];
    } else {
      viol.first = first > 0 ? crossing(over, times[first - 1], times[first]) : times[first];
      viol.last =
          last + 1 < times.size() ? crossing(over, times[last], times[last + 1]) : times[last];
      viol.first = std::min(viol.first, when[q]);
      viol.last = std::max(viol.last, when[q]);
    }
    // Certified brackets of the first and last times over the limit: the bounds clear
    // [start, first_lower) and (last_upper, end]; `first` and `last` are over it (attained).
    {
      const auto bound_of = [&](double a, double b) {
        return peak_bounds(info, curves, safety, a, b)[qi];
      };
      const double t_start = times.front(), t_end = times.back();
      const double width = std::max(kViolationWidth, 4 * kUnit * std::max(1.0, std::fabs(t_end)));
      std::size_t count = 0;
      viol.first_lower = viol.first > t_start ? clear_from(bound_of, t_start, viol.first, limit,
                                                           width, false, kMaxPeakIntervals, &count)
                                              : t_start;
      viol.last_upper = viol.last < t_end ? clear_from(bound_of, viol.last, t_end, limit, width,
                                                       true, kMaxPeakIntervals, &count)
                                          : t_end;
      viol.first_lower = std::min(viol.first_lower, viol.first);
      viol.last_upper = std::max(viol.last_upper, viol.last);
      r.intervals += count;
      budget->spend(count * info.weight);
    }
    r.violations.push_back(viol);
  }
  // A path that starts or stops at speed changes its velocity in no time (the clock holds it
  // still before its first key and after its last): no acceleration limit can hold there.
  const double start_speed = tr.timeline().speed_at(tr.start_time());
  const double end_speed = tr.timeline().speed_at(tr.end_time());
  const double still = 1e-9 * std::max(1.0, tr.length() / std::max(tr.duration(), 1e-300));
  if (start_speed > still)
    r.violations.push_back(Violation{"start_speed", 0.0, start_speed, tr.start_time(),
                                     tr.start_time(), tr.start_time(), tr.start_time(),
                                     tr.start_time()});
  if (end_speed > still)
    r.violations.push_back(Violation{"end_speed", 0.0, end_speed, tr.end_time(), tr.end_time(),
                                     tr.end_time(), tr.end_time(), tr.end_time()});
  // Likewise a corner (Path::is_corner) passed at speed v: the velocity steps by v·|T⁺ − T⁻|. The
  // speed is taken at the key's own time (a hover key's, found from its distance, would be off by
  // the rounding of a flat s(t)); a timing under max_accel stops to 1e-9 of its bound there, a step
  // below 1e-8 of the path's top speed.
  const Path& path = tr.path();
  double top = 1.0;
  for (const Timeline::Piece& p : tr.timeline().pieces())
    top = std::max(top, tr.timeline().speed_at(p.t_start));
  for (int k = 1; k < path.segment_count(); ++k) {
    if (!path.is_corner(k)) continue;
    const double turn = path.turn_at(k).norm();
    double t = tr.timeline().time_at_distance(tr.map().distance_at(k));
    for (const Trajectory::Key& key : tr.keys())
      if (key.u == k) t = key.time;
    const double step = tr.timeline().speed_at(t) * turn;
    if (step > 1e-8 * top) r.violations.push_back(Violation{"corner", 0.0, step, t, t, t, t, t});
  }
  return r;
}

Result<bool> check_options(const SafetyOptions& s) {
  const auto bad = [](const char* name, const std::string& what) {
    return Error::at(ErrorCode::kInvalidInput, Location::option(std::string("safety.") + name),
                     what);
  };
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(s.separation)) return bad("separation", "expected a finite number > 0");
  if (!(s.tolerance >= 1e-12 && s.tolerance <= 0.5))
    return bad("tolerance", "expected a number from 1e-12 to 0.5");
  if (!positive(s.max_speed_horizontal)) return bad("max_speed_horizontal", "expected > 0");
  if (!positive(s.max_speed_up)) return bad("max_speed_up", "expected > 0");
  if (!positive(s.max_speed_down)) return bad("max_speed_down", "expected > 0");
  if (!positive(s.max_accel)) return bad("max_accel", "expected > 0");
  if (!std::isfinite(s.max_altitude)) return bad("max_altitude", "expected a finite number");
  if (s.min_altitude && !(*s.min_altitude < s.max_altitude))
    return bad("min_altitude", "expected a number below max_altitude");
  if (s.geofence && !(s.geofence->min.array() < s.geofence->max.array()).all())
    return bad("geofence", "expected min below max on every axis");
  if (s.max_work < 1) return bad("max_work", "expected at least 1");
  return true;
}

// The check's work ran past `budget.limit`.
Error out_of_work(const Budget& budget) {
  return Error::at(ErrorCode::kLimitExceeded, Location::option("safety.max_work"),
                   "the check needs more than " + std::to_string(budget.limit) +
                       " units of work (one bound of a cubic path or pair on a time interval "
                       "each, a higher degree counting more): too many pairs stay close for too "
                       "long, or the paths' peaks need too many bounds");
}

}  // namespace

bool FleetReport::violated() const noexcept {
  if (!pairs_within.empty()) return true;
  for (const PathReport& p : paths)
    if (!p.violations.empty()) return true;
  return false;
}

Result<FleetReport> check_fleet(const Fleet& fleet, const SafetyOptions& safety, unsigned workers) {
  if (Result<bool> ok = check_options(safety); !ok) return ok.error();
  if (workers == 0) workers = detail::worker_count();
  const std::size_t n = fleet.trajectories.size();
  FleetReport report;
  std::vector<PathInfo> info(n);
  detail::for_each_range(
      n, std::min<unsigned>(workers, static_cast<unsigned>(std::max<std::size_t>(n, 1))),
      [&](unsigned, std::size_t lo, std::size_t hi) {
        for (std::size_t i = lo; i < hi; ++i) info[i] = make_info(*fleet.trajectories[i]);
      });
  Budget budget;
  budget.limit = safety.max_work;
  report.paths.resize(n);
  detail::for_each_range(
      n, std::min<unsigned>(workers, static_cast<unsigned>(std::max<std::size_t>(n, 1))),
      [&](unsigned, std::size_t lo, std::size_t hi) {
        for (std::size_t i = lo; i < hi && !budget.exhausted(); ++i) {
          report.paths[i] = check_path(info[i], safety, &budget);
          report.paths[i].intervals *= info[i].weight;
        }
      });
  if (budget.exhausted()) return out_of_work(budget);
  for (const PathReport& p : report.paths) report.work.peak_intervals += p.intervals;
  // The requested tolerance, and the one the refinement works to: a bound cannot come closer
  // to the attained value than the rounding of the positions it compares (twice each path's
  // term, with room for the shrinking Taylor terms).
  const double requested = safety.tolerance * safety.separation;
  for (const PathInfo& i : info) report.rounding = std::max(report.rounding, i.round);
  const double tol = std::max(requested, 8 * report.rounding);
  if (n < 2) {
    report.min_separation.lower_bound = report.min_separation.value = kInf;
    return report;
  }
  const double t_begin = fleet.start_time, t_end = fleet.end_time;
  std::vector<WindowResult> results;
  double threshold = safety.separation;
  Best best;
  for (;;) {
    results = broad_phase(info, t_begin, t_end, threshold, safety.separation, tol, workers, &budget,
                          &report.work);
    if (budget.exhausted()) return out_of_work(budget);
    best = Best{};
    for (const WindowResult& r : results) best.offer(r.best);
    if (best.value <= threshold) break;
    if (!std::isfinite(best.value)) {
      if (threshold > 1e30) break;
      threshold *= 2;
    } else {
      threshold = best.value * (1 + 1e-9) + 1e-300;
    }
  }
  // The global minimum: every kept pair window whose bound is below the best value.
  std::vector<Item> items;
  double floor = threshold;  // Pairs the sweep did not return are at least this far apart.
  for (const WindowResult& r : results) {
    report.work.candidates += r.swept;
    floor = std::min(floor, r.dropped);
    for (const Item& it : r.kept) {
      if (it.lb < best.value - tol)
        items.push_back(it);
      else
        floor = std::min(floor, it.lb);
    }
  }
  double lower = 0.0;
  best = branch_and_bound(info, std::move(items), best, floor, tol, t_end - t_begin, &lower,
                          &budget, &report.work.pair_intervals);
  if (budget.exhausted()) return out_of_work(budget);
  report.min_separation = make_approach(fleet, best, lower, requested, 8 * report.rounding);
  // Pairs within the separation: each pair's kept windows with a bound below it.
  std::vector<Item> close;
  for (const WindowResult& r : results)
    for (const Item& it : r.kept)
      if (it.lb < safety.separation) close.push_back(it);
  std::sort(close.begin(), close.end(), [](const Item& x, const Item& y) {
    if (x.a != y.a) return x.a < y.a;
    if (x.b != y.b) return x.b < y.b;
    return x.t0 < y.t0;
  });
  // Each pair on its own, on every worker: its closest approach, refined by branch and bound,
  // and its time inside, into its own slot (the report does not depend on the threads).
  std::vector<std::array<std::size_t, 2>> groups;
  for (std::size_t k = 0; k < close.size();) {
    std::size_t e = k;
    while (e < close.size() && close[e].a == close[k].a && close[e].b == close[k].b) ++e;
    groups.push_back({k, e});
    k = e;
  }
  std::vector<std::optional<PairWithin>> found(groups.size());
  std::vector<std::size_t> evaluated(groups.size(), 0);
  detail::for_each_range(
      groups.size(),
      std::min<unsigned>(workers, static_cast<unsigned>(std::max<std::size_t>(groups.size(), 1))),
      [&](unsigned, std::size_t lo, std::size_t hi) {
        for (std::size_t g = lo; g < hi && !budget.exhausted(); ++g) {
          const auto [k, e] = groups[g];
          const std::vector<Item> pair_items(close.begin() + static_cast<std::ptrdiff_t>(k),
                                             close.begin() + static_cast<std::ptrdiff_t>(e));
          Best pair_best;
          for (const Item& it : pair_items)
            pair_best.offer(it.value, 0.5 * (it.t0 + it.t1), it.a, it.b);
          double pair_lower = 0.0;
          pair_best = branch_and_bound(info, pair_items, pair_best, safety.separation, tol,
                                       t_end - t_begin, &pair_lower, &budget, &evaluated[g]);
          if (budget.exhausted()) return;
          const Approach closest =
              make_approach(fleet, pair_best, pair_lower, requested, 8 * report.rounding);
          // A pair is within when it is seen within, or when its bound is and the check could
          // not certify that it stays out (a meeting is never dropped for want of resolution).
          if (!(pair_best.value < safety.separation ||
                (!closest.certified && pair_lower < safety.separation)))
            continue;
          PairWithin within;
          within.closest = closest;
          std::vector<std::array<double, 2>> leaves;
          for (const Item& it : pair_items)
            inside_leaves(info, it.a, it.b, it.t0, it.t1, safety.separation, tol, tol > requested,
                          &leaves, &evaluated[g], &budget, it.lb, it.ub);
          for (const auto& leaf : leaves) {
            if (!within.intervals.empty() && within.intervals.back()[1] >= leaf[0])
              within.intervals.back()[1] = std::max(within.intervals.back()[1], leaf[1]);
            else
              within.intervals.push_back(leaf);
          }
          found[g] = std::move(within);
        }
      });
  if (budget.exhausted()) return out_of_work(budget);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    report.work.pair_intervals += evaluated[g];
    if (found[g]) report.pairs_within.push_back(std::move(*found[g]));
  }
  std::sort(report.pairs_within.begin(), report.pairs_within.end(),
            [](const PairWithin& x, const PairWithin& y) {
              if (x.closest.value != y.closest.value) return x.closest.value < y.closest.value;
              return x.closest.a != y.closest.a ? x.closest.a < y.closest.a
                                                : x.closest.b < y.closest.b;
            });
  return report;
}

Approach frame_check(const Fleet& fleet, double fps) {
  Best best;
  const std::size_t n = fleet.trajectories.size();
  std::vector<Vec3> at(n);
  std::vector<Trajectory::Cursor> cursors(n);
  const double start = fleet.start_time, end = fleet.end_time;
  const auto frames = static_cast<long long>(std::floor((end - start) * fps + 1e-9));
  for (long long k = 0; k <= frames + 1; ++k) {
    const double t = k <= frames ? start + static_cast<double>(k) / fps : end;
    if (k == frames + 1 && !(t > start + static_cast<double>(frames) / fps)) break;
    for (std::size_t i = 0; i < n; ++i) at[i] = fleet.trajectories[i]->position_at_time(t);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        best.offer((at[i] - at[j]).norm(), t, static_cast<std::uint32_t>(i),
                   static_cast<std::uint32_t>(j));
  }
  Approach ap = make_approach(fleet, best, best.value, 0.0, 0.0);
  ap.certified = false;  // Samples only: nothing is known between frames.
  ap.reason = "frame samples";
  return ap;
}

}  // namespace flightpath

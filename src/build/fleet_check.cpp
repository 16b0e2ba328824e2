// The fleet's safety check. The separation bound (README "Fleets"): a path's position is
// p(t) = M(s(t)), M the arc-length map's point at distance s and s(t) the timeline's
// polynomial. The map is exact to ε (the true arc length at the map's parameter is within ε of
// s), so |M(a) − M(b)| ≤ |a − b| + 2ε, and p(t) = q(t) + e(t) with q(t) = C(s(t)) on the
// true arc-length curve C and |e| ≤ ε. On a time interval [t0, t1] of width h, centre tm:
//  - first order: every p(t) lies within ρ = max(s(tm) − s_min, s_max − s(tm)) + 2ε of p(tm),
//    where [s_min, s_max] holds s on the interval (the convex hull of the restricted
//    polynomial's Bernstein coefficients), so d(t) ≥ d(tm) − ρ_i − ρ_j;
//  - second order: where q is C¹ (G1 joins, no start or stop at full speed inside),
//    |q̈| = |s̈ T + ṡ² κ N| ≤ A = max|s̈| + max(ṡ)² κ_max, with κ ≤ max|P''| / min|P'|² on the
//    interval's curve parameters (min|P'| ≥ |P'(u_m)| − max|P''|·Δu/2), so by Taylor
//    d(t) ≥ min over |τ| ≤ h/2 of |Δq(tm) + Δq̇(tm) τ| − (A_i + A_j) h²/8, with the ε terms.
// The larger of the two is the interval's lower bound; the distance at tm is attained. A broad
// phase over time windows (spheres of radius ρ, a sweep along the widest axis) keeps the pair
// windows that could come close; branch and bound halves them, best lower bound first, until
// the best attained value is within the tolerance of every remaining bound.
#include "flightpath/build/fleet_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>

#include "detail/parallel.hpp"

namespace flightpath {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Branch and bound stops after this many pair intervals (the result is then marked
// uncertified): a pair that keeps exactly the same distance while both turn could otherwise
// be halved far below any useful resolution.
constexpr std::size_t kMaxPairIntervals = 20'000'000;
constexpr std::size_t kMaxLeavesPerPair = 2'000'000;

// p(τ) = Σ_{k≤n} c_k τ^k restricted to τ ∈ [a, b]: the range of p over it, from the convex
// hull of the Bernstein coefficients of p(a + (b − a)σ), σ ∈ [0, 1], widened by rounding.
std::pair<double, double> poly_range(const double* c, int n, double a, double b) {
  static constexpr double kBinomial[5][5] = {
      {1, 0, 0, 0, 0}, {1, 1, 0, 0, 0}, {1, 2, 1, 0, 0}, {1, 3, 3, 1, 0}, {1, 4, 6, 4, 1}};
  const double w = b - a;
  double q[5] = {0, 0, 0, 0, 0};
  double scale = 0.0;
  for (int j = 0; j <= n; ++j) {
    double sum = 0.0, apow = 1.0;
    for (int k = j; k <= n; ++k) {
      sum += kBinomial[k][j] * c[k] * apow;
      apow *= a;
    }
    q[j] = sum * std::pow(w, j);
    scale += std::fabs(q[j]);
  }
  double lo = kInf, hi = -kInf;
  for (int i = 0; i <= n; ++i) {
    double bi = 0.0;
    for (int j = 0; j <= i; ++j) bi += kBinomial[i][j] / kBinomial[n][j] * q[j];
    lo = std::min(lo, bi), hi = std::max(hi, bi);
  }
  const double pad = 1e-14 * scale + 1e-300;
  return {lo - pad, hi + pad};
}

// What the check needs to know about one path once.
struct PathInfo {
  const Trajectory* tr = nullptr;
  double eps = 0.0;  // Bound on |p(t) − q(t)| (the map's error with a margin, and rounding).
  bool jumps_at_start = false, jumps_at_end = false;  // Velocity steps from or to rest.
  std::vector<double> m2;  // Per segment: max |P''| over the segment (hull of its hodograph).
  std::vector<char> kink;  // Per join u = i (1 ≤ i < n): not G1.
};

PathInfo make_info(const Trajectory& tr) {
  PathInfo info;
  info.tr = &tr;
  const Path& path = tr.path();
  const int n = path.segment_count();
  double extent = 0.0;
  info.m2.assign(static_cast<std::size_t>(n), 0.0);
  info.kink.assign(static_cast<std::size_t>(n + 1), 0);
  for (int i = 0; i < n; ++i) {
    const BezierCurve& seg = path.segment(i);
    for (const Vec3& p : seg.control_points()) extent = std::max(extent, p.cwiseAbs().maxCoeff());
    if (seg.degree() >= 2) {
      const BezierCurve second = seg.derivative_curve(2);
      double m = 0.0;
      for (const Vec3& p : second.control_points()) m = std::max(m, p.norm());
      info.m2[static_cast<std::size_t>(i)] = m;
    }
    if (i > 0) {
      const Vec3 left = path.tangent_on(i - 1, 1.0), right = path.tangent_on(i, 0.0);
      info.kink[static_cast<std::size_t>(i)] = (left - right).norm() > 1e-9;
    }
  }
  // The build verifies the map to 1e-12·L; the bound takes 100 times that, and the rounding of
  // evaluating positions of magnitude `extent`.
  info.eps = 1e-10 * tr.length() + 1e-13 * extent + 1e-300;
  info.jumps_at_start = tr.timeline().speed_at(tr.start_time()) > 0.0;
  info.jumps_at_end = tr.timeline().speed_at(tr.end_time()) > 0.0;
  return info;
}

// One path on one time interval.
struct Bound {
  Vec3 p = Vec3::Zero(), v = Vec3::Zero();  // At the centre.
  double rho = 0.0;                         // First-order radius.
  double vmax = 0.0;                        // max ṡ.
  double accel = kInf;                      // A; infinite where the second order is invalid.
  double kappa = 0.0;                       // Curvature bound (when accel is finite).
};

// With `second_order` false only the first-order part (accel stays infinite): what the broad
// phase needs for every path, the rest being computed for the paths of swept pairs.
Bound bound_path(const PathInfo& info, double t0, double t1, bool second_order = true) {
  const Trajectory& tr = *info.tr;
  const Timeline& tl = tr.timeline();
  const ArcLengthMap& map = tr.map();
  const double L = tr.length();
  const double start = tr.start_time(), end = tr.end_time();
  const double tm = 0.5 * (t0 + t1);
  Bound b;
  const double sm = tl.distance_at(tm);
  b.p = map.position_at_distance(sm);
  const bool moving_at_tm = tm > start && tm < end;
  if (moving_at_tm) b.v = tl.speed_at(tm) * map.tangent_at_distance(sm);
  double smin = sm, smax = sm, sddot = 0.0;
  const double ta = std::max(t0, start), tb = std::min(t1, end);
  if (t0 <= start) smin = std::min(smin, 0.0);
  if (t1 >= end) smax = std::max(smax, L);
  if (ta < tb) {
    const auto& pieces = tl.pieces();
    for (std::size_t k = tl.piece_index(ta); k < pieces.size(); ++k) {
      const Timeline::Piece& piece = pieces[k];
      if (piece.t_start >= tb) break;
      const double a = std::clamp((ta - piece.t_start) / piece.dt, 0.0, 1.0);
      const double e = std::clamp((tb - piece.t_start) / piece.dt, 0.0, 1.0);
      if (!(e > a)) continue;
      const auto s = poly_range(piece.c.data(), 4, a, e);
      smin = std::min(smin, s.first), smax = std::max(smax, s.second);
      const double d1[4] = {piece.c[1], 2 * piece.c[2], 3 * piece.c[3], 4 * piece.c[4]};
      const auto v = poly_range(d1, 3, a, e);
      const double d2[3] = {2 * piece.c[2], 6 * piece.c[3], 12 * piece.c[4]};
      const auto acc = poly_range(d2, 2, a, e);
      sddot = std::max({sddot, std::fabs(acc.first) / (piece.dt * piece.dt),
                        std::fabs(acc.second) / (piece.dt * piece.dt)});
      b.vmax = std::max(b.vmax, std::max(std::fabs(v.first), std::fabs(v.second)) / piece.dt);
    }
  }
  smin = std::clamp(smin, 0.0, L), smax = std::clamp(smax, 0.0, L);
  b.rho = std::max(sm - smin, smax - sm) + 2 * info.eps;
  if (!second_order) return b;
  // The second order: q must be C¹ on the interval and κ bounded on its curve parameters.
  const bool start_inside = t0 < start && start < t1, end_inside = t0 < end && end < t1;
  if ((start_inside && info.jumps_at_start) || (end_inside && info.jumps_at_end)) return b;
  if (b.vmax == 0.0) {
    b.accel = sddot, b.kappa = 0.0;
    return b;
  }
  const Path& path = tr.path();
  const int n = path.segment_count();
  double ua = map.parameter_at(std::max(0.0, smin - 2 * info.eps));
  double ub = map.parameter_at(std::min(L, smax + 2 * info.eps));
  if (ua > ub) std::swap(ua, ub);
  double kappa = 0.0;
  const int first = std::clamp(static_cast<int>(std::floor(ua)), 0, n - 1);
  const int last = std::clamp(static_cast<int>(std::ceil(ub)) - 1, first, n - 1);
  for (int k = first; k <= last; ++k) {
    if (k > first && info.kink[static_cast<std::size_t>(k)]) return b;
    if (k == first && k > 0 && ua <= k && info.kink[static_cast<std::size_t>(k)]) return b;
    const double la = std::clamp(ua - k, 0.0, 1.0), lb = std::clamp(ub - k, 0.0, 1.0);
    const BezierCurve& seg = path.segment(k);
    double m2 = info.m2[static_cast<std::size_t>(k)];
    // A cubic's P'' is linear in u: its largest norm on [la, lb] is at an end.
    if (seg.degree() <= 3)
      m2 = std::max(path.derivative_on(k, la, 2).norm(), path.derivative_on(k, lb, 2).norm());
    const double d1 = path.derivative_on(k, 0.5 * (la + lb), 1).norm() - m2 * 0.5 * (lb - la);
    if (!(d1 > 0.0)) return b;
    kappa = std::max(kappa, m2 / (d1 * d1));
  }
  if (last + 1 < n && ub >= last + 1 && info.kink[static_cast<std::size_t>(last + 1)]) return b;
  b.kappa = kappa * (1.0 + 1e-12);
  b.accel = (sddot + b.vmax * b.vmax * b.kappa) * (1.0 + 1e-12);
  return b;
}

struct PairBound {
  double lb = 0.0, value = 0.0, ub = 0.0;
};

PairBound bound_pair(const Bound& a, const Bound& b, const PathInfo& ia, const PathInfo& ib,
                     double h) {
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
    const double rest = (a.accel + b.accel) * h * h / 8 + 2 * (ia.eps + ib.eps) +
                        half * (a.vmax * a.kappa * ia.eps + b.vmax * b.kappa * ib.eps);
    r.lb = std::max(r.lb, near - rest);
    r.ub = std::min(r.ub, far + rest);
  }
  return r;
}

// A pair on a time interval, for the branch and bound.
struct Item {
  double lb = 0.0, t0 = 0.0, t1 = 0.0;
  std::uint32_t a = 0, b = 0;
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
// everything outside the items. Returns the best and sets `*lower` and `*certified`.
Best branch_and_bound(const std::vector<PathInfo>& info, std::vector<Item> items, Best best,
                      double floor, double tol, double* lower, bool* certified,
                      std::size_t* evaluated) {
  double frontier = floor;
  std::priority_queue<Item, std::vector<Item>, ByLowerBound> heap(ByLowerBound{}, std::move(items));
  *certified = true;
  std::size_t count = 0;
  while (!heap.empty()) {
    const Item top = heap.top();
    if (top.lb >= best.value - tol) break;
    heap.pop();
    const double h = top.t1 - top.t0;
    const double mid = 0.5 * (top.t0 + top.t1);
    if (!(h > 1e-12 * std::max(1.0, std::fabs(mid))) || !(mid > top.t0 && mid < top.t1)) {
      frontier = std::min(frontier, top.lb);  // Cannot be halved further.
      continue;
    }
    if (count >= kMaxPairIntervals) {
      *certified = false;
      frontier = std::min(frontier, top.lb);
      continue;
    }
    for (int side = 0; side < 2; ++side) {
      const double t0 = side == 0 ? top.t0 : mid, t1 = side == 0 ? mid : top.t1;
      const PathInfo& ia = info[top.a];
      const PathInfo& ib = info[top.b];
      const Bound ba = bound_path(ia, t0, t1), bb = bound_path(ib, t0, t1);
      const PairBound pb = bound_pair(ba, bb, ia, ib, t1 - t0);
      count += 1;
      best.offer(pb.value, 0.5 * (t0 + t1), top.a, top.b);
      if (pb.lb < best.value - tol)
        heap.push(Item{pb.lb, t0, t1, top.a, top.b});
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
  std::size_t swept = 0;
};

WindowResult sweep_window(const std::vector<PathInfo>& info, double t0, double t1, double threshold,
                          double separation, double tol, std::vector<Bound>* bounds,
                          std::vector<std::uint32_t>* order) {
  const std::size_t n = info.size();
  bounds->resize(n);
  for (std::size_t i = 0; i < n; ++i) (*bounds)[i] = bound_path(info[i], t0, t1, false);
  std::vector<char> full(n, 0);
  const auto complete = [&](std::uint32_t i) {
    if (!full[i]) (*bounds)[i] = bound_path(info[i], t0, t1), full[i] = 1;
  };
  // Sweep along the axis of widest spread.
  Vec3 lo = Vec3::Constant(kInf), hi = Vec3::Constant(-kInf);
  for (const Bound& b : *bounds) lo = lo.cwiseMin(b.p), hi = hi.cwiseMax(b.p);
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  order->resize(n);
  std::iota(order->begin(), order->end(), 0u);
  const auto low = [&](std::uint32_t i) { return (*bounds)[i].p[axis] - (*bounds)[i].rho; };
  std::sort(order->begin(), order->end(), [&](std::uint32_t x, std::uint32_t y) {
    const double lx = low(x), ly = low(y);
    return lx != ly ? lx < ly : x < y;
  });
  WindowResult r;
  std::vector<std::pair<Item, double>> swept;  // With the attained value.
  const double h = t1 - t0, tm = 0.5 * (t0 + t1);
  for (std::size_t x = 0; x < n; ++x) {
    const std::uint32_t i = (*order)[x];
    const Bound& bi = (*bounds)[i];
    const double reach = bi.p[axis] + bi.rho + threshold;
    for (std::size_t y = x + 1; y < n; ++y) {
      const std::uint32_t j = (*order)[y];
      const Bound& bj = (*bounds)[j];
      if (low(j) >= reach) break;
      if ((bi.p - bj.p).norm() - bi.rho - bj.rho >= threshold) continue;
      const std::uint32_t a = std::min(i, j), b = std::max(i, j);
      complete(i), complete(j);
      const PairBound pb = a == i ? bound_pair(bi, bj, info[a], info[b], h)
                                  : bound_pair(bj, bi, info[a], info[b], h);
      r.best.offer(pb.value, tm, a, b);
      swept.push_back({Item{pb.lb, t0, t1, a, b}, pb.value});
    }
  }
  r.swept = swept.size();
  for (const auto& [item, value] : swept) {
    if (item.lb < separation || item.lb < r.best.value - tol)
      r.kept.push_back(item);
    else
      r.dropped = std::min(r.dropped, item.lb);
  }
  std::sort(r.kept.begin(), r.kept.end(),
            [](const Item& x, const Item& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  return r;
}

// The time intervals a pair spends closer than `separation` inside [t0, t1], appended to
// `*leaves` as [enter, exit] pieces in time order.
void inside_leaves(const std::vector<PathInfo>& info, std::uint32_t a, std::uint32_t b, double t0,
                   double t1, double separation, double tol,
                   std::vector<std::array<double, 2>>* leaves, std::size_t* evaluated,
                   bool* certified) {
  std::vector<std::array<double, 2>> stack{{t0, t1}};
  while (!stack.empty()) {
    const auto [lo, hi] = stack.back();
    stack.pop_back();
    const Bound ba = bound_path(info[a], lo, hi), bb = bound_path(info[b], lo, hi);
    const PairBound pb = bound_pair(ba, bb, info[a], info[b], hi - lo);
    ++*evaluated;
    if (pb.lb >= separation) continue;
    if (pb.ub < separation) {
      leaves->push_back({lo, hi});
      continue;
    }
    const double closing = std::max(ba.vmax + bb.vmax, 1e-300);
    const double mid = 0.5 * (lo + hi);
    if (hi - lo <= tol / closing || !(mid > lo && mid < hi) ||
        leaves->size() >= kMaxLeavesPerPair) {
      if (leaves->size() >= kMaxLeavesPerPair) *certified = false;
      if (pb.value < separation || pb.lb < separation - tol) leaves->push_back({lo, hi});
      continue;
    }
    stack.push_back({mid, hi});  // The left half is taken first: leaves come in time order.
    stack.push_back({lo, mid});
  }
}

Approach make_approach(const Fleet& fleet, const Best& best, double lower, bool certified) {
  Approach ap;
  ap.lower_bound = lower;
  ap.value = best.value;
  ap.time = best.time;
  ap.a = best.a, ap.b = best.b;
  ap.certified = certified;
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

// The time in [lo, hi] where `over` turns (bisection; `over(lo) != over(hi)`).
template <class F>
double crossing(const F& over, double lo, double hi) {
  const bool at_lo = over(lo);
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi)) break;
    (over(mid) == at_lo ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

PathReport check_path(const Trajectory& tr, const SafetyOptions& safety) {
  // The quantities of a state, each to be maximized (minima as maxima of the negation).
  enum Q { kHorizontal, kUp, kDown, kAccel, kLow, kHigh, kFence, kCount };
  using Values = std::array<double, kCount>;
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
  // Sample times: every timeline piece at least 8 times and every 0.1 s, both ends of each.
  std::vector<double> times;
  for (const Timeline::Piece& p : tr.timeline().pieces()) {
    const int steps = std::max(8, static_cast<int>(std::ceil(p.dt / 0.1)));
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
  PathReport r;
  r.peak_speed_horizontal = peak[kHorizontal];
  r.peak_speed_up = std::max(0.0, peak[kUp]);
  r.peak_speed_down = std::max(0.0, peak[kDown]);
  r.peak_accel = peak[kAccel];
  r.min_altitude = -peak[kLow];
  r.max_altitude = peak[kHigh];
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
  static const char* const kNames[kCount] = {
      "speed_horizontal", "speed_up",     "speed_down", "accel",
      "min_altitude",     "max_altitude", "geofence"};
  for (int q = 0; q < kCount; ++q) {
    double limit = 0.0;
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
    r.violations.push_back(viol);
  }
  // A path that starts or stops at speed changes its velocity in no time (the clock holds it
  // still before its first key and after its last): no acceleration limit can hold there.
  const double start_speed = tr.timeline().speed_at(tr.start_time());
  const double end_speed = tr.timeline().speed_at(tr.end_time());
  const double still = 1e-9 * std::max(1.0, tr.length() / std::max(tr.duration(), 1e-300));
  if (start_speed > still)
    r.violations.push_back(Violation{"start_speed", 0.0, start_speed, tr.start_time(),
                                     tr.start_time(), tr.start_time()});
  if (end_speed > still)
    r.violations.push_back(
        Violation{"end_speed", 0.0, end_speed, tr.end_time(), tr.end_time(), tr.end_time()});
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
  return true;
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
  report.paths.resize(n);
  detail::for_each_range(
      n, std::min<unsigned>(workers, static_cast<unsigned>(std::max<std::size_t>(n, 1))),
      [&](unsigned, std::size_t lo, std::size_t hi) {
        for (std::size_t i = lo; i < hi; ++i)
          report.paths[i] = check_path(*fleet.trajectories[i], safety);
      });
  const double tol = safety.tolerance * safety.separation;
  if (n < 2) {
    report.min_separation.lower_bound = report.min_separation.value = kInf;
    return report;
  }
  // Windows short enough that a path moves little within one (a quarter second), at most
  // 2^16 of them.
  const double t_begin = fleet.start_time, t_end = fleet.end_time;
  const double duration = t_end - t_begin;
  const std::size_t windows =
      duration > 0 ? static_cast<std::size_t>(std::clamp(std::ceil(duration / 0.25), 1.0, 65536.0))
                   : 1;
  const auto window_time = [&](std::size_t w) {
    return w == windows ? t_end : t_begin + duration * static_cast<double>(w) / windows;
  };
  report.work.windows = windows;
  std::vector<WindowResult> results(windows);
  double threshold = safety.separation;
  Best best;
  for (;;) {
    detail::for_each_range(windows, std::min<unsigned>(workers, static_cast<unsigned>(windows)),
                           [&](unsigned, std::size_t lo, std::size_t hi) {
                             std::vector<Bound> bounds;
                             std::vector<std::uint32_t> order;
                             for (std::size_t w = lo; w < hi; ++w) {
                               const double a = window_time(w), b = window_time(w + 1);
                               // A zero-length show is one instant: a window of one point.
                               results[w] = sweep_window(info, a, duration > 0 ? b : a, threshold,
                                                         safety.separation, tol, &bounds, &order);
                             }
                           });
    best = Best{};
    for (const WindowResult& r : results) best.offer(r.best);
    report.work.path_evaluations += windows * n;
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
  bool certified = true;
  best = branch_and_bound(info, std::move(items), best, floor, tol, &lower, &certified,
                          &report.work.pair_intervals);
  report.min_separation = make_approach(fleet, best, lower, certified);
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
  for (std::size_t k = 0; k < close.size();) {
    std::size_t e = k;
    while (e < close.size() && close[e].a == close[k].a && close[e].b == close[k].b) ++e;
    std::vector<Item> pair_items(close.begin() + static_cast<std::ptrdiff_t>(k),
                                 close.begin() + static_cast<std::ptrdiff_t>(e));
    Best pair_best;
    for (const Item& it : pair_items) {
      const Bound ba = bound_path(info[it.a], it.t0, it.t1),
                  bb = bound_path(info[it.b], it.t0, it.t1);
      pair_best.offer(bound_pair(ba, bb, info[it.a], info[it.b], it.t1 - it.t0).value,
                      0.5 * (it.t0 + it.t1), it.a, it.b);
    }
    double pair_lower = 0.0;
    bool pair_certified = true;
    pair_best = branch_and_bound(info, pair_items, pair_best, safety.separation, tol, &pair_lower,
                                 &pair_certified, &report.work.pair_intervals);
    if (pair_best.value < safety.separation) {
      PairWithin within;
      within.closest = make_approach(fleet, pair_best, pair_lower, pair_certified);
      std::vector<std::array<double, 2>> leaves;
      for (const Item& it : pair_items)
        inside_leaves(info, it.a, it.b, it.t0, it.t1, safety.separation, tol, &leaves,
                      &report.work.pair_intervals, &within.closest.certified);
      for (const auto& leaf : leaves) {
        if (!within.intervals.empty() && within.intervals.back()[1] >= leaf[0])
          within.intervals.back()[1] = std::max(within.intervals.back()[1], leaf[1]);
        else
          within.intervals.push_back(leaf);
      }
      report.pairs_within.push_back(std::move(within));
    }
    k = e;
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
  Approach ap = make_approach(fleet, best, best.value, false);
  return ap;
}

}  // namespace flightpath

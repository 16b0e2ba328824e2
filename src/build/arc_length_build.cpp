// Building the arc-length map: the only translation unit that includes Ceres.
//
// Per segment, the inverse t(s) is represented on intervals of s by polynomials of degree
// ArcLengthMap::kDegree that interpolate t at its Chebyshev–Lobatto points. Each node t_k solves
// S(t_k) = s_k, where S(t) = ∫ |B'| dt comes from a Chebyshev series of the speed (from adaptive
// Gauss–Legendre where no series resolves it); each node is a one-variable problem for Ceres's
// TinySolver (the residuals are independent), started from the series' forward interpolant. A
// verification pass then measures |S(t(s)) - s| between the nodes by adaptive quadrature,
// where interpolation error peaks, and halves the intervals above tolerance.
#include <ceres/tiny_solver.h>

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "build/speed_series.hpp"
#include "detail/number_format.hpp"
#include "detail/parallel.hpp"
#include "flightpath/build/arc_length_build.hpp"

namespace flightpath {
namespace {

using detail::SegmentSpeed;
using detail::SpeedSeries;

constexpr int kNodes = ArcLengthMap::kDegree + 1;
constexpr int kGaps = kNodes - 1;
using NodeArray = Eigen::Array<double, kNodes, 1>;

// Chebyshev–Lobatto points on [-1, 1], ascending.
const std::array<double, kNodes>& node_x() {
  static const std::array<double, kNodes> x = [] {
    std::array<double, kNodes> v{};
    for (int k = 0; k < kNodes; ++k) v[k] = -std::cos(M_PI * k / (kNodes - 1));
    v[0] = -1.0;
    v[kNodes - 1] = 1.0;
    return v;
  }();
  return x;
}

// The midpoints between consecutive nodes, where the interpolation error peaks.
const std::array<double, kGaps>& gap_x() {
  static const std::array<double, kGaps> x = [] {
    std::array<double, kGaps> v{};
    for (int k = 0; k < kGaps; ++k) v[k] = 0.5 * (node_x()[k] + node_x()[k + 1]);
    return v;
  }();
  return x;
}

// The inverse Vandermonde matrix: coefficients = inverse * node values.
const Eigen::Matrix<double, kNodes, kNodes>& inverse_vandermonde() {
  static const Eigen::Matrix<double, kNodes, kNodes> inv = [] {
    Eigen::Matrix<double, kNodes, kNodes> v;
    for (int k = 0; k < kNodes; ++k)
      for (int m = 0; m < kNodes; ++m) v(k, m) = std::pow(node_x()[k], m);
    return Eigen::Matrix<double, kNodes, kNodes>(v.fullPivLu().inverse());
  }();
  return inv;
}

// What one worker's build needs, and what it counts.
struct Context {
  const Path& path;
  double total, tol_abs;
  // The absolute accuracy asked of the quadratures and of the series.
  double quadrature_tolerance;
  const ArcLengthOptions& options;
  int nodes = 0, iterations = 0, polished = 0, rounds = 0;
  double max_error = 0.0;
};

// Segment-local arc length at t, from a reference point (t_ref, s_ref) of the same segment.
double local_s(const Context& c, const SegmentSpeed& speed, double t_ref, double s_ref, double t) {
  if (t >= t_ref) return s_ref + detail::adaptive_length(speed, t_ref, t, c.quadrature_tolerance);
  return s_ref - detail::adaptive_length(speed, t, t_ref, c.quadrature_tolerance);
}

// An interval under construction, segment-local: s in [s_lo, s_hi], t in [t_lo, t_hi].
struct Piece {
  double s_lo, s_hi, t_lo, t_hi;
  int depth = 0;
  int rounds = 0;  // Halvings after a failed verification, along this piece's ancestry.
  // The series that covers [t_lo, t_hi], shared with the piece it was cut from (an index into
  // the segment's series; -1: none), and its integral at t_lo: S(t) = s_lo + ∫ - base.
  int series = -1;
  double base = 0.0;
  std::array<double, kNodes> t{};  // t at the nodes.
  double error = 0.0;
};

double node_s(const Piece& p, int k) {
  return p.s_lo + 0.5 * (node_x()[k] + 1.0) * (p.s_hi - p.s_lo);
}

std::array<double, kNodes> coefficients_of(const Piece& p) {
  const Eigen::Matrix<double, kNodes, 1> c =
      inverse_vandermonde() * Eigen::Map<const Eigen::Matrix<double, kNodes, 1>>(p.t.data());
  std::array<double, kNodes> out{};
  for (int k = 0; k < kNodes; ++k) out[k] = c[k];
  return out;
}

double eval(const std::array<double, kNodes>& c, double x) {
  double r = 0;
  for (int k = kNodes - 1; k >= 0; --k) r = r * x + c[k];
  return r;
}

// S(t) on a piece: by its series when it has one, else adaptively from (t_lo, s_lo).
class PieceDistance {
 public:
  PieceDistance(const Context& c, const SegmentSpeed& speed, const Piece& p,
                const SpeedSeries* series)
      : c_(&c), speed_(&speed), p_(&p), series_(series) {}
  double operator()(double t) const {
    if (series_) return p_->s_lo + (series_->integral(t) - p_->base);
    return local_s(*c_, *speed_, p_->t_lo, p_->s_lo, t);
  }
  template <int M>
  Eigen::Array<double, M, 1> at(const Eigen::Array<double, M, 1>& t) const {
    if (series_) return p_->s_lo + (series_->integrals<M>(t) - p_->base);
    Eigen::Array<double, M, 1> s;
    for (int i = 0; i < M; ++i) s[i] = (*this)(t[i]);
    return s;
  }

 private:
  const Context* c_;
  const SegmentSpeed* speed_;
  const Piece* p_;
  const SpeedSeries* series_;
};

// t(s) on a piece through the forward points (s_k, t_k) at its Chebyshev–Lobatto parameters
// t_k, in barycentric form (Berrut and Trefethen, "Barycentric Lagrange Interpolation", 2004).
class ForwardInterpolant {
 public:
  ForwardInterpolant(const NodeArray& t, const NodeArray& s) : s_(s), t_(t) {
    for (int i = 0; i < kNodes; ++i) {
      double prod = 1.0;
      for (int j = 0; j < kNodes; ++j)
        if (j != i) prod *= s_[i] - s_[j];
      w_[i] = 1.0 / prod;
    }
  }
  double operator()(double s) const {
    double num = 0.0, den = 0.0;
    for (int i = 0; i < kNodes; ++i) {
      const double d = s - s_[i];
      if (d == 0.0) return t_[i];
      const double c = w_[i] / d;
      num += c * t_[i];
      den += c;
    }
    return num / den;
  }

 private:
  NodeArray s_, t_, w_;
};

// One node as a Ceres TinySolver problem: the residual S(t) - target (world units) with the
// analytic Jacobian |B'(t)|, t clamped to the piece inside the residual (bounds would need a
// projected line search). TinySolver evaluates the residual alone at a trial point, then again
// with the Jacobian once it accepts the point: the last residual is kept for that second call,
// and the first one, at the guess, is known beforehand.
class NodeResidual {
 public:
  using Scalar = double;
  enum { NUM_RESIDUALS = 1, NUM_PARAMETERS = 1 };
  NodeResidual(const SegmentSpeed& speed, const Piece& p, const PieceDistance& distance,
               double target, double t0, double r0)
      : speed_(speed), p_(p), distance_(distance), target_(target), last_t_(t0), last_r_(r0) {}
  bool operator()(const double* x, double* residual, double* jacobian) const {
    const double t = std::clamp(x[0], p_.t_lo, p_.t_hi);
    if (!(t == last_t_)) {
      last_t_ = t;
      last_r_ = distance_(t) - target_;
    }
    residual[0] = last_r_;
    if (jacobian) jacobian[0] = speed_(t);
    return std::isfinite(last_r_);
  }

 private:
  const SegmentSpeed& speed_;
  const Piece& p_;
  const PieceDistance& distance_;
  double target_;
  mutable double last_t_, last_r_;
};

// The normal equations of a one-variable problem are a scalar: TinySolver's default dense LDLT
// would factorize a 1×1 matrix.
struct ScalarSolver {
  template <class Matrix>
  void compute(const Matrix& m) {
    inverse = 1.0 / m(0, 0);
  }
  template <class Vector>
  Vector solve(const Vector& g) const {
    return g * inverse;
  }
  double inverse = 0.0;
};

using NodeSolver = ceres::TinySolver<NodeResidual, ScalarSolver>;

// Safeguarded Newton–bisection for a node the solver left above tolerance (it keeps the build
// usable whatever the solver reports; the report counts such nodes).
double polish(const SegmentSpeed& speed, const Piece& p, const PieceDistance& distance,
              double target, double t, double tol) {
  double a = p.t_lo, b = p.t_hi;
  if (!(t >= a && t <= b)) t = 0.5 * (a + b);
  for (int it = 0; it < 200; ++it) {
    const double f = distance(t) - target;
    if (std::abs(f) <= tol) break;
    if (f < 0)
      a = t;
    else
      b = t;
    const double d = speed(t);
    double next = d > 0 ? t - f / d : 0.5 * (a + b);
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    if (b - a <= 1e-17) break;
    t = next;
  }
  return t;
}

// Solves the interior nodes of a piece whose end parameters are known, from the guesses in p.t.
void solve_nodes(Context& c, const SegmentSpeed& speed, Piece& p, const PieceDistance& distance) {
  const double node_tol = 0.01 * c.tol_abs;
  NodeSolver solver;
  solver.options.max_num_iterations = c.options.max_solver_iterations;
  // A node is done once |S(t) - s_k| ≤ 1% of the tolerance, that is once the cost ½r² is below
  // ½(0.01·tol)². The other tests stop it only when the steps stall at rounding level.
  solver.options.cost_threshold = 0.5 * node_tol * node_tol;
  solver.options.function_tolerance = 1e-6 * solver.options.cost_threshold;
  solver.options.gradient_tolerance = 0.0;
  solver.options.parameter_tolerance = 1e-16;
  solver.options.initial_trust_region_radius = 1e12;  // Start as Gauss–Newton: guesses are close.
  NodeArray t0, target;
  for (int k = 0; k < kNodes; ++k) {
    // A non-finite guess (an interpolant through distances that rounding made equal, on a
    // piece too narrow for them) falls back to the straight line.
    const double linear = p.t_lo + 0.5 * (node_x()[k] + 1.0) * (p.t_hi - p.t_lo);
    t0[k] = std::isfinite(p.t[k]) ? std::clamp(p.t[k], p.t_lo, p.t_hi) : linear;
    target[k] = node_s(p, k);
  }
  const NodeArray r0 = distance.at(t0) - target;  // One batch of series evaluations.
  for (int k = 1; k < kNodes - 1; ++k) {
    const NodeResidual residual(speed, p, distance, target[k], t0[k], r0[k]);
    Eigen::Matrix<double, 1, 1> x(t0[k]);
    const NodeSolver::Summary& summary = solver.Solve(residual, &x);
    ++c.nodes;
    c.iterations += summary.iterations;
    double t = std::clamp(x[0], p.t_lo, p.t_hi);
    if (!std::isfinite(t)) t = t0[k];
    // final_cost is the cost at x: within tolerance unless the solver gave up.
    if (!(summary.final_cost <= solver.options.cost_threshold)) {
      t = polish(speed, p, distance, target[k], t, node_tol);
      ++c.polished;
    }
    p.t[k] = t;
  }
}

// Guesses for the interior nodes of a piece without a series: the cubic Hermite interpolant of
// t(s) with end slopes dt/ds = 1/|B'|, limited to stay monotone (Fritsch–Carlson).
void hermite_guesses(const SegmentSpeed& speed, Piece& p) {
  const double w = p.s_hi - p.s_lo, dt = p.t_hi - p.t_lo;
  const double secant = w > 0.0 ? dt / w : 0.0;
  const auto slope = [&](double t) {
    const double v = speed(t);
    return v > 0.0 ? std::min(1.0 / v, 3.0 * secant) : 3.0 * secant;
  };
  const double m0 = slope(p.t_lo) * w, m1 = slope(p.t_hi) * w;
  for (int k = 1; k < kNodes - 1; ++k) {
    const double f = 0.5 * (node_x()[k] + 1.0);
    const double h00 = (1 + 2 * f) * (1 - f) * (1 - f), h10 = f * (1 - f) * (1 - f);
    const double h01 = f * f * (3 - 2 * f), h11 = f * f * (f - 1);
    const double guess = h00 * p.t_lo + h10 * m0 + h01 * p.t_hi + h11 * m1;
    p.t[k] = std::isfinite(guess) ? guess : p.t_lo + f * dt;
  }
}

bool too_small(const Piece& p, double total) {
  return (p.s_hi - p.s_lo) <= 1e-14 * total || p.t_hi - p.t_lo <= 1e-15;
}

// The verification: the largest |S(t(s)) - s| between the nodes, S by adaptive quadrature from
// the node below (never by the series); infinity when t(s) is not increasing there.
double measure(const Context& c, const SegmentSpeed& speed, const Piece& p) {
  const auto coef = coefficients_of(p);
  double worst = 0.0, previous_t = p.t_lo;
  for (int k = 0; k < kGaps; ++k) {
    const double x = gap_x()[k];
    const double s_target = p.s_lo + 0.5 * (x + 1.0) * (p.s_hi - p.s_lo);
    const double t = eval(coef, x);
    if (!(t >= previous_t - 1e-15) || t > p.t[k + 1] + 1e-15 || t < p.t[k] - 1e-15)
      return std::numeric_limits<double>::infinity();
    previous_t = t;
    const double s = local_s(c, speed, p.t[k], node_s(p, k), std::clamp(t, p.t_lo, p.t_hi));
    worst = std::max(worst, std::abs(s - s_target));
  }
  return worst;
}

// The two halves of p in t (not in s): near a point where the speed nearly vanishes t(s)
// behaves like a square root, and halving t shrinks s there four times faster. Both keep p's
// series; `integral_mid` is its integral at the cut.
std::array<Piece, 2> halves(const Piece& p, double s_mid, double integral_mid) {
  const double t_mid = 0.5 * (p.t_lo + p.t_hi);
  s_mid = std::clamp(s_mid, p.s_lo, p.s_hi);
  Piece lo = p, hi = p;
  lo.s_hi = hi.s_lo = s_mid;
  lo.t_hi = hi.t_lo = t_mid;
  lo.depth = hi.depth = p.depth + 1;
  hi.base = integral_mid;
  return {lo, hi};
}

// Builds and verifies the pieces of one segment, depth first, appending them to `out` in order
// of s as the map's intervals (`start`: the segment's distance from the path's start). A segment's
// pieces depend on that segment and the tolerance alone, so the map does not depend on how the
// segments are split between threads.
void build_segment(Context& c, int seg, double length, std::vector<SpeedSeries>& series,
                   std::vector<Piece>& stack, double start,
                   std::vector<ArcLengthMap::Interval>& out) {
  const SegmentSpeed speed(c.path, seg);
  series.clear();
  stack.clear();
  stack.push_back(Piece{0.0, length, 0.0, 1.0});
  while (!stack.empty()) {
    Piece p = stack.back();
    stack.pop_back();
    // A piece without a series (the segment's first, or one cut from a piece that had none)
    // fits one; the pieces cut from it share it.
    if (p.series < 0) {
      SpeedSeries fit;
      if (fit.fit(speed, p.t_lo, p.t_hi, c.quadrature_tolerance)) {
        series.push_back(fit);
        p.series = static_cast<int>(series.size()) - 1;
        p.base = 0.0;
      }
    }
    const bool can_split = p.depth < c.options.max_refinements && !too_small(p, c.total);
    const double t_mid = 0.5 * (p.t_lo + p.t_hi);
    // Halves at s_mid, unless one would have no width in s (at a near-cusp the speed is below
    // the rounding of s; its 2/width would be infinite in every asset): then the piece is kept
    // whole, solved and measured as it is (its error is bounded by its width).
    const auto split = [&](double s_mid, double integral_mid, int rounds) {
      if (!(s_mid > p.s_lo && s_mid < p.s_hi && std::isfinite(2.0 / (s_mid - p.s_lo)) &&
            std::isfinite(2.0 / (p.s_hi - s_mid)))) {
        Piece whole = p;
        whole.depth = c.options.max_refinements;
        stack.push_back(whole);
        return;
      }
      auto h = halves(p, s_mid, integral_mid);
      h[0].rounds = h[1].rounds = rounds;
      stack.push_back(h[1]);
      stack.push_back(h[0]);
    };
    if (p.series < 0 && can_split) {
      // No series resolves the speed here (near a stop): the inverse, a square root there, is
      // not resolved by one degree-7 piece either, so halve the piece before solving anything.
      split(local_s(c, speed, p.t_lo, p.s_lo, t_mid), 0.0, p.rounds);
      continue;
    }
    const SpeedSeries* s = p.series >= 0 ? &series[static_cast<size_t>(p.series)] : nullptr;
    const PieceDistance distance(c, speed, p, s);
    p.t[0] = p.t_lo;
    p.t[kNodes - 1] = p.t_hi;
    if (s) {
      // The forward points (S(t_k), t_k) at the piece's Chebyshev–Lobatto parameters give t(s)
      // by interpolation, from series evaluations only. Where that already misses t(s) between
      // them by more than the tolerance (an estimate of the degree-7 inverse's own error), the
      // piece is halved before any solve, as the verification would after solving it; else
      // the interpolant's values at the nodes are the solver's initial guesses, most of them
      // within tolerance already.
      Eigen::Array<double, 16, 1> t;  // The nodes' parameters, the gaps', the middle.
      const double dt = p.t_hi - p.t_lo;
      for (int k = 0; k < kNodes; ++k) t[k] = p.t_lo + 0.5 * (node_x()[k] + 1.0) * dt;
      for (int k = 0; k < kGaps; ++k) t[kNodes + k] = p.t_lo + 0.5 * (gap_x()[k] + 1.0) * dt;
      t[15] = t_mid;
      const Eigen::Array<double, 16, 1> integral = s->integrals<16>(t);
      const Eigen::Array<double, 16, 1> sk = p.s_lo + (integral - p.base);
      const ForwardInterpolant forward(t.head<kNodes>(), sk.head<kNodes>());
      if (can_split) {
        const Eigen::Array<double, 8, 1> gap_t = t.segment<8>(kNodes);
        const Eigen::Array<double, 8, 1> gap_speed = speed.at<8>(gap_t);
        bool miss = false;
        for (int k = 0; k < kGaps; ++k)  // NaN (a stalled speed) keeps the piece.
          miss = miss || std::abs(forward(sk[kNodes + k]) - gap_t[k]) * gap_speed[k] > c.tol_abs;
        if (miss) {
          split(sk[15], integral[15], p.rounds);
          continue;
        }
      }
      for (int k = 1; k < kNodes - 1; ++k) p.t[k] = forward(node_s(p, k));
    } else {
      hermite_guesses(speed, p);
    }
    solve_nodes(c, speed, p, distance);
    // No query can miss by more than the piece's own width in s: that bounds pieces too small
    // to measure (a segment of length 1e-25 next to ones of length 1).
    p.error = std::min(measure(c, speed, p), p.s_hi - p.s_lo);
    if (p.error <= c.tol_abs || !can_split) {
      c.rounds = std::max(c.rounds, p.rounds);
      c.max_error = std::max(c.max_error, p.error);
      ArcLengthMap::Interval iv;
      iv.s_start = start + p.s_lo;
      iv.inv_half_width = 2.0 / (p.s_hi - p.s_lo);
      iv.segment = seg;
      iv.coefficients = coefficients_of(p);
      out.push_back(iv);
      continue;
    }
    // The new boundary's distance: from the series, or a quadrature from the nearest node
    // below it (no solve).
    double s_mid, integral_mid = 0.0;
    if (s) {
      integral_mid = s->integral(t_mid);
      s_mid = p.s_lo + (integral_mid - p.base);
    } else {
      int k = 0;
      while (k + 1 < kNodes && p.t[k + 1] <= t_mid) ++k;
      s_mid = local_s(c, speed, p.t[k], node_s(p, k), t_mid);
    }
    split(s_mid, integral_mid, p.rounds + 1);
  }
}

struct RefineResult {
  std::vector<ArcLengthMap::Interval> intervals;
  int nodes = 0, iterations = 0, polished = 0, rounds = 0;
  double max_error = 0.0;
  std::string error;  // An exception's message (exceptions do not cross threads).
};

// Builds the intervals of segments [lo, hi).
RefineResult refine(const Path& path, const std::vector<double>& seg_len,
                    const std::vector<double>& seg_start, int lo, int hi, double total,
                    double tol_abs, const ArcLengthOptions& options) {
  RefineResult out;
  try {
    Context c{path, total, tol_abs, 1e-4 * tol_abs, options};
    std::vector<SpeedSeries> series;
    std::vector<Piece> stack;
    out.intervals.reserve(static_cast<size_t>(hi - lo) * 8);  // About a random walk's.
    for (int i = lo; i < hi; ++i)
      if (seg_len[i] > 0.0)
        build_segment(c, i, seg_len[i], series, stack, seg_start[i], out.intervals);
    out.nodes = c.nodes;
    out.iterations = c.iterations;
    out.polished = c.polished;
    out.rounds = c.rounds;
    out.max_error = c.max_error;
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace

Result<ArcLengthMap> build_arc_length_map(std::shared_ptr<const Path> path_ptr,
                                          const ArcLengthOptions& options,
                                          ArcLengthReport* report) {
  const auto started = std::chrono::steady_clock::now();
  if (!path_ptr) path_ptr = std::make_shared<const Path>();
  const Path& path = *path_ptr;
  const int n = path.segment_count();
  ArcLengthReport rep;
  rep.segments = n;
  try {
    std::vector<double> seg_len(static_cast<size_t>(n)), seg_start(static_cast<size_t>(n));
    double total = 0.0;
    for (int i = 0; i < n; ++i) {
      seg_start[i] = total;
      seg_len[i] = segment_arc_length(path, i);
      if (!std::isfinite(seg_len[i]))
        return Error::at(ErrorCode::kInvalidInput, Location::segment(i),
                         "the segment's length is not finite");
      total += seg_len[i];
    }
    const double tol_abs = std::max(options.relative_tolerance * total,
                                    8 * std::numeric_limits<double>::epsilon() * total);
    // Segments are independent: the workers take chunks of them in turn (a worker that gets
    // more of a shared machine does more chunks), then the chunks' intervals are concatenated in
    // order.
    constexpr int kChunk = 64;
    const int chunks = (n + kChunk - 1) / kChunk;
    const unsigned workers =
        options.threads > 0 ? static_cast<unsigned>(std::min(options.threads, std::max(chunks, 1)))
        : n >= 512          ? detail::worker_count()
                            : 1;
    std::vector<RefineResult> results(static_cast<size_t>(chunks));
    std::atomic<int> next_chunk{0};
    detail::for_each_range(workers, workers, [&](unsigned, size_t, size_t) {
      for (int k = next_chunk++; k < chunks; k = next_chunk++)
        results[k] = refine(path, seg_len, seg_start, k * kChunk, std::min(n, (k + 1) * kChunk),
                            total, tol_abs, options);
    });
    size_t count = 0;
    for (const RefineResult& r : results) {
      if (!r.error.empty()) throw std::runtime_error(r.error);
      rep.nodes_solved += r.nodes;
      rep.solver_iterations += r.iterations;
      rep.nodes_polished += r.polished;
      rep.refinement_rounds = std::max(rep.refinement_rounds, r.rounds);
      rep.max_error = std::max(rep.max_error, r.max_error);
      count += r.intervals.size();
    }
    std::vector<ArcLengthMap::Interval> intervals;
    intervals.reserve(count);
    for (const RefineResult& r : results)
      intervals.insert(intervals.end(), r.intervals.begin(), r.intervals.end());
    rep.intervals = static_cast<int>(intervals.size());
    rep.max_relative_error = total > 0 ? rep.max_error / total : 0.0;
    ArcLengthMap map(std::move(path_ptr), total, std::move(intervals));
    rep.bytes = map.intervals().size() * (sizeof(ArcLengthMap::Interval) + sizeof(double)) +
                (static_cast<size_t>(n) + 1) * sizeof(std::int32_t);
    rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (report) *report = rep;
    if (!(rep.max_error <= 1e3 * tol_abs))
      return Error{ErrorCode::kSolverFailed, "",
                   "arc-length map error " + format_number(rep.max_relative_error) +
                       " of the length stays above tolerance"};
    return map;
  } catch (const std::bad_alloc&) {
    return Error{ErrorCode::kLimitExceeded, "", "out of memory building the arc-length map"};
  } catch (const std::exception& e) {
    return Error{ErrorCode::kInternal, "", std::string("arc-length build failed: ") + e.what()};
  }
}

}  // namespace flightpath

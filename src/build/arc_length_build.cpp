// Building the arc-length map: the only translation unit that includes Ceres.
//
// Per segment, the inverse t(s) is represented on intervals of s by polynomials of degree
// ArcLengthMap::kDegree that interpolate t at its Chebyshev–Lobatto points. Each node t_k solves
// S(t_k) = s_k, where S(t) = ∫ |B'| dt is evaluated by adaptive Gauss–Legendre; the nodes of a
// batch form one Ceres problem (independent 1-D residuals (S(t) - s_k)/w with the analytic Jacobian
// |B'(t)|/w, bounds keeping t inside its interval). A verification pass then measures |S(t(s)) - s|
// between the nodes, where interpolation error peaks, and halves the intervals above tolerance.
#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "detail/parallel.hpp"
#include "flightpath/build/arc_length_build.hpp"
#include "runtime/quadrature.hpp"

namespace flightpath {
namespace {

constexpr int kNodes = ArcLengthMap::kDegree + 1;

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

double segment_speed(const Path& path, int seg, double t) {
  return path.is_cubic(seg) ? path.cubic(seg).speed(t) : path.segment(seg).derivative(t, 1).norm();
}

// The absolute accuracy of the quadratures below, set per build to a small fraction of the
// map's tolerance (thread_local: concurrent builds do not share it).
thread_local double quadrature_tolerance = 0.0;

// Segment-local arc length at t, from a reference point (t_ref, s_ref) of the same segment.
double local_s(const Path& path, int seg, double t_ref, double s_ref, double t) {
  const auto speed = [&](double x) { return segment_speed(path, seg, x); };
  if (t >= t_ref) return s_ref + detail::adaptive_integral(speed, t_ref, t, quadrature_tolerance);
  return s_ref - detail::adaptive_integral(speed, t, t_ref, quadrature_tolerance);
}

// The speed on one piece [a, b] of a segment as a Chebyshev series, integrated term by term, so
// that S(t) - S(a) costs O(kN) flops instead of an adaptive quadrature (Trefethen,
// "Approximation Theory and Approximation Practice", ch. 3 and 19). Used only where the series'
// tail shows it resolves the speed; the verification pass always integrates adaptively.
class SpeedSeries {
 public:
  static constexpr int kN = 32;

  // Fits the series; false when its tail is above `tolerance` (world units over the piece).
  bool fit(const Path& path, int seg, double a, double b, double tolerance) {
    a_ = a;
    b_ = b;
    // cos(π k (j + ½) / N): the Chebyshev points (k = 1) and the discrete cosine transform.
    static const std::array<std::array<double, kN>, kN> kCos = [] {
      std::array<std::array<double, kN>, kN> m{};
      for (int k = 0; k < kN; ++k)
        for (int j = 0; j < kN; ++j) m[k][j] = std::cos(M_PI * k * (j + 0.5) / kN);
      return m;
    }();
    std::array<double, kN> f{}, c{};
    for (int j = 0; j < kN; ++j)
      f[j] = segment_speed(path, seg, 0.5 * (a + b) + 0.5 * (b - a) * kCos[1][j]);
    for (int k = 0; k < kN; ++k) {
      double sum = 0.0;
      for (int j = 0; j < kN; ++j) sum += f[j] * kCos[k][j];
      c[k] = 2.0 * sum / kN;
    }
    // ∫ Σ' c_k T_k = Σ_{k≥1} (c_{k-1} - c_{k+1}) / (2k) T_k.
    coefficients_.fill(0.0);
    for (int k = 1; k <= kN; ++k) {
      const double prev = c[k - 1], next = k + 1 < kN ? c[k + 1] : 0.0;
      coefficients_[k] = (prev - next) / (2.0 * k);
    }
    // Drop the tail terms whose total contribution stays below a tenth of the tolerance: they
    // cost Clenshaw steps in every evaluation without changing S(t) measurably.
    terms_ = kN;
    for (double dropped = 0.0; terms_ > 1; --terms_) {
      dropped += std::abs(coefficients_[terms_]) * 0.5 * (b - a);
      if (dropped > 0.1 * tolerance) break;
    }
    offset_ = 0.0;
    for (int k = 1; k <= terms_; ++k) offset_ += (k % 2 ? -1.0 : 1.0) * coefficients_[k];
    const double tail = (std::abs(c[kN - 1]) + std::abs(c[kN - 2])) * (b - a);
    return tail <= tolerance;
  }
  // ∫_a^t |B'|, for t in [a, b].
  double integral(double t) const {
    const double x = std::clamp((2.0 * t - a_ - b_) / (b_ - a_), -1.0, 1.0);
    double b1 = 0.0, b2 = 0.0;  // Clenshaw.
    for (int k = terms_; k >= 1; --k) {
      const double b0 = 2.0 * x * b1 - b2 + coefficients_[k];
      b2 = b1;
      b1 = b0;
    }
    const double sum = x * b1 - b2;  // Σ_{k≥1} C_k T_k(x), C_0 = 0.
    return 0.5 * (b_ - a_) * (sum - offset_);
  }

 private:
  double a_ = 0.0, b_ = 1.0, offset_ = 0.0;
  int terms_ = kN;  // Terms 1..terms_ are evaluated.
  std::array<double, kN + 1> coefficients_{};
};

// One inverse point to solve: S(t) = target on [t_lo, t_hi], S measured from (t_ref, s_ref), by
// the piece's series when it has one (then t_ref = t_lo).
struct Node {
  int segment;
  double target, t_lo, t_hi, t_ref, s_ref, guess;
  double* out;
  const SpeedSeries* series = nullptr;
};

double node_distance(const Path& path, const Node& n, double t) {
  if (n.series) return n.s_ref + n.series->integral(t);
  return local_s(path, n.segment, n.t_ref, n.s_ref, t);
}

class InverseResidual final : public ceres::SizedCostFunction<1, 1> {
 public:
  InverseResidual(const Path* path, const Node& node, double scale)
      : path_(path), node_(node), inv_scale_(1.0 / scale) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double t = std::clamp(parameters[0][0], node_.t_lo, node_.t_hi);
    const double s = node_distance(*path_, node_, t);
    residuals[0] = (s - node_.target) * inv_scale_;
    if (jacobians && jacobians[0])
      jacobians[0][0] = segment_speed(*path_, node_.segment, t) * inv_scale_;
    return std::isfinite(residuals[0]);
  }

 private:
  const Path* path_;
  Node node_;
  double inv_scale_;
};

// Ends a solve once its cost is below a threshold (Ceres has no absolute cost tolerance).
class ConvergedCallback final : public ceres::IterationCallback {
 public:
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    return summary.cost <= cost_threshold ? ceres::SOLVER_TERMINATE_SUCCESSFULLY
                                          : ceres::SOLVER_CONTINUE;
  }
  double cost_threshold = 0.0;
};

struct SolveStats {
  int nodes = 0, iterations = 0, polished = 0;
};

// Safeguarded Newton–bisection for a node Ceres left above tolerance (it keeps the build
// usable whatever the solver reports; the report counts such nodes).
double polish(const Path& path, const Node& n, double t, double tol) {
  double a = n.t_lo, b = n.t_hi;
  for (int it = 0; it < 200; ++it) {
    const double f = node_distance(path, n, t) - n.target;
    if (std::abs(f) <= tol) break;
    if (f < 0)
      a = t;
    else
      b = t;
    const double d = segment_speed(path, n.segment, t);
    double next = d > 0 ? t - f / d : 0.5 * (a + b);
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    if (b - a <= 1e-17) break;
    t = next;
  }
  return t;
}

// Solves the nodes in batches, one Ceres problem per batch.
void solve_nodes(const Path& path, std::vector<Node>& nodes, const ArcLengthOptions& options,
                 double tol_abs, SolveStats* stats) {
  constexpr size_t kBatch = 512;
  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  // The Jacobian is diagonal (independent nodes), so the normal equations are diagonal too: a
  // sparse Cholesky factorizes them in linear time. Without a sparse library, conjugate
  // gradients with a Jacobi preconditioner solve each step in one iteration.
  if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::EIGEN_SPARSE)) {
    so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    so.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  } else if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)) {
    so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    so.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  } else {
    so.linear_solver_type = ceres::CGNR;
    so.preconditioner_type = ceres::JACOBI;
  }
  so.max_num_iterations = options.max_solver_iterations;
  // Residuals are scaled by the node's distance from its reference point, so these are
  // relative: Newton converges quadratically and stops once a step no longer moves t.
  so.function_tolerance = 1e-20;
  so.gradient_tolerance = 1e-20;
  so.parameter_tolerance = 1e-16;
  so.initial_trust_region_radius = 1e12;  // Start as Gauss–Newton: the guesses are close.
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.num_threads = 1;
  ConvergedCallback converged;
  so.callbacks.push_back(&converged);
  for (size_t start = 0; start < nodes.size(); start += kBatch) {
    const size_t end = std::min(nodes.size(), start + kBatch);
    std::vector<double> t(end - start);
    ceres::Problem problem;
    size_t in_problem = 0;
    double max_scale = 0.0;
    for (size_t k = start; k < end; ++k) {
      Node& n = nodes[k];
      double& x = t[k - start];
      x = std::clamp(n.guess, n.t_lo, n.t_hi);
      // A guess already within tolerance (an exact node, a straight segment) needs no solve.
      if (std::abs(node_distance(path, n, x) - n.target) <= 1e-3 * tol_abs) continue;
      ++in_problem;
      const double scale = std::max(std::abs(n.target - n.s_ref), tol_abs);
      max_scale = std::max(max_scale, scale);
      problem.AddResidualBlock(new InverseResidual(&path, n, scale), nullptr, &x);
      if (!(n.t_hi > n.t_lo)) problem.SetParameterBlockConstant(&x);
    }
    if (in_problem > 0) {
      // Every |S(t) - s_k| = |r_k|·scale_k is within the nodes' tolerance once the cost
      // ½Σr² is below ½(0.01·tol / max scale)²: stop there rather than iterate until the steps
      // vanish (Newton from close guesses gets there in an iteration or two).
      const double r_max = 0.01 * tol_abs / max_scale;
      converged.cost_threshold = 0.5 * r_max * r_max;
      ceres::Solver::Summary summary;
      ceres::Solve(so, &problem, &summary);
      stats->iterations += static_cast<int>(summary.iterations.size());
    }
    for (size_t k = start; k < end; ++k) {
      Node& n = nodes[k];
      double x = std::clamp(t[k - start], n.t_lo, n.t_hi);
      if (!std::isfinite(x)) x = n.guess;
      const double r = node_distance(path, n, x) - n.target;
      if (!(std::abs(r) <= 0.01 * tol_abs)) {
        x = polish(path, n, x, 0.01 * tol_abs);
        ++stats->polished;
      }
      *n.out = x;
    }
    stats->nodes += static_cast<int>(end - start);
  }
}

// An interval under construction, segment-local: s in [s_lo, s_hi], t in [t_lo, t_hi].
struct Piece {
  int segment;
  double s_lo, s_hi, t_lo, t_hi;
  std::array<double, kNodes> t{};  // t at the nodes.
  int depth = 0;
  double error = 0.0;
};

double node_s(const Piece& p, int k) {
  return p.s_lo + 0.5 * (node_x()[k] + 1.0) * (p.s_hi - p.s_lo);
}

std::array<double, kNodes> coefficients_of(const Piece& p) {
  Eigen::Matrix<double, kNodes, 1> values;
  for (int k = 0; k < kNodes; ++k) values[k] = p.t[k];
  const Eigen::Matrix<double, kNodes, 1> c = inverse_vandermonde() * values;
  std::array<double, kNodes> out{};
  for (int k = 0; k < kNodes; ++k) out[k] = c[k];
  return out;
}

double eval(const std::array<double, kNodes>& c, double x) {
  double r = 0;
  for (int k = kNodes - 1; k >= 0; --k) r = r * x + c[k];
  return r;
}

// t(s) on a piece through the forward points (S(t_k), t_k) at its Chebyshev–Lobatto parameters
// t_k, in barycentric form (Berrut and Trefethen, "Barycentric Lagrange Interpolation", 2004).
class ForwardInterpolant {
 public:
  ForwardInterpolant(const Piece& p, const SpeedSeries& series) {
    for (int k = 0; k < kNodes; ++k) {
      t_[k] = p.t_lo + 0.5 * (node_x()[k] + 1.0) * (p.t_hi - p.t_lo);
      s_[k] = p.s_lo + series.integral(t_[k]);
    }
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
  std::array<double, kNodes> s_{}, t_{}, w_{};
};

// Adds the interior-node solves of a piece whose end parameters are known. With a series, the
// initial guesses come from the forward interpolant (no solve); without one, from the cubic
// Hermite interpolant with end slopes dt/ds = 1/|B'|, limited to stay monotone (Fritsch–Carlson).
void add_interior_nodes(const Path& path, Piece& p, const SpeedSeries* series,
                        std::vector<Node>& nodes) {
  p.t[0] = p.t_lo;
  p.t[kNodes - 1] = p.t_hi;
  const double w = p.s_hi - p.s_lo, dt = p.t_hi - p.t_lo;
  std::optional<ForwardInterpolant> forward;
  if (series) forward.emplace(p, *series);
  const double secant = w > 0.0 ? dt / w : 0.0;
  const auto slope = [&](double t) {
    const double v = segment_speed(path, p.segment, t);
    return v > 0.0 ? std::min(1.0 / v, 3.0 * secant) : 3.0 * secant;
  };
  const double m0 = series ? 0.0 : slope(p.t_lo) * w, m1 = series ? 0.0 : slope(p.t_hi) * w;
  for (int k = 1; k < kNodes - 1; ++k) {
    const double s = node_s(p, k);
    double guess;
    if (forward) {
      guess = (*forward)(s);
    } else {
      const double f = w > 0.0 ? (s - p.s_lo) / w : 0.0;
      const double h00 = (1 + 2 * f) * (1 - f) * (1 - f), h10 = f * (1 - f) * (1 - f);
      const double h01 = f * f * (3 - 2 * f), h11 = f * f * (f - 1);
      guess = h00 * p.t_lo + h10 * m0 + h01 * p.t_hi + h11 * m1;
    }
    if (!std::isfinite(guess)) guess = p.t_lo + (w > 0.0 ? (s - p.s_lo) / w : 0.0) * dt;
    nodes.push_back({p.segment, s, p.t_lo, p.t_hi, p.t_lo, p.s_lo, guess, &p.t[k], series});
  }
}

// What a piece may be split into before any solve.
struct SplitLimits {
  double tol_abs, total;
  int max_depth;
};

bool too_small(const Piece& p, double total) {
  return (p.s_hi - p.s_lo) <= 1e-14 * total || p.t_hi - p.t_lo <= 1e-15;
}

// Fits a series for every piece (where it resolves the speed) and adds their interior nodes.
// A piece whose forward interpolant already misses t(s) between its points by more than the
// tolerance (an estimate of the degree-7 inverse's own error, from series evaluations only)
// is halved in t first, as the verification pass would after solving it: its solves and
// checks are saved. The verification still decides.
void add_all_interior_nodes(const Path& path, std::vector<Piece>& pieces,
                            std::vector<SpeedSeries>& series, double tolerance,
                            const SplitLimits& limits, std::vector<Node>& nodes) {
  std::vector<Piece> work(pieces.rbegin(), pieces.rend()), ready;
  std::vector<SpeedSeries> fitted;
  std::vector<char> has_series;
  ready.reserve(pieces.size());
  while (!work.empty()) {
    Piece p = work.back();
    work.pop_back();
    SpeedSeries fit;
    const bool ok = fit.fit(path, p.segment, p.t_lo, p.t_hi, tolerance);
    if (ok && p.depth < limits.max_depth && !too_small(p, limits.total)) {
      const ForwardInterpolant forward(p, fit);
      double worst = 0.0;
      for (int k = 0; k + 1 < kNodes; ++k) {
        const double x = 0.5 * (node_x()[k] + node_x()[k + 1]);
        const double t = p.t_lo + 0.5 * (x + 1.0) * (p.t_hi - p.t_lo);
        const double miss = std::abs(forward(p.s_lo + fit.integral(t)) - t);
        worst = std::max(worst, miss * segment_speed(path, p.segment, t));
      }
      if (worst > limits.tol_abs) {  // NaN (a stalled speed) keeps the piece.
        const double t_mid = 0.5 * (p.t_lo + p.t_hi);
        const double s_mid = std::clamp(p.s_lo + fit.integral(t_mid), p.s_lo, p.s_hi);
        work.push_back({p.segment, s_mid, p.s_hi, t_mid, p.t_hi, {}, p.depth + 1});
        work.push_back({p.segment, p.s_lo, s_mid, p.t_lo, t_mid, {}, p.depth + 1});
        continue;
      }
    }
    ready.push_back(p);
    fitted.push_back(fit);
    has_series.push_back(ok);
  }
  pieces = std::move(ready);
  series = std::move(fitted);
  for (size_t k = 0; k < pieces.size(); ++k)
    add_interior_nodes(path, pieces[k], has_series[k] ? &series[k] : nullptr, nodes);
}

// The largest |S(t(s)) - s| between the nodes; infinity when t(s) is not increasing there.
double measure(const Path& path, const Piece& p) {
  const auto c = coefficients_of(p);
  double worst = 0.0, previous_t = p.t_lo;
  for (int k = 0; k + 1 < kNodes; ++k) {
    const double x = 0.5 * (node_x()[k] + node_x()[k + 1]);
    const double s_target = p.s_lo + 0.5 * (x + 1.0) * (p.s_hi - p.s_lo);
    const double t = eval(c, x);
    if (!(t >= previous_t - 1e-15) || t > p.t[k + 1] + 1e-15 || t < p.t[k] - 1e-15)
      return std::numeric_limits<double>::infinity();
    previous_t = t;
    const double s = local_s(path, p.segment, p.t[k], node_s(p, k), std::clamp(t, p.t_lo, p.t_hi));
    worst = std::max(worst, std::abs(s - s_target));
  }
  return worst;
}

struct RefineResult {
  std::vector<Piece> done;
  SolveStats stats;
  int rounds = 0;
  std::string error;  // An exception's message (exceptions do not cross threads).
};

// Builds and refines the pieces of segments [lo, hi).
RefineResult refine(const Path& path, const std::vector<double>& seg_len, int lo, int hi,
                    double total, double tol_abs, const ArcLengthOptions& options) {
  RefineResult out;
  try {
    quadrature_tolerance = 1e-4 * tol_abs;
    // One piece per segment of positive length to start with; its ends are t = 0 and 1.
    std::vector<Piece> active;
    for (int i = lo; i < hi; ++i)
      if (seg_len[i] > 0.0) active.push_back({i, 0.0, seg_len[i], 0.0, 1.0});
    std::vector<Node> nodes;
    std::vector<SpeedSeries> series;
    const SplitLimits limits{tol_abs, total, options.max_refinements};
    add_all_interior_nodes(path, active, series, quadrature_tolerance, limits, nodes);
    solve_nodes(path, nodes, options, tol_abs, &out.stats);
    for (int round = 0; !active.empty(); ++round) {
      std::vector<Piece> failed;
      for (Piece& p : active) {
        // No query can miss by more than the piece's own width in s: that bounds pieces too
        // small to measure (a segment of length 1e-25 next to ones of length 1).
        p.error = std::min(measure(path, p), p.s_hi - p.s_lo);
        if (p.error <= tol_abs || p.depth >= options.max_refinements || too_small(p, total)) {
          out.done.push_back(p);
        } else {
          failed.push_back(p);
        }
      }
      if (failed.empty()) break;
      out.rounds = round + 1;
      // Halve each failed piece in t (not in s): near a point where the speed nearly vanishes
      // t(s) behaves like a square root, and halving t shrinks s there four times faster. The
      // new boundary's distance is a quadrature from the nearest node below it, no solve.
      active.clear();
      active.reserve(2 * failed.size());
      for (const Piece& p : failed) {
        const double t_mid = 0.5 * (p.t_lo + p.t_hi);
        int k = 0;
        while (k + 1 < kNodes && p.t[k + 1] <= t_mid) ++k;
        const double s_mid =
            std::clamp(local_s(path, p.segment, p.t[k], node_s(p, k), t_mid), p.s_lo, p.s_hi);
        active.push_back({p.segment, p.s_lo, s_mid, p.t_lo, t_mid, {}, p.depth + 1});
        active.push_back({p.segment, s_mid, p.s_hi, t_mid, p.t_hi, {}, p.depth + 1});
      }
      nodes.clear();
      add_all_interior_nodes(path, active, series, quadrature_tolerance, limits, nodes);
      solve_nodes(path, nodes, options, tol_abs, &out.stats);
    }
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
    // Segments are independent: split them between worker threads (each with its own Ceres
    // problems), then merge the finished pieces.
    const unsigned workers = n >= 512 ? detail::worker_count() : 1;
    std::vector<RefineResult> results(workers);
    detail::for_each_range(static_cast<size_t>(n), workers, [&](unsigned w, size_t lo, size_t hi) {
      results[w] = refine(path, seg_len, static_cast<int>(lo), static_cast<int>(hi), total, tol_abs,
                          options);
    });
    SolveStats stats;
    std::vector<Piece> done;
    for (RefineResult& r : results) {
      if (!r.error.empty()) throw std::runtime_error(r.error);
      stats.nodes += r.stats.nodes;
      stats.iterations += r.stats.iterations;
      stats.polished += r.stats.polished;
      rep.refinement_rounds = std::max(rep.refinement_rounds, r.rounds);
      done.insert(done.end(), r.done.begin(), r.done.end());
    }
    std::sort(done.begin(), done.end(), [](const Piece& a, const Piece& b) {
      return a.segment != b.segment ? a.segment < b.segment : a.s_lo < b.s_lo;
    });
    std::vector<ArcLengthMap::Interval> intervals;
    intervals.reserve(done.size());
    for (const Piece& p : done) {
      rep.max_error = std::max(rep.max_error, p.error);
      ArcLengthMap::Interval iv;
      iv.s_start = seg_start[p.segment] + p.s_lo;
      iv.inv_half_width = 2.0 / (p.s_hi - p.s_lo);
      iv.segment = p.segment;
      iv.coefficients = coefficients_of(p);
      intervals.push_back(iv);
    }
    rep.intervals = static_cast<int>(intervals.size());
    rep.nodes_solved = stats.nodes;
    rep.solver_iterations = stats.iterations;
    rep.max_relative_error = total > 0 ? rep.max_error / total : 0.0;
    ArcLengthMap map(std::move(path_ptr), total, std::move(intervals));
    rep.bytes = map.intervals().size() * (sizeof(ArcLengthMap::Interval) + sizeof(double)) +
                (static_cast<size_t>(n) + 1) * sizeof(std::int32_t);
    rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (report) *report = rep;
    if (!(rep.max_error <= 1e3 * tol_abs))
      return Error{ErrorCode::kSolverFailed, "",
                   "arc-length map error " + std::to_string(rep.max_relative_error) +
                       " of the length stays above tolerance"};
    return map;
  } catch (const std::bad_alloc&) {
    return Error{ErrorCode::kLimitExceeded, "", "out of memory building the arc-length map"};
  } catch (const std::exception& e) {
    return Error{ErrorCode::kInternal, "", std::string("arc-length build failed: ") + e.what()};
  }
}

}  // namespace flightpath

// The jerk-limited fastest node speeds by an interior-point method (see jerk_limited_speeds.hpp).
//
// In squared speeds x_i = v_i² (the ends at rest, x = 0, are constants) a cell's acceleration is
// (x_{i+1} − x_i)/(2·Δs_i), a node's step the difference of its cells' and every cap a bound:
// all linear. The time Σ 2·Δs/(√x_i + √x_{i+1}) is convex (one over a concave, positive sum), as
// are the shares Δs/(√x_a + √x_b), so a step bounded by J times the share's tangent plane is a
// linear limit that implies the true one. The method is primal–dual with Mehrotra's
// predictor–corrector (Nocedal & Wright, Numerical Optimization, 2nd ed., §14.2 and §19.3), the
// tangent planes renewed at every iterate (which stays strictly within the true limits: a share
// is above its plane). Every limit touches at most three consecutive nodes, so each iteration
// solves a pentadiagonal system by LDLᵀ in O(n).
//
// Ceres's least-squares and line-search solvers were tried on this problem first (speeds or their
// squares as variables; the limits as hinge penalties, or as equalities with bounded slacks) and
// stalled near their start on a grid of 477 nodes: a hinge's inactive side is invisible to
// Gauss–Newton, bounded slacks are projected away, and L-BFGS crawls along the chain of steps.
#include "build/jerk_limited_speeds.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace flightpath {

namespace {

using timing_detail::Values;

// The duality gap the iterations stop at, relative to the time: the motion is then within that
// of the grid's least time (far below what the grid's discretization leaves).
constexpr double kGap = 1e-6;
// The largest residual slack_k(x) − s_k, over the limit's scale, of an answer.
constexpr double kResidual = 1e-9;

// A linear limit c − Σ_k a[k]·x[node + k] ≥ 0 over up to three consecutive nodes; var[k] is
// the variable index of node + k (−1 for an end, whose x is 0, or an unused entry).
struct Limit {
  std::array<double, 3> a;
  std::array<long, 3> var;
  double c;
  double scale;  // Its typical slack (A, J·share_cap, a cap²), for the start and residuals.
};

class Problem {
 public:
  Problem(const Values& s, const Values& lo2, const Values& hi2, const JerkStepLimits& limits)
      : s_(s), lo2_(lo2), hi2_(hi2), l_(limits), n_(s.size()), m_(s.size() - 2) {}

  double time(const Values& x) const {
    double t = 0.0;
    for (std::size_t i = 0; i + 1 < n_; ++i)
      t += 2.0 * (s_[i + 1] - s_[i]) / (std::sqrt(x[i]) + std::sqrt(x[i + 1]));
    return t;
  }

  // The limits, the steps' shares taken as their tangent planes at `at`.
  void set_limits(const Values& at) {
    limits_.clear();
    const long n = static_cast<long>(n_);
    const auto var = [&](long i) { return i > 0 && i + 1 < n ? i - 1 : -1L; };
    const auto add = [&](long node, std::array<double, 3> a, double c, double scale) {
      Limit l{a, {var(node), var(node + 1), var(node + 2)}, c, scale};
      for (int k = 0; k < 3; ++k)
        if (a[k] == 0.0) l.var[k] = -1;
      limits_.push_back(l);
    };
    for (long i = 1; i + 1 < n; ++i) {
      add(i, {1.0, 0.0, 0.0}, hi2_[i], hi2_[i]);    // x ≤ cap².
      add(i, {-1.0, 0.0, 0.0}, -lo2_[i], hi2_[i]);  // x ≥ floor².
    }
    for (long i = 0; i + 1 < n; ++i) {
      const double k = 1.0 / (2.0 * (s_[i + 1] - s_[i]));
      add(i, {-k, k, 0.0}, l_.A, l_.A);  // (x_{i+1} − x_i)/(2·Δs) ≤ A, and ≥ −A.
      add(i, {k, -k, 0.0}, l_.A, l_.A);
    }
    for (long i = 0; i < n; ++i) {
      // The step at node i: its cells' accelerations, after minus before (coefficients on
      // nodes i − 1, i, i + 1), and its share with the share's gradient at `at`.
      std::array<double, 3> change{0.0, 0.0, 0.0}, grad{0.0, 0.0, 0.0};
      double share = 0.0;
      const auto cell = [&](long a, long b, int ka, int kb, double sign) {
        const double ds = s_[b] - s_[a], q = std::sqrt(at[a]) + std::sqrt(at[b]);
        change[ka] -= sign / (2.0 * ds);
        change[kb] += sign / (2.0 * ds);
        share += ds / q;
        // d/dx_a of Δs/(√x_a + √x_b) = −Δs/(2·√x_a·q²); the ends are constants.
        if (var(a) >= 0) grad[ka] -= ds / (2.0 * std::sqrt(at[a]) * q * q);
        if (var(b) >= 0) grad[kb] -= ds / (2.0 * std::sqrt(at[b]) * q * q);
      };
      if (i > 0) cell(i - 1, i, 0, 1, -1.0);
      if (i + 1 < n) cell(i, i + 1, 1, 2, 1.0);
      const double cap = l_.J * l_.share_cap;
      add(i - 1, change, cap, cap);  // change ≤ J·share_cap, and ≥ −J·share_cap.
      add(i - 1, {-change[0], -change[1], -change[2]}, cap, cap);
      // change ≤ J·(share + grad·(x − at)): c = J·(share − grad·at), a = change − J·grad.
      double c = share;
      for (int k = 0; k < 3; ++k)
        if (var(i - 1 + k) >= 0) c -= grad[k] * at[static_cast<std::size_t>(i - 1 + k)];
      c *= l_.J;
      std::array<double, 3> up, down;
      for (int k = 0; k < 3; ++k) up[k] = change[k] - l_.J * grad[k];
      for (int k = 0; k < 3; ++k) down[k] = -change[k] - l_.J * grad[k];
      add(i - 1, up, c, cap);
      add(i - 1, down, c, cap);
    }
  }

  double slack(const Limit& l, const Values& x) const {
    double g = l.c;
    for (int k = 0; k < 3; ++k)
      if (l.var[k] >= 0) g -= l.a[k] * x[static_cast<std::size_t>(l.var[k] + 1)];
    return g;
  }
  // The slack variables s_k, each the limit's slack at x or a hundredth of its scale if more
  // (the start need not be within the limits: s − slack(x) is a residual the steps remove),
  // and the multipliers on the central path of complementarity mu: λ_k = mu/s_k.
  void start(const Values& x, double mu, std::vector<double>& s, std::vector<double>& lam) const {
    s.resize(limits_.size()), lam.resize(limits_.size());
    for (std::size_t k = 0; k < limits_.size(); ++k) {
      const double g = slack(limits_[k], x);
      s[k] = std::max(g, 1e-2 * limits_[k].scale);
      lam[k] = mu / s[k];
    }
  }
  std::size_t limit_count() const { return limits_.size(); }

  // One primal–dual step from a start that may be outside the limits (Nocedal & Wright §19.3):
  // Newton on ∇T + Σ λ_k·a_k = 0, slack_k(x) − s_k = 0, λ_k·s_k = μ, predictor then corrector.
  // With r_k = slack_k(x) − s_k, the slacks' steps ds = r − a·dx and the multipliers'
  // dλ = (μ'_k − λ·s − λ·ds)/s eliminated, both solve the pentadiagonal
  // (∇²T + Σ (λ/s)·a·aᵀ)·dx = −∇T − Σ a·(μ'_k − λ_k·r_k)/s_k, factored once. Returns the gap
  // Σ λ·s before the step and in `infeasible` the largest |r_k|/scale_k, or a negative gap when
  // the solve fails.
  double primal_dual_step(Values& x, std::vector<double>& s, std::vector<double>& lam,
                          double* infeasible) {
    const std::size_t nl = limits_.size();
    d0_.assign(m_, 0.0), d1_.assign(m_, 0.0), d2_.assign(m_, 0.0), grad_.assign(m_, 0.0);
    time_derivatives(x);
    r_.resize(nl), ds_.resize(nl), dlam_.resize(nl), target_.assign(nl, 0.0);
    double gap = 0.0, worst = 0.0;
    for (std::size_t k = 0; k < nl; ++k) {
      const Limit& l = limits_[k];
      r_[k] = slack(l, x) - s[k];
      worst = std::max(worst, std::abs(r_[k]) / l.scale);
      gap += lam[k] * s[k];
      const double w = lam[k] / s[k];
      for (int i = 0; i < 3; ++i) {
        if (l.var[i] < 0) continue;
        const std::size_t j = static_cast<std::size_t>(l.var[i]);
        d0_[j] += w * l.a[i] * l.a[i];
        for (int i2 = i + 1; i2 < 3; ++i2)
          if (l.var[i2] >= 0) (i2 == i + 1 ? d1_ : d2_)[j] += w * l.a[i] * l.a[i2];
      }
    }
    *infeasible = worst;
    if (!factor()) return -1.0;
    double alpha_p = 1.0, alpha_d = 1.0;
    // The step for the targets μ'_k in target_, and the largest steps keeping s and λ positive.
    const auto step = [&] {
      dx_.assign(m_, 0.0);
      for (std::size_t j = 0; j < m_; ++j) dx_[j] = -grad_[j];
      for (std::size_t k = 0; k < nl; ++k) {
        const Limit& l = limits_[k];
        const double push = (target_[k] - lam[k] * r_[k]) / s[k];
        for (int i = 0; i < 3; ++i)
          if (l.var[i] >= 0) dx_[static_cast<std::size_t>(l.var[i])] -= l.a[i] * push;
      }
      if (!solve()) return false;
      alpha_p = alpha_d = 1.0;
      for (std::size_t k = 0; k < nl; ++k) {
        const Limit& l = limits_[k];
        double d = 0.0;
        for (int i = 0; i < 3; ++i)
          if (l.var[i] >= 0) d += l.a[i] * dx_[static_cast<std::size_t>(l.var[i])];
        ds_[k] = r_[k] - d;
        dlam_[k] = (target_[k] - lam[k] * s[k] - lam[k] * ds_[k]) / s[k];
        if (ds_[k] < 0.0) alpha_p = std::min(alpha_p, -s[k] / ds_[k]);
        if (dlam_[k] < 0.0) alpha_d = std::min(alpha_d, -lam[k] / dlam_[k]);
      }
      return true;
    };
    // Predictor (μ' = 0); the gap it would reach sets the centring σ = (gap_aff/gap)³; the
    // corrector aims at σ·gap/m less the predictor's second-order term ds·dλ.
    if (!step()) return -1.0;
    double gap_aff = 0.0;
    for (std::size_t k = 0; k < nl; ++k)
      gap_aff += (s[k] + alpha_p * ds_[k]) * (lam[k] + alpha_d * dlam_[k]);
    const double sigma = std::pow(std::max(gap_aff, 0.0) / gap, 3.0);
    const double mu = sigma * gap / static_cast<double>(nl);
    for (std::size_t k = 0; k < nl; ++k) target_[k] = mu - ds_[k] * dlam_[k];
    if (!step()) return -1.0;
    // The squared speeds stay positive (√x is defined) while a floor may still be broken.
    for (std::size_t j = 0; j < m_; ++j)
      if (dx_[j] < 0.0) alpha_p = std::min(alpha_p, -0.5 * x[j + 1] / dx_[j]);
    alpha_p = std::min(1.0, 0.99 * alpha_p), alpha_d = std::min(1.0, 0.99 * alpha_d);
    for (std::size_t j = 0; j < m_; ++j) x[j + 1] += alpha_p * dx_[j];
    for (std::size_t k = 0; k < nl; ++k) s[k] += alpha_p * ds_[k], lam[k] += alpha_d * dlam_[k];
    return gap;
  }

 private:
  // The time's gradient and Hessian: each cell's 2×2 in its variable nodes, for
  // h = c/(√a + √b): h_a = −c/(2·√a·q²), h_aa = c·(1/(2·a·q³) + 1/(4·a·√a·q²)),
  // h_ab = c/(2·q³·√a·√b), q = √a + √b.
  void time_derivatives(const Values& x) {
    for (std::size_t i = 0; i + 1 < n_; ++i) {
      const double c = 2.0 * (s_[i + 1] - s_[i]);
      const double ra = std::sqrt(x[i]), rb = std::sqrt(x[i + 1]), q = ra + rb;
      const bool va = i > 0, vb = i + 2 < n_;
      if (va) {
        grad_[i - 1] -= c / (2.0 * ra * q * q);
        d0_[i - 1] += c * (1.0 / (2.0 * x[i] * q * q * q) + 1.0 / (4.0 * x[i] * ra * q * q));
      }
      if (vb) {
        grad_[i] -= c / (2.0 * rb * q * q);
        d0_[i] += c * (1.0 / (2.0 * x[i + 1] * q * q * q) + 1.0 / (4.0 * x[i + 1] * rb * q * q));
      }
      if (va && vb) d1_[i - 1] += c / (2.0 * q * q * q * ra * rb);
    }
  }

  // LDLᵀ of the pentadiagonal (d0, d1, d2): L(i, i−2) = H(i, i−2)/D(i−2),
  // L(i, i−1) = (H(i, i−1) − L(i, i−2)·L(i−1, i−2)·D(i−2))/D(i−1), D(i) = H(i, i) − Σ L²·D.
  bool factor() {
    l1_.assign(m_, 0.0), l2_.assign(m_, 0.0), D_.assign(m_, 0.0);
    for (std::size_t i = 0; i < m_; ++i) {
      if (i >= 2) l2_[i] = d2_[i - 2] / D_[i - 2];
      if (i >= 1)
        l1_[i] = (d1_[i - 1] - (i >= 2 ? l2_[i] * l1_[i - 1] * D_[i - 2] : 0.0)) / D_[i - 1];
      double d = d0_[i];
      if (i >= 1) d -= l1_[i] * l1_[i] * D_[i - 1];
      if (i >= 2) d -= l2_[i] * l2_[i] * D_[i - 2];
      if (!(d > 0.0) || !std::isfinite(d)) return false;
      D_[i] = d;
    }
    return true;
  }
  // dx_ ← (L·D·Lᵀ)⁻¹·dx_.
  bool solve() {
    for (std::size_t i = 0; i < m_; ++i) {
      if (i >= 1) dx_[i] -= l1_[i] * dx_[i - 1];
      if (i >= 2) dx_[i] -= l2_[i] * dx_[i - 2];
    }
    for (std::size_t i = 0; i < m_; ++i) dx_[i] /= D_[i];
    for (std::size_t i = m_; i-- > 0;) {
      if (i + 1 < m_) dx_[i] -= l1_[i + 1] * dx_[i + 1];
      if (i + 2 < m_) dx_[i] -= l2_[i + 2] * dx_[i + 2];
    }
    for (double d : dx_)
      if (!std::isfinite(d)) return false;
    return true;
  }

  const Values &s_, &lo2_, &hi2_;
  JerkStepLimits l_;
  std::size_t n_, m_;  // Nodes, variables (the inner nodes).
  std::vector<Limit> limits_;
  std::vector<double> d0_, d1_, d2_, grad_, dx_, l1_, l2_, D_, r_, ds_, dlam_, target_;
};

}  // namespace

timing_detail::Values jerk_limited_node_speeds(const timing_detail::SpeedGrid& g,
                                               const timing_detail::Values& start,
                                               const JerkStepLimits& limits, int max_iterations,
                                               JerkSolveReport* report) {
  JerkSolveReport local;
  JerkSolveReport& r = report ? *report : local;
  r = {};
  const std::size_t n = g.s.size();
  if (n < 3) return start;
  double top = 0.0;
  for (double cap : g.node_cap) top = std::max(top, cap);
  // Each node under its own and its cells' caps, and above a millionth of the largest cap (a
  // cell between two stopped nodes would take forever), or half a lower cap (a stop's).
  Values lo2(n, 0.0), hi2(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double cap = std::min({g.node_cap[i], g.cell_cap[i - 1], g.cell_cap[i]});
    const double floor = std::min(1e-6 * top, 0.5 * cap);
    hi2[i] = cap * cap, lo2[i] = floor * floor;
  }
  Problem problem(g.s, lo2, hi2, limits);
  // The start inside the caps and floors (the other limits may be broken: the iterations
  // remove that), from the central path at a gap of a tenth of its time.
  Values x(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i)
    x[i] = std::clamp(start[i] * start[i], 1.0001 * lo2[i], 0.9999 * hi2[i]);
  r.initial_time = problem.time(x);
  problem.set_limits(x);
  std::vector<double> s, lam;
  problem.start(x, 0.1 * r.initial_time / static_cast<double>(problem.limit_count()), s, lam);
  // Stopped early when the gap grows a thousandfold over its least (the factorization has lost
  // its precision: key caps of 10⁻⁹ beside speeds of 1 put 10³⁶ between the Hessian's entries,
  // and a red team's document ran its 200 iterations for 12 s after that), or when the limits
  // are still broken by a thousandth of their scale after half the iterations.
  // (A diverging step has moved x already: its residuals, measured before it, no longer hold.)
  double infeasible = 1.0, least_gap = std::numeric_limits<double>::infinity();
  bool diverged = false;
  while (r.iterations < max_iterations) {
    ++r.iterations;
    const double gap = problem.primal_dual_step(x, s, lam, &infeasible);
    if (!(gap >= 0.0)) break;  // The solve failed; x is unchanged.
    if (gap > 1e3 * least_gap) {
      diverged = true;
      break;
    }
    least_gap = std::min(least_gap, gap);
    problem.set_limits(x);
    if (gap < kGap * problem.time(x) && infeasible < kResidual) break;
    if (2 * r.iterations > max_iterations && infeasible > 1e-3) break;
  }
  r.within_limits = !diverged && infeasible < kResidual;
  if (!r.within_limits) return start;
  r.final_time = problem.time(x);
  Values v(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) v[i] = std::sqrt(x[i]);
  return v;
}

}  // namespace flightpath

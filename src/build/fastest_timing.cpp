// Mode "fastest": node speeds minimizing the total time, with Ceres (see fastest_timing.hpp).
//
// Variables: the speed v_i at each grid node (bounded by its cap). Residuals: sqrt(2·dt_i) per
// cell, dt_i = 2·Δs_i/(v_i + v_{i+1}) (constant acceleration), so the cost ½Σr² is the total
// time; penalties on the acceleration beyond max_accel in each cell; and for each windowed key
// hinges on its arrival time outside its window (zero inside, so a window the motion meets
// anyway does not constrain it). The penalty weight grows over a few rounds, each warm-started
// from the last. When the forward–backward speeds already meet every window they are optimal
// (the largest speeds within the caps and max_accel, pointwise) and are returned as they are.
// Each hinge's Jacobian row spans every cell before its key, so the normal equations are dense
// over them: the solve suits windows on paths of up to a few thousand cells.
#include "build/fastest_timing.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

namespace flightpath {

namespace {

using timing_detail::Values;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kMaxSolvedNodes = 1000;
constexpr double kMaxWindowWork = 2e7;

struct CellTime {
  double ds;
  template <class T>
  bool operator()(const T* a, const T* b, T* r) const {
    const T sum = a[0] + b[0] + T(1e-300);
    r[0] = sqrt(T(4.0 * ds) / sum);  // sqrt(2·dt), dt = 2·ds/(a + b).
    return true;
  }
};

struct CellAccel {
  double ds, A, weight;
  template <class T>
  bool operator()(const T* a, const T* b, T* r) const {
    const T accel = (b[0] * b[0] - a[0] * a[0]) / T(2.0 * ds);
    const T over = accel - T(A), under = -accel - T(A);
    r[0] = over > T(0.0) ? T(weight / A) * over : T(0.0);
    r[1] = under > T(0.0) ? T(weight / A) * under : T(0.0);
    return true;
  }
};

// A key's arrival T = Σ_cells 2·Δs/(v_i + v_{i+1}) over the cells [0, last) before it, kept in
// [lo, hi] by hinges: weight·max(0, lo − T) and weight·max(0, T − hi) (a side without a bound
// is infinite and never active). Parameter blocks: v_0..v_last.
class WindowHinge : public ceres::CostFunction {
 public:
  WindowHinge(const Values* s, std::size_t last, double lo, double hi, double weight)
      : s_(s), last_(last), lo_(lo), hi_(hi), weight_(weight) {
    set_num_residuals(2);
    for (std::size_t i = 0; i <= last; ++i) mutable_parameter_block_sizes()->push_back(1);
  }
  bool Evaluate(double const* const* p, double* r, double** J) const override {
    double time = 0.0;
    for (std::size_t i = 0; i < last_; ++i)
      time += 2.0 * ((*s_)[i + 1] - (*s_)[i]) / std::max(p[i][0] + p[i + 1][0], 1e-300);
    const bool early = time<lo_, late = time> hi_;
    r[0] = early ? weight_ * (lo_ - time) : 0.0;
    r[1] = late ? weight_ * (time - hi_) : 0.0;
    if (!J) return true;
    for (std::size_t i = 0; i <= last_; ++i)
      if (J[i]) J[i][0] = J[i][1] = 0.0;
    if (!early && !late) return true;
    for (std::size_t i = 0; i < last_; ++i) {
      const double sum = std::max(p[i][0] + p[i + 1][0], 1e-300);
      // dT/dv of 2·Δs/(a + b) is −2·Δs/(a + b)² for both ends.
      const double d = -2.0 * ((*s_)[i + 1] - (*s_)[i]) / (sum * sum);
      for (std::size_t k : {i, i + 1})
        if (J[k]) {
          J[k][0] += early ? -weight_ * d : 0.0;
          J[k][1] += late ? weight_ * d : 0.0;
        }
    }
    return true;
  }

 private:
  const Values* s_;
  std::size_t last_;
  double lo_, hi_, weight_;
};

double motion_time(const Values& s, const Values& v, std::size_t first, std::size_t last) {
  double t = 0.0;
  for (std::size_t i = first; i < last; ++i) t += 2.0 * (s[i + 1] - s[i]) / (v[i] + v[i + 1]);
  return t;
}

}  // namespace

Result<timing_detail::Values> fastest_node_speeds(const timing_detail::SpeedGrid& g,
                                                  const std::vector<double>& key_s,
                                                  const std::vector<KeyTiming>& keys,
                                                  const TimingOptions& o,
                                                  const timing_detail::Values& warm,
                                                  TimingReport* report, double* work_left) {
  const std::size_t n = g.s.size();
  const bool rest = o.max_accel || o.max_jerk;
  const double A = o.max_accel.value_or(std::numeric_limits<double>::infinity());
  const double total = motion_time(g.s, warm, 0, n - 1);
  Values v = warm;
  // The nodes of windowed keys past the start, in order.
  struct Window {
    std::size_t node;
    const KeyTiming* key;
  };
  std::vector<Window> windows;
  for (std::size_t k = 0; k < keys.size() && k < key_s.size(); ++k) {
    if (!keys[k].time_min && !keys[k].time_max) continue;
    const auto it = std::lower_bound(g.s.begin(), g.s.end(), key_s[k]);
    const std::size_t node = static_cast<std::size_t>(it - g.s.begin());
    if (node == 0 || node >= n) continue;  // The start is passed at 0 (the caller checks it).
    windows.push_back({node, &keys[k]});
  }
  std::sort(windows.begin(), windows.end(),
            [](const Window& a, const Window& b) { return a.node < b.node; });
  // Without windows the forward–backward speeds are the fastest (pointwise the largest within
  // the caps and max_accel): nothing to solve.
  const auto all_met = [&](const Values& speeds) {
    bool met = true;
    for (const Window& w : windows) {
      const double t = motion_time(g.s, speeds, 0, w.node);
      const KeyTiming& k = *w.key;
      met = met && (!k.time_min || t >= *k.time_min) && (!k.time_max || t <= *k.time_max);
    }
    return met;
  };
  if (all_met(warm)) return warm;
  // The waiting start bisects with a pass over the grid per step and window: its work is
  // bounded up front rather than left to run for hours.
  if (static_cast<double>(windows.size()) * static_cast<double>(n) > kMaxWindowWork) {
    const KeyTiming& first = *windows.front().key;
    return Error::at(ErrorCode::kLimitExceeded,
                     Location::key(static_cast<int>(&first - keys.data()),
                                   first.time_min ? "time_min" : "time_max"),
                     std::to_string(windows.size()) + " key windows over a grid of " +
                         std::to_string(n - 1) +
                         " cells are more than the fastest timing meets (windows times cells at "
                         "most 2e7)");
  }
  // The penalty leaves a window off by about total/weight²: the windows are narrowed by a
  // millionth of the motion so that what it leaves stays inside them (a window narrower than
  // that keeps a quarter of its width on each side).
  const auto narrowed = [&](const KeyTiming& key) {
    const double margin = key.time_min && key.time_max
                              ? std::min(1e-6 * total, 0.25 * (*key.time_max - *key.time_min))
                              : 1e-6 * total;
    return std::pair{key.time_min ? *key.time_min + margin : -kInf,
                     key.time_max ? *key.time_max - margin : kInf};
  };
  double top = 0.0;
  for (double cap : g.node_cap) top = std::max(top, cap);
  // A start that waits where a key is reached too early: windows in order, the nodes strictly
  // between the previous windowed key and this one capped by the largest speed (by bisection)
  // that delays it into its narrowed window; the forward–backward pass keeps max_accel and lets
  // the motion speed up again to the key. Later keys only arrive later.
  timing_detail::SpeedGrid waiting = g;
  Values start = warm;
  // The waiting motion's forward and backward passes alone (v², at rest where asked) and its
  // arrival at each node.
  Values F(n), B(n), before(n, 0.0), F_new(n), B_new(n);
  const auto passes = [&] {
    for (std::size_t i = 0; i < n; ++i) F[i] = B[i] = waiting.node_cap[i] * waiting.node_cap[i];
    if (rest) F[0] = B[0] = F[n - 1] = B[n - 1] = 0.0;
    for (std::size_t i = 0; i + 1 < n; ++i)
      F[i + 1] = std::min(F[i + 1], F[i] + 2.0 * A * (g.s[i + 1] - g.s[i]));
    for (std::size_t i = n - 1; i-- > 0;)
      B[i] = std::min(B[i], B[i + 1] + 2.0 * A * (g.s[i + 1] - g.s[i]));
    for (std::size_t i = 0; i + 1 < n; ++i)
      before[i + 1] = before[i] + 2.0 * (g.s[i + 1] - g.s[i]) /
                                      (std::sqrt(std::min(F[i], B[i])) +
                                       std::sqrt(std::min(F[i + 1], B[i + 1])));
  };
  passes();
  // Delays the key of window w into its narrowed window by waiting on (previous, key), as below;
  // false when even the lowest cap leaves it early. With `apply` false it only tells.
  const auto wait_for = [&](const Window& w, std::size_t previous, bool apply) {
    const double lo = narrowed(*w.key).first;
    if (!(motion_time(g.s, start, 0, w.node) < lo)) return true;
    if (w.node <= previous + 1) return false;
    {
      // The cap c, rising within A over the last d = v_key²/(2·A) before the key (v² ≤ c² +
      // 2·A·(d − (s_key − s))), so that the key is still passed as fast as before: a single
      // window is then met at its least total time, time_min plus the fastest motion on from
      // the key's fastest speed. Farther away the flat cap can wait as long as asked.
      // Likewise it falls within A over the first v_previous²/(2·A) after the previous windowed
      // key, so that that key too is passed as before (not braked for).
      const double d = std::isfinite(A) ? start[w.node] * start[w.node] / (2.0 * A) : 0.0;
      const double d_previous =
          std::isfinite(A) && previous > 0 ? start[previous] * start[previous] / (2.0 * A) : 0.0;
      const auto wait_cap = [&](std::size_t i, double c) {
        const double rise =
            std::max({0.0, d - (g.s[w.node] - g.s[i]), d_previous - (g.s[i] - g.s[previous])});
        return std::isfinite(A) ? std::sqrt(c * c + 2.0 * A * rise) : c;
      };
      // The arrival at the key under the cap c on (previous, key), from the waiting motion's
      // own passes: the forward–backward speeds are v² = min(F, B), F the forward pass alone
      // and B the backward one. F changes only on (previous, key] and B only below the key, down
      // to where it meets its old value (a braking distance before the previous key at most),
      // and the arrival is the old one up to there: each step costs the stretch, not the grid.
      const auto arrival = [&](double c) {
        const std::size_t p = previous, m = w.node;
        double F_last = F[p];
        for (std::size_t i = p + 1; i <= m; ++i) {
          const double cap = i < m ? std::min(waiting.node_cap[i], wait_cap(i, c))
                                   : (rest && i + 1 == n ? 0.0 : waiting.node_cap[i]);
          F_last = std::min(cap * cap, F_last + 2.0 * A * (g.s[i] - g.s[i - 1]));
          F_new[i] = F_last;
        }
        B_new[m] = B[m];
        std::size_t j = m;  // B_new = B from j up; below j unchanged.
        while (j > 0) {
          const std::size_t i = j - 1;
          const double cap =
              i > p ? std::min(waiting.node_cap[i], wait_cap(i, c)) : waiting.node_cap[i];
          const double b =
              std::min(rest && i == 0 ? 0.0 : cap * cap, B_new[j] + 2.0 * A * (g.s[j] - g.s[i]));
          if (i <= p && !(b < B[i])) break;
          B_new[i] = b;
          j = i;
        }
        const auto speed = [&](std::size_t i) {
          const double f = i > p ? F_new[i] : F[i];
          return std::sqrt(std::min(f, i >= j ? B_new[i] : B[i]));
        };
        // Node j − 1 is unchanged; the cell after it is not.
        const std::size_t first = j > 0 ? j - 1 : 0;
        double t = before[first];
        double v_i = speed(first);
        for (std::size_t i = first; i < m; ++i) {
          const double v_next = speed(i + 1);
          t += 2.0 * (g.s[i + 1] - g.s[i]) / (v_i + v_next);
          v_i = v_next;
        }
        return t;
      };
      double c_lo = 1e-12 * top, c_hi = top;  // arrival(c_lo) ≥ lo > arrival(c_hi).
      if (!(arrival(c_lo) >= lo)) return false;
      if (!apply) return true;
      for (int k = 0; k < 60; ++k) {
        const double mid = std::sqrt(c_lo * c_hi);
        (arrival(mid) >= lo ? c_lo : c_hi) = mid;
      }
      for (std::size_t i = previous + 1; i < w.node; ++i)
        waiting.node_cap[i] = std::min(waiting.node_cap[i], wait_cap(i, c_lo));
      start = timing_detail::forward_backward(waiting, A, rest, rest, 1.0);
      passes();
      return true;
    }
  };
  // A key the waiting cannot delay enough (the rise to it and the fall from the previous
  // windowed key, each a braking distance long, cover the stretch between them: no cap there
  // slows the motion) is met by passing the previous windowed key more slowly: the largest
  // speed there (by bisection) from which, that window met again by waiting, this key can wait
  // too. Kept when the previous key still meets its time_max. On grids the solve takes.
  std::vector<Values> caps_before(n <= kMaxSolvedNodes ? windows.size() : 0);
  std::size_t previous = 0;
  for (std::size_t k = 0; k < windows.size(); ++k) {
    const Window& w = windows[k];
    if (!caps_before.empty()) caps_before[k] = waiting.node_cap;
    if (!wait_for(w, previous, true) && k > 0 && !caps_before.empty() && std::isfinite(A)) {
      const Window& p = windows[k - 1];
      const std::size_t before_p = k >= 2 ? windows[k - 2].node : 0;
      const Values keep_caps = waiting.node_cap, keep_start = start;
      const auto from_speed = [&](double v) {
        waiting.node_cap = caps_before[k - 1];
        waiting.node_cap[p.node] = std::min(waiting.node_cap[p.node], v);
        start = timing_detail::forward_backward(waiting, A, rest, rest, 1.0);
        passes();
        wait_for(p, before_p, true);
        return wait_for(w, p.node, false);
      };
      double v_lo = 1e-6 * top, v_hi = keep_start[p.node];
      bool kept = false;
      if (v_hi > v_lo && from_speed(v_lo)) {
        for (int it = 0; it < 40; ++it) {
          const double mid = std::sqrt(v_lo * v_hi);
          (from_speed(mid) ? v_lo : v_hi) = mid;
        }
        from_speed(v_lo);
        kept = wait_for(w, p.node, true) &&
               motion_time(g.s, start, 0, p.node) <= narrowed(*p.key).second;
      }
      if (!kept) {
        waiting.node_cap = keep_caps;
        start = keep_start;
        passes();
      }
    }
    previous = w.node;
  }
  // Each hinge's Jacobian row spans every cell before its key, so the normal equations are
  // dense over them: on a larger grid the waiting start is the answer (the least time for one
  // window, and meeting every window it can).
  if (n > kMaxSolvedNodes) return start;
  v = start;
  ceres::Solver::Options options;
  if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::EIGEN_SPARSE)) {
    options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    options.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  } else if (ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)) {
    options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  } else {
    options.linear_solver_type = ceres::CGNR;
  }
  options.max_num_iterations = 100;
  options.function_tolerance = 1e-12;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-12;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  // Interior speeds stay above a millionth of the largest cap: a cell between two stopped
  // nodes would take forever, and its infinite cost would stop the solve.
  const auto floor_at = [&](std::size_t i) {
    return i == 0 || i + 1 == n ? 0.0 : std::min(1e-6 * top, g.node_cap[i]);
  };
  for (std::size_t i = 0; i < n; ++i) v[i] = std::max(v[i], floor_at(i));
  const int rounds = 4;
  // An iteration factors the normal equations, dense over the nodes the hinges span: about n³
  // work. The caller's budget caps the iterations of every solve together.
  const double per_iteration =
      static_cast<double>(n) * static_cast<double>(n) * static_cast<double>(n);
  for (int round = 0; round < rounds; ++round) {
    if (work_left && *work_left < per_iteration) break;
    if (work_left)
      options.max_num_iterations =
          static_cast<int>(std::min(100.0, std::floor(*work_left / per_iteration)));
    const double weight = std::pow(10.0, 2.0 + 1.5 * round) / std::sqrt(total);
    ceres::Problem::Options po;
    ceres::Problem problem(po);
    for (std::size_t i = 0; i < n; ++i) {
      problem.AddParameterBlock(&v[i], 1);
      const double lo = floor_at(i), hi = std::max(g.node_cap[i], 1e-300);
      if (!(lo < hi)) {
        // A node capped below the floor (a stop at a corner, 1e-9 of the speed bound) is fixed
        // at its cap: Ceres takes equal bounds for infeasible ones and fails the solve.
        v[i] = hi;
        problem.SetParameterBlockConstant(&v[i]);
        continue;
      }
      problem.SetParameterLowerBound(&v[i], 0, lo);
      problem.SetParameterUpperBound(&v[i], 0, hi);
    }
    if (rest) {
      problem.SetParameterBlockConstant(&v[0]);
      problem.SetParameterBlockConstant(&v[n - 1]);
    }
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const double ds = g.s[i + 1] - g.s[i];
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<CellTime, 1, 1, 1>(new CellTime{ds}),
                               nullptr, &v[i], &v[i + 1]);
      if (std::isfinite(A))
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<CellAccel, 2, 1, 1>(
                                     new CellAccel{ds, A, weight * std::sqrt(total)}),
                                 nullptr, &v[i], &v[i + 1]);
    }
    for (const Window& w : windows) {
      const auto [lo, hi] = narrowed(*w.key);
      std::vector<double*> blocks;
      for (std::size_t i = 0; i <= w.node; ++i) blocks.push_back(&v[i]);
      problem.AddResidualBlock(new WindowHinge(&g.s, w.node, lo, hi, weight), nullptr, blocks);
    }
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    if (work_left)
      *work_left -=
          per_iteration * static_cast<double>(std::max<std::size_t>(summary.iterations.size(), 1));
    if (report) {
      // Summed over the caller's rounds too; the first cost is the first solve's.
      if (round == 0 && report->iterations == 0) report->initial_cost = summary.initial_cost;
      report->iterations += static_cast<int>(summary.iterations.size()) - 1;
      report->final_cost = summary.final_cost;
    }
    if (summary.termination_type == ceres::FAILURE)
      return Error::at(ErrorCode::kSolverFailed, Location::option("timing.mode"),
                       "the fastest timing's solve did not converge");
    // Met: stop early.
    if (all_met(v)) break;
  }
  // The solver's speeds as caps of a last forward–backward pass: the caps and max_accel then
  // hold exactly, and the motion is only slowed where the solve left a penalty unpaid. The
  // waiting start is kept when the solve did not improve on it.
  timing_detail::SpeedGrid capped = g;
  for (std::size_t i = 0; i < n; ++i) capped.node_cap[i] = std::min(g.node_cap[i], v[i]);
  Values solved = timing_detail::forward_backward(capped, A, rest, rest, 1.0);
  if (all_met(start) &&
      (!all_met(solved) || motion_time(g.s, start, 0, n - 1) <= motion_time(g.s, solved, 0, n - 1)))
    return start;
  return solved;
}

}  // namespace flightpath

// Mode "fastest": node speeds minimizing the total time, with Ceres (see fastest_timing.hpp).
//
// Variables: the speed v_i at each grid node (bounded by its cap) and, for each key with a
// window, the time τ_k it is passed (bounded by the window). Residuals: sqrt(2·dt_i) per cell,
// dt_i = 2·Δs_i/(v_i + v_{i+1}) (constant acceleration), so the cost ½Σr² is the total time;
// penalties on the acceleration beyond max_accel in each cell; and, between consecutive
// windowed keys, a penalty on τ_k − τ_j − Σ dt over the cells between them. The penalty weight
// grows over a few rounds, each warm-started from the last. Without windows the
// forward–backward speeds are already optimal (the largest speeds within the caps and
// max_accel, pointwise) and are returned as they are. Each link's Jacobian row spans every
// cell between its two keys, so the normal equations are dense over them: the solve suits
// windows on paths of up to a few thousand cells.
#include "build/fastest_timing.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace flightpath {

namespace {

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

// weight·(τ_k − τ_j − Σ_cells 2·Δs/(v_i + v_{i+1})) over the cells [first, last) between two
// windowed keys; parameter blocks: τ_j (unless j is the start), τ_k, then v_first..v_last.
class WindowLink : public ceres::CostFunction {
 public:
  WindowLink(const std::vector<double>* s, std::size_t first, std::size_t last, bool has_start,
             double weight)
      : s_(s), first_(first), last_(last), has_start_(has_start), weight_(weight) {
    set_num_residuals(1);
    if (has_start_) mutable_parameter_block_sizes()->push_back(1);
    mutable_parameter_block_sizes()->push_back(1);
    for (std::size_t i = first; i <= last; ++i) mutable_parameter_block_sizes()->push_back(1);
  }
  bool Evaluate(double const* const* p, double* r, double** J) const override {
    const std::size_t v0 = has_start_ ? 2 : 1;
    double time = 0.0;
    for (std::size_t i = first_; i < last_; ++i) {
      const double a = p[v0 + i - first_][0], b = p[v0 + i + 1 - first_][0];
      time += 2.0 * ((*s_)[i + 1] - (*s_)[i]) / std::max(a + b, 1e-300);
    }
    const double tj = has_start_ ? p[0][0] : 0.0, tk = p[v0 - 1][0];
    r[0] = weight_ * (tk - tj - time);
    if (!J) return true;
    if (has_start_ && J[0]) J[0][0] = -weight_;
    if (J[v0 - 1]) J[v0 - 1][0] = weight_;
    for (std::size_t i = first_; i <= last_; ++i)
      if (J[v0 + i - first_]) J[v0 + i - first_][0] = 0.0;
    for (std::size_t i = first_; i < last_; ++i) {
      const double a = p[v0 + i - first_][0], b = p[v0 + i + 1 - first_][0];
      const double sum = std::max(a + b, 1e-300);
      // d/dv of −2·Δs/(a + b) is 2·Δs/(a + b)² for both ends.
      const double d = weight_ * 2.0 * ((*s_)[i + 1] - (*s_)[i]) / (sum * sum);
      if (J[v0 + i - first_]) J[v0 + i - first_][0] += d;
      if (J[v0 + i + 1 - first_]) J[v0 + i + 1 - first_][0] += d;
    }
    return true;
  }

 private:
  const std::vector<double>* s_;
  std::size_t first_, last_;
  bool has_start_;
  double weight_;
};

double motion_time(const std::vector<double>& s, const std::vector<double>& v, std::size_t first,
                   std::size_t last) {
  double t = 0.0;
  for (std::size_t i = first; i < last; ++i) t += 2.0 * (s[i + 1] - s[i]) / (v[i] + v[i + 1]);
  return t;
}

}  // namespace

Result<std::vector<double>> fastest_node_speeds(const timing_detail::SpeedGrid& g,
                                                const std::vector<double>& key_s,
                                                const std::vector<KeyTiming>& keys,
                                                const TimingOptions& o,
                                                const std::vector<double>& warm,
                                                TimingReport* report) {
  const std::size_t n = g.s.size();
  const bool rest = o.max_accel || o.max_jerk;
  const double A = o.max_accel.value_or(std::numeric_limits<double>::infinity());
  const double total = motion_time(g.s, warm, 0, n - 1);
  std::vector<double> v = warm;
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
  if (report) report->iterations = 0;
  if (windows.empty()) return warm;
  std::vector<double> tau(windows.size());
  for (std::size_t w = 0; w < windows.size(); ++w) {
    tau[w] = motion_time(g.s, v, 0, windows[w].node);
    if (windows[w].key->time_min) tau[w] = std::max(tau[w], *windows[w].key->time_min);
    if (windows[w].key->time_max) tau[w] = std::min(tau[w], *windows[w].key->time_max);
  }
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
  options.max_num_iterations = 200;
  options.function_tolerance = 1e-12;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-12;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  // Interior speeds stay above a millionth of the largest cap: a cell between two stopped
  // nodes would take forever, and its infinite cost would stop the solve.
  double top = 0.0;
  for (double cap : g.node_cap) top = std::max(top, cap);
  const auto floor_at = [&](std::size_t i) {
    return i == 0 || i + 1 == n ? 0.0 : std::min(1e-6 * top, g.node_cap[i]);
  };
  for (std::size_t i = 0; i < n; ++i) v[i] = std::max(v[i], floor_at(i));
  const int rounds = 4;
  for (int round = 0; round < rounds; ++round) {
    const double weight = std::pow(10.0, 2.0 + 1.5 * round) / std::sqrt(total);
    ceres::Problem::Options po;
    ceres::Problem problem(po);
    for (std::size_t i = 0; i < n; ++i) {
      problem.AddParameterBlock(&v[i], 1);
      problem.SetParameterLowerBound(&v[i], 0, floor_at(i));
      problem.SetParameterUpperBound(&v[i], 0, std::max(g.node_cap[i], 1e-300));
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
    std::size_t previous = 0;
    for (std::size_t w = 0; w < windows.size(); ++w) {
      problem.AddParameterBlock(&tau[w], 1);
      // The penalty leaves the link off by about total/weight²: the windows are narrowed by a
      // millionth of the motion so that what it leaves stays inside them.
      // (A window narrower than that keeps a quarter of its width on each side.)
      const KeyTiming& key = *windows[w].key;
      const double margin = key.time_min && key.time_max
                                ? std::min(1e-6 * total, 0.25 * (*key.time_max - *key.time_min))
                                : 1e-6 * total;
      if (windows[w].key->time_min)
        problem.SetParameterLowerBound(&tau[w], 0, *windows[w].key->time_min + margin);
      if (windows[w].key->time_max)
        problem.SetParameterUpperBound(&tau[w], 0, *windows[w].key->time_max - margin);
      // The start inside the narrowed window (Ceres refuses an infeasible one).
      if (key.time_min) tau[w] = std::max(tau[w], *key.time_min + margin);
      if (key.time_max) tau[w] = std::min(tau[w], *key.time_max - margin);
      std::vector<double*> blocks;
      if (w > 0) blocks.push_back(&tau[w - 1]);
      blocks.push_back(&tau[w]);
      for (std::size_t i = previous; i <= windows[w].node; ++i) blocks.push_back(&v[i]);
      problem.AddResidualBlock(new WindowLink(&g.s, previous, windows[w].node, w > 0, weight),
                               nullptr, blocks);
      previous = windows[w].node;
    }
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    if (report) {
      if (round == 0) report->initial_cost = summary.initial_cost;
      report->iterations += static_cast<int>(summary.iterations.size()) - 1;
      report->final_cost = summary.final_cost;
    }
    if (summary.termination_type == ceres::FAILURE)
      return Error::at(ErrorCode::kSolverFailed, Location::option("timing.mode"),
                       "the fastest timing's solve did not converge");
    // Met to well within a millionth of the motion: stop early.
    bool met = true;
    for (std::size_t w = 0; w < windows.size(); ++w) {
      const double t = motion_time(g.s, v, 0, windows[w].node);
      const KeyTiming& k = *windows[w].key;
      met = met && (!k.time_min || t >= *k.time_min) && (!k.time_max || t <= *k.time_max);
    }
    if (met) break;
  }
  // The solver's speeds as caps of a last forward–backward pass: the caps and max_accel then
  // hold exactly, and the motion is only slowed where the solve left a penalty unpaid.
  timing_detail::SpeedGrid capped = g;
  for (std::size_t i = 0; i < n; ++i) capped.node_cap[i] = std::min(g.node_cap[i], v[i]);
  return timing_detail::forward_backward(capped, A, rest, rest, 1.0);
}

}  // namespace flightpath

// The speed limit curve on a grid in s, the forward–backward pass under it and the acceleration
// averaging that makes it jerk-limited (see timing_limits.hpp).
#include "build/timing_limits.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <queue>
#include <utility>

#include "detail/numerics.hpp"
#include "detail/parallel.hpp"
#include "runtime/path_lines.hpp"

namespace flightpath::timing_detail {

namespace {

using Piece = Timeline::Piece;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Curvature samples per cell (both ends included) and the refinement rule: a cell whose samples
// spread by more than kSpread of their largest value is halved, at most kMaxDepth times.
constexpr int kSamplesPerCell = 9;
constexpr int kCellsPerSegment = 8;
constexpr double kSpread = 0.1;
constexpr int kMaxDepth = 10;
constexpr int kMaxSingularDepth = 48;
constexpr std::size_t kMaxCellsPerInterval = 4096;

// One-sided curvature |B' × B''| / |B'|³ of one segment at t ∈ [0, 1]; infinite where the speed
// vanishes (a clamped end, a cusp) and the direction turns. A cubic's derivatives come from its
// power-basis coefficients held here (the same operations as Path::derivative_on, so the same
// bits), evaluated inline rather than through the path's dispatch at every sample.
class SegmentCurvature {
 public:
  SegmentCurvature() = default;  // No path: never evaluated.
  SegmentCurvature(const Path& path, int segment)
      : path_(&path), segment_(segment), cubic_(path.is_cubic(segment)) {
    for (const Vec3& p : path.segment(segment).control_points())
      scale_ = std::max(scale_, p.cwiseAbs().maxCoeff());
    if (!cubic_) return;
    const CubicSegment& c = path.cubic(segment);
    a3_ = 3.0 * c.a();
    a6_ = 6.0 * c.a();
    b2_ = 2.0 * c.b();
    c_ = c.c();
  }
  /// The curvature at M parameters at once (for a cubic: each component an array, each square
  /// root and the division on all of them; the sums in the order Eigen's norm takes them).
  template <int M>
  Eigen::Array<double, M, 1> at(const Eigen::Array<double, M, 1>& t) const {
    using A = Eigen::Array<double, M, 1>;
    A out;
    if (!cubic_) {
      for (int m = 0; m < M; ++m) out[m] = (*this)(t[m]);
      return out;
    }
    const A x1 = (a3_.x() * t + b2_.x()) * t + c_.x(), y1 = (a3_.y() * t + b2_.y()) * t + c_.y(),
            z1 = (a3_.z() * t + b2_.z()) * t + c_.z();
    const A x2 = a6_.x() * t + b2_.x(), y2 = a6_.y() * t + b2_.y(), z2 = a6_.z() * t + b2_.z();
    const A cx = y1 * z2 - z1 * y2, cy = z1 * x2 - x1 * z2, cz = x1 * y2 - y1 * x2;
    const A speed = ((x1 * x1 + y1 * y1) + z1 * z1).sqrt();
    const A cross = ((cx * cx + cy * cy) + cz * cz).sqrt();
    out = cross / (speed * speed * speed);
    for (int m = 0; m < M; ++m)
      if (!(speed[m] > 0.0))
        out[m] = cross[m] > 0.0 || Vec3(x2[m], y2[m], z2[m]).norm() > 0.0 ? kInf : 0.0;
    return out;
  }
  double operator()(double t) const {
    const Vec3 d1 = cubic_ ? Vec3((a3_ * t + b2_) * t + c_) : path_->derivative_on(segment_, t, 1);
    const Vec3 d2 = cubic_ ? Vec3(a6_ * t + b2_) : path_->derivative_on(segment_, t, 2);
    const double speed = d1.norm();
    const double cross = d1.cross(d2).norm();
    if (!(speed > 0.0)) return cross > 0.0 || d2.norm() > 0.0 ? kInf : 0.0;
    return cross / (speed * speed * speed);
  }
  /// The curvature at t, or 0 where |B' × B''| is within its rounding: the derivatives'
  /// coefficients are differences of the control points, each carrying a few units of their
  /// size (so does the direction of B', however small B' is). On a straight line near a stop the
  /// quotient is that rounding over |B'|³.
  double resolved_at(double t) const {
    const Vec3 d1 = cubic_ ? Vec3((a3_ * t + b2_) * t + c_) : path_->derivative_on(segment_, t, 1);
    const Vec3 d2 = cubic_ ? Vec3(a6_ * t + b2_) : path_->derivative_on(segment_, t, 2);
    const double speed = d1.norm(), cross = d1.cross(d2).norm();
    if (!(cross > 64.0 * std::numeric_limits<double>::epsilon() * scale_ * d2.norm())) return 0.0;
    return speed > 0.0 ? cross / (speed * speed * speed) : kInf;
  }

 private:
  const Path* path_ = nullptr;
  int segment_ = 0;
  bool cubic_ = false;
  Vec3 a3_ = Vec3::Zero(), a6_ = Vec3::Zero(), b2_ = Vec3::Zero(), c_ = Vec3::Zero();
  double scale_ = 0.0;  // The largest coordinate of the segment's control points.
};

struct CellBound {
  double kappa = 0.0;     // The bound taken for the cell: an upper bound of the curvature on it.
  bool refine = false;    // The bound is loose against the samples (or infinite): halve the cell.
  bool singular = false;  // No finite bound: the direction may turn by a right angle in the cell.
  bool loose = false;     // A bound far above the samples (near a cusp): halve the cell further.
  double sampled = 0.0;   // The samples' largest value plus their spread.
  double t0 = 0.0, t1 = 0.0;  // The cell's parameters on its segment (from the map).
  bool steep = false;  // The samples spread by more than 4 times: halve it as deep as singular.
};

using Samples = std::array<double, kSamplesPerCell>;

// The Bernstein control points of a polynomial curve (control points c[0..m] on [0, 1]) on
// [t0, t1], in place, by two de Casteljau splits.
void restrict_to(Vec3* c, int m, double t0, double t1) {
  for (int r = 1; r <= m; ++r)  // Left part of the split at t1: [0, t1].
    for (int k = m; k >= r; --k) c[k] = (1.0 - t1) * c[k - 1] + t1 * c[k];
  const double t = t1 > 0.0 ? t0 / t1 : 0.0;
  for (int r = 1; r <= m; ++r)  // Right part of its split at t0 / t1: [t0, t1].
    for (int k = 0; k + r <= m; ++k) c[k] = (1.0 - t) * c[k] + t * c[k + 1];
}

// An upper bound of the curvature κ = |B' × B''| / |B'|³ of segment `seg` (degree d) over
// t ∈ [t0, t1], from Bernstein control points on [t0, t1] (Farouki & Rajan 1988, products of
// Bernstein forms): B' = Σ D_i b_i^{d−1}, B'' = Σ E_j b_j^{d−2}, so B' × B'' = Σ C_k b_k^{2d−3}
// with C_k = Σ_{i+j=k} binom(d−1, i) binom(d−2, j) / binom(2d−3, k) D_i × E_j, and
// |B' × B''| ≤ max |C_k| (convex hull). With e the unit direction of B' at the middle,
// |B'| ≥ B'·e ≥ min_i D_i·e, when positive (else infinite: the direction may turn by a right
// angle or more in the cell, near a cusp). Control points of a subdivided polynomial approach
// its values quadratically in the cell's width, so the bound tends to the largest curvature as
// the cell shrinks. Each side is widened by the rounding of the control points.
double curvature_bound(const Path& path, int seg, double t0, double t1, bool* resolved = nullptr) {
  if (resolved) *resolved = false;
  const std::vector<Vec3>& p = path.segment(seg).control_points();
  const int d = static_cast<int>(p.size()) - 1;
  if (d < 2) return 0.0;
  constexpr std::size_t kMax = 256;
  std::array<Vec3, kMax> D, E;
  double size = 0.0;
  for (std::size_t k = 0; k < static_cast<std::size_t>(d); ++k) {
    D[k] = d * (p[k + 1] - p[k]);
    size = std::max(size, D[k].norm());
  }
  for (std::size_t k = 0; k + 1 < static_cast<std::size_t>(d); ++k)
    E[k] = (d - 1) * (D[k + 1] - D[k]);
  const int m = d - 1, n = d - 2;
  restrict_to(D.data(), m, t0, t1);
  restrict_to(E.data(), n, t0, t1);
  Vec3 e = path.derivative_on(seg, 0.5 * (t0 + t1), 1);
  if (!(e.norm() > 0.0)) e = D[0] + D[static_cast<std::size_t>(m)];
  if (!(e.norm() > 0.0)) return kInf;
  e.normalize();
  double a_min = kInf, d_max = 0.0, e_max = 0.0;
  for (std::size_t i = 0; i <= static_cast<std::size_t>(m); ++i) {
    a_min = std::min(a_min, D[i].dot(e));
    d_max = std::max(d_max, D[i].norm());
  }
  for (std::size_t j = 0; j <= static_cast<std::size_t>(n); ++j)
    e_max = std::max(e_max, E[j].norm());
  // binom(m, i) binom(n, j) / binom(m + n, i + j), by the ratios of consecutive binomials.
  std::array<double, kMax> bm, bn;
  std::array<double, 2 * kMax> bmn;
  bm[0] = bn[0] = bmn[0] = 1.0;
  for (int i = 1; i <= m; ++i)
    bm[static_cast<std::size_t>(i)] = bm[static_cast<std::size_t>(i) - 1] * (m - i + 1) / i;
  for (int j = 1; j <= n; ++j)
    bn[static_cast<std::size_t>(j)] = bn[static_cast<std::size_t>(j) - 1] * (n - j + 1) / j;
  for (int k = 1; k <= m + n; ++k)
    bmn[static_cast<std::size_t>(k)] = bmn[static_cast<std::size_t>(k) - 1] * (m + n - k + 1) / k;
  double c_max = 0.0;
  for (int k = 0; k <= m + n; ++k) {
    Vec3 c = Vec3::Zero();
    for (int i = std::max(0, k - n); i <= std::min(k, m); ++i)
      c += (bm[static_cast<std::size_t>(i)] * bn[static_cast<std::size_t>(k - i)]) *
           D[static_cast<std::size_t>(i)].cross(E[static_cast<std::size_t>(k - i)]);
    c_max = std::max(c_max, c.norm() / bmn[static_cast<std::size_t>(k)]);
  }
  // Rounding: the control points carry a few units of their size per de Casteljau step (each a
  // convex combination) and the sums a unit per term.
  const double unit = std::numeric_limits<double>::epsilon();
  const double dd = 8.0 * (d + 4) * unit * size;
  const double c_rounding = dd * e_max + d * dd * d_max + 4.0 * (m + n + 2) * unit * d_max * e_max;
  // Resolved: neither side is mostly rounding.
  if (resolved) *resolved = c_max > 2.0 * c_rounding && a_min > 2.0 * dd;
  c_max += c_rounding;
  a_min -= dd;
  if (!(a_min > 0.0)) return kInf;
  return c_max / (a_min * a_min * a_min) * (1.0 + 1e-12);
}

// Samples the curvature of segment `seg` over [s0, s1] (distances inside it) into `kappa`; with
// `inherited`, the even samples are already there (a half of a refined cell shares them with
// the cell: its ends and every other sample). The curvature of a cell's new samples is taken
// together (two lanes a vector instruction for the square roots and the division, the same
// bits as one at a time). The cell's bound is the rigorous one above; the samples say whether
// it is loose.
CellBound cell_bound(const ArcLengthMap& map, const SegmentCurvature& curvature, int seg, double s0,
                     double s1, std::size_t* hint, bool inherited, Samples* kappa) {
  const Path& path = map.path();
  double t_lo = 0.0, t_hi = 1.0;
  if (inherited) {
    Eigen::Array4d t;
    for (int m = 0; m < 4; ++m) {
      const double s = s0 + (s1 - s0) * (2 * m + 1) / (kSamplesPerCell - 1);
      t[m] = std::clamp(map.parameter_at(s, hint) - seg, 0.0, 1.0);
    }
    const Eigen::Array4d x = curvature.at(t);
    for (int m = 0; m < 4; ++m) (*kappa)[static_cast<std::size_t>(2 * m + 1)] = x[m];
    t_lo = std::clamp(map.parameter_at(s0, hint) - seg, 0.0, 1.0);
    t_hi = std::clamp(map.parameter_at(s1, hint) - seg, 0.0, 1.0);
  } else {
    Eigen::Array<double, kSamplesPerCell, 1> t;
    for (int k = 0; k < kSamplesPerCell; ++k) {
      const double s = s0 + (s1 - s0) * k / (kSamplesPerCell - 1);
      t[k] = std::clamp(map.parameter_at(s, hint) - seg, 0.0, 1.0);
    }
    const Eigen::Array<double, kSamplesPerCell, 1> x = curvature.at(t);
    for (int k = 0; k < kSamplesPerCell; ++k) (*kappa)[static_cast<std::size_t>(k)] = x[k];
    t_lo = t[0];
    t_hi = t[kSamplesPerCell - 1];
  }
  double lo = kInf, hi = 0.0;
  for (const double x : *kappa) {
    if (!std::isfinite(x)) continue;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  // The map's parameters are within its tolerance of the exact ones: widen [t_lo, t_hi] by a
  // little so that the cell's exact points lie inside.
  const double widen = 1e-9 * (t_hi - t_lo) + 4.0 * std::numeric_limits<double>::epsilon();
  const double bound =
      curvature_bound(path, seg, std::max(0.0, t_lo - widen), std::min(1.0, t_hi + widen));
  // Halved while the samples spread (the caps then follow the curvature closely) or the bound is
  // loose against them; further (as deep as a singular cell) while the bound is more than twice
  // the samples: near a cusp the bound's least speed is far below the speed between them. A
  // bound below 1e-9 over the cell's length is rounding on a straight, never loose.
  const double straight = 1e-9 / std::max(s1 - s0, 1e-300);
  if (std::isfinite(bound))
    return {bound,
            hi - lo > kSpread * hi || (bound > (1.0 + kSpread) * hi && bound > straight),
            false,
            bound > 2.0 * hi && bound > straight,
            hi + (hi - lo),
            t_lo,
            t_hi,
            hi > 4.0 * lo && bound > straight};
  // Where the speed vanishes (a clamped end, a cusp) the curvature is unbounded at that point
  // alone: the finite samples of the (refined) cell bound it around the point.
  if (!(hi >= lo)) return {0.0, true, true, false, 0.0, t_lo, t_hi};
  return {hi + (hi - lo), true, true, false, hi + (hi - lo), t_lo, t_hi};
}

// An upper bound of the curvature of segment `seg` over t ∈ [t0, t1] within kSpread of the
// largest sample, by halving in t (branch and bound on curvature_bound): for a cell the halving
// in s cannot resolve, near a cusp whose peak is narrower than the map's accuracy in s, but
// which t resolves to its rounding. A span still loose at that rounding (or after kSpans spans)
// gives its bound where the bound is resolved, else its samples: at a point where the speed
// vanishes (a cusp, a clamped end) the curvature is unbounded at the point alone, and where
// the bound is mostly rounding (a straight line near a stop) so are the samples, which count
// as 0 there. A bound below `straight` is rounding on a straight line, as in cell_bound.
double curvature_bound_tight(const Path& path, const SegmentCurvature& curvature, int seg,
                             double t0, double t1, double straight) {
  constexpr int kFirst = 33, kSpans = 512;
  double sampled = 0.0;  // The largest sample so far: a lower bound of the largest curvature.
  const auto sample = [&](double t) {
    const double x = curvature.resolved_at(t);
    if (std::isfinite(x)) sampled = std::max(sampled, x);
  };
  for (int k = 0; k < kFirst; ++k) sample(t0 + (t1 - t0) * k / (kFirst - 1));
  struct Span {
    double a, b;
  };
  std::vector<Span> stack = {{t0, t1}};
  double bound = 0.0;
  for (int spans = 0; !stack.empty(); ++spans) {
    const Span span = stack.back();
    stack.pop_back();
    bool resolved = false;
    const double here = curvature_bound(path, seg, span.a, span.b, &resolved);
    if (here <= std::max(bound, sampled)) continue;  // Raises nothing.
    const double mid = 0.5 * (span.a + span.b);
    for (const double t : {span.a, mid, span.b}) sample(t);
    const bool narrow = !(mid > span.a && mid < span.b) ||
                        span.b - span.a <= 1e-15 * std::max(1.0, std::abs(mid)) || spans > kSpans;
    if (here <= std::max((1.0 + kSpread) * sampled, straight)) {
      bound = std::max(bound, here);
    } else if (narrow) {
      if (resolved && std::isfinite(here)) bound = std::max(bound, here);
    } else {
      stack.push_back({mid, span.b});
      stack.push_back({span.a, mid});
    }
  }
  return std::max(bound, sampled);
}

}  // namespace

double SpeedGrid::min_cell_cap(double s0, double s1) const noexcept {
  if (cell_cap.empty()) return kInf;
  // Cells [s_i, s_{i+1}] meeting [s0, s1].
  std::size_t i = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), s0) - s.begin());
  i = i == 0 ? 0 : i - 1;
  double cap = kInf;
  for (; i < cell_cap.size() && s[i] <= s1; ++i) cap = std::min(cap, cell_cap[i]);
  return cap;
}

SpeedGrid speed_grid(const ArcLengthMap* map, double L, const std::vector<double>& key_s,
                     const std::vector<double>& key_cap, double bound,
                     const std::optional<double>& max_lateral_accel) {
  SpeedGrid g;
  // Boundaries: segment joins and keys; cells between them, refined where the curvature varies.
  std::vector<double> cuts = {0.0, L};
  const int segments = map ? map->path().segment_count() : 0;
  for (int i = 1; i < segments; ++i) cuts.push_back(map->distance_at(i));
  for (double s : key_s) cuts.push_back(std::clamp(s, 0.0, L));
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  // The intervals between cuts are independent: split over the workers, each filling its own
  // cells in order, then joined in order (the same grid whatever the worker count).
  struct Part {
    Values s, kappa, cap;
  };
  const std::size_t intervals = cuts.size() - 1;
  const unsigned workers =
      intervals >= 256 && map && max_lateral_accel ? detail::worker_count() : 1u;
  std::vector<Part> parts(workers);
  detail::for_each_range(intervals, workers, [&](unsigned worker, std::size_t lo, std::size_t hi) {
    Part& part = parts[worker];
    std::size_t hint = 0;
    // Room for 128 cells an interval (a winding path refines to about 100): growing arrays of
    // 10⁶ values by doubling copied them, and reserved memory never used is never touched.
    // The first part holds the first node, so that it can become the grid's arrays as it is.
    part.s.reserve((hi - lo) * kCellsPerSegment * 16 + 1);
    if (worker == 0) part.s.push_back(0.0);
    part.kappa.reserve(part.s.capacity());
    part.cap.reserve(part.s.capacity());
    // Depth-first halving: a stack of (start, end, depth), left halves first (one for all the
    // intervals).
    struct Cell {
      double s0, s1;
      int depth;
      bool inherited;
      Samples kappa;
    };
    std::vector<Cell> stack;
    for (std::size_t c = lo; c < hi; ++c) {
      const double a = cuts[c], b = cuts[c + 1];
      if (!(b > a)) continue;
      std::size_t cells_here = 0;
      int seg = 0;
      if (map) {
        const double u = map->parameter_at(0.5 * (a + b), &hint);
        seg = std::clamp(static_cast<int>(std::floor(u)), 0, segments - 1);
      }
      // A segment on a line that runs along it has no curvature, and no cap, however small its
      // derivative gets: at a repeated key's zero handle the bound took the cross product's
      // rounding over |B'|³ for a tight turn (8.68 s where the trapezoid is 6.5 s). (In as many
      // cells as any segment starts with: a lowering around a broken cell nearby lowers whole
      // cells.)
      if (map && max_lateral_accel && detail::runs_straight(map->path(), seg)) {
        double last = a;
        for (int k = 1; k <= kCellsPerSegment; ++k) {
          const double end = k == kCellsPerSegment ? b : a + (b - a) * k / kCellsPerSegment;
          if (!(end > last)) continue;  // No cells of no length (a stretch of a few ulps).
          part.s.push_back(last = end);
          part.kappa.push_back(0.0);
          part.cap.push_back(bound);
        }
        continue;
      }
      const SegmentCurvature curvature =
          map ? SegmentCurvature(map->path(), seg) : SegmentCurvature();
      stack.clear();
      for (int k = kCellsPerSegment; k-- > 0;)
        stack.push_back({a + (b - a) * k / kCellsPerSegment,
                         k + 1 == kCellsPerSegment ? b : a + (b - a) * (k + 1) / kCellsPerSegment,
                         0,
                         false,
                         {}});
      while (!stack.empty()) {
        Cell cell = stack.back();
        stack.pop_back();
        // A stretch a few units in the last place long splits into cells of no length (between a
        // repeated key and its segment's join): no motion is in them, and a cap there would be
        // the nodes' (a bound at a point where a tiny handle starts: a stop on a straight line).
        if (!(cell.s1 > cell.s0)) continue;
        CellBound bound_here;
        if (map && max_lateral_accel)
          bound_here = cell_bound(*map, curvature, seg, cell.s0, cell.s1, &hint, cell.inherited,
                                  &cell.kappa);
        // A cell whose bound leaves the lateral limit above the speed bound needs no
        // refinement: the limit does not bind anywhere in it. A cell without a finite bound may
        // hide any curvature: it is halved whatever its samples.
        const bool binds = bound_here.singular ||
                           bound_here.kappa * bound * bound > max_lateral_accel.value_or(kInf);
        // Near a cusp the direction turns within cells of the size of the radius there: a cell
        // with no finite bound is halved further (to the rounding of s at most). So is one whose
        // curvature changes by orders of magnitude (a near-zero handle at a key: 10¹³ at the key,
        // 0.03 at 10⁻⁴ units from it, where a cell of depth 10 crawled 10⁻⁴ units for 7500 s).
        const int depth_limit = bound_here.singular || bound_here.loose || bound_here.steep
                                    ? kMaxSingularDepth
                                    : kMaxDepth;
        // Not below ten times the arc-length map's accuracy (1e-12 of the length) on the
        // stretch, nor the rounding of s: a turn sharper than that is left to the samples. (The
        // rounding is of s itself: a floor of one unit's left the cells of a path of 10⁻⁹ units
        // at 10⁻¹⁴, and one of them crawled 1.5 s at a key's near-zero handle.)
        const bool resolvable =
            cell.s1 - cell.s0 >
            std::max(1e-11 * (b - a),
                     64.0 * std::numeric_limits<double>::epsilon() * std::abs(cell.s1));
        // At most kMaxCellsPerInterval cells a stretch between cuts (a winding one takes about
        // 100): where rounding keeps every bound loose (coordinates of 10¹² on a repeated key)
        // halving would go on to 10¹¹ cells. Past it the cells keep their rigorous bounds.
        const bool room = cells_here + stack.size() < kMaxCellsPerInterval;
        if (bound_here.refine && binds && cell.depth < depth_limit && resolvable && room) {
          // Each half's even samples are the cell's samples on it (the same points, up to the
          // rounding of s).
          const double mid = 0.5 * (cell.s0 + cell.s1);
          Cell left{cell.s0, mid, cell.depth + 1, true, {}},
              right{mid, cell.s1, cell.depth + 1, true, {}};
          for (std::size_t k = 0; k < 5; ++k) {
            left.kappa[2 * k] = cell.kappa[k];
            right.kappa[2 * k] = cell.kappa[4 + k];
          }
          stack.push_back(right);
          stack.push_back(left);
          continue;
        }
        // A cell the halving in s leaves singular or loose (a turn sharper than the map's
        // accuracy, near a cusp or at a clamped end) is bounded by halving in t instead, over its
        // parameters widened by its own width on each side: the map places the cell's ends to
        // a tenth of its width (`resolvable`), which near a cusp is a far wider span of t.
        if (binds && (bound_here.singular || bound_here.loose)) {
          const double w = bound_here.t1 - bound_here.t0;
          bound_here.kappa = curvature_bound_tight(
              map->path(), curvature, seg, std::max(0.0, bound_here.t0 - w),
              std::min(1.0, bound_here.t1 + w), 1e-9 / std::max(cell.s1 - cell.s0, 1e-300));
        }
        const double cap =
            bound_here.kappa > 0.0 ? std::sqrt(*max_lateral_accel / bound_here.kappa) : kInf;
        ++cells_here;
        part.s.push_back(cell.s1);
        part.kappa.push_back(bound_here.kappa);
        part.cap.push_back(std::min(cap, bound));
      }
    }
  });
  // The first part's arrays become the grid's (no copy); the others are appended in order.
  g.s = std::move(parts[0].s);
  g.cell_curvature = std::move(parts[0].kappa);
  g.cell_cap = std::move(parts[0].cap);
  for (std::size_t p = 1; p < parts.size(); ++p) {
    Part& part = parts[p];
    g.s.insert(g.s.end(), part.s.begin(), part.s.end());
    g.cell_curvature.insert(g.cell_curvature.end(), part.kappa.begin(), part.kappa.end());
    g.cell_cap.insert(g.cell_cap.end(), part.cap.begin(), part.cap.end());
    part = {};
  }
  const std::size_t n = g.s.size();
  g.node_cap.assign(n, bound);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    g.node_cap[i] = std::min(g.node_cap[i], g.cell_cap[i]);
    g.node_cap[i + 1] = std::min(g.node_cap[i + 1], g.cell_cap[i]);
  }
  for (std::size_t k = 0; k < key_s.size() && k < key_cap.size(); ++k) {
    const auto it = std::lower_bound(g.s.begin(), g.s.end(), std::clamp(key_s[k], 0.0, L));
    if (it != g.s.end()) {
      const std::size_t i = static_cast<std::size_t>(it - g.s.begin());
      g.node_cap[i] = std::min(g.node_cap[i], key_cap[k]);
    }
  }
  return g;
}

Values forward_backward(const SpeedGrid& g, double A, bool rest_start, bool rest_end,
                        double scale) {
  const std::size_t n = g.s.size();
  // In v² (in place, then its root): a cell of length Δs changes v² by at most 2·A·Δs
  // (constant acceleration A).
  Values w(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double cap = scale * g.node_cap[i];
    w[i] = cap * cap;  // pow(x, 2) is correctly rounded: the same value.
  }
  if (rest_start) w[0] = 0.0;
  if (rest_end) w[n - 1] = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i)
    w[i + 1] = std::min(w[i + 1], w[i] + 2.0 * A * (g.s[i + 1] - g.s[i]));
  for (std::size_t i = n - 1; i-- > 0;)
    w[i] = std::min(w[i], w[i + 1] + 2.0 * A * (g.s[i + 1] - g.s[i]));
  for (double& x : w) x = std::sqrt(x);
  return w;
}

namespace {

// Range minima in O(1) a query: the values in blocks of kBlock, each value's minimum from its
// block's start (prefix) and to its block's end (suffix), and a sparse table over the blocks'
// minima (Bender & Farach-Colton 2000, the block decomposition without the in-block tables: a
// range inside one block is scanned, at most kBlock values). A range over several blocks is the
// least of a suffix, a prefix and two overlapping powers of two of whole blocks between.
class RangeMin {
 public:
  explicit RangeMin(const Values& x) : x_(x), prefix_(x.size()), suffix_(x.size()) {
    const std::size_t n = x.size(), blocks = (n + kBlock - 1) / kBlock;
    for (std::size_t b = 0; b < blocks; ++b) {
      const std::size_t lo = b * kBlock, hi = std::min(n, lo + kBlock);
      double m = kInf;
      for (std::size_t i = lo; i < hi; ++i) prefix_[i] = m = std::min(m, x[i]);
      m = kInf;
      for (std::size_t i = hi; i-- > lo;) suffix_[i] = m = std::min(m, x[i]);
    }
    table_.emplace_back(blocks);
    for (std::size_t b = 0; b < blocks; ++b) table_[0][b] = suffix_[b * kBlock];
    for (std::size_t width = 1; 2 * width <= blocks; width *= 2) {
      const std::vector<double>& below = table_.back();
      std::vector<double> level(blocks - 2 * width + 1);
      for (std::size_t b = 0; b < level.size(); ++b)
        level[b] = std::min(below[b], below[b + width]);
      table_.push_back(std::move(level));
    }
  }
  double operator()(std::size_t a, std::size_t b) const {  // [a, b], a ≤ b < n.
    const std::size_t ba = a / kBlock, bb = b / kBlock;
    if (ba == bb) {
      double m = kInf;
      for (std::size_t i = a; i <= b; ++i) m = std::min(m, x_[i]);
      return m;
    }
    double m = std::min(suffix_[a], prefix_[b]);
    if (bb > ba + 1) {
      const std::size_t first = ba + 1, count = bb - first;
      std::size_t level = 0;
      while ((std::size_t{2} << level) <= count) ++level;
      m = std::min({m, table_[level][first], table_[level][bb - (std::size_t{1} << level)]});
    }
    return m;
  }

 private:
  static constexpr std::size_t kBlock = 32;
  const Values& x_;
  Values prefix_, suffix_;
  std::vector<std::vector<double>> table_;  // table_[k][b]: least of blocks b .. b + 2^k − 1.
};

}  // namespace

SpeedGrid eroded(const SpeedGrid& g, const Values& D, bool point_caps) {
  // Written into a new grid, each cap once (not copied and then lowered): the range minima read
  // the input's cell caps (with their nodes', when those count) and each node or cell its own.
  // (The cells' curvature is not carried: nothing planned on this grid reads it.)
  SpeedGrid out;
  out.s = g.s;
  const std::size_t cells = g.cell_cap.size(), n = g.s.size();
  if (cells == 0) {
    out.node_cap = g.node_cap;
    return out;
  }
  // Each cell's cap, lowered by a node next to it whose own cap is lower than its cells' (a
  // key's max_speed; a node's cap is otherwise the least of its cells' and the bound, which is
  // no lower than theirs): the least over the cells meeting a window then covers its nodes
  // (a key's a little more conservatively, from either cell next to it).
  Values with_nodes;
  if (point_caps) {
    with_nodes = g.cell_cap;
    for (std::size_t i = 0; i < n; ++i) {
      const double left = i > 0 ? g.cell_cap[i - 1] : kInf,
                   right = i < cells ? g.cell_cap[i] : kInf;
      if (!(g.node_cap[i] < std::min(left, right))) continue;
      if (i > 0) with_nodes[i - 1] = std::min(with_nodes[i - 1], g.node_cap[i]);
      if (i < cells) with_nodes[i] = std::min(with_nodes[i], g.node_cap[i]);
    }
  }
  const RangeMin least(point_caps ? with_nodes : g.cell_cap);
  // The first node at or after x (lower bound) and the first after x (upper bound), searched by
  // galloping from the last answer: the windows move along with the nodes, so each search is
  // short (O(log) of how far the answer moved).
  const auto gallop = [&](std::size_t p, double x, bool strict) {
    const auto before = [&](std::size_t k) { return strict ? g.s[k] <= x : g.s[k] < x; };
    std::size_t lo, hi;  // The answer lies in (lo, hi]: before(lo) or lo = -1 as 0 with a flag.
    if (p < n && before(p)) {
      std::size_t step = 1;
      lo = p;
      hi = p + 1;
      while (hi < n && before(hi)) {
        lo = hi;
        hi = std::min(n, hi + step);
        step *= 2;
      }
      // before(lo), and hi == n or !before(hi).
      return static_cast<std::size_t>(
          std::partition_point(g.s.begin() + static_cast<std::ptrdiff_t>(lo) + 1,
                               g.s.begin() + static_cast<std::ptrdiff_t>(hi),
                               [&](double y) { return strict ? y <= x : y < x; }) -
          g.s.begin());
    }
    std::size_t step = 1;
    hi = std::min(p, n);  // !before(hi) or hi == n.
    lo = hi;
    while (lo > 0 && !before(lo - 1)) {
      hi = lo - 1;
      lo = hi > step ? hi - step : 0;
      step *= 2;
      if (lo == 0) break;
    }
    return static_cast<std::size_t>(
        std::partition_point(g.s.begin() + static_cast<std::ptrdiff_t>(lo),
                             g.s.begin() + static_cast<std::ptrdiff_t>(hi),
                             [&](double y) { return strict ? y <= x : y < x; }) -
        g.s.begin());
  };
  const auto lower = [&](std::size_t p, double x) { return gallop(p, x, false); };
  const auto upper = [&](std::size_t p, double x) { return gallop(p, x, true); };
  // The cells meeting the open interval (x0, x1) are [upper(x0) − 1, lower(x1) − 1], clamped.
  const auto cells_meeting = [&](std::size_t up, std::size_t low) {
    // A window starting past the last node meets the last cell only (up = n is one past it).
    const std::size_t first = std::min(up == 0 ? 0 : up - 1, cells - 1);
    const std::size_t last = std::min(std::max(low, std::size_t{1}) - 1, cells - 1);
    return std::pair{first, std::max(first, last)};
  };
  std::size_t up0 = 0, low1 = 0;
  out.node_cap.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(D[i] > 0.0)) {
      out.node_cap.push_back(g.node_cap[i]);
      continue;
    }
    // The cells meeting (s_i − D, s_i + D), and so its nodes: the window closed by one node.
    up0 = upper(up0, g.s[i] - D[i]);
    low1 = lower(low1, g.s[i] + D[i]);
    const auto [first, last] = cells_meeting(up0, low1);
    out.node_cap.push_back(std::min(g.node_cap[i], least(first, last)));
  }
  // Inside a cell too: the least cap within the larger D of its two nodes of any of its points.
  up0 = low1 = 0;
  out.cell_cap.reserve(cells);
  for (std::size_t c = 0; c < cells; ++c) {
    const double d = std::max(D[c], D[c + 1]);
    if (!(d > 0.0)) {
      out.cell_cap.push_back(g.cell_cap[c]);
      continue;
    }
    up0 = upper(up0, g.s[c] - d);
    low1 = lower(low1, g.s[c + 1] + d);
    const auto [first, last] = cells_meeting(up0, low1);
    out.cell_cap.push_back(std::min(g.cell_cap[c], least(first, last)));
  }
  return out;
}

std::vector<DwellZone> key_zones(const std::vector<double>& key_s,
                                 const std::vector<double>& key_cap) {
  std::vector<DwellZone> zones;
  for (std::size_t k = 0; k < key_s.size() && k < key_cap.size(); ++k)
    if (std::isfinite(key_cap[k])) zones.push_back({key_s[k], key_s[k], key_cap[k]});
  return zones;
}

std::vector<DwellZone> dwell_zones(const SpeedGrid& g, const Values& D, double w, double A,
                                   std::vector<DwellZone> zones, std::vector<std::size_t>* met) {
  met->clear();
  const std::size_t cells = g.cell_cap.size();
  if (!(w > 0.0) || !(A > 0.0) || !std::isfinite(A) || cells == 0) return zones;
  // A cell of no cap stops the motion either way; erosion keeps it.
  const auto usable = [&](std::size_t c) {
    return g.cell_cap[c] > 0.0 && std::isfinite(g.cell_cap[c]);
  };
  // The fastest mean speed of a window whose mean place lies in [s0, s1], near zone z: d beyond
  // the zone's edge e (0 inside it), the motion braking into it at A and crossing it at z.cap
  // (over 2.02·w s). Of a window of w' ≤ w s, τ s before e (worst case: braking at A all along)
  // and the rest inside: it moved Δ ≤ cap·w' + A·τ²/2, and its mean place lies A·τ³/(6·w') −
  // cap·w'/2 or more before e, so τ³ ≤ 6·w'·(d + cap·w/2)/A; with τ ≤ w', Δ/w' is at most
  // cap + sqrt(1.5·A·(d + cap·w/2)) for every w'. (The jerk filter may narrow its window later.)
  // A cell inside the zone's own stretch [a, b] is within its cap by the dwell itself.
  const auto mean_speed_near = [&](const DwellZone& z, double s0, double s1) {
    if (s0 >= z.a && s1 <= z.b) return z.cap;
    const double r = 1.01 * z.cap * w;
    const double d = std::max({0.0, (z.a - r) - s0, s1 - (z.b + r)});
    return z.cap + std::sqrt(1.5 * A * (d + 0.5 * z.cap * w));
  };
  std::multimap<double, DwellZone> by_place;  // The zones, by where they start.
  double widest = 0.0;                        // The widest zone's b − a.
  const auto add = [&](const DwellZone& z) {
    by_place.emplace(z.a, z);
    widest = std::max(widest, z.b - z.a);
  };
  for (const DwellZone& z : zones) add(z);
  // Calls f on the zones that may cover cell c (of cap at most 0.9 of its cap, starting within
  // limit²/(1.5·A) of it beyond their reach 1.01·cap·w), the nearest first on either side, at
  // most 64 of them (a crowd of zones costs a bounded amount per cell), until f returns true.
  const auto nearby = [&](std::size_t c, auto&& f) {
    const double s0 = g.s[c], s1 = g.s[c + 1], limit = 0.9 * g.cell_cap[c];
    const double span = limit * limit / (1.5 * A) + 1.01 * limit * w;
    auto ahead = by_place.lower_bound(s0), behind = ahead;
    for (int k = 0; k < 32; ++k) {
      const bool right = ahead != by_place.end() && ahead->first <= s1 + span;
      const bool left =
          behind != by_place.begin() && std::prev(behind)->first >= s0 - span - widest;
      if (!right && !left) return false;
      if (right && f(ahead++)) return true;
      if (left && f(--behind)) return true;
    }
    return false;
  };
  const auto covered = [&](std::size_t c) {
    return nearby(c, [&](std::multimap<double, DwellZone>::iterator it) {
      const DwellZone& z = it->second;
      return mean_speed_near(z, g.s[c], g.s[c + 1]) <= std::max(z.cap, 0.9 * g.cell_cap[c]) &&
             z.cap <= g.cell_cap[c];
    });
  };
  // How far erosion by D spreads each cell's cap: to the farthest node whose window
  // (s_i − D_i, s_i + D_i) meets the cell. The last node i with s_i − D_i below the cell's end
  // is the last whose suffix minimum of s − D is (that minimum is non-decreasing in i), the
  // first with s_i + D_i above its start the first whose prefix maximum of s + D is; both move
  // forward with the cells. (A cell's own nodes can reach little, the motion crawling there,
  // while nodes far off, fast, reach it: the spread is theirs.)
  const std::size_t n = g.s.size();
  Values suffix_min(n), prefix_max(n);
  for (std::size_t i = n; i-- > 0;)
    suffix_min[i] = std::min(i + 1 < n ? suffix_min[i + 1] : kInf, g.s[i] - D[i]);
  for (std::size_t i = 0; i < n; ++i)
    prefix_max[i] = std::max(i > 0 ? prefix_max[i - 1] : -kInf, g.s[i] + D[i]);
  auto spread = [&, last = std::size_t{0}, first = std::size_t{0}](std::size_t c) mutable {
    while (last + 1 < n && suffix_min[last + 1] < g.s[c + 1]) ++last;
    while (first < n && !(prefix_max[first] > g.s[c])) ++first;
    return std::max(g.s[last] - g.s[c + 1], first < n ? g.s[c] - g.s[first] : 0.0);
  };
  // The cells a zone serves better than erosion (a dwell's reach 1.01·cap·w under a quarter of
  // the spread), lowest cap first. Each is covered by a zone already, or joins a nearby zone of a
  // lower cap when the joined zone is crossed at that cap in less time than a dwell takes (2·w:
  // a stair of nested dwells at a near-repeated key took 6 s a step; the whole zone is counted,
  // or a chain of joins slows a stretch without bound), or gets its own zone.
  std::vector<std::size_t> own;
  for (std::size_t c = 0; c < cells; ++c) {
    const double reach = spread(c);
    if (usable(c) && 4.0 * 1.01 * g.cell_cap[c] * w < reach) own.push_back(c);
  }
  if (own.empty() && zones.empty()) return zones;
  std::sort(own.begin(), own.end(),
            [&](std::size_t x, std::size_t y) { return g.cell_cap[x] < g.cell_cap[y]; });
  for (std::size_t c : own) {
    if (covered(c)) continue;
    const double s0 = g.s[c], s1 = g.s[c + 1];
    std::multimap<double, DwellZone>::iterator join = by_place.end();
    double least = 2.0 * w;  // The joined zone's crossing at its cap, in seconds.
    nearby(c, [&](std::multimap<double, DwellZone>::iterator it) {
      const DwellZone& z = it->second;
      const double cost = (std::max(s1, z.b) - std::min(s0, z.a)) / z.cap;
      if (z.cap <= g.cell_cap[c] && cost < least) least = cost, join = it;
      return false;
    });
    DwellZone z{s0, s1, g.cell_cap[c]};
    if (join != by_place.end()) {
      z = {std::min(s0, join->second.a), std::max(s1, join->second.b), join->second.cap};
      by_place.erase(join);
    }
    add(z);
  }
  for (std::size_t c = 0; c < cells; ++c)
    if (usable(c) && covered(c)) met->push_back(c);
  zones.clear();
  zones.reserve(by_place.size());
  for (const auto& [a, z] : by_place) zones.push_back(z);
  return zones;
}

SpeedGrid with_dwells(const SpeedGrid& g, const std::vector<DwellZone>& given, double w) {
  if (given.empty() || g.cell_cap.empty()) return g;
  std::vector<DwellZone> zones;
  zones.reserve(given.size());
  std::vector<double> ends;
  ends.reserve(2 * given.size());
  const double L = g.s.back();
  for (const DwellZone& z : given) {
    // The margin covers the rounding of the nodes; a zone narrower than the spacing of doubles
    // at s is widened to a few of them (slower, never faster).
    // (Of s itself: a floor of one unit's slowed a path of 10⁻⁹ units for 180 s at 10⁻¹⁷.)
    const double r = std::max(1.01 * z.cap * w, 8.0 * std::numeric_limits<double>::epsilon() *
                                                    std::max(std::abs(z.a), std::abs(z.b)));
    zones.push_back({std::max(g.s.front(), z.a - r), std::min(L, z.b + r), z.cap});
    ends.push_back(zones.back().a);
    ends.push_back(zones.back().b);
  }
  std::sort(ends.begin(), ends.end());
  SpeedGrid out;
  const bool curved = !g.cell_curvature.empty();
  out.s.reserve(g.s.size() + ends.size());
  out.node_cap.reserve(out.s.capacity());
  out.cell_cap.reserve(out.s.capacity());
  if (curved) out.cell_curvature.reserve(out.s.capacity());
  out.s.push_back(g.s[0]);
  out.node_cap.push_back(g.node_cap[0]);
  std::size_t e = 0;
  for (std::size_t c = 0; c < g.cell_cap.size(); ++c) {
    const auto add = [&](double s, double node_cap) {
      out.s.push_back(s);
      out.node_cap.push_back(node_cap);
      out.cell_cap.push_back(g.cell_cap[c]);
      if (curved) out.cell_curvature.push_back(g.cell_curvature[c]);
    };
    while (e < ends.size() && ends[e] <= g.s[c]) ++e;
    for (; e < ends.size() && ends[e] < g.s[c + 1]; ++e)
      if (ends[e] > out.s.back()) add(ends[e], g.cell_cap[c]);
    add(g.s[c + 1], g.node_cap[c + 1]);
  }
  // Each zone covers the nodes [first, last) and the cells between them. One sweep over the
  // nodes with the open zones in a heap by cap (an expired one is dropped when it comes on top):
  // O((nodes + zones) log zones), however the zones overlap.
  struct Span {
    std::size_t first, last;
    double cap;
  };
  std::vector<Span> spans;
  spans.reserve(zones.size());
  for (const DwellZone& z : zones)
    spans.push_back({static_cast<std::size_t>(std::lower_bound(out.s.begin(), out.s.end(), z.a) -
                                              out.s.begin()),
                     static_cast<std::size_t>(std::upper_bound(out.s.begin(), out.s.end(), z.b) -
                                              out.s.begin()),
                     z.cap});
  std::sort(spans.begin(), spans.end(),
            [](const Span& x, const Span& y) { return x.first < y.first; });
  // `cells`: cell i lies in a zone when its nodes i and i + 1 both do.
  const auto sweep = [&](Values* caps, std::size_t count, bool cells) {
    using Open = std::pair<double, std::size_t>;  // (cap, the first index past the zone)
    std::priority_queue<Open, std::vector<Open>, std::greater<Open>> open;
    std::size_t next = 0;
    for (std::size_t i = 0; i < count; ++i) {
      for (; next < spans.size() && spans[next].first <= i; ++next)
        if (spans[next].last > spans[next].first)  // (Never empty: its ends are nodes.)
          open.push({spans[next].cap, cells ? spans[next].last - 1 : spans[next].last});
      while (!open.empty() && open.top().second <= i) open.pop();
      if (!open.empty()) (*caps)[i] = std::min((*caps)[i], open.top().first);
    }
  };
  sweep(&out.node_cap, out.node_cap.size(), false);
  sweep(&out.cell_cap, out.cell_cap.size(), true);
  return out;
}

bool has_cells_longer_than(const SpeedGrid& g, double length) {
  for (std::size_t c = 0; c + 1 < g.s.size(); ++c)
    if (g.s[c + 1] - g.s[c] > length) return true;
  return false;
}

SpeedGrid split_ends(const SpeedGrid& g, double D, bool as_motion) {
  if (!(D > 0.0) || g.cell_cap.empty()) return g;
  SpeedGrid out;
  out.s.reserve(g.s.size() + g.s.size() / 4);
  out.node_cap.reserve(out.s.capacity());
  out.cell_cap.reserve(out.s.capacity());
  out.cell_curvature.reserve(out.s.capacity());
  out.s.push_back(g.s[0]);
  out.node_cap.push_back(g.node_cap[0]);
  const auto add = [&](double s, double node_cap, double cell_cap, double kappa) {
    out.s.push_back(s);
    out.node_cap.push_back(node_cap);
    out.cell_cap.push_back(cell_cap);
    out.cell_curvature.push_back(kappa);
  };
  for (std::size_t c = 0; c < g.cell_cap.size(); ++c) {
    const double cap = g.cell_cap[c], kappa = g.cell_curvature.empty() ? 0.0 : g.cell_curvature[c];
    const double ds = g.s[c + 1] - g.s[c];
    if (ds > 3.0 * D) {
      if (as_motion) {
        // Constant acceleration between the nodes: v² linear in s. Each part is capped by its
        // faster node, so that its fastest motion is that line and not a peak above it.
        const double a2 = g.node_cap[c] * g.node_cap[c], b2 = g.node_cap[c + 1] * g.node_cap[c + 1];
        const double m1 = std::min(cap, std::sqrt(a2 + (b2 - a2) * (D / ds)));
        const double m2 = std::min(cap, std::sqrt(b2 + (a2 - b2) * (D / ds)));
        add(g.s[c] + D, m1, std::min(cap, std::max(g.node_cap[c], m1)), kappa);
        add(g.s[c + 1] - D, m2, std::min(cap, std::max(m1, m2)), kappa);
        add(g.s[c + 1], g.node_cap[c + 1], std::min(cap, std::max(m2, g.node_cap[c + 1])), kappa);
        continue;
      }
      add(g.s[c] + D, cap, cap, kappa);
      add(g.s[c + 1] - D, cap, cap, kappa);
    }
    add(g.s[c + 1], g.node_cap[c + 1], cap, kappa);
  }
  return out;
}

namespace {

// The fastest motion inside a cell of length ds from speed a to b under `cap` and A (finite):
// the least of the forward curve from a, the backward curve to b and the cap, in v² lines of
// slope ±2A and a constant. Its peak² and whether it is one piece of constant acceleration (the
// line from a² to b² itself: accelerating or braking at A, or cruising at the cap), up to the
// rounding of the pass that made a and b.
struct CellMotion {
  double peak2;
  bool single;
};
CellMotion cell_motion(double a, double b, double ds, double cap, double A) {
  const double peak2 = std::min(cap * cap, 0.5 * (a * a + b * b + 2.0 * A * ds));
  const bool no_peak = !(std::sqrt(peak2) > std::max(a, b) * (1 + 1e-12));
  // Without a peak above both ends the motion still accelerates (or brakes) at A to the cap and
  // cruises, unless the ends' line already takes the whole cell at A or is flat.
  const bool line = std::abs(b * b - a * a) >= 2.0 * A * ds * (1 - 1e-9) ||
                    std::abs(b - a) <= 1e-12 * std::max(a, b);
  // A cap below an end (lowered after the pass) leaves the ends' line too.
  const bool below = std::sqrt(peak2) < std::max(a, b) * (1 - 1e-12);
  if (!no_peak || (!line && !below)) return {std::max(peak2, std::max(a * a, b * b)), false};
  return {peak2, true};
}

}  // namespace

SpeedGrid motion_nodes(const SpeedGrid& g, const Values& v, double A, std::vector<double> extra) {
  std::sort(extra.begin(), extra.end());
  SpeedGrid out;
  out.s.reserve(g.s.size() + g.s.size() / 4);
  out.node_cap.reserve(out.s.capacity());
  out.cell_cap.reserve(out.s.capacity());
  out.cell_curvature.reserve(out.s.capacity());
  out.s.push_back(g.s[0]);
  out.node_cap.push_back(g.node_cap[0]);
  std::size_t e = 0;
  const auto add = [&](double s, double node_cap, double cell_cap, double kappa) {
    // Only strictly inside the cell (a node at a rounding distance from another is none).
    const double last = out.s.back();
    if (!(s > last + 1e-12 * std::max(1.0, std::abs(last)))) return;
    out.s.push_back(s);
    out.node_cap.push_back(node_cap);
    out.cell_cap.push_back(cell_cap);
    out.cell_curvature.push_back(kappa);
  };
  for (std::size_t i = 0; i + 1 < g.s.size(); ++i) {
    const double cap = g.cell_cap[i], kappa = g.cell_curvature.empty() ? 0.0 : g.cell_curvature[i];
    const double s0 = g.s[i], s1 = g.s[i + 1], ds = s1 - s0, a = v[i], b = v[i + 1];
    std::vector<double> inside;
    for (; e < extra.size() && extra[e] < s1; ++e)
      if (extra[e] > s0) inside.push_back(extra[e]);
    // The same parts as grid_pieces: where the motion is not one piece, their ends are nodes.
    if (std::isfinite(A)) {
      const auto [peak2, single] = cell_motion(a, b, ds, cap, A);
      if (!single) {
        const double d_up = (peak2 - a * a) / (2.0 * A), d_down = (peak2 - b * b) / (2.0 * A);
        inside.push_back(s0 + std::min(d_up, ds));
        inside.push_back(s1 - std::min(d_down, ds));
      }
    }
    std::sort(inside.begin(), inside.end());
    for (double x : inside)
      if (x < s1 - 1e-12 * std::max(1.0, std::abs(s1))) add(x, cap, cap, kappa);
    // The end node itself, exactly (never dropped for closeness).
    out.s.push_back(s1);
    out.node_cap.push_back(g.node_cap[i + 1]);
    out.cell_cap.push_back(cap);
    out.cell_curvature.push_back(kappa);
  }
  return out;
}

SpeedGrid coarsened(const SpeedGrid& grid, const Values& speeds, double dt_max, double spread) {
  // First the cells longer than dt_max at the speeds are split into equal times (at most 64
  // parts, the new nodes capped by their cell), then runs are merged.
  constexpr double kMaxParts = 64.0;
  const bool curved = !grid.cell_curvature.empty();
  SpeedGrid g;
  Values v;
  const auto cell_time = [](double ds, double a, double b) {
    return a + b > 0.0 ? 2.0 * ds / (a + b) : kInf;
  };
  for (std::size_t i = 0; i + 1 < grid.s.size(); ++i) {
    g.s.push_back(grid.s[i]);
    g.node_cap.push_back(grid.node_cap[i]);
    v.push_back(speeds[i]);
    const double ds = grid.s[i + 1] - grid.s[i];
    const double parts =
        std::min(kMaxParts, std::ceil(cell_time(ds, speeds[i], speeds[i + 1]) / dt_max));
    const int count = parts > 1.0 ? static_cast<int>(parts) : 1;
    for (int k = 0; k < count; ++k) {
      if (k > 0) {
        // At equal times of the cell's motion (constant acceleration): from rest, closer
        // together near the rest.
        const double a = speeds[i], b = speeds[i + 1], dt = 2.0 * ds / (a + b);
        const double accel = (b - a) / dt, t = dt * k / count;
        g.s.push_back(std::min(grid.s[i] + a * t + 0.5 * accel * t * t, grid.s[i + 1]));
        g.node_cap.push_back(grid.cell_cap[i]);
        v.push_back(a + accel * t);
      }
      g.cell_cap.push_back(grid.cell_cap[i]);
      if (curved) g.cell_curvature.push_back(grid.cell_curvature[i]);
    }
  }
  g.s.push_back(grid.s.back());
  g.node_cap.push_back(grid.node_cap.back());
  v.push_back(speeds[grid.s.size() - 1]);
  const std::size_t n = g.s.size();
  SpeedGrid out;
  out.s.push_back(g.s[0]);
  out.node_cap.push_back(g.node_cap[0]);
  // The open run: its least and largest cell cap, least inner node cap, time, curvature.
  double lo = kInf, hi = 0.0, inner = kInf, time = 0.0, kappa = 0.0;
  const auto close = [&](std::size_t node) {
    out.s.push_back(g.s[node]);
    out.node_cap.push_back(g.node_cap[node]);
    out.cell_cap.push_back(std::min(lo, inner));
    if (curved) out.cell_curvature.push_back(kappa);
    lo = kInf, hi = 0.0, inner = kInf, time = 0.0, kappa = 0.0;
  };
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double c = g.cell_cap[i];
    const double dt = cell_time(g.s[i + 1] - g.s[i], v[i], v[i + 1]);
    if (i > 0 && lo < kInf) {
      const bool point = g.node_cap[i] < 0.999 * std::min(g.cell_cap[i - 1], c);
      const bool spreads = std::max(hi, c) > spread * std::min(lo, c);
      if (point || spreads || time + dt > dt_max) {
        close(i);
      } else {
        inner = std::min(inner, g.node_cap[i]);
      }
    }
    lo = std::min(lo, c), hi = std::max(hi, c), time += dt;
    if (curved) kappa = std::max(kappa, g.cell_curvature[i]);
  }
  close(n - 1);
  // A node under its merged cells' caps too (their least may be below the node's own).
  for (std::size_t i = 0; i < out.node_cap.size(); ++i) {
    if (i > 0) out.node_cap[i] = std::min(out.node_cap[i], out.cell_cap[i - 1]);
    if (i < out.cell_cap.size()) out.node_cap[i] = std::min(out.node_cap[i], out.cell_cap[i]);
  }
  return out;
}

std::vector<Piece> grid_pieces(const SpeedGrid& g, const Values& v, double A, double t0,
                               bool lines) {
  std::vector<Piece> out;
  out.reserve(g.s.size() + g.s.size() / 4);
  double t = t0;
  // A part of constant acceleration `acc` from speed v0 for dt (the acceleration given, not
  // taken from a difference of speeds, so a short part keeps its exact value).
  const auto push = [&](double s0, double v0, double acc, double dt) {
    if (!(dt > 0.0)) return;
    out.push_back({t, dt, {s0, v0 * dt, 0.5 * acc * dt * dt, 0.0, 0.0}});
    t += dt;
  };
  for (std::size_t i = 0; i + 1 < g.s.size(); ++i) {
    const double ds = g.s[i + 1] - g.s[i], a = v[i], b = v[i + 1];
    // Within a cell the fastest motion under its cap and A is the least of the forward curve
    // from v_i, the backward curve to v_{i+1} and the cap (in v², lines of slope ±2A and a
    // constant): accelerate at A, cruise at the peak, brake at A, each part where it is there.
    const CellMotion m = std::isfinite(A) && !lines
                             ? cell_motion(a, b, ds, g.cell_cap[i], A)
                             : CellMotion{g.cell_cap[i] * g.cell_cap[i], true};
    const double peak2 = m.peak2, peak = std::sqrt(peak2);
    if (m.single) {
      // No peak inside: constant acceleration over the cell, within A as the pass made it (in
      // v², whose rounding on a short cell can put (b − a)/dt a little beyond A: clamped). A run
      // of such cells on one line in v² (braking or accelerating at A, or cruising) is one
      // piece: the same motion, each cell's speed between its nodes' and so under its cap.
      const double slope = (b * b - a * a) / ds;
      std::size_t j = i + 1;
      while (j + 1 < g.s.size()) {
        const double dj = g.s[j + 1] - g.s[j], c = v[j + 1];
        const double slope_j = (c * c - v[j] * v[j]) / dj;
        const bool inside =
            std::isfinite(A) && !lines && !cell_motion(v[j], c, dj, g.cell_cap[j], A).single;
        // On the run's line in v² (through its first node and the last joined, a long span):
        // node j + 1 where that line puts it, to the rounding v² carries from the pass. Slopes of
        // single cells compared were noise on cells one unit in the last place wide (a repeated
        // key), which joined a stop at s = 10 to the rest of the path: 10 units in 10¹² s.
        const double predicted = v[j] * v[j] + (v[j] * v[j] - a * a) / (g.s[j] - g.s[i]) * dj;
        const double tolerance = 1e-12 * std::max({a * a, v[j] * v[j], c * c});
        // A node at its cap (a stop at a corner: 5·10⁻⁹ where the run's v² is only known to
        // 10⁻¹¹) ends the run, unless the run cruises at the caps.
        const bool at_cap =
            v[j] >= g.node_cap[j] * (1.0 - 1e-9) && !(slope == 0.0 && slope_j == 0.0);
        if (inside || at_cap || std::abs(predicted - c * c) > tolerance ||
            (slope == 0.0) != (slope_j == 0.0))
          break;
        ++j;
      }
      const double span = g.s[j] - g.s[i], end_speed = v[j];
      const double dt = 2.0 * span / (a + end_speed);
      push(g.s[i], a, std::clamp((end_speed - a) / dt, -A, A), dt);
      i = j - 1;
      continue;
    }
    const double d_up = (peak2 - a * a) / (2.0 * A), d_down = (peak2 - b * b) / (2.0 * A);
    const double d_cruise = std::max(0.0, ds - d_up - d_down);
    push(g.s[i], a, A, (peak - a) / A);
    push(g.s[i] + d_up, peak, 0.0, d_cruise / peak);
    push(g.s[i] + d_up + d_cruise, peak, -A, (peak - b) / A);
  }
  return out;
}

Values motion_reach(const SpeedGrid& g, const Values& v, double A, double w, bool lines) {
  const std::size_t n = g.s.size();
  Values D(n, 0.0);
  if (n < 2 || !(w > 0.0)) return D;
  // grid_pieces' motion cell by cell (its runs of cells on one line are the same motion), not
  // stored: up to three parts of constant acceleration each, from the cell's start.
  struct Part {
    double dt, ds, v0, acc;
  };
  const auto parts_of = [&](std::size_t i, std::array<Part, 3>* out) {
    const double ds = g.s[i + 1] - g.s[i], a = v[i], b = v[i + 1];
    const CellMotion m = std::isfinite(A) && !lines ? cell_motion(a, b, ds, g.cell_cap[i], A)
                                                    : CellMotion{0.0, true};
    int count = 0;
    const auto push = [&](double v0, double acc, double dt) {
      if (dt > 0.0 && std::isfinite(dt))
        (*out)[static_cast<std::size_t>(count++)] = {dt, v0 * dt + 0.5 * acc * dt * dt, v0, acc};
    };
    if (m.single) {
      const double dt = 2.0 * ds / (a + b);
      push(a, std::clamp((b - a) / dt, -A, A), dt);
      return count;
    }
    const double peak = std::sqrt(m.peak2);
    const double d_up = (m.peak2 - a * a) / (2.0 * A), d_down = (m.peak2 - b * b) / (2.0 * A);
    push(a, A, (peak - a) / A);
    push(peak, 0.0, std::max(0.0, ds - d_up - d_down) / peak);
    push(peak, -A, (peak - b) / A);
    return count;
  };
  Values t(n, 0.0);
  std::array<Part, 3> parts{};
  for (std::size_t i = 0; i + 1 < n; ++i) {
    double dt = 0.0;
    for (int k = parts_of(i, &parts); k-- > 0;) dt += parts[static_cast<std::size_t>(k)].dt;
    t[i + 1] = t[i] + dt;
  }
  // The distance at time T, the cells walked forward from *c (times asked in order); at rest
  // before the start and after the end.
  const auto distance = [&](std::size_t* c, double T) {
    if (!(T > 0.0)) return g.s.front();
    if (T >= t[n - 1]) return g.s.back();
    while (*c + 2 < n && t[*c + 1] <= T) ++*c;
    std::array<Part, 3> p{};
    const int count = parts_of(*c, &p);
    double tau = T - t[*c], s = g.s[*c];
    for (int k = 0; k < count; ++k) {
      const Part& q = p[static_cast<std::size_t>(k)];
      if (tau <= q.dt || k + 1 == count) {
        const double x = std::clamp(tau, 0.0, q.dt);
        return std::min(g.s[*c + 1], s + q.v0 * x + 0.5 * q.acc * x * x);
      }
      tau -= q.dt;
      s += q.ds;
    }
    return g.s[*c + 1];
  };
  std::size_t ahead = 0, behind = 0;
  for (std::size_t i = 0; i < n; ++i)
    D[i] =
        std::max({0.0, distance(&ahead, t[i] + w) - g.s[i], g.s[i] - distance(&behind, t[i] - w)});
  return D;
}

double largest_acceleration_step(const std::vector<Piece>& pieces) {
  const auto accel = [](const Piece& p, double x) {
    return (2 * p.c[2] + 6 * p.c[3] * x + 12 * p.c[4] * x * x) / (p.dt * p.dt);
  };
  double step = 0.0, before = 0.0;
  for (const Piece& p : pieces) {
    step = std::max(step, std::abs(accel(p, 0.0) - before));
    before = accel(p, 1.0);
  }
  return std::max(step, std::abs(before));
}

std::vector<Piece> average_acceleration(const std::vector<Piece>& pieces, double w) {
  if (pieces.empty() || !(w > 0.0)) return pieces;
  // The averaged motion's acceleration is the input's averaged over [t − w, t]: between
  // breakpoints (every piece boundary t_k, and each t_k + w) it changes at the constant jerk
  // (a(t) − a(t − w))/w, a the input's constant acceleration in each piece. It is integrated
  // forward from rest in long double, and the breakpoints are walked by their distances from the
  // current one (G to the next t_i + w, H to the next t_j, each reset to a piece's own duration
  // when passed), never by differences of absolute times: a window far shorter than the
  // motion's clock resolves keeps its exact jerk and lands on its accelerations.
  const std::size_t n = pieces.size();
  std::vector<double> accel(n);
  for (std::size_t k = 0; k < n; ++k)
    accel[k] = 2.0 * pieces[k].c[2] / (pieces[k].dt * pieces[k].dt);
  std::vector<Piece> out;
  out.reserve(2 * n + 2);
  long double s = pieces.front().c[0], v = 0.0L, a = 0.0L, t = pieces.front().t_start;
  constexpr long double kNever = std::numeric_limits<long double>::infinity();
  std::size_t i = 0, j = 1;  // Next shifted boundary t_i + w, next boundary t_j.
  long double G = w, H = pieces[0].dt;
  while (i <= n) {
    if (i == j && i >= 1) {
      // The window lies inside input piece i − 1 (constant acceleration): the averaged motion
      // there is that piece's box average, taken exactly rather than carried through the
      // integration, whose rounding (10⁻¹⁹ of the motion's top speed) left an acceleration that
      // a piece of 10¹⁸ s at 10⁻¹⁸ units/s (a cap near a cusp) turned into 10¹⁷ units.
      const Piece& p = pieces[i - 1];
      const long double mid = (static_cast<long double>(p.dt) - H - 0.5L * w) / p.dt;
      a = accel[i - 1];
      v = (p.c[1] + 2.0L * p.c[2] * mid) / p.dt;
      s = p.c[0] + (p.c[1] + p.c[2] * mid) * mid + a * w * w / 24.0L;
    }
    const long double dt = std::min(G, H);
    const double a_hi = j >= 1 && j <= n ? accel[j - 1] : 0.0;
    const double a_lo = i >= 1 ? accel[i - 1] : 0.0;
    const long double jerk = (static_cast<long double>(a_hi) - a_lo) / w;
    // A piece starts no lower than the last one ends as evaluated (its polynomial at 1 rounds
    // up to an ulp past the integrated s: near rest at the end of a motion, s read a step back).
    // The timeline clamps what passes the length.
    const double s0 = out.empty()
                          ? static_cast<double>(s)
                          : std::max(static_cast<double>(s), detail::horner(out.back().c, 5, 1.0));
    if (dt > 0.0L)
      out.push_back({static_cast<double>(t),
                     static_cast<double>(dt),
                     {s0, static_cast<double>(v * dt), static_cast<double>(0.5L * a * dt * dt),
                      static_cast<double>(jerk * dt * dt * dt / 6.0L), 0.0}});
    s += v * dt + 0.5L * a * dt * dt + jerk * dt * dt * dt / 6.0L;
    v += a * dt + 0.5L * jerk * dt * dt;
    a += jerk * dt;
    t += dt;
    // Distances within rounding of each other are one breakpoint. A distance walked down from a
    // long piece carries that piece's rounding: when a breakpoint is passed the other distance
    // is taken afresh from the durations in between (t_j − t_i, when at most two pieces), so
    // each ramp lasts w to the rounding of w.
    const long double tie = 1e-15L * w;
    const auto span = [&](std::size_t a0, std::size_t a1) {  // t_{a1} − t_{a0}, a0 ≤ a1 ≤ n.
      long double sum = 0.0L;
      for (std::size_t k = a0; k < a1; ++k) sum += pieces[k].dt;
      return sum;
    };
    G -= dt;
    H -= dt;
    if (H <= tie) {
      if (i <= j && j - i <= 2) G = w - span(i, j);
      H = j < n ? static_cast<long double>(pieces[j].dt) : kNever;
      ++j;
    }
    if (G <= tie) {
      G = i < n ? static_cast<long double>(pieces[i].dt) : 0.0L;
      if (j <= n && j > i && j - i <= 2) H = span(i, j) - w;
      ++i;
    }
  }
  return out;
}

}  // namespace flightpath::timing_detail

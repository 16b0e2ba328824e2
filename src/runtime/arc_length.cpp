// Arc length by adaptive 16-point Gauss–Legendre quadrature.
#include "flightpath/runtime/arc_length.hpp"

#include <algorithm>
#include <array>

#include "detail/numerics.hpp"
#include "runtime/lanes.hpp"
#include "runtime/quadrature.hpp"

namespace flightpath {

double segment_arc_length(const Path& path, int segment, double t0, double t1) noexcept {
  if (path.is_cubic(segment)) {
    const CubicSegment& c = path.cubic(segment);
    const auto speed = [&c](double t) { return c.speed(t); };
    // Split at near-cusps (detail::speed_dips), which the rule over a straddling interval
    // misjudges. B' = 3a·t² + 2b·t + c.
    std::array<double, 2> dips{};
    const int count = detail::speed_dips(Vec3(3.0 * c.a()), Vec3(2.0 * c.b()), c.c(), &dips);
    if (count == 0) return detail::adaptive_integral(speed, t0, t1);
    return detail::split_at_dips(
        [&](double a, double b, double tolerance) {
          return detail::adaptive_integral(speed, a, b, tolerance);
        },
        t0, t1, 0.0, dips, count);
  }
  return curve_arc_length(path.segment(segment), t0, t1);
}

double curve_arc_length(const BezierCurve& curve, double t0, double t1) noexcept {
  return detail::adaptive_integral([&curve](double t) { return curve.derivative(t, 1).norm(); }, t0,
                                   t1);
}

}  // namespace flightpath

namespace flightpath {
namespace {

constexpr std::size_t kTerms = ArcLengthMap::kDegree + 1;

}  // namespace

ArcLengthMap::ArcLengthMap() : ArcLengthMap(std::make_shared<const Path>(), 0.0, {}) {}

ArcLengthMap::ArcLengthMap(std::shared_ptr<const Path> path, double length,
                           std::vector<Interval> intervals)
    : path_(path ? std::move(path) : std::make_shared<const Path>()),
      length_(length),
      intervals_(std::move(intervals)) {
  starts_.reserve(intervals_.size());
  for (const Interval& iv : intervals_) starts_.push_back(iv.s_start);
  const int n = path_->segment_count();
  first_interval_.assign(static_cast<size_t>(n) + 1, 0);
  // first_interval_[i] = index of the first interval of segment i (or of the next segment
  // with intervals, for a zero-length segment).
  size_t j = 0;
  for (int i = 0; i <= n; ++i) {
    while (j < intervals_.size() && intervals_[j].segment < i) ++j;
    first_interval_[static_cast<size_t>(i)] = static_cast<std::int32_t>(j);
  }
}

size_t ArcLengthMap::interval_index(double s) const noexcept {
  // The last interval starting at or before s.
  const auto it = std::upper_bound(starts_.begin(), starts_.end(), s);
  return it == starts_.begin() ? 0 : static_cast<size_t>(it - starts_.begin()) - 1;
}

namespace {

// t at distance s on interval iv: the one home of the map's polynomial evaluation.
inline double local_on(const ArcLengthMap::Interval& iv, double s) noexcept {
  const double x = detail::clamp_value((s - iv.s_start) * iv.inv_half_width - 1.0, -1.0, 1.0);
  return detail::clamp_value(detail::horner(iv.coefficients, kTerms, x), 0.0, 1.0);
}

// u at n distances s[k] inside one interval, in SIMD lanes at the width simd_width() chooses
// (lanes.hpp); the interval's coefficients hoisted. Chunks of 64 distances, each padded to whole
// vectors with copies of its last distance.
template <int kPad>
FLIGHTPATH_INLINE_KERNEL void parameter_kernel(const ArcLengthMap::Interval* interval,
                                               std::size_t n, const double* s, double* u) noexcept {
  constexpr int kChunk = 64;
  const ArcLengthMap::Interval iv = *interval;
  const double segment = iv.segment;
  double sc[kChunk], uc[kChunk];
  for (std::size_t b = 0; b < n; b += kChunk) {
    const int m = static_cast<int>(std::min<std::size_t>(kChunk, n - b));
    const int lanes = detail::padded(m, kPad);
    std::copy(s + b, s + b + m, sc);
    for (int r = m; r < lanes; ++r) sc[r] = sc[m - 1];
    for (int r = 0; r < lanes; ++r) uc[r] = segment + local_on(iv, sc[r]);
    std::copy(uc, uc + m, u + b);
  }
}

FLIGHTPATH_SIMD_VARIANTS(parameter_run, parameter_kernel)

}  // namespace

double ArcLengthMap::local_parameter(size_t j, double s) const noexcept {
  return local_on(intervals_[j], s);
}

size_t ArcLengthMap::walk_to(double s, size_t from) const noexcept {
  // Sorted queries move forward an interval or two at a time; anything else searches. Either
  // way the last interval starting at or before s.
  size_t j = from < intervals_.size() ? from : 0;
  if (!(starts_[j] <= s)) return interval_index(s);
  for (int steps = 0; steps < 4 && j + 1 < starts_.size() && starts_[j + 1] <= s; ++steps) ++j;
  if (j + 1 < starts_.size() && starts_[j + 1] <= s) return interval_index(s);
  return j;
}

double ArcLengthMap::parameter_at(double s) const noexcept {
  if (intervals_.empty() || !(s > 0.0)) return 0.0;  // Also catches NaN.
  if (s >= length_) return path_->u_max();
  const size_t j = interval_index(s);
  return intervals_[j].segment + local_parameter(j, s);
}

double ArcLengthMap::parameter_at(double s, std::size_t* hint) const noexcept {
  if (intervals_.empty() || !(s > 0.0)) return 0.0;
  if (s >= length_) return path_->u_max();
  const size_t j = walk_to(s, *hint);
  *hint = j;
  return intervals_[j].segment + local_parameter(j, s);
}

double ArcLengthMap::distance_at(double u) const noexcept {
  if (intervals_.empty() || !(u > 0.0)) return 0.0;
  if (u >= path_->u_max()) return length_;
  int seg;
  double t;
  path_->locate(u, &seg, &t);
  const size_t first = static_cast<size_t>(first_interval_[static_cast<size_t>(seg)]);
  const size_t last = static_cast<size_t>(first_interval_[static_cast<size_t>(seg) + 1]);
  if (first == last) return first < starts_.size() ? starts_[first] : length_;  // Zero length.
  // The interval of this segment whose start parameter t(x = -1) is at or before t.
  size_t lo = first, hi = last;
  while (hi - lo > 1) {
    const size_t mid = (lo + hi) / 2;
    if (detail::horner(intervals_[mid].coefficients, kTerms, -1.0) <= t)
      lo = mid;
    else
      hi = mid;
  }
  // Invert the increasing polynomial t(x) on [-1, 1]: Newton steps kept inside a bisection
  // bracket, so it converges even where the slope is steep (near a cusp).
  const Interval& iv = intervals_[lo];
  const double x = detail::bracketed_newton(
      [&](double y, double* df) {
        *df = detail::horner_derivative(iv.coefficients, kTerms, y);
        return detail::horner(iv.coefficients, kTerms, y) - t;
      },
      -1.0, 1.0, 0.0);
  const double s = iv.s_start + (x + 1.0) / iv.inv_half_width;
  return std::clamp(s, 0.0, length_);
}

Vec3 ArcLengthMap::position_at_distance(double s) const noexcept {
  return path_->position(parameter_at(s));
}
Vec3 ArcLengthMap::tangent_at_distance(double s) const noexcept {
  return path_->tangent(parameter_at(s));
}
double ArcLengthMap::curvature_at_distance(double s) const noexcept {
  return path_->curvature(parameter_at(s));
}

void ArcLengthMap::parameters_at(Span<const double> s, Span<double> u) const noexcept {
  const size_t n = std::min(s.size(), u.size());
  size_t hint = 0;
  parameters_at(Span<const double>(s.data(), n), &hint, Span<double>(u.data(), n));
}

void ArcLengthMap::parameters_at(Span<const double> s, std::size_t* hint,
                                 Span<double> u) const noexcept {
  const size_t n = s.size();
  if (intervals_.empty()) {
    std::fill(u.begin(), u.end(), 0.0);
    return;
  }
  const double length = length_, u_max = path_->u_max();
  // parameter_at's ends: 0 at or before the start (NaN too), u_max at or past the end.
  const auto special = [&](double sk) { return !(sk > 0.0) || sk >= length; };
  size_t j = *hint;
  for (size_t k = 0; k < n;) {
    if (special(s[k])) {
      u[k] = s[k] >= length ? u_max : 0.0;
      ++k;
      continue;
    }
    j = walk_to(s[k], j);
    // The run of distances inside interval j, computed with the interval in registers.
    const double lo = starts_[j];
    const double hi = j + 1 < starts_.size() ? starts_[j + 1] : length;
    size_t e = k + 1;
    while (e < n && !special(s[e]) && s[e] >= lo && s[e] < hi) ++e;
    parameter_run(&intervals_[j], e - k, s.begin() + k, u.begin() + k);
    k = e;
  }
  *hint = j;
}

void ArcLengthMap::uniform_parameters(Span<double> u) const noexcept {
  const size_t n = u.size();
  if (n == 0) return;
  if (n == 1) {
    u[0] = 0.0;
    return;
  }
  const double step = length_ / static_cast<double>(n - 1);
  size_t j = 0;
  const size_t count = intervals_.size();
  for (size_t k = 0; k + 1 < n; ++k) {
    const double s = static_cast<double>(k) * step;
    if (count == 0 || k == 0) {
      u[k] = 0.0;
      continue;
    }
    while (j + 1 < count && starts_[j + 1] <= s) ++j;
    u[k] = intervals_[j].segment + local_parameter(j, s);
  }
  u[n - 1] = path_->u_max();
}

void ArcLengthMap::uniform_positions(Span<Vec3> positions) const noexcept {
  const size_t n = positions.size();
  if (n == 0) return;
  const Path& path = *path_;
  if (n == 1 || intervals_.empty()) {
    for (size_t k = 0; k < n; ++k)
      positions[k] = path.position(k + 1 == n && n > 1 ? path.u_max() : 0.0);
    return;
  }
  const double step = length_ / static_cast<double>(n - 1);
  size_t j = 0;
  const size_t count = intervals_.size();
  positions[0] = path.position(0.0);
  for (size_t k = 1; k + 1 < n; ++k) {
    const double s = static_cast<double>(k) * step;
    while (j + 1 < count && starts_[j + 1] <= s) ++j;
    const Interval& iv = intervals_[j];
    const double t = local_parameter(j, s);
    positions[k] = path.is_cubic(iv.segment) ? path.cubic(iv.segment).position(t)
                                             : path.segment(iv.segment).position(t);
  }
  positions[n - 1] = path.position(path.u_max());
}

}  // namespace flightpath

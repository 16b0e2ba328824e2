// Timeline evaluation: Horner on the polynomial pieces; the inverse by binary search over the
// pieces' end distances and a bracketed Newton iteration inside one piece.
#include "flightpath/runtime/timeline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "detail/numerics.hpp"
#include "runtime/lanes.hpp"

namespace flightpath {

Timeline::Timeline(std::vector<Piece> pieces) : pieces_(std::move(pieces)) {
  if (pieces_.empty()) return;
  start_ = pieces_.front().t_start;
  const Piece& last = pieces_.back();
  duration_ = last.t_start + last.dt - start_;
  end_distance_.reserve(pieces_.size());
  for (const Piece& p : pieces_)
    end_distance_.push_back(p.c[0] + p.c[1] + p.c[2] + p.c[3] + p.c[4]);
  // Rounding must not make the ends decrease: the binary search needs them sorted.
  for (std::size_t i = 1; i < end_distance_.size(); ++i)
    end_distance_[i] = std::max(end_distance_[i], end_distance_[i - 1]);
  length_ = end_distance_.back();
}

namespace {

using Piece = Timeline::Piece;

// τ on piece p at time t, and the piece's s(τ) and ds/dt: the one home of these expressions, so
// that distance_at, speed_at, motion_at and distances_at agree bit for bit.
inline double fraction(const Piece& p, double t) noexcept {
  return detail::clamp_value((t - p.t_start) / p.dt, 0.0, 1.0);
}

// s at t (clamped to [start, end]) on its piece p, τ = x: 0 up to the start, L from the end on.
inline double distance_on(const Piece& p, double t, double x, double start, double end,
                          double length) noexcept {
  // Every value computed before choosing, so batches choose by blends (lanes.hpp).
  const double inside = detail::clamp_value(detail::horner(p.c, 5, x), 0.0, length);
  const bool past = t >= end, after = t > start;
  const double s = past ? length : inside;
  return after ? s : 0.0;
}

inline double rate(const Piece& p, double x) noexcept {
  const auto& c = p.c;
  return detail::max_zero((((4 * c[4] * x + 3 * c[3]) * x + 2 * c[2]) * x + c[1]) / p.dt);
}

// s and, unless v is null, ds/dt at n times t[k] inside one piece, in SIMD lanes at the width
// simd_width() chooses (lanes.hpp); the piece's coefficients hoisted. Chunks of 64 times, each
// padded to whole vectors with copies of its last time.
template <int kPad>
FLIGHTPATH_INLINE_KERNEL void distance_kernel(const Piece* piece, std::size_t n, const double* t,
                                              double* s, double* v, double start, double end,
                                              double length) noexcept {
  constexpr int kChunk = 64;
  const Piece p = *piece;
  double tc[kChunk], sc[kChunk], vc[kChunk];
  for (std::size_t b = 0; b < n; b += kChunk) {
    const int m = static_cast<int>(std::min<std::size_t>(kChunk, n - b));
    const int lanes = detail::padded(m, kPad);
    for (int r = 0; r < m; ++r) tc[r] = detail::clamp_value(t[b + r], start, end);
    for (int r = m; r < lanes; ++r) tc[r] = tc[m - 1];
    if (v) {
      for (int r = 0; r < lanes; ++r) {
        const double x = fraction(p, tc[r]);
        sc[r] = distance_on(p, tc[r], x, start, end, length);
        vc[r] = rate(p, x);
      }
      std::copy(vc, vc + m, v + b);
    } else {
      for (int r = 0; r < lanes; ++r)
        sc[r] = distance_on(p, tc[r], fraction(p, tc[r]), start, end, length);
    }
    std::copy(sc, sc + m, s + b);
  }
}

FLIGHTPATH_SIMD_VARIANTS(distance_run, distance_kernel)

}  // namespace

std::size_t Timeline::piece_index(double t) const noexcept {
  // The last piece starting at or before t.
  const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                                   [](double x, const Piece& p) { return x < p.t_start; });
  return it == pieces_.begin() ? 0 : static_cast<std::size_t>(it - pieces_.begin()) - 1;
}

std::size_t Timeline::walk_to(double t, std::size_t from) const noexcept {
  // Sorted times walk forward from the last piece; anything earlier searches. Either way the
  // last piece starting at or before t (starts strictly increase: dt > 0).
  std::size_t i = from < pieces_.size() ? from : 0;
  if (!(pieces_[i].t_start <= t)) return piece_index(t);
  while (i + 1 < pieces_.size() && pieces_[i + 1].t_start <= t) ++i;
  return i;
}

const Timeline::Piece& Timeline::piece_at(double t, double* tau) const noexcept {
  const Piece& p = pieces_[piece_index(t)];
  *tau = fraction(p, t);
  return p;
}

double Timeline::distance_at(double t) const noexcept {
  if (pieces_.empty() || !(t > start_)) return 0.0;  // Also catches NaN.
  t = std::min(t, end_time());
  double x;
  const Piece& p = piece_at(t, &x);
  return distance_on(p, t, x, start_, end_time(), length_);
}

double Timeline::speed_at(double t) const noexcept {
  if (pieces_.empty() || std::isnan(t)) return 0.0;
  double x;
  const Piece& p = piece_at(std::clamp(t, start_, end_time()), &x);
  return rate(p, x);
}

double Timeline::acceleration_at(double t) const noexcept {
  if (pieces_.empty() || std::isnan(t)) return 0.0;
  double x;
  const Piece& p = piece_at(std::clamp(t, start_, end_time()), &x);
  const auto& c = p.c;
  return ((12 * c[4] * x + 6 * c[3]) * x + 2 * c[2]) / (p.dt * p.dt);
}

double Timeline::jerk_at(double t) const noexcept {
  if (pieces_.empty() || std::isnan(t)) return 0.0;
  double x;
  const Piece& p = piece_at(std::clamp(t, start_, end_time()), &x);
  return (24 * p.c[4] * x + 6 * p.c[3]) / (p.dt * p.dt * p.dt);
}

Timeline::Motion Timeline::motion_at(double t, std::size_t* hint) const noexcept {
  Motion m;
  if (pieces_.empty() || std::isnan(t)) return m;
  t = std::clamp(t, start_, end_time());
  const std::size_t i = walk_to(t, *hint);
  *hint = i;
  const Piece& p = pieces_[i];
  const double x = fraction(p, t);
  const auto& c = p.c;
  m.s = distance_on(p, t, x, start_, end_time(), length_);
  m.speed = rate(p, x);
  // The same expressions as acceleration_at and jerk_at.
  m.acceleration = ((12 * c[4] * x + 6 * c[3]) * x + 2 * c[2]) / (p.dt * p.dt);
  m.jerk = (24 * c[4] * x + 6 * c[3]) / (p.dt * p.dt * p.dt);
  return m;
}

void Timeline::distances_at(Span<const double> t, std::size_t* hint, Span<double> s,
                            Span<double> speed) const noexcept {
  const std::size_t n = t.size();
  const bool with_speed = !speed.empty();
  if (pieces_.empty()) {
    std::fill(s.begin(), s.end(), 0.0);
    std::fill(speed.begin(), speed.end(), 0.0);
    return;
  }
  const double start = start_, end = end_time(), length = length_;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::size_t i = *hint;
  for (std::size_t k = 0; k < n;) {
    if (std::isnan(t[k])) {  // As motion_at: no motion, the hint kept.
      s[k] = 0.0;
      if (with_speed) speed[k] = 0.0;
      ++k;
      continue;
    }
    i = walk_to(std::clamp(t[k], start, end), i);
    // The run of times inside piece i (NaN ends it), computed with the piece in registers.
    const double lo = pieces_[i].t_start;
    const double hi = i + 1 < pieces_.size() ? pieces_[i + 1].t_start : kInf;
    std::size_t e = k + 1;
    while (e < n) {
      const double c = std::clamp(t[e], start, end);
      if (!(c >= lo && c < hi)) break;
      ++e;
    }
    distance_run(&pieces_[i], e - k, t.begin() + k, s.begin() + k,
                 with_speed ? speed.begin() + k : nullptr, start, end, length);
    k = e;
  }
  *hint = i;
}

double Timeline::time_at_distance(double s) const noexcept {
  if (pieces_.empty() || !(s > 0.0)) return start_;
  // The first piece whose end reaches s (at s ≥ L: the first time the end is reached, before
  // any final hold).
  const double target = std::min(s, length_);
  const std::size_t i = static_cast<std::size_t>(
      std::lower_bound(end_distance_.begin(), end_distance_.end(), target) - end_distance_.begin());
  if (i >= pieces_.size()) return end_time();
  if (s >= length_ * (1.0 - 1e-12)) {
    // Within the map's accuracy of the length (10⁻¹² of it; the map's and the timeline's differ):
    // the end of the last piece that moves. Near a stop s(t) is flat, and the first time it
    // rounds to the length can be far from the end (a jerk-limited stop covers its last 10⁻¹⁵
    // units in 10⁻⁵ s); those pieces are part of reaching the end. A hold after them (a piece
    // that does not move at all) is not.
    std::size_t last = pieces_.size() - 1;
    while (last > i && pieces_[last].c[1] == 0.0 && pieces_[last].c[2] == 0.0 &&
           pieces_[last].c[3] == 0.0 && pieces_[last].c[4] == 0.0)
      --last;
    return pieces_[last].t_start + pieces_[last].dt;
  }
  const Piece& p = pieces_[i];
  if (target <= p.c[0]) return p.t_start;
  // Within 4 units in the last place of a piece's end, the end: near a stop s(t) is flat over
  // many ticks, and the first time it rounds to s can be far from the node the motion stops at
  // (a brake to a key capped at 10⁻⁸ read 1.5·10⁻⁶ there, 81 times the cap). Within that of both
  // ends (a ramp shorter than the rounding), the slower one.
  const double ulps = 4.0 * std::numeric_limits<double>::epsilon() * std::abs(target);
  const bool at_start = target - p.c[0] <= ulps, at_end = end_distance_[i] - target <= ulps;
  if (at_start || at_end) {
    const double v0 = std::abs(p.c[1]), v1 = std::abs(detail::horner_derivative(p.c, 5, 1.0));
    return at_start && (!at_end || v0 <= v1) ? p.t_start : p.t_start + p.dt;
  }
  const auto f = [&](double x, double* df) {
    *df = detail::horner_derivative(p.c, 5, x);
    return detail::horner(p.c, 5, x) - target;
  };
  // Start from the linear guess; s(τ) is non-decreasing on [0, 1].
  const double span = end_distance_[i] - p.c[0];
  const double guess = span > 0 ? std::clamp((target - p.c[0]) / span, 0.0, 1.0) : 0.5;
  return p.t_start + detail::bracketed_newton(f, 0.0, 1.0, guess) * p.dt;
}

}  // namespace flightpath

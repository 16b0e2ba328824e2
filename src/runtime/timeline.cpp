// Timeline evaluation: Horner on the polynomial pieces; the inverse by binary search over the
// pieces' end distances and a bracketed Newton iteration inside one piece.
#include "flightpath/runtime/timeline.hpp"

#include <algorithm>
#include <cmath>

#include "detail/numerics.hpp"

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

std::size_t Timeline::piece_index(double t) const noexcept {
  // The last piece starting at or before t.
  const auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                                   [](double x, const Piece& p) { return x < p.t_start; });
  return it == pieces_.begin() ? 0 : static_cast<std::size_t>(it - pieces_.begin()) - 1;
}

const Timeline::Piece& Timeline::piece_at(double t, double* tau) const noexcept {
  const Piece& p = pieces_[piece_index(t)];
  *tau = std::clamp((t - p.t_start) / p.dt, 0.0, 1.0);
  return p;
}

double Timeline::distance_at(double t) const noexcept {
  if (pieces_.empty() || !(t > start_)) return 0.0;  // Also catches NaN.
  if (t >= end_time()) return length_;
  double x;
  const Piece& p = piece_at(t, &x);
  return std::clamp(detail::horner(p.c, 5, x), 0.0, length_);
}

double Timeline::speed_at(double t) const noexcept {
  if (pieces_.empty() || std::isnan(t)) return 0.0;
  double x;
  const Piece& p = piece_at(std::clamp(t, start_, end_time()), &x);
  const auto& c = p.c;
  return std::max(0.0, (((4 * c[4] * x + 3 * c[3]) * x + 2 * c[2]) * x + c[1]) / p.dt);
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
  std::size_t i = *hint < pieces_.size() ? *hint : 0;
  if (pieces_[i].t_start <= t) {
    while (i + 1 < pieces_.size() && pieces_[i + 1].t_start <= t) ++i;
  } else {
    i = piece_index(t);
  }
  *hint = i;
  const Piece& p = pieces_[i];
  const double x = std::clamp((t - p.t_start) / p.dt, 0.0, 1.0);
  const auto& c = p.c;
  // The same expressions as distance_at, speed_at, acceleration_at and jerk_at.
  m.s = t >= end_time() ? length_ : std::clamp(detail::horner(c, 5, x), 0.0, length_);
  if (!(t > start_)) m.s = 0.0;
  m.speed = std::max(0.0, (((4 * c[4] * x + 3 * c[3]) * x + 2 * c[2]) * x + c[1]) / p.dt);
  m.acceleration = ((12 * c[4] * x + 6 * c[3]) * x + 2 * c[2]) / (p.dt * p.dt);
  m.jerk = (24 * c[4] * x + 6 * c[3]) / (p.dt * p.dt * p.dt);
  return m;
}

double Timeline::time_at_distance(double s) const noexcept {
  if (pieces_.empty() || !(s > 0.0)) return start_;
  // The first piece whose end reaches s (at s ≥ L: the first time the end is reached, before
  // any final hold).
  const double target = std::min(s, length_);
  const std::size_t i = static_cast<std::size_t>(
      std::lower_bound(end_distance_.begin(), end_distance_.end(), target) - end_distance_.begin());
  if (i >= pieces_.size()) return end_time();
  const Piece& p = pieces_[i];
  if (s >= length_) return p.t_start + p.dt;
  if (target <= p.c[0]) return p.t_start;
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

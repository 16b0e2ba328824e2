// Timeline evaluation: Horner on the polynomial pieces.
#include "flightpath/runtime/timeline.hpp"

#include <algorithm>
#include <cmath>

namespace flightpath {

Timeline::Timeline(std::vector<Piece> pieces) : pieces_(std::move(pieces)) {
  if (pieces_.empty()) return;
  const Piece& last = pieces_.back();
  duration_ = last.t_start + last.dt;
  length_ = last.c[0] + last.c[1] + last.c[2] + last.c[3] + last.c[4];
}

const Timeline::Piece& Timeline::piece_at(double t, double* tau) const noexcept {
  // The last piece starting at or before t.
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                             [](double x, const Piece& p) { return x < p.t_start; });
  const Piece& p = it == pieces_.begin() ? pieces_.front() : *(it - 1);
  *tau = std::clamp((t - p.t_start) / p.dt, 0.0, 1.0);
  return p;
}

double Timeline::distance_at(double t) const noexcept {
  if (pieces_.empty() || !(t > 0.0)) return 0.0;
  if (t >= duration_) return length_;
  double x;
  const Piece& p = piece_at(t, &x);
  const auto& c = p.c;
  return std::clamp((((c[4] * x + c[3]) * x + c[2]) * x + c[1]) * x + c[0], 0.0, length_);
}

double Timeline::speed_at(double t) const noexcept {
  if (pieces_.empty()) return 0.0;
  double x;
  const Piece& p = piece_at(std::clamp(t, 0.0, duration_), &x);
  const auto& c = p.c;
  return std::max(0.0, (((4 * c[4] * x + 3 * c[3]) * x + 2 * c[2]) * x + c[1]) / p.dt);
}

double Timeline::acceleration_at(double t) const noexcept {
  if (pieces_.empty()) return 0.0;
  double x;
  const Piece& p = piece_at(std::clamp(t, 0.0, duration_), &x);
  const auto& c = p.c;
  return ((12 * c[4] * x + 6 * c[3]) * x + 2 * c[2]) / (p.dt * p.dt);
}

double Timeline::time_at_distance(double s) const noexcept {
  if (pieces_.empty() || !(s > 0.0)) return 0.0;
  if (s >= length_) {
    // The first time the end is reached (a final hold keeps the distance).
    for (const Piece& p : pieces_) {
      const double end = p.c[0] + p.c[1] + p.c[2] + p.c[3] + p.c[4];
      if (end >= length_) return p.t_start + p.dt;
    }
    return duration_;
  }
  // The first piece whose end distance reaches s, then bisection on its monotone polynomial.
  for (const Piece& p : pieces_) {
    const auto& c = p.c;
    const double end = c[0] + c[1] + c[2] + c[3] + c[4];
    if (end < s) continue;
    double a = 0.0, b = 1.0;
    for (int it = 0; it < 60 && b - a > 1e-16; ++it) {
      const double m = 0.5 * (a + b);
      const double v = (((c[4] * m + c[3]) * m + c[2]) * m + c[1]) * m + c[0];
      (v < s ? a : b) = m;
    }
    return p.t_start + 0.5 * (a + b) * p.dt;
  }
  return duration_;
}

}  // namespace flightpath

// Timelines: constant speed with smoothstep easing ramps, time-optimal trapezoids under limits,
// and monotone cubic Hermite interpolation through keyframe times.
#include "flightpath/build/timeline_build.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "detail/number_format.hpp"

namespace flightpath {

namespace {

using Piece = Timeline::Piece;

// Ramp up from rest to v over T seconds with a smoothstep speed v·(3τ² - 2τ³): acceleration is
// continuous and zero at both ends, peaking at 1.5·v/T; the ramp covers v·T/2.
Piece ramp_up(double t0, double s0, double v, double T) {
  return {t0, T, {s0, 0.0, 0.0, v * T, -0.5 * v * T}};
}
// The mirror image: from v down to rest.
Piece ramp_down(double t0, double s0, double v, double T) {
  return {t0, T, {s0, v * T, 0.0, -v * T, 0.5 * v * T}};
}
Piece cruise(double t0, double s0, double v, double T) { return {t0, T, {s0, v * T, 0, 0, 0}}; }
// Constant acceleration a from speed v0 over T.
Piece accelerate(double t0, double s0, double v0, double a, double T) {
  return {t0, T, {s0, v0 * T, 0.5 * a * T * T, 0, 0}};
}

Error timing_error(Location where, const std::string& what) {
  return Error::at(ErrorCode::kInvalidInput, std::move(where), what);
}

// Peak |speed| and |acceleration| of a cubic Hermite piece s(τ) (exactly: the speed is a
// quadratic in τ, the acceleration linear).
void cubic_extremes(const Piece& p, double* vmax, double* amax) {
  const auto& c = p.c;
  const auto v = [&](double x) { return (3 * c[3] * x * x + 2 * c[2] * x + c[1]) / p.dt; };
  double best = std::max(std::abs(v(0)), std::abs(v(1)));
  if (c[3] != 0.0) {
    const double x = -c[2] / (3 * c[3]);
    if (x > 0 && x < 1) best = std::max(best, std::abs(v(x)));
  }
  *vmax = best;
  const auto a = [&](double x) { return (6 * c[3] * x + 2 * c[2]) / (p.dt * p.dt); };
  *amax = std::max(std::abs(a(0)), std::abs(a(1)));
}

}  // namespace

Result<Timeline> build_timeline(double L, const std::vector<double>& S,
                                const std::vector<double>& T, const TimingOptions& o) {
  const double kSlack = 1e-9;  // Relative slack on limits, for rounding.
  if (!T.empty()) {
    // Keyframe times: monotone cubic Hermite of s over t (Steffen 1990). Slopes are limited so
    // that each piece stays within its two keys' distances: no backing up, no overshoot.
    const size_t n = T.size();
    if (S.size() != n || n < 2)
      return timing_error(Location::option("keyframes"),
                          "keyframe times need at least 2 keys with distances");
    std::vector<double> h(n - 1), d(n - 1), m(n);
    for (size_t i = 0; i + 1 < n; ++i) {
      h[i] = T[i + 1] - T[i];
      d[i] = (S[i + 1] - S[i]) / h[i];
    }
    for (size_t i = 1; i + 1 < n; ++i) {
      const double p = (d[i - 1] * h[i] + d[i] * h[i - 1]) / (h[i - 1] + h[i]);
      const double sign_sum = (d[i - 1] > 0 ? 1.0 : 0.0) + (d[i] > 0 ? 1.0 : 0.0);
      m[i] = sign_sum * std::min({d[i - 1], d[i], 0.5 * p});
    }
    // Ends start and stop at rest when easing is asked for, otherwise the one-sided slope.
    const bool ease_in =
        o.ease == TimingOptions::Ease::kIn || o.ease == TimingOptions::Ease::kInOut;
    const bool ease_out =
        o.ease == TimingOptions::Ease::kOut || o.ease == TimingOptions::Ease::kInOut;
    m[0] = ease_in ? 0.0 : d[0];
    m[n - 1] = ease_out ? 0.0 : d[n - 2];
    std::vector<Piece> pieces;
    for (size_t i = 0; i + 1 < n; ++i) {
      const double dt = h[i], ds = S[i + 1] - S[i];
      const double m0 = m[i] * dt, m1 = m[i + 1] * dt;
      Piece p{T[i], dt, {S[i], m0, 3 * ds - 2 * m0 - m1, m0 + m1 - 2 * ds, 0}};
      double vmax, amax;
      cubic_extremes(p, &vmax, &amax);
      const Location at = Location::key(static_cast<int>(i + 1), "time");
      if (o.max_speed && vmax > *o.max_speed * (1 + kSlack))
        return timing_error(at, "reaching this key at " + format_number(T[i + 1]) +
                                    " s needs a speed of " + format_number(vmax) +
                                    ", above max_speed " + format_number(*o.max_speed));
      if (o.max_accel && amax > *o.max_accel * (1 + kSlack))
        return timing_error(at, "reaching this key at " + format_number(T[i + 1]) +
                                    " s needs an acceleration of " + format_number(amax) +
                                    ", above max_accel " + format_number(*o.max_accel));
      pieces.push_back(p);
    }
    return Timeline(std::move(pieces));
  }

  // A point path: it stays put for the duration (1 s when only a speed is given).
  if (!(L > 0.0)) return Timeline({cruise(0.0, 0.0, 0.0, o.duration.value_or(1.0))});
  const bool ease_in = o.ease == TimingOptions::Ease::kIn || o.ease == TimingOptions::Ease::kInOut;
  const bool ease_out =
      o.ease == TimingOptions::Ease::kOut || o.ease == TimingOptions::Ease::kInOut;
  const int ramps = static_cast<int>(ease_in) + static_cast<int>(ease_out);

  if (!o.speed && !o.duration) {
    if (!o.max_speed)
      return timing_error(Location::option("timing"),
                          "expected \"speed\", \"duration\" or \"max_speed\"");
    if (o.max_accel && ramps == 0) {
      // The fastest motion within the limits: accelerate at max_accel to max_speed, cruise,
      // decelerate (a trapezoid; a triangle when the path is too short to reach max_speed).
      const double a = *o.max_accel;
      double vp = *o.max_speed, ta = vp / a;
      if (a * ta * ta > L) {
        ta = std::sqrt(L / a);
        vp = a * ta;
      }
      const double sa = 0.5 * a * ta * ta, tc = (L - 2 * sa) / vp;
      std::vector<Piece> p = {accelerate(0, 0, 0, a, ta)};
      if (tc > 0) p.push_back(cruise(ta, sa, vp, tc));
      p.push_back(accelerate(ta + std::max(tc, 0.0), L - sa, vp, -a, ta));
      return Timeline(std::move(p));
    }
  }

  // Cruise speed v and ramp length R (seconds).
  double v = 0.0, R = 0.0, D = 0.0;
  if (o.duration) {
    D = *o.duration;
    R = ramps ? o.ease_time.value_or(o.ease_fraction * D) : 0.0;
    if (ramps && R * ramps > D)
      return timing_error(Location::option("timing.ease_time"),
                          "the easing ramps (" + format_number(R * ramps) +
                              " s) are longer than the duration " + format_number(D));
    v = L / (D - 0.5 * R * ramps);
  } else {
    v = o.speed ? *o.speed : *o.max_speed;
    // With max_accel, the shortest smoothstep ramp within it: peak 1.5·v/R = max_accel.
    R = ramps ? o.ease_time.value_or(o.max_accel ? 1.5 * v / *o.max_accel : 0.0) : 0.0;
    if (ramps && !(R > 0.0)) R = 0.5 * L / v;  // Default: a ramp as long as half the cruise.
    if (0.5 * v * R * ramps > L) {  // Too short to reach v: shorter ramps, same peak speed.
      R = L / (0.5 * v * ramps);
    }
    D = L / v + 0.5 * R * ramps;
  }
  if (o.max_speed && v > *o.max_speed * (1 + kSlack))
    return timing_error(Location::option(o.duration ? "timing.duration" : "timing.speed"),
                        "needs a speed of " + format_number(v) + ", above max_speed " +
                            format_number(*o.max_speed));
  if (o.max_accel && ramps && 1.5 * v / R > *o.max_accel * (1 + kSlack))
    return timing_error(Location::option(o.duration ? "timing.duration" : "timing.ease_time"),
                        "the easing needs an acceleration of " + format_number(1.5 * v / R) +
                            ", above max_accel " + format_number(*o.max_accel));
  std::vector<Piece> p;
  double t = 0.0, s = 0.0;
  if (ease_in) {
    p.push_back(ramp_up(0.0, 0.0, v, R));
    t = R;
    s = 0.5 * v * R;
  }
  const double cruise_time = D - t - (ease_out ? R : 0.0);
  if (cruise_time > 0.0) {
    p.push_back(cruise(t, s, v, cruise_time));
    t += cruise_time;
    s += v * cruise_time;
  }
  if (ease_out) p.push_back(ramp_down(t, s, v, R));
  if (p.empty()) p.push_back(cruise(0.0, 0.0, L / D, D));
  return Timeline(std::move(p));
}

}  // namespace flightpath

// Timelines: constant speed between ramps (smoothstep easing ramps, or constant-acceleration
// ramps under max_accel), the fastest motion within limits, and monotone cubic Hermite
// interpolation through keyframe times with easing ramps inside the end key intervals.
#include "flightpath/build/timeline_build.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "detail/number_format.hpp"

namespace flightpath {

namespace {

using Piece = Timeline::Piece;
using Coeffs = std::array<double, 5>;

constexpr double kSlack = 1e-9;  // Relative slack on limits and fits, for rounding.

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

// x rounded up to 4 significant digits, for "needs at least" figures a user can type back.
std::string format_up(double x) {
  if (!(x > 0.0) || !std::isfinite(x)) return format_number(x);
  const double unit = std::pow(10.0, std::floor(std::log10(x)) - 3);
  std::string s;
  append_number(s, std::ceil(x / unit * (1 - 1e-12)) * unit, 4);
  return s;
}

// The exact extremes of a piece of degree ≤ 4 over τ ∈ [0, 1]: the speed is a cubic in τ (its
// extremes at the ends and at the roots of the quadratic acceleration), the acceleration a
// quadratic (extremes at the ends and its vertex).
struct Extremes {
  double min_speed, max_speed, max_abs_accel;
};
Extremes piece_extremes(const Piece& p) {
  const Coeffs& c = p.c;
  const auto speed = [&](double x) {
    return (((4 * c[4] * x + 3 * c[3]) * x + 2 * c[2]) * x + c[1]) / p.dt;
  };
  const auto accel = [&](double x) {
    return ((12 * c[4] * x + 6 * c[3]) * x + 2 * c[2]) / (p.dt * p.dt);
  };
  double xs[4] = {0.0, 1.0, -1.0, -1.0};
  // Roots of 12 c4 x² + 6 c3 x + 2 c2 (numerically stable form).
  const double qa = 12 * c[4], qb = 6 * c[3], qc = 2 * c[2];
  if (qa == 0.0) {
    if (qb != 0.0) xs[2] = -qc / qb;
  } else {
    const double disc = qb * qb - 4 * qa * qc;
    if (disc >= 0.0) {
      const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
      if (q != 0.0) {
        xs[2] = q / qa;
        xs[3] = qc / q;
      } else {
        xs[2] = 0.0;
      }
    }
  }
  Extremes e{1e300, -1e300, 0.0};
  for (double x : xs) {
    if (!(x >= 0.0 && x <= 1.0)) continue;
    e.min_speed = std::min(e.min_speed, speed(x));
    e.max_speed = std::max(e.max_speed, speed(x));
  }
  e.max_abs_accel = std::max(std::abs(accel(0.0)), std::abs(accel(1.0)));
  if (c[4] != 0.0) {
    const double x = -c[3] / (4 * c[4]);
    if (x > 0.0 && x < 1.0) e.max_abs_accel = std::max(e.max_abs_accel, std::abs(accel(x)));
  }
  return e;
}

// ---- Without keyframe times: [start ramp] cruise at v [end ramp]. ----

// How one end of the motion meets rest: not at all (it starts or stops at the cruise speed), by
// a smoothstep ramp of R seconds (easing), or by a constant-acceleration ramp at max_accel
// (max_accel without easing: a motion that starts or stops at rest within the limit).
enum class Ramp { kNone, kSmooth, kLinear };

struct Profile {
  double v = 0.0, R = 0.0;  // Cruise speed; smooth ramp seconds.
};

double ramp_time(Ramp r, double v, double R, double A) {
  return r == Ramp::kSmooth ? R : r == Ramp::kLinear ? v / A : 0.0;
}
double ramp_distance(Ramp r, double v, double R, double A) {
  return r == Ramp::kSmooth ? 0.5 * v * R : r == Ramp::kLinear ? 0.5 * v * v / A : 0.0;
}

std::vector<Piece> profile_pieces(double L, const Profile& p, Ramp start, Ramp end, double A) {
  std::vector<Piece> out;
  const double d_start = ramp_distance(start, p.v, p.R, A), d_end = ramp_distance(end, p.v, p.R, A);
  double t = 0.0;
  if (start == Ramp::kSmooth) out.push_back(ramp_up(0.0, 0.0, p.v, p.R));
  if (start == Ramp::kLinear) out.push_back(accelerate(0.0, 0.0, 0.0, A, p.v / A));
  t += ramp_time(start, p.v, p.R, A);
  const double cruise_distance = L - d_start - d_end;
  if (cruise_distance > 0.0) {
    out.push_back(cruise(t, d_start, p.v, cruise_distance / p.v));
    t += cruise_distance / p.v;
  }
  if (end == Ramp::kSmooth) out.push_back(ramp_down(t, L - d_end, p.v, p.R));
  if (end == Ramp::kLinear) out.push_back(accelerate(t, L - d_end, p.v, -A, p.v / A));
  return out;
}

Result<Timeline> profile_timeline(double L, const TimingOptions& o) {
  const bool ease_in = o.ease == TimingOptions::Ease::kIn || o.ease == TimingOptions::Ease::kInOut;
  const bool ease_out =
      o.ease == TimingOptions::Ease::kOut || o.ease == TimingOptions::Ease::kInOut;
  const bool limited = o.max_accel.has_value();
  const double A = o.max_accel.value_or(0.0);
  const Ramp start = ease_in ? Ramp::kSmooth : limited ? Ramp::kLinear : Ramp::kNone;
  const Ramp end = ease_out ? Ramp::kSmooth : limited ? Ramp::kLinear : Ramp::kNone;
  const int ks = int(start == Ramp::kSmooth) + int(end == Ramp::kSmooth);
  const int kl = int(start == Ramp::kLinear) + int(end == Ramp::kLinear);
  const auto above = [](double x, const std::optional<double>& limit) {
    return limit && x > *limit * (1 + kSlack);
  };
  Profile p;

  if (o.duration) {
    // Cruise speed for a duration D: the ramps take ks·R + kl·v/A seconds and cover
    // ks·v·R/2 + kl·v²/(2A), so L = v·(D − ks·R/2) − kl·v²/(2A); the smaller root is the
    // motion with the least peak speed.
    enum Fail { kOk, kRampsTooLong, kAccel, kSpeed };
    const auto fit = [&](double D, Profile* f) {
      f->R = ks ? o.ease_time.value_or(o.ease_fraction * D) : 0.0;
      if (ks * f->R > D * (1 + kSlack)) return kRampsTooLong;
      const double B = D - 0.5 * ks * f->R;
      const double disc = B * B - (kl ? 2.0 * kl * L / A : 0.0);
      if (disc < 0.0 || !(B > 0.0)) return kAccel;
      f->v = 2.0 * L / (B + std::sqrt(disc));
      if (D - ks * f->R - (kl ? kl * f->v / A : 0.0) < -kSlack * D) return kAccel;
      if (limited && ks && 1.5 * f->v / f->R > A * (1 + kSlack)) return kAccel;
      if (above(f->v, o.max_speed)) return kSpeed;
      return kOk;
    };
    const double D = *o.duration;
    const Fail fail = fit(D, &p);
    if (fail != kOk) {
      if (fail == kRampsTooLong && o.ease_time)
        return timing_error(Location::option("timing.ease_time"),
                            "the easing ramps (" + format_number(ks * p.R) +
                                " s) are longer than the duration " + format_number(D));
      // The shortest duration that fits (every constraint eases as D grows): doubling, then
      // bisection.
      Profile scratch;
      double lo = D, hi = D;
      for (int k = 0; k < 200 && fit(hi, &scratch) != kOk; ++k) lo = hi, hi *= 2.0;
      for (int k = 0; k < 200 && hi - lo > 1e-12 * hi; ++k) {
        const double mid = 0.5 * (lo + hi);
        (fit(mid, &scratch) == kOk ? hi : lo) = mid;
      }
      const std::string shortest =
          fit(hi, &scratch) == kOk
              ? "; the shortest motion within the limits takes " + format_up(hi) + " s"
              : "";
      if (fail == kSpeed)
        return timing_error(Location::option("timing.duration"),
                            "needs a speed of " + format_number(p.v) + ", above max_speed " +
                                format_number(*o.max_speed) + shortest);
      return timing_error(Location::option("timing.duration"),
                          format_number(D) + " s is too short to " +
                              (ks ? std::string("ease") : std::string("start and stop at rest")) +
                              " within max_accel " + format_number(A) + " over a length of " +
                              format_number(L) + shortest);
    }
    return Timeline(profile_pieces(L, p, start, end, A));
  }

  if (o.speed) {
    p.v = *o.speed;
    if (above(p.v, o.max_speed))
      return timing_error(Location::option("timing.speed"),
                          "needs a speed of " + format_number(p.v) + ", above max_speed " +
                              format_number(*o.max_speed));
    // Default ramp: with max_accel the shortest smoothstep within it (peak 1.5·v/R = A), else
    // one as long as half the cruise.
    p.R = ks ? o.ease_time.value_or(limited ? 1.5 * p.v / A : 0.5 * L / p.v) : 0.0;
    const double ramps = ramp_distance(start, p.v, p.R, A) + ramp_distance(end, p.v, p.R, A);
    if (ramps > L * (1 + kSlack)) {
      if (!o.ease_time && !limited) {
        p.R = L / (0.5 * p.v * ks);  // Default ramps shrink to fit; no limit is involved.
      } else {
        return timing_error(
            Location::option(limited ? "timing.speed" : "timing.ease_time"),
            "reaching " + format_number(p.v) + " from rest and stopping again" +
                (o.ease_time ? " with " + format_number(p.R) + " s ramps" : std::string()) +
                (limited ? " within max_accel " + format_number(A) : std::string()) +
                " takes a length of " + format_number(ramps) + ", more than the path's " +
                format_number(L));
      }
    }
    if (limited && ks && 1.5 * p.v / p.R > A * (1 + kSlack))
      return timing_error(Location::option("timing.ease_time"),
                          "the easing needs an acceleration of " + format_number(1.5 * p.v / p.R) +
                              ", above max_accel " + format_number(A));
    return Timeline(profile_pieces(L, p, start, end, A));
  }

  if (!o.max_speed)
    return timing_error(Location::option("timing"),
                        "expected \"speed\", \"duration\" or \"max_speed\"");
  // Limits alone: the fastest motion within them. The peak speed is max_speed unless the
  // ramps that reach it (within max_accel) do not fit in the path; then the largest speed whose
  // ramps fit.
  p.v = *o.max_speed;
  if (limited) {
    if (ks && o.ease_time) {
      p.R = *o.ease_time;
      p.v = std::min(p.v, A * p.R / 1.5);
      // ks·R/2·v + kl/(2A)·v² = L, positive root.
      const double b = 0.5 * ks * p.R, a = 0.5 * kl / A;
      if (b * p.v + a * p.v * p.v > L) p.v = 2.0 * L / (b + std::sqrt(b * b + 4.0 * a * L));
    } else {
      // Ramps at their shortest within A: smooth 1.5·v/A s covering 0.75·v²/A, linear v/A s
      // covering v²/(2A).
      const double per_v2 = (0.75 * ks + 0.5 * kl) / A;
      if (per_v2 * p.v * p.v > L) p.v = std::sqrt(L / per_v2);
      p.R = 1.5 * p.v / A;
    }
  } else if (ks) {
    p.R = o.ease_time.value_or(0.5 * L / p.v);
    if (0.5 * ks * p.v * p.R > L) p.v = L / (0.5 * ks * p.R);
  }
  return Timeline(profile_pieces(L, p, start, end, A));
}

// ---- With keyframe times. ----

// p(1 − τ) for a polynomial p(τ) of degree ≤ 4 (binomial expansion).
Coeffs reversed(const Coeffs& c) {
  static constexpr double kBinomial[5][5] = {
      {1, 0, 0, 0, 0}, {1, 1, 0, 0, 0}, {1, 2, 1, 0, 0}, {1, 3, 3, 1, 0}, {1, 4, 6, 4, 1}};
  Coeffs r{};
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j <= k; ++j) r[j] += c[k] * kBinomial[k][j] * ((j % 2) ? -1.0 : 1.0);
  return r;
}

// From rest (zero speed and acceleration) at s0 to distance s1 and speed v1 in T seconds: the
// quartic s0 + c3 τ³ + c4 τ⁴ with c3 + c4 = s1 − s0, 3 c3 + 4 c4 = v1·T.
Piece from_rest(double t0, double T, double s0, double s1, double v1) {
  const double d = s1 - s0, m = v1 * T;
  return {t0, T, {s0, 0.0, 0.0, 4 * d - m, m - 3 * d}};
}
// Its mirror: from (s0, v0) to rest at s1.
Piece to_rest(double t0, double T, double s0, double v0, double s1) {
  const Piece mirror = from_rest(0.0, T, 0.0, s1 - s0, v0);
  Coeffs c = reversed(mirror.c);
  for (double& x : c) x = -x;
  c[0] += s1;
  return {t0, T, c};
}
// The cubic Hermite piece from (s0, m0) to (s1, m1), slopes in units per second.
Piece hermite(double t0, double T, double s0, double m0, double s1, double m1) {
  const double d = s1 - s0, a = m0 * T, b = m1 * T;
  return {t0, T, {s0, a, 3 * d - 2 * a - b, a + b - 2 * d, 0}};
}

// One end of a key interval: either a key passed at a given speed (units per second), or an
// easing ramp of `ramp` seconds from or to rest (zero speed and acceleration at the key).
struct IntervalEnd {
  bool eased = false;
  double ramp = 0.0, slope = 0.0;
};

// The key interval [t0, t0 + h] from s0 to s1 with easing at one or both ends. Each ramp is a
// quartic from rest (speed and acceleration zero at the key); between a ramp and the other end
// a cubic Hermite piece. The distance and speed where the pieces meet are free; they are chosen
// to minimize the acceleration energy ∫ s''² dt over the interval (a linear least-squares
// problem: every piece is affine in the unknowns), so a ramp that takes part of the interval
// spreads the time it loses over the rest of it rather than catching up inside the ramp.
std::vector<Piece> eased_interval(double t0, double h, double s0, double s1, IntervalEnd a,
                                  IntervalEnd b) {
  const bool meet = a.eased && b.eased && a.ramp + b.ramp >= h * (1 - 1e-9);
  const bool whole_a = a.eased && !b.eased && a.ramp >= h * (1 - 1e-9);
  const bool whole_b = b.eased && !a.eased && b.ramp >= h * (1 - 1e-9);
  if (whole_a) return {from_rest(t0, h, s0, s1, b.slope)};
  if (whole_b) return {to_rest(t0, h, s0, a.slope, s1)};
  const double ra = meet ? a.ramp * h / (a.ramp + b.ramp) : a.ramp;
  const double rb = meet ? h - ra : b.ramp;
  // Unknowns: (distance, speed) where ramp A ends, then where ramp B starts (one pair when they
  // meet).
  const int unknowns = meet ? 2 : 2 * (int(a.eased) + int(b.eased));
  const auto build = [&](const Eigen::Vector4d& x) {
    std::vector<Piece> out;
    double t = t0, s = s0, v = a.slope;
    int k = 0;
    if (a.eased) {
      out.push_back(from_rest(t, ra, s0, x[k], x[k + 1]));
      t += ra, s = x[k], v = x[k + 1];
      if (!meet) k += 2;
    }
    if (b.eased) {
      if (!meet) {
        const double tb = t0 + h - rb;
        out.push_back(hermite(t, tb - t, s, v, x[k], x[k + 1]));
        t = tb, s = x[k], v = x[k + 1];
      }
      out.push_back(to_rest(t, t0 + h - t, s, v, s1));
    } else {
      out.push_back(hermite(t, t0 + h - t, s, v, s1, b.slope));
    }
    return out;
  };
  // Residuals sqrt(w_j·dt)·s''(t_j) at 3 Gauss–Legendre points a piece (exact: s''² has degree
  // ≤ 4 in τ), affine in x: r(x) = r0 + J x.
  const auto residuals = [&](const Eigen::Vector4d& x) {
    static constexpr double kNode[3] = {0.1127016653792583, 0.5, 0.8872983346207417};
    static constexpr double kWeight[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
    const std::vector<Piece> pieces = build(x);
    Eigen::VectorXd r(3 * pieces.size());
    for (size_t i = 0; i < pieces.size(); ++i) {
      const Coeffs& c = pieces[i].c;
      const double dt = pieces[i].dt;
      for (int j = 0; j < 3; ++j) {
        const double x2 =
            (2 * c[2] + 6 * c[3] * kNode[j] + 12 * c[4] * kNode[j] * kNode[j]) / (dt * dt);
        r[static_cast<Eigen::Index>(3 * i + j)] = std::sqrt(kWeight[j] * dt) * x2;
      }
    }
    return r;
  };
  // A starting guess at the constant average speed keeps the affine parts well scaled.
  const double avg = (s1 - s0) / h;
  Eigen::Vector4d x0 = Eigen::Vector4d::Zero();
  if (a.eased) x0.head<2>() << s0 + avg * ra, avg;
  if (b.eased && !meet) x0.segment<2>(a.eased ? 2 : 0) << s1 - avg * rb, avg;
  const Eigen::VectorXd r0 = residuals(x0);
  Eigen::MatrixXd J(r0.size(), unknowns);
  for (int j = 0; j < unknowns; ++j) {
    Eigen::Vector4d e = x0;
    // The map is affine, so any step gives J exactly (up to rounding): one at the problem's scale.
    const double ds = std::max({std::abs(s1 - s0), 1e-9 * (std::abs(s0) + std::abs(s1)), 1e-200});
    const double step = j % 2 == 0 ? ds : ds / h;
    e[j] += step;
    J.col(j) = (residuals(e) - r0) / step;
  }
  Eigen::Vector4d x = x0;
  x.head(unknowns) += J.colPivHouseholderQr().solve(-r0);
  return build(x);
}

Result<Timeline> keyed_timeline(const std::vector<double>& S, const std::vector<double>& T,
                                const TimingOptions& o) {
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
  const bool ease_in = o.ease == TimingOptions::Ease::kIn || o.ease == TimingOptions::Ease::kInOut;
  const bool ease_out =
      o.ease == TimingOptions::Ease::kOut || o.ease == TimingOptions::Ease::kInOut;
  // An end that is not eased starts (stops) at rest under max_accel, else at the one-sided slope.
  m[0] = o.max_accel ? 0.0 : d[0];
  m[n - 1] = o.max_accel ? 0.0 : d[n - 2];
  // Ramps lie inside the end key intervals: ease_time seconds, or ease_fraction of that interval
  // (the keys fix the motion between them).
  const auto ramp = [&](size_t interval) {
    return o.ease_time.value_or(o.ease_fraction * h[interval]);
  };
  const double r_in = ease_in ? ramp(0) : 0.0, r_out = ease_out ? ramp(n - 2) : 0.0;
  if (ease_in && ease_out && n == 2 && r_in + r_out > h[0] * (1 + kSlack))
    return timing_error(Location::option("timing.ease_time"),
                        "the easing ramps (2 × " + format_number(r_in) +
                            " s) do not fit between the two keys (" + format_number(h[0]) + " s)");
  if (ease_in && r_in > h[0] * (1 + kSlack))
    return timing_error(Location::option("timing.ease_time"),
                        "an easing ramp of " + format_number(r_in) +
                            " s does not fit before key 1 (" + format_number(h[0]) +
                            " s after key 0)");
  if (ease_out && r_out > h[n - 2] * (1 + kSlack))
    return timing_error(Location::option("timing.ease_time"),
                        "an easing ramp of " + format_number(r_out) + " s does not fit after key " +
                            std::to_string(n - 2) + " (" + format_number(h[n - 2]) +
                            " s before the last key)");
  std::vector<Piece> pieces;
  for (size_t i = 0; i + 1 < n; ++i) {
    const double t0 = T[i];  // Absolute: the timeline starts at the first key's time.
    IntervalEnd a{i == 0 && ease_in, r_in, m[i]};
    IntervalEnd b{i + 2 == n && ease_out, r_out, m[i + 1]};
    const size_t first = pieces.size();
    if (a.eased || b.eased) {
      for (const Piece& p : eased_interval(t0, h[i], S[i], S[i + 1], a, b)) pieces.push_back(p);
    } else {
      pieces.push_back(hermite(t0, h[i], S[i], m[i], S[i + 1], m[i + 1]));
    }
    const Location at = Location::key(static_cast<int>(i + 1), "time");
    const double scale = std::max(std::abs(d[i]), 1e-300);
    for (size_t k = first; k < pieces.size(); ++k) {
      const Extremes e = piece_extremes(pieces[k]);
      if (e.min_speed < -kSlack * scale)
        return timing_error(Location::option("timing.ease_time"),
                            "the easing ramp would run backwards between key " + std::to_string(i) +
                                " and key " + std::to_string(i + 1) + "; try another ease_time");
      if (o.max_speed && e.max_speed > *o.max_speed * (1 + kSlack))
        return timing_error(at, "reaching this key at " + format_number(T[i + 1]) +
                                    " s needs a speed of " + format_number(e.max_speed) +
                                    ", above max_speed " + format_number(*o.max_speed));
      if (o.max_accel && e.max_abs_accel > *o.max_accel * (1 + kSlack))
        return timing_error(at, "reaching this key at " + format_number(T[i + 1]) +
                                    " s needs an acceleration of " +
                                    format_number(e.max_abs_accel) + ", above max_accel " +
                                    format_number(*o.max_accel));
    }
  }
  return Timeline(std::move(pieces));
}

}  // namespace

Result<Timeline> build_timeline(double L, const std::vector<double>& S,
                                const std::vector<double>& T, const TimingOptions& o) {
  if (!T.empty()) return keyed_timeline(S, T, o);
  // A point path: it stays put for the duration (1 s when only a speed is given).
  if (!(L > 0.0)) return Timeline({cruise(0.0, 0.0, 0.0, o.duration.value_or(1.0))});
  Result<Timeline> tl = profile_timeline(L, o);
  if (!tl) return tl;
  // Every limit holds on the exact pieces (the constructions above are built to; this guards
  // them against rounding at the boundary of what fits).
  for (const Piece& p : tl.value().pieces()) {
    const Extremes e = piece_extremes(p);
    const double v_scale = std::max(e.max_speed, 1e-300);
    if (e.min_speed < -kSlack * v_scale ||
        (o.max_speed && e.max_speed > *o.max_speed * (1 + 1e-6)) ||
        (o.max_accel && e.max_abs_accel > *o.max_accel * (1 + 1e-6)))
      return Error::at(ErrorCode::kInternal, Location::option("timing"),
                       "the timeline breaks a limit it was built to hold; please report it");
  }
  return tl;
}

}  // namespace flightpath

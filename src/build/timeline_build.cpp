// Timelines: constant speed between ramps (smoothstep easing ramps, or constant-acceleration
// ramps under max_accel), the fastest motion within limits, and monotone cubic Hermite
// interpolation through keyframe times with easing ramps inside the end key intervals.
#include "flightpath/build/timeline_build.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>
#include <tuple>

#include "build/fastest_timing.hpp"
#include "build/jerk_limited_speeds.hpp"
#include "build/timing_limits.hpp"
#include "detail/number_format.hpp"
#include "detail/numerics.hpp"
#include "runtime/path_lines.hpp"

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

// The exact extremes of a piece of degree ≤ 4 over τ ∈ [x0, x1] ⊆ [0, 1]: the speed is a cubic
// in τ (its extremes at the ends and at the roots of the quadratic acceleration), the
// acceleration a quadratic (extremes at the ends and its vertex), the jerk linear (the ends).
struct Extremes {
  double min_speed, max_speed, max_abs_accel, max_abs_jerk;
};
Extremes piece_extremes(const Piece& p, double x0 = 0.0, double x1 = 1.0) {
  const Coeffs& c = p.c;
  const auto speed = [&](double x) {
    return (((4 * c[4] * x + 3 * c[3]) * x + 2 * c[2]) * x + c[1]) / p.dt;
  };
  const auto accel = [&](double x) {
    return ((12 * c[4] * x + 6 * c[3]) * x + 2 * c[2]) / (p.dt * p.dt);
  };
  const auto jerk = [&](double x) { return (24 * c[4] * x + 6 * c[3]) / (p.dt * p.dt * p.dt); };
  double xs[4] = {x0, x1, -1.0, -1.0};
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
  Extremes e{1e300, -1e300, 0.0, 0.0};
  for (double x : xs) {
    if (!(x >= x0 && x <= x1)) continue;
    e.min_speed = std::min(e.min_speed, speed(x));
    e.max_speed = std::max(e.max_speed, speed(x));
  }
  e.max_abs_accel = std::max(std::abs(accel(x0)), std::abs(accel(x1)));
  if (c[4] != 0.0) {
    const double x = -c[3] / (4 * c[4]);
    if (x > x0 && x < x1) e.max_abs_accel = std::max(e.max_abs_accel, std::abs(accel(x)));
  }
  e.max_abs_jerk = std::max(std::abs(jerk(x0)), std::abs(jerk(x1)));
  return e;
}

// ---- Without keyframe times: [start ramp] cruise at v [end ramp]. ----

// How one end of the motion meets rest: not at all (it starts or stops at the cruise speed), by
// a smoothstep ramp of R seconds (easing), or at rest within max_accel A and max_jerk J (either
// may be infinite): a constant-acceleration ramp, or under a jerk limit the S-curve of
// constant-jerk phases (Biagiotti & Melchiorri, Trajectory Planning for Automatic Machines and
// Robots, 2008, §3.4).
enum class Ramp { kNone, kSmooth, kRest };

struct Limits {
  double A = std::numeric_limits<double>::infinity(), J = std::numeric_limits<double>::infinity();
};

struct Profile {
  double v = 0.0, R = 0.0;  // Cruise speed; smooth ramp seconds.
};

// The S-curve from rest to v (or back): phases of jerk +J (Tj), acceleration A (Tc), jerk -J
// (Tj); A is reached only when v ≥ A²/J, else the peak acceleration is sqrt(v·J).
struct SCurve {
  double Tj = 0.0, Tc = 0.0;
  double total() const { return 2 * Tj + Tc; }
};
SCurve s_curve(double v, const Limits& l) {
  if (!std::isfinite(l.J)) return {0.0, v / l.A};
  if (std::isfinite(l.A) && v * l.J >= l.A * l.A) return {l.A / l.J, v / l.A - l.A / l.J};
  return {std::sqrt(v / l.J), 0.0};
}

double ramp_time(Ramp r, double v, double R, const Limits& l) {
  return r == Ramp::kSmooth ? R : r == Ramp::kRest ? s_curve(v, l).total() : 0.0;
}
// Both ramps are odd about their middle speed v/2: they cover v·T/2.
double ramp_distance(Ramp r, double v, double R, const Limits& l) {
  return 0.5 * v * ramp_time(r, v, R, l);
}

// A phase of constant jerk j from (s0, v0, a0), T seconds.
Piece phase(double t0, double s0, double v0, double a0, double j, double T) {
  return {t0, T, {s0, v0 * T, 0.5 * a0 * T * T, j * T * T * T / 6.0, 0.0}};
}

// The S-curve from rest to v (up) or from v to rest, starting at (t, s); appends its phases.
void append_s_curve(std::vector<Piece>* out, double t, double s, double v, bool up,
                    const Limits& l) {
  const SCurve c = s_curve(v, l);
  const double sign = up ? 1.0 : -1.0;
  double speed = up ? 0.0 : v, accel = 0.0;
  const double jerk = std::isfinite(l.J) ? l.J : 0.0;
  const double peak = c.Tj > 0.0 ? jerk * c.Tj : l.A;
  for (const auto& [j, T] :
       {std::pair{sign * jerk, c.Tj}, std::pair{0.0, c.Tc}, std::pair{-sign * jerk, c.Tj}}) {
    if (!(T > 0.0)) continue;
    const double a0 = j == 0.0 ? sign * peak : accel;
    out->push_back(phase(t, s, speed, a0, j, T));
    s += speed * T + 0.5 * a0 * T * T + j * T * T * T / 6.0;
    speed += a0 * T + 0.5 * j * T * T;
    accel = a0 + j * T;
    t += T;
  }
}

std::vector<Piece> profile_pieces(double L, const Profile& p, Ramp start, Ramp end,
                                  const Limits& l) {
  std::vector<Piece> out;
  const double d_start = ramp_distance(start, p.v, p.R, l), d_end = ramp_distance(end, p.v, p.R, l);
  double t = 0.0;
  if (start == Ramp::kSmooth) out.push_back(ramp_up(0.0, 0.0, p.v, p.R));
  if (start == Ramp::kRest) append_s_curve(&out, 0.0, 0.0, p.v, true, l);
  t += ramp_time(start, p.v, p.R, l);
  const double cruise_distance = L - d_start - d_end;
  if (cruise_distance > 0.0) {
    out.push_back(cruise(t, d_start, p.v, cruise_distance / p.v));
    t += cruise_distance / p.v;
  }
  if (end == Ramp::kSmooth) out.push_back(ramp_down(t, L - d_end, p.v, p.R));
  if (end == Ramp::kRest) append_s_curve(&out, t, L - d_end, p.v, false, l);
  return out;
}

// The largest x in [0, hi] with f(x) ≤ target for an increasing f (bisection to rounding).
template <class F>
double largest_within(F&& f, double target, double hi) {
  if (f(hi) <= target) return hi;
  double lo = 0.0;
  for (int k = 0; k < 200 && hi - lo > 1e-16 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) <= target ? lo : hi) = mid;
  }
  return lo;
}

// The shortest smoothstep ramp to v within the limits: its acceleration peaks at 1.5·v/R, its
// jerk at 6·v/R².
double shortest_smooth_ramp(double v, const Limits& l) {
  return std::max(std::isfinite(l.A) ? 1.5 * v / l.A : 0.0,
                  std::isfinite(l.J) ? std::sqrt(6.0 * v / l.J) : 0.0);
}
bool smooth_within(double v, double R, const Limits& l) {
  return 1.5 * v / R <= l.A * (1 + kSlack) && 6.0 * v / (R * R) <= l.J * (1 + kSlack);
}

std::string limits_text(const TimingOptions& o) {
  std::string out;
  if (o.max_accel) out += "max_accel " + format_number(*o.max_accel);
  if (o.max_jerk)
    out += (out.empty() ? "" : " and ") + std::string("max_jerk ") + format_number(*o.max_jerk);
  return out;
}

Result<Timeline> profile_timeline(double L, const TimingOptions& o) {
  const bool ease_in = o.ease == TimingOptions::Ease::kIn || o.ease == TimingOptions::Ease::kInOut;
  const bool ease_out =
      o.ease == TimingOptions::Ease::kOut || o.ease == TimingOptions::Ease::kInOut;
  const bool limited = o.max_accel.has_value() || o.max_jerk.has_value();
  Limits lim;
  if (o.max_accel) lim.A = *o.max_accel;
  if (o.max_jerk) lim.J = *o.max_jerk;
  const Ramp start = ease_in ? Ramp::kSmooth : limited ? Ramp::kRest : Ramp::kNone;
  const Ramp end = ease_out ? Ramp::kSmooth : limited ? Ramp::kRest : Ramp::kNone;
  const int ks = int(start == Ramp::kSmooth) + int(end == Ramp::kSmooth);
  const int kl = int(start == Ramp::kRest) + int(end == Ramp::kRest);
  const auto above = [](double x, const std::optional<double>& limit) {
    return limit && x > *limit * (1 + kSlack);
  };
  Profile p;

  if (o.duration) {
    // Cruise speed for a duration D: the ramps take ks·R + kl·T_r(v) seconds and cover
    // ks·v·R/2 + kl·v·T_r(v)/2, so L = v·(D − ks·R/2 − kl·T_r(v)/2) = f(v). f is concave (v·T_r
    // is convex), so its smaller root, the motion with the least peak speed, is found by
    // bisection below its maximum.
    enum Fail { kOk, kRampsTooLong, kAccel, kSpeed };
    const auto fit = [&](double D, Profile* f) {
      f->R = ks ? o.ease_time.value_or(o.ease_fraction * D) : 0.0;
      if (ks * f->R > D * (1 + kSlack)) return kRampsTooLong;
      const double B = D - 0.5 * ks * f->R;
      if (!(B > 0.0)) return kAccel;
      if (kl == 0) {
        f->v = L / B;
      } else if (!std::isfinite(lim.J)) {
        const double disc = B * B - 2.0 * kl * L / lim.A;
        if (disc < 0.0) return kAccel;
        f->v = 2.0 * L / (B + std::sqrt(disc));
      } else {
        const auto g = [&](double v) {
          return v * (B - 0.5 * kl * ramp_time(Ramp::kRest, v, 0, lim));
        };
        // The maximum of the concave g: golden-section search on [0, v_hi], v_hi where the
        // ramps alone take B.
        double hi = L / B;
        while (0.5 * kl * ramp_time(Ramp::kRest, hi, 0, lim) < B) hi *= 2.0;
        double a = 0.0, b = hi;
        for (int k = 0; k < 200 && b - a > 1e-15 * hi; ++k) {
          const double m1 = a + 0.381966011250105 * (b - a), m2 = b - 0.381966011250105 * (b - a);
          (g(m1) < g(m2) ? a : b) = g(m1) < g(m2) ? m1 : m2;
        }
        const double top = 0.5 * (a + b);
        if (g(top) < L * (1 - kSlack)) return kAccel;
        f->v = largest_within(g, L, top);
      }
      if (D - ks * f->R - kl * ramp_time(Ramp::kRest, f->v, 0, lim) < -kSlack * D) return kAccel;
      if (limited && ks && !smooth_within(f->v, f->R, lim)) return kAccel;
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
                              " within " + limits_text(o) + " over a length of " +
                              format_number(L) + shortest);
    }
    return Timeline(profile_pieces(L, p, start, end, lim));
  }

  if (o.speed) {
    p.v = *o.speed;
    if (above(p.v, o.max_speed))
      return timing_error(Location::option("timing.speed"),
                          "needs a speed of " + format_number(p.v) + ", above max_speed " +
                              format_number(*o.max_speed));
    // Default ramp: within the limits the shortest smoothstep within them, else one as long as
    // half the cruise.
    p.R = ks ? o.ease_time.value_or(limited ? shortest_smooth_ramp(p.v, lim) : 0.5 * L / p.v) : 0.0;
    const double ramps = ramp_distance(start, p.v, p.R, lim) + ramp_distance(end, p.v, p.R, lim);
    if (ramps > L * (1 + kSlack)) {
      if (!o.ease_time && !limited) {
        p.R = L / (0.5 * p.v * ks);  // Default ramps shrink to fit; no limit is involved.
      } else {
        return timing_error(
            Location::option(limited ? "timing.speed" : "timing.ease_time"),
            "reaching " + format_number(p.v) + " from rest and stopping again" +
                (o.ease_time ? " with " + format_number(p.R) + " s ramps" : std::string()) +
                (limited ? " within " + limits_text(o) : std::string()) + " takes a length of " +
                format_number(ramps) + ", more than the path's " + format_number(L));
      }
    }
    if (limited && ks && !smooth_within(p.v, p.R, lim)) {
      if (1.5 * p.v / p.R > lim.A * (1 + kSlack))
        return timing_error(Location::option("timing.ease_time"),
                            "the easing needs an acceleration of " +
                                format_number(1.5 * p.v / p.R) + ", above max_accel " +
                                format_number(lim.A));
      return timing_error(Location::option("timing.ease_time"),
                          "the easing needs a jerk of " + format_number(6 * p.v / (p.R * p.R)) +
                              ", above max_jerk " + format_number(lim.J));
    }
    return Timeline(profile_pieces(L, p, start, end, lim));
  }

  if (!o.max_speed)
    return timing_error(Location::option("timing"),
                        "expected \"speed\", \"duration\" or \"max_speed\"");
  // Limits alone: the fastest motion within them. The peak speed is max_speed unless the
  // ramps that reach it (within the limits) do not fit in the path; then the largest speed whose
  // ramps fit (the ramps' length grows with the speed).
  p.v = *o.max_speed;
  if (limited) {
    if (ks && o.ease_time) {
      p.R = *o.ease_time;
      if (std::isfinite(lim.A)) p.v = std::min(p.v, lim.A * p.R / 1.5);
      if (std::isfinite(lim.J)) p.v = std::min(p.v, lim.J * p.R * p.R / 6.0);
      const auto length = [&](double v) {
        return ks * 0.5 * v * p.R + kl * ramp_distance(Ramp::kRest, v, 0, lim);
      };
      p.v = largest_within(length, L, p.v);
    } else {
      const auto length = [&](double v) {
        return ks * 0.5 * v * shortest_smooth_ramp(v, lim) +
               kl * ramp_distance(Ramp::kRest, v, 0, lim);
      };
      p.v = largest_within(length, L, p.v);
      p.R = shortest_smooth_ramp(p.v, lim);
    }
  } else if (ks) {
    p.R = o.ease_time.value_or(0.5 * L / p.v);
    if (0.5 * ks * p.v * p.R > L) p.v = L / (0.5 * ks * p.R);
  }
  return Timeline(profile_pieces(L, p, start, end, lim));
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
  for (size_t i = 1; i + 1 < n; ++i) m[i] = detail::steffen_slope(h[i - 1], h[i], d[i - 1], d[i]);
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
  // A speed at rest is judged against the motion's own scale: a ramp's last phase ends at rest
  // to within rounding of the speed it left, not of its own tiny peak.
  double v_scale = 1e-300;
  for (const Piece& p : tl.value().pieces())
    v_scale = std::max(v_scale, piece_extremes(p).max_speed);
  for (const Piece& p : tl.value().pieces()) {
    const Extremes e = piece_extremes(p);
    if (e.min_speed < -kSlack * v_scale ||
        (o.max_speed && e.max_speed > *o.max_speed * (1 + 1e-6)) ||
        (o.max_accel && e.max_abs_accel > *o.max_accel * (1 + 1e-6)) ||
        (o.max_jerk && e.max_abs_jerk > *o.max_jerk * (1 + 1e-6)))
      return Error::at(ErrorCode::kInternal, Location::option("timing"),
                       "the timeline breaks a limit it was built to hold; please report it");
  }
  return tl;
}

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Mode fastest's jerk-limited solve: the most nodes it takes, its iterations, and the parts of
// its window w a run of the solve's grid lasts at most (the steps' limit is then J·K/(K + 2)):
// 4 parts of an eighth of 2·A/J measured best for the cost (a walk of 10³ keys: 2 431 s on
// 167 000 nodes; 8 parts 2 367 s on 306 000; a quarter of 2·A/J in 8 parts 2 793 s on 167 000).
constexpr std::size_t kMaxJerkSolveNodes = 200000;
constexpr int kJerkIterations = 200;
constexpr int kJerkAttempts = 6;
constexpr double kJerkRunParts = 4.0;

// The distances of the pieces' ends are sums of up to five terms carried through an integration
// over the whole motion (the jerk averaging's): resolved to 64 units in their last place, the
// least cell width the grid halves to. The clock is resolved far worse: after 10⁶ s in a cell
// capped near rest, a fast stretch that follows can pass within one tick of it, its pieces all
// starting at one time. So the limits are checked by distance, and a part a piece shares with
// a cell only within this resolution is no part of it.
double distance_resolution(double s) {
  return 64.0 * std::numeric_limits<double>::epsilon() * std::abs(s);
}

// τ at which piece p reaches distance d (s(τ) is non-decreasing), clamped to [0, 1]; a
// distance within r of an end is that end (near rest a speed is far better resolved at an end
// than at a distance: there v grows as the square root of the distance from the stop).
double fraction_at(const Piece& p, double d, double r) {
  const Coeffs& c = p.c;
  const double d0 = c[0], d1 = detail::horner(c, 5, 1.0);
  if (!(d > d0 + r)) return 0.0;
  if (!(d < d1 - r)) return 1.0;
  if (c[3] == 0.0 && c[4] == 0.0) {
    // Constant acceleration: c₁τ + c₂τ² = d − d₀, in the form without cancellation (c₁ ≥ 0).
    const double e = d - d0, root = std::sqrt(std::max(0.0, c[1] * c[1] + 4.0 * c[2] * e));
    return c[1] + root > 0.0 ? std::clamp(2.0 * e / (c[1] + root), 0.0, 1.0) : 0.5;
  }
  const auto f = [&](double x, double* df) {
    *df = detail::horner_derivative(c, 5, x);
    return detail::horner(c, 5, x) - d;
  };
  return detail::bracketed_newton(f, 0.0, 1.0, (d - d0) / (d1 - d0));
}

// The largest speed of piece p over its distances [lo, hi], resolved to r.
double max_speed_over(const Piece& p, double lo, double hi, double r) {
  return piece_extremes(p, fraction_at(p, lo, r), fraction_at(p, hi, r)).max_speed;
}

// Where a timeline breaks the grid's caps: the first cell in which its largest speed (exact, on
// each piece over the distances it shares with the cell) is above the cell's cap, and that speed.
struct CellBreak {
  long cell = -1;
  double speed = 0.0;
};

CellBreak failing_cell(const Timeline& tl, const timing_detail::SpeedGrid& g) {
  const std::size_t cells = g.cell_cap.size();
  std::size_t first = 0;  // The first cell a piece from here on can share more than rounding with.
  for (const Piece& p : tl.pieces()) {
    const double d0 = p.c[0], d1 = std::max(d0, detail::horner(p.c, 5, 1.0));
    const double r = distance_resolution(std::max(std::abs(d0), std::abs(d1)));
    while (first + 1 < cells && g.s[first + 1] <= d0 + r) ++first;
    bool shared = false;
    for (std::size_t j = first; j < cells && g.s[j] < d1 - r; ++j) {
      const double lo = std::max(d0, g.s[j]), hi = std::min(d1, g.s[j + 1]);
      if (hi - lo <= r) continue;
      shared = true;
      const double v = max_speed_over(p, lo, hi, r);
      if (v > g.cell_cap[j] * (1 + kSlack)) return {long(j), v};
    }
    if (shared) continue;
    // A piece within rounding of one distance (at a node, or a dwell): under the larger cap of
    // the cells there.
    long at = -1;
    std::size_t j = first;
    while (j > 0 && g.s[j] >= d0 - r) --j;  // Cells narrower than the resolution, too.
    for (; j < cells && g.s[j] <= d1 + r; ++j)
      if (g.s[j + 1] >= d0 - r && (at < 0 || g.cell_cap[j] > g.cell_cap[std::size_t(at)]))
        at = long(j);
    const double v = piece_extremes(p).max_speed;
    if (at >= 0 && v > g.cell_cap[std::size_t(at)] * (1 + kSlack)) return {at, v};
  }
  return {};
}

// The speed at which the motion passes distance s, to the resolution of distance and of the
// pieces themselves: the least of the pieces there, each less its rounding. Pieces meeting at s
// agree to rounding, and the one that starts there from a node's speed has it exactly (a brake
// to near rest ends at (c₁ + 2c₂)/dt, the difference of two numbers of the motion's scale). A
// ramp shorter than the resolution (10⁻²⁰ units at 3·10⁶ units/s²) is at s as a whole: the
// motion passes s at its slowest, the speed the pass planned at the node.
double speed_at_distance(const Timeline& tl, double s) {
  const std::vector<Piece>& pieces = tl.pieces();
  const double r = distance_resolution(s);
  auto it = std::lower_bound(pieces.begin(), pieces.end(), s - r,
                             [](const Piece& p, double d) { return p.c[0] < d; });
  if (it != pieces.begin()) --it;
  double v = std::numeric_limits<double>::infinity();
  for (; it != pieces.end() && it->c[0] <= s + r; ++it) {
    const Coeffs& c = it->c;
    const double d0 = c[0], d1 = std::max(d0, detail::horner(c, 5, 1.0));
    if (d1 < s - r) continue;
    const double x = fraction_at(*it, std::clamp(s, d0, d1), r);
    const double size =
        ((4 * std::abs(c[4]) * x + 3 * std::abs(c[3])) * x + 2 * std::abs(c[2])) * x +
        std::abs(c[1]);
    const double rounding = 8.0 * std::numeric_limits<double>::epsilon() * size / it->dt;
    // A piece within the resolution of s as a whole passes s at its slowest (a brake to rest at
    // the last key, 5·10⁻¹⁴ units long, was read at its start, the cruise's speed: exit 1).
    const bool within = d0 >= s - r && d1 <= s + r;
    v = std::min(v, (within ? piece_extremes(*it).min_speed : piece_extremes(*it, x, x).max_speed) -
                        rounding);
  }
  return std::isfinite(v) ? v : 0.0;
}

// The key interval holding distance s: the last key at or before it.
int key_at(const std::vector<double>& S, double s) {
  const auto it = std::upper_bound(S.begin(), S.end(), s);
  return std::max(0, static_cast<int>(it - S.begin()) - 1);
}

Result<Timeline> check_keyed(const ArcLengthMap& map, const std::vector<double>& S,
                             const std::vector<double>& T, const TimingOptions& o,
                             const std::vector<double>& key_cap, Timeline tl) {
  for (std::size_t k = 0; k < key_cap.size() && k < T.size(); ++k) {
    const double v = tl.speed_at(T[k]);
    if (v > key_cap[k] * (1 + kSlack))
      return timing_error(Location::key(static_cast<int>(k), "time"),
                          "passing this key at " + format_number(T[k]) + " s needs a speed of " +
                              format_number(v) + ", above the key's max_speed " +
                              format_number(key_cap[k]));
  }
  if (!o.max_lateral_accel) return tl;
  const timing_detail::SpeedGrid g =
      timing_detail::speed_grid(&map, map.length(), S, {}, kInfinity, o.max_lateral_accel);
  const CellBreak bad = failing_cell(tl, g);
  if (bad.cell < 0) return tl;
  const std::size_t i = static_cast<std::size_t>(bad.cell);
  const double v = bad.speed;
  const int key = std::min(key_at(S, g.s[i]) + 1, static_cast<int>(S.size()) - 1);
  return timing_error(Location::key(key, "time"),
                      "reaching this key at " + format_number(T[static_cast<std::size_t>(key)]) +
                          " s needs a lateral acceleration of " +
                          format_number(v * v * g.cell_curvature[i]) +
                          " at s = " + format_number(g.s[i]) + ", above max_lateral_accel " +
                          format_number(*o.max_lateral_accel));
}

// The corners (Path::is_corner: a hairpin, tangent_in ≠ tangent_out, segments meeting at an
// angle), as key indices (key k is the join at u = k), with the angle turned. Passed at speed v
// a corner turns the velocity by v·|T⁺ − T⁻| in no time: an unbounded acceleration.
struct Corner {
  std::size_t key;
  double degrees;
};
std::vector<Corner> corners_of(const Path& path, std::size_t key_count) {
  std::vector<Corner> corners;
  const int n = path.segment_count();
  for (int k = 1; k < n && static_cast<std::size_t>(k) < key_count; ++k) {
    if (!path.is_corner(k)) continue;
    const Vec3 in = path.tangent_on(k - 1, 1.0), out = path.tangent_on(k, 0.0);
    corners.push_back({static_cast<std::size_t>(k),
                       std::atan2(in.cross(out).norm(), in.dot(out)) * 180.0 / M_PI});
  }
  return corners;
}

}  // namespace

Result<Timeline> build_timeline(const ArcLengthMap& map, const std::vector<double>& S,
                                const std::vector<double>& T, const TimingOptions& o,
                                const std::vector<KeyTiming>& keys, TimingReport* report) {
  if (report) *report = {};
  using Clock = std::chrono::steady_clock;
  const auto seconds_since = [](Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  const Clock::time_point started = Clock::now();
  const double L = map.length();
  bool windows = false, key_speeds = false;
  std::vector<double> key_cap(S.size(), kInfinity);
  for (std::size_t k = 0; k < keys.size() && k < S.size(); ++k) {
    const KeyTiming& kt = keys[k];
    const int at = static_cast<int>(k);
    if (kt.time_min && kt.time_max && *kt.time_min > *kt.time_max)
      return timing_error(Location::key(at, "time_min"),
                          "expected at most time_max (" + format_number(*kt.time_max) + "), got " +
                              format_number(*kt.time_min));
    if (!T.empty() && (kt.time_min || kt.time_max))
      return timing_error(Location::key(at, kt.time_min ? "time_min" : "time_max"),
                          "a window needs timing from limits; this key has a time");
    // The motion starts at the first key at 0 s (a start is not waited for; a window on a later
    // key is): a time_min above 0 there cannot be met, whatever the mode.
    if (k == 0 && kt.time_min && *kt.time_min > 0.0)
      return timing_error(Location::key(0, "time_min"),
                          "the first key is where the motion starts, at 0 s, before time_min " +
                              format_number(*kt.time_min) +
                              " (to start later, put the window on the next key)");
    windows = windows || kt.time_min || kt.time_max;
    if (kt.max_speed) key_cap[k] = *kt.max_speed, key_speeds = true;
  }
  // Under any acceleration limit the motion stops at a corner (to 1e-9 of its speed bound, below).
  const std::vector<Corner> corners = corners_of(map.path(), S.size());
  // So does it where a segment on a line turns back (detail::reversals: the velocity flips there
  // with no curvature on either side to slow it; an out-and-back segment was passed at 0.27).
  const std::vector<double> reversal_u = detail::reversals(map.path());
  std::vector<double> reversal_s;
  for (double u : reversal_u) reversal_s.push_back(map.distance_at(u));
  const bool stops = (!corners.empty() || !reversal_s.empty()) &&
                     (o.max_accel || o.max_lateral_accel || o.max_jerk);
  const bool fastest = o.mode == TimingOptions::Mode::kFastest;
  if (fastest || windows) {
    const char* other = !T.empty()                             ? "the keyframe times"
                        : o.duration                           ? "timing.duration"
                        : o.speed                              ? "timing.speed"
                        : o.ease != TimingOptions::Ease::kNone ? "timing.ease"
                                                               : nullptr;
    if (other)
      return timing_error(
          Location::option(o.duration  ? "timing.duration"
                           : o.speed   ? "timing.speed"
                           : T.empty() ? "timing.ease"
                                       : "timing.mode"),
          std::string(fastest ? "mode \"fastest\" needs" : "key time windows need") +
              " timing from limits alone, not " + other);
  }
  if (!T.empty()) {
    if (o.max_jerk)
      return timing_error(Location::option("timing.max_jerk"),
                          "not supported with keyframe times (their interpolation steps the "
                          "acceleration at each key)");
    Result<Timeline> tl = build_timeline(L, S, T, o);
    if (!tl) return tl;
    if (stops) {
      const double scale = L / std::max(tl.value().duration(), 1e-300);
      for (std::size_t r = 0; r < reversal_s.size(); ++r) {
        const double v = tl.value().speed_at(tl.value().time_at_distance(reversal_s[r]));
        const int next = static_cast<int>(std::floor(reversal_u[r])) + 1;
        if (v > 1e-9 * scale && static_cast<std::size_t>(next) < T.size())
          return timing_error(
              Location::key(next, "time"),
              "the path turns back on itself at s = " + format_number(reversal_s[r]) +
                  " before this key (its segment lies on a line and reverses), where an "
                  "acceleration limit needs the motion to stop, and the key times pass it at a "
                  "speed of " +
                  format_number(v) + " (time the path from its limits)");
      }
      for (const Corner& c : corners) {
        const double v = tl.value().speed_at(T[c.key]);
        if (v > 1e-9 * scale)
          return timing_error(
              Location::key(static_cast<int>(c.key), "time"),
              "the path turns a corner of " + format_number(c.degrees) +
                  " degrees at this key, where an acceleration limit needs the motion to stop, "
                  "and the key times pass it at a speed of " +
                  format_number(v) + " (smooth the corner, or time the path from its limits)");
      }
    }
    return check_keyed(map, S, T, o, key_cap, std::move(tl).value());
  }
  // Mode fastest without curvature, key limits or windows: the profile is already the fastest
  // rest-to-rest motion within max_speed, max_accel and max_jerk (the double-S is time-optimal).
  const bool on_grid = o.max_lateral_accel || key_speeds || windows || stops;
  if (!on_grid || !(L > 0.0)) {
    Result<Timeline> tl = build_timeline(L, S, T, o);
    if (tl && report) report->forward_backward_duration = tl.value().duration();
    return tl;
  }
  // What puts the motion on the grid, for the errors below.
  const std::string grid_reason =
      o.max_lateral_accel || key_speeds || !stops ? "max_lateral_accel or a key's max_speed"
      : corners.empty()
          ? "a reversal under an acceleration limit (the path turns back on itself at s = " +
                format_number(reversal_s.front()) + ", where the motion stops)"
          : "a corner under an acceleration limit (key " + std::to_string(corners.front().key) +
                " turns by " + format_number(corners.front().degrees) +
                " degrees, where the motion stops)";
  if (o.duration)
    return timing_error(Location::option("timing.duration"),
                        "not supported with " + grid_reason + " (give \"speed\" or \"max_speed\")");
  if (o.ease != TimingOptions::Ease::kNone)
    return timing_error(
        Location::option("timing.ease"),
        "not supported with " + grid_reason + " (max_accel and max_jerk shape the ramps)");
  const std::optional<double> bound = o.speed ? o.speed : o.max_speed;
  if (!bound)
    return timing_error(Location::option("timing"),
                        "expected \"speed\" or \"max_speed\": the straight parts of the path need "
                        "a speed bound");
  if (o.speed && o.max_speed && *o.speed > *o.max_speed * (1 + kSlack))
    return timing_error(Location::option("timing.speed"),
                        "needs a speed of " + format_number(*o.speed) + ", above max_speed " +
                            format_number(*o.max_speed));

  // The places with a speed cap: the keys, then the reversals (stops, as the corners' keys).
  std::vector<double> capped_s = S, caps = key_cap;
  if (stops) {
    for (const Corner& c : corners) caps[c.key] = std::min(caps[c.key], 1e-9 * *bound);
    for (double r : reversal_s) capped_s.push_back(r), caps.push_back(1e-9 * *bound);
    key_speeds = true;
  }
  const timing_detail::SpeedGrid g =
      timing_detail::speed_grid(&map, L, capped_s, caps, *bound, o.max_lateral_accel);
  if (report) report->grid_seconds = seconds_since(started);
  const bool rest = o.max_accel || o.max_jerk;
  // Under a jerk limit the grid's motion is planned within A ≤ sqrt(v·max_jerk): its ramps,
  // averaged over A/max_jerk seconds, then reach v in 2·sqrt(v/max_jerk), the shortest
  // jerk-limited ramp to it (v/A + A/J is least at A = sqrt(v·J)). v is the bound, or the
  // fastest a jerk-limited motion from rest to rest gets on the whole path, (J·L²/4)^(1/3) (it
  // covers 2·v·sqrt(v/J) at least), when that is less: planned for a bound of 10⁴ on a path of
  // 30 units, the window was 200 s and the motion took 123.5 s, against 10 s under either limit.
  const double reachable =
      o.max_jerk ? std::min(*bound, std::cbrt(*o.max_jerk * L * L / 4.0)) : *bound;
  const double A_full = std::min(o.max_accel.value_or(kInfinity),
                                 o.max_jerk ? std::sqrt(reachable * *o.max_jerk) : kInfinity);
  double A = A_full;  // The acceleration planned within (mode fastest may choose a lower one).
  TimingOptions solve_options = o;
  if (report) report->grid_cells = static_cast<int>(g.cell_cap.size());
  // Whether the pieces keep max_accel and max_jerk (and never back up) on their exact extremes.
  const auto within_limits = [&](const std::vector<Piece>& pieces) {
    for (const Piece& p : pieces) {
      const Extremes e = piece_extremes(p);
      // Averaging rounds a speed at rest to within rounding of the motion's scale.
      if (!(e.min_speed >= -kSlack * *bound &&
            (!o.max_accel || e.max_abs_accel <= *o.max_accel * (1 + 1e-9)) &&
            (!o.max_jerk || e.max_abs_jerk <= *o.max_jerk * (1 + 1e-9))))
        return false;
    }
    return true;
  };
  // The first place with a speed cap (a key, a stop) the timeline passes above it, or -1.
  const auto key_over_cap = [&](const Timeline& tl) {
    for (std::size_t k = 0; k < capped_s.size(); ++k)
      if (!(speed_at_distance(tl, capped_s[k]) <= caps[k] * (1 + kSlack)))
        return static_cast<long>(k);
    return -1L;
  };
  // The caps under which a motion planned within A (on `current`, the grid or the grid under
  // solved speeds, `base` the grid), averaged over w seconds, stays under the caps of `base`.
  // `reach_used` receives the farthest a window reaches.
  const auto jerk_safe = [&](const timing_detail::SpeedGrid& base,
                             const timing_detail::SpeedGrid& current_grid, bool as_motion, double w,
                             double scale, double* reach_used) {
    const timing_detail::SpeedGrid* current = &current_grid;
    std::vector<std::size_t> met;  // The cells the dwells meet, left out of the erosion.
    const double reach = *bound * scale * w;
    const bool split = timing_detail::has_cells_longer_than(*current, 3.0 * reach);
    *reach_used = reach;
    timing_detail::SpeedGrid fine_copy =
        split ? timing_detail::split_ends(*current, reach, as_motion) : timing_detail::SpeedGrid{};
    const timing_detail::SpeedGrid& fine = split ? fine_copy : *current;
    // How far a window of w seconds reaches from each node: on the fastest motion under
    // `fine`, which the motion planned below (under lower caps) never outruns.
    const timing_detail::Values D = timing_detail::motion_reach(
        fine, timing_detail::forward_backward(fine, A, rest, rest, scale), A, w, as_motion);
    // The caps (not the solved speeds, a request to slow down) are eroded. When the grid
    // planned on is the base itself, its split is `fine` already, and eroding only lowers.
    // A key's max_speed lowers no cap but its own: it is met by a dwell of w seconds at
    // it (with_dwells), not by slowing the distance a faster motion covers in a window.
    // So is a dip in the cell caps far below what the motion reaches around it (a
    // near-cusp's cap of 10⁻⁹ in a cell of 10⁻¹⁰, eroded, slowed 7 units to it: 10⁹ s):
    // the cells the dwells meet (dwell_zones) are left out of the erosion, and the caps
    // of `fine` (the least with it below) keep each cell's own.
    const bool own = current == &base;
    timing_detail::SpeedGrid split_base;
    if (!own && split) split_base = timing_detail::split_ends(base, reach);
    const timing_detail::SpeedGrid& to_erode = own ? fine : split ? split_base : base;
    const std::vector<timing_detail::DwellZone> dwells =
        timing_detail::dwell_zones(to_erode, D, w, A,
                                   key_speeds ? timing_detail::key_zones(capped_s, caps)
                                              : std::vector<timing_detail::DwellZone>{},
                                   &met);
    timing_detail::SpeedGrid safe;
    if (met.empty()) {
      safe = timing_detail::eroded(to_erode, D, false);
    } else {
      timing_detail::SpeedGrid uncapped = to_erode;
      for (std::size_t c : met) uncapped.cell_cap[c] = kInfinity;
      safe = timing_detail::eroded(uncapped, D, false);
    }
    for (std::size_t i = 0; i < safe.node_cap.size(); ++i)
      safe.node_cap[i] = std::min(safe.node_cap[i], fine.node_cap[i]);
    for (std::size_t i = 0; i < safe.cell_cap.size(); ++i)
      safe.cell_cap[i] = std::min(safe.cell_cap[i], fine.cell_cap[i]);
    if (!dwells.empty()) safe = timing_detail::with_dwells(safe, dwells, w);
    return safe;
  };
  // The forward–backward motion holds the caps exactly; averaged under a jerk limit it may
  // exceed them where the cap falls faster than the window: the caps are lowered until it holds.
  // `capped` is the grid or, in mode fastest, the grid under the solved node speeds.
  const auto motion_under = [&](const timing_detail::SpeedGrid& base,
                                const timing_detail::SpeedGrid& capped,
                                bool as_motion) -> Result<Timeline> {
    Timeline tl;
    bool held = false;
    const auto peak_of = [](const std::vector<Piece>& pieces, bool jerk) {
      double peak = 0.0;
      for (const Piece& p : pieces) {
        const Extremes e = piece_extremes(p);
        peak = std::max(peak, jerk ? e.max_abs_jerk : e.max_abs_accel);
      }
      return peak;
    };
    // A cell the averaged motion still breaks (its window reaches past the eroded caps) lowers
    // the caps around it alone, by 3% a time: the motion elsewhere keeps its speed. A limit broken
    // otherwise, or any once the local attempts are spent, lowers every cap (the 20 attempts
    // that alone always held before the local ones existed).
    constexpr int kLocalAttempts = 20, kAttempts = kLocalAttempts + 20;
    const timing_detail::SpeedGrid* current = &capped;
    timing_detail::SpeedGrid lowered;
    double scale = 1.0, reach_used = 0.0;
    for (int attempt = 0; attempt < kAttempts && !held; ++attempt) {
      // (Under a jerk limit with A finite the pass below starts from the window 2·A/J alone.)
      timing_detail::Values v;
      std::vector<Piece> pieces;
      if (!o.max_jerk || !std::isfinite(A)) {
        v = timing_detail::forward_backward(*current, A, rest, rest, scale);
        pieces = timing_detail::grid_pieces(*current, v, A, 0.0, as_motion);
      }
      if (o.max_jerk) {
        // A window of w seconds turns each acceleration step into a ramp of jerk at most (the
        // acceleration's change over any w seconds)/w ≤ 2·max|a|/w. The motion travels at most
        // D = bound·w in a window, so it is planned under caps eroded by D (the least cap within
        // D): its averages then stay under the caps themselves.
        // (Within A, finite under a jerk limit, the largest step is at most 2·A.)
        double w = 2.0 * (std::isfinite(A) ? A : peak_of(pieces, false)) / *o.max_jerk;
        // The distance a window spans around each node: how far the motion gets in w seconds
        // from it, forward or back (in a turn it brakes into, far less than its speed times w;
        // the check below has the last word). Cells longer than bound·w are split near their
        // ends, so that only the ends are eroded.
        for (int k = 0; k < 6; ++k) {
          const timing_detail::SpeedGrid safe =
              jerk_safe(base, *current, as_motion, w, scale, &reach_used);
          v = timing_detail::forward_backward(safe, A, rest, rest, scale);
          pieces = timing_detail::grid_pieces(safe, v, A, 0.0, as_motion);
          const double needed = 2.0 * peak_of(pieces, false) / *o.max_jerk;
          if (needed <= w * (1 + 1e-9)) break;
          w = needed;
        }
        std::vector<Piece> best = timing_detail::average_acceleration(pieces, w);
        // Narrower windows (down to the jerk the averaged motion measures) while the limit holds:
        // a narrower window moves less, so the eroded caps still cover it.
        for (int k = 0; k < 4; ++k) {
          const double jerk = peak_of(best, true);
          if (!(jerk > 0.0) || jerk >= 0.999 * *o.max_jerk) break;
          const double narrower = w * jerk / *o.max_jerk;
          std::vector<Piece> trial = timing_detail::average_acceleration(pieces, narrower);
          if (peak_of(trial, true) > *o.max_jerk * (1 + 1e-9)) break;
          w = narrower;
          best = std::move(trial);
        }
        pieces = std::move(best);
      }
      if (!within_limits(pieces)) {
        scale *= 0.97;
        continue;
      }
      tl = Timeline(std::move(pieces));
      const long failing = failing_cell(tl, g).cell;
      held = failing < 0;
      if (!held && attempt >= kLocalAttempts) {
        scale *= 0.97;
        continue;
      }
      if (!held) {
        if (current != &lowered) lowered = capped, current = &lowered;
        const std::size_t f = static_cast<std::size_t>(failing);
        const double s0 = g.s[f] - 2.0 * reach_used, s1 = g.s[f + 1] + 2.0 * reach_used;
        const auto first = std::upper_bound(lowered.s.begin(), lowered.s.end(), s0);
        std::size_t i = static_cast<std::size_t>(first - lowered.s.begin());
        for (i = i > 0 ? i - 1 : 0; i < lowered.cell_cap.size() && lowered.s[i] <= s1; ++i) {
          lowered.cell_cap[i] *= 0.97;
          lowered.node_cap[i] *= 0.97;
          lowered.node_cap[i + 1] *= 0.97;
        }
        continue;
      }
      held = key_over_cap(tl) < 0;
      if (!held) scale *= 0.97;
    }
    // Under a jerk limit with lateral caps the averaged motion can still break a cap after
    // every attempt where the caps change within the window's reach faster than the erosion
    // follows (near-cusps and near-repeated keys at extreme limit ratios, found by red teams):
    // a limit of this planner, refused as one (exit 3) rather than reported as a bug.
    if (!held && o.max_jerk && o.max_lateral_accel)
      return timing_error(Location::option("timing.max_jerk"),
                          "the jerk-limited motion could not be kept within max_lateral_accel on "
                          "this path (its curvature changes faster than a jerk window); raise "
                          "max_jerk, or drop it or max_lateral_accel");
    if (!held)
      return Error::at(ErrorCode::kInternal, Location::option("timing"),
                       "the timeline under the limits breaks a limit it was built to hold; please "
                       "report it");
    return Result<Timeline>(std::move(tl));  // Moved: Result takes its value by value.
  };
  // Windows are met to 10⁻¹² of the motion's duration (the rounding of its clock, which also
  // resolves a nanosecond window on a motion of hours): the first key outside its window so
  // widened, or -1.
  const auto missed_window = [&](const Timeline& tl) {
    const double slack = 1e-12 * std::max(1.0, tl.duration());
    for (std::size_t k = 0; k < keys.size() && k < S.size(); ++k) {
      const double t = tl.time_at_distance(S[k]);
      if ((keys[k].time_max && t > *keys[k].time_max + slack) ||
          (keys[k].time_min && t < *keys[k].time_min - slack))
        return static_cast<long>(k);
    }
    return -1L;
  };
  // Without a lateral limit or key speed limits the motion is the profile (the double-S under a
  // jerk limit, time-optimal from rest to rest) the same document without windows gets: the
  // windows are checked on it (and in mode fastest it is kept when it meets them). The grid's
  // motion, planned within caps eroded for the jerk averaging, can be slower, and a window
  // around the profile's key time was refused.
  const bool profile_motion = !o.max_lateral_accel && !key_speeds;
  Result<Timeline> result = profile_motion ? build_timeline(L, S, T, o) : motion_under(g, g, false);
  // Mode fastest under a jerk limit: the motion is planned within A, averaged over 2·A/J seconds
  // and so planned under caps eroded by the distance that window spans. A lower A accelerates
  // more slowly but erodes less, which on a winding path can be much faster (a random path took
  // 39 s planned within max_accel 4 and 26.5 s within 1.6). Lower accelerations are tried on
  // grids of up to kSearchCells cells (each try is a whole build) and the fastest motion kept;
  // with windows the fastest that meets them, else the one least late at any time_max (time_min
  // can be met by waiting).
  constexpr std::size_t kSearchCells = 20000;
  // With windows, the shortest motion of the tries the same document without windows makes
  // (that document's motion): the jerk-limited solve below starts from it, so that windows
  // put around that document's solved key times are met by the same solved motion.
  std::optional<Timeline> shortest;
  if (fastest && o.max_jerk && std::isfinite(A_full) && result &&
      g.cell_cap.size() <= kSearchCells) {
    if (windows) shortest = result.value();
    const auto rank = [&](const Timeline& tl) {
      double late = 0.0;
      for (std::size_t k = 0; k < keys.size() && k < S.size(); ++k)
        if (keys[k].time_max) late = std::max(late, tl.time_at_distance(S[k]) - *keys[k].time_max);
      return std::tuple{windows && missed_window(tl) >= 0, late, tl.duration()};
    };
    auto best_rank = rank(result.value());
    // A scan of fractions of A, then golden-section searches in log(A) between the best one's
    // neighbours: first for the shortest motion (the tries the same document without windows
    // makes, so that its motion is among them), then, while a time_max is still missed, for
    // the least late. Every try is ranked: meeting the windows, how late, how long.
    bool by_lateness = false;
    const auto attempt = [&](double f) {
      const double keep = A;
      A = A_full * f;
      Result<Timeline> tried = motion_under(g, g, false);
      if (!tried) {
        A = keep;
        return kInfinity;
      }
      const auto r = rank(tried.value());
      if (windows && !by_lateness && tried.value().duration() < shortest->duration())
        shortest = tried.value();
      if (r < best_rank) {
        best_rank = r;
        result = std::move(tried);
      } else {
        A = keep;
      }
      return by_lateness ? std::get<1>(r) : std::get<2>(r);
    };
    static constexpr double kScan[] = {1.0, 0.7, 0.5, 0.35, 0.25, 0.18, 0.125};
    std::size_t best_scan = 0;
    double best_score = by_lateness ? std::get<1>(best_rank) : result.value().duration();
    for (std::size_t i = 1; i < std::size(kScan); ++i) {
      const double score = attempt(kScan[i]);
      if (score < best_score) best_score = score, best_scan = i;
    }
    const auto golden = [&](std::size_t at) {
      double lo = std::log(kScan[std::min(at + 1, std::size(kScan) - 1)]);
      double hi = std::log(kScan[at > 0 ? at - 1 : 0]);
      constexpr double kGolden = 0.381966011250105;
      double x1 = lo + kGolden * (hi - lo), x2 = hi - kGolden * (hi - lo);
      double f1 = attempt(std::exp(x1)), f2 = attempt(std::exp(x2));
      for (int k = 0; k < 5; ++k) {
        if (f1 < f2) {
          hi = x2, x2 = x1, f2 = f1;
          x1 = lo + kGolden * (hi - lo);
          f1 = attempt(std::exp(x1));
        } else {
          lo = x1, x1 = x2, f1 = f2;
          x2 = hi - kGolden * (hi - lo);
          f2 = attempt(std::exp(x2));
        }
      }
    };
    golden(best_scan);
    if (std::get<1>(best_rank) > 0.0) {
      by_lateness = true;
      best_scan = 0;
      best_score = kInfinity;
      for (std::size_t i = 0; i < std::size(kScan); ++i) {
        const double score = attempt(kScan[i]);
        if (score < best_score) best_score = score, best_scan = i;
      }
      golden(best_scan);
    }
  }
  if (report && result && !(fastest && windows))
    report->forward_backward_duration = result.value().duration();
  // Mode fastest under a jerk limit, solved: the motion above steps its acceleration by up to
  // 2·A (braking straight after accelerating) and so needs a window of 2·A/J, whose reach erodes
  // every turn. jerk_limited_node_speeds() instead finds the fastest motion on the grid whose
  // steps add up to at most J·w over any w seconds, for w an eighth of 2·A/J (a quarter or a
  // half when the grid would be too large to solve): averaged over w it keeps max_jerk, and
  // the caps are eroded only by what w seconds reach. The caps for w (eroded, with dwells) are
  // merged into runs of at most w/4 seconds and 2% of spread (timed at the motion above), the
  // solve starts from the motion above, and its speeds, capped and passed once more within A,
  // are averaged over w and checked on the exact pieces as every motion is. Kept when faster.
  // When the averaged motion was refused (the caps change faster than its window follows:
  // exit 3), the solve, whose window is shorter, is tried from the forward–backward speeds.
  const bool refused = !result && result.error().code == ErrorCode::kInvalidInput &&
                       result.error().location.kind == Location::Kind::kOption &&
                       result.error().location.name == "timing.max_jerk";
  // With key windows the solved motion is kept aside (`jerk_solved`) for the windows below: it
  // is taken when it meets them, and is one of the motions slowed uniformly to meet them.
  std::optional<Timeline> jerk_solved;
  if (fastest && o.max_jerk && std::isfinite(A_full) && (result || refused)) {
    const Clock::time_point solve_start = Clock::now();
    const double keep_A = A;
    A = A_full;
    const double J = *o.max_jerk;
    const Timeline* above = shortest ? &*shortest : result ? &result.value() : nullptr;
    // The motion above's speed at s, or the forward–backward speed v when it was refused.
    const auto start_speed = [&](double v, double s) {
      return above ? std::min(v, speed_at_distance(*above, s)) : v;
    };
    double least = 0.0;  // The least duration of a motion under the caps within A_full.
    if (!above)
      for (const Piece& p : timing_detail::grid_pieces(
               g, timing_detail::forward_backward(g, A, rest, rest, 1.0), A, 0.0))
        least += p.dt;
    for (double fraction : {0.125, 0.25, 0.5}) {
      const double w = fraction * 2.0 * A_full / J;
      // Each run lasts at most w/K at speeds no faster than the motion above's: at least its
      // duration over w/K runs, before the grid is built.
      if ((above ? above->duration() : least) / (w / kJerkRunParts) >
          static_cast<double>(kMaxJerkSolveNodes))
        continue;
      double reach_used = 0.0;
      timing_detail::SpeedGrid safe = jerk_safe(g, g, false, w, 1.0, &reach_used);
      // A cell or key the averaged motion still breaks (the erosion's own gap, which refuses
      // the motion above where it was planned without the solve, or a stop passed at its cap)
      // lowers the caps within two windows' reach of it by 10% and the solve is run again: up
      // to kJerkAttempts times for a refused motion, once otherwise (the motion above stands).
      for (int attempt = 0; attempt < (above ? 1 : kJerkAttempts); ++attempt) {
        timing_detail::Values run_speeds =
            timing_detail::forward_backward(safe, A, rest, rest, 1.0);
        for (std::size_t i = 0; i < run_speeds.size(); ++i)
          run_speeds[i] = start_speed(run_speeds[i], safe.s[i]);
        const timing_detail::SpeedGrid coarse =
            timing_detail::coarsened(safe, run_speeds, w / kJerkRunParts, 1.02);
        if (coarse.s.size() > kMaxJerkSolveNodes) break;
        timing_detail::Values start = timing_detail::forward_backward(coarse, A, rest, rest, 1.0);
        for (std::size_t i = 0; i < start.size(); ++i)
          start[i] = start_speed(start[i], coarse.s[i]);
        // Steps over w seconds add up to J_d·(w + 2·w/K) at most: J_d = J·K/(K + 2) keeps J.
        const JerkStepLimits limits{A, kJerkRunParts / (kJerkRunParts + 2.0) * J,
                                    w / kJerkRunParts};
        JerkSolveReport solve;
        const timing_detail::Values vs =
            jerk_limited_node_speeds(coarse, start, limits, kJerkIterations, &solve);
        if (report) report->interior_point_iterations += solve.iterations;
        if (!solve.within_limits) break;
        timing_detail::SpeedGrid capped = coarse;
        for (std::size_t i = 0; i < coarse.s.size(); ++i)
          capped.node_cap[i] = std::min(coarse.node_cap[i], vs[i]);
        for (std::size_t i = 0; i + 1 < coarse.s.size(); ++i)
          capped.cell_cap[i] = std::min(coarse.cell_cap[i], std::max(vs[i], vs[i + 1]));
        const timing_detail::Values v = timing_detail::forward_backward(capped, A, rest, rest, 1.0);
        std::vector<Piece> averaged = timing_detail::average_acceleration(
            timing_detail::grid_pieces(capped, v, A, 0.0, true), w);
        if (!within_limits(averaged)) break;
        Timeline tl(std::move(averaged));
        // The first cell broken, else the first key (or stop) passed above its cap.
        const long cell = failing_cell(tl, g).cell, key = cell < 0 ? key_over_cap(tl) : -1;
        if (cell < 0 && key < 0) {
          if (windows)
            jerk_solved = std::move(tl);
          else if (!above || tl.duration() < above->duration())
            result = std::move(tl);
          break;
        }
        const std::size_t c = static_cast<std::size_t>(cell), k = static_cast<std::size_t>(key);
        const double s0 = (cell >= 0 ? g.s[c] : capped_s[k]) - 2.0 * reach_used;
        const double s1 = (cell >= 0 ? g.s[c + 1] : capped_s[k]) + 2.0 * reach_used;
        for (std::size_t i = 0; i < safe.cell_cap.size(); ++i)
          if (safe.s[i + 1] >= s0 && safe.s[i] <= s1) {
            safe.cell_cap[i] *= 0.9;
            safe.node_cap[i] *= 0.9;
            safe.node_cap[i + 1] *= 0.9;
          }
      }
      break;
    }
    A = keep_A;
    if (report) report->solve_seconds += seconds_since(solve_start);
  }
  if (std::isfinite(A)) solve_options.max_accel = A;
  if (fastest && windows && result) {
    // Windows no motion meets are refused from the fastest motion within the caps and the full A.
    const timing_detail::Values fb_full =
        timing_detail::forward_backward(g, A_full, rest, rest, 1.0);
    const timing_detail::Values fb = timing_detail::forward_backward(g, A, rest, rest, 1.0);
    if (report) {
      double t = 0.0;
      for (const Piece& p : timing_detail::grid_pieces(g, fb, A, 0.0)) t += p.dt;
      report->forward_backward_duration = t;
    }
    // Windows no motion meets are refused before any solve. The forward–backward motion is the
    // fastest within the caps everywhere, so no motion passes key k before
    // e_k = max(e_j + its time from key j to key k, time_min_k) over the keys j before k.
    {
      const Timeline fastest_tl(timing_detail::grid_pieces(g, fb_full, A_full, 0.0));
      double earliest = 0.0, t_previous = 0.0;
      bool waited = false;  // Whether an earlier time_min is in e_k.
      for (std::size_t k = 0; k < keys.size() && k < S.size(); ++k) {
        const double t_k = fastest_tl.time_at_distance(S[k]);
        earliest += t_k - t_previous;
        t_previous = t_k;
        const double slack = 1e-9 * std::max(1.0, earliest);
        if (keys[k].time_max && earliest > *keys[k].time_max + slack) {
          const double t = waited ? earliest : result.value().time_at_distance(S[k]);
          return timing_error(Location::key(static_cast<int>(k), "time_max"),
                              std::string(waited ? "the fastest motion that meets the earlier "
                                                   "windows"
                                                 : "the fastest motion within the limits") +
                                  " passes this key at " + format_number(t) +
                                  " s, after time_max " + format_number(*keys[k].time_max));
        }
        if (keys[k].time_min && *keys[k].time_min > earliest) {
          earliest = *keys[k].time_min;
          waited = true;
        }
      }
    }
    // The solve's model is constant acceleration between nodes: the grid gets nodes where the
    // forward–backward motion changes its acceleration inside a cell, and where a waiting motion
    // starts rising to a windowed key's fastest speed or ends falling from it, so that the model
    // holds both exactly.
    std::vector<double> rise;
    for (std::size_t k = 0; k < keys.size() && k < S.size() && std::isfinite(A); ++k) {
      if (!keys[k].time_min && !keys[k].time_max) continue;
      const auto at = std::lower_bound(g.s.begin(), g.s.end(), S[k]);
      if (at == g.s.end()) continue;
      const double v_key = fb[static_cast<std::size_t>(at - g.s.begin())];
      rise.push_back(S[k] - v_key * v_key / (2.0 * A));
      rise.push_back(S[k] + v_key * v_key / (2.0 * A));
    }
    const timing_detail::SpeedGrid gs = timing_detail::motion_nodes(g, fb, A, std::move(rise));
    const timing_detail::Values warm = timing_detail::forward_backward(gs, A, rest, rest, 1.0);
    // The solve times each key on the grid's motion; the timeline built from it passes the key
    // a little later under a jerk limit (the averaging window delays it by about half its
    // width). The windows the solve is given are shifted by that delay, measured, until the
    // timeline meets them.
    std::vector<KeyTiming> shifted = keys;
    std::vector<double> shift(S.size(), 0.0);
    std::vector<std::size_t> node(S.size());
    for (std::size_t k = 0; k < S.size(); ++k)
      node[k] =
          static_cast<std::size_t>(std::lower_bound(gs.s.begin(), gs.s.end(), S[k]) - gs.s.begin());
    std::optional<Timeline> best;
    // Each round's correction leaves the delay's change with what it corrects (a few percent
    // once the keys stay put): ten rounds resolve a nanosecond window on a motion of minutes.
    // Past them, up to 30 while each round at least halves the largest miss.
    constexpr int kWindowRounds = 10, kMoreRounds = 30;
    double last_miss = kInfinity;
    const auto largest_miss = [&](const Timeline& tl) {
      double miss = 0.0;
      for (std::size_t k = 0; k < keys.size() && k < S.size(); ++k) {
        if (!keys[k].time_min && !keys[k].time_max) continue;
        const double t = tl.time_at_distance(S[k]);
        miss = std::max({miss, keys[k].time_min.value_or(t) - t, t - keys[k].time_max.value_or(t)});
      }
      return miss;
    };
    // A motion slowed uniformly in time, s(t/λ) with λ ≥ 1, keeps every limit (speed scales by
    // 1/λ, acceleration 1/λ², jerk 1/λ³, lateral acceleration 1/λ²) and passes each key at λ
    // times its time: the fallback when the rounds below do not settle, from whichever motion
    // they saw that, so slowed, meets every window soonest.
    std::optional<Timeline> slowed;
    const auto consider = [&](const Timeline& tl) {
      double lo = 1.0, hi = kInfinity;
      for (std::size_t k = 0; k < keys.size() && k < S.size(); ++k) {
        if (!keys[k].time_min && !keys[k].time_max) continue;
        const double t = tl.time_at_distance(S[k]);
        if (!(t > 0.0)) continue;  // The start, passed at 0 by any motion (checked at the end).
        if (keys[k].time_min) lo = std::max(lo, *keys[k].time_min / t);
        if (keys[k].time_max) hi = std::min(hi, *keys[k].time_max / t);
      }
      if (!(lo <= hi)) return;
      const double lambda = lo + 0.25 * std::min(hi - lo, 1e-12 * lo);
      if (slowed && slowed->duration() <= lambda * tl.duration()) return;
      std::vector<Piece> pieces = tl.pieces();
      for (Piece& p : pieces) p.t_start *= lambda, p.dt *= lambda;
      slowed = Timeline(std::move(pieces));
    };
    // The default motion when it meets every window already (it is the fastest within the caps).
    if (missed_window(result.value()) < 0) best = result.value();
    if (!best) consider(result.value());
    if (jerk_solved) {
      if (missed_window(*jerk_solved) < 0 && (!best || jerk_solved->duration() < best->duration()))
        best = *jerk_solved;
      if (!best) consider(*jerk_solved);
    }
    // The solves' work together, in node³ per iteration (one to three seconds of CPU here): past it
    // the rounds go on with the waiting start alone (Ceres is not called), which moves with the
    // shifted windows; stopping there left a window missed that the next rounds met (the first
    // solve on a few hundred nodes can spend the whole budget).
    double solve_work = 1.5e10;
    for (int round = 0; round < kMoreRounds && !best; ++round) {
      const Clock::time_point solve_start = Clock::now();
      Result<timing_detail::Values> solved =
          fastest_node_speeds(gs, S, shifted, solve_options, warm, report, &solve_work);
      if (report) report->solve_seconds += seconds_since(solve_start);
      if (!solved) return solved.error();
      // The solve times each cell at constant acceleration between its nodes; capped by them,
      // the cells keep that motion (no faster peak inside).
      const timing_detail::Values& vs = solved.value();
      timing_detail::SpeedGrid capped = gs;
      for (std::size_t i = 0; i < gs.s.size(); ++i)
        capped.node_cap[i] = std::min(gs.node_cap[i], vs[i]);
      for (std::size_t i = 0; i + 1 < gs.s.size(); ++i)
        capped.cell_cap[i] = std::min(gs.cell_cap[i], std::max(vs[i], vs[i + 1]));
      Result<Timeline> tl = motion_under(gs, capped, true);
      if (!tl) return tl;
      result = std::move(tl);
      consider(result.value());
      if (missed_window(result.value()) < 0) break;
      const double miss = largest_miss(result.value());
      if (round + 1 >= kWindowRounds && !(miss < 0.5 * last_miss)) break;
      last_miss = miss;
      // First the delay itself; then its correction by what the last round still missed (each
      // key aimed at the middle quarter of its window, or a millionth of the motion inside).
      timing_detail::Values solve_time(gs.s.size(), 0.0);
      for (std::size_t i = 0; i + 1 < gs.s.size(); ++i)
        solve_time[i + 1] = solve_time[i] + 2.0 * (gs.s[i + 1] - gs.s[i]) / (vs[i] + vs[i + 1]);
      for (std::size_t k = 0; k < keys.size() && k < S.size(); ++k) {
        if (node[k] >= gs.s.size() || (!keys[k].time_min && !keys[k].time_max)) continue;
        const double t = result.value().time_at_distance(S[k]);
        const double inside = keys[k].time_min && keys[k].time_max
                                  ? std::min(0.25 * (*keys[k].time_max - *keys[k].time_min),
                                             1e-6 * result.value().duration())
                                  : 1e-6 * result.value().duration();
        const double aim = std::clamp(t, keys[k].time_min.value_or(-kInfinity) + inside,
                                      keys[k].time_max.value_or(kInfinity) - inside);
        shift[k] = round == 0 ? t - solve_time[node[k]] : shift[k] + (t - aim);
        if (keys[k].time_min) shifted[k].time_min = *keys[k].time_min - shift[k];
        if (keys[k].time_max) shifted[k].time_max = *keys[k].time_max - shift[k];
      }
    }
    if (best) result = std::move(*best);
    if (missed_window(result.value()) >= 0 && slowed) result = std::move(*slowed);
  }
  if (report) report->seconds = seconds_since(started);
  if (!result) return result;
  const Timeline& tl = result.value();
  // Windows: each key's time from the motion, checked.
  const long missed = missed_window(tl);
  if (missed >= 0) {
    const std::size_t k = static_cast<std::size_t>(missed);
    const double t = tl.time_at_distance(S[k]);
    const int at = static_cast<int>(k);
    if (keys[k].time_max && t > *keys[k].time_max)
      return timing_error(Location::key(at, "time_max"),
                          std::string(fastest ? "the fastest motion" : "the motion") +
                              " within the limits passes this key at " + format_number(t) +
                              " s, after time_max " + format_number(*keys[k].time_max));
    return timing_error(Location::key(at, "time_min"),
                        std::string(fastest ? "the fastest motion that meets the other windows"
                                            : "the fastest motion within the limits") +
                            " passes this key at " + format_number(t) + " s, before time_min " +
                            format_number(*keys[k].time_min) +
                            (fastest ? "" : " (mode \"fastest\" meets windows by waiting)"));
  }
  return result;
}

}  // namespace flightpath

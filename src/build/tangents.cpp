// Keyframes to cubic Bézier handles. Every strategy produces, per key, an incoming and an
// outgoing handle offset; segment i is [p_i, p_i + out_i, p_{i+1} - in_{i+1}, p_{i+1}].
#include "flightpath/build/tangents.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace flightpath {
namespace {

constexpr std::array<std::pair<TangentStrategy, std::string_view>, 7> kNames = {{
    {TangentStrategy::kNaive, "naive"},
    {TangentStrategy::kCross, "cross"},
    {TangentStrategy::kBisect, "bisect"},
    {TangentStrategy::kBisectLimited, "bisect-limited"},
    {TangentStrategy::kCatmullRom, "catmull-rom"},
    {TangentStrategy::kKochanekBartels, "kochanek-bartels"},
    {TangentStrategy::kNatural, "natural"},
}};

struct Handles {
  std::vector<Vec3> in, out;          // Offsets: incoming handle p_i - in_i, outgoing p_i + out_i.
  std::vector<bool> in_set, out_set;  // False at open ends still to be filled by `ends`.
};

// Knot intervals |p_{i+1} - p_i|^alpha (segment i), with zero-length segments given a tiny
// positive interval so that no division by zero happens downstream.
std::vector<double> knot_intervals(const std::vector<Vec3>& p, bool closed, double alpha) {
  const size_t n = p.size(), segments = closed ? n : n - 1;
  std::vector<double> h(segments);
  double sum = 0.0;
  for (size_t i = 0; i < segments; ++i) {
    h[i] = alpha == 0.0 ? 1.0 : std::pow((p[(i + 1) % n] - p[i]).norm(), alpha);
    sum += h[i];
  }
  const double floor = segments > 0 && sum > 0.0 ? 1e-12 * sum / segments : 1.0;
  for (double& x : h) x = std::max(x, floor);
  return h;
}

// The seed FAQ's three methods and the proportional ("naive") one, at an interior key.
void faq_handles(TangentStrategy strategy, double scale, const Vec3& prev, const Vec3& key,
                 const Vec3& next, Vec3* in, Vec3* out) {
  const Vec3 a = prev - key, b = next - key, chord = next - prev;
  const double la = a.norm(), lb = b.norm(), lc = chord.norm();
  double h = scale * lc / 6.0;
  Vec3 d = Vec3::Zero();
  if (lc > 0.0) d = chord / lc;
  if (strategy != TangentStrategy::kNaive && la > 0.0 && lb > 0.0) {
    const Vec3 w = a.cross(b);
    // Collinear keys (the FAQ's special case) keep the chord direction.
    if (w.norm() > 1e-12 * la * lb) {
      const Vec3 normal = strategy == TangentStrategy::kCross ? Vec3(a + b) : Vec3(a / la + b / lb);
      Vec3 dir = w.cross(normal);
      const double ld = dir.norm();
      if (ld > 0.0) {
        dir /= ld;
        if (dir.dot(chord) < 0.0) dir = -dir;
        d = dir;
      }
    }
  }
  if (strategy == TangentStrategy::kBisectLimited) h = std::min(h, 0.5 * std::min(la, lb));
  // A key between two equal neighbours (a hairpin) has no direction: the handles collapse and
  // the path stops at the key and turns back.
  *in = h * d;
  *out = h * d;
}

void interior_handles(const std::vector<Keyframe>& keys, const std::vector<Vec3>& p, bool closed,
                      const TangentOptions& options, Handles* hs) {
  const size_t n = p.size();
  const auto prev_of = [&](size_t i) { return (i + n - 1) % n; };
  const auto next_of = [&](size_t i) { return (i + 1) % n; };
  const size_t first = closed ? 0 : 1, last = closed ? n : n - 1;
  switch (options.strategy) {
    case TangentStrategy::kNaive:
    case TangentStrategy::kCross:
    case TangentStrategy::kBisect:
    case TangentStrategy::kBisectLimited:
      for (size_t i = first; i < last; ++i) {
        faq_handles(options.strategy, options.scale, p[prev_of(i)], p[i], p[next_of(i)], &hs->in[i],
                    &hs->out[i]);
        hs->in_set[i] = hs->out_set[i] = true;
      }
      break;
    case TangentStrategy::kCatmullRom: {
      // Non-uniform Catmull–Rom: the derivative at key i with respect to the knot parameter
      // (Barry & Goldman 1988; Yuksel, Schaefer & Keyser 2011), scaled by each side's interval.
      const std::vector<double> h = knot_intervals(p, closed, options.alpha);
      for (size_t i = first; i < last; ++i) {
        const double h0 = h[prev_of(i) % h.size()], h1 = h[i % h.size()];
        // Next to a repeated key the derivative is zero (two of its terms cancel exactly, the
        // third is 0/0 → 0); computed, the cancellation left a handle of 10⁻¹³ of the segment
        // in a direction of rounding, whose hook of curvature 10²⁶ the timing had to crawl.
        const bool repeated = p[prev_of(i)] == p[i] || p[next_of(i)] == p[i];
        const Vec3 v = repeated ? Vec3::Zero()
                                : Vec3((p[i] - p[prev_of(i)]) / h0 -
                                       (p[next_of(i)] - p[prev_of(i)]) / (h0 + h1) +
                                       (p[next_of(i)] - p[i]) / h1);
        hs->in[i] = options.scale * h0 * v / 3.0;
        hs->out[i] = options.scale * h1 * v / 3.0;
        hs->in_set[i] = hs->out_set[i] = true;
      }
      break;
    }
    case TangentStrategy::kKochanekBartels:
      // Kochanek & Bartels 1984, on uniform knots.
      for (size_t i = first; i < last; ++i) {
        const double t = keys[i].tension, c = keys[i].continuity, b = keys[i].bias;
        const Vec3 back = p[i] - p[prev_of(i)], ahead = p[next_of(i)] - p[i];
        const Vec3 incoming =
            (1 - t) * (1 - c) * (1 + b) / 2 * back + (1 - t) * (1 + c) * (1 - b) / 2 * ahead;
        const Vec3 outgoing =
            (1 - t) * (1 + c) * (1 + b) / 2 * back + (1 - t) * (1 - c) * (1 - b) / 2 * ahead;
        hs->in[i] = options.scale * incoming / 3.0;
        hs->out[i] = options.scale * outgoing / 3.0;
        hs->in_set[i] = hs->out_set[i] = true;
      }
      break;
    case TangentStrategy::kNatural:
      break;  // Solved globally in natural_handles().
  }
}

// Solves the tridiagonal system lower[i] x[i-1] + diag[i] x[i] + upper[i] x[i+1] = rhs[i]
// (Thomas algorithm; the system is diagonally dominant, so no pivoting is needed).
std::vector<Vec3> solve_tridiagonal(std::vector<double> lower, std::vector<double> diag,
                                    std::vector<double> upper, std::vector<Vec3> rhs) {
  const size_t n = diag.size();
  for (size_t i = 1; i < n; ++i) {
    const double m = lower[i] / diag[i - 1];
    diag[i] -= m * upper[i - 1];
    rhs[i] -= m * rhs[i - 1];
  }
  std::vector<Vec3> x(n);
  x[n - 1] = rhs[n - 1] / diag[n - 1];
  for (size_t i = n - 1; i-- > 0;) x[i] = (rhs[i] - upper[i] * x[i + 1]) / diag[i];
  return x;
}

// The C2 cubic spline's key derivatives D_i with respect to the knot parameter (segment i spans
// an interval h_i of it, so on segment i dB/du = h_i·dB/dτ and the handles are h_i·D/3):
// h_i D_{i-1} + 2(h_{i-1} + h_i) D_i + h_{i-1} D_{i+1}
//   = 3 (h_i (p_i - p_{i-1}) / h_{i-1} + h_{i-1} (p_{i+1} - p_i) / h_i),
// with 2 D_0 + D_1 = 3 (p_1 - p_0) / h_0 at a natural end (zero second derivative), and the
// cyclic system (Sherman–Morrison) for closed paths. A key's own tangent T is a derivative per
// unit u, so it fixes D = T/h on each side: T/h_{i-1} for the segment arriving, T/h_i for the
// one leaving. Those known values move to the right-hand side of the neighbours' equations, so
// the neighbours stay C2 whatever the knot spacing; a key that fixes only one side
// (tangent_in or tangent_out) ends the spline on its other side with a natural condition.
void natural_handles(const std::vector<Keyframe>& keys, const std::vector<Vec3>& p, bool closed,
                     const TangentOptions& options, Handles* hs) {
  const size_t n = p.size();
  const std::vector<double> h = knot_intervals(p, closed, options.alpha);
  const auto interval = [&](size_t segment) { return h[segment % h.size()]; };
  const auto prev_of = [&](size_t i) { return (i + n - 1) % n; };
  const auto next_of = [&](size_t i) { return (i + 1) % n; };
  // The key's given derivative per unit u on the arriving (in) and leaving (out) side.
  const auto given_in = [&](size_t i) -> std::optional<Vec3> {
    return keys[i].tangent_in ? keys[i].tangent_in : keys[i].tangent;
  };
  const auto given_out = [&](size_t i) -> std::optional<Vec3> {
    return keys[i].tangent_out ? keys[i].tangent_out : keys[i].tangent;
  };
  std::vector<double> lower(n, 0.0), diag(n, 1.0), upper(n, 0.0);
  std::vector<Vec3> rhs(n, Vec3::Zero());
  for (size_t i = 0; i < n; ++i) {
    const bool has_prev = closed || i > 0, has_next = closed || i + 1 < n;
    const bool free_in = has_prev && !given_in(i), free_out = has_next && !given_out(i);
    const size_t ip = prev_of(i), in = next_of(i);
    if (free_in && free_out) {
      const double h0 = interval(ip), h1 = interval(i);
      lower[i] = h1;
      diag[i] = 2.0 * (h0 + h1);
      upper[i] = h0;
      rhs[i] = 3.0 * (h1 * (p[i] - p[ip]) / h0 + h0 * (p[in] - p[i]) / h1);
    } else if (!free_in && !free_out) {
      continue;  // Fixed on every side it has: D_i is not used (the key's tangent gives both).
    } else if (!has_prev || !has_next) {
      if (options.ends == EndCondition::kClamped) continue;  // D = 0: a zero-length handle.
      if (free_out) {
        diag[i] = 2.0;
        upper[i] = 1.0;
        rhs[i] = 3.0 * (p[in] - p[i]) / interval(i);
      } else {
        lower[i] = 1.0;
        diag[i] = 2.0;
        rhs[i] = 3.0 * (p[i] - p[ip]) / interval(ip);
      }
    } else if (free_out) {  // Only the arriving side is given: a natural start on the other.
      diag[i] = 2.0;
      upper[i] = 1.0;
      rhs[i] = 3.0 * (p[in] - p[i]) / interval(i);
    } else {  // Only the leaving side is given: a natural end on the arriving side.
      lower[i] = 1.0;
      diag[i] = 2.0;
      rhs[i] = 3.0 * (p[i] - p[ip]) / interval(ip);
    }
  }
  // Known derivatives of the neighbours into the right-hand side: row i's lower coefficient
  // multiplies the leaving derivative of key i-1 (over segment i-1), its upper coefficient the
  // arriving derivative of key i+1 (over segment i).
  for (size_t i = 0; i < n; ++i) {
    const size_t ip = prev_of(i), in = next_of(i);
    if (lower[i] != 0.0 && (closed || i > 0)) {
      if (const auto t = given_out(ip)) {
        rhs[i] -= lower[i] * (*t / interval(ip));
        lower[i] = 0.0;
      }
    }
    if (upper[i] != 0.0 && (closed || i + 1 < n)) {
      if (const auto t = given_in(in)) {
        rhs[i] -= upper[i] * (*t / interval(i));
        upper[i] = 0.0;
      }
    }
  }
  std::vector<Vec3> d;
  if (!closed || n < 3) {
    // Two keys in a loop: both cyclic couplings of a row point at the other key.
    if (closed) {
      upper[0] += lower[0];
      lower[1] += upper[1];
    }
    lower[0] = 0.0;
    upper[n - 1] = 0.0;
    d = solve_tridiagonal(lower, diag, upper, rhs);
  } else {
    // Cyclic tridiagonal (corners lower[0] = alpha, upper[n-1] = beta): A = T' + u vᵀ with
    // u = (gamma, 0, ..., beta), v = (1, 0, ..., alpha/gamma), then Sherman–Morrison
    // (Numerical Recipes, 2.7).
    const double corner_top = lower[0], corner_bottom = upper[n - 1];
    const double gamma = -diag[0];
    std::vector<double> dd = diag;
    dd[0] -= gamma;
    dd[n - 1] -= corner_top * corner_bottom / gamma;
    std::vector<double> lo = lower, up = upper;
    lo[0] = 0.0;
    up[n - 1] = 0.0;
    const std::vector<Vec3> y = solve_tridiagonal(lo, dd, up, rhs);
    std::vector<Vec3> uvec(n, Vec3::Zero());
    uvec[0] = Vec3::Constant(gamma);
    uvec[n - 1] = Vec3::Constant(corner_bottom);
    const std::vector<Vec3> z = solve_tridiagonal(lo, dd, up, uvec);
    const double vz_den = 1.0 + z[0].x() + corner_top / gamma * z[n - 1].x();
    d.resize(n);
    for (int axis = 0; axis < 3; ++axis) {
      const double vy = y[0][axis] + corner_top / gamma * y[n - 1][axis];
      const double f = vy / vz_den;
      for (size_t i = 0; i < n; ++i) d[i][axis] = y[i][axis] - f * z[i].x();
    }
  }
  // Handles scaled as for every strategy (scale 1 keeps the C2 spline); a key's own tangent
  // replaces them afterwards.
  for (size_t i = 0; i < n; ++i) {
    const bool has_prev = closed || i > 0, has_next = closed || i + 1 < n;
    if (has_prev) hs->in[i] = options.scale * interval(prev_of(i)) * d[i] / 3.0;
    if (has_next) hs->out[i] = options.scale * interval(i) * d[i] / 3.0;
    hs->in_set[i] = hs->out_set[i] = true;
  }
}

}  // namespace

std::string_view strategy_name(TangentStrategy strategy) noexcept {
  for (const auto& [s, name] : kNames)
    if (s == strategy) return name;
  return "unknown";
}

std::optional<TangentStrategy> parse_strategy(std::string_view name) noexcept {
  for (const auto& [s, n] : kNames)
    if (n == name) return s;
  return std::nullopt;
}

const std::vector<TangentStrategy>& all_strategies() {
  static const std::vector<TangentStrategy> all = [] {
    std::vector<TangentStrategy> v;
    for (const auto& entry : kNames) v.push_back(entry.first);
    return v;
  }();
  return all;
}

Result<Path> build_path(const std::vector<Keyframe>& keys_in, bool closed,
                        const TangentOptions& options) {
  if (keys_in.empty())
    return Error::at(ErrorCode::kInvalidInput, Location::option("keyframes"),
                     "expected at least 1 keyframe, got 0");
  std::vector<Keyframe> keys = keys_in;
  // A closed path whose last key repeats the first means the same point, not a zero-length
  // closing segment.
  if (closed && keys.size() > 1 && keys.back().position == keys.front().position) keys.pop_back();
  const size_t n = keys.size();
  std::vector<Vec3> p(n);
  for (size_t i = 0; i < n; ++i) p[i] = keys[i].position;
  if (n == 1) return Path(std::vector<BezierCurve>{BezierCurve({p[0]})}, closed);

  Handles hs{std::vector<Vec3>(n, Vec3::Zero()), std::vector<Vec3>(n, Vec3::Zero()),
             std::vector<bool>(n, false), std::vector<bool>(n, false)};
  if (options.strategy == TangentStrategy::kNatural) {
    natural_handles(keys, p, closed, options, &hs);
    // At a repeated key the C2 spline's derivative is zero in the limit of its interval going
    // to zero; solved, it was 10⁻¹³ of the chords in a direction of rounding: a hook whose
    // curvature the timing crawled for 10⁹ s. Such handles (under 10⁻⁹ of the longer chord
    // next to the key) are that zero.
    for (size_t i = 0; i < n; ++i) {
      const size_t before = (i + n - 1) % n, after = (i + 1) % n;
      const bool has_before = closed || i > 0, has_after = closed || i + 1 < n;
      const bool repeated = (has_before && p[before] == p[i]) || (has_after && p[after] == p[i]);
      if (!repeated) continue;
      const double chord = std::max(has_before ? (p[i] - p[before]).norm() : 0.0,
                                    has_after ? (p[after] - p[i]).norm() : 0.0);
      if (hs.in[i].norm() <= 1e-9 * chord) hs.in[i].setZero();
      if (hs.out[i].norm() <= 1e-9 * chord) hs.out[i].setZero();
    }
  } else {
    interior_handles(keys, p, closed, options, &hs);
  }

  // A key's own tangent is the Hermite derivative per unit u: handles at ±tangent/3.
  for (size_t i = 0; i < n; ++i) {
    const Keyframe& k = keys[i];
    if (k.tangent) {
      hs.in[i] = hs.out[i] = *k.tangent / 3.0;
      hs.in_set[i] = hs.out_set[i] = true;
    }
    if (k.tangent_in) hs.in[i] = *k.tangent_in / 3.0, hs.in_set[i] = true;
    if (k.tangent_out) hs.out[i] = *k.tangent_out / 3.0, hs.out_set[i] = true;
  }

  const size_t segments = closed ? n : n - 1;
  std::vector<std::array<Vec3, 4>> cp(segments);
  for (size_t i = 0; i < segments; ++i) {
    const size_t j = (i + 1) % n;
    cp[i] = {p[i], p[i] + hs.out[i], p[j] - hs.in[j], p[j]};
  }
  if (!closed) {
    // Open ends: natural gives h1 = (p0 + h2) / 2 (zero curvature), mirrored at the last key;
    // clamped leaves the zero-length handle. With two keys both ends are natural at once:
    // h1 = (2 p0 + p1) / 3, h2 = (p0 + 2 p1) / 3.
    const bool natural = options.ends == EndCondition::kNatural;
    auto& first = cp.front();
    auto& last = cp.back();
    if (!hs.out_set[0] && !hs.in_set[n - 1] && segments == 1 && natural) {
      first[1] = (2.0 * p[0] + p[1]) / 3.0;
      first[2] = (p[0] + 2.0 * p[1]) / 3.0;
    } else {
      if (!hs.out_set[0] && natural) first[1] = 0.5 * (first[0] + first[2]);
      if (!hs.in_set[n - 1] && natural) last[2] = 0.5 * (last[3] + last[1]);
    }
  }
  std::vector<BezierCurve> curves;
  curves.reserve(segments);
  for (const auto& c : cp) curves.emplace_back(std::vector<Vec3>(c.begin(), c.end()));
  return Path(std::move(curves), closed);
}

}  // namespace flightpath

// Segments on a line: straight runs and reversals (see path_lines.hpp).
#include "runtime/path_lines.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flightpath::detail {

namespace {

// The direction of the line a segment's control points lie on (from the first to the farthest
// one), or zero when they are not on one line to 16 units in the last place of their size, or
// all coincide.
Vec3 line_direction(const std::vector<Vec3>& p) noexcept {
  Vec3 d = Vec3::Zero();
  double size = 0.0;
  for (const Vec3& q : p) {
    size = std::max(size, q.cwiseAbs().maxCoeff());
    if ((q - p.front()).squaredNorm() > d.squaredNorm()) d = q - p.front();
  }
  if (!(d.squaredNorm() > 0.0)) return Vec3::Zero();
  const double off = 16.0 * std::numeric_limits<double>::epsilon() * size * d.norm();
  for (const Vec3& q : p)
    if (!((q - p.front()).cross(d).norm() <= off)) return Vec3::Zero();
  return d;
}

// The simple roots in (0, 1) of the polynomial with Bernstein coefficients b (degree
// b.size() − 1), where it changes sign, appended to `out` in increasing order. Degrees ≤ 2 in
// closed form (a cubic's derivative: two reversals can be as close as rounding); higher ones
// bracketed on 4096 spans of de Casteljau values and halved to the rounding of t.
void sign_changes(const std::vector<double>& b, std::vector<double>* out) {
  const std::size_t n = b.size();
  if (n == 2) {
    if ((b[0] < 0.0) != (b[1] < 0.0) && b[0] != 0.0 && b[1] != 0.0)
      out->push_back(b[0] / (b[0] - b[1]));
    return;
  }
  if (n == 3) {
    // b₀(1−t)² + 2b₁t(1−t) + b₂t² = a·t² + 2h·t + b₀, a = b₀ − 2b₁ + b₂, h = b₁ − b₀.
    const double a = b[0] - 2.0 * b[1] + b[2], h = b[1] - b[0], c = b[0];
    double r[2];
    int count = 0;
    if (a == 0.0) {
      if (h != 0.0) r[count++] = -c / (2.0 * h);
    } else {
      const double disc = h * h - a * c;
      if (!(disc > 0.0)) return;  // No root, or a double one: no change of sign.
      // The form without cancellation (Numerical Recipes §5.6).
      const double q = -(h + std::copysign(std::sqrt(disc), h));
      r[count++] = q / a;
      if (q != 0.0) r[count++] = c / q;
    }
    std::sort(r, r + count);
    for (int k = 0; k < count; ++k)
      if (r[k] > 0.0 && r[k] < 1.0) out->push_back(r[k]);
    return;
  }
  std::vector<double> work(n);
  const auto at = [&](double t) {
    std::copy(b.begin(), b.end(), work.begin());
    for (std::size_t r = n - 1; r > 0; --r)
      for (std::size_t k = 0; k < r; ++k) work[k] = (1 - t) * work[k] + t * work[k + 1];
    return work[0];
  };
  constexpr int kSpans = 4096;
  double t0 = 0.0, f0 = at(0.0);
  for (int k = 1; k <= kSpans; ++k) {
    const double t1 = static_cast<double>(k) / kSpans, f1 = at(t1);
    if ((f0 < 0.0 && f1 > 0.0) || (f0 > 0.0 && f1 < 0.0)) {
      double lo = t0, hi = t1;
      for (int it = 0; it < 80 && hi - lo > 4 * std::numeric_limits<double>::epsilon(); ++it) {
        const double mid = 0.5 * (lo + hi), fm = at(mid);
        ((fm < 0.0) == (f0 < 0.0) && fm != 0.0 ? lo : hi) = mid;
      }
      const double t = 0.5 * (lo + hi);
      if (t > 0.0 && t < 1.0) out->push_back(t);
    }
    if (f1 != 0.0) t0 = t1, f0 = f1;
  }
}

}  // namespace

bool runs_straight(const Path& path, int segment) noexcept {
  if (segment < 0 || segment >= path.segment_count()) return false;
  const std::vector<Vec3>& p = path.segment(segment).control_points();
  const Vec3 d = line_direction(p);
  if (!(d.squaredNorm() > 0.0)) return false;
  for (std::size_t i = 1; i < p.size(); ++i)
    if ((p[i] - p[i - 1]).dot(d) < 0.0) return false;
  return true;
}

std::vector<double> reversals(const Path& path) {
  std::vector<double> u, steps, roots;
  for (int i = 0; i < path.segment_count(); ++i) {
    const std::vector<Vec3>& p = path.segment(i).control_points();
    const Vec3 d = line_direction(p);
    if (!(d.squaredNorm() > 0.0) || runs_straight(path, i)) continue;
    // The derivative along the line in Bernstein form: its coefficients are the steps between
    // control points (times the degree, which changes no sign).
    steps.clear();
    for (std::size_t k = 0; k + 1 < p.size(); ++k) steps.push_back((p[k + 1] - p[k]).dot(d));
    roots.clear();
    sign_changes(steps, &roots);
    for (double t : roots) u.push_back(i + t);
  }
  return u;
}

}  // namespace flightpath::detail

// Frames along a path, computed on a fine grid in s and stepped from the nearest grid node to
// each query by one more double reflection, so their accuracy does not depend on the sampling.
#include "flightpath/build/frames.hpp"

#include <algorithm>
#include <cmath>

namespace flightpath {
namespace {

// Any unit vector perpendicular to t.
Vec3 perpendicular(const Vec3& t) {
  const Vec3 a = std::abs(t.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return t.cross(a).normalized();
}

// The component of v perpendicular to unit t, normalized; `fallback` when it vanishes.
Vec3 project_perpendicular(const Vec3& v, const Vec3& t, const Vec3& fallback) {
  const Vec3 p = v - v.dot(t) * t;
  const double n = p.norm();
  return n > 1e-9 * std::max(v.norm(), 1e-300) ? Vec3(p / n) : fallback;
}

// Double reflection (Wang et al. 2008, algorithm 1): carries the unit normal r from (x0, t0) to
// (x1, t1) with fourth-order accuracy of the rotation-minimizing frame.
Vec3 double_reflection(const Vec3& x0, const Vec3& t0, const Vec3& r0, const Vec3& x1,
                       const Vec3& t1) {
  const Vec3 v1 = x1 - x0;
  const double c1 = v1.dot(v1);
  Vec3 r_l = r0, t_l = t0;
  if (c1 > 0.0) {
    r_l = r0 - (2.0 / c1) * v1.dot(r0) * v1;
    t_l = t0 - (2.0 / c1) * v1.dot(t0) * v1;
  }
  const Vec3 v2 = t1 - t_l;
  const double c2 = v2.dot(v2);
  Vec3 r1 = c2 > 0.0 ? Vec3(r_l - (2.0 / c2) * v2.dot(r_l) * v2) : r_l;
  return project_perpendicular(r1, t1, perpendicular(t1));
}

// Monotone C1 Hermite interpolation of values over increasing positions (Steffen 1990).
double hermite(const std::vector<double>& x, const std::vector<double>& y, double at) {
  const size_t n = x.size();
  if (n == 0) return 0.0;
  if (n == 1 || at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  size_t i = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin()) - 1;
  while (i + 1 < n && x[i + 1] <= x[i]) ++i;  // Skip zero-length gaps (repeated keys).
  if (i + 1 >= n) return y.back();
  const auto slope = [&](size_t k) {
    if (k == 0 || k + 1 >= n || x[k + 1] <= x[k] || x[k] <= x[k - 1]) return 0.0;
    const double h0 = x[k] - x[k - 1], h1 = x[k + 1] - x[k];
    const double d0 = (y[k] - y[k - 1]) / h0, d1 = (y[k + 1] - y[k]) / h1;
    const double p = (d0 * h1 + d1 * h0) / (h0 + h1);
    const double sign = (d0 > 0) - (d0 < 0) + (d1 > 0) - (d1 < 0);
    return sign * std::min({std::abs(d0), std::abs(d1), 0.5 * std::abs(p)});
  };
  const double h = x[i + 1] - x[i], f = (at - x[i]) / h;
  const double m0 = slope(i) * h, m1 = slope(i + 1) * h;
  const double h00 = (1 + 2 * f) * (1 - f) * (1 - f), h10 = f * (1 - f) * (1 - f);
  const double h01 = f * f * (3 - 2 * f), h11 = f * f * (f - 1);
  return h00 * y[i] + h10 * m0 + h01 * y[i + 1] + h11 * m1;
}

// Rotates v about unit axis by angle (radians), right-handed.
Vec3 rotate(const Vec3& v, const Vec3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis) * v;
}

}  // namespace

Result<std::vector<Eigen::Quaterniond>> compute_orientations(
    const ArcLengthMap& map, const std::vector<double>& s, const std::vector<double>& speed,
    const std::vector<double>& key_s, const std::vector<double>& key_roll_degrees,
    const FrameOptions& o) {
  using Mode = FrameOptions::Mode;
  std::vector<Eigen::Quaterniond> out;
  if (o.mode == Mode::kNone) return out;
  if (o.mode == Mode::kBank && speed.size() != s.size())
    return Error::at(ErrorCode::kInvalidInput, Location::option("frames.mode"),
                     "\"bank\" needs a timed path (\"timing\" or keyframe times) for its speeds");
  const Path& path = map.path();
  const double L = map.length();
  const Vec3 world_up = o.up.norm() > 0 ? Vec3(o.up.normalized()) : Vec3::UnitZ();

  // The grid: 32 steps per segment, at least 1024 in all, uniform in s.
  const size_t grid_n = std::max<size_t>(1024, 32 * static_cast<size_t>(path.segment_count())) + 1;
  std::vector<double> gs(grid_n), gu(grid_n);
  for (size_t j = 0; j < grid_n; ++j) gs[j] = L * static_cast<double>(j) / (grid_n - 1);
  map.parameters_at(gs, gu);
  std::vector<Vec3> gx(grid_n), gt(grid_n), gr(grid_n);
  for (size_t j = 0; j < grid_n; ++j) {
    gx[j] = path.position(gu[j]);
    gt[j] = path.tangent(gu[j]);
  }
  // The up axis r of the frame at each grid node.
  const auto binormal = [&](size_t j, Vec3* b) {
    const Vec3 d1 = path.derivative(gu[j], 1), d2 = path.derivative(gu[j], 2);
    const Vec3 c = d1.cross(d2);
    const double speed3 = std::pow(d1.norm(), 3);
    if (!(speed3 > 0) || !(c.norm() / speed3 * L > 1e-6)) return false;
    *b = c.normalized();
    return true;
  };
  Vec3 start_up = project_perpendicular(world_up, gt[0], perpendicular(gt[0]));
  if (o.mode == Mode::kFrenet) {
    // Start with the first binormal along the path, so a straight beginning does not jump when
    // the curve starts to turn.
    Vec3 b;
    for (size_t j = 0; j < grid_n; ++j)
      if (binormal(j, &b)) {
        start_up = project_perpendicular(b, gt[0], start_up);
        break;
      }
  }
  gr[0] = start_up;
  for (size_t j = 1; j < grid_n; ++j) {
    const Vec3 carried = double_reflection(gx[j - 1], gt[j - 1], gr[j - 1], gx[j], gt[j]);
    switch (o.mode) {
      case Mode::kRmf:
        gr[j] = carried;
        break;
      case Mode::kFrenet: {
        // Up = binormal t × n, n toward the centre of curvature; where the curve is straight
        // the carried frame continues, and the sign follows the previous node (no flips at
        // inflections).
        Vec3 b;
        Vec3 r = binormal(j, &b) ? project_perpendicular(b, gt[j], carried) : carried;
        if (r.dot(gr[j - 1]) < 0) r = -r;
        gr[j] = r;
        break;
      }
      default: {  // kUp, kBank: level to the world up; near vertical the carried frame continues.
        const Vec3 right = gt[j].cross(world_up);
        const double n = right.norm();
        const Vec3 level = n > 1e-6 ? Vec3((right / n).cross(gt[j])) : carried;
        // Blend into the carried frame as the tangent nears vertical, so there is no jump.
        const double w = std::clamp((n - 1e-6) / 0.05, 0.0, 1.0);
        gr[j] = project_perpendicular(w * level + (1 - w) * carried, gt[j], carried);
        break;
      }
    }
  }
  // Closed RMF: the frame comes back turned by the loop's twist; spread it evenly along s.
  double seam_twist = 0.0;
  if (o.mode == Mode::kRmf && path.closed() && L > 0) {
    const Vec3 back =
        double_reflection(gx[grid_n - 1], gt[grid_n - 1], gr[grid_n - 1], gx[0], gt[0]);
    seam_twist = std::atan2(back.cross(gr[0]).dot(gt[0]), back.dot(gr[0]));
  }

  out.resize(s.size());
  size_t j = 0;
  std::vector<double> uq(s.size());
  map.parameters_at(s, uq);
  for (size_t k = 0; k < s.size(); ++k) {
    const double sk = std::clamp(s[k], 0.0, L);
    while (j + 1 < grid_n && gs[j + 1] <= sk) ++j;
    const Vec3 x = path.position(uq[k]), t = path.tangent(uq[k]);
    Vec3 r = double_reflection(gx[j], gt[j], gr[j], x, t);
    double roll = 0.0;
    if (!key_roll_degrees.empty()) roll += hermite(key_s, key_roll_degrees, sk) * M_PI / 180.0;
    if (seam_twist != 0.0) roll += seam_twist * sk / L;
    if (o.mode == Mode::kBank) {
      // Coordinated turn: tan(φ) = v² κ / g, towards the centre of the turn.
      const double u = uq[k];
      const Vec3 d1 = path.derivative(u, 1), d2 = path.derivative(u, 2);
      const double v2 = d1.squaredNorm();
      Vec3 normal_accel = v2 > 0 ? Vec3((d2 - d2.dot(d1) / v2 * d1) / v2) : Vec3::Zero();
      const double kappa = normal_accel.norm();
      const Vec3 right = t.cross(r);
      const double side = normal_accel.dot(-right) >= 0 ? -1.0 : 1.0;
      const double phi = std::min(std::atan(speed[k] * speed[k] * kappa / o.gravity),
                                  o.max_bank_degrees * M_PI / 180.0);
      roll += side * phi;
    }
    if (roll != 0.0) r = rotate(r, t, roll);
    // Columns: local X = right, local Y = up, local Z = -forward.
    Eigen::Matrix3d m;
    const Vec3 right = t.cross(r).normalized();
    const Vec3 up = (-t).cross(right).normalized();
    m.col(0) = right;
    m.col(1) = up;
    m.col(2) = -t;
    Eigen::Quaterniond q(m);
    q.normalize();
    if (k > 0 && q.coeffs().dot(out[k - 1].coeffs()) < 0) q.coeffs() = -q.coeffs();
    out[k] = q;
  }
  return out;
}

}  // namespace flightpath

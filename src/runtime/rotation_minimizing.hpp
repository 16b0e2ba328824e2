// The rotation-minimizing frame's one step, shared by the frame track's build (which carries
// the frame along its grid) and its queries (which carry it from a grid node to any s).
#pragma once

#include <algorithm>
#include <cmath>

#include "flightpath/runtime/vec3.hpp"

namespace flightpath::detail {

/// Any unit vector perpendicular to the unit vector t.
inline Vec3 any_perpendicular(const Vec3& t) noexcept {
  const Vec3 a = std::abs(t.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return t.cross(a).normalized();
}

/// The component of v perpendicular to unit t, normalized; `fallback` where it vanishes.
inline Vec3 perpendicular_part(const Vec3& v, const Vec3& t, const Vec3& fallback) noexcept {
  const Vec3 p = v - v.dot(t) * t;
  const double n = p.norm();
  return n > 1e-9 * std::max(v.norm(), 1e-300) ? Vec3(p / n) : fallback;
}

/// The same with any perpendicular as the fallback, computed only when needed.
inline Vec3 perpendicular_part(const Vec3& v, const Vec3& t) noexcept {
  const Vec3 p = v - v.dot(t) * t;
  const double n = p.norm();
  return n > 1e-9 * std::max(v.norm(), 1e-300) ? Vec3(p / n) : any_perpendicular(t);
}

/// Double reflection (Wang, Jüttler, Zheng & Liu 2008, algorithm 1): carries the unit normal r0
/// at (x0, t0) to (x1, t1), fourth-order accurate for the rotation-minimizing frame. With
/// x1 = x0 (a corner) it is the least rotation taking t0 to t1. A reflection whose vector is at
/// the level of rounding is skipped: its direction would be noise, and the reflection with it.
inline Vec3 double_reflection(const Vec3& x0, const Vec3& t0, const Vec3& r0, const Vec3& x1,
                              const Vec3& t1) noexcept {
  const Vec3 v1 = x1 - x0;
  const double c1 = v1.dot(v1);
  const double scale = 1e-11 * (x0.lpNorm<Eigen::Infinity>() + x1.lpNorm<Eigen::Infinity>());
  Vec3 r_l = r0, t_l = t0;
  if (c1 > scale * scale && c1 > 0.0) {
    r_l = r0 - (2.0 / c1) * v1.dot(r0) * v1;
    t_l = t0 - (2.0 / c1) * v1.dot(t0) * v1;
  }
  const Vec3 v2 = t1 - t_l;
  const double c2 = v2.dot(v2);
  const Vec3 r1 = c2 > 1e-20 ? Vec3(r_l - (2.0 / c2) * v2.dot(r_l) * v2) : r_l;
  return perpendicular_part(r1, t1);
}

/// The signed angle (radians, in (−π, π]) that turns unit a into unit b about unit axis t
/// (a and b perpendicular to t), right-handed.
inline double angle_about(const Vec3& a, const Vec3& b, const Vec3& t) noexcept {
  return std::atan2(a.cross(b).dot(t), a.dot(b));
}

}  // namespace flightpath::detail

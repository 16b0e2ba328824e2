// Frame track queries: find the node, carry its frame by the least rotation between tangents,
// turn it by the interpolated twist (which also holds the least rotation's own drift from the
// RMF).
#include "flightpath/runtime/frame_track.hpp"

#include <algorithm>
#include <cmath>

#include "detail/numerics.hpp"
#include "runtime/lanes.hpp"
#include "runtime/rotation_minimizing.hpp"

namespace flightpath {

namespace {

// The least rotation taking unit a to unit b, [1 + a·b, a × b] normalized (half the angle
// between them); a and b must not be opposite.
Eigen::Quaterniond least_rotation(const Vec3& a, const Vec3& b) noexcept {
  const Vec3 axis = a.cross(b);
  Eigen::Quaterniond q(1.0 + a.dot(b), axis.x(), axis.y(), axis.z());
  q.normalize();
  return q;
}

double wrap_angle(double a) noexcept {
  constexpr double kPi = 3.14159265358979323846;
  return a - 2 * kPi * std::round(a / (2 * kPi));
}

}  // namespace

FrameTrack::FrameTrack(Mode mode, std::vector<Node> nodes)
    : mode_(nodes.empty() ? Mode::kNone : mode), nodes_(std::move(nodes)) {
  const std::size_t n = nodes_.size();
  s_.reserve(n);
  up_.reserve(n);
  carry_.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const Node& a = nodes_[j];
    s_.push_back(a.s);
    up_.push_back(std::cos(a.twist) * a.normal + std::sin(a.twist) * a.tangent.cross(a.normal));
    Carry& c = carry_[j];
    double rise = 0.0, m0 = 0.0, m1 = 0.0;
    c.tangent = a.tangent;
    c.s = a.s;
    if (j + 1 < n && nodes_[j + 1].s - a.s > 0.0) {
      const Node& b = nodes_[j + 1];
      c.h = b.s - a.s;
      c.inv_h = 1.0 / c.h;
      // Tangents nearly opposite at two neighbouring nodes (a hairpin the grid's refinement
      // could not split): the double reflection carries the frame there.
      c.least = a.tangent.dot(b.tangent) > -0.9;
      rise = b.twist - a.twist;
      m0 = a.twist_slope;
      m1 = b.twist_slope;
    }
    if (c.least && c.h > 0.0) {
      const Node& b = nodes_[j + 1];
      // Between the nodes the frame is the node's frame carried by the least rotation from its
      // tangent to the current one, turned about the tangent by δ(s). The least rotation is not
      // the RMF: it turns about the tangent relative to the RMF by φ(s), which vanishes with its
      // first two derivatives at the node (φ ≈ (t × t′)·t″ s³/12), so φ ≈ Φ·f³ with Φ its value
      // at the next node, measured here from the stored frames. δ = the twist's Hermite plus
      // Φ·f³ is again a cubic Hermite (end value and end slope raised by Φ and 3Φ/h): the frame
      // equals both nodes' frames exactly, and its rate about the tangent matches the twist's
      // at both ends up to the O(h³) remainder of φ.
      const Eigen::Quaterniond carried = least_rotation(a.tangent, b.tangent) * a.orientation;
      Eigen::Quaterniond rest = carried.conjugate() * b.orientation;  // About local Z.
      if (rest.w() < 0.0) rest.coeffs() = -rest.coeffs();
      const double turn = 2.0 * std::atan2(-rest.z(), rest.w());  // About local −Z.
      const double phi = wrap_angle(turn - rise);
      rise += phi;
      m1 += 3.0 * phi / c.h;
    }
    // Queries turn by δ through y = tan(δ/4), itself a cubic Hermite in f = (s − s_j)/h with
    // the end values and slopes of δ's (dy/dδ = (1 + y²)/4): [1 − y², 2y] is the half-angle
    // rotation by exactly 4·atan(y) up to scale, with no cosine, sine or square root, and
    // 4·atan(y) matches δ's values and slopes at both nodes (C1 still).
    c.y1 = std::tan(0.25 * rise);
    c.a0 = 0.25 * c.h * m0;
    c.a1 = 0.25 * c.h * m1 * (1.0 + c.y1 * c.y1);
    const Eigen::Quaterniond& q = a.orientation;
    c.q[0] = q.w(), c.q[1] = q.x(), c.q[2] = q.y(), c.q[3] = q.z();
    c.p[0] = q.z(), c.p[1] = -q.y(), c.p[2] = q.x(), c.p[3] = -q.w();
  }
}

namespace {

// cos and sin of a small angle by their Taylor series (error below 1e-16 for |a| ≤ 0.25,
// where the grid keeps the twist gained since a node), else by the library. The factors are
// reciprocals, so the series costs multiplications only.
inline void cos_sin(double a, double* c, double* s) noexcept {
  if (std::abs(a) > 0.25) {
    *c = std::cos(a);
    *s = std::sin(a);
    return;
  }
  constexpr double k12 = 1.0 / 12, k30 = 1.0 / 30, k56 = 1.0 / 56, k90 = 1.0 / 90, k132 = 1.0 / 132;
  constexpr double k6 = 1.0 / 6, k20 = 1.0 / 20, k42 = 1.0 / 42, k72 = 1.0 / 72, k110 = 1.0 / 110,
                   k156 = 1.0 / 156;
  const double a2 = a * a;
  *c = 1 - a2 * 0.5 *
               (1 - a2 * k12 * (1 - a2 * k30 * (1 - a2 * k56 * (1 - a2 * k90 * (1 - a2 * k132)))));
  *s = a * (1 - a2 * k6 *
                    (1 - a2 * k20 *
                             (1 - a2 * k42 * (1 - a2 * k72 * (1 - a2 * k110 * (1 - a2 * k156))))));
}

}  // namespace

std::size_t FrameTrack::node_index(double s, std::size_t hint) const noexcept {
  bool searched;
  return find_node(s, hint, &searched);
}

std::size_t FrameTrack::find_node(double s, std::size_t hint, bool* searched) const noexcept {
  *searched = false;
  const std::size_t n = s_.size();
  if (n == 0 || !(s > s_[0])) {
    // At s_0 itself a duplicate node (a zero-length first join) is skipped like any other.
    std::size_t j = 0;
    while (j + 1 < n && s_[j + 1] <= s) ++j;
    return j;
  }
  std::size_t j = hint < n ? hint : 0;
  if (s_[j] <= s) {
    // Sorted queries move forward a node or two at a time; anything else searches.
    for (int steps = 0; steps < 4 && j + 1 < n && s_[j + 1] <= s; ++steps) ++j;
    if (j + 1 >= n || s_[j + 1] > s) return j;
  }
  *searched = true;
  const auto it = std::upper_bound(s_.begin(), s_.end(), s);
  return static_cast<std::size_t>(it - s_.begin()) - 1;
}

double FrameTrack::twist_at(double s) const noexcept {
  if (nodes_.empty()) return 0.0;
  const std::size_t j = node_index(s);
  const Node& a = nodes_[j];
  if (j + 1 >= nodes_.size()) return a.twist;
  const Node& b = nodes_[j + 1];
  const double h = b.s - a.s;
  if (!(h > 0.0)) return a.twist;
  const double f = std::clamp((s - a.s) / h, 0.0, 1.0);
  return detail::hermite(a.twist, b.twist, a.twist_slope, b.twist_slope, h, f);
}

Vec3 FrameTrack::up_at(std::size_t j, double s, const Vec3& x, const Vec3& t) const noexcept {
  const Node& a = nodes_[j];
  // Double reflection is a rotation: carrying the node's up equals carrying its RMF normal and
  // turning by the node's twist. What is left is the twist θ gained between the node and s
  // (the double reflection follows the RMF itself: no least-rotation drift to add).
  const Vec3 r = detail::double_reflection(a.position, a.tangent, up_[j], x, t);
  const Carry& k = carry_[j];
  const double f = std::clamp((s - k.s) * k.inv_h, 0.0, 1.0);
  const double delta = k.h > 0.0 ? detail::hermite(0.0, nodes_[j + 1].twist - a.twist,
                                                   a.twist_slope, nodes_[j + 1].twist_slope, k.h, f)
                                 : 0.0;
  if (delta == 0.0) return r;
  double c, sn;
  cos_sin(delta, &c, &sn);
  // r is perpendicular to the unit t: turning it about t keeps it unit.
  return c * r + sn * t.cross(r);
}

Eigen::Quaterniond FrameTrack::frame_quaternion(const Vec3& t, const Vec3& up,
                                                const Eigen::Quaterniond& reference) noexcept {
  // Columns: local X = right, local Y = up, local Z = back (−tangent).
  const Vec3 right = t.cross(up).normalized();
  Eigen::Matrix3d m;
  m.col(0) = right;
  m.col(1) = (-t).cross(right);
  m.col(2) = -t;
  Eigen::Quaterniond q(m);
  q.normalize();
  if (q.coeffs().dot(reference.coeffs()) < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

namespace {

constexpr int kLanes = 64;  // Samples a run computes at most.

// The frame at m ≤ kLanes samples (s[k], unit t[k]) of one node's interval, into out[k]; general[k]
// set where the least rotation does not apply (a tangent opposite the node's: a hairpin inside
// one grid interval, which the grid's refinement prevents). The node's frame turned by δ about
// its own tangent (local −Z) is cos(δ/2)·q + sin(δ/2)·p, here up to scale from y = tan(δ/4) (see
// the constructor); then the least rotation from the node's tangent a to t, [1 + a·t, a × t];
// normalized once at the end: one square root and one division. The samples are independent
// and the loops branch-free, so the compiler computes them in SIMD lanes at the width
// simd_width() chooses (lanes.hpp); a single query is a run of one, with the same operations in
// the same order, so the bits are the same either way. `Carry` is deduced: it is private.
template <int kPad, class Carry>
FLIGHTPATH_INLINE_KERNEL void carry_kernel(const Carry* carry, int m, const double* s,
                                           const Vec3* t, Eigen::Quaterniond* out, bool* general,
                                           bool* any_general) noexcept {
  const Carry& a = *carry;
  double sk[kLanes], tx[kLanes], ty[kLanes], tz[kLanes], dot[kLanes], w[kLanes], qx[kLanes],
      qy[kLanes], qz[kLanes], norm[kLanes], side[kLanes];
  for (int k = 0; k < m; ++k) {
    sk[k] = s[k];
    tx[k] = t[k].x();
    ty[k] = t[k].y();
    tz[k] = t[k].z();
  }
  // The run padded to whole vectors with copies of its last sample (lanes.hpp).
  const int lanes = detail::padded(m, kPad);
  for (int k = m; k < lanes; ++k) {
    sk[k] = sk[m - 1];
    tx[k] = tx[m - 1];
    ty[k] = ty[m - 1];
    tz[k] = tz[m - 1];
  }
  // f = (s − s_j)/h clamped to [0, 1], over arrays (a clamp inside the loop below would keep it
  // from vectorizing below AVX-512).
  double fs[kLanes];
  Eigen::Map<Eigen::ArrayXd> f_lanes(fs, lanes);
  f_lanes = ((Eigen::Map<const Eigen::ArrayXd>(sk, lanes) - a.s) * a.inv_h).max(0.0).min(1.0);
  const double ax = a.tangent.x(), ay = a.tangent.y(), az = a.tangent.z();
  const double a0 = a.a0, y1 = a.y1, a1 = a.a1;
  const double q0 = a.q[0], q1 = a.q[1], q2 = a.q[2], q3 = a.q[3];
  const double p0 = a.p[0], p1 = a.p[1], p2 = a.p[2], p3 = a.p[3];
  for (int k = 0; k < lanes; ++k) {
    const double d = ax * tx[k] + ay * ty[k] + az * tz[k];
    const double rw = 1.0 + d;
    const double rx = ay * tz[k] - az * ty[k], ry = az * tx[k] - ax * tz[k],
                 rz = ax * ty[k] - ay * tx[k];
    const double f = fs[k];
    const double g = 1.0 - f;
    const double y = f * g * g * a0 + f * f * ((3.0 - 2.0 * f) * y1 + (f - 1.0) * a1);
    const double c = 1.0 - y * y, sn = 2.0 * y;
    const double b0 = c * q0 + sn * p0, b1 = c * q1 + sn * p1;
    const double b2 = c * q2 + sn * p2, b3 = c * q3 + sn * p3;
    const double qw = rw * b0 - rx * b1 - ry * b2 - rz * b3;
    const double vx = rw * b1 + rx * b0 + ry * b3 - rz * b2;
    const double vy = rw * b2 - rx * b3 + ry * b0 + rz * b1;
    const double vz = rw * b3 + rx * b2 - ry * b1 + rz * b0;
    dot[k] = d;
    w[k] = qw, qx[k] = vx, qy[k] = vy, qz[k] = vz;
    norm[k] = qw * qw + vx * vx + vy * vy + vz * vz;
    // Unit length, in the node's hemisphere: consecutive nodes share one, so the sign never
    // jumps.
    side[k] = qw * q0 + vx * q1 + vy * q2 + vz * q3;
  }
  for (int k = 0; k < lanes; ++k) {
    const double inv = 1.0 / std::sqrt(norm[k]);
    const double scale = side[k] < 0.0 ? -inv : inv;
    w[k] *= scale;
    qx[k] *= scale;
    qy[k] *= scale;
    qz[k] *= scale;
  }
  for (int k = 0; k < m; ++k) {
    double* o = out[k].coeffs().data();  // [x, y, z, w].
    o[0] = qx[k];
    o[1] = qy[k];
    o[2] = qz[k];
    o[3] = w[k];
  }
  if (!a.least) {
    std::fill(general, general + m, true);
    *any_general = true;
    return;
  }
  int any = 0;
  for (int k = 0; k < m; ++k) {
    general[k] = !(dot[k] > -0.9);
    any |= general[k];
  }
  *any_general = any != 0;
}

FLIGHTPATH_SIMD_VARIANTS(carry_run, carry_kernel)

}  // namespace

Eigen::Quaterniond FrameTrack::orientation_from(std::size_t j, double s, const Vec3& x,
                                                const Vec3& t) const noexcept {
  Eigen::Quaterniond q;
  bool general, any;
  carry_run(&carry_[j], 1, &s, &t, &q, &general, &any);
  if (general) return frame_quaternion(t, up_at(j, s, x, t), nodes_[j].orientation);
  return q;
}

Eigen::Quaterniond FrameTrack::orientation(double s, const Vec3& x, const Vec3& t,
                                           std::size_t* hint) const noexcept {
  if (nodes_.empty()) return Eigen::Quaterniond::Identity();
  // A point path (one node) has one frame: its tangent anywhere else would be rounding noise.
  if (nodes_.size() == 1) return nodes_[0].orientation;
  const std::size_t j = node_index(s, hint ? *hint : 0);
  if (hint) *hint = j;
  return orientation_from(j, s, x, t);
}

std::size_t FrameTrack::orientations(Span<const double> s, Span<const Vec3> x, Span<const Vec3> t,
                                     std::size_t* hint,
                                     Span<Eigen::Quaterniond> out) const noexcept {
  const std::size_t n = std::min({s.size(), x.size(), t.size(), out.size()});
  if (nodes_.size() < 2) {
    for (std::size_t k = 0; k < n; ++k) out[k] = orientation(s[k], x[k], t[k]);
    return 0;
  }
  std::size_t searches = 0;
  const std::size_t nodes = s_.size();
  std::size_t j = hint && *hint < nodes ? *hint : 0;
  const auto in_interval = [&](std::size_t j, double sk) {
    return s_[j] <= sk && (j + 1 == nodes || sk < s_[j + 1]);
  };
  bool general[kLanes];
  for (std::size_t k = 0; k < n;) {
    // Most sorted queries stay in their node's interval: find_node() only when they leave it
    // (it gives the same node where this test holds). Then the run of queries in this interval.
    if (!in_interval(j, s[k])) {
      bool searched;
      j = find_node(s[k], j, &searched);
      searches += searched;
    }
    std::size_t end = k + 1;
    while (end < n && end - k < kLanes && in_interval(j, s[end])) ++end;
    const int m = static_cast<int>(end - k);
    bool any;
    carry_run(&carry_[j], m, &s[k], &t[k], &out[k], general, &any);
    for (int i = 0; any && i < m; ++i)
      if (general[i])
        out[k + i] = frame_quaternion(t[k + i], up_at(j, s[k + i], x[k + i], t[k + i]),
                                      nodes_[j].orientation);
    k = end;
  }
  if (hint) *hint = j;
  return searches;
}

Vec3 FrameTrack::up(double s, const Vec3& x, const Vec3& t) const noexcept {
  if (nodes_.empty()) return Vec3::UnitZ();
  return orientation(s, x, t) * Vec3::UnitY();
}

}  // namespace flightpath

// Frame track queries: find the node, carry its RMF normal by one double reflection, turn it by
// the interpolated twist.
#include "flightpath/runtime/frame_track.hpp"

#include <algorithm>
#include <cmath>

#include "detail/numerics.hpp"
#include "runtime/rotation_minimizing.hpp"

namespace flightpath {

FrameTrack::FrameTrack(Mode mode, std::vector<Node> nodes)
    : mode_(nodes.empty() ? Mode::kNone : mode), nodes_(std::move(nodes)) {
  s_.reserve(nodes_.size());
  up_.reserve(nodes_.size());
  for (const Node& n : nodes_) {
    s_.push_back(n.s);
    up_.push_back(std::cos(n.twist) * n.normal + std::sin(n.twist) * n.tangent.cross(n.normal));
  }
}

namespace {

// cos and sin of a small angle by their Taylor series (error below 1e-16 for |a| ≤ 0.25,
// where the grid keeps the twist gained since a node), else by the library.
void cos_sin(double a, double* c, double* s) noexcept {
  if (std::abs(a) > 0.25) {
    *c = std::cos(a);
    *s = std::sin(a);
    return;
  }
  const double a2 = a * a;
  *c = 1 - a2 / 2 * (1 - a2 / 12 * (1 - a2 / 30 * (1 - a2 / 56 * (1 - a2 / 90 * (1 - a2 / 132)))));
  *s =
      a * (1 - a2 / 6 *
                   (1 - a2 / 20 * (1 - a2 / 42 * (1 - a2 / 72 * (1 - a2 / 110 * (1 - a2 / 156))))));
}

}  // namespace

std::size_t FrameTrack::node_index(double s, std::size_t hint) const noexcept {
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

double FrameTrack::twist_since(std::size_t j, double s) const noexcept {
  // θ(s) − θ(node j): the cubic Hermite of the twist with its value at the node taken out.
  if (j + 1 >= nodes_.size()) return 0.0;
  const Node& a = nodes_[j];
  const Node& b = nodes_[j + 1];
  const double h = b.s - a.s;
  if (!(h > 0.0)) return 0.0;
  const double f = std::clamp((s - a.s) / h, 0.0, 1.0);
  return detail::hermite(0.0, b.twist - a.twist, a.twist_slope, b.twist_slope, h, f);
}

Vec3 FrameTrack::up_at(std::size_t j, double s, const Vec3& x, const Vec3& t) const noexcept {
  const Node& a = nodes_[j];
  // Double reflection is a rotation: carrying the node's up equals carrying its RMF normal and
  // turning by the node's twist. What is left is the twist gained between the node and s.
  const Vec3 r = detail::double_reflection(a.position, a.tangent, up_[j], x, t);
  const double delta = twist_since(j, s);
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

Eigen::Quaterniond FrameTrack::orientation(double s, const Vec3& x, const Vec3& t,
                                           std::size_t* hint) const noexcept {
  if (nodes_.empty()) return Eigen::Quaterniond::Identity();
  // A point path (one node) has one frame: its tangent anywhere else would be rounding noise.
  if (nodes_.size() == 1) return nodes_[0].orientation;
  const std::size_t j = node_index(s, hint ? *hint : 0);
  if (hint) *hint = j;
  const Node& a = nodes_[j];
  // The same frame as up_at() and frame_quaternion() give, composed as quaternions: the double
  // reflection H2·H1 is the rotation n2·n1 (pure unit quaternions n1, n2: a reflection across
  // the plane with normal n is v ↦ −n v n), applied to the node's frame, then the twist gained
  // since the node about t. Where a reflection is skipped (a vector at the level of rounding),
  // the lone reflection is not a rotation: that rare case takes the general route.
  const Vec3 v1 = x - a.position;
  const double c1 = v1.dot(v1);
  const double scale = 1e-11 * (a.position.lpNorm<Eigen::Infinity>() + x.lpNorm<Eigen::Infinity>());
  if (!(c1 > scale * scale && c1 > 0.0))
    return frame_quaternion(t, up_at(j, s, x, t), a.orientation);
  const Vec3 t_l = a.tangent - (2.0 / c1) * v1.dot(a.tangent) * v1;
  const Vec3 v2 = t - t_l;
  const double c2 = v2.dot(v2);
  if (!(c2 > 1e-20)) return frame_quaternion(t, up_at(j, s, x, t), a.orientation);
  const double norm = 1.0 / std::sqrt(c1 * c2);
  const Eigen::Quaterniond reflections(-v2.dot(v1) * norm, 0, 0, 0);
  Eigen::Quaterniond r = reflections;
  r.vec() = v2.cross(v1) * norm;
  const double delta = twist_since(j, s);
  Eigen::Quaterniond q = r * a.orientation;
  if (delta != 0.0) {
    double c, sn;
    cos_sin(0.5 * delta, &c, &sn);
    Eigen::Quaterniond twist(c, 0, 0, 0);
    twist.vec() = sn * t;
    q = twist * q;
  }
  if (q.coeffs().dot(a.orientation.coeffs()) < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

Vec3 FrameTrack::up(double s, const Vec3& x, const Vec3& t) const noexcept {
  if (nodes_.empty()) return Vec3::UnitZ();
  return up_at(node_index(s), s, x, t);
}

}  // namespace flightpath

// Camera track queries: the aim point from its source, the view direction (holds where the aim
// point meets the camera), the up carried from the grid node before x and levelled to the world
// up, the key roll, and the lens channels.
#include "flightpath/runtime/camera_track.hpp"

#include <algorithm>
#include <cmath>

#include "detail/numerics.hpp"
#include "flightpath/runtime/frame_track.hpp"
#include "flightpath/runtime/trajectory.hpp"
#include "runtime/rotation_minimizing.hpp"

namespace flightpath {
namespace {

// An angle wrapped to (−π, π].
double wrap(double a) noexcept {
  if (a > -M_PI && a <= M_PI) return a;
  a = std::remainder(a, 2 * M_PI);
  return a <= -M_PI ? a + 2 * M_PI : a;
}

// v (perpendicular to the unit axis) turned by angle about the axis, right-handed.
Vec3 turn(const Vec3& v, const Vec3& axis, double angle) noexcept {
  return std::cos(angle) * v + std::sin(angle) * axis.cross(v);
}

// The unit direction a fraction f of the way from d0 to d1 on the great circle through them;
// opposite directions turn about a fixed perpendicular of d0.
Vec3 great_circle(const Vec3& d0, const Vec3& d1, double f) noexcept {
  const double c = std::clamp(d0.dot(d1), -1.0, 1.0);
  Vec3 axis = d0.cross(d1);
  const double n = axis.norm();
  if (n < 1e-12) {
    if (c > 0.0) return d0;
    axis = d0.unitOrthogonal();
  } else {
    axis /= n;
  }
  return turn(d0, axis, f * std::acos(c)).normalized();
}

}  // namespace

double CameraChannel::at(double t) const noexcept {
  if (x.empty()) return 0.0;
  if (!(t > x.front())) return value.front();  // Also NaN.
  if (t >= x.back()) return value.back();
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), t) - x.begin()) - 1;
  const double h = x[i + 1] - x[i];
  return detail::hermite(value[i], value[i + 1], slope[i], slope[i + 1], h, (t - x[i]) / h);
}

CameraChannel CameraChannel::monotone(std::vector<double> xs, std::vector<double> values) {
  CameraChannel c;
  const std::size_t n = xs.size();
  c.slope.assign(n, 0.0);
  // Interior knots take Steffen's slope; the ends start and stop at rest (zero slope), which
  // keeps the curve inside the data too.
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = xs[i] - xs[i - 1], h1 = xs[i + 1] - xs[i];
    c.slope[i] = detail::steffen_slope(h0, h1, (values[i] - values[i - 1]) / h0,
                                       (values[i + 1] - values[i]) / h1);
  }
  c.x = std::move(xs);
  c.value = std::move(values);
  return c;
}

double CameraTrack::fov_of_focal_length(double focal_length, double sensor) noexcept {
  return 2.0 * std::atan(sensor / (2.0 * focal_length)) * 180.0 / M_PI;
}

Vec3 CameraTrack::level_up(const Vec3& d, const Vec3& world_up) noexcept {
  const Vec3 p = world_up - world_up.dot(d) * d;
  const double n = p.norm();
  return n > 1e-12 ? Vec3(p / n) : Vec3(Vec3::Zero());
}

double CameraTrack::level_weight(const Vec3& d, const Vec3& world_up) noexcept {
  const double pn = (world_up - world_up.dot(d) * d).norm();
  return std::clamp((pn - 1e-6) / 0.05, 0.0, 1.0);
}

Vec3 CameraTrack::carry(const Vec3& v, const Vec3& a, const Vec3& b) noexcept {
  // Rodrigues' formula for the rotation about a × b taking a to b: R v = c v + k × v +
  // (k·v)/(1 + c) k with c = a·b, k = a × b. Opposite a and b: the half turn about v itself.
  const double c = a.dot(b);
  Vec3 r = v;
  if (1.0 + c > 1e-12) {
    const Vec3 k = a.cross(b);
    r = c * v + k.cross(v) + (k.dot(v) / (1.0 + c)) * k;
  }
  r -= r.dot(b) * b;
  const double n = r.norm();
  return n > 1e-12 ? Vec3(r / n) : b.unitOrthogonal();
}

CameraTrack::Node CameraTrack::first_node(double x, const Vec3& d, const Vec3& world_up,
                                          double roll) noexcept {
  Node node;
  node.x = x;
  node.direction = d;
  const Vec3 l = level_up(d, world_up);
  node.carried = l.squaredNorm() > 0.0 ? l : d.unitOrthogonal();
  node.twist = 0.0;
  node.orientation =
      FrameTrack::frame_quaternion(d, turn(node.carried, d, roll), Eigen::Quaterniond::Identity());
  return node;
}

CameraTrack::Node CameraTrack::next_node(const Node& previous, double x, const Vec3& d,
                                         const Vec3& world_up, double roll) noexcept {
  Node node;
  node.x = x;
  node.direction = d;
  node.carried = carry(previous.carried, previous.direction, d);
  // The twist is the weight times the unwrapped level angle, a function of the direction's
  // history (not a relaxation from node to node), so it converges as the grid is refined.
  node.level = previous.level;
  const Vec3 l = level_up(d, world_up);
  if (l.squaredNorm() > 0.0)
    node.level += wrap(detail::angle_about(node.carried, l, d) - previous.level);
  node.twist = level_weight(d, world_up) * node.level;
  node.orientation = FrameTrack::frame_quaternion(d, turn(node.carried, d, node.twist + roll),
                                                  previous.orientation);
  return node;
}

Vec3 CameraTrack::raw_direction(const Vec3& position, const Vec3& aim,
                                const Vec3& fallback) noexcept {
  const Vec3 v = aim - position;
  const double n = v.norm();
  return n > 0.0 && std::isfinite(n) ? Vec3(v / n) : fallback;
}

std::size_t CameraTrack::node_index(double x, std::size_t hint) const noexcept {
  const std::vector<Node>& nodes = p_.nodes;
  const std::size_t n = nodes.size();
  if (n < 2 || !(x > nodes[0].x)) return 0;
  std::size_t j = hint < n ? hint : 0;
  if (nodes[j].x <= x) {
    for (int steps = 0; steps < 4 && j + 1 < n && nodes[j + 1].x <= x; ++steps) ++j;
    if (j + 1 >= n || nodes[j + 1].x > x) return j;
  }
  const auto it = std::upper_bound(nodes.begin(), nodes.end(), x,
                                   [](double v, const Node& node) { return v < node.x; });
  return static_cast<std::size_t>(it - nodes.begin()) - 1;
}

Vec3 CameraTrack::aim_point(double u, double time, const Vec3& position) const noexcept {
  switch (p_.aim) {
    case Aim::kPoint:
      return p_.point;
    case Aim::kKeys:
      return p_.key_path ? p_.key_path->position(u) : position;
    case Aim::kTarget:
      return p_.follow ? p_.follow->position_at_time(time) : position;
    case Aim::kLookAhead:
      return p_.follow ? p_.follow->position_at_time(time + p_.look_ahead) : position;
    case Aim::kNone:
      break;
  }
  return position;
}

Vec3 CameraTrack::direction(double x, const Vec3& position, const Vec3& aim,
                            std::size_t* hint) const noexcept {
  if (!p_.holds.empty()) {
    const auto it = std::upper_bound(p_.holds.begin(), p_.holds.end(), x,
                                     [](double v, const Hold& h) { return v < h.x0; });
    if (it != p_.holds.begin()) {
      const Hold& h = *(it - 1);
      if (x <= h.x1) {
        double f = h.x1 > h.x0 ? (x - h.x0) / (h.x1 - h.x0) : 0.0;
        // Directions more than 90° apart (the aim point passing through the camera): the
        // meeting point, near the middle, keeps the direction the camera entered with (the
        // limit of the view before it), and the turn takes the second half.
        if (h.d0.dot(h.d1) < 0.0) f = std::max(0.0, 2.0 * f - 1.0);
        return great_circle(h.d0, h.d1, f);
      }
    }
  }
  const Vec3 v = aim - position;
  const double n = v.norm();
  if (n > p_.near_radius && n > 0.0 && std::isfinite(n)) return v / n;
  // Within the radius but outside every hold (between grid nodes): the node's direction.
  if (p_.nodes.empty()) return -Vec3::UnitZ();
  const std::size_t j = node_index(x, hint ? *hint : 0);
  return p_.nodes[j].direction;
}

Vec3 CameraTrack::up_at(std::size_t j, double x, const Vec3& d) const noexcept {
  const Node& a = p_.nodes[j];
  const Vec3 c = carry(a.carried, a.direction, d);
  double twist = a.twist;
  if (j + 1 < p_.nodes.size()) {
    const Node& b = p_.nodes[j + 1];
    const double h = b.x - a.x;
    const double f = h > 0.0 ? std::clamp((x - a.x) / h, 0.0, 1.0) : 0.0;
    twist = a.twist + f * (b.twist - a.twist);
    // Between two level nodes the camera is exactly level (both ends agree with the grid
    // there, so this is continuous at the nodes); elsewhere the interpolated twist holds.
    if (level_weight(a.direction, p_.world_up) >= 1.0 &&
        level_weight(b.direction, p_.world_up) >= 1.0) {
      const Vec3 l = level_up(d, p_.world_up);
      if (l.squaredNorm() > 0.0) twist += wrap(detail::angle_about(c, l, d) - twist);
    }
  }
  return turn(c, d, twist + p_.roll.at(x));
}

Eigen::Quaterniond CameraTrack::orientation(double x, const Vec3& d,
                                            std::size_t* hint) const noexcept {
  if (p_.nodes.empty()) return Eigen::Quaterniond::Identity();
  const std::size_t j = node_index(x, hint ? *hint : 0);
  if (hint) *hint = j;
  return FrameTrack::frame_quaternion(d, up_at(j, x, d), p_.nodes[j].orientation);
}

void CameraTrack::apply(TrajectoryState* state, std::size_t* hint) const noexcept {
  const double x = p_.timed ? state->time : state->s;
  if (aims()) {
    state->aim = aim_point(state->u, state->time, state->position);
    const Vec3 d = direction(x, state->position, state->aim, hint);
    state->orientation = orientation(x, d, hint);
  }
  if (has_fov()) state->fov = p_.fov.at(x);
  if (p_.focus_auto)
    state->focus_distance = (state->aim - state->position).norm();
  else if (!p_.focus.empty())
    state->focus_distance = p_.focus.at(x);
}

}  // namespace flightpath

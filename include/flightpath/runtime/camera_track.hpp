// The camera rig (runtime): where the camera looks (a fixed point, a curve through per-key aim
// points, a target trajectory, or its own position a little later) and its lens (vertical field
// of view, focus distance), over the camera's clock. Built by build_camera_track()
// (build/camera_build.hpp) or loaded from an asset; a Trajectory that has one answers aim,
// orientation, fov and focus distance from it.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "flightpath/runtime/path.hpp"
#include "flightpath/runtime/vec3.hpp"

namespace flightpath {

class Trajectory;
struct TrajectoryState;

/// A scalar over the camera's clock: a cubic Hermite through knots with Steffen's slopes
/// (monotone between monotone data, no overshoot), constant before the first and after the last.
struct CameraChannel {
  std::vector<double> x;      ///< Strictly increasing clock values (seconds, or world units).
  std::vector<double> value;  ///< One a knot.
  std::vector<double> slope;  ///< d value / dx at each knot.

  bool empty() const noexcept { return x.empty(); }
  double at(double x) const noexcept;
  /// A channel through (x, value) with Steffen's slopes. x strictly increasing.
  static CameraChannel monotone(std::vector<double> x, std::vector<double> value);
};

/// What the camera looks at and how it is oriented and focused, as a function of the clock x:
/// the time when the trajectory is timed, the distance s when it is not. The orientation has
/// local −Z toward the aim point and local +Y as close to the world up as it can be (level),
/// turned by the key roll about the view axis. Near looking straight along the world up it
/// blends into the carried frame (the up vector transported by the least rotation that follows
/// the view direction), as the frame track's `up` mode does, so it never flips; where the aim
/// point comes within `near_radius` of the camera the view direction turns on the great circle
/// from the direction it had entering to the one it has leaving, so it never is NaN. Immutable;
/// queries are const noexcept, allocation-free and thread-safe.
class CameraTrack {
 public:
  enum class Aim : std::uint8_t { kNone, kPoint, kKeys, kTarget, kLookAhead };

  /// One node of the orientation grid over the clock.
  struct Node {
    double x = 0.0;
    Vec3 direction = -Vec3::UnitZ();  ///< Unit view direction at x.
    Vec3 carried = Vec3::UnitY();     ///< The carried up: unit, perpendicular to direction.
    double level = 0.0;  ///< Radians from carried to the level up, unwrapped along the grid.
    double twist = 0.0;  ///< Radians from carried to the camera's up (before key roll).
    /// The camera frame at the node (key roll included): queries keep its hemisphere.
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  };
  /// A clock interval where the aim point is within near_radius of the camera.
  struct Hold {
    double x0 = 0.0, x1 = 0.0;
    Vec3 d0 = Vec3::UnitX(), d1 = Vec3::UnitX();  ///< Unit directions entering and leaving.
  };

  /// Everything the track holds, for the builder and the asset loader.
  struct Parts {
    Aim aim = Aim::kNone;
    bool timed = false;  ///< The clock is time (else distance).
    Vec3 world_up = Vec3::UnitZ();
    double near_radius = 0.0;
    Vec3 point = Vec3::Zero();                 ///< kPoint.
    std::shared_ptr<const Path> key_path;      ///< kKeys: evaluated at the camera's u.
    std::shared_ptr<const Trajectory> follow;  ///< kTarget, kLookAhead: evaluated at a time.
    double look_ahead = 0.0;                   ///< kLookAhead: seconds.
    std::vector<Node> nodes;                   ///< When aiming: the grid, sorted by x.
    std::vector<Hold> holds;                   ///< Sorted by x, disjoint.
    CameraChannel roll;                        ///< Radians; empty for none.
    CameraChannel fov;                         ///< Degrees; empty when no fov is set.
    CameraChannel focus;                       ///< World units; empty unless set.
    bool focus_auto = false;                   ///< Focus distance = distance to the aim point.
  };

  CameraTrack() = default;
  explicit CameraTrack(Parts parts) : p_(std::move(parts)) {}

  const Parts& parts() const noexcept { return p_; }
  Aim aim() const noexcept { return p_.aim; }
  bool aims() const noexcept { return p_.aim != Aim::kNone; }
  bool has_fov() const noexcept { return !p_.fov.empty(); }
  bool has_focus() const noexcept { return p_.focus_auto || !p_.focus.empty(); }

  /// The aim point at the camera's parameter u and time (kNone: the position itself).
  Vec3 aim_point(double u, double time, const Vec3& position) const noexcept;
  /// The unit view direction toward `aim` from `position` at clock x (holds applied; never NaN).
  Vec3 direction(double x, const Vec3& position, const Vec3& aim,
                 std::size_t* hint = nullptr) const noexcept;
  /// The camera frame for view direction d at clock x (d from direction()).
  Eigen::Quaterniond orientation(double x, const Vec3& d,
                                 std::size_t* hint = nullptr) const noexcept;
  /// The node whose interval holds x (the last with node.x ≤ x, clamped); `hint` as FrameTrack's.
  std::size_t node_index(double x, std::size_t hint = 0) const noexcept;

  /// Sets `state`'s aim, fov, focus_distance and, when aiming, orientation, from its u, time,
  /// s and position. `hint` (not null) carries the node index between sorted queries.
  void apply(TrajectoryState* state, std::size_t* hint) const noexcept;

  // The steps the builder and the queries share, so that the grid is what queries rebuild.
  /// The level up for view direction d: world up projected off d, unit; zero when d ∥ up.
  static Vec3 level_up(const Vec3& d, const Vec3& world_up) noexcept;
  /// How much of the level frame the camera takes: 1 away from looking along the world up, 0
  /// within about 1e-6 of it, linear in |up − (up·d)d| up to 0.05 (the frame track's blend).
  static double level_weight(const Vec3& d, const Vec3& world_up) noexcept;
  /// v (perpendicular to a) turned by the least rotation taking unit a to unit b.
  static Vec3 carry(const Vec3& v, const Vec3& a, const Vec3& b) noexcept;
  /// The node at x with direction d following `previous`: its carried up transported, the
  /// level angle unwrapped from the previous one, the twist the level angle times the weight,
  /// key roll `roll` radians.
  static Node next_node(const Node& previous, double x, const Vec3& d, const Vec3& world_up,
                        double roll) noexcept;
  /// The first node at x with direction d: level, or any perpendicular when d ∥ up.
  static Node first_node(double x, const Vec3& d, const Vec3& world_up, double roll) noexcept;
  /// The view direction from `position` to `aim` without holds; `fallback` when they meet.
  static Vec3 raw_direction(const Vec3& position, const Vec3& aim, const Vec3& fallback) noexcept;

  /// Vertical field of view (degrees) of a focal length (mm) on a sensor height (mm).
  static double fov_of_focal_length(double focal_length, double sensor) noexcept;

 private:
  Vec3 up_at(std::size_t j, double x, const Vec3& d) const noexcept;
  Parts p_;
};

}  // namespace flightpath

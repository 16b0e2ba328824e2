// Orientation along a path (runtime): the rotation-minimizing frame stored on a grid of nodes
// in s, plus a smooth twist angle θ(s) about the tangent that makes each frame mode (level to a
// world up, banked, Frenet, key roll, the seam correction of closed paths). Built by
// build_frame_track() (build/frames.hpp) or loaded from an asset; queried at any s.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "flightpath/runtime/vec3.hpp"

namespace flightpath {

/// The frame at any distance s: the rotation-minimizing frame (RMF) carried from the nearest
/// grid node at or before s by one double reflection (Wang et al. 2008), then turned about the
/// tangent by θ(s), a cubic Hermite between nodes (C1 wherever the mode's own angle is).
/// Every segment has its own nodes, both ends included, so a join has two nodes at one s (the
/// left and the right side), and a query at a join uses the segment that starts there.
/// Immutable; queries are const noexcept, allocation-free and thread-safe.
class FrameTrack {
 public:
  /// The mode the twist was built for (for reports and assets; queries do not depend on it).
  enum class Mode : std::uint8_t { kNone, kFrenet, kRmf, kUp, kBank };
  /// One grid node.
  struct Node {
    double s = 0.0;                ///< Arc length, world units.
    Vec3 position = Vec3::Zero();  ///< Path position at s.
    Vec3 tangent = Vec3::UnitX();  ///< Unit tangent at s (this node's side of a join).
    Vec3 normal = Vec3::UnitZ();   ///< RMF normal at s: unit, perpendicular to the tangent.
    double twist = 0.0;            ///< θ(s), radians, about the tangent (right-handed).
    double twist_slope = 0.0;      ///< dθ/ds, radians per world unit.
    /// The frame at the node as a unit quaternion; consecutive nodes in one hemisphere, and
    /// every query keeps the hemisphere of its node, so orientations never change sign.
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  };

  /// No frames (mode kNone).
  FrameTrack() = default;
  /// Nodes sorted by s (non-decreasing; equal s only at joins). An empty list means no frames.
  FrameTrack(Mode mode, std::vector<Node> nodes);

  Mode mode() const noexcept { return mode_; }
  bool empty() const noexcept { return nodes_.empty(); }
  const std::vector<Node>& nodes() const noexcept { return nodes_; }

  /// The node whose interval holds s: the last node with node.s ≤ s (clamped to the grid).
  /// `hint` (may be null) is a node index to start from, for sorted queries: O(1) a step then.
  std::size_t node_index(double s, std::size_t hint = 0) const noexcept;
  /// θ(s) in radians.
  double twist_at(double s) const noexcept;
  /// The frame at distance s, given the path's position and unit tangent there, as a unit
  /// quaternion [x, y, z, w] turning local axes into world axes: local −Z along the tangent,
  /// local +Y the frame's up. Identity when empty(). Does not allocate.
  Eigen::Quaterniond orientation(double s, const Vec3& position, const Vec3& tangent,
                                 std::size_t* hint = nullptr) const noexcept;
  /// The frame's up axis (local +Y in world) at s, as orientation() gives it.
  Vec3 up(double s, const Vec3& position, const Vec3& tangent) const noexcept;

  /// The rotation taking the local axes (right, up, back) to world axes, as a quaternion in the
  /// hemisphere of `reference` (for the builder and the queries alike).
  static Eigen::Quaterniond frame_quaternion(const Vec3& tangent, const Vec3& up,
                                             const Eigen::Quaterniond& reference) noexcept;

 private:
  Vec3 up_at(std::size_t node, double s, const Vec3& position, const Vec3& tangent) const noexcept;
  double twist_since(std::size_t node, double s) const noexcept;
  Mode mode_ = Mode::kNone;
  std::vector<Node> nodes_;
  std::vector<double> s_;  // nodes_[j].s, contiguous for the binary search.
  // The frame's up at each node (the RMF normal turned by the node's twist): queries carry it
  // and turn it only by the twist gained since the node, a small angle.
  std::vector<Vec3> up_;
};

}  // namespace flightpath

// Orientation along a path (runtime): the rotation-minimizing frame stored on a grid of nodes
// in s, plus a smooth twist angle θ(s) about the tangent that makes each frame mode (level to a
// world up, banked, Frenet, key roll, the seam correction of closed paths). Built by
// build_frame_track() (build/frames.hpp) or loaded from an asset; queried at any s.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "flightpath/runtime/span.hpp"
#include "flightpath/runtime/vec3.hpp"

namespace flightpath {

/// The frame at any distance s: the frame of the nearest grid node at or before s (its RMF,
/// carried along the grid by double reflections, Wang et al. 2008, turned by the twist) carried
/// to s by the least rotation between the node's tangent and the tangent at s, then turned
/// about the tangent by an angle δ(s) (a cubic Hermite in s of tan(δ/4)) that holds both the
/// twist θ gained since the node and the least rotation's drift from the RMF. It equals each node's
/// frame exactly, so it is continuous, and its rate about the tangent is C1 wherever the mode's
/// angle is (up to the drift's O(h³) remainder, h the node spacing). Every segment has its own
/// nodes, both ends included, so a join has two nodes at one s (the left and the right side), and a
/// query at a join uses the segment that starts there. Immutable; queries are const noexcept,
/// allocation-free and thread-safe.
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
  /// orientation() at each s[k] with its position x[k] and unit tangent t[k], into out[k]: the
  /// same bits as one call each. Sizes must match (the shortest is used). `hint` as for
  /// orientation(); sorted s walk the nodes in O(1) a query. Returns how many queries found
  /// their node by binary search rather than by a step of a few nodes from the previous one
  /// (none for sorted s denser than the nodes). Does not allocate.
  std::size_t orientations(Span<const double> s, Span<const Vec3> x, Span<const Vec3> t,
                           std::size_t* hint, Span<Eigen::Quaterniond> out) const noexcept;
  /// The frame's up axis (local +Y in world) at s, as orientation() gives it.
  Vec3 up(double s, const Vec3& position, const Vec3& tangent) const noexcept;

  /// The rotation taking the local axes (right, up, back) to world axes, as a quaternion in the
  /// hemisphere of `reference` (for the builder and the queries alike).
  static Eigen::Quaterniond frame_quaternion(const Vec3& tangent, const Vec3& up,
                                             const Eigen::Quaterniond& reference) noexcept;

 private:
  // What a query from node j needs, derived from the nodes at construction (the assets store
  // the nodes only) and packed in one record.
  struct Carry {
    Vec3 tangent;        // nodes_[j].tangent.
    double s = 0.0;      // nodes_[j].s.
    double inv_h = 0.0;  // 1/(s_{j+1} − s_j); 0 for the last node and at a join (h = 0).
    double h = 0.0;      // s_{j+1} − s_j, or 0.
    // δ(s), the turn about the tangent since the node (the twist θ gained plus the least
    // rotation's drift from the RMF), as y = tan(δ/4), a cubic Hermite in f = (s − s_j)/h from
    // 0 to y1 with slopes dy/df a0, a1 (see the constructor). All 0 past the last node and at a
    // join.
    double y1 = 0.0, a0 = 0.0, a1 = 0.0;
    bool least = true;  // False: tangents nearly opposite at both ends, double reflection.
    // The node's orientation q and q·(0, 0, 0, −1) as [w, x, y, z]: the frame turned by δ about
    // its own tangent (local −Z) is cos(δ/2)·q + sin(δ/2)·p.
    double q[4] = {1, 0, 0, 0}, p[4] = {0, 0, 0, -1};
  };
  std::size_t find_node(double s, std::size_t hint, bool* searched) const noexcept;
  Vec3 up_at(std::size_t node, double s, const Vec3& position, const Vec3& tangent) const noexcept;
  Eigen::Quaterniond orientation_from(std::size_t node, double s, const Vec3& position,
                                      const Vec3& tangent) const noexcept;
  Mode mode_ = Mode::kNone;
  std::vector<Node> nodes_;
  std::vector<double> s_;  // nodes_[j].s, contiguous for the binary search.
  // The frame's up at each node (the RMF normal turned by the node's twist): the general route
  // (double reflection, up_at) carries it and turns it only by the twist gained since the node.
  std::vector<Vec3> up_;
  std::vector<Carry> carry_;
};

}  // namespace flightpath

// Sampled trajectories (runtime): the samples every writer emits, as structure of arrays.
// Made by the build's PlanSampler from a Trajectory (or by a TrajectorySamplingJob in an engine).
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

#include "flightpath/runtime/vec3.hpp"

namespace flightpath {

/// Samples along a path, one entry per sample in each array (structure of arrays).
struct Samples {
  std::vector<double> u;             ///< Global curve parameter, non-decreasing.
  std::vector<double> s;             ///< Arc length from the start, world units, non-decreasing.
  std::vector<Vec3> position;        ///< World position.
  std::vector<Vec3> tangent;         ///< Unit direction of travel.
  std::vector<double> curvature;     ///< 1/world units.
  std::vector<double> time;          ///< Seconds (empty when the path is not timed).
  std::vector<double> speed;         ///< World units per second (with time).
  std::vector<double> acceleration;  ///< World units per second² (with time).
  std::vector<Eigen::Quaterniond> orientation;  ///< Unit [x, y, z, w] (empty without frames).
  // The camera rig's (empty when the trajectory's camera track does not set them).
  std::vector<Vec3> aim;               ///< The point looked at.
  std::vector<double> fov;             ///< Vertical field of view, degrees.
  std::vector<double> focus_distance;  ///< World units.

  // The motion against its limits, with time.
  std::vector<double> lateral_accel;  ///< speed²·curvature, world units per second².
  std::vector<double> jerk;           ///< d³s/dt³, world units per second³.

  std::size_t size() const noexcept { return u.size(); }
};

}  // namespace flightpath

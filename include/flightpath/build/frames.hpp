// Orientation along a path (build half computes, evaluate half stores): rotation-minimizing
// frames by double reflection (Wang, Jüttler, Zheng & Liu 2008), Frenet frames without flips,
// frames kept level to a world up vector, coordinated-turn banking, and per-key roll.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "flightpath/runtime/arc_length.hpp"
#include "flightpath/runtime/error.hpp"
#include "flightpath/runtime/vec3.hpp"

namespace flightpath {

struct FrameOptions {
  enum class Mode { kNone, kFrenet, kRmf, kUp, kBank };
  Mode mode = Mode::kNone;
  Vec3 up = Vec3::UnitZ();         ///< World up (unit after normalization).
  double max_bank_degrees = 45.0;  ///< Bank: largest roll of a coordinated turn.
  double gravity = 9.81;           ///< Bank: world units per second².
  /// Bank: the fastest the roll may change, degrees per second (a coordinated turn's roll
  /// follows the curvature, which jumps at G1 keys; the roll is rate-limited instead).
  double max_roll_rate_degrees = 60.0;
};

/// One orientation per query distance. The quaternion turns local axes into world axes: local
/// −Z along the direction of travel, local +Y the frame's up (DESIGN.md's axis convention).
/// `s` must be non-decreasing; `speed` (world units per second, same size as s) is needed by
/// kBank only; `key_s` / `key_roll_degrees` give per-key roll, interpolated along s by a
/// monotone C1 Hermite curve (no overshoot between keys). Consecutive quaternions keep the same
/// hemisphere (no sign jumps). Errors: kInvalidInput (bank without speeds).
Result<std::vector<Eigen::Quaterniond>> compute_orientations(
    const ArcLengthMap& map, const std::vector<double>& s, const std::vector<double>& speed,
    const std::vector<double>& key_s, const std::vector<double>& key_roll_degrees,
    const FrameOptions& options);

}  // namespace flightpath

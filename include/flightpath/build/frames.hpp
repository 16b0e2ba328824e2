// Building the frame track (build half): rotation-minimizing frames by double reflection (Wang,
// Jüttler, Zheng & Liu 2008) on a grid of nodes, and the twist θ(s) of each mode: frames kept
// level to a world up, coordinated-turn banking with a limited roll rate, Frenet frames without
// flips, per-key roll, and the seam correction that closes closed paths.
#pragma once

#include <vector>

#include "flightpath/runtime/arc_length.hpp"
#include "flightpath/runtime/error.hpp"
#include "flightpath/runtime/frame_track.hpp"
#include "flightpath/runtime/timeline.hpp"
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
  /// Grid steps per segment (uniform in s inside each segment).
  int steps_per_segment = 32;
};

/// Builds the frame track of the path of `map`. `timeline` (may be empty) gives the speeds that
/// kBank needs; `key_s` / `key_roll_degrees` (equal sizes, or empty) give per-key roll,
/// interpolated along s by Steffen's monotone C1 Hermite (periodic across the seam of a closed
/// path, whose last key is the first one again at s = L). On a closed path every mode closes:
/// whatever twist is left at the seam, wrapped to (−π, π], is undone linearly along s (for
/// kRmf that is the frame's holonomy). Errors: kInvalidInput at option frames.mode (bank on an
/// untimed path).
Result<FrameTrack> build_frame_track(const ArcLengthMap& map, const Timeline& timeline,
                                     const std::vector<double>& key_s,
                                     const std::vector<double>& key_roll_degrees,
                                     const FrameOptions& options);

/// What the seam correction of the last build_frame_track() call on a closed path undid, for
/// tests and reports: the twist angle added at s = L (radians, |angle| ≤ π).
struct FrameTrackReport {
  double seam_twist = 0.0;
};
Result<FrameTrack> build_frame_track(const ArcLengthMap& map, const Timeline& timeline,
                                     const std::vector<double>& key_s,
                                     const std::vector<double>& key_roll_degrees,
                                     const FrameOptions& options, FrameTrackReport* report);

}  // namespace flightpath

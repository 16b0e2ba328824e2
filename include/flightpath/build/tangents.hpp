// Keyframes to piecewise cubic Bézier paths (build half): the tangent strategies of the seed
// FAQ (naive, cross, bisect, bisect-limited after Lars Jensen) and the splines animators know
// (Catmull–Rom with alpha, Kochanek–Bartels, natural C2), with per-key overrides.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "flightpath/runtime/error.hpp"
#include "flightpath/runtime/path.hpp"
#include "flightpath/runtime/vec3.hpp"

namespace flightpath {

/// One keyframe. Everything but position is optional.
struct Keyframe {
  Vec3 position = Vec3::Zero();
  std::optional<double> time;       ///< Seconds.
  double roll = 0.0;                ///< Degrees about the tangent.
  std::optional<Vec3> tangent;      ///< Hermite derivative per unit u (both sides).
  std::optional<Vec3> tangent_in;   ///< Incoming Hermite derivative (overrides tangent).
  std::optional<Vec3> tangent_out;  ///< Outgoing Hermite derivative (overrides tangent).
  double tension = 0.0, continuity = 0.0, bias = 0.0;  ///< Kochanek–Bartels parameters.
  std::optional<double> max_speed;  ///< Timing: speed limit at the key, units per second.
  std::optional<double> time_min;   ///< Timing: the key is passed no earlier, seconds.
  std::optional<double> time_max;   ///< Timing: ... and no later.
  // Camera keys (build/camera_build.hpp): what the camera looks at and its lens at this key.
  std::optional<Vec3> look_at;           ///< The aim point at this key.
  std::optional<double> fov;             ///< Vertical field of view, degrees.
  std::optional<double> focal_length;    ///< Millimetres, with the camera's sensor height.
  std::optional<double> focus_distance;  ///< World units.
};

enum class TangentStrategy {
  kNaive,
  kCross,
  kBisect,
  kBisectLimited,
  kCatmullRom,
  kKochanekBartels,
  kNatural,
};

/// How the end keys of an open path get their handles.
enum class EndCondition {
  kNatural,  ///< Zero curvature at the end: h1 = (p0 + h2)/2 on the first segment.
  kClamped,  ///< Zero-length end handle (or the key's own tangent).
};

struct TangentOptions {
  TangentStrategy strategy = TangentStrategy::kCatmullRom;
  /// Multiplies every strategy's handle lengths (not a key's own tangent); 1 keeps each spline
  /// as defined (C1 or C2 where promised), other values trade that for rounder or flatter keys.
  double scale = 1.0;
  double alpha = 0.5;  ///< Knot exponent for catmull-rom and natural: 0, 0.5, 1.
  EndCondition ends = EndCondition::kNatural;
};

/// The strategy's name as written in documents ("bisect-limited").
std::string_view strategy_name(TangentStrategy strategy) noexcept;
/// Parses a strategy name; empty when unknown.
std::optional<TangentStrategy> parse_strategy(std::string_view name) noexcept;
/// Every strategy, in the order `compare` lists them.
const std::vector<TangentStrategy>& all_strategies();

/// Builds the cubic path through the keys (segment i joins key i to key i+1; a closed path
/// adds the segment from the last key back to the first, unless the last key repeats the
/// first). One key gives a point path. Errors: kInvalidInput (no keys).
Result<Path> build_path(const std::vector<Keyframe>& keys, bool closed,
                        const TangentOptions& options);

}  // namespace flightpath

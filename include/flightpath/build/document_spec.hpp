// What an input document asks for (build half): keyframes or explicit segments or a surface
// patch, with the tangent, timing, frame and sampling options the builders take. The io layer
// reads it from JSON (io/document.hpp); library callers may fill it directly.
#pragma once

#include <optional>
#include <vector>

#include "flightpath/build/frames.hpp"
#include "flightpath/build/tangents.hpp"
#include "flightpath/build/timeline_build.hpp"
#include "flightpath/runtime/vec3.hpp"

namespace flightpath {

/// How samples are placed along the path.
struct SamplingOptions {
  enum class Mode { kParameter, kArcLength, kTime };
  Mode mode = Mode::kParameter;
  int per_segment = 20;            ///< kParameter: samples per segment (≥ 1).
  std::optional<long long> count;  ///< kArcLength: number of samples (≥ 2), both ends included.
  std::optional<double> spacing;   ///< kArcLength: world units between samples (> 0).
  std::optional<double> fps;       ///< kTime: samples per second (> 0).
};

/// A Bézier surface patch request: the control grid and the tessellation resolution.
struct SurfaceSpec {
  int rows = 0, columns = 0;               ///< Control grid size, (Ni+1)×(Nj+1).
  std::vector<Vec3> points;                ///< Row-major control points.
  int resolution_i = 0, resolution_j = 0;  ///< Output grid RI×RJ (each ≥ 2).
};

/// The keyframes a camera looks at (`camera.target`): a path of its own, with its own timing,
/// looked at at the camera's time t.
struct TargetSpec {
  std::vector<Keyframe> keyframes;
  bool closed = false;
  TangentOptions tangents;
  bool timed = false;  ///< A `timing` block was given.
  TimingOptions timing;
};

/// The camera rig (`camera`): where it aims and its lens. Per-key aim points and lens values sit
/// on the keyframes (Keyframe::look_at, fov, focal_length, focus_distance).
struct CameraSpec {
  bool given = false;                    ///< A `camera` block was given.
  std::optional<Vec3> look_at;           ///< A fixed aim point.
  std::optional<TargetSpec> target;      ///< A path to look at, at the same time.
  std::optional<double> look_ahead;      ///< Seconds: look where the camera will be then.
  std::optional<double> fov;             ///< Vertical field of view, degrees, all along.
  std::optional<double> focal_length;    ///< Millimetres, all along.
  double sensor = 24.0;                  ///< Sensor height, millimetres.
  std::optional<double> focus_distance;  ///< World units, all along.
  bool focus_auto = false;               ///< Focus on the aim point.
};

/// What a document describes.
enum class DocumentKind { kKeyframes, kSegments, kSurface };

/// A parsed, validated input document.
struct Document {
  DocumentKind kind = DocumentKind::kKeyframes;
  std::vector<Keyframe> keyframes;  ///< kKeyframes: at least one.
  bool bare = false;                ///< Written as a bare array of positions: key i's place is /i.
  std::vector<std::vector<Vec3>> segments;  ///< kSegments: control points per segment.
  bool closed = false;
  TangentOptions tangents;
  SamplingOptions sampling;
  bool timed = false;  ///< A `timing` block was given.
  TimingOptions timing;
  FrameOptions frames;
  SurfaceSpec surface;  ///< kSurface.
  CameraSpec camera;
};

}  // namespace flightpath

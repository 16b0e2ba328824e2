// The input document (build half): keyframes or explicit segments or a surface, with the
// options of DESIGN.md, read from JSON with every error reported as a value with its JSON
// pointer.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "flightpath/error.hpp"
#include "flightpath/frames.hpp"
#include "flightpath/tangents.hpp"
#include "flightpath/timeline.hpp"
#include "flightpath/vec3.hpp"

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

/// What a document describes.
enum class DocumentKind { kKeyframes, kSegments, kSurface };

/// A parsed, validated input document.
struct Document {
  DocumentKind kind = DocumentKind::kKeyframes;
  std::vector<Keyframe> keyframes;          ///< kKeyframes: at least one.
  std::vector<std::vector<Vec3>> segments;  ///< kSegments: control points per segment.
  bool closed = false;
  TangentOptions tangents;
  SamplingOptions sampling;
  bool timed = false;  ///< A `timing` block was given.
  TimingOptions timing;
  FrameOptions frames;
  SurfaceSpec surface;  ///< kSurface.
};

/// Limits the reader enforces so that hostile input cannot exhaust memory or time.
struct ReadLimits {
  long long max_samples = 10'000'000;  ///< Largest sample count a document may request.
  std::size_t max_keyframes = 10'000'000;
  int max_surface_resolution = 4096;  ///< Per direction.
};

/// Parses and validates `text`. `source_name` names the input in syntax errors
/// ("FILE:LINE:COLUMN: ..."). Errors: kSyntax, kInvalidInput, kLimitExceeded.
Result<Document> read_document(std::string_view text, std::string_view source_name,
                               const ReadLimits& limits = {});

/// The JSON Schema (2020-12) of the input document, as text.
const char* input_schema() noexcept;

}  // namespace flightpath

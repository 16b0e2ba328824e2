// The whole build pipeline in one call (build half): document → path → samples, with the
// summary the writers need.
#pragma once

#include <string>
#include <vector>

#include <memory>
#include <optional>

#include "flightpath/arc_length.hpp"
#include "flightpath/arc_length_build.hpp"
#include "flightpath/document.hpp"
#include "flightpath/error.hpp"
#include "flightpath/path.hpp"
#include "flightpath/sampling.hpp"

namespace flightpath {

/// A built flight path and what the writers report about it.
struct Plan {
  std::shared_ptr<const Path> path = std::make_shared<const Path>();
  std::string strategy;                ///< Tangent strategy name; empty for explicit segments.
  std::vector<double> segment_length;  ///< World units, per segment.
  std::vector<double> segment_start;   ///< Arc length at the start of each segment.
  double length = 0.0;                 ///< Total arc length L.
  std::vector<double> keyframe_u;      ///< Global parameter of each keyframe (segment joins).
  std::vector<double> keyframe_s;      ///< Arc length of each keyframe.
  std::optional<Timeline> timeline;    ///< Present when the path is timed.
  std::vector<double> keyframe_time;   ///< Seconds, per keyframe, when timed.
  std::vector<double> keyframe_roll;   ///< Degrees, per keyframe (empty when all are 0).
  FrameOptions frames;
};

/// Builds the path of a keyframes or segments document. Errors: kInvalidInput (a surface
/// document, or a feature this version does not support), kLimitExceeded.
Result<Plan> build_plan(const Document& document);

/// Samples the plan as the document's `sampling` asks. `max_samples` bounds the count
/// (kLimitExceeded beyond it). Arc-length sampling builds the plan's ArcLengthMap and fills
/// `report` (not owned; may be null).
Result<Samples> sample_plan(const Plan& plan, const SamplingOptions& sampling,
                            long long max_samples, ArcLengthReport* report = nullptr);

}  // namespace flightpath

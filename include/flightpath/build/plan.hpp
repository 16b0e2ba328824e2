// The whole build pipeline in one call (build half): document → path → samples, with the
// summary the writers need.
#pragma once

#include <string>
#include <vector>

#include <memory>
#include <optional>

#include "flightpath/build/arc_length_build.hpp"
#include "flightpath/build/document_spec.hpp"
#include "flightpath/runtime/arc_length.hpp"
#include "flightpath/runtime/error.hpp"
#include "flightpath/runtime/path.hpp"
#include "flightpath/runtime/sampling.hpp"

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

/// The samples a document's `sampling` asks for, produced by range in any order (build half):
/// what sample_plan fills, without holding them all, for writers that stream. Orientations are
/// not produced here (rotation-minimizing and banked frames propagate along the samples); use
/// sample_plan when the plan has frames. The plan must outlive the sampler.
class PlanSampler {
 public:
  std::size_t size() const noexcept { return count_; }
  /// Whether samples carry time, speed and acceleration.
  bool timed() const noexcept { return plan_ && plan_->timeline.has_value(); }
  /// Samples [first, last) into `out` (resized; `time`, `speed` and `acceleration` when the
  /// plan is timed). Thread-safe: distinct threads may sample distinct ranges.
  void sample(std::size_t first, std::size_t last, Samples* out) const;
  /// The arc-length map built for the sampling (null for parameter sampling without frames).
  const ArcLengthMap* map() const noexcept { return map_.get(); }

 private:
  friend Result<PlanSampler> make_plan_sampler(const Plan&, const SamplingOptions&, long long,
                                               ArcLengthReport*);
  friend Result<Samples> sample_plan(const Plan&, const SamplingOptions&, long long,
                                     ArcLengthReport*);
  // Writes samples [first, last) at out[at..] (arrays already sized).
  void fill(std::size_t first, std::size_t last, Samples* out, std::size_t at) const;
  const Plan* plan_ = nullptr;
  std::shared_ptr<const ArcLengthMap> map_;
  SamplingOptions::Mode mode_ = SamplingOptions::Mode::kParameter;
  std::size_t count_ = 0;
  int per_segment_ = 1;
  std::vector<double> segment_start_;  // Parameter sampling: s at each segment's start.
  std::optional<double> spacing_;
  double fps_ = 30.0;
};

/// Validates the sampling request against `max_samples` (kLimitExceeded beyond it; kInvalidInput
/// for time sampling of an untimed path) and builds the ArcLengthMap it needs, filling `report`
/// (not owned; may be null).
Result<PlanSampler> make_plan_sampler(const Plan& plan, const SamplingOptions& sampling,
                                      long long max_samples, ArcLengthReport* report = nullptr);

/// Samples the plan as the document's `sampling` asks. `max_samples` bounds the count
/// (kLimitExceeded beyond it). Arc-length sampling builds the plan's ArcLengthMap and fills
/// `report` (not owned; may be null).
Result<Samples> sample_plan(const Plan& plan, const SamplingOptions& sampling,
                            long long max_samples, ArcLengthReport* report = nullptr);

}  // namespace flightpath

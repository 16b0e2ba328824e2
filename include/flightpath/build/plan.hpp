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
#include "flightpath/runtime/trajectory.hpp"

namespace flightpath {

/// A built flight path and what the writers report about it: the runtime Trajectory (path,
/// arc-length map, timeline, frame track, keys) and the build's own facts beside it. The
/// vectors are views of the trajectory, set once by build_plan().
struct Plan {
  std::shared_ptr<const Trajectory> trajectory = std::make_shared<const Trajectory>();
  std::shared_ptr<const Path> path = std::make_shared<const Path>();
  std::string strategy;                ///< Tangent strategy name; empty for explicit segments.
  std::vector<double> segment_length;  ///< World units, per segment.
  std::vector<double> segment_start;   ///< Arc length at the start of each segment.
  double length = 0.0;                 ///< Total arc length L.
  /// Global parameter of each key (segment joins); a closed path ends with its first key
  /// again, at u = segment count and s = L.
  std::vector<double> keyframe_u;
  std::vector<double> keyframe_s;     ///< Arc length of each key.
  std::optional<Timeline> timeline;   ///< Present when the path is timed.
  std::vector<double> keyframe_time;  ///< Absolute seconds, per key, when timed.
  std::vector<double> keyframe_roll;  ///< Degrees, per key (empty when all are 0).
  FrameOptions frames;
  TimingOptions timing;        ///< The limits the timeline was built within.
  TimingReport timing_report;  ///< How a timeline under limits was built.
  ArcLengthReport arc_length;  ///< How the arc-length map was built.
};

/// Builds the trajectory of a keyframes or segments document: path, arc-length map, timeline,
/// frame track. Errors: kInvalidInput (a surface document, a frame or timing request that
/// cannot be met), kSolverFailed, kLimitExceeded.
Result<Plan> build_plan(const Document& document);

/// A plan around a trajectory that is already built (loaded from an asset): nothing is
/// recomputed but the per-segment lengths, read off the map.
Plan plan_from_trajectory(std::shared_ptr<const Trajectory> trajectory, std::string strategy);

/// The samples a document's `sampling` asks for, produced by range in any order (build half):
/// what sample_plan fills, without holding them all, for writers that stream. Every field comes
/// from the plan's Trajectory, orientations included. The plan must outlive the sampler.
class PlanSampler {
 public:
  std::size_t size() const noexcept { return count_; }
  /// Whether samples carry time, speed and acceleration.
  bool timed() const noexcept { return plan_ && plan_->timeline.has_value(); }
  /// Whether samples carry orientations.
  bool framed() const noexcept { return plan_ && plan_->trajectory->has_frames(); }
  /// Samples [first, last) into `out` (resized; `time`, `speed` and `acceleration` when the
  /// plan is timed, `orientation` with frames). Thread-safe: distinct threads may sample
  /// distinct ranges.
  void sample(std::size_t first, std::size_t last, Samples* out) const;
  /// The arc-length map of the plan.
  const ArcLengthMap* map() const noexcept { return &plan_->trajectory->map(); }

 private:
  friend Result<PlanSampler> make_plan_sampler(const Plan&, const SamplingOptions&, long long,
                                               ArcLengthReport*);
  friend Result<Samples> sample_plan(const Plan&, const SamplingOptions&, long long,
                                     ArcLengthReport*);
  // Writes samples [first, last) at out[at..] (arrays already sized).
  void fill(std::size_t first, std::size_t last, Samples* out, std::size_t at) const;
  const Plan* plan_ = nullptr;
  SamplingOptions::Mode mode_ = SamplingOptions::Mode::kParameter;
  std::size_t count_ = 0;
  int per_segment_ = 1;
  std::optional<double> spacing_;
  double fps_ = 30.0;
};

/// Validates the sampling request against `max_samples` (kLimitExceeded beyond it; kInvalidInput
/// for time sampling of an untimed path). `report` (not owned; may be null) receives the
/// plan's arc-length report.
Result<PlanSampler> make_plan_sampler(const Plan& plan, const SamplingOptions& sampling,
                                      long long max_samples, ArcLengthReport* report = nullptr);

/// Samples the plan as the document's `sampling` asks. `max_samples` bounds the count
/// (kLimitExceeded beyond it); `report` as for make_plan_sampler.
Result<Samples> sample_plan(const Plan& plan, const SamplingOptions& sampling,
                            long long max_samples, ArcLengthReport* report = nullptr);

}  // namespace flightpath

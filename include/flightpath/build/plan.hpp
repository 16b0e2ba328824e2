// The whole build pipeline in one call (build half): document → path → samples, with the
// summary the writers need.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "flightpath/build/arc_length_build.hpp"
#include "flightpath/build/document_spec.hpp"
#include "flightpath/runtime/arc_length.hpp"
#include "flightpath/runtime/error.hpp"
#include "flightpath/runtime/path.hpp"
#include "flightpath/runtime/sampling.hpp"
#include "flightpath/runtime/trajectory.hpp"

namespace flightpath {

/// A built flight path and what the writers report about it: the runtime Trajectory (path,
/// arc-length map, timeline, frame track, keys) and the build's own facts beside it. Sealed:
/// made only by build_plan() or plan_from_trajectory(), which derive every view from the
/// trajectory, so the per-segment and per-key tables always have the trajectory's sizes
/// (segment_length() and segment_start() one per segment, keyframe_u() and keyframe_s() one per
/// key, keyframe_time() one per key when timed and none otherwise, keyframe_roll() one per key or
/// none). Copies share the trajectory.
class Plan {
 public:
  /// The plan of a point at the origin, untimed, without frames.
  Plan();

  const Trajectory& trajectory() const noexcept { return *trajectory_; }
  const std::shared_ptr<const Trajectory>& shared_trajectory() const noexcept {
    return trajectory_;
  }
  const Path& path() const noexcept { return trajectory_->path(); }
  bool timed() const noexcept { return trajectory_->timed(); }
  /// The trajectory's timeline (empty when untimed).
  const Timeline& timeline() const noexcept { return trajectory_->timeline(); }
  /// Total arc length L.
  double length() const noexcept { return trajectory_->length(); }
  /// Tangent strategy name; empty for explicit segments.
  const std::string& strategy() const noexcept { return strategy_; }
  /// World units, per segment.
  const std::vector<double>& segment_length() const noexcept { return segment_length_; }
  /// Arc length at the start of each segment.
  const std::vector<double>& segment_start() const noexcept { return segment_start_; }
  /// Global parameter of each key (segment joins); a closed path ends with its first key
  /// again, at u = segment count and s = L.
  const std::vector<double>& keyframe_u() const noexcept { return keyframe_u_; }
  /// Arc length of each key.
  const std::vector<double>& keyframe_s() const noexcept { return keyframe_s_; }
  /// Absolute seconds, per key, when timed.
  const std::vector<double>& keyframe_time() const noexcept { return keyframe_time_; }
  /// Degrees, per key (empty when all are 0).
  const std::vector<double>& keyframe_roll() const noexcept { return keyframe_roll_; }
  /// The frame options the track was built with.
  const FrameOptions& frames() const noexcept { return frames_; }
  /// How the arc-length map was built (zeros for a loaded trajectory).
  const ArcLengthReport& arc_length() const noexcept { return arc_length_; }
  /// The timing options the timeline was built within (defaults for a loaded trajectory).
  const TimingOptions& timing() const noexcept { return timing_; }
  /// How a timeline under limits was built (zeros otherwise).
  const TimingReport& timing_report() const noexcept { return timing_report_; }

 private:
  friend Result<Plan> build_plan(const Document&);
  friend Plan plan_from_trajectory(std::shared_ptr<const Trajectory>, std::string);
  Plan(std::shared_ptr<const Trajectory> trajectory, std::string strategy,
       std::vector<double> keyframe_roll, FrameOptions frames, ArcLengthReport arc_length);

  std::shared_ptr<const Trajectory> trajectory_;
  std::string strategy_;
  std::vector<double> segment_length_, segment_start_;
  std::vector<double> keyframe_u_, keyframe_s_, keyframe_time_, keyframe_roll_;
  FrameOptions frames_;
  ArcLengthReport arc_length_;
  TimingOptions timing_;
  TimingReport timing_report_;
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
  bool timed() const noexcept { return plan_ && plan_->timed(); }
  /// Whether samples carry orientations.
  bool framed() const noexcept { return plan_ && plan_->trajectory().has_frames(); }
  /// Whether samples carry the camera's aim point, field of view, focus distance.
  bool aimed() const noexcept { return plan_ && plan_->trajectory().has_aim(); }
  bool has_fov() const noexcept { return plan_ && plan_->trajectory().has_fov(); }
  bool has_focus() const noexcept { return plan_ && plan_->trajectory().has_focus(); }
  /// Samples [first, last) into `out` (resized; `time`, `speed` and `acceleration` when the
  /// plan is timed, `orientation` with frames). Thread-safe: distinct threads may sample
  /// distinct ranges.
  void sample(std::size_t first, std::size_t last, Samples* out) const;
  /// The arc-length map of the plan.
  const ArcLengthMap* map() const noexcept { return &plan_->trajectory().map(); }
  /// The same sampler filling only u, s and position (the other arrays left empty, the three
  /// with the same bits), for writers asked for no more: no tangent, curvature, motion or
  /// frame is evaluated. Time sampling still fills every field (its s comes from the motion).
  PlanSampler positions_only() const noexcept {
    PlanSampler p = *this;
    p.positions_only_ = mode_ != SamplingOptions::Mode::kTime;
    return p;
  }

 private:
  friend Result<PlanSampler> make_plan_sampler(const Plan&, const SamplingOptions&, long long,
                                               ArcLengthReport*);
  friend Result<Samples> sample_plan(const Plan&, const SamplingOptions&, long long,
                                     ArcLengthReport*);
  // Writes samples [first, last) at out[at..] (arrays already sized).
  void fill(std::size_t first, std::size_t last, Samples* out, std::size_t at) const;
  // The same for u, s and position alone (arc-length and parameter sampling).
  void fill_positions(std::size_t first, std::size_t last, Samples* out) const;
  // Sample g's parameter (parameter sampling) or arc length (arc-length sampling).
  double parameter_of(std::size_t g) const noexcept;
  double distance_of(std::size_t g) const noexcept;
  const Plan* plan_ = nullptr;
  SamplingOptions::Mode mode_ = SamplingOptions::Mode::kParameter;
  std::size_t count_ = 0;
  int per_segment_ = 1;
  std::optional<double> spacing_;
  double fps_ = 30.0;
  bool positions_only_ = false;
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

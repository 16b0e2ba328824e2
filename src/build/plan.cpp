// The build pipeline: document → path → arc-length map → timeline → frame track = Trajectory,
// and the samples the document asks for, made from the trajectory by range.
#include "flightpath/build/plan.hpp"

#include <algorithm>
#include <cmath>

#include "detail/parallel.hpp"
#include "flightpath/build/camera_build.hpp"
#include "flightpath/build/frames.hpp"
#include "flightpath/build/limits.hpp"
#include "flightpath/runtime/arc_length.hpp"

namespace flightpath {
Plan::Plan() : Plan(std::make_shared<const Trajectory>(), {}, {}, {}, {}) {}

Plan::Plan(std::shared_ptr<const Trajectory> trajectory, std::string strategy,
           std::vector<double> keyframe_roll, FrameOptions frames, ArcLengthReport arc_length)
    : trajectory_(std::move(trajectory)),
      strategy_(std::move(strategy)),
      frames_(frames),
      arc_length_(arc_length) {
  const Trajectory& tr = *trajectory_;
  const ArcLengthMap& map = tr.map();
  const size_t n = static_cast<size_t>(tr.path().segment_count());
  segment_start_.resize(n);
  segment_length_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    segment_start_[i] = map.distance_at(static_cast<double>(i));
    const double end = i + 1 == n ? map.length() : map.distance_at(static_cast<double>(i + 1));
    segment_length_[i] = end - segment_start_[i];
  }
  for (const Trajectory::Key& k : tr.keys()) {
    keyframe_u_.push_back(k.u);
    keyframe_s_.push_back(k.s);
    if (tr.timed()) keyframe_time_.push_back(k.time);
  }
  // Roll is per key or nothing: a table of another size is not this trajectory's.
  if (keyframe_roll.size() == keyframe_u_.size()) keyframe_roll_ = std::move(keyframe_roll);
}

Result<Plan> build_plan(const Document& doc) {
  std::string strategy;
  ArcLengthReport arc_length;
  TimingReport timing_report;
  if (doc.kind == DocumentKind::kSurface)
    return Error::at(ErrorCode::kInvalidInput, Location::option("surface"),
                     "a surface is tessellated, not planned");
  // The reader checks these too; a document made in code gets the same guarantee of finite
  // results.
  if (Result<bool> extents = check_extents(doc); !extents) return extents.error();
  std::shared_ptr<const Path> path;
  if (doc.kind == DocumentKind::kSegments) {
    std::vector<BezierCurve> curves;
    curves.reserve(doc.segments.size());
    for (const auto& points : doc.segments) curves.emplace_back(points);
    if (doc.closed && doc.segments.front().front() != doc.segments.back().back())
      return Error::at(ErrorCode::kInvalidInput, Location::option("closed"),
                       "a closed segments document must end where it starts");
    path = std::make_shared<const Path>(std::move(curves), doc.closed);
  } else {
    Result<Path> built = build_path(doc.keyframes, doc.closed, doc.tangents);
    if (!built) return built.error();
    path = std::make_shared<const Path>(std::move(built).value());
    strategy = std::string(strategy_name(doc.tangents.strategy));
  }
  Result<ArcLengthMap> built_map = build_arc_length_map(path, {}, &arc_length);
  if (!built_map) return built_map.error();
  auto map = std::make_shared<const ArcLengthMap>(std::move(built_map).value());
  const double L = map->length();
  const int n = path->segment_count();

  // The keys: every segment join, and the end. A closed path passes its first key again at
  // the end (u = n, s = L), which is where the loop's time closes.
  const bool point_path = doc.kind == DocumentKind::kKeyframes && doc.keyframes.size() == 1;
  const int keys = point_path ? 1 : n + 1;
  std::vector<double> key_u, key_s;
  for (int k = 0; k < keys; ++k) {
    key_u.push_back(k);
    key_s.push_back(k < n ? map->distance_at(k) : L);
  }
  std::vector<double> key_roll;
  bool any_roll = false;
  for (const Keyframe& k : doc.keyframes) any_roll = any_roll || k.roll != 0.0;
  if (any_roll && doc.kind == DocumentKind::kKeyframes)
    for (int k = 0; k < keys; ++k)
      key_roll.push_back(doc.keyframes[static_cast<size_t>(k) % doc.keyframes.size()].roll);

  Timeline timeline;
  std::vector<double> key_time;
  // Each key's own timing limits; a closed path's last key is its first again, at the same
  // place (its speed limit) but at the end of the loop (not its window).
  std::vector<KeyTiming> key_timing;
  if (doc.kind == DocumentKind::kKeyframes)
    for (size_t k = 0; k < static_cast<size_t>(keys); ++k) {
      const Keyframe& key = doc.keyframes[k % doc.keyframes.size()];
      if (k < doc.keyframes.size())
        key_timing.push_back({key.max_speed, key.time_min, key.time_max});
      else
        key_timing.push_back({key.max_speed, {}, {}});
    }
  const bool key_times = !doc.keyframes.empty() && doc.keyframes.front().time.has_value();
  if (key_times) {
    if (doc.keyframes.size() < 2)
      return Error::at(ErrorCode::kInvalidInput, Location::option("keyframes"),
                       "keyframe times need at least 2 keyframes");
    // A closed path passes its first key again at the end: the last key must repeat the first
    // and give that time.
    if (path->closed() && doc.keyframes.size() != static_cast<size_t>(keys))
      return Error::at(ErrorCode::kInvalidInput, Location::option("keyframes"),
                       "a closed path with keyframe times needs a last keyframe that repeats the "
                       "first, with the time the loop closes");
    for (const Keyframe& k : doc.keyframes) key_time.push_back(*k.time);
    Result<Timeline> tl =
        build_timeline(*map, key_s, key_time, doc.timing, key_timing, &timing_report);
    if (!tl) return tl.error();
    timeline = std::move(tl).value();
  } else if (doc.timed) {
    Result<Timeline> tl = build_timeline(*map, key_s, {}, doc.timing, key_timing, &timing_report);
    if (!tl) return tl.error();
    timeline = std::move(tl).value();
    for (double s : key_s) key_time.push_back(timeline.time_at_distance(s));
  }

  Result<FrameTrack> frames = build_frame_track(*map, timeline, key_s, key_roll, doc.frames);
  if (!frames) return frames.error();

  std::vector<Trajectory::Key> trajectory_keys(static_cast<size_t>(keys));
  for (size_t k = 0; k < trajectory_keys.size(); ++k)
    trajectory_keys[k] = {key_u[k], key_s[k], k < key_time.size() ? key_time[k] : 0.0};
  auto trajectory = std::make_shared<const Trajectory>(
      std::move(map), std::move(timeline), std::move(frames).value(), std::move(trajectory_keys));
  // The camera rig is built on the trajectory it rides.
  Result<std::shared_ptr<const CameraTrack>> camera = build_camera_track(doc, *trajectory);
  if (!camera) return camera.error();
  if (camera.value()) {
    const Trajectory& tr = *trajectory;
    trajectory = std::make_shared<const Trajectory>(tr.shared_map(), tr.timeline(), tr.frames(),
                                                    tr.keys(), std::move(camera).value());
  }
  Plan plan(std::move(trajectory), std::move(strategy), std::move(key_roll), doc.frames,
            arc_length);
  plan.timing_ = doc.timing;
  plan.timing_report_ = timing_report;
  return plan;
}

Plan plan_from_trajectory(std::shared_ptr<const Trajectory> trajectory, std::string strategy) {
  if (!trajectory) trajectory = std::make_shared<const Trajectory>();
  FrameOptions frames;
  switch (trajectory->frames().mode()) {
    case FrameTrack::Mode::kFrenet:
      frames.mode = FrameOptions::Mode::kFrenet;
      break;
    case FrameTrack::Mode::kRmf:
      frames.mode = FrameOptions::Mode::kRmf;
      break;
    case FrameTrack::Mode::kUp:
      frames.mode = FrameOptions::Mode::kUp;
      break;
    case FrameTrack::Mode::kBank:
      frames.mode = FrameOptions::Mode::kBank;
      break;
    case FrameTrack::Mode::kNone:
      break;
  }
  return Plan(std::move(trajectory), std::move(strategy), {}, frames, {});
}

Result<PlanSampler> make_plan_sampler(const Plan& plan, const SamplingOptions& sampling,
                                      long long max_samples, ArcLengthReport* report) {
  PlanSampler out;
  out.plan_ = &plan;
  out.mode_ = sampling.mode;
  if (report) *report = plan.arc_length();
  const auto too_many = [&](const char* option, const std::string& what) {
    return Error::at(
        ErrorCode::kLimitExceeded, Location::option(option),
        what + " gives more than the limit of " + std::to_string(max_samples) + " samples");
  };
  const Trajectory& tr = plan.trajectory();
  switch (sampling.mode) {
    case SamplingOptions::Mode::kParameter: {
      out.per_segment_ = std::max(1, sampling.per_segment);
      const long long count =
          static_cast<long long>(tr.path().segment_count()) * out.per_segment_ + 1;
      if (count > max_samples)
        return too_many("sampling.per_segment",
                        "the request for " + std::to_string(count) + " samples");
      out.count_ = static_cast<size_t>(count);
      break;
    }
    case SamplingOptions::Mode::kArcLength:
      // s_k = k·L/(N-1) with `count`; s_k = k·d for k·d ≤ L and then L with `spacing`.
      if (sampling.spacing) {
        const double d = *sampling.spacing;
        const double steps = std::floor(tr.length() / d);
        if (!(steps + 2 <= static_cast<double>(max_samples)))
          return too_many(
              "sampling.spacing",
              "spacing " + std::to_string(d) + " over a length of " + std::to_string(tr.length()));
        out.spacing_ = d;
        out.count_ = static_cast<size_t>(steps) + 1;
        if (static_cast<double>(out.count_ - 1) * d < tr.length()) ++out.count_;
      } else {
        const long long count = sampling.count.value_or(100);
        if (count > max_samples)
          return Error::at(ErrorCode::kLimitExceeded, Location::option("sampling.count"),
                           "expected at most " + std::to_string(max_samples) + " samples, got " +
                               std::to_string(count));
        out.count_ = static_cast<size_t>(std::max(1LL, count));
      }
      break;
    case SamplingOptions::Mode::kTime: {
      if (!tr.timed())
        return Error::at(ErrorCode::kInvalidInput, Location::option("sampling.mode"),
                         "\"time\" sampling needs a timed path (\"timing\" or keyframe times)");
      out.fps_ = sampling.fps.value_or(30.0);
      const double duration = tr.duration();
      const double frames = std::floor(duration * out.fps_ + 1e-9);
      if (!(frames + 2 <= static_cast<double>(max_samples)))
        return too_many("sampling.fps", "the request");
      // t_k = start + k/fps up to the end, the end included.
      out.count_ = static_cast<size_t>(frames) + 1;
      if (std::min(static_cast<double>(out.count_ - 1) / out.fps_, duration) < duration)
        ++out.count_;
      break;
    }
    default:
      return Error::at(ErrorCode::kInternal, Location::option("sampling.mode"),
                       "unknown sampling mode");
  }
  return out;
}

double PlanSampler::parameter_of(size_t g) const noexcept {
  const Path& path = plan_->trajectory().path();
  const size_t seg = g / static_cast<size_t>(per_segment_);
  return seg >= static_cast<size_t>(path.segment_count())
             ? path.u_max()
             : static_cast<double>(seg) +
                   static_cast<double>(g % static_cast<size_t>(per_segment_)) / per_segment_;
}

double PlanSampler::distance_of(size_t g) const noexcept {
  const double length = plan_->trajectory().length();
  if (g + 1 == count_) return length;
  if (spacing_) return std::min(static_cast<double>(g) * *spacing_, length);
  return count_ > 1 ? length * static_cast<double>(g) / static_cast<double>(count_ - 1) : length;
}

void PlanSampler::fill_positions(size_t first, size_t last, Samples* out) const {
  const Trajectory& tr = plan_->trajectory();
  const ArcLengthMap& map = tr.map();
  const Path& path = tr.path();
  std::size_t interval = 0;  // The map's search hint, as Trajectory::Cursor keeps it.
  for (size_t k = 0; k < last - first; ++k) {
    const size_t g = first + k;
    // The steps of Trajectory::fill_state (and _at_parameter), so that the bits are the same.
    double u, s;
    if (mode_ == SamplingOptions::Mode::kParameter) {
      u = std::clamp(parameter_of(g), 0.0, path.u_max());
      s = map.distance_at(u);
    } else {
      s = std::clamp(distance_of(g), 0.0, map.length());
      u = map.parameter_at(s, &interval);
    }
    int segment;
    double t;
    path.locate(u, &segment, &t);
    out->u[k] = u;
    out->s[k] = s;
    out->position[k] = path.position_on(segment, t);
  }
}

void PlanSampler::fill(size_t first, size_t last, Samples* out, size_t at) const {
  const Trajectory& tr = plan_->trajectory();
  const double length = tr.length();
  const bool timed = tr.timed(), framed = tr.has_frames();
  const bool still = timed && length == 0.0 && count_ > 1;
  Trajectory::Cursor cursor;
  TrajectoryState state;
  for (size_t k = 0; k < last - first; ++k) {
    const size_t g = first + k;
    switch (mode_) {
      case SamplingOptions::Mode::kParameter:
        tr.fill_state_at_parameter(parameter_of(g), &cursor, &state);
        break;
      case SamplingOptions::Mode::kArcLength:
        tr.fill_state(distance_of(g), 0.0, false, &cursor, &state);
        break;
      case SamplingOptions::Mode::kTime: {
        const double t = g + 1 == count_ ? tr.end_time()
                                         : tr.start_time() + std::min(static_cast<double>(g) / fps_,
                                                                      tr.duration());
        tr.fill_state_at_time(t, &cursor, &state);
        break;
      }
    }
    // A zero-length path still takes its duration: with no distance to time them by, the samples
    // spread evenly over it.
    if (still && mode_ != SamplingOptions::Mode::kTime) {
      const double u = state.u;
      const double t = tr.start_time() +
                       tr.duration() * static_cast<double>(g) / static_cast<double>(count_ - 1);
      tr.fill_state(state.s, t, true, &cursor, &state);
      state.u = u;
    }
    const size_t i = at + k;
    out->u[i] = state.u;
    out->s[i] = state.s;
    out->position[i] = state.position;
    out->tangent[i] = state.tangent;
    out->curvature[i] = state.curvature;
    if (timed) {
      out->time[i] = state.time;
      out->speed[i] = state.speed;
      out->acceleration[i] = state.acceleration;
      out->lateral_accel[i] = state.lateral_accel;
      out->jerk[i] = state.jerk;
    }
    if (framed) out->orientation[i] = state.orientation;
    if (!out->aim.empty()) out->aim[i] = state.aim;
    if (!out->fov.empty()) out->fov[i] = state.fov;
    if (!out->focus_distance.empty()) out->focus_distance[i] = state.focus_distance;
  }
}

namespace {

void resize_samples(Samples* out, size_t n, bool timed, bool framed, const Trajectory& tr) {
  out->aim.resize(tr.has_aim() ? n : 0);
  out->fov.resize(tr.has_fov() ? n : 0);
  out->focus_distance.resize(tr.has_focus() ? n : 0);
  out->u.resize(n);
  out->s.resize(n);
  out->position.resize(n);
  out->tangent.resize(n);
  out->curvature.resize(n);
  out->time.resize(timed ? n : 0);
  out->speed.resize(timed ? n : 0);
  out->acceleration.resize(timed ? n : 0);
  out->lateral_accel.resize(timed ? n : 0);
  out->jerk.resize(timed ? n : 0);
  out->orientation.resize(framed ? n : 0);
}

}  // namespace

void PlanSampler::sample(size_t first, size_t last, Samples* out) const {
  last = std::min(last, count_);
  first = std::min(first, last);
  if (positions_only_) {
    resize_samples(out, 0, false, false, plan_->trajectory());
    out->u.resize(last - first);
    out->s.resize(last - first);
    out->position.resize(last - first);
    fill_positions(first, last, out);
    return;
  }
  resize_samples(out, last - first, timed(), framed(), plan_->trajectory());
  fill(first, last, out, 0);
}

Result<Samples> sample_plan(const Plan& plan, const SamplingOptions& sampling,
                            long long max_samples, ArcLengthReport* report) {
  Result<PlanSampler> made = make_plan_sampler(plan, sampling, max_samples, report);
  if (!made) return made.error();
  const PlanSampler& sampler = made.value();
  const size_t n = sampler.size();
  Samples out;
  resize_samples(&out, n, sampler.timed(), sampler.framed(), plan.trajectory());
  // Each sample is independent: large counts are split over worker threads.
  detail::for_each_range(n, n < (1u << 16) ? 1 : detail::worker_count(),
                         [&](unsigned, size_t lo, size_t hi) { sampler.fill(lo, hi, &out, lo); });
  return out;
}

}  // namespace flightpath

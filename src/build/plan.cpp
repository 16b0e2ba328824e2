// The build pipeline: document → path → samples.
#include "flightpath/build/plan.hpp"

#include <algorithm>
#include <cmath>

#include "detail/parallel.hpp"
#include "flightpath/build/frames.hpp"
#include "flightpath/runtime/arc_length.hpp"

namespace flightpath {

Result<Plan> build_plan(const Document& doc) {
  Plan plan;
  if (doc.kind == DocumentKind::kSurface)
    return Error::at(ErrorCode::kInvalidInput, Location::option("surface"),
                     "a surface is tessellated, not planned");
  if (doc.kind == DocumentKind::kSegments) {
    std::vector<BezierCurve> curves;
    curves.reserve(doc.segments.size());
    for (const auto& points : doc.segments) curves.emplace_back(points);
    if (doc.closed && doc.segments.front().front() != doc.segments.back().back())
      return Error::at(ErrorCode::kInvalidInput, Location::option("closed"),
                       "a closed segments document must end where it starts");
    plan.path = std::make_shared<const Path>(std::move(curves), doc.closed);
  } else {
    Result<Path> path = build_path(doc.keyframes, doc.closed, doc.tangents);
    if (!path) return path.error();
    plan.path = std::make_shared<const Path>(std::move(path).value());
    plan.strategy = std::string(strategy_name(doc.tangents.strategy));
  }
  const int n = plan.path->segment_count();
  plan.segment_length.resize(static_cast<size_t>(n));
  plan.segment_start.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    plan.segment_start[i] = plan.length;
    plan.segment_length[i] = segment_arc_length(*plan.path, i);
    plan.length += plan.segment_length[i];
  }
  const bool point_path = doc.kind == DocumentKind::kKeyframes && doc.keyframes.size() == 1;
  const int keys = point_path ? 1 : (plan.path->closed() ? n : n + 1);
  for (int k = 0; k < keys; ++k) {
    plan.keyframe_u.push_back(k);
    plan.keyframe_s.push_back(k < n ? plan.segment_start[static_cast<size_t>(k)] : plan.length);
  }
  plan.frames = doc.frames;
  bool any_roll = false;
  for (const Keyframe& k : doc.keyframes) any_roll = any_roll || k.roll != 0.0;
  if (any_roll && doc.kind == DocumentKind::kKeyframes)
    for (size_t k = 0; k < plan.keyframe_u.size(); ++k)
      plan.keyframe_roll.push_back(doc.keyframes[k % doc.keyframes.size()].roll);

  const bool key_times = !doc.keyframes.empty() && doc.keyframes.front().time.has_value();
  if (key_times) {
    // A closed path passes its first key again at the end: the last key must repeat the first
    // and give that time.
    if (plan.path->closed() && doc.keyframes.size() == plan.keyframe_u.size())
      return Error::at(ErrorCode::kInvalidInput, Location::option("keyframes"),
                       "a closed path with keyframe times needs a last keyframe that repeats the "
                       "first, with the time the loop closes");
    if (doc.keyframes.size() < 2)
      return Error::at(ErrorCode::kInvalidInput, Location::option("keyframes"),
                       "keyframe times need at least 2 keyframes");
    std::vector<double> times, dist;
    for (size_t k = 0; k < doc.keyframes.size(); ++k) {
      times.push_back(*doc.keyframes[k].time);
      dist.push_back(k < plan.keyframe_s.size() ? plan.keyframe_s[k] : plan.length);
    }
    Result<Timeline> tl = build_timeline(plan.length, dist, times, doc.timing);
    if (!tl) return tl.error();
    plan.timeline = std::move(tl).value();
    for (double t : times) plan.keyframe_time.push_back(t - times.front());
    if (plan.keyframe_roll.size() > plan.keyframe_time.size())
      plan.keyframe_roll.resize(plan.keyframe_time.size());
  } else if (doc.timed) {
    Result<Timeline> tl = build_timeline(plan.length, {}, {}, doc.timing);
    if (!tl) return tl.error();
    plan.timeline = std::move(tl).value();
    for (double s : plan.keyframe_s)
      plan.keyframe_time.push_back(plan.timeline->time_at_distance(s));
  }
  return plan;
}

Result<PlanSampler> make_plan_sampler(const Plan& plan, const SamplingOptions& sampling,
                                      long long max_samples, ArcLengthReport* report) {
  PlanSampler out;
  out.plan_ = &plan;
  out.mode_ = sampling.mode;
  const auto too_many = [&](const char* option, const std::string& what) {
    return Error::at(
        ErrorCode::kLimitExceeded, Location::option(option),
        what + " gives more than the limit of " + std::to_string(max_samples) + " samples");
  };
  switch (sampling.mode) {
    case SamplingOptions::Mode::kParameter: {
      out.per_segment_ = std::max(1, sampling.per_segment);
      // Where each segment starts in s: the plan's, or measured here for a hand-made plan.
      out.segment_start_ = plan.segment_start;
      if (out.segment_start_.size() != static_cast<size_t>(plan.path->segment_count())) {
        out.segment_start_.assign(static_cast<size_t>(plan.path->segment_count()), 0.0);
        for (int i = 1; i < plan.path->segment_count(); ++i)
          out.segment_start_[i] = out.segment_start_[i - 1] + segment_arc_length(*plan.path, i - 1);
      }
      const long long count =
          static_cast<long long>(plan.path->segment_count()) * out.per_segment_ + 1;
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
        const double steps = std::floor(plan.length / d);
        if (steps + 2 > static_cast<double>(max_samples))
          return too_many(
              "sampling.spacing",
              "spacing " + std::to_string(d) + " over a length of " + std::to_string(plan.length));
        out.spacing_ = d;
        out.count_ = static_cast<size_t>(steps) + 1;
        if (static_cast<double>(out.count_ - 1) * d < plan.length) ++out.count_;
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
      if (!plan.timeline)
        return Error::at(ErrorCode::kInvalidInput, Location::option("sampling.mode"),
                         "\"time\" sampling needs a timed path (\"timing\" or keyframe times)");
      out.fps_ = sampling.fps.value_or(30.0);
      const double duration = plan.timeline->duration();
      const double frames = std::floor(duration * out.fps_ + 1e-9);
      if (frames + 2 > static_cast<double>(max_samples))
        return too_many("sampling.fps", "the request");
      // t_k = k/fps up to the duration, the end included.
      out.count_ = static_cast<size_t>(frames) + 1;
      if (std::min(static_cast<double>(out.count_ - 1) / out.fps_, duration) < duration)
        ++out.count_;
      break;
    }
    default:
      return Error::at(ErrorCode::kInternal, Location::option("sampling.mode"),
                       "unknown sampling mode");
  }
  if (sampling.mode != SamplingOptions::Mode::kParameter ||
      plan.frames.mode != FrameOptions::Mode::kNone) {
    Result<ArcLengthMap> m = build_arc_length_map(plan.path, {}, report);
    if (!m) return m.error();
    out.map_ = std::make_shared<const ArcLengthMap>(std::move(m).value());
  }
  return out;
}

void PlanSampler::fill(size_t first, size_t last, Samples* out, size_t at) const {
  const Plan& plan = *plan_;
  const Path& path = *plan.path;
  const size_t n = last - first;
  const double length = plan.length;
  const bool timed = plan.timeline.has_value();
  // The driving value of each sample: u (parameter sampling), s, or time.
  switch (mode_) {
    case SamplingOptions::Mode::kParameter:
      for (size_t k = 0; k < n; ++k) {
        const size_t g = first + k;
        const size_t seg = g / static_cast<size_t>(per_segment_);
        out->u[at + k] =
            seg >= static_cast<size_t>(path.segment_count())
                ? path.u_max()
                : static_cast<double>(seg) +
                      static_cast<double>(g % static_cast<size_t>(per_segment_)) / per_segment_;
      }
      break;
    case SamplingOptions::Mode::kArcLength:
      for (size_t k = 0; k < n; ++k) {
        const size_t g = first + k;
        double s;
        if (spacing_)
          s = std::min(static_cast<double>(g) * *spacing_, length);
        else
          s = count_ > 1 ? length * static_cast<double>(g) / static_cast<double>(count_ - 1)
                         : length;
        out->s[at + k] = g + 1 == count_ ? length : s;
      }
      break;
    case SamplingOptions::Mode::kTime: {
      const double duration = plan.timeline->duration();
      for (size_t k = 0; k < n; ++k) {
        const size_t g = first + k;
        const double t =
            g + 1 == count_ ? duration : std::min(static_cast<double>(g) / fps_, duration);
        out->time[at + k] = t;
        out->s[at + k] = plan.timeline->distance_at(t);
      }
      break;
    }
  }
  if (mode_ == SamplingOptions::Mode::kParameter) {
    for (size_t k = at; k < at + n; ++k) {
      const double u = out->u[k];
      int i;
      double t;
      path.locate(u, &i, &t);
      out->s[k] = segment_start_[static_cast<size_t>(i)] + segment_arc_length(path, i, 0.0, t);
      out->position[k] = path.position(u);
      out->tangent[k] = path.tangent(u);
      out->curvature[k] = path.curvature(u);
    }
  } else {
    samples_at_distances(
        *map_, Span<const double>(out->s.data() + at, n), Span<double>(out->u.data() + at, n),
        Span<Vec3>(out->position.data() + at, n), Span<Vec3>(out->tangent.data() + at, n),
        Span<double>(out->curvature.data() + at, n));
  }
  if (timed) {
    const Timeline& tl = *plan.timeline;
    // A zero-length path still takes its duration: with no distance to time them by, the samples
    // spread evenly over it.
    const bool still = length == 0.0 && count_ > 1;
    for (size_t k = at; k < at + n; ++k) {
      if (mode_ != SamplingOptions::Mode::kTime)
        out->time[k] = still ? tl.duration() * static_cast<double>(first + (k - at)) /
                                   static_cast<double>(count_ - 1)
                             : tl.time_at_distance(out->s[k]);
      out->speed[k] = tl.speed_at(out->time[k]);
      out->acceleration[k] = tl.acceleration_at(out->time[k]);
    }
  }
}

namespace {

void resize_samples(Samples* out, size_t n, bool timed) {
  out->u.resize(n);
  out->s.resize(n);
  out->position.resize(n);
  out->tangent.resize(n);
  out->curvature.resize(n);
  out->time.resize(timed ? n : 0);
  out->speed.resize(timed ? n : 0);
  out->acceleration.resize(timed ? n : 0);
  out->orientation.clear();
}

}  // namespace

void PlanSampler::sample(size_t first, size_t last, Samples* out) const {
  last = std::min(last, count_);
  first = std::min(first, last);
  resize_samples(out, last - first, plan_->timeline.has_value());
  fill(first, last, out, 0);
}

Result<Samples> sample_plan(const Plan& plan, const SamplingOptions& sampling,
                            long long max_samples, ArcLengthReport* report) {
  Result<PlanSampler> made = make_plan_sampler(plan, sampling, max_samples, report);
  if (!made) return made.error();
  const PlanSampler& sampler = made.value();
  const size_t n = sampler.size();
  Samples out;
  resize_samples(&out, n, plan.timeline.has_value());
  // Each sample is independent: large counts are split over worker threads.
  detail::for_each_range(n, n < (1u << 16) ? 1 : detail::worker_count(),
                         [&](unsigned, size_t lo, size_t hi) { sampler.fill(lo, hi, &out, lo); });
  if (plan.frames.mode != FrameOptions::Mode::kNone) {
    Result<std::vector<Eigen::Quaterniond>> q = compute_orientations(
        *sampler.map_, out.s, out.speed, plan.keyframe_s, plan.keyframe_roll, plan.frames);
    if (!q) return q.error();
    out.orientation = std::move(q).value();
  }
  return out;
}

}  // namespace flightpath

// The build pipeline: document → path → samples.
#include "flightpath/plan.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include "flightpath/arc_length.hpp"
#include "flightpath/frames.hpp"

namespace flightpath {

Result<Plan> build_plan(const Document& doc) {
  Plan plan;
  if (doc.kind == DocumentKind::kSurface)
    return Error{ErrorCode::kInvalidInput, "/surface",
                 "a surface document is planned with \"flightpath surface\", not \"plan\""};
  if (doc.kind == DocumentKind::kSegments) {
    std::vector<BezierCurve> curves;
    curves.reserve(doc.segments.size());
    for (const auto& points : doc.segments) curves.emplace_back(points);
    if (doc.closed && doc.segments.front().front() != doc.segments.back().back())
      return Error{ErrorCode::kInvalidInput, "/closed",
                   "a closed segments document must end where it starts"};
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
      return Error{ErrorCode::kInvalidInput, "/keyframes",
                   "a closed path with keyframe times needs a last keyframe that repeats the "
                   "first, with the time the loop closes"};
    if (doc.keyframes.size() < 2)
      return Error{ErrorCode::kInvalidInput, "/keyframes",
                   "keyframe times need at least 2 keyframes"};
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

namespace {

// fill_samples_at_distances, split over worker threads for large counts: each sample is
// independent, and each thread's run of s stays sorted (O(1) lookups).
void fill_in_parallel(const ArcLengthMap& map, Samples* out) {
  const size_t n = out->s.size();
  out->u.resize(n);
  out->position.resize(n);
  out->tangent.resize(n);
  out->curvature.resize(n);
  const auto run = [&](size_t lo, size_t hi) {
    samples_at_distances(map, Span<const double>(out->s.data() + lo, hi - lo),
                         Span<double>(out->u.data() + lo, hi - lo),
                         Span<Vec3>(out->position.data() + lo, hi - lo),
                         Span<Vec3>(out->tangent.data() + lo, hi - lo),
                         Span<double>(out->curvature.data() + lo, hi - lo));
  };
  const size_t workers =
      n < (1u << 16) ? 1 : std::min<size_t>(std::max(1u, std::thread::hardware_concurrency()), 8);
  std::vector<std::thread> threads;
  for (size_t w = 1; w < workers; ++w)
    threads.emplace_back(run, n * w / workers, n * (w + 1) / workers);
  run(0, n / workers);
  for (std::thread& t : threads) t.join();
}

// Parameter and arc-length sampling (no timing, no frames).
Result<Samples> sample_geometry(const Plan& plan, const SamplingOptions& sampling,
                                long long max_samples, const ArcLengthMap* map) {
  switch (sampling.mode) {
    case SamplingOptions::Mode::kParameter: {
      const long long count =
          static_cast<long long>(plan.path->segment_count()) * sampling.per_segment + 1;
      if (count > max_samples)
        return Error{ErrorCode::kLimitExceeded, "/sampling/per_segment",
                     "the request gives " + std::to_string(count) +
                         " samples, more than the limit of " + std::to_string(max_samples) +
                         " (raise it with --max-samples)"};
      return sample_by_parameter(*plan.path, sampling.per_segment);
    }
    case SamplingOptions::Mode::kArcLength: {
      // s_k = k·L/(N-1) with `count`; s_k = k·d for k·d ≤ L and then L with `spacing`.
      const double length = plan.length;
      Samples out;
      if (sampling.spacing) {
        const double d = *sampling.spacing;
        const double steps = std::floor(length / d);
        if (steps + 2 > static_cast<double>(max_samples))
          return Error{ErrorCode::kLimitExceeded, "/sampling/spacing",
                       "spacing " + std::to_string(d) + " over a length of " +
                           std::to_string(length) + " gives more than the limit of " +
                           std::to_string(max_samples) + " samples (raise it with --max-samples)"};
        const size_t k_max = static_cast<size_t>(steps);
        out.s.reserve(k_max + 2);
        for (size_t k = 0; k <= k_max; ++k) out.s.push_back(std::min(k * d, length));
        if (out.s.back() < length) out.s.push_back(length);
      } else {
        const long long count = sampling.count.value_or(100);
        if (count > max_samples)
          return Error{ErrorCode::kLimitExceeded, "/sampling/count",
                       "expected at most " + std::to_string(max_samples) + " samples, got " +
                           std::to_string(count) + " (raise the limit with --max-samples)"};
        out.s.resize(static_cast<size_t>(count));
        for (long long k = 0; k < count; ++k)
          out.s[static_cast<size_t>(k)] =
              length * static_cast<double>(k) / static_cast<double>(count - 1);
        out.s.back() = length;
      }
      fill_in_parallel(*map, &out);
      return out;
    }
    case SamplingOptions::Mode::kTime:
      break;
  }
  return Error{ErrorCode::kInternal, "/sampling/mode", "unknown sampling mode"};
}

// Times, speeds, accelerations and orientations of samples whose s and u are known.
Result<bool> finish_samples(const Plan& plan, const ArcLengthMap* map, Samples* out) {
  if (plan.timeline) {
    const Timeline& tl = *plan.timeline;
    const size_t n = out->s.size();
    if (out->time.size() != n) {
      out->time.resize(n);
      for (size_t k = 0; k < n; ++k) out->time[k] = tl.time_at_distance(out->s[k]);
    }
    out->speed.resize(n);
    out->acceleration.resize(n);
    for (size_t k = 0; k < n; ++k) {
      out->speed[k] = tl.speed_at(out->time[k]);
      out->acceleration[k] = tl.acceleration_at(out->time[k]);
    }
  }
  if (plan.frames.mode != FrameOptions::Mode::kNone) {
    Result<std::vector<Eigen::Quaterniond>> q = compute_orientations(
        *map, out->s, out->speed, plan.keyframe_s, plan.keyframe_roll, plan.frames);
    if (!q) return q.error();
    out->orientation = std::move(q).value();
  }
  return true;
}

}  // namespace

Result<Samples> sample_plan(const Plan& plan, const SamplingOptions& sampling,
                            long long max_samples, ArcLengthReport* report) {
  const bool needs_map = sampling.mode != SamplingOptions::Mode::kParameter ||
                         plan.frames.mode != FrameOptions::Mode::kNone;
  std::optional<ArcLengthMap> map;
  if (needs_map) {
    Result<ArcLengthMap> m = build_arc_length_map(plan.path, {}, report);
    if (!m) return m.error();
    map = std::move(m).value();
  }
  Samples out;
  if (sampling.mode == SamplingOptions::Mode::kTime) {
    if (!plan.timeline)
      return Error{ErrorCode::kInvalidInput, "/sampling/mode",
                   "\"time\" sampling needs a timed path (\"timing\" or keyframe times)"};
    const double fps = sampling.fps.value_or(30.0);
    const double duration = plan.timeline->duration();
    const double frames = std::floor(duration * fps + 1e-9);
    if (frames + 2 > static_cast<double>(max_samples))
      return Error{ErrorCode::kLimitExceeded, "/sampling/fps",
                   "the request gives more than the limit of " + std::to_string(max_samples) +
                       " samples (raise it with --max-samples)"};
    // t_k = k/fps up to the duration, the end included.
    for (size_t k = 0; k <= static_cast<size_t>(frames); ++k)
      out.time.push_back(std::min(static_cast<double>(k) / fps, duration));
    if (out.time.back() < duration) out.time.push_back(duration);
    out.s.resize(out.time.size());
    for (size_t k = 0; k < out.time.size(); ++k) out.s[k] = plan.timeline->distance_at(out.time[k]);
    fill_in_parallel(*map, &out);
  } else {
    Result<Samples> base = sample_geometry(plan, sampling, max_samples, map ? &*map : nullptr);
    if (!base) return base.error();
    out = std::move(base).value();
  }
  Result<bool> done = finish_samples(plan, map ? &*map : nullptr, &out);
  if (!done) return done.error();
  return out;
}

}  // namespace flightpath

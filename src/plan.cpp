// The build pipeline: document → path → samples.
#include "flightpath/plan.hpp"

#include <cmath>

#include "flightpath/arc_length.hpp"

namespace flightpath {

Result<Plan> build_plan(const Document& doc) {
  Plan plan;
  if (doc.kind == DocumentKind::kSurface)
    return Error{ErrorCode::kInvalidInput, "/surface",
                 "a surface document is planned with \"flightpath surface\", not \"plan\""};
  for (size_t i = 0; i < doc.keyframes.size(); ++i)
    if (doc.keyframes[i].time)
      return Error{ErrorCode::kInvalidInput, "/keyframes/" + std::to_string(i) + "/time",
                   "keyframe times are not supported by this version of flightpath"};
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
  for (int k = 0; k < keys; ++k) plan.keyframe_u.push_back(k);
  return plan;
}

Result<Samples> sample_plan(const Plan& plan, const SamplingOptions& sampling,
                            long long max_samples, ArcLengthReport* report) {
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
      Result<ArcLengthMap> map = build_arc_length_map(plan.path, {}, report);
      if (!map) return map.error();
      fill_samples_at_distances(map.value(), &out);
      return out;
    }
    case SamplingOptions::Mode::kTime:
      return Error{ErrorCode::kInvalidInput, "/sampling/mode",
                   "\"time\" sampling is not supported by this version of flightpath"};
  }
  return Error{ErrorCode::kInternal, "/sampling/mode", "unknown sampling mode"};
}

}  // namespace flightpath

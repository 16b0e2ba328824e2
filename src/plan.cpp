// The build pipeline: document → path → samples.
#include "flightpath/plan.hpp"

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
    plan.path = Path(std::move(curves), doc.closed);
  } else {
    Result<Path> path = build_path(doc.keyframes, doc.closed, doc.tangents);
    if (!path) return path.error();
    plan.path = std::move(path).value();
    plan.strategy = std::string(strategy_name(doc.tangents.strategy));
  }
  const int n = plan.path.segment_count();
  plan.segment_length.resize(static_cast<size_t>(n));
  plan.segment_start.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    plan.segment_start[i] = plan.length;
    plan.segment_length[i] = segment_arc_length(plan.path, i);
    plan.length += plan.segment_length[i];
  }
  const bool point_path = doc.kind == DocumentKind::kKeyframes && doc.keyframes.size() == 1;
  const int keys = point_path ? 1 : (plan.path.closed() ? n : n + 1);
  for (int k = 0; k < keys; ++k) plan.keyframe_u.push_back(k);
  return plan;
}

Result<Samples> sample_plan(const Plan& plan, const SamplingOptions& sampling,
                            long long max_samples) {
  switch (sampling.mode) {
    case SamplingOptions::Mode::kParameter: {
      const long long count =
          static_cast<long long>(plan.path.segment_count()) * sampling.per_segment + 1;
      if (count > max_samples)
        return Error{ErrorCode::kLimitExceeded, "/sampling/per_segment",
                     "the request gives " + std::to_string(count) +
                         " samples, more than the limit of " + std::to_string(max_samples) +
                         " (raise it with --max-samples)"};
      return sample_by_parameter(plan.path, sampling.per_segment);
    }
    case SamplingOptions::Mode::kArcLength:
      return Error{ErrorCode::kInvalidInput, "/sampling/mode",
                   "\"arclength\" sampling is not supported by this version of flightpath"};
    case SamplingOptions::Mode::kTime:
      return Error{ErrorCode::kInvalidInput, "/sampling/mode",
                   "\"time\" sampling is not supported by this version of flightpath"};
  }
  return Error{ErrorCode::kInternal, "/sampling/mode", "unknown sampling mode"};
}

}  // namespace flightpath

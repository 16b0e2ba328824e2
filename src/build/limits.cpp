// Ranges of a document's numbers and the cost model of a request (limits.hpp).
#include "flightpath/build/limits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "detail/number_format.hpp"

namespace flightpath {
namespace {

constexpr long long kSaturated = std::numeric_limits<long long>::max();

// a·b saturated at kSaturated, for a, b ≥ 0.
long long times(long long a, long long b) noexcept {
  if (a == 0 || b == 0) return 0;
  return a > kSaturated / b ? kSaturated : a * b;
}
long long plus(long long a, long long b) noexcept {
  return a > kSaturated - b ? kSaturated : a + b;
}

// A count from a double, saturated (NaN counts as unbounded).
long long saturate(double count) noexcept {
  if (!(count < 9e18)) return kSaturated;
  return static_cast<long long>(std::max(count, 0.0));
}

// Work counts, in messages: whole numbers up to 10^6, then three significant digits.
std::string amount(long long v) {
  if (v < 1'000'000) return std::to_string(v);
  if (v == kSaturated) return "more than 9.2e18";
  std::string s;
  append_number(s, static_cast<double>(v), 3);
  return s;
}

Error out_of_range(Location where, const std::string& what, double value) {
  return Error::at(ErrorCode::kInvalidInput, std::move(where),
                   "expected " + what + ", got " + format_number(value));
}

const std::string kCoordinateRange =
    "coordinates within ±" + format_number(kMaxCoordinate) + " (the documented limit)";

// The first coordinate of p beyond kMaxCoordinate, or -1.
int beyond(const Vec3& p) noexcept {
  for (int k = 0; k < 3; ++k)
    if (!(std::abs(p[k]) <= kMaxCoordinate)) return k;
  return -1;
}

Result<bool> check_point(const Vec3& p, Location where) {
  const int k = beyond(p);
  if (k < 0) return true;
  return out_of_range(std::move(where), kCoordinateRange, p[k]);
}

Result<bool> check_positive(const std::optional<double>& v, const char* option) {
  if (!v || (*v >= kMinPositive && *v <= kMaxPositive)) return true;
  return out_of_range(Location::option(option),
                      "a number from " + format_number(kMinPositive) + " to " +
                          format_number(kMaxPositive) + " (the documented limit)",
                      *v);
}

}  // namespace

Result<bool> check_key_intervals(const std::vector<Keyframe>& keys) {
  for (size_t i = 1; i < keys.size(); ++i)
    if (keys[i].time && keys[i - 1].time && *keys[i].time - *keys[i - 1].time < kMinPositive)
      return out_of_range(Location::key(static_cast<int>(i), "time"),
                          "a time at least " + format_number(kMinPositive) +
                              " s after the previous key's " + format_number(*keys[i - 1].time) +
                              " (the shortest key interval)",
                          *keys[i].time);
  return true;
}

Result<bool> check_closing_key(const std::vector<Keyframe>& keys, bool closed) {
  if (!closed || keys.size() < 2 || keys.back().position != keys.front().position) return true;
  const Keyframe &first = keys.front(), &last = keys.back();
  const int at = static_cast<int>(keys.size() - 1);
  const auto unused = [&](const char* name) {
    return Error::at(ErrorCode::kInvalidInput, Location::key(at, name),
                     std::string("conflicts with key 0's ") + name +
                         ": on a closed path this key repeats key 0, whose handles and roll "
                         "hold at the join (give it on key 0)");
  };
  for (const auto& [field, name] :
       {std::pair{&Keyframe::tangent, "tangent"}, std::pair{&Keyframe::tangent_in, "tangent_in"},
        std::pair{&Keyframe::tangent_out, "tangent_out"}})
    if (last.*field && last.*field != first.*field) return unused(name);
  for (const auto& [field, name] :
       {std::pair{&Keyframe::tension, "tension"}, std::pair{&Keyframe::continuity, "continuity"},
        std::pair{&Keyframe::bias, "bias"}, std::pair{&Keyframe::roll, "roll"}})
    if (last.*field != first.*field) return unused(name);
  return true;
}

Result<bool> check_extents(const Document& doc) {
  if (Result<bool> r = check_key_intervals(doc.keyframes); !r) return r;
  if (Result<bool> r = check_closing_key(doc.keyframes, doc.closed); !r) return r;
  for (size_t i = 0; i < doc.keyframes.size(); ++i) {
    const Keyframe& key = doc.keyframes[i];
    const int at = static_cast<int>(i);
    if (Result<bool> r = check_point(key.position, Location::key(at, "position")); !r) return r;
    for (const auto& [tangent, name] :
         {std::pair{&key.tangent, "tangent"}, std::pair{&key.tangent_in, "tangent_in"},
          std::pair{&key.tangent_out, "tangent_out"}})
      if (*tangent)
        if (Result<bool> r = check_point(**tangent, Location::key(at, name)); !r) return r;
    for (const auto& [time, name] :
         {std::pair{&key.time, "time"}, std::pair{&key.time_min, "time_min"},
          std::pair{&key.time_max, "time_max"}})
      if (*time && !(std::abs(**time) <= kMaxTime))
        return out_of_range(
            Location::key(at, name),
            "a time within ±" + format_number(kMaxTime) + " s (the documented limit)", **time);
    if (key.max_speed && !(*key.max_speed >= kMinPositive && *key.max_speed <= kMaxPositive))
      return out_of_range(Location::key(at, "max_speed"),
                          "a number from " + format_number(kMinPositive) + " to " +
                              format_number(kMaxPositive) + " (the documented limit)",
                          *key.max_speed);
    if (!(std::abs(key.roll) <= kMaxRollDegrees))
      return out_of_range(
          Location::key(at, "roll"),
          "a roll within ±" + format_number(kMaxRollDegrees) + " degrees (the documented limit)",
          key.roll);
  }
  // Control points are named by their own pointer, /segments/i/k (dots become slashes).
  for (size_t i = 0; i < doc.segments.size(); ++i)
    for (size_t k = 0; k < doc.segments[i].size(); ++k)
      if (Result<bool> r = check_point(
              doc.segments[i][k],
              Location::option("segments." + std::to_string(i) + "." + std::to_string(k)));
          !r)
        return r;
  const SurfaceSpec& surface = doc.surface;
  for (size_t k = 0; k < surface.points.size(); ++k) {
    const size_t columns = static_cast<size_t>(std::max(surface.columns, 1));
    if (Result<bool> r = check_point(
            surface.points[k], Location::option("surface.points." + std::to_string(k / columns) +
                                                "." + std::to_string(k % columns)));
        !r)
      return r;
  }
  if (doc.kind == DocumentKind::kSurface) return true;
  const TimingOptions& t = doc.timing;
  for (const auto& [value, option] :
       {std::pair{&t.speed, "timing.speed"}, std::pair{&t.duration, "timing.duration"},
        std::pair{&t.ease_time, "timing.ease_time"}, std::pair{&t.max_speed, "timing.max_speed"},
        std::pair{&t.max_accel, "timing.max_accel"},
        std::pair{&t.max_lateral_accel, "timing.max_lateral_accel"},
        std::pair{&t.max_jerk, "timing.max_jerk"}})
    if (Result<bool> r = check_positive(*value, option); !r) return r;
  if (Result<bool> r = check_point(doc.frames.up, Location::option("frames.up")); !r) return r;
  if (Result<bool> r = check_positive(doc.frames.gravity, "frames.gravity"); !r) return r;
  const SamplingOptions& s = doc.sampling;
  if (s.spacing && !(std::isfinite(*s.spacing) && *s.spacing > 0.0))
    return out_of_range(Location::option("sampling.spacing"), "a finite number > 0", *s.spacing);
  if (s.fps && !(std::isfinite(*s.fps) && *s.fps > 0.0))
    return out_of_range(Location::option("sampling.fps"), "a finite number > 0", *s.fps);
  return true;
}

long long sample_count(const Plan& plan, const SamplingOptions& sampling) noexcept {
  switch (sampling.mode) {
    case SamplingOptions::Mode::kParameter:
      return plus(times(plan.path().segment_count(), std::max(1, sampling.per_segment)), 1);
    case SamplingOptions::Mode::kArcLength:
      if (sampling.spacing) return plus(saturate(std::floor(plan.length() / *sampling.spacing)), 2);
      return std::max(1LL, sampling.count.value_or(100));
    case SamplingOptions::Mode::kTime:
      if (!plan.timed()) return 0;  // An error of its own (time sampling of an untimed path).
      return plus(saturate(std::floor(plan.timeline().duration() * sampling.fps.value_or(30.0))),
                  2);
  }
  return 0;
}

namespace {

const char* count_option(const SamplingOptions& sampling) {
  switch (sampling.mode) {
    case SamplingOptions::Mode::kParameter:
      return "sampling.per_segment";
    case SamplingOptions::Mode::kArcLength:
      return sampling.spacing ? "sampling.spacing" : "sampling.count";
    case SamplingOptions::Mode::kTime:
      return "sampling.fps";
  }
  return "sampling";
}

// The limit error for `count` samples (and `build` units of building) at highest degree `d`;
// `cubic` of the build units are the cubic segments' (`cubic_segments` of them), named at
// `cubic_where` when they are the most of the cost.
Result<bool> check_counts(long long count, long long build, int highest, int highest_segment,
                          const SamplingOptions& sampling, const WorkLimits& limits,
                          long long cubic_segments = 0, const char* cubic_where = "keyframes",
                          bool framed = false) {
  if (count > limits.max_samples)
    return Error::at(ErrorCode::kLimitExceeded, Location::option(count_option(sampling)),
                     "the request for " + amount(count) + " samples is above the limit of " +
                         std::to_string(limits.max_samples));
  const long long cubic =
      times(kBuildWorkPerCubic + (framed ? kFrameWorkPerCubic : 0), cubic_segments);
  if (highest <= 3) {
    if (cubic <= limits.max_work) return true;
    return Error::at(ErrorCode::kLimitExceeded, Location::option(cubic_where),
                     "building " + amount(cubic_segments) + " cubic segments" +
                         (framed ? " and their frames" : "") + " costs " + amount(cubic) +
                         " units of work, above the limit of " + amount(limits.max_work));
  }
  build = plus(build, cubic);
  const long long sample_work = times(count, times(kSampleWork, highest + 1));
  const long long work = plus(build, sample_work);
  if (work <= limits.max_work) return true;
  const std::string what = "segments of degree up to " + std::to_string(highest) + " cost " +
                           amount(work) + " units of work (" +
                           (build > 0 ? "building them and " : "") + amount(count) +
                           " samples), above the limit of " + amount(limits.max_work);
  // Name what to lower: the samples when they dominate, else the segments themselves.
  if (sample_work >= work / 2)
    return Error::at(ErrorCode::kLimitExceeded, Location::option(count_option(sampling)), what);
  return Error::at(ErrorCode::kLimitExceeded, Location::segment(highest_segment), what);
}

}  // namespace

long long document_build_work(const Document& doc, int* highest_segment) noexcept {
  // Only segments of degree above 3: cubic ones are counted by check_document_work.
  long long build = 0;
  int highest = -1, at = 0;
  if (doc.kind == DocumentKind::kSegments)
    for (size_t i = 0; i < doc.segments.size(); ++i) {
      const int d = static_cast<int>(doc.segments[i].size()) - 1;
      if (d > highest) highest = d, at = static_cast<int>(i);
      if (d > 3) build = plus(build, times(kBuildWorkPerDegree2, times(d + 1, d + 1)));
    }
  if (highest_segment) *highest_segment = at;
  return build;
}

Result<bool> check_document_work(const Document& doc, const WorkLimits& limits) {
  if (doc.kind == DocumentKind::kSurface) return true;
  // Keyframes make cubic segments, one per consecutive pair (and a closing one).
  int highest = 3, highest_segment = 0;
  long long segments = 0;
  const long long build = document_build_work(doc, &highest_segment);
  if (doc.kind == DocumentKind::kKeyframes) {
    const auto& keys = doc.keyframes;
    const bool closing =
        doc.closed && keys.size() > 1 && keys.back().position != keys.front().position;
    segments = std::max<long long>(1, static_cast<long long>(keys.size()) - (closing ? 0 : 1));
  } else {
    segments = static_cast<long long>(doc.segments.size());
    highest = doc.segments.empty()
                  ? 0
                  : static_cast<int>(doc.segments[static_cast<size_t>(highest_segment)].size()) - 1;
  }
  const SamplingOptions& s = doc.sampling;
  long long count = 0;  // Unknown before the length is: checked after building.
  if (s.mode == SamplingOptions::Mode::kParameter)
    count = plus(times(segments, std::max(1, s.per_segment)), 1);
  else if (s.mode == SamplingOptions::Mode::kArcLength && !s.spacing)
    count = std::max(1LL, s.count.value_or(100));
  long long cubic_segments = segments;
  if (doc.kind == DocumentKind::kSegments) {
    cubic_segments = 0;
    for (const auto& segment : doc.segments) cubic_segments += segment.size() <= 4 ? 1 : 0;
  }
  return check_counts(count, build, highest, highest_segment, s, limits, cubic_segments,
                      doc.kind == DocumentKind::kSegments ? "segments" : "keyframes",
                      doc.frames.mode != FrameOptions::Mode::kNone);
}

Result<bool> check_compare_work(long long segments, int strategies, int samples_per_segment,
                                const WorkLimits& limits) {
  const long long m = std::max(samples_per_segment, 1);
  const long long per_segment =
      plus(kCompareWorkPerSegment, times(kCompareWorkPerPair, m * (m - 1) / 2));
  const long long work = times(times(segments, strategies), per_segment);
  if (work <= limits.max_work) return true;
  return Error::at(ErrorCode::kLimitExceeded, Location::option("keyframes"),
                   "comparing " + std::to_string(strategies) + " tangent strategies on " +
                       amount(segments) + " segments costs " + amount(work) +
                       " units of work, above the limit of " + amount(limits.max_work));
}

Result<bool> check_plan_work(const Plan& plan, const SamplingOptions& sampling,
                             const WorkLimits& limits) {
  const Path& path = plan.path();
  int highest = 0, highest_segment = 0;
  for (int i = 0; i < path.segment_count(); ++i)
    if (path.segment(i).degree() > highest) highest = path.segment(i).degree(), highest_segment = i;
  return check_counts(sample_count(plan, sampling), 0, highest, highest_segment, sampling, limits);
}

Result<bool> check_surface_work(const SurfaceSpec& surface, const WorkLimits& limits) {
  const long long rows = surface.rows, cols = surface.columns;
  const long long ri = std::max(surface.resolution_i, 2), rj = std::max(surface.resolution_j, 2);
  const long long work = times(rj, plus(times(2, times(rows, cols)), times(3, times(rows, ri))));
  if (work <= limits.max_work) return true;
  return Error::at(ErrorCode::kLimitExceeded, Location::option("surface.resolution"),
                   "a " + std::to_string(rows) + "×" + std::to_string(cols) + " control grid at " +
                       std::to_string(ri) + "×" + std::to_string(rj) + " vertices costs " +
                       amount(work) + " units of work, above the limit of " +
                       amount(limits.max_work));
}

}  // namespace flightpath

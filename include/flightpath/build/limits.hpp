// The ranges a document's numbers must lie in and the work a request may ask for (build half),
// checked before anything is built, so that every accepted document gives finite output within
// a bounded time. The reader checks types and shapes; these checks add magnitudes and cost.
#pragma once

#include "flightpath/build/document_spec.hpp"
#include "flightpath/build/plan.hpp"
#include "flightpath/runtime/error.hpp"

namespace flightpath {

/// Largest |coordinate| of a position, tangent, control point, surface point or up vector, in
/// world units. Within it every derived quantity (lengths, speeds, glTF's float32 values) is far
/// from overflow: a path of 10^7 degree-255 segments is at most about 10^25 long.
inline constexpr double kMaxCoordinate = 1e15;
/// Largest |time| of a keyframe, seconds.
inline constexpr double kMaxTime = 1e15;
/// Largest |roll| of a keyframe, degrees.
inline constexpr double kMaxRollDegrees = 1e6;
/// The range of every positive timing and frame quantity (speed, duration, ease_time, max_speed,
/// max_accel, gravity): a duration of 1e-300 would ask for a speed of 1e300 and an acceleration
/// beyond the double range.
inline constexpr double kMinPositive = 1e-9;
inline constexpr double kMaxPositive = 1e15;

/// The default of WorkLimits::max_work: about three seconds of one core.
inline constexpr long long kDefaultMaxWork = 2'000'000'000LL;

/// The cost model, in work units of 1.5 to 2.5 ns (one control point of one Bernstein sum):
/// - building a segment of degree d > 3 (its arc-length map and frame grid) costs
///   kBuildWorkPerDegree2·(d+1)²;
/// - a sample on a path whose highest degree is d > 3 costs kSampleWork·(d+1);
/// - tessellating an R×C control grid at RI×RJ vertices costs RJ·(2·R·C + 3·R·RI).
/// - building a segment of degree d ≤ 3 (every keyframe path's) costs kBuildWorkPerCubic: its
///   arc-length map on a random walk, the hard case (about 16 µs of one core; a smooth path's
///   takes about a third of that), and kFrameWorkPerCubic more when frames are built (the
///   frame track's grid, refined in up to 12 rounds over the whole path where the frame turns
///   fast: about 300 µs a segment of a random walk, glTF's default "up" frames);
/// - `flightpath compare` measures every tangent strategy's path: each segment of each costs
///   kCompareWorkPerSegment (its length, bending energy, curvature grid and peaks: about 200
///   curvature evaluations on a random walk) and kCompareWorkPerPair for each pair of sample
///   chords its loop search may test (m(m−1)/2 at m samples a segment).
/// Samples on a cubic path are bounded by their sample limit.
inline constexpr long long kBuildWorkPerDegree2 = 8192;
inline constexpr long long kSampleWork = 8;
inline constexpr long long kBuildWorkPerCubic = 8192;
inline constexpr long long kFrameWorkPerCubic = 131072;
inline constexpr long long kCompareWorkPerSegment = 3072;
inline constexpr long long kCompareWorkPerPair = 4;

struct WorkLimits {
  long long max_samples = 10'000'000;    ///< Largest sample count.
  long long max_work = kDefaultMaxWork;  ///< Largest total work (units above).
};

/// Checks that consecutive key times (when given) are at least kMinPositive seconds apart: a
/// shorter interval asks for derivatives distance/dt^k beyond the double range. Errors:
/// kInvalidInput at the later key's time.
Result<bool> check_key_intervals(const std::vector<Keyframe>& keys);

/// On a closed path whose last key repeats the first, the last key is the first again: its
/// tangent, tangent_in, tangent_out, tension, continuity, bias and roll would be dropped, so
/// each must be absent or equal to key 0's. Errors: kInvalidInput at the last key's field.
Result<bool> check_closing_key(const std::vector<Keyframe>& keys, bool closed);

/// Checks every number of `document` against the ranges above, its key intervals and its
/// closing key (above). Errors: kInvalidInput with the
/// location of the first number out of range (key i's position, option timing.duration, ...).
Result<bool> check_extents(const Document& document);

/// The number of samples `sampling` gives on `plan` (for spacing and fps, an upper bound by at
/// most one). Saturates at the largest long long.
long long sample_count(const Plan& plan, const SamplingOptions& sampling) noexcept;

/// The work of building `document`'s segments (those of degree above 3, units above), saturating,
/// and in `*highest_segment` (when not null) the index of its segment of highest degree: what
/// check_document_work bounds for one document and a fleet bounds over all its paths.
long long document_build_work(const Document& document, int* highest_segment = nullptr) noexcept;

/// Before building: checks the work of building `document`'s segments (cubic ones included) and
/// of the samples whose count is known without the path's length (parameter sampling,
/// arc-length sampling by count) against limits. Errors: kLimitExceeded at the sampling option
/// that sets the count (sampling.count, sampling.per_segment), at the segment of highest degree,
/// or, for a path of cubic segments whose building costs too much, at option keyframes (or
/// segments).
Result<bool> check_document_work(const Document& document, const WorkLimits& limits);

/// Before `flightpath compare` measures `strategies` tangent strategies on `segments` cubic
/// segments at `samples_per_segment` samples each: checks their work (units above) against
/// limits.max_work. Errors: kLimitExceeded at option keyframes.
Result<bool> check_compare_work(long long segments, int strategies, int samples_per_segment,
                                const WorkLimits& limits);

/// After building: checks the sample count `sampling` gives on `plan` against limits.max_samples
/// and the samples' work against limits.max_work. Errors: kLimitExceeded at the sampling option
/// that sets the count (sampling.count, .spacing, .per_segment, .fps).
Result<bool> check_plan_work(const Plan& plan, const SamplingOptions& sampling,
                             const WorkLimits& limits);

/// Checks the tessellation of `surface` against limits.max_work. Errors: kLimitExceeded at option
/// surface.resolution.
Result<bool> check_surface_work(const SurfaceSpec& surface, const WorkLimits& limits);

}  // namespace flightpath

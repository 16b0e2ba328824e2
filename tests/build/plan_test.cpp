// The plan pipeline's sampling: PlanSampler by range against the runtime's own sampling
// functions (the independent reference), sample_plan's threaded fill against one thread, and
// the streamed writers against the materialized ones.
#include "flightpath/build/plan.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <sstream>
#include <utility>

#include "flightpath/io/document.hpp"
#include "flightpath/io/writers.hpp"
#include "test_util.hpp"

namespace flightpath {
namespace {

Document load_example(const std::string& name) {
  const std::string path = test::source_path("examples/" + name);
  Result<Document> doc = read_document(test::read_file(path), path);
  EXPECT_TRUE(doc) << (doc ? "" : doc.error().message);
  return doc.value();
}

// A 40-key random walk: sharp turns, unequal spacing.
Document random_walk() {
  std::mt19937_64 rng(5);
  Document doc;
  for (const Vec3& p : test::random_points(rng, 40, 10.0)) {
    Keyframe key;
    key.position = p;
    doc.keyframes.push_back(key);
  }
  return doc;
}

// The samples [0, n) fetched in ranges of irregular sizes, as the streaming writers fetch them.
// Independent references: samples at u = i + k/per_segment with s by quadrature segment by
// segment (not the map), and samples at given distances through the map's parameter_at alone
// (not the trajectory's cursor walk).
Samples reference_by_parameter(const Path& path, int per_segment) {
  Samples out;
  for (int i = 0; i < path.segment_count(); ++i)
    for (int k = 0; k < per_segment; ++k) out.u.push_back(i + static_cast<double>(k) / per_segment);
  out.u.push_back(path.u_max());
  double start = 0.0;
  int current = 0;
  for (double u : out.u) {
    int i;
    double t;
    path.locate(u, &i, &t);
    while (current < i) start += segment_arc_length(path, current++);
    out.s.push_back(start + segment_arc_length(path, i, 0.0, t));
    out.position.push_back(path.position(u));
    out.tangent.push_back(path.tangent(u));
    out.curvature.push_back(path.curvature(u));
  }
  return out;
}

void reference_at_distances(const ArcLengthMap& map, Samples* out) {
  for (double s : out->s) {
    const double u = map.parameter_at(s);
    out->u.push_back(u);
    out->position.push_back(map.path().position(u));
    out->tangent.push_back(map.path().tangent(u));
    out->curvature.push_back(map.path().curvature(u));
  }
}

Samples in_ranges(const PlanSampler& sampler) {
  Samples all;
  std::mt19937_64 rng(3);
  for (size_t first = 0; first < sampler.size();) {
    const size_t last = std::min(sampler.size(), first + 1 + rng() % 700);
    Samples block;
    sampler.sample(first, last, &block);
    EXPECT_EQ(block.size(), last - first);
    const auto append = [](auto& to, const auto& from) {
      to.insert(to.end(), from.begin(), from.end());
    };
    append(all.u, block.u);
    append(all.s, block.s);
    append(all.position, block.position);
    append(all.tangent, block.tangent);
    append(all.curvature, block.curvature);
    append(all.time, block.time);
    append(all.speed, block.speed);
    append(all.acceleration, block.acceleration);
    first = last;
  }
  return all;
}

void expect_same(const Samples& a, const Samples& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.s, b.s);
  EXPECT_EQ(a.curvature, b.curvature);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.speed, b.speed);
  EXPECT_EQ(a.acceleration, b.acceleration);
  for (size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a.position[k], b.position[k]) << k;
    ASSERT_EQ(a.tangent[k], b.tangent[k]) << k;
  }
}

TEST(PlanSampler, ParameterSamplingMatchesQuadratureAndDirectEvaluation) {
  Document doc = random_walk();
  doc.sampling.per_segment = 7;
  const Plan plan = build_plan(doc).value();
  const PlanSampler sampler = make_plan_sampler(plan, doc.sampling, 1'000'000).value();
  Samples reference = reference_by_parameter(plan.path(), 7);
  // The trajectory takes s from the arc-length map (to 1e-12 of L), the reference from
  // quadrature; everything else is the same evaluation.
  Samples streamed = in_ranges(sampler);
  for (size_t k = 0; k < reference.size(); ++k) {
    ASSERT_NEAR(streamed.s[k], reference.s[k], 1e-12 * plan.length()) << k;
    reference.s[k] = streamed.s[k];
  }
  expect_same(streamed, reference);
  expect_same(sample_plan(plan, doc.sampling, 1'000'000).value(), reference);
}

TEST(PlanSampler, ArcLengthCountMatchesTheMapAndSpacingEndsAtTheLength) {
  Document doc = random_walk();
  doc.sampling.mode = SamplingOptions::Mode::kArcLength;
  doc.sampling.count = 100'001;  // Above the threshold where sample_plan uses threads.
  const Plan plan = build_plan(doc).value();
  const PlanSampler sampler = make_plan_sampler(plan, doc.sampling, 1'000'000).value();
  ASSERT_NE(sampler.map(), nullptr);
  Samples reference;
  for (long long k = 0; k < *doc.sampling.count; ++k)
    reference.s.push_back(plan.length() * static_cast<double>(k) / 100'000.0);
  reference.s.back() = plan.length();
  reference_at_distances(*sampler.map(), &reference);
  expect_same(in_ranges(sampler), reference);
  expect_same(sample_plan(plan, doc.sampling, 1'000'000).value(), reference);

  doc.sampling.count.reset();
  doc.sampling.spacing = 0.37;
  const PlanSampler spaced = make_plan_sampler(plan, doc.sampling, 1'000'000).value();
  const Samples s = in_ranges(spaced);
  ASSERT_EQ(s.size(), static_cast<size_t>(std::floor(plan.length() / 0.37)) + 2);
  for (size_t k = 0; k + 1 < s.size(); ++k) EXPECT_EQ(s.s[k], static_cast<double>(k) * 0.37);
  EXPECT_EQ(s.s.back(), plan.length());
}

TEST(PlanSampler, TimeSamplingFollowsTheTimeline) {
  Document doc = load_example("camera_timed.json");
  doc.frames.mode = FrameOptions::Mode::kNone;
  doc.sampling.mode = SamplingOptions::Mode::kTime;
  doc.sampling.fps = 24;
  const Plan plan = build_plan(doc).value();
  ASSERT_TRUE(plan.timed());
  const Timeline& tl = plan.timeline();
  const PlanSampler sampler = make_plan_sampler(plan, doc.sampling, 1'000'000).value();
  EXPECT_TRUE(sampler.timed());
  const Samples s = in_ranges(sampler);
  ASSERT_GE(s.size(), 2u);
  EXPECT_EQ(s.time.back(), tl.duration());
  for (size_t k = 0; k < s.size(); ++k) {
    if (k + 1 < s.size()) {
      EXPECT_EQ(s.time[k], static_cast<double>(k) / 24.0);
    }
    EXPECT_EQ(s.s[k], tl.distance_at(s.time[k]));
    EXPECT_EQ(s.speed[k], tl.speed_at(s.time[k]));
    EXPECT_EQ(s.acceleration[k], tl.acceleration_at(s.time[k]));
    EXPECT_NEAR(sampler.map()->distance_at(s.u[k]), s.s[k], 1e-9 * plan.length());
  }
  expect_same(s, sample_plan(plan, doc.sampling, 1'000'000).value());
}

TEST(PlanSampler, RequestsBeyondTheLimitsAreRefusedBeforeAnyWork) {
  Document doc = random_walk();
  const Plan plan = build_plan(doc).value();
  SamplingOptions too_many;
  too_many.mode = SamplingOptions::Mode::kArcLength;
  too_many.count = 1'000'001;
  Result<PlanSampler> r = make_plan_sampler(plan, too_many, 1'000'000);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kLimitExceeded);
  EXPECT_EQ(r.error().location.to_string(), "option sampling.count");
  EXPECT_EQ(locate(r.error(), doc).where, "/sampling/count");
  SamplingOptions untimed;
  untimed.mode = SamplingOptions::Mode::kTime;
  r = make_plan_sampler(plan, untimed, 1'000'000);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidInput);
  SamplingOptions tiny;
  tiny.mode = SamplingOptions::Mode::kArcLength;
  tiny.spacing = 1e-300;
  r = make_plan_sampler(plan, tiny, 1'000'000);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().location.to_string(), "option sampling.spacing");
  EXPECT_EQ(r.error().message.find("--max-samples"), std::string::npos);  // No CLI flags here.
}

TEST(PlanSampler, StreamedWritersGiveTheBytesOfTheMaterializedOnes) {
  Document doc = load_example("camera_timed.json");
  doc.frames.mode = FrameOptions::Mode::kNone;
  doc.sampling.mode = SamplingOptions::Mode::kArcLength;
  doc.sampling.count = 30'000;
  const Plan plan = build_plan(doc).value();
  const PlanSampler sampler = make_plan_sampler(plan, doc.sampling, 1'000'000).value();
  const Samples samples = sample_plan(plan, doc.sampling, 1'000'000).value();
  std::ostringstream streamed, materialized, streamed_csv, materialized_csv;
  ASSERT_TRUE(write_plan_json(plan, sampler, WriteOptions{}, streamed));
  write_plan_json(plan, samples, WriteOptions{}, materialized);
  EXPECT_EQ(streamed.str(), materialized.str());
  ASSERT_TRUE(write_plan_csv(sampler, WriteOptions{9}, streamed_csv));
  write_plan_csv(samples, WriteOptions{9}, materialized_csv);
  EXPECT_EQ(streamed_csv.str(), materialized_csv.str());
}

TEST(BuildPlan, ADocumentMadeInCodeIsHeldToTheReadersExtents) {
  Document doc = random_walk();
  doc.keyframes[3].position.y() = 2e15;  // Beyond the documented ±1e15.
  Result<Plan> r = build_plan(doc);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidInput);
  EXPECT_EQ(r.error().location.to_string(), "key 3 position");
  doc = random_walk();
  doc.timing.max_accel = 1e-300;
  r = build_plan(doc);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().location.to_string(), "option timing.max_accel");
  EXPECT_TRUE(build_plan(random_walk()));
}

TEST(PlanSampler, PositionsOnlyGiveTheSameBitsWithoutTheRest) {
  Document doc = load_example("camera_timed.json");  // Timed and framed: all of fill's work.
  SamplingOptions by_count, by_spacing, by_parameter, by_time;
  by_count.mode = by_spacing.mode = SamplingOptions::Mode::kArcLength;
  by_count.count = 5'001;
  by_spacing.spacing = 0.0137;
  by_parameter.per_segment = 333;
  by_time.mode = SamplingOptions::Mode::kTime;
  by_time.fps = 240;
  const Plan plan = build_plan(doc).value();
  for (const SamplingOptions& sampling : {by_count, by_spacing, by_parameter, by_time}) {
    const PlanSampler full = make_plan_sampler(plan, sampling, 1'000'000).value();
    const PlanSampler lean = full.positions_only();
    Samples a, b;
    // Ranges that start mid-way, as the workers ask for them.
    for (const auto& [first, last] :
         {std::pair<size_t, size_t>{0, full.size()}, {full.size() / 3, full.size() - 7}}) {
      full.sample(first, last, &a);
      lean.sample(first, last, &b);
      ASSERT_EQ(a.size(), b.size());
      for (size_t k = 0; k < a.size(); ++k) {
        ASSERT_EQ(a.u[k], b.u[k]) << k;
        ASSERT_EQ(a.s[k], b.s[k]) << k;
        ASSERT_EQ(a.position[k], b.position[k]) << k;
      }
      if (sampling.mode == SamplingOptions::Mode::kTime) {  // Still every field.
        EXPECT_EQ(b.orientation.size(), b.size());
        EXPECT_EQ(b.time.size(), b.size());
      } else {
        EXPECT_TRUE(b.tangent.empty() && b.curvature.empty() && b.time.empty() &&
                    b.orientation.empty() && b.speed.empty());
      }
    }
  }
  // Through the writers: the u and position fields written alone are those of the full rows.
  const PlanSampler sampler = make_plan_sampler(plan, by_count, 1'000'000).value();
  std::ostringstream lean_csv, full_csv;
  WriteOptions lean_fields;
  lean_fields.fields = kFieldU | kFieldPosition;
  ASSERT_TRUE(write_plan_csv(sampler, lean_fields, lean_csv));
  ASSERT_TRUE(write_plan_csv(sampler, WriteOptions{}, full_csv));
  std::istringstream lean_lines(lean_csv.str()), full_lines(full_csv.str());
  std::string lean_line, full_line;
  std::getline(lean_lines, lean_line);
  EXPECT_EQ(lean_line, "u,x,y,z");
  std::getline(full_lines, full_line);
  size_t rows = 0;
  while (std::getline(lean_lines, lean_line) && std::getline(full_lines, full_line)) {
    std::vector<std::string> f;
    std::istringstream cells(full_line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    ASSERT_GE(f.size(), 10u);
    ASSERT_EQ(lean_line, f[0] + "," + f[7] + "," + f[8] + "," + f[9]);
    ++rows;
  }
  EXPECT_EQ(rows, sampler.size());
}

TEST(PlanSampler, ANonFiniteSampleStopsTheStreamWithAnInternalError) {
  // Only a hand-made plan can hold a non-finite point: the reader refuses them.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto path = std::make_shared<const Path>(
      std::vector<BezierCurve>{BezierCurve({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, nan, 0)})},
      false);
  ArcLengthMap::Interval interval;
  interval.inv_half_width = 1.0;
  interval.coefficients = {0.5, 0.5};
  const Plan plan = plan_from_trajectory(
      std::make_shared<const Trajectory>(
          std::make_shared<const ArcLengthMap>(path, 2.0, std::vector{interval}), Timeline(),
          FrameTrack(), std::vector<Trajectory::Key>{}),
      "");
  SamplingOptions by_parameter;
  by_parameter.per_segment = 50'000;
  const PlanSampler sampler = make_plan_sampler(plan, by_parameter, 1'000'000).value();
  std::ostringstream out;
  Result<bool> r = write_plan_json(plan, sampler, WriteOptions{}, out);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kInternal);
  EXPECT_EQ(out.str(), "");  // The path itself is checked before anything is written.
  std::ostringstream csv;    // CSV has no control points: rows stream until the first bad block.
  r = write_plan_csv(sampler, WriteOptions{}, csv);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kInternal);
  EXPECT_EQ(csv.str().find("nan"), std::string::npos);
}

}  // namespace
}  // namespace flightpath

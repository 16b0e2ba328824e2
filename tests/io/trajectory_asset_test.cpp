// Binary trajectory assets: a loaded asset answers every query with the same bits as the built
// trajectory; any truncation, any flipped byte and foreign bytes are clear errors.
#include "flightpath/io/trajectory_asset_writer.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "flightpath/build/plan.hpp"
#include "flightpath/io/document.hpp"

namespace flightpath {
namespace {

Plan plan_of(const std::string& example) {
  std::ifstream file(std::string(FLIGHTPATH_SOURCE_DIR) + "/examples/" + example);
  std::stringstream text;
  text << file.rdbuf();
  return build_plan(read_document(text.str(), example).value()).value();
}

Result<TrajectoryAsset> load(const std::string& bytes) {
  return load_trajectory_asset(Span<const unsigned char>(
      reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()));
}

TEST(TrajectoryAsset, RoundTripsBitExactly) {
  for (const char* example : {"camera_timed.json", "drone_loop_banked.json", "closed_loop.json",
                              "seed_piecewise_3.json", "camera_flythrough.json"}) {
    SCOPED_TRACE(example);
    const Plan plan = plan_of(example);
    TrajectoryAsset saved{plan.shared_trajectory(), plan.strategy(), {}};
    saved.sampling.mode = 2;
    saved.sampling.fps = 24;
    const std::string bytes = save_trajectory_asset(saved);
    const Result<TrajectoryAsset> loaded = load(bytes);
    ASSERT_TRUE(loaded) << loaded.error().to_string();
    EXPECT_EQ(loaded.value().strategy, plan.strategy());
    EXPECT_EQ(loaded.value().sampling.fps, 24.0);
    EXPECT_EQ(save_trajectory_asset(loaded.value()), bytes);  // Saved again: the same bytes.
    const Trajectory& a = plan.trajectory();
    const Trajectory& b = *loaded.value().trajectory;
    ASSERT_EQ(a.timed(), b.timed());
    ASSERT_EQ(a.has_frames(), b.has_frames());
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int k = 0; k < 2000; ++k) {
      const double s = a.length() * unit(rng), t = a.start_time() + a.duration() * unit(rng);
      const TrajectoryState x = a.state_at_distance(s), y = b.state_at_distance(s);
      ASSERT_EQ(x.u, y.u);
      ASSERT_EQ(x.position, y.position);
      ASSERT_EQ(x.tangent, y.tangent);
      ASSERT_EQ(x.orientation.coeffs(), y.orientation.coeffs());
      ASSERT_EQ(x.time, y.time);
      const TrajectoryState p = a.state_at_time(t), q = b.state_at_time(t);
      ASSERT_EQ(p.position, q.position);
      ASSERT_EQ(p.orientation.coeffs(), q.orientation.coeffs());
      ASSERT_EQ(p.speed, q.speed);
      ASSERT_EQ(p.acceleration, q.acceleration);
    }
  }
}

TEST(TrajectoryAsset, DamagedBytesAreClearErrors) {
  const Plan plan = plan_of("drone_loop_banked.json");
  const std::string bytes = save_trajectory_asset({plan.shared_trajectory(), plan.strategy(), {}});
  // Every truncation.
  for (size_t n = 0; n < bytes.size(); n += (n < 200 ? 1 : 97)) {
    const Result<TrajectoryAsset> r = load(bytes.substr(0, n));
    ASSERT_FALSE(r) << n;
    EXPECT_EQ(r.error().code, ErrorCode::kInvalidInput);
  }
  // Every flipped byte (the checksum, or the header's own checks, catch it).
  for (size_t i = 0; i < bytes.size(); i += (i < 300 ? 1 : 61)) {
    std::string damaged = bytes;
    damaged[i] = static_cast<char>(damaged[i] ^ 0x5a);
    ASSERT_FALSE(load(damaged)) << i;
  }
  EXPECT_EQ(load("{\"keyframes\": []}").error().to_string(),
            "header: not a flightpath asset (no FLIGHTPB magic)");
  std::string future = bytes;
  future[8] = 9;  // Version 9.
  EXPECT_EQ(load(future).error().to_string(), "header: version 9 is not supported (expected 1)");
}

// A well-formed file whose tables break the invariants (recomputed checksum): refused.
TEST(TrajectoryAsset, TablesThatBreakTheirInvariantsAreRefused) {
  const Plan plan = plan_of("camera_timed.json");
  TrajectoryAsset asset{plan.shared_trajectory(), plan.strategy(), {}};
  // Intervals that do not cover [0, L]: drop one from the middle.
  std::vector<ArcLengthMap::Interval> intervals = plan.trajectory().map().intervals();
  intervals.erase(intervals.begin() + static_cast<long>(intervals.size() / 2));
  asset.trajectory = std::make_shared<const Trajectory>(
      std::make_shared<const ArcLengthMap>(plan.trajectory().map().shared_path(),
                                           plan.trajectory().length(), intervals),
      plan.trajectory().timeline(), plan.trajectory().frames(), plan.trajectory().keys());
  const Result<TrajectoryAsset> r = load(save_trajectory_asset(asset));
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where, "map");
  // Keys out of order.
  std::vector<Trajectory::Key> keys = plan.trajectory().keys();
  std::swap(keys[1], keys[2]);
  asset.trajectory = std::make_shared<const Trajectory>(plan.trajectory().shared_map(),
                                                        plan.trajectory().timeline(),
                                                        plan.trajectory().frames(), keys);
  EXPECT_EQ(load(save_trajectory_asset(asset)).error().where, "keys");
}

}  // namespace
}  // namespace flightpath

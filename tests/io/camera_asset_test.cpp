// The camera rig in the binary asset: every aim source loads back answering aim, orientation,
// fov and focus distance with the same bits; a save of the load gives the same bytes; a file
// without a camera stays version 1; truncated or damaged camera sections are clear errors.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "flightpath/build/plan.hpp"
#include "flightpath/io/document.hpp"
#include "flightpath/io/trajectory_asset_writer.hpp"

namespace flightpath {
namespace {

Plan plan_of(const std::string& json) {
  return build_plan(read_document(json, "test").value()).value();
}

std::string example(const std::string& name) {
  std::ifstream file(std::string(FLIGHTPATH_SOURCE_DIR) + "/examples/" + name);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

Result<TrajectoryAsset> load(const std::string& bytes) {
  return load_trajectory_asset(Span<const unsigned char>(
      reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()));
}

std::uint32_t version_of(const std::string& bytes) {
  std::uint32_t v;
  std::memcpy(&v, bytes.data() + 8, 4);
  return v;
}

TEST(CameraAsset, EveryAimSourceRoundTripsBitExactly) {
  const std::string rigs[] = {
      example("camera_orbit_lookat.json"),
      example("camera_flythrough_lookahead.json"),
      example("camera_target_follow.json"),
      R"({"keyframes": [{"position": [0, 0, 0], "look_at": [1, 5, 0], "roll": 10},
                        {"position": [4, 0, 1], "look_at": [3, 6, 1], "fov": 30},
                        {"position": [8, 2, 0], "look_at": [9, 9, 0], "fov": 50}],
          "camera": {"focus_distance": "auto"}})",
  };
  for (const std::string& doc : rigs) {
    const Plan plan = plan_of(doc);
    const Trajectory& built = plan.trajectory();
    ASSERT_TRUE(built.camera());
    const std::string bytes = save_trajectory_asset({plan.shared_trajectory(), "", {}});
    EXPECT_EQ(version_of(bytes), 2u);
    const Result<TrajectoryAsset> loaded = load(bytes);
    ASSERT_TRUE(loaded) << loaded.error().to_string();
    const Trajectory& tr = *loaded.value().trajectory;
    ASSERT_TRUE(tr.camera());
    EXPECT_EQ(tr.camera()->aim(), built.camera()->aim());
    for (int k = 0; k <= 500; ++k) {
      const TrajectoryState a =
          built.timed() ? built.state_at_time(built.start_time() + built.duration() * k / 500)
                        : built.state_at_distance(built.length() * k / 500);
      const TrajectoryState b = tr.timed() ? tr.state_at_time(a.time) : tr.state_at_distance(a.s);
      EXPECT_EQ(a.aim, b.aim) << k;
      EXPECT_EQ(a.orientation.coeffs(), b.orientation.coeffs()) << k;
      EXPECT_EQ(a.fov, b.fov) << k;
      EXPECT_EQ(a.focus_distance, b.focus_distance) << k;
    }
    EXPECT_EQ(save_trajectory_asset(loaded.value()), bytes);
    // Every truncation is refused with a message, never a crash.
    for (std::size_t n = 0; n < bytes.size(); n += 1 + bytes.size() / 97)
      EXPECT_FALSE(load(bytes.substr(0, n))) << n;
  }
}

TEST(CameraAsset, WithoutACameraTheFileIsVersionOne) {
  const Plan plan = plan_of(R"({"keyframes": [[0, 0, 0], [1, 0, 0]], "timing": {"speed": 1}})");
  const std::string bytes = save_trajectory_asset({plan.shared_trajectory(), "", {}});
  EXPECT_EQ(version_of(bytes), 1u);
  ASSERT_TRUE(load(bytes));
  EXPECT_FALSE(load(bytes).value().trajectory->camera());
}

TEST(CameraAsset, BrokenCameraTablesAreRefused) {
  const Plan plan = plan_of(example("camera_orbit_lookat.json"));
  TrajectoryAsset asset{plan.shared_trajectory(), "", {}};
  TrajectoryTables tables = tables_of(asset);
  ASSERT_TRUE(tables.camera);
  TrajectoryTables unsorted = tables;
  std::swap(unsorted.camera->nodes[3], unsorted.camera->nodes[4]);
  EXPECT_EQ(assemble_trajectory_asset(unsorted).error().to_string(),
            "camera: node 4: not finite, not unit or out of order");
  TrajectoryTables wide = tables;
  wide.camera->fov.value[0] = 180;
  EXPECT_EQ(assemble_trajectory_asset(wide).error().to_string(),
            "camera: a field of view outside (0, 180) degrees");
  TrajectoryTables lost = tables;
  lost.camera->nodes.clear();
  EXPECT_EQ(assemble_trajectory_asset(lost).error().to_string(), "camera: an aim without a grid");
  TrajectoryTables untimed = tables;
  untimed.pieces.clear();
  for (Trajectory::Key& k : untimed.keys)
    k.time = 0.0;  // Keys untimed too: only the camera's clock is left.
  EXPECT_EQ(assemble_trajectory_asset(untimed).error().to_string(),
            "camera: the clock does not match the timeline");
}

}  // namespace
}  // namespace flightpath

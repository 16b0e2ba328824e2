// `flightpath check` and `plan` on fleets, in-process: the example show passes, its near-miss
// version fails (exit 5) although a 24 fps frame check sees nothing, bad fleets are one error
// line each at a pointer into the fleet, and plan writes one entry per path.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "test_util.hpp"

namespace flightpath {
namespace {

using nlohmann::json;

std::string show(const std::string& name) { return test::source_path("examples/show/" + name); }

TEST(CheckCommand, TheExampleShowPasses) {
  const test::CliRun r = test::run({"check", show("show.json"), "--format", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json report = json::parse(r.out);
  EXPECT_FALSE(report["violated"].get<bool>());
  EXPECT_EQ(report["paths"].size(), 102u);
  EXPECT_TRUE(report["pairs_within"].empty());
  const json& m = report["min_separation"];
  EXPECT_GE(m["lower_bound"].get<double>(), 3.0);
  EXPECT_LE(m["value"].get<double>() - m["lower_bound"].get<double>(), 3e-6);
  EXPECT_TRUE(m["certified"].get<bool>());
}

TEST(CheckCommand, TheNearMissBetweenFramesIsCaughtAndA24FpsFrameCheckMissesIt) {
  const test::CliRun r =
      test::run({"check", show("show_near_miss.json"), "--format", "json", "--frame-check", "24"});
  ASSERT_EQ(r.code, 5) << r.err;
  const json report = json::parse(r.out);
  EXPECT_TRUE(report["violated"].get<bool>());
  // The frame check sees the pair at more than the separation at every frame.
  EXPECT_GT(report["frame_check"]["value"].get<double>(), 3.0);
  const json& m = report["min_separation"];
  EXPECT_NEAR(m["value"].get<double>(), 2.98, 3e-6);
  EXPECT_EQ(m["ids"], json::array({"stunt_a", "stunt_b"}));
  // Halfway between the frames at 50 s and 50 + 1/24 s.
  EXPECT_NEAR(m["time"].get<double>(), 50 + 1.0 / 48, 2e-3);
  ASSERT_EQ(report["pairs_within"].size(), 1u);
  const json& in = report["pairs_within"][0]["intervals"];
  ASSERT_EQ(in.size(), 1u);
  // Inside 3 m while |x gap| < √(9 − 2.98²) = 0.3459 m, closing at 19 m/s: ±18.2 ms.
  const double half = std::sqrt(9 - 2.98 * 2.98) / 19;
  EXPECT_NEAR(in[0][0].get<double>(), 50 + 1.0 / 48 - half, 2e-4);
  EXPECT_NEAR(in[0][1].get<double>(), 50 + 1.0 / 48 + half, 2e-4);
  // The table says the same and is the default.
  const test::CliRun table = test::run({"check", show("show_near_miss.json")});
  EXPECT_EQ(table.code, 5);
  EXPECT_NE(table.out.find("stunt_a - stunt_b"), std::string::npos);
  EXPECT_NE(table.out.find("VIOLATED"), std::string::npos);
}

const char* kTwo =
    R"({"fleet": {"paths": [
  {"id": "a", "keyframes": [{"position": [0, 0, 5], "time": 0}, {"position": [10, 0, 5], "time": 10}]},
  {"id": "b", "keyframes": [{"position": [0, 9, 5], "time": 0}, {"position": [10, 9, 5], "time": 10}]}]}})";

TEST(CheckCommand, PlanWritesEveryPathOfAFleet) {
  const test::CliRun j = test::run({"plan", "-", "--per-segment", "4"}, kTwo);
  ASSERT_EQ(j.code, 0) << j.err;
  const json doc = json::parse(j.out);
  ASSERT_EQ(doc["paths"].size(), 2u);
  EXPECT_EQ(doc["paths"][1]["id"], "b");
  EXPECT_EQ(doc["paths"][1]["plan"]["samples"].size(), 5u);
  EXPECT_EQ(doc["paths"][1]["plan"]["samples"][4]["position"], json::array({10, 9, 5}));
  const test::CliRun c = test::run({"plan", "-", "--format", "csv"}, kTwo);
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_EQ(c.out.rfind("id,u,s,time", 0), 0u);
  EXPECT_NE(c.out.find("\nb,"), std::string::npos);
  std::size_t lines = 0;
  for (char ch : c.out) lines += ch == '\n';
  EXPECT_EQ(lines, 1u + 2u * 21u);  // The default 20 samples a segment, both ends.
}

TEST(CheckCommand, PlanSplitsAFleetIntoOneCsvAPathAndDrawsItAsSvg) {
  const std::string dir = testing::TempDir() + "fleet_split";
  std::filesystem::create_directories(dir);
  const test::CliRun r = test::run({"plan", "-", "--fps", "2", "--split", dir}, kTwo);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  const std::string b = test::read_file(dir + "/b.csv");
  // Times 0, 0.5, ..., 10 s in milliseconds: 21 rows after the header.
  EXPECT_EQ(b.rfind("time_ms,x,y,z\n0,0,9,5\n500,", 0), 0u) << b;
  EXPECT_NE(b.find("\n10000,10,9,5\n"), std::string::npos) << b;
  std::size_t lines = 0;
  for (char ch : b) lines += ch == '\n';
  EXPECT_EQ(lines, 22u);
  const test::CliRun bad =
      test::run({"plan", test::source_path("examples/camera_timed.json"), "--split", dir});
  EXPECT_EQ(bad.code, 3);
  const test::CliRun svg = test::run({"plan", "-", "--format", "svg"}, kTwo);
  ASSERT_EQ(svg.code, 0) << svg.err;
  EXPECT_EQ(svg.out.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.out.find("closest: a and b, 9 m"), std::string::npos);
  EXPECT_NE(svg.out.find("<title>b</title>"), std::string::npos);
}

// Each bad fleet: exit 3 and exactly this one error line.
TEST(CheckCommand, BadFleetsGiveOneErrorLineAtAPointerIntoTheFleet) {
  const std::pair<std::string, std::string> cases[] = {
      {R"({"fleet": {"paths": [{"id": "a", "keyframes": [[0,0,0]]}, {"id": "a", "keyframes": [[1,0,0]]}]}})",
       "/fleet/paths/1/id: duplicate id \"a\" (also /fleet/paths/0/id)"},
      {R"({"fleet": {"defaults": {"tangent": {}}, "paths": [{"id": "a", "keyframes": [[0,0,0]]}]}})",
       "/fleet/defaults/tangent: unknown key \"tangent\" (did you mean \"tangents\"?)"},
      {R"({"fleet": {"defaults": {"keyframes": []}, "paths": [{"id": "a", "keyframes": [[0,0,0]]}]}})",
       "/fleet/defaults/keyframes: a path's own field, not a default"},
      {R"({"fleet": {"paths": [{"id": "a", "keyframes": [{"position": [0,0,0], "time": 0}, {"position": [1,0,0], "time": 2}]},
          {"id": "b", "keyframes": [{"position": [0,0,0], "time": 3}, {"position": [1,0,0], "time": 1}]}]}})",
       "/fleet/paths/1/keyframes/1/time: expected a number greater than 3 (the previous key's "
       "time), got 1"},
      {R"({"fleet": {"defaults": {"timing": {"speed": 1}}, "paths": [{"id": "a", "keyframes": [[0,0,0], [1,0,0]]},
          {"id": "b", "keyframes": [{"position": [0,0,0], "time": 0}, {"position": [1,0,0], "time": 1}]}]}})",
       "/fleet/defaults/timing/speed: conflicts with the keyframe times (/keyframes/0/time) "
       "(inherited by path 1)"},
      {R"({"fleet": {"paths": [{"id": "a", "keyframes": [[0,0,0], [1,0,0]]}]}})",
       "/fleet/paths/0/timing: a fleet's paths share one clock: give key times or a timing block"},
      {R"({"fleet": {"safety": {"separaton": 2}, "paths": [{"id": "a", "keyframes": [[0,0,0]]}]}})",
       "/fleet/safety/separaton: unknown key \"separaton\" (did you mean \"separation\"?)"},
      {R"({"fleet": {"paths": []}})",
       "/fleet/paths: expected an array of at least 1 path, got an array"},
  };
  for (const auto& [text, line] : cases) {
    const test::CliRun r = test::run({"check", "-"}, text);
    EXPECT_EQ(r.code, 3) << text;
    EXPECT_EQ(r.err, "flightpath: error: " + line + "\n") << text;
    EXPECT_TRUE(r.out.empty());
  }
}

TEST(CheckCommand, ValidateAcceptsTheShowAndRefusesABadFleet) {
  const test::CliRun ok = test::run({"validate", show("show.json")});
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.out.find(": valid (102 paths)"), std::string::npos);
  const test::CliRun bad =
      test::run({"validate", "-"},
                R"({"fleet": {"paths": [{"id": "a", "keyframes": [[0, 0, 0]], "closd": 1}]}})");
  EXPECT_EQ(bad.code, 3);
  EXPECT_EQ(bad.err,
            "flightpath: error: /fleet/paths/0/closd: unknown key \"closd\" (did you mean "
            "\"closed\"?)\n");
}

TEST(CheckCommand, ASinglePathDocumentIsNotAFleet) {
  const test::CliRun r = test::run({"check", test::source_path("examples/camera_timed.json")});
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("expected a fleet document"), std::string::npos);
}

}  // namespace
}  // namespace flightpath

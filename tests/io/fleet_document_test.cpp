// The fleet reader: defaults merged under each path's own fields, the fleet's sampling, the
// safety block, and errors placed in the fleet (the path's pointer, or the default's).
#include "flightpath/io/fleet_document.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "test_util.hpp"

namespace flightpath {
namespace {

TEST(FleetDocument, DefaultsFillWhatAPathDoesNotSet) {
  const char* text = R"({"fleet": {
    "defaults": {"tangents": {"strategy": "natural"}, "timing": {"speed": 2}},
    "sampling": {"mode": "time", "fps": 10},
    "safety": {"separation": 2.5, "min_altitude": 1, "geofence": {"min": [-1, -2, -3], "max": [4, 5, 6]}},
    "paths": [
      {"id": "a", "keyframes": [[0, 0, 0], [1, 0, 0]]},
      {"id": "b", "keyframes": [[0, 0, 0], [1, 0, 0]], "tangents": {"strategy": "naive"},
       "sampling": {"mode": "parameter", "per_segment": 3}}]}})";
  Result<FleetDocument> r = read_fleet_document(text, "t");
  ASSERT_TRUE(r) << r.error().to_string();
  const FleetDocument& d = r.value();
  ASSERT_EQ(d.spec.paths.size(), 2u);
  EXPECT_EQ(d.spec.paths[0].id, "a");
  EXPECT_EQ(d.spec.paths[0].document.tangents.strategy, TangentStrategy::kNatural);
  EXPECT_EQ(d.spec.paths[1].document.tangents.strategy, TangentStrategy::kNaive);
  EXPECT_EQ(*d.spec.paths[1].document.timing.speed, 2.0);
  EXPECT_EQ(d.spec.paths[0].document.sampling.mode, SamplingOptions::Mode::kTime);
  EXPECT_EQ(*d.spec.paths[0].document.sampling.fps, 10.0);
  EXPECT_EQ(d.spec.paths[1].document.sampling.mode, SamplingOptions::Mode::kParameter);
  EXPECT_EQ(d.spec.paths[1].document.sampling.per_segment, 3);
  EXPECT_EQ(d.safety.separation, 2.5);
  EXPECT_EQ(d.safety.max_accel, 4.0);  // The default.
  ASSERT_TRUE(d.safety.min_altitude.has_value());
  EXPECT_EQ(*d.safety.min_altitude, 1.0);
  ASSERT_TRUE(d.safety.geofence.has_value());
  EXPECT_EQ(d.safety.geofence->max, Vec3(4, 5, 6));
}

TEST(FleetDocument, ErrorsPointIntoTheFleet) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"fleet": {"paths": [{"id": "a", "keyframes": [[0, 0, 0]]}, {"id": "b", "keyframes": [{"position": [0, 0]}]}]}})",
       "/fleet/paths/1/keyframes/0/position"},
      {R"({"fleet": {"defaults": {"tangents": {"alpha": 7}}, "paths": [{"id": "a", "keyframes": [[0, 0, 0]]}]}})",
       "/fleet/defaults/tangents/alpha"},
      {R"({"fleet": {"sampling": {"mode": "time"}, "defaults": {"sampling": {"mode": "time"}}, "paths": [{"id": "a", "keyframes": [[0, 0, 0]]}]}})",
       "/fleet/defaults/sampling"},
      {R"({"fleet": {"paths": [{"keyframes": [[0, 0, 0]]}]}})", "/fleet/paths/0"},
      {R"({"fleet": {"paths": [{"id": 3, "keyframes": [[0, 0, 0]]}]}})", "/fleet/paths/0/id"},
      {R"({"fleet": {"safety": {"separation": 0}, "paths": [{"id": "a", "keyframes": [[0, 0, 0]]}]}})",
       "/fleet/safety/separation"},
      {R"({"fleet": {"safety": {"geofence": {"min": [0, 0, 0], "max": [1, 0, 1]}}, "paths": [{"id": "a", "keyframes": [[0, 0, 0]]}]}})",
       "/fleet/safety/geofence/max/1"},
      {R"({"flet": {}})", "/flet"},
      {R"({"fleet": {"paths": [{"id": "a", "keyframes": [[0, 0, 0]]}], "extra": 1}})",
       "/fleet/extra"},
  };
  for (const auto& [text, where] : cases) {
    Result<FleetDocument> r = read_fleet_document(text, "t");
    ASSERT_FALSE(r) << text;
    EXPECT_EQ(r.error().where, where) << text << "\n" << r.error().to_string();
    EXPECT_EQ(r.error().code, ErrorCode::kInvalidInput);
  }
  Result<FleetDocument> syntax = read_fleet_document("{\"fleet\": [", "t.json");
  ASSERT_FALSE(syntax);
  EXPECT_EQ(syntax.error().code, ErrorCode::kSyntax);
}

TEST(FleetDocument, LooksLikeFleetOnlyForAFleetObject) {
  EXPECT_TRUE(looks_like_fleet(" \n{ \"fleet\": {}}"));
  EXPECT_FALSE(looks_like_fleet("{\"keyframes\": [], \"fleet\": 1}"));
  EXPECT_FALSE(looks_like_fleet("[[0, 0, 0]]"));
}

// tests/data/bad_fleet: each file's one error, as expected.txt pins it (the schema test checks
// that ajv rejects every file there as well).
TEST(FleetDocument, TheBadFleetCorpusGetsItsPinnedErrors) {
  const std::string dir = test::source_path("tests/data/bad_fleet");
  std::map<std::string, std::string> expected;
  std::ifstream lines(dir + "/expected.txt");
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t colon = line.find(": ");
    expected[line.substr(0, colon)] = line.substr(colon + 2);
  }
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".json") continue;
    ++files;
    ASSERT_EQ(expected.count(name), 1u) << name << " has no line in expected.txt";
    Result<FleetDocument> r = read_fleet_document(test::read_file(entry.path().string()), name);
    ASSERT_FALSE(r) << name;
    EXPECT_EQ(r.error().to_string(), expected[name]) << name;
  }
  EXPECT_EQ(files, expected.size());
  EXPECT_GE(files, 10u);
}

}  // namespace
}  // namespace flightpath

// `flightpath check` and `plan` on fleets, in-process: the example show passes, its near-miss
// version fails (exit 5) although a 24 fps frame check sees nothing, bad fleets are one error
// line each at a pointer into the fleet, and plan writes one entry per path.
#include <gtest/gtest.h>

#include <algorithm>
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
  // Every speed and altitude limit holds certified: the bounds, not only the peaks found, are
  // within the limits. (The acceleration bound stays open at the hover keys, where the zero
  // tangent leaves the curvature unbounded; the README says so.)
  for (const json& p : report["paths"]) {
    const json& b = p["bounds"];
    EXPECT_LE(b["speed_horizontal"].get<double>(), 10.0) << p["id"];
    EXPECT_LE(b["speed_up"].get<double>(), 2.0) << p["id"];
    EXPECT_LE(b["speed_down"].get<double>(), 2.0) << p["id"];
    EXPECT_LE(b["max_altitude"].get<double>(), 150.0) << p["id"];
    EXPECT_LE(b["geofence"].get<double>(), 0.0) << p["id"];
    EXPECT_GE(b["speed_horizontal"].get<double>(), p["peak_speed_horizontal"].get<double>());
    for (const json& q : p.value("uncertified", json::array())) EXPECT_EQ(q, "accel") << p["id"];
  }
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

TEST(CheckCommand, TheFrameChecksCostIsBoundedLikeEveryOther) {
  // Two paths over ten seconds: 10 000 fps is 10^5 frames, well within the bound (the report
  // is written, whatever it finds)...
  const test::CliRun quick = test::run({"check", "-", "--frame-check", "10000"}, kTwo);
  EXPECT_TRUE(quick.code == 0 || quick.code == 5) << quick.err;
  EXPECT_FALSE(quick.out.empty());
  // ...and over 10^6 s it is 10^10 frames, refused before any is computed (exit 3).
  const std::string long_show = R"({"fleet": {"paths": [
  {"id": "a", "keyframes": [{"position": [0, 0, 5], "time": 0}, {"position": [10, 0, 5], "time": 1e6}]},
  {"id": "b", "keyframes": [{"position": [0, 9, 5], "time": 0}, {"position": [10, 9, 5], "time": 1e6}]}]}})";
  const test::CliRun r = test::run({"check", "-", "--frame-check", "10000"}, long_show);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_EQ(r.err.rfind("flightpath: error: --frame-check: the frame check would cost ", 0), 0u)
      << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(CheckCommand, HostileClocksAnswerAndCrowdsAreRefusedWithTheLimitToRaise) {
  // The red team's shows: two paths crossing over 10^15 s (and over 10^6 s, and 2·10^15 m in
  // 1000 s) ran for minutes; the broad phase now halves where the pair is close, so each is
  // answered at once (the pair is within 3 m: exit 5).
  for (
      const char* show :
      {R"({"fleet":{"paths":[{"id":"a","keyframes":[{"position":[-1e15,0,10],"time":0},{"position":[1e15,0,10],"time":1e15}]},{"id":"b","keyframes":[{"position":[1e15,1,10],"time":0},{"position":[-1e15,1,10],"time":1e15}]}]}})",
       R"({"fleet":{"paths":[{"id":"a","keyframes":[{"position":[0,0,10],"time":0},{"position":[10,0,10],"time":1e6}]},{"id":"b","keyframes":[{"position":[10,1,10],"time":0},{"position":[0,1,10],"time":1e6}]}]}})",
       R"({"fleet":{"paths":[{"id":"a","keyframes":[{"position":[-1e15,0,10],"time":0},{"position":[1e15,0,10],"time":1000}]},{"id":"b","keyframes":[{"position":[1e15,1,10],"time":0},{"position":[-1e15,1,10],"time":1000}]}]}})"}) {
    const test::CliRun r = test::run({"check", "-", "--format", "json"}, show);
    ASSERT_EQ(r.code, 5) << r.err;
    const json report = json::parse(r.out);
    ASSERT_EQ(report["pairs_within"].size(), 1u);
    EXPECT_LT(report["work"]["pair_intervals"].get<double>() +
                  report["work"]["peak_intervals"].get<double>(),
              1e5);
  }
  // A crowd past the work limit: one error line naming the key and the flag that raise it.
  std::string crowd = R"({"fleet":{"paths":[)";
  for (int i = 0; i < 100; ++i)
    crowd += std::string(i ? "," : "") + R"({"id":"d)" + std::to_string(i) +
             R"(","keyframes":[{"position":[)" + std::to_string(i * 1e-3) +
             R"(,0,10],"time":0},{"position":[)" + std::to_string(i * 1e-3) +
             R"(,5,10],"time":10}]})";
  crowd += "]}}";
  const test::CliRun r = test::run({"check", "-", "--max-work", "2000"}, crowd);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_EQ(r.err.rfind("flightpath: error: /fleet/safety/max_work: the check needs more than "
                        "2000 units of work",
                        0),
            0u)
      << r.err;
  EXPECT_NE(r.err.find("(raise the limit with --max-work or safety.max_work)"), std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  EXPECT_TRUE(r.out.empty());
  // plan's SVG circles the closest approach when a check within the limit finds it; past the
  // limit it draws the paths and says why the circle is missing (a preview is not the check).
  std::string limited = crowd;
  const std::string paths_key = R"({"paths")";
  limited.replace(limited.find(paths_key), paths_key.size(),
                  R"({"safety":{"max_work":2000},"paths")");
  const test::CliRun svg = test::run({"plan", "-", "--format", "svg"}, limited);
  EXPECT_EQ(svg.code, 0) << svg.err;
  EXPECT_TRUE(svg.err.empty()) << svg.err;
  EXPECT_NE(svg.out.find("closest approach not drawn: finding it needs more than 2000 units of "
                         "work (flightpath check finds it)"),
            std::string::npos);
  EXPECT_EQ(std::count(svg.out.begin(), svg.out.end(), '\n') > 100, true);
  EXPECT_EQ(svg.out.find("<circle"), std::string::npos);
  const test::CliRun drawn = test::run({"plan", "-", "--format", "svg"}, crowd);
  EXPECT_EQ(drawn.code, 0) << drawn.err;
  EXPECT_NE(drawn.out.find("<circle"), std::string::npos);
  EXPECT_NE(drawn.out.find("fill=\"red\">closest: "), std::string::npos);
}

TEST(CheckCommand, CheckOverridesEveryPathsStrategyAsPlanDoes) {
  // Two paths on the same keys 5 m apart, each with its own strategy: their shapes differ, so
  // they are not 5 m apart all along; with --strategy both are built alike, translated copies
  // exactly 5 m apart, the same as the document that sets the strategy itself.
  const std::string keys =
      R"("keyframes":[{"position":[0,Y,10],"time":0},{"position":[10,Y+5,10],"time":5},{"position":[20,Y,10],"time":7},{"position":[30,Y+9,10],"time":10}])";
  const auto path = [&](const std::string& id, int y, const std::string& strategy) {
    std::string k = keys;
    for (std::size_t at; (at = k.find("Y+5")) != std::string::npos;)
      k.replace(at, 3, std::to_string(y + 5));
    for (std::size_t at; (at = k.find("Y+9")) != std::string::npos;)
      k.replace(at, 3, std::to_string(y + 9));
    for (std::size_t at; (at = k.find('Y')) != std::string::npos;)
      k.replace(at, 1, std::to_string(y));
    return R"({"id":")" + id + R"(","tangents":{"strategy":")" + strategy + R"("},)" + k + "}";
  };
  const std::string mixed = R"({"fleet":{"paths":[)" + path("a", 0, "catmull-rom") + "," +
                            path("b", 5, "natural") + "]}}";
  const std::string natural =
      R"({"fleet":{"paths":[)" + path("a", 0, "natural") + "," + path("b", 5, "natural") + "]}}";
  const auto min_of = [](const test::CliRun& r) {
    EXPECT_TRUE(r.code == 0 || r.code == 5) << r.err;
    return json::parse(r.out)["min_separation"]["value"].get<double>();
  };
  const double as_written = min_of(test::run({"check", "-", "--format", "json"}, mixed));
  const double overridden =
      min_of(test::run({"check", "-", "--format", "json", "--strategy", "natural"}, mixed));
  const double in_document = min_of(test::run({"check", "-", "--format", "json"}, natural));
  EXPECT_LT(as_written, 5.0 - 1e-3);
  EXPECT_NEAR(overridden, 5.0, 3e-6);
  EXPECT_EQ(overridden, in_document);
  // A segments document has no tangents to choose: refused, as plan refuses it.
  const test::CliRun seg = test::run(
      {"check", "-", "--strategy", "natural"},
      R"({"fleet":{"paths":[{"id":"a","segments":[[[0,0,0],[1,0,0]]],"timing":{"speed":1}}]}})");
  EXPECT_EQ(seg.code, 3) << seg.err;
  EXPECT_NE(seg.err.find("--strategy: tangent strategies apply to keyframes documents only"),
            std::string::npos)
      << seg.err;
}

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
  // One CSV a path into the folder, or one file: both asked for is a conflict, not one ignored.
  const test::CliRun both = test::run({"plan", "-", "--split", dir, "-o", dir + "/all.json"}, kTwo);
  EXPECT_EQ(both.code, 3);
  EXPECT_EQ(both.err.rfind("flightpath: error: --split: ", 0), 0u) << both.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/all.json"));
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
       "/fleet/paths: expected an array of at least 1 path, got an empty array"},
  };
  for (const auto& [text, line] : cases) {
    const test::CliRun r = test::run({"check", "-"}, text);
    EXPECT_EQ(r.code, 3) << text;
    EXPECT_EQ(r.err, "flightpath: error: " + line + "\n") << text;
    EXPECT_TRUE(r.out.empty());
  }
}

TEST(CheckCommand, AFleetCsvWithMismatchedColumnsWritesNothing) {
  // Path b has frames (four more columns): refused before the first row, so stdout is empty
  // (it had held path a's rows).
  const std::string text = R"({"fleet": {"paths": [
  {"id": "a", "keyframes": [{"position": [0, 0, 5], "time": 0}, {"position": [10, 0, 5], "time": 10}]},
  {"id": "b", "frames": {"mode": "up"},
   "keyframes": [{"position": [0, 9, 5], "time": 0}, {"position": [10, 9, 5], "time": 10}]}]}})";
  const test::CliRun r = test::run({"plan", "-", "--format", "csv"}, text);
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err,
            "flightpath: error: /fleet/paths/1: the path's CSV columns differ from path 0's "
            "(frames or timing): write the fleet as json\n");
}

TEST(CheckCommand, SplitChecksEveryFileNameFirstAndCleansUpOnFailure) {
  const std::string dir = testing::TempDir() + "fleet_split_names";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto fleet = [](const std::string& second) {
    return R"({"fleet": {"paths": [
  {"id": "a", "keyframes": [{"position": [0, 0, 5], "time": 0}, {"position": [10, 0, 5], "time": 10}]},
  {"id": ")" +
           second +
           R"(", "keyframes": [{"position": [0, 9, 5], "time": 0}, {"position": [10, 9, 5], "time": 10}]}]}})";
  };
  // A second id too long for a file name: refused before a.csv is written.
  const test::CliRun r = test::run({"plan", "-", "--split", dir}, fleet(std::string(300, 'b')));
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(r.err.rfind("flightpath: error: /fleet/paths/1/id: the file name 304 bytes long", 0),
            0u)
      << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  // Ids that would leave the folder, hide the file or put a control character in its name.
  for (const std::string id : {"../b", "x/b", ".b", "b\\nc", "b\\u007f", "b\\tc"}) {
    const test::CliRun bad = test::run({"plan", "-", "--split", dir}, fleet(id));
    EXPECT_EQ(bad.code, 3) << id;
    EXPECT_EQ(
        bad.err.rfind("flightpath: error: /fleet/paths/1/id: an id written as a file name", 0), 0u)
        << bad.err;
    EXPECT_TRUE(std::filesystem::is_empty(dir)) << id;
  }
  // A second file that cannot be written (a folder has its name): a.csv, written first, is
  // removed again.
  std::filesystem::create_directories(dir + "/b.csv");
  const test::CliRun w = test::run({"plan", "-", "--split", dir}, fleet("b"));
  EXPECT_EQ(w.code, 4) << w.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/a.csv"));
  // A file that was there before is replaced whole, never removed.
  std::filesystem::remove(dir + "/b.csv");
  const test::CliRun ok = test::run({"plan", "-", "--split", dir}, fleet("b"));
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/a.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/b.csv"));
}

TEST(CheckCommand, AnErrorTheDefaultClosedCausesPointsAtIt) {
  // The path's keys are fine open; closed (inherited) needs a last key repeating the first.
  const test::CliRun r = test::run({"check", "-"}, R"({"fleet": {"defaults": {"closed": true},
    "paths": [{"id": "a", "keyframes": [{"position": [0,0,0], "time": 0}, {"position": [1,0,0], "time": 2}]}]}})");
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(r.err.rfind("flightpath: error: /fleet/defaults/closed: a closed path with keyframe "
                        "times needs a last keyframe that repeats the first",
                        0),
            0u)
      << r.err;
  EXPECT_NE(r.err.find("(inherited by path 0)"), std::string::npos) << r.err;
  // The same path with closed set on itself: the error is the path's own.
  const test::CliRun own =
      test::run({"check", "-"}, R"({"fleet": {"paths": [{"id": "a", "closed": true,
    "keyframes": [{"position": [0,0,0], "time": 0}, {"position": [1,0,0], "time": 2}]}]}})");
  EXPECT_EQ(own.code, 3);
  EXPECT_EQ(own.err.rfind("flightpath: error: /fleet/paths/0/keyframes: a closed path", 0), 0u)
      << own.err;
}

TEST(CheckCommand, ExtremeExtentsAreReportedNotCertifiedWithTheReason) {
  const test::CliRun r = test::run({"check", "-", "--format", "json"}, R"({"fleet": {"paths": [
  {"id": "a", "keyframes": [{"position": [-1e15, 0, 0], "time": 0}, {"position": [1e15, 0, 0], "time": 1000}]},
  {"id": "b", "keyframes": [{"position": [0, -1e15, 0], "time": 0}, {"position": [0, 1e15, 0], "time": 1000}]}]}})");
  EXPECT_EQ(r.code, 5) << r.err;
  const json report = json::parse(r.out);
  const json& m = report["min_separation"];
  EXPECT_FALSE(m["certified"].get<bool>());
  EXPECT_EQ(m["not_certified"], "rounding");
  EXPECT_LE(m["lower_bound"].get<double>(), 0.0);
  EXPECT_GT(report["rounding"].get<double>(), 1.0);
  ASSERT_EQ(report["pairs_within"].size(), 1u);
  const test::CliRun table = test::run({"check", "-"}, R"({"fleet": {"paths": [
  {"id": "a", "keyframes": [{"position": [-1e15, 0, 0], "time": 0}, {"position": [1e15, 0, 0], "time": 1000}]},
  {"id": "b", "keyframes": [{"position": [0, -1e15, 0], "time": 0}, {"position": [0, 1e15, 0], "time": 1000}]}]}})");
  EXPECT_NE(table.out.find("NOT certified: positions at these coordinates are rounded by up to"),
            std::string::npos)
      << table.out;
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

TEST(CheckCommand, MaxWorkIsAWholeNumberInTheDocumentsRange) {
  // CLI11's range let 10^20 through as 2^63 − 1 and refused 1e15 as not an integer.
  const test::CliRun huge =
      test::run({"check", show("show.json"), "--max-work", "99999999999999999999"});
  EXPECT_EQ(huge.code, 2);
  EXPECT_EQ(huge.err,
            "flightpath: error: --max-work: expected a whole number from 1 to 1e+15, got "
            "99999999999999999999 (see flightpath --help)\n");
  const test::CliRun half = test::run({"check", show("show.json"), "--max-work", "1.5"});
  EXPECT_EQ(half.code, 2);
  const test::CliRun ok =
      test::run({"check", show("show.json"), "--max-work", "1e15", "--format", "json"});
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.out.find("\"max_work\":1000000000000000}"), std::string::npos);
  const test::CliRun samples = test::run(
      {"plan", test::source_path("examples/seed_piecewise_1.json"), "--max-samples", "1e30"});
  EXPECT_EQ(samples.code, 2);
  EXPECT_NE(samples.err.find("--max-samples: expected a whole number from 1 to 1e+12"),
            std::string::npos)
      << samples.err;
}

TEST(CheckCommand, AFleetsBuildWorkIsBoundedOverAllItsPaths) {
  // One document may build three degree-255 segments (5.4e8 units each, the limit 2e9); a fleet of
  // 40 such paths took 24 s to validate, each path within the limit on its own.
  const auto path = [](int id, int segments) {
    std::string p =
        R"({"id": "p)" + std::to_string(id) + R"(", "timing": {"duration": 10}, "segments": [)";
    for (int k = 0; k < segments; ++k) {
      p += k ? ",[" : "[";
      for (int i = 0; i <= 255; ++i)
        p += (i ? "," : "") + std::string("[") + std::to_string(id * 10) + "," +
             std::to_string(k * 255 + i) + ",5]";
      p += "]";
    }
    return p + "]}";
  };
  const test::CliRun one =
      test::run({"validate", "-"}, R"({"fleet": {"paths": [)" + path(0, 2) + "]}}");
  EXPECT_EQ(one.code, 0) << one.err;
  const test::CliRun two = test::run(
      {"validate", "-"}, R"({"fleet": {"paths": [)" + path(0, 2) + "," + path(1, 2) + "]}}");
  EXPECT_EQ(two.code, 3);
  EXPECT_EQ(two.err.rfind("flightpath: error: /fleet/paths/1/segments/0: the fleet's paths up to "
                          "this one need more than 2000000000 units of work to build",
                          0),
            0u)
      << two.err;
}

TEST(CheckCommand, AOnePathFleetSaysItHasNoPairAndNoFrameCheck) {
  const test::CliRun r = test::run(
      {"check", "-", "--frame-check", "24"},
      R"({"fleet": {"paths": [{"id": "a", "keyframes": [{"position": [0, 0, 5], "time": 0},
         {"position": [10, 0, 5], "time": 10}]}]}})");
  EXPECT_EQ(r.code, 5) << r.err;  // It starts and stops at speed.
  EXPECT_EQ(r.out.rfind("fleet: 1 path, 0 s to 10 s\nmin separation: none (a single path); no "
                        "frame check\n",
                        0),
            0u)
      << r.out;
}

TEST(CheckCommand, AFleetGivenToASinglePathCommandSaysWhatItTakes) {
  // It used to say `/fleet: unknown key "fleet"`, as if the fleet were a misspelt path.
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"closest", show("show.json"), "--point", "0,0,0"},
        std::vector<std::string>{"compare", show("show.json")},
        std::vector<std::string>{"surface", show("show.json")}}) {
    const test::CliRun r = test::run(args);
    EXPECT_EQ(r.code, 3) << args[0];
    EXPECT_EQ(r.err,
              "flightpath: error: /fleet: a fleet document: this command takes one path (fleets "
              "are read by plan, validate and check)\n")
        << args[0];
    EXPECT_TRUE(r.out.empty()) << args[0];
  }
}

}  // namespace
TEST(CheckCommand, TheTableShowsControlCharactersInIdsAsEscapes) {
  // A newline, an escape sequence and a right-to-left override in ids would break the table or
  // recolour and reorder the terminal; the JSON report escapes them as JSON does.
  const test::CliRun r = test::run({"check", "-", "--format", "table"}, R"({"fleet": {"paths": [
  {"id": "a\nb", "keyframes": [{"position": [0, 0, 10], "time": 0}, {"position": [0, 1, 10], "time": 10}]},
  {"id": "\u001b[31mred", "keyframes": [{"position": [10, 0, 10], "time": 0}, {"position": [10, 1, 10], "time": 10}]},
  {"id": "\u202e evil", "keyframes": [{"position": [20, 0, 10], "time": 0}, {"position": [20, 1, 10], "time": 10}]}]}})");
  EXPECT_NE(r.out.find("a\\u000ab "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\\u001b[31mred "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\\u202e evil "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos);
  EXPECT_EQ(r.out.find("\xe2\x80\xae"), std::string::npos);
  EXPECT_EQ(r.out.find("a\nb"), std::string::npos);
}

TEST(CheckCommand, AFleetClockTooLongForGltfSaysHowManySamples) {
  // 10^15 m at 10^-9 m/s: 10^24 s, far past any integer count of samples.
  const test::CliRun r = test::run({"plan", "-", "--format", "gltf"},
                                   R"({"fleet": {"paths": [{"id": "slow", "keyframes": [
  {"position": [0, -9, 10]}, {"position": [1e15, -9, 10]}], "timing": {"speed": 1e-9}}]}})");
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("samples over the fleet, got about 2.4e+25"), std::string::npos) << r.err;
}

}  // namespace flightpath

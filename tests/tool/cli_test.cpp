// The command-line tool, run in-process: commands, formats, exit codes, atomic output.
#include "cli.hpp"
#include "tool/cli_run.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "test_util.hpp"

namespace flightpath {
namespace {

using test::CliRun;
using test::run;

std::string example(const std::string& name) { return test::source_path("examples/" + name); }

TEST(Cli, PlansTheSeedPiecewiseExamplesTwentySamplesPerSegment) {
  for (int k = 1; k <= 5; ++k) {
    const CliRun r = run({"plan", example("seed_piecewise_" + std::to_string(k) + ".json")});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const auto doc = nlohmann::json::parse(r.out);
    const size_t segments = doc["segments"].size();
    EXPECT_EQ(doc["samples"].size(), 20 * segments + 1);
    EXPECT_EQ(doc["flightpath"], 1);
    // The first and last samples are the path's end points.
    EXPECT_EQ(doc["samples"][0]["position"], doc["segments"][0]["points"][0]);
    EXPECT_EQ(doc["samples"].back()["position"], doc["segments"].back()["points"].back());
  }
}

TEST(Cli, SampleValuesMatchTheSeedCubicBezier) {
  const CliRun r = run({"plan", example("seed_piecewise_1.json")});
  ASSERT_EQ(r.code, 0);
  const auto doc = nlohmann::json::parse(r.out);
  // The seed's CubicBezier at mu = k/20 on example 1.
  const Vec3 p0(0, 0, 1), p1(0.5, 0, 1), p2(1, 0, 0.5), p3(1, 0, 0);
  const Vec3 c = 3 * (p1 - p0), b = 3 * (p2 - p1) - c, a = p3 - p0 - c - b;
  for (int k = 0; k <= 20; ++k) {
    const double mu = k / 20.0;
    const Vec3 expected = a * mu * mu * mu + b * mu * mu + c * mu + p0;
    const auto& pos = doc["samples"][static_cast<size_t>(k)]["position"];
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(pos[i].get<double>(), expected[i], 1e-15);
  }
}

TEST(Cli, NumbersRoundTripExactly) {
  const CliRun r =
      run({"plan", "-"}, R"({"segments": [[[0.1,0.2,0.3],[1,2,3],[4,5,6.000000000000001]]]})");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["segments"][0]["points"][2][2].get<double>(), 6.000000000000001);
  EXPECT_EQ(doc["segments"][0]["points"][0][0].get<double>(), 0.1);
}

TEST(Cli, SurfaceWritesJsonOoglAndObj) {
  const CliRun j = run({"surface", example("seed_surface.json")});
  ASSERT_EQ(j.code, 0) << j.err;
  const auto doc = nlohmann::json::parse(j.out);
  EXPECT_EQ(doc["grid"], nlohmann::json::array({50, 40}));
  EXPECT_EQ(doc["positions"].size(), 2000u);
  EXPECT_EQ(doc["normals"].size(), 2000u);

  const CliRun o = run({"surface", example("seed_surface.json"), "--format", "oogl"});
  ASSERT_EQ(o.code, 0);
  EXPECT_EQ(o.out.rfind("LIST\n{ = CQUAD\n", 0), 0u);
  size_t skels = 0;
  for (size_t at = o.out.find("{ = SKEL 4 1"); at != std::string::npos;
       at = o.out.find("{ = SKEL 4 1", at + 1))
    ++skels;
  EXPECT_EQ(skels, 5u * 4u);  // One per control-grid cell, as the seed prints them.
  size_t quad_lines = 0;
  std::istringstream lines(o.out);
  for (std::string line; std::getline(lines, line);)
    if (line.size() > 8 && line.compare(line.size() - 8, 8, " 1 1 1 1") == 0) ++quad_lines;
  EXPECT_EQ(quad_lines, 4u * 49u * 39u);

  const CliRun obj = run({"surface", example("seed_surface.json"), "--format", "obj"});
  ASSERT_EQ(obj.code, 0);
  size_t v = 0, f = 0;
  std::istringstream ol(obj.out);
  for (std::string line; std::getline(ol, line);) {
    if (line.rfind("v ", 0) == 0) ++v;
    if (line.rfind("f ", 0) == 0) ++f;
  }
  EXPECT_EQ(v, 2000u);
  EXPECT_EQ(f, 49u * 39u);
}

TEST(Cli, BadInputExitsThreeWithOneLineAndNoOutput) {
  const std::pair<const char*, const char*> cases[] = {
      {"{\"keyframes\": [[0, 0]]}",
       "flightpath: error: /keyframes/0: expected an array of 3 "
       "numbers [x, y, z], got an array of 2 elements\n"},
      {"{\"keyframes\": [[0, 0, 0]], \"tangents\": {\"strategy\": 3}}", nullptr},
      {"{\"keyframes\": [[0,0,0]], \"bogus\": 1}", nullptr},
      {"{\"segments\": [[[0,0,0]]], \"sampling\": {\"per_segment\": \"x\"}}", nullptr},
      {"{\"surface\": {\"points\": [[[0,0,0]],[[1,1]]]}}", nullptr},
      {"[1, 2",
       "flightpath: error: <stdin>:1:6: syntax error while parsing array - unexpected "
       "end of input; expected ']'\n"},
  };
  for (const auto& [text, expected] : cases) {
    const CliRun r = run({"plan"}, text);
    EXPECT_EQ(r.code, 3) << text;
    EXPECT_EQ(r.out, "") << text;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("flightpath: error: ", 0), 0u) << r.err;
    if (expected) {
      EXPECT_EQ(r.err, expected);
    }
  }
}

TEST(Cli, ExitCodesForUsageAndIo) {
  EXPECT_EQ(run({}).code, 2);
  EXPECT_EQ(run({"frobnicate"}).code, 2);
  EXPECT_EQ(run({"plan", "--format", "pdf"}).code, 2);
  const CliRun missing = run({"plan", "/nonexistent/file.json"});
  EXPECT_EQ(missing.code, 4);
  EXPECT_EQ(missing.err.rfind("flightpath: error: /nonexistent/file.json: cannot open", 0), 0u);
  EXPECT_EQ(run({"--version"}).code, 0);
  const CliRun help = run({"plan", "--help"});
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("Example:"), std::string::npos);
  const CliRun unwritable = run({"plan", "-", "-o", "/nonexistent/dir/out.json"}, "[[0,0,0]]");
  EXPECT_EQ(unwritable.code, 4);
}

TEST(Cli, OutputFileIsWrittenAtomically) {
  const std::string path = ::testing::TempDir() + "/fp_atomic_out.json";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("previous", f);
    std::fclose(f);
  }
  // A failing run leaves the existing file untouched...
  EXPECT_EQ(run({"plan", "-", "-o", path}, "[[0,0]]").code, 3);
  EXPECT_EQ(test::read_file(path), "previous");
  // ...and a successful one replaces it whole, leaving no temporary behind.
  EXPECT_EQ(run({"plan", "-", "-o", path}, "[[0,0,0],[1,0,0]]").code, 0);
  EXPECT_TRUE(nlohmann::json::accept(test::read_file(path)));
  for (const auto& entry : std::filesystem::directory_iterator(::testing::TempDir()))
    EXPECT_EQ(entry.path().string().find("fp_atomic_out.json.tmp"), std::string::npos);
  std::remove(path.c_str());
}

TEST(Cli, ArcLengthSamplingWithCountAndSpacing) {
  const CliRun r = run({"plan", example("seed_piecewise_4.json"), "--samples", "9"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  const double length = doc["length"].get<double>();
  ASSERT_EQ(doc["samples"].size(), 9u);
  for (size_t k = 0; k < 9; ++k)
    EXPECT_NEAR(doc["samples"][k]["s"].get<double>(), length * k / 8, 1e-12 * length);
  EXPECT_EQ(doc["samples"].back()["s"].get<double>(), length);

  const CliRun sp = run({"plan", example("seed_piecewise_4.json"), "--spacing", "0.5"});
  ASSERT_EQ(sp.code, 0) << sp.err;
  const auto d2 = nlohmann::json::parse(sp.out);
  const auto& samples = d2["samples"];
  // s_k = k·d for k·d ≤ L, then L itself (L = 4.07...: 0, 0.5, ..., 4, L).
  ASSERT_EQ(samples.size(), 10u);
  for (size_t k = 0; k + 1 < samples.size(); ++k) EXPECT_EQ(samples[k]["s"].get<double>(), 0.5 * k);
  EXPECT_EQ(samples.back()["s"].get<double>(), d2["length"].get<double>());
  // The document's own sampling block works the same way.
  const CliRun doc_mode = run({"plan", "-"}, R"({"keyframes": [[0,0,0],[3,0,0],[3,4,0]],
      "sampling": {"mode": "arclength", "count": 5}})");
  ASSERT_EQ(doc_mode.code, 0) << doc_mode.err;
  EXPECT_EQ(nlohmann::json::parse(doc_mode.out)["samples"].size(), 5u);
}

TEST(Cli, SampleLimitIsInvalidInput) {
  const CliRun r = run({"plan", example("seed_piecewise_4.json"), "--samples", "1000000000000"});
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("--max-samples"), std::string::npos);
  const CliRun s = run({"plan", example("seed_piecewise_4.json"), "--spacing", "1e-12"});
  EXPECT_EQ(s.code, 3);
  EXPECT_EQ(s.err.rfind("flightpath: error: --spacing: ", 0), 0u) << s.err;
}

TEST(Cli, ClosestPrintsTheGlobalNearestPoint) {
  const CliRun r =
      run({"closest", example("seed_piecewise_1.json"), "--point", "1,0,1", "--point", "5,0,0"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  ASSERT_EQ(doc["points"].size(), 2u);
  const auto& far = doc["points"][1];
  EXPECT_EQ(far["u"].get<double>(), 1.0);  // Beyond the end: the end point.
  EXPECT_EQ(far["position"], nlohmann::json::array({1, 0, 0}));
  EXPECT_NEAR(far["distance"].get<double>(), 4.0, 1e-15);
  EXPECT_GT(far["s"].get<double>(), 1.0);
  EXPECT_EQ(run({"closest", example("seed_piecewise_1.json"), "--point", "1,x,0"}).code, 3);
  // Beyond the coordinate limits, as a document's point would be (README, Limits).
  EXPECT_EQ(run({"closest", example("seed_piecewise_1.json"), "--point", "1e16,0,0"}).code, 3);
  EXPECT_EQ(run({"closest", example("seed_piecewise_1.json"), "--point", "nan,0,0"}).code, 3);
}

TEST(Cli, ClosestSearchesAnAssetAsItsDocument) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "flightpath_closest_asset";
  std::filesystem::create_directories(dir);
  const std::string ex = example("closed_loop.json");
  const std::string binary = (dir / "loop.fpb").string(), baked = (dir / "loop.json").string();
  ASSERT_EQ(run({"plan", ex, "--format", "fpb", "-o", binary}).code, 0);
  ASSERT_EQ(run({"plan", ex, "--format", "baked", "-o", baked}).code, 0);
  const std::vector<std::string> points = {"--point", "0.3,2,1", "--point", "-7,1e3,0.5"};
  std::vector<std::string> args = {"closest", ex};
  args.insert(args.end(), points.begin(), points.end());
  const CliRun expected = run(args);
  ASSERT_EQ(expected.code, 0) << expected.err;
  for (const std::string& asset : {binary, baked}) {
    args[1] = asset;
    const CliRun r = run(args);
    ASSERT_EQ(r.code, 0) << asset << ": " << r.err;
    EXPECT_EQ(r.out, expected.out) << asset;
  }
  const CliRun refused = run({"closest", binary, "--closed", "false", "--point", "0,0,0"});
  EXPECT_EQ(refused.code, 3);
  EXPECT_NE(refused.err.find("already built"), std::string::npos) << refused.err;
}

// A timeline edited by hand must still move forward along the path: the loader refuses a
// break, a step back or a distance beyond the length, as the build never makes them.
TEST(Cli, ABakedTimelineThatStepsBackIsRefused) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "flightpath_baked_timeline";
  std::filesystem::create_directories(dir);
  const CliRun baked = run({"plan", example("camera_timed.json"), "--format", "baked"});
  ASSERT_EQ(baked.code, 0) << baked.err;
  // In the order written: a baked document is recognized by its first member.
  const auto good = nlohmann::ordered_json::parse(baked.out);
  ASSERT_GE(good["timeline"].size(), 3u);
  const auto plays = [&](const nlohmann::ordered_json& doc) {
    const std::string file = (dir / "edited.json").string();
    std::ofstream(file) << doc.dump();
    return run({"plan", file, "--fps", "10"});
  };
  EXPECT_EQ(plays(good).code, 0);
  // Row: t_start, dt, then s(τ) = c0 + c1 τ + ... + c4 τ⁴.
  nlohmann::ordered_json broken = good, backwards = good, beyond = good;
  broken["timeline"][1][2] = good["timeline"][1][2].get<double>() + 0.5;
  // The same end, but leaving backwards: c1 < 0 with c2 making up for it.
  backwards["timeline"][1][3] = -3.0;
  backwards["timeline"][1][4] =
      good["timeline"][1][4].get<double>() + good["timeline"][1][3].get<double>() + 3.0;
  const size_t last = good["timeline"].size() - 1;
  beyond["timeline"][last][5] = good["timeline"][last][5].get<double>() + 1.0;
  for (const auto* doc : {&broken, &backwards, &beyond}) {
    const CliRun r = plays(*doc);
    EXPECT_EQ(r.code, 3) << r.err;
    EXPECT_NE(r.err.find("/timeline: piece "), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
}

TEST(Cli, BakedFormatLoadsBack) {
  const CliRun r = run({"plan", example("closed_loop.json"), "--format", "baked"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["flightpath_baked"], 2);
  EXPECT_EQ(doc["segments"].size(), 4u);
  EXPECT_GT(doc["intervals"].size(), 4u);
  EXPECT_EQ(doc["keys"].size(), 5u);  // A closed loop passes its first key again at the end.
}

// Both asset forms play back in the tool with nothing rebuilt: every output byte equals the
// built plan's, timed, framed (rmf, up, bank, key roll), open and closed, with overrides too.
TEST(Cli, BakedAndBinaryAssetsPlayBackBitExactly) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "flightpath_asset_playback";
  std::filesystem::create_directories(dir);
  for (const char* name : {"camera_timed.json", "drone_loop_banked.json", "orbit_closed.json",
                           "closed_loop.json", "seed_piecewise_3.json"}) {
    const std::string baked = (dir / (std::string(name) + ".baked.json")).string();
    const std::string binary = (dir / (std::string(name) + ".fpb")).string();
    ASSERT_EQ(run({"plan", example(name), "--format", "baked", "-o", baked}).code, 0) << name;
    ASSERT_EQ(run({"plan", example(name), "--format", "fpb", "-o", binary}).code, 0) << name;
    for (const std::vector<std::string>& extra :
         {std::vector<std::string>{}, {"--samples", "777"}, {"--format", "csv"}}) {
      std::vector<std::string> built = {"plan", example(name)}, from_baked = {"plan", baked},
                               from_binary = {"plan", binary};
      for (const std::string& a : extra)
        built.push_back(a), from_baked.push_back(a), from_binary.push_back(a);
      const CliRun expected = run(built);
      ASSERT_EQ(expected.code, 0) << name << expected.err;
      const CliRun b = run(from_baked), f = run(from_binary);
      ASSERT_EQ(b.code, 0) << name << b.err;
      ASSERT_EQ(f.code, 0) << name << f.err;
      EXPECT_TRUE(b.out == expected.out) << name << " from the baked JSON";
      EXPECT_TRUE(f.out == expected.out) << name << " from the binary asset";
    }
  }
  // A damaged baked document is a clear error naming the member, not a rebuild or a crash.
  const std::string baked = (dir / "camera_timed.json.baked.json").string();
  std::string text;
  {
    std::ifstream in(baked);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const size_t at = text.find("\"timeline\":[\n[");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 13, "[1],");
  const CliRun bad = run({"plan", "-"}, text);
  EXPECT_EQ(bad.code, 3);
  EXPECT_NE(bad.err.find("/timeline/0"), std::string::npos) << bad.err;
  // Keys off the path or out of order are refused like any other broken table.
  std::string moved;
  {
    std::ifstream in(baked);
    moved.assign(std::istreambuf_iterator<char>(in), {});
  }
  const size_t keys = moved.find("\"keys\":[\n[");
  ASSERT_NE(keys, std::string::npos);
  moved.insert(keys + 9, "[1e15,1e15,1e15],");
  const CliRun off = run({"plan", "-"}, moved);
  EXPECT_EQ(off.code, 3);
  EXPECT_NE(off.err.find("/keys"), std::string::npos) << off.err;
  // validate reads assets like plan does: valid when they load, the broken one refused alike.
  const CliRun valid_baked = run({"validate", baked});
  EXPECT_EQ(valid_baked.code, 0) << valid_baked.err;
  EXPECT_EQ(valid_baked.out, baked + ": valid\n");
  const CliRun valid_binary = run({"validate", (dir / "camera_timed.json.fpb").string()});
  EXPECT_EQ(valid_binary.code, 0) << valid_binary.err;
  const CliRun invalid = run({"validate", "-"}, moved);
  EXPECT_EQ(invalid.code, 3);
  EXPECT_EQ(invalid.err, off.err);
}

TEST(Cli, CompareShowsWhatTheFaqSays) {
  // Very unequal neighbouring segments with a wide angle: naive and unlimited bisect loop,
  // bisect-limited does not.
  const CliRun r = run({"compare", example("faq_unequal_wide.json"), "--format", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  std::map<std::string, nlohmann::json> by;
  const auto wide = nlohmann::json::parse(r.out);
  for (const auto& row : wide["strategies"]) by[row["strategy"]] = row;
  ASSERT_EQ(by.size(), 7u);
  EXPECT_GE(by["naive"]["loops"].get<int>(), 1);
  EXPECT_GE(by["bisect"]["loops"].get<int>(), 1);
  EXPECT_EQ(by["bisect-limited"]["loops"].get<int>(), 0);
  EXPECT_LT(by["bisect-limited"]["bending_energy"].get<double>(),
            by["naive"]["bending_energy"].get<double>() / 100);
  // A short hop between long segments: naive and bisect overshoot the keys, the limit stops it.
  const CliRun h = run({"compare", example("faq_short_hop.json"), "--format", "json"});
  ASSERT_EQ(h.code, 0) << h.err;
  by.clear();
  const auto hop = nlohmann::json::parse(h.out);
  for (const auto& row : hop["strategies"]) by[row["strategy"]] = row;
  EXPECT_GT(by["naive"]["overshoot"].get<double>(), 0.1);
  EXPECT_GT(by["bisect"]["overshoot"].get<double>(), 0.1);
  EXPECT_EQ(by["bisect-limited"]["overshoot"].get<double>(), 0.0);
  const CliRun table = run({"compare", example("faq_short_hop.json")});
  EXPECT_EQ(table.out.rfind("strategy ", 0), 0u);
  EXPECT_EQ(std::count(table.out.begin(), table.out.end(), '\n'), 8);
  EXPECT_EQ(run({"compare", example("seed_piecewise_1.json")}).code, 3);
}

TEST(Cli, TimedPlanWithFramesThroughTheTool) {
  const CliRun r = run({"plan", example("camera_timed.json")});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["duration"].get<double>(), 14.0);
  const double key_times[] = {0, 3, 5.5, 8, 11, 14};
  for (size_t i = 0; i < 6; ++i) EXPECT_EQ(doc["keyframes"][i]["time"].get<double>(), key_times[i]);
  const auto& samples = doc["samples"];
  ASSERT_EQ(samples.size(), 14u * 24u + 1u);
  for (size_t k = 0; k < samples.size(); ++k) {
    const auto& smp = samples[k];
    EXPECT_NEAR(smp["time"].get<double>(), std::min(k / 24.0, 14.0), 1e-12);
    EXPECT_GE(smp["speed"].get<double>(), 0.0);
    EXPECT_LE(smp["speed"].get<double>(), 20.0 * (1 + 1e-9));
    const auto& q = smp["orientation"];
    ASSERT_EQ(q.size(), 4u);
    double n = 0;
    for (int i = 0; i < 4; ++i) n += q[i].get<double>() * q[i].get<double>();
    EXPECT_NEAR(n, 1.0, 1e-12);
  }
  // The path passes key 2 at 5.5 s: the sample at t = 5.5 (k = 132) sits on the key.
  EXPECT_NEAR(samples[132]["s"].get<double>(), doc["keyframes"][2]["s"].get<double>(), 1e-9);
  EXPECT_EQ(samples[0]["speed"].get<double>(), 0.0);  // Eased start.
  // Bank needs timing; keyframe times beyond the limits name the key.
  EXPECT_EQ(
      run({"plan", "-"}, R"({"keyframes": [[0,0,0],[1,0,0],[1,1,0]], "frames": {"mode": "bank"}})")
          .code,
      3);
  const CliRun fast = run({"plan", "-"}, R"({"keyframes": [{"position": [0,0,0], "time": 0},
      {"position": [100,0,0], "time": 1}], "timing": {"max_speed": 10}})");
  EXPECT_EQ(fast.code, 3);
  EXPECT_EQ(fast.err.rfind("flightpath: error: /keyframes/1/time: ", 0), 0u) << fast.err;
}

// Decodes standard base64 (for the glTF data URI).
std::vector<unsigned char> from_base64(const std::string& in) {
  std::vector<unsigned char> out;
  unsigned value = 0;
  int bits = -8;
  for (char c : in) {
    const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const char* at = std::strchr(table, c);
    if (!at || c == '\0') break;
    value = ((value << 6) | static_cast<unsigned>(at - table)) & 0xFFFFFFu;
    bits += 6;
    if (bits >= 0) {
      out.push_back(static_cast<unsigned char>((value >> bits) & 0xFF));
      bits -= 8;
    }
  }
  return out;
}

TEST(Cli, JsonCsvAndGltfCarryTheSameSamples) {
  const std::string ex = example("camera_timed.json");
  const auto doc = nlohmann::json::parse(run({"plan", ex}).out);
  const CliRun csv = run({"plan", ex, "--format", "csv"});
  ASSERT_EQ(csv.code, 0);
  std::istringstream lines(csv.out);
  std::string header;
  std::getline(lines, header);
  EXPECT_EQ(header,
            "u,s,time,speed,acceleration,lateral_accel,jerk,x,y,z,tx,ty,tz,curvature,qx,qy,qz,qw");
  size_t k = 0;
  for (std::string line; std::getline(lines, line); ++k) {
    std::vector<double> v;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) v.push_back(std::stod(f));
    ASSERT_EQ(v.size(), 18u);
    const auto& smp = doc["samples"][k];
    EXPECT_EQ(v[0], smp["u"].get<double>());
    EXPECT_EQ(v[2], smp["time"].get<double>());
    EXPECT_EQ(v[5], smp["lateral_accel"].get<double>());
    EXPECT_EQ(v[6], smp["jerk"].get<double>());
    for (int i = 0; i < 3; ++i) EXPECT_EQ(v[7 + i], smp["position"][i].get<double>());
    for (int i = 0; i < 4; ++i) EXPECT_EQ(v[14 + i], smp["orientation"][i].get<double>());
  }
  EXPECT_EQ(k, doc["samples"].size());

  const CliRun gl = run({"plan", ex, "--format", "gltf"});
  ASSERT_EQ(gl.code, 0);
  const auto g = nlohmann::json::parse(gl.out);
  const std::string uri = g["buffers"][0]["uri"];
  const std::vector<unsigned char> bytes = from_base64(uri.substr(uri.find(',') + 1));
  const auto& anim = g["animations"][0];
  const auto read = [&](int accessor, size_t index, int component, int width) {
    const auto& acc = g["accessors"][accessor];
    const auto& view = g["bufferViews"][acc["bufferView"].get<int>()];
    float f;
    std::memcpy(
        &f, bytes.data() + view["byteOffset"].get<size_t>() + (index * width + component) * 4, 4);
    return static_cast<double>(f);
  };
  const int times = anim["samplers"][0]["input"], translations = anim["samplers"][0]["output"];
  ASSERT_EQ(g["accessors"][times]["count"].get<size_t>(), doc["samples"].size());
  for (size_t i = 0; i < doc["samples"].size(); i += 17) {
    const auto& smp = doc["samples"][i];
    EXPECT_NEAR(read(times, i, 0, 1), smp["time"].get<double>(), 1e-5);
    // Y-up: (x, y, z) → (x, z, -y).
    EXPECT_NEAR(read(translations, i, 0, 3), smp["position"][0].get<double>(), 1e-5);
    EXPECT_NEAR(read(translations, i, 1, 3), smp["position"][2].get<double>(), 1e-5);
    EXPECT_NEAR(read(translations, i, 2, 3), -smp["position"][1].get<double>(), 1e-5);
  }
}

TEST(Cli, FieldsChooseWhatTheJsonAndCsvSamplesCarry) {
  const std::string ex = example("camera_timed.json");
  const auto full = nlohmann::json::parse(run({"plan", ex}).out);
  const CliRun chosen = run({"plan", ex, "--fields", "orientation,u,time,position"});
  ASSERT_EQ(chosen.code, 0) << chosen.err;
  const auto doc = nlohmann::json::parse(chosen.out);
  ASSERT_EQ(doc["samples"].size(), full["samples"].size());
  for (size_t k = 0; k < doc["samples"].size(); ++k) {
    const auto& smp = doc["samples"][k];
    // Each value as the full output has it.
    ASSERT_EQ(smp.size(), 4u);
    for (const char* key : {"u", "time", "position", "orientation"})
      EXPECT_EQ(smp[key], full["samples"][k][key]) << key << " at " << k;
  }
  // The writers' order, whatever the list's (nlohmann sorts keys, so check the text itself).
  EXPECT_NE(chosen.out.find("{\"u\":0,\"time\":"), std::string::npos);
  EXPECT_EQ(doc["keyframes"], full["keyframes"]);

  const CliRun csv = run({"plan", ex, "--format", "csv", "--fields", "position,s"});
  ASSERT_EQ(csv.code, 0) << csv.err;
  const CliRun full_csv = run({"plan", ex, "--format", "csv"});
  std::istringstream lines(csv.out), full_lines(full_csv.out);
  std::string header, line, full_line;
  std::getline(lines, header);
  std::getline(full_lines, full_line);
  EXPECT_EQ(header, "s,x,y,z");
  size_t rows = 0;
  for (; std::getline(lines, line) && std::getline(full_lines, full_line); ++rows) {
    std::vector<std::string> v, w;
    std::istringstream a(line), b(full_line);
    for (std::string f; std::getline(a, f, ',');) v.push_back(f);
    for (std::string f; std::getline(b, f, ',');) w.push_back(f);
    ASSERT_EQ(v.size(), 4u);
    EXPECT_EQ(v, (std::vector<std::string>{w[1], w[7], w[8], w[9]}));
  }
  EXPECT_EQ(rows, full["samples"].size());

  // Without --fields, every field (the byte-for-byte output of before the option).
  const CliRun all = run({"plan", ex, "--fields",
                          "u,s,time,speed,acceleration,lateral_accel,jerk,position,tangent,"
                          "curvature,orientation"});
  EXPECT_EQ(all.out, run({"plan", ex}).out);
}

TEST(Cli, FieldsErrorsNameTheFieldAndExitThree) {
  const std::string ex = example("seed_piecewise_2.json");
  const auto fails = [&](std::vector<std::string> args, const std::string& message) {
    const CliRun r = run(args);
    EXPECT_EQ(r.code, 3) << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(r.err.find("flightpath: error: --fields: "), 0u) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  };
  fails({"plan", ex, "--fields", "u,postion"},
        "unknown sample field \"postion\" (did you mean "
        "\"position\"?)");
  fails({"plan", ex, "--fields", "u,,s"}, "separated by commas");
  fails({"plan", ex, "--fields", ""}, "separated by commas");
  fails({"plan", ex, "--fields", "u,u"}, "\"u\" is repeated");
  fails({"plan", ex, "--fields", "time"}, "do not carry time (the motion's fields need a timed");
  fails({"plan", ex, "--fields", "orientation,fov"}, "do not carry orientation,fov");
  fails({"plan", ex, "--fields", "u", "--format", "gltf"}, "not of gltf");
  fails({"plan", example("show/show.json"), "--fields", "u"}, "a fleet's are fixed");
  fails({"plan", ex, "--fields", std::string(5000, 'x')}, "\"xxxxxxxx");
  EXPECT_LT(run({"plan", ex, "--fields", std::string(5000, 'x')}).err.size(), 400u);
}

TEST(Cli, SvgPreviewIsWellFormedWithTheExpectedElements) {
  const CliRun r = run({"plan", example("camera_timed.json"), "--format", "svg"});
  ASSERT_EQ(r.code, 0);
  // Tags balance (a small well-formedness check: every <x ...> closed by </x> or />).
  std::vector<std::string> stack;
  for (size_t at = r.out.find('<'); at != std::string::npos; at = r.out.find('<', at + 1)) {
    const size_t end = r.out.find('>', at);
    ASSERT_NE(end, std::string::npos);
    const std::string tag = r.out.substr(at + 1, end - at - 1);
    if (tag[0] == '/') {
      ASSERT_FALSE(stack.empty());
      EXPECT_EQ(stack.back(), tag.substr(1));
      stack.pop_back();
    } else if (tag.back() != '/') {
      stack.push_back(tag.substr(0, tag.find(' ')));
    }
  }
  EXPECT_TRUE(stack.empty());
  for (const char* expected :
       {"top (x, y)", "front (x, z)", "side (y, z)", "speed along the path",
        "curvature along the path", "<polyline", "<circle", "s (arc length)"})
    EXPECT_NE(r.out.find(expected), std::string::npos) << expected;
  const CliRun o = run({"plan", example("seed_piecewise_2.json"), "--format", "oogl"});
  ASSERT_EQ(o.code, 0);
  EXPECT_EQ(o.out.rfind("LIST\n{ = VECT\n1 41 1\n41\n1\n", 0), 0u);
  EXPECT_NE(o.out.find("{ = VECT\n2 8 2\n4 4\n1 1\n"), std::string::npos);
}

TEST(Cli, BakedJsonRefusesACameraRigThatOnlyTheBinaryAssetHolds) {
  const CliRun baked = run({"plan", example("camera_orbit_lookat.json"), "--format", "baked"});
  EXPECT_EQ(baked.code, 3);
  EXPECT_EQ(baked.err,
            "flightpath: error: /camera: the baked JSON form does not hold the camera rig; "
            "--format fpb does\n");
  const CliRun fpb = run({"plan", example("camera_orbit_lookat.json"), "--format", "fpb"});
  EXPECT_EQ(fpb.code, 0);
}

// Red team finding 4: whatever plan writes as fpb or baked, plan reads back, with the same
// output bytes: long clocks (durations beyond 1e15 s), coordinates at the ±1e15 limit (whose
// handles and banked frames reach beyond it) and a timeline piece of 2e-16 s.
TEST(Cli, EveryAssetPlanWritesLoadsBackWithTheSameOutput) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "flightpath_asset_roundtrip";
  std::filesystem::create_directories(dir);
  const std::pair<const char*, const char*> documents[] = {
      {"clock_1e16", R"({"keyframes":[[0,0,0],[1e7,0,0]],"timing":{"speed":1e-9}})"},
      {"long_clock", R"({"keyframes":[[0,0,0],[1e14,0,0]],"timing":{"speed":1e-6}})"},
      {"huge_coords",
       R"({"keyframes": [[1e15, 1e15, 1e15], [-1e15, 1e15, -1e15], [1e15, -1e15, 1e15]],
           "frames": {"mode": "bank"}, "timing": {"speed": 1e15}})"},
      {"near_hairpin",
       R"({"keyframes": [[0, 0, 0], [10, 0, 0], [0, 1e-06, 0]],
           "timing": {"max_speed": 5, "max_accel": 2, "max_lateral_accel": 1},
           "sampling": {"mode": "time", "fps": 10}})"},
  };
  for (const auto& [name, text] : documents) {
    const std::string source = (dir / (std::string(name) + ".json")).string();
    std::ofstream(source) << text;
    const CliRun expected = run({"plan", source});
    ASSERT_EQ(expected.code, 0) << name << expected.err;
    for (const char* format : {"fpb", "baked"}) {
      const std::string asset = (dir / (std::string(name) + "." + format)).string();
      const CliRun saved = run({"plan", source, "--format", format, "-o", asset});
      ASSERT_EQ(saved.code, 0) << name << saved.err;
      const CliRun loaded = run({"plan", asset});
      ASSERT_EQ(loaded.code, 0) << name << " " << format << ": " << loaded.err;
      EXPECT_TRUE(loaded.out == expected.out) << name << " from " << format;
      // And the loaded asset saves the same bytes again.
      const CliRun resaved = run({"plan", asset, "--format", format});
      ASSERT_EQ(resaved.code, 0) << name << resaved.err;
      std::ifstream in(asset, std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), {});
      EXPECT_TRUE(resaved.out == bytes) << name << " " << format;
    }
  }
}

// Red team finding 3: key times 1e-200 apart failed while writing (exit 1, "not finite (a
// bug)", JSON already written), validate said valid and fpb wrote an asset plan refused.
TEST(Cli, KeyIntervalsBelowTheResolutionAreRefusedUpFront) {
  const std::string doc =
      R"({"keyframes":[{"position":[0,0,0],"time":0},{"position":[1,0,0],"time":1e-200}]})";
  const std::string line =
      "flightpath: error: /keyframes/1/time: expected a time at least 1e-09 s after the previous "
      "key's 0 (the shortest key interval), got 1e-200\n";
  for (const std::vector<std::string>& args : {std::vector<std::string>{"plan", "-"},
                                               {"validate", "-"},
                                               {"plan", "-", "--format", "fpb"}}) {
    const CliRun r = run(args, doc);
    EXPECT_EQ(r.code, 3) << args.back();
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, line);
  }
  // The camera target's keys are held to the same rule.
  const CliRun target = run({"validate", "-"}, R"({"keyframes":[{"position":[0,0,0],"time":0},
      {"position":[1,0,0],"time":1}], "camera": {"target": {"keyframes": [
      {"position":[0,1,0],"time":0},{"position":[1,1,0],"time":1e-12}]}}})");
  EXPECT_EQ(target.code, 3);
  EXPECT_EQ(target.err.rfind("flightpath: error: /camera/target/keyframes/1/time: expected a "
                             "time at least 1e-09 s",
                             0),
            0u)
      << target.err;
}

// Red team finding 5: glTF's float32 time accessor cannot resolve samples a second apart at
// 1e9 s: the glTF had no animation at all, silently (and 11 samples became 2 at 1e8 s).
TEST(Cli, GltfRefusesSampleTimesFloat32CannotTellApart) {
  for (const auto& [start, end] : {std::pair{"1e9", "1000000010"}, std::pair{"1e8", "100000010"}}) {
    const std::string text = std::string(R"({"keyframes":[{"position":[0,0,0],"time":)") + start +
                             R"(},{"position":[10,0,0],"time":)" + end +
                             R"(}],"sampling":{"mode":"time","fps":1}})";
    for (const char* format : {"gltf", "glb"}) {
      const CliRun r = run({"plan", "-", "--format", format}, text);
      EXPECT_EQ(r.code, 3) << start << " " << format;
      EXPECT_EQ(r.out, "");
      EXPECT_EQ(
          r.err.rfind(std::string("flightpath: error: --format ") + format + ": the sample times ",
                      0),
          0u)
          << r.err;
      EXPECT_NE(r.err.find("round to the same float32 value"), std::string::npos) << r.err;
    }
  }
  // A fleet's glTF has one float32 clock too.
  const CliRun fleet = run({"plan", "-", "--format", "gltf"},
                           R"({"fleet": {"sampling": {"mode": "time", "fps": 1}, "paths": [{"id":
                              "a", "keyframes": [{"position": [0, 0, 5], "time": 1e9},
                              {"position": [0, 10, 5], "time": 1000000010}]}]}})");
  EXPECT_EQ(fleet.code, 3);
  EXPECT_EQ(fleet.out, "");
  EXPECT_NE(fleet.err.find("round to the same float32 value"), std::string::npos) << fleet.err;
  // Where float32 resolves the samples, every sample is a key of the animation, at its time.
  const CliRun ok = run({"plan", "-", "--format", "gltf"},
                        R"({"keyframes":[{"position":[0,0,0],"time":1e6},{"position":[10,0,0],
                           "time":1000010}],"sampling":{"mode":"time","fps":1}})");
  ASSERT_EQ(ok.code, 0) << ok.err;
  const auto gltf = nlohmann::json::parse(ok.out);
  const auto& input = gltf["accessors"][gltf["animations"][0]["samplers"][0]["input"].get<int>()];
  EXPECT_EQ(input["count"], 11);
  EXPECT_EQ(input["min"][0], 1e6);
  EXPECT_EQ(input["max"][0], 1000010.0);
}

// Red team finding 7: --split writes CSVs only; another --format with it was dropped.
TEST(Cli, SplitWithAnotherFormatIsAUsageError) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "flightpath_split_format";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const CliRun r =
      run({"plan", example("show/show.json"), "--split", dir.string(), "--format", "gltf"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("--split writes one CSV per path; --format gltf"), std::string::npos)
      << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  EXPECT_EQ(
      run({"plan", example("show/show.json"), "--split", dir.string(), "--format", "csv"}).code, 0);
}

// Red team finding 7: the tangent and roll of a closed path's repeated closing key were
// dropped silently.
TEST(Cli, FieldsTheClosingKeyCannotUseAreErrors) {
  const std::string keys =
      R"({"keyframes": [{"position": [4, 0, 0], "time": 0}, {"position": [0, 4, 1], "time": 2},
          {"position": [-4, 0, 2], "time": 4}, {"position": [4, 0, 0], "time": 8, )";
  const CliRun tangent =
      run({"validate", "-"}, keys + R"("tangent": [0, 9, 0]}], "closed": true})");
  EXPECT_EQ(tangent.code, 3);
  EXPECT_EQ(tangent.err,
            "flightpath: error: /keyframes/3/tangent: conflicts with key 0's tangent: on a closed "
            "path this key repeats key 0, whose handles and roll hold at the join (give it on key "
            "0)\n");
  const CliRun roll = run({"plan", "-"}, keys + R"("roll": 45}], "closed": true})");
  EXPECT_EQ(roll.code, 3);
  EXPECT_NE(roll.err.find("/keyframes/3/roll: conflicts with key 0's roll"), std::string::npos)
      << roll.err;
  // Repeating key 0's own values loses nothing; an open path uses the last key's fields.
  EXPECT_EQ(run({"validate", "-"}, keys + R"("roll": 0}], "closed": true})").code, 0);
  EXPECT_EQ(run({"validate", "-"}, keys + R"("tangent": [0, 9, 0]}]})").code, 0);
}

// Red team finding 9: ids in the fleet CSV were escaped JSON-style; RFC 4180 doubles the
// quotes and keeps line breaks inside the quotes. Read back with an RFC 4180 reader.
std::vector<std::vector<std::string>> read_rfc4180(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1, std::vector<std::string>(1));
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        rows.back().back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        rows.back().back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      rows.back().emplace_back();
    } else if (c == '\n') {
      rows.emplace_back(1);
    } else {
      rows.back().back() += c;
    }
  }
  if (rows.back().size() == 1 && rows.back()[0].empty()) rows.pop_back();
  return rows;
}

TEST(Cli, FleetCsvIdsAreQuotedAsRfc4180Says) {
  const std::string fleet =
      R"({"fleet": {"paths": [{"id": "a,\"b\"", "keyframes": [{"position": [0, 0, 5], "time": 0},
          {"position": [0, 10, 5], "time": 10}]}, {"id": "c\nd", "keyframes": [{"position":
          [10, 0, 5], "time": 0}, {"position": [10, 10, 5], "time": 10}]}]}})";
  const CliRun r = run({"plan", "-", "--format", "csv"}, fleet);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = read_rfc4180(r.out);
  ASSERT_GT(rows.size(), 2u);
  EXPECT_EQ(rows[0][0], "id");
  std::map<std::string, int> ids;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].size(), rows[0].size()) << i;
    ++ids[rows[i][0]];
  }
  ASSERT_EQ(ids.size(), 2u);
  EXPECT_EQ(ids.count("a,\"b\""), 1u);
  EXPECT_EQ(ids.count("c\nd"), 1u);
  EXPECT_EQ(ids["a,\"b\""], ids["c\nd"]);
}

// Red team finding 8: focal_length 1e-300 gave a fov of 180 (glTF's yfov rounded to π).
TEST(Cli, AFocalLengthWhoseFieldOfViewReachesAHalfTurnIsRefused) {
  const CliRun tiny = run({"validate", "-"}, R"({"keyframes": [[4, 0, 0], [0, 4, 1]],
      "camera": {"look_at": [0, 0, 0], "focal_length": 1e-300}})");
  EXPECT_EQ(tiny.code, 3);
  EXPECT_EQ(tiny.err.rfind("flightpath: error: /camera/focal_length: expected a focal length "
                           "whose field of view with the 24 mm sensor is below 180 degrees",
                           0),
            0u)
      << tiny.err;
  const CliRun key = run({"validate", "-"}, R"({"keyframes": [{"position": [4, 0, 0],
      "look_at": [0, 0, 0], "fov": 179.99999999}, {"position": [0, 4, 1], "look_at": [0, 0, 0]}]})");
  EXPECT_EQ(key.code, 3);
  EXPECT_NE(key.err.find("/keyframes/0/fov: expected a field of view whose float32 radians"),
            std::string::npos)
      << key.err;
  // 1 mm on 24 mm is 175.2°: a glTF camera holds it.
  EXPECT_EQ(run({"validate", "-"}, R"({"keyframes": [[4, 0, 0], [0, 4, 1]],
      "camera": {"look_at": [0, 0, 0], "focal_length": 1}})")
                .code,
            0);
}

// Red team finding 11: messages that named the wrong thing.
TEST(Cli, MessagesNameWhatIsWrong) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "flightpath_messages";
  std::filesystem::create_directories(dir);
  const std::string asset = (dir / "seed.fpb").string();
  ASSERT_EQ(run({"plan", example("seed_piecewise_3.json"), "--format", "fpb", "-o", asset}).code,
            0);
  for (const char* command : {"compare", "surface"}) {
    const CliRun r = run({command, asset});
    EXPECT_EQ(r.code, 3) << command;
    EXPECT_NE(r.err.find("this command takes a document, not an asset"), std::string::npos)
        << command << ": " << r.err;
  }
  // A sample limit hit through a flag names the flag.
  const CliRun spacing = run({"plan", "-", "--spacing", "1e-300"}, "[[0,0,0],[1,0,0]]");
  EXPECT_EQ(spacing.code, 3);
  EXPECT_EQ(spacing.err.rfind("flightpath: error: --spacing: the request for", 0), 0u)
      << spacing.err;
  // A zero-length path's single sample is not a LINE_STRIP of one vertex.
  const CliRun point =
      run({"plan", "-", "--spacing", "0.1", "--format", "gltf"}, "[[0,0,0],[0,0,0]]");
  ASSERT_EQ(point.code, 0) << point.err;
  const auto gltf = nlohmann::json::parse(point.out);
  const auto& line = gltf["meshes"][0]["primitives"][0];
  EXPECT_EQ(gltf["accessors"][line["attributes"]["POSITION"].get<int>()]["count"], 1);
  EXPECT_EQ(line["mode"], 0);
}

TEST(Cli, ValidateChecksOnly) {
  const CliRun ok = run({"validate", example("seed_piecewise_3.json")});
  EXPECT_EQ(ok.code, 0);
  const CliRun bad = run({"validate", "-"}, R"({"keyframes": [{"pos": [0,0,0]}]})");
  EXPECT_EQ(bad.code, 3);
  EXPECT_EQ(bad.err,
            "flightpath: error: /keyframes/0/pos: unknown key \"pos\" (did you mean "
            "\"position\"?)\n");
}

}  // namespace
}  // namespace flightpath

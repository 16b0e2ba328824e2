// Baked paths round-trip bit-exactly and evaluate identically.
#include "flightpath/io/baked_path.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cstring>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "flightpath/build/arc_length_build.hpp"
#include "flightpath/build/tangents.hpp"
#include "test_util.hpp"

namespace flightpath {
namespace {

// Shortest round-trip form, as the baked writer prints numbers.
std::string format_number(double v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(BakedPath, RoundTripsBitExactly) {
  std::mt19937_64 rng(71);
  const auto pts = test::random_points(rng, 9, 7.0);
  std::vector<Keyframe> keys(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) keys[i].position = pts[i];
  auto path = std::make_shared<const Path>(build_path(keys, true, {}).value());
  const ArcLengthMap map = build_arc_length_map(path).value();
  const std::string text = save_baked_path(map);
  const Result<ArcLengthMap> loaded = load_baked_path(text, "baked.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error().to_string();
  const ArcLengthMap& m = loaded.value();
  EXPECT_TRUE(same_bits(m.length(), map.length()));
  ASSERT_EQ(m.intervals().size(), map.intervals().size());
  for (size_t j = 0; j < m.intervals().size(); ++j) {
    EXPECT_TRUE(same_bits(m.intervals()[j].s_start, map.intervals()[j].s_start));
    EXPECT_TRUE(same_bits(m.intervals()[j].inv_half_width, map.intervals()[j].inv_half_width));
    for (size_t k = 0; k < m.intervals()[j].coefficients.size(); ++k)
      EXPECT_TRUE(same_bits(m.intervals()[j].coefficients[k], map.intervals()[j].coefficients[k]));
  }
  EXPECT_EQ(m.path().closed(), true);
  for (int k = 0; k <= 1000; ++k) {
    const double s = map.length() * k / 1000;
    EXPECT_EQ(m.position_at_distance(s), map.position_at_distance(s));
    EXPECT_TRUE(same_bits(m.parameter_at(s), map.parameter_at(s)));
  }
  EXPECT_EQ(save_baked_path(m), text);
}

// At a near-cusp the arc-length build halved a piece where the speed is below the rounding of
// s: a half of no width, written as 2/width = inf (bare `inf` in the baked JSON, which neither
// loader reads back). Every interval now has a width; the map round-trips.
TEST(BakedPath, ANearCuspHasNoIntervalOfNoWidthAndRoundTrips) {
  auto path = std::make_shared<const Path>(std::vector<BezierCurve>{
      BezierCurve({Vec3(0, 0, 0), Vec3(10, 10, 0), Vec3(0, 10.001, 0), Vec3(10, 0, 0)})});
  const ArcLengthMap map = build_arc_length_map(path).value();
  for (const ArcLengthMap::Interval& iv : map.intervals()) {
    EXPECT_TRUE(std::isfinite(iv.inv_half_width));
    EXPECT_TRUE(std::isfinite(2.0 / iv.inv_half_width));
  }
  const std::string text = save_baked_path(map);
  const Result<ArcLengthMap> loaded = load_baked_path(text, "baked.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error().to_string();
  for (int k = 0; k <= 1000; ++k) {
    const double s = map.length() * k / 1000;
    EXPECT_TRUE(same_bits(loaded.value().parameter_at(s), map.parameter_at(s)));
  }
}

// A repeated key (a zero-length segment between two copies): with Catmull–Rom and the natural
// spline its handles came out as rounding, and the zero-length segment's interval had a scale of
// 10²⁴ and a start the loader did not accept after its neighbour's. Both round-trip now.
TEST(BakedPath, ARepeatedKeyRoundTrips) {
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(10, 0, 0), Vec3(10, 10, 0)};
  std::vector<Keyframe> keys(p.size());
  for (size_t i = 0; i < p.size(); ++i) keys[i].position = p[i];
  for (const TangentStrategy strategy : {TangentStrategy::kCatmullRom, TangentStrategy::kNatural}) {
    TangentOptions o;
    o.strategy = strategy;
    auto path = std::make_shared<const Path>(build_path(keys, false, o).value());
    const ArcLengthMap map = build_arc_length_map(path).value();
    const std::string text = save_baked_path(map);
    const Result<ArcLengthMap> loaded = load_baked_path(text, "baked.json");
    ASSERT_TRUE(loaded.ok()) << loaded.error().to_string();
    EXPECT_EQ(save_baked_path(loaded.value()), text);
  }
}

TEST(BakedPath, BadDocumentsNameTheirPlace) {
  EXPECT_EQ(load_baked_path("{", "x").error().code, ErrorCode::kSyntax);
  EXPECT_EQ(load_baked_path("{\"flightpath_baked\": 3}", "x").error().where, "/flightpath_baked");
  const std::string bad_interval =
      R"({"flightpath_baked":1,"degree":7,"closed":false,"length":1,"segments":[[[0,0,0],[1,0,0]]],
          "intervals":[[0,2,5,0,1,0,0,0,0,0,0]]})";
  EXPECT_EQ(load_baked_path(bad_interval, "x").error().where, "/intervals/0/2");
}

// A baked document of a two-segment path with its map, as text, to break in the tests below.
std::string baked_two_segments() {
  std::vector<Keyframe> keys(3);
  keys[1].position = Vec3(1, 0, 0);
  keys[2].position = Vec3(1, 1, 0);
  auto path = std::make_shared<const Path>(build_path(keys, false, {}).value());
  return save_baked_path(build_arc_length_map(path).value());
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(BakedPath, WrongTypesAtEveryLevelAreErrorsNotExceptions) {
  // Each of these threw nlohmann::type_error through the API (json::value() on a wrong type).
  const std::string good = baked_two_segments();
  ASSERT_TRUE(load_baked_path(good, "x").ok());
  const std::pair<std::string, std::string> cases[] = {
      {"\"flightpath_baked\":1", "\"flightpath_baked\":\"1\""},
      {"\"flightpath_baked\":1", "\"flightpath_baked\":[1]"},
      {"\"degree\":7", "\"degree\":\"seven\""},
      {"\"degree\":7", "\"degree\":null"},
      {"\"closed\":false", "\"closed\":\"no\""},
      {"\"closed\":false", "\"closed\":0"},
      {"\"length\":", "\"length\":{},\"x\":"},
      {"\"segments\":[", "\"segments\":[\"a\","},
      {"\"segments\":[\n[", "\"segments\":[\n[[1,\"b\",3],"},
      {"\"intervals\":[", "\"intervals\":[{},"},
      {"\"intervals\":[\n[", "\"intervals\":[\n[true,"},
  };
  for (const auto& [from, to] : cases) {
    const Result<ArcLengthMap> r = load_baked_path(replaced(good, from, to), "x");
    ASSERT_FALSE(r.ok()) << to;
    EXPECT_EQ(r.error().code, ErrorCode::kInvalidInput) << to;
    EXPECT_FALSE(r.error().where.empty()) << to;
  }
  for (const char* text : {"", "null", "[]", "\"baked\"", "{\"flightpath_baked\":true}",
                           "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]"})
    EXPECT_FALSE(load_baked_path(text, "x").ok()) << text;
  // Nesting a million deep is refused before parsing (its tree would overflow the stack when
  // destroyed).
  EXPECT_EQ(load_baked_path(std::string(1000000, '['), "x").error().where, "/");
}

TEST(BakedPath, TheMapsInvariantsAreChecked) {
  const std::string good = baked_two_segments();
  const auto loaded = load_baked_path(good, "x");
  ASSERT_TRUE(loaded.ok());
  const auto& iv = loaded.value().intervals();
  ASSERT_GE(iv.size(), 2u);
  // No intervals on a positive length: every distance would answer u = 0.
  const size_t open = good.find("\"intervals\":[");
  const std::string none = good.substr(0, open) + "\"intervals\":[]}\n";
  EXPECT_EQ(load_baked_path(none, "x").error().where, "/intervals");
  // The second interval moved away from where the first ends (a gap: disjoint intervals).
  std::string second = format_number(iv[1].s_start);
  std::string moved =
      replaced(good, "\n[" + second + ",", "\n[" + format_number(iv[1].s_start * 1.5) + ",");
  EXPECT_EQ(load_baked_path(moved, "x").error().where, "/intervals/1/0");
  // The first interval not at 0.
  EXPECT_EQ(load_baked_path(replaced(good, "\n[0,", "\n[0.125,"), "x").error().where,
            "/intervals/0/0");
  // The segments walked out of order: the first interval claims segment 1.
  const std::string first_prefix = "\n[0," + format_number(iv[0].inv_half_width) + ",0,";
  EXPECT_FALSE(
      load_baked_path(
          replaced(good, first_prefix, "\n[0," + format_number(iv[0].inv_half_width) + ",1,"), "x")
          .ok());
  // A length the intervals do not reach.
  const std::string length = "\"length\":" + format_number(loaded.value().length());
  EXPECT_EQ(load_baked_path(replaced(good, length, "\"length\":1e6"), "x").error().where,
            "/intervals/" + std::to_string(iv.size() - 1));
  // Segments that do not share end points.
  EXPECT_EQ(load_baked_path(replaced(good, "\n[[1,0,0],", "\n[[1,0,0.5],"), "x").error().where,
            "/segments/1/0");
}

TEST(BakedPath, MapsOfEveryShapeLoadBack) {
  // The checks accept every map the builder makes: closed loops, repeated keys (zero-length
  // segments have no intervals), high degrees, a point.
  std::mt19937_64 rng(72);
  std::vector<std::vector<BezierCurve>> shapes;
  for (int degree : {1, 3, 5, 12}) {
    std::vector<BezierCurve> curves;
    Vec3 start = Vec3::Zero();
    for (int i = 0; i < 4; ++i) {
      auto pts = test::random_points(rng, degree + 1, 3.0);
      pts.front() = start;
      if (i == 2) pts.assign(static_cast<size_t>(degree + 1), start);  // Zero length.
      start = pts.back();
      curves.emplace_back(pts);
    }
    shapes.push_back(curves);
  }
  shapes.push_back({BezierCurve({Vec3(1, 2, 3)})});
  for (const auto& curves : shapes) {
    auto path = std::make_shared<const Path>(curves, false);
    const std::string text = save_baked_path(build_arc_length_map(path).value());
    const Result<ArcLengthMap> r = load_baked_path(text, "x");
    ASSERT_TRUE(r.ok()) << r.error().to_string();
    EXPECT_EQ(save_baked_path(r.value()), text);
  }
  for (const auto& entry :
       std::filesystem::directory_iterator(test::source_path("tests/fuzz/baked"))) {
    const Result<ArcLengthMap> r = load_baked_path(test::read_file(entry.path().string()), "x");
    EXPECT_TRUE(r.ok()) << entry.path() << ": " << r.error().to_string();
  }
}

TEST(BakedPath, UnknownMembersAreErrorsNotDropped) {
  const std::string good = baked_two_segments();
  ASSERT_TRUE(load_baked_trajectory(good, "x").ok());
  // Version 1 defines six members; "keys" is version 2's.
  const auto extra =
      load_baked_trajectory(replaced(good, "\"degree\"", "\"keys\":[],\"degree\""), "x");
  ASSERT_FALSE(extra.ok());
  EXPECT_EQ(extra.error().where, "/keys");
  // A hostile name is escaped as a pointer token: ~ and / per RFC 6901, control bytes as \x.
  const auto odd =
      load_baked_trajectory(replaced(good, "\"degree\"", "\"a/b~\\n\":1,\"degree\""), "x");
  ASSERT_FALSE(odd.ok());
  EXPECT_EQ(odd.error().where, "/a~1b~0\\x0A");
  TrajectoryAsset asset;
  const std::string v2 = save_baked_trajectory(asset);
  ASSERT_TRUE(load_baked_trajectory(v2, "x").ok());
  const auto nested = load_baked_trajectory(
      replaced(v2, "\"mode\":\"parameter\"", "\"mode\":\"parameter\",\"fsp\":3"), "x");
  ASSERT_FALSE(nested.ok());
  EXPECT_EQ(nested.error().where, "/sampling/fsp");
}

TEST(BakedPath, IsRecognizedWhateverTheOrderOfItsMembers) {
  std::mt19937_64 rng(72);
  const auto pts = test::random_points(rng, 6, 5.0);
  std::vector<Keyframe> keys(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) keys[i].position = pts[i];
  auto path = std::make_shared<const Path>(build_path(keys, false, {}).value());
  const ArcLengthMap map = build_arc_length_map(path).value();
  const std::string text = save_baked_path(map);
  // nlohmann dumps members sorted by name: "closed" and "degree" come before "flightpath_baked".
  const std::string sorted = nlohmann::json::parse(text).dump(1);
  ASSERT_NE(sorted.find("\"closed\""), std::string::npos);
  ASSERT_LT(sorted.find("\"closed\""), sorted.find("\"flightpath_baked\""));
  EXPECT_TRUE(is_baked_document(text));
  EXPECT_TRUE(is_baked_document(sorted));
  const Result<ArcLengthMap> loaded = load_baked_path(sorted, "sorted.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error().to_string();
  for (int k = 0; k <= 100; ++k) {
    const double s = map.length() * k / 100;
    EXPECT_EQ(loaded.value().position_at_distance(s), map.position_at_distance(s));
  }
  // Only a top-level member name counts.
  EXPECT_FALSE(is_baked_document(R"({"keyframes": [], "note": "flightpath_baked"})"));
  EXPECT_FALSE(is_baked_document(R"({"a": {"flightpath_baked": 1}})"));
  EXPECT_FALSE(is_baked_document(R"(["flightpath_baked"])"));
  EXPECT_FALSE(is_baked_document(R"({"x\"flightpath_baked": 1})"));
  EXPECT_FALSE(is_baked_document(R"({"a": "unterminated)"));
  EXPECT_FALSE(is_baked_document(R"({} {"flightpath_baked": 1})"));
  EXPECT_TRUE(is_baked_document(R"( {"a": [1, {"b": "}"}], "flightpath_baked": 2})"));
}

TEST(BakedPath, ADuplicateMemberIsAnErrorNotTheLastOneKept) {
  const std::string good = baked_two_segments();
  // A second "length" after the first: nlohmann alone would keep 99 and load a wrong map.
  const auto twice =
      load_baked_trajectory(replaced(good, "\"degree\"", "\"length\":99,\"degree\""), "x");
  ASSERT_FALSE(twice.ok());
  EXPECT_EQ(twice.error().code, ErrorCode::kInvalidInput);
  EXPECT_EQ(twice.error().where, "/length");
  EXPECT_NE(twice.error().message.find("duplicate"), std::string::npos) << twice.error().message;
  const auto broken = load_baked_trajectory(good.substr(0, good.size() / 2), "baked.json");
  ASSERT_FALSE(broken.ok());
  EXPECT_EQ(broken.error().code, ErrorCode::kSyntax);
  EXPECT_EQ(broken.error().where.rfind("baked.json:", 0), 0u) << broken.error().where;
}

}  // namespace
}  // namespace flightpath

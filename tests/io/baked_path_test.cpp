// Baked paths round-trip bit-exactly and evaluate identically.
#include "flightpath/io/baked_path.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "flightpath/build/arc_length_build.hpp"
#include "flightpath/build/tangents.hpp"
#include "test_util.hpp"

namespace flightpath {
namespace {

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

TEST(BakedPath, BadDocumentsNameTheirPlace) {
  EXPECT_EQ(load_baked_path("{", "x").error().code, ErrorCode::kSyntax);
  EXPECT_EQ(load_baked_path("{\"flightpath_baked\": 2}", "x").error().where, "/flightpath_baked");
  const std::string bad_interval =
      R"({"flightpath_baked":1,"degree":7,"closed":false,"length":1,"segments":[[[0,0,0],[1,0,0]]],
          "intervals":[[0,2,5,0,1,0,0,0,0,0,0]]})";
  EXPECT_EQ(load_baked_path(bad_interval, "x").error().where, "/intervals/0/2");
}

}  // namespace
}  // namespace flightpath

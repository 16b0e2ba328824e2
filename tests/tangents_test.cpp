// Tangent strategies: interpolation, continuity, hand-computed handles, degenerate keys.
#include "flightpath/tangents.hpp"

#include <gtest/gtest.h>

#include "test_util.hpp"

namespace flightpath {
namespace {

std::vector<Keyframe> keys_of(const std::vector<Vec3>& p) {
  std::vector<Keyframe> k(p.size());
  for (size_t i = 0; i < p.size(); ++i) k[i].position = p[i];
  return k;
}

Path build(const std::vector<Vec3>& p, TangentStrategy s, bool closed = false) {
  TangentOptions o;
  o.strategy = s;
  Result<Path> r = build_path(keys_of(p), closed, o);
  EXPECT_TRUE(r.ok());
  return r.value();
}

TEST(Tangents, EveryStrategyInterpolatesTheKeys) {
  std::mt19937_64 rng(41);
  for (TangentStrategy s : all_strategies()) {
    for (bool closed : {false, true}) {
      const auto p = test::random_points(rng, 7, 10.0);
      const Path path = build(p, s, closed);
      EXPECT_EQ(path.segment_count(), closed ? 7 : 6);
      for (size_t i = 0; i < p.size(); ++i)
        EXPECT_LT((path.position(static_cast<double>(i)) - p[i]).norm(), 1e-12 * 10)
            << strategy_name(s);
      if (closed) {
        EXPECT_LT((path.position(path.u_max()) - p[0]).norm(), 1e-12 * 10);
      }
    }
  }
}

TEST(Tangents, NaiveWithScaleOneIsUniformCatmullRom) {
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(1, 2, 0), Vec3(3, 3, 1), Vec3(4, 0, 0)};
  const Path path = build(p, TangentStrategy::kNaive);
  // Interior handle at key 1: p1 + (p2 - p0)/6.
  EXPECT_LT((path.segment(1).control_points()[1] - (p[1] + (p[2] - p[0]) / 6.0)).norm(), 1e-15);
  EXPECT_LT((path.segment(0).control_points()[2] - (p[1] - (p[2] - p[0]) / 6.0)).norm(), 1e-15);
}

}  // namespace
}  // namespace flightpath

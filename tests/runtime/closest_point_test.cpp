// Closest point against dense brute force, equidistant queries and ends.
#include "flightpath/runtime/closest_point.hpp"

#include <gtest/gtest.h>

#include "flightpath/build/tangents.hpp"
#include "test_util.hpp"

namespace flightpath {
namespace {

// Dense brute force: the nearest of 4000 samples per segment, then golden-section refinement
// around it (an independent method: no hulls, no Newton).
ClosestPoint brute_force(const Path& path, const Vec3& q) {
  const int per = 4000;
  double best_u = 0.0, best = 1e300;
  for (int k = 0; k <= per * path.segment_count(); ++k) {
    const double u = static_cast<double>(k) / per;
    const double d = (path.position(u) - q).norm();
    if (d < best) best = d, best_u = u;
  }
  double a = std::max(0.0, best_u - 1.0 / per), b = std::min(path.u_max(), best_u + 1.0 / per);
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 100; ++it) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if ((path.position(c) - q).norm() < (path.position(d) - q).norm())
      b = d;
    else
      a = c;
  }
  const double u = 0.5 * (a + b);
  return {u, (path.position(u) - q).norm(), path.position(u)};
}

TEST(ClosestPoint, MatchesBruteForceOnRandomPathsAndQueries) {
  std::mt19937_64 rng(61);
  for (int trial = 0; trial < 12; ++trial) {
    const auto pts = test::random_points(rng, 6, 3.0);
    std::vector<Keyframe> keys(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) keys[i].position = pts[i];
    TangentOptions o;
    o.strategy = all_strategies()[static_cast<size_t>(trial) % all_strategies().size()];
    const Path path = build_path(keys, trial % 3 == 0, o).value();
    for (const Vec3& q : test::random_points(rng, 10, 5.0)) {
      const ClosestPoint got = closest_point(path, q);
      const ClosestPoint ref = brute_force(path, q);
      EXPECT_NEAR(got.distance, ref.distance, 1e-9 * (1 + ref.distance));
      EXPECT_LE(got.distance, ref.distance + 1e-12);
      EXPECT_LT((got.position - path.position(got.u)).norm(), 1e-12);
      EXPECT_NEAR((got.position - q).norm(), got.distance, 1e-12);
    }
  }
}

TEST(ClosestPoint, EquidistantFromTwoPartsOfThePath) {
  // A U: down the left side, across the bottom, up the right; the query on the axis of symmetry
  // above the bottom is equidistant from both arms.
  const Path u_shape({BezierCurve({Vec3(-1, 3, 0), Vec3(-1, 0, 0)}),
                      BezierCurve({Vec3(-1, 0, 0), Vec3(1, 0, 0)}),
                      BezierCurve({Vec3(1, 0, 0), Vec3(1, 3, 0)})});
  const ClosestPoint c = closest_point(u_shape, Vec3(0, 2.5, 0));
  EXPECT_NEAR(c.distance, 1.0, 1e-12);  // Both arms at x = ±1 are 1 away; the bottom 2.5.
  EXPECT_NEAR(std::abs(c.position.x()), 1.0, 1e-12);
  EXPECT_NEAR(c.position.y(), 2.5, 1e-9);
}

TEST(ClosestPoint, DoesNotSnapToTheEndsWrongly) {
  // A path whose ends are near the query but whose middle passes nearer.
  const Path arch({BezierCurve({Vec3(-2, 0, 0), Vec3(-1, 4, 0), Vec3(1, 4, 0), Vec3(2, 0, 0)})});
  const Vec3 q(0, 2.5, 0);  // The arch's top is at y = 3.
  const ClosestPoint c = closest_point(arch, q);
  EXPECT_NEAR(c.u, 0.5, 1e-9);
  EXPECT_NEAR(c.distance, 0.5, 1e-12);
  // A query beyond an end snaps to that end, exactly.
  const ClosestPoint end = closest_point(arch, Vec3(5, -1, 0));
  EXPECT_EQ(end.u, 1.0);
}

TEST(ClosestPoint, HighDegreeSegment) {
  std::mt19937_64 rng(62);
  const Path path({BezierCurve(test::random_points(rng, 13, 2.0))});
  for (const Vec3& q : test::random_points(rng, 10, 3.0))
    EXPECT_NEAR(closest_point(path, q).distance, brute_force(path, q).distance, 1e-9);
}

}  // namespace
}  // namespace flightpath

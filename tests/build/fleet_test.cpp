// Tests for build/fleet.hpp: the fleet's build bounded over all its paths, before any is built.
#include "flightpath/build/fleet.hpp"

#include <gtest/gtest.h>

#include <string>

namespace flightpath {
namespace {

// A timed path of `segments` segments of degree `degree` along x, at height `id`.
FleetPathSpec high_degree_path(int id, int segments, int degree) {
  FleetPathSpec p;
  p.id = "p" + std::to_string(id);
  p.document.kind = DocumentKind::kSegments;
  p.document.timed = true;
  p.document.timing.duration = 10.0;
  for (int k = 0; k < segments; ++k) {
    std::vector<Vec3> points;
    for (int i = 0; i <= degree; ++i)
      points.emplace_back(static_cast<double>(k * degree + i), 0.0, static_cast<double>(id));
    p.document.segments.push_back(points);
  }
  return p;
}

TEST(Fleet, ItsBuildWorkIsBoundedOverAllItsPathsBeforeAnyIsBuilt) {
  // The cost model's 8192·(d+1)² a segment: a degree-15 segment is 8192·256 = 2 097 152 units.
  const long long segment = kBuildWorkPerDegree2 * 16 * 16;
  FleetSpec spec;
  for (int i = 0; i < 4; ++i) spec.paths.push_back(high_degree_path(i, 2, 15));
  WorkLimits limits;
  limits.max_work = 5 * segment;  // Two paths and a half.
  std::size_t failed = 99;
  const Result<Fleet> refused = build_fleet(spec, 1, &failed, limits);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, ErrorCode::kLimitExceeded);
  EXPECT_EQ(failed, 2u);  // 6 segments' work passes 5 at the third path.
  EXPECT_NE(refused.error().message.find("more than " + std::to_string(5 * segment)),
            std::string::npos)
      << refused.error().to_string();
  EXPECT_EQ(document_build_work(spec.paths[0].document), 2 * segment);

  limits.max_work = 8 * segment;  // Exactly the fleet's work: built.
  const Result<Fleet> built = build_fleet(spec, 2, &failed, limits);
  ASSERT_TRUE(built) << built.error().to_string();
  EXPECT_EQ(built.value().plans.size(), 4u);
  EXPECT_EQ(failed, 4u);
}

TEST(Fleet, CubicPathsAskForNoBuildWork) {
  // Keyframe paths are cubic: the sample limit alone bounds them, so no work limit refuses them.
  FleetSpec spec;
  for (int i = 0; i < 3; ++i) {
    FleetPathSpec p;
    p.id = "k" + std::to_string(i);
    Keyframe a, b;
    a.position = Vec3(0, 0, i), b.position = Vec3(10, 0, i);
    p.document.keyframes = {a, b};
    p.document.timed = true;
    p.document.timing.speed = 2.0;
    spec.paths.push_back(p);
  }
  WorkLimits limits;
  limits.max_work = 0;
  EXPECT_TRUE(build_fleet(spec, 1, nullptr, limits));
}

}  // namespace
}  // namespace flightpath

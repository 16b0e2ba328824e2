// CameraTrack's own pieces against closed forms: the monotone channel (knots hit, no overshoot,
// Steffen's slopes), the field of view of a focal length, the least rotation that carries the
// up, the level up and its weight, and a hand-made track's queries.
#include "flightpath/runtime/camera_track.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flightpath/runtime/trajectory.hpp"

namespace flightpath {
namespace {

TEST(CameraChannel, HitsItsKnotsAndNeverOvershoots) {
  const CameraChannel c = CameraChannel::monotone({0, 1, 2, 4, 5}, {10, 20, 20, 50, 40});
  const double xs[] = {0, 1, 2, 4, 5}, vs[] = {10, 20, 20, 50, 40};
  for (int k = 0; k < 5; ++k) EXPECT_EQ(c.at(xs[k]), vs[k]);
  EXPECT_EQ(c.at(-1), 10.0);
  EXPECT_EQ(c.at(7), 40.0);
  EXPECT_EQ(c.at(std::nan("")), 10.0);
  for (int k = 0; k <= 5000; ++k) {
    const double x = 5.0 * k / 5000;
    const double v = c.at(x);
    // Within each interval the value stays between its two knot values.
    int i = 0;
    while (i < 3 && xs[i + 1] <= x) ++i;
    EXPECT_GE(v, std::min(vs[i], vs[i + 1]) - 1e-12) << x;
    EXPECT_LE(v, std::max(vs[i], vs[i + 1]) + 1e-12) << x;
  }
  // A flat interval is flat; an extremum knot has zero slope.
  EXPECT_EQ(c.at(1.5), 20.0);
  EXPECT_EQ(c.slope[3], 0.0);
  // Steffen's slope at x = 1 of (0, 10), (1, 20), (2, 20) is 0 (the secants change sign to 0).
  EXPECT_EQ(c.slope[1], 0.0);
  // And on monotone data it is 2·min(|d0|, |d1|, |p|/2) with p the weighted secant (Steffen
  // 1990, eq. 11: (sign d0 + sign d1)·min(...)).
  const CameraChannel m = CameraChannel::monotone({0, 1, 3}, {0, 1, 5});
  EXPECT_DOUBLE_EQ(m.slope[1], 2 * std::min({1.0, 2.0, 0.5 * (1.0 * 2 + 2.0 * 1) / 3}));
}

TEST(CameraTrack, FieldOfViewOfAFocalLength) {
  // A 24 mm tall sensor: 12 mm is a right angle, 24 mm is 2·atan(1/2).
  EXPECT_NEAR(CameraTrack::fov_of_focal_length(12, 24), 90.0, 1e-12);
  EXPECT_NEAR(CameraTrack::fov_of_focal_length(24, 24), 2 * std::atan(0.5) * 180 / M_PI, 1e-12);
  EXPECT_NEAR(CameraTrack::fov_of_focal_length(35, 36), 2 * std::atan(18.0 / 35) * 180 / M_PI,
              1e-12);
}

TEST(CameraTrack, CarryIsTheLeastRotationAndKeepsVectorsUnitAndPerpendicular) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  for (int i = 0; i < 200; ++i) {
    const Vec3 a = Vec3(g(rng), g(rng), g(rng)).normalized(),
               b = Vec3(g(rng), g(rng), g(rng)).normalized();
    Vec3 v = Vec3(g(rng), g(rng), g(rng));
    v = (v - v.dot(a) * a).normalized();
    const Vec3 r = CameraTrack::carry(v, a, b);
    // The reference: Eigen's rotation taking a to b (the least one, about a × b).
    const Vec3 want = Eigen::Quaterniond::FromTwoVectors(a, b) * v;
    EXPECT_LT((r - want).norm(), 1e-12) << i;
    EXPECT_NEAR(r.norm(), 1.0, 1e-14);
    EXPECT_LT(std::abs(r.dot(b)), 1e-14);
  }
  // Opposite directions: the half turn about v keeps v.
  EXPECT_EQ(CameraTrack::carry(Vec3::UnitY(), Vec3::UnitX(), -Vec3::UnitX()), Vec3::UnitY());
}

TEST(CameraTrack, LevelUpAndItsWeight) {
  const Vec3 up = Vec3::UnitZ();
  const Vec3 d = Vec3(1, 0, -1).normalized();
  EXPECT_LT((CameraTrack::level_up(d, up) - Vec3(1, 0, 1).normalized()).norm(), 1e-15);
  EXPECT_EQ(CameraTrack::level_weight(d, up), 1.0);
  EXPECT_EQ(CameraTrack::level_up(-up, up), Vec3::Zero());
  EXPECT_EQ(CameraTrack::level_weight(-up, up), 0.0);
  const Vec3 near = Vec3(0.025, 0, -1).normalized();  // |up − (up·d)d| ≈ 0.025: half way.
  EXPECT_NEAR(CameraTrack::level_weight(near, up), (std::sin(std::atan(0.025)) - 1e-6) / 0.05,
              1e-12);
}

TEST(CameraTrack, AHandMadeTrackAimsAtItsPointWithItsRollAndHoldsWhereTheAimMeetsTheCamera) {
  CameraTrack::Parts p;
  p.aim = CameraTrack::Aim::kPoint;
  p.point = Vec3(0, 10, 0);
  p.near_radius = 1e-9;
  p.roll = CameraChannel::monotone({0, 1}, {0, M_PI / 2});
  // Two nodes of a camera at the origin looking along +Y (toward the point).
  const Vec3 d = Vec3::UnitY();
  p.nodes.push_back(CameraTrack::first_node(0, d, p.world_up, 0));
  p.nodes.push_back(CameraTrack::next_node(p.nodes[0], 1, d, p.world_up, M_PI / 2));
  CameraTrack::Hold h;
  h.x0 = 2, h.x1 = 3, h.d0 = Vec3::UnitX(), h.d1 = Vec3::UnitY();
  p.holds.push_back(h);
  const CameraTrack track(p);
  EXPECT_EQ(track.aim_point(0.3, 0.0, Vec3::Zero()), p.point);
  // No roll at 0: up is +Z; a quarter turn at 1: up is turned about the view axis.
  const Eigen::Quaterniond q0 = track.orientation(0, track.direction(0, Vec3::Zero(), p.point));
  EXPECT_LT((q0 * Vec3(0, 0, -1) - d).norm(), 1e-15);
  EXPECT_LT((q0 * Vec3(0, 1, 0) - Vec3::UnitZ()).norm(), 1e-15);
  const Eigen::Quaterniond q1 = track.orientation(1, d);
  EXPECT_LT((q1 * Vec3(0, 1, 0) - std::cos(M_PI / 2) * Vec3::UnitZ() -
             std::sin(M_PI / 2) * d.cross(Vec3::UnitZ()))
                .norm(),
            1e-15);
  // In the hold the direction turns on the great circle from d0 to d1.
  const Vec3 mid = track.direction(2.5, Vec3::Zero(), p.point);
  EXPECT_LT((mid - Vec3(1, 1, 0).normalized()).norm(), 1e-15);
  // The aim point at the camera, outside any hold: the node's direction, never NaN.
  EXPECT_EQ(track.direction(0.5, p.point, p.point), d);
}

}  // namespace
}  // namespace flightpath

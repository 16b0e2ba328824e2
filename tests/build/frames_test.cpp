// Frames: RMF against dense parallel transport on a helix, no flips on a helix, a vertical
// climb and an inflection, the closed loop's seam, unit and sign-continuous quaternions.
#include "flightpath/build/frames.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "flightpath/build/arc_length_build.hpp"

namespace flightpath {
namespace {

// A helix of radius 2 and pitch 1 per turn, 3 turns, as cubic arcs (8 per turn).
std::shared_ptr<const Path> helix() {
  std::vector<BezierCurve> segs;
  const int per_turn = 8, turns = 3;
  const double r = 2.0, c = 1.0 / (2 * M_PI), da = 2 * M_PI / per_turn;
  const auto p = [&](double a) { return Vec3(r * std::cos(a), r * std::sin(a), c * a); };
  const auto d = [&](double a) { return Vec3(-r * std::sin(a), r * std::cos(a), c); };
  for (int i = 0; i < per_turn * turns; ++i) {
    const double a0 = i * da, a1 = (i + 1) * da;
    segs.emplace_back(
        std::vector<Vec3>{p(a0), p(a0) + d(a0) * da / 3, p(a1) - d(a1) * da / 3, p(a1)});
  }
  return std::make_shared<const Path>(std::move(segs));
}

Vec3 up_of(const Eigen::Quaterniond& q) { return q * Vec3::UnitY(); }
Vec3 forward_of(const Eigen::Quaterniond& q) { return q * -Vec3::UnitZ(); }

std::vector<Eigen::Quaterniond> frames(const ArcLengthMap& map, int n, FrameOptions::Mode mode,
                                       const std::vector<double>& speed = {}) {
  std::vector<double> s(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) s[k] = map.length() * k / (n - 1);
  FrameOptions o;
  o.mode = mode;
  return compute_orientations(map, s, speed, {}, {}, o).value();
}

void expect_unit_continuous_and_aligned(const ArcLengthMap& map,
                                        const std::vector<Eigen::Quaterniond>& q,
                                        double max_step_angle) {
  for (size_t k = 0; k < q.size(); ++k) {
    EXPECT_NEAR(q[k].norm(), 1.0, 1e-12);
    const double s = map.length() * k / (q.size() - 1);
    EXPECT_GT(forward_of(q[k]).dot(map.tangent_at_distance(s)), 1 - 1e-9);  // -Z along travel.
    if (k > 0) {
      EXPECT_GE(q[k].coeffs().dot(q[k - 1].coeffs()), 0.0);            // No sign jumps.
      EXPECT_LT(q[k].angularDistance(q[k - 1]), max_step_angle) << k;  // No flips.
    }
  }
}

TEST(Frames, RmfMatchesDenseParallelTransportOnAHelix) {
  const ArcLengthMap map = build_arc_length_map(helix()).value();
  const auto q = frames(map, 200, FrameOptions::Mode::kRmf);
  // Reference: transport the up vector by the minimal rotation between tangents at 398000
  // steps (Bishop's rotation method), landing exactly on every 2000th step at a sample.
  const int n = 199 * 2000;
  Vec3 t_prev = map.tangent_at_distance(0.0);
  Vec3 r = up_of(q[0]);
  double worst = 0.0;
  size_t next = 1;
  for (int k = 1; k <= n; ++k) {
    const double s = map.length() * k / n;
    const Vec3 t = map.tangent_at_distance(s);
    r = Eigen::Quaterniond::FromTwoVectors(t_prev, t) * r;
    t_prev = t;
    if (k % 2000 == 0) {
      const Vec3 got = up_of(q[next]);
      worst = std::max(worst, std::acos(std::clamp(got.dot(r.normalized()), -1.0, 1.0)));
      ++next;
    }
  }
  EXPECT_LT(worst, 1e-6);
  expect_unit_continuous_and_aligned(map, q, 0.2);
}

// Every flip-free mode on one path: unit, sign-continuous, aligned, no step above max_step.
void expect_no_flips(std::shared_ptr<const Path> path, int samples, double max_step) {
  const ArcLengthMap map = build_arc_length_map(std::move(path)).value();
  for (auto mode : {FrameOptions::Mode::kRmf, FrameOptions::Mode::kFrenet, FrameOptions::Mode::kUp})
    expect_unit_continuous_and_aligned(map, frames(map, samples, mode), max_step);
}

TEST(Frames, NoFlipsOnHelixVerticalClimbAndInflection) {
  expect_no_flips(helix(), 400, 0.2);
  // Level flight, a vertical climb straight up, then level again.
  expect_no_flips(
      std::make_shared<const Path>(std::vector<BezierCurve>{
          BezierCurve({Vec3(0, 0, 0), Vec3(3, 0, 0), Vec3(4, 0, 0), Vec3(4, 0, 1)}),
          BezierCurve({Vec3(4, 0, 1), Vec3(4, 0, 4), Vec3(4, 0, 6), Vec3(4, 0, 9)}),
          BezierCurve({Vec3(4, 0, 9), Vec3(4, 0, 10), Vec3(5, 0, 10), Vec3(8, 0, 10)})}),
      600, 0.1);
  // An S: curvature changes sign (inflection) and passes a straight stretch.
  expect_no_flips(std::make_shared<const Path>(std::vector<BezierCurve>{
                      BezierCurve({Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 2, 0), Vec3(4, 2, 0)}),
                      BezierCurve({Vec3(4, 2, 0), Vec3(5, 2, 0), Vec3(6, 2, 0), Vec3(7, 2, 0)}),
                      BezierCurve({Vec3(7, 2, 0), Vec3(9, 2, 0), Vec3(9, 0, 0), Vec3(11, 0, 0)})}),
                  600, 0.1);
}

TEST(Frames, UpModeStaysLevelAndBankLeansIntoTurns) {
  // A flat circle: up mode keeps +Y on world up; bank leans towards the centre.
  std::vector<BezierCurve> arcs;
  const double r = 10, k = 4.0 / 3.0 * std::tan(M_PI / 8) * r;
  for (int i = 0; i < 4; ++i) {
    const double a0 = i * M_PI / 2, a1 = (i + 1) * M_PI / 2;
    const Vec3 p0(r * std::cos(a0), r * std::sin(a0), 0), p3(r * std::cos(a1), r * std::sin(a1), 0);
    const Vec3 t0(-std::sin(a0), std::cos(a0), 0), t1(-std::sin(a1), std::cos(a1), 0);
    arcs.emplace_back(std::vector<Vec3>{p0, p0 + k * t0, p3 - k * t1, p3});
  }
  const ArcLengthMap map =
      build_arc_length_map(std::make_shared<const Path>(std::move(arcs), true)).value();
  const auto level = frames(map, 100, FrameOptions::Mode::kUp);
  for (const auto& q : level) EXPECT_GT(up_of(q).z(), 1 - 1e-9);
  const double v = 10.0;  // v²/r = 10 = g·tan(φ) with g = 9.81: φ ≈ 45.5°, capped at 45°.
  const auto banked = frames(map, 100, FrameOptions::Mode::kBank, std::vector<double>(100, v));
  for (size_t i = 0; i < banked.size(); ++i) {
    const Vec3 up = up_of(banked[i]);
    const double s = map.length() * i / 99;
    const Vec3 x = map.position_at_distance(s);
    const Vec3 to_centre = Vec3(-x.x(), -x.y(), 0).normalized();
    EXPECT_NEAR(std::acos(std::clamp(up.z(), -1.0, 1.0)) * 180 / M_PI, 45.0, 0.5);
    EXPECT_GT(up.dot(to_centre), 0.5);  // Leans in.
  }
  EXPECT_FALSE(compute_orientations(map, {0.0}, {}, {}, {},
                                    [] {
                                      FrameOptions o;
                                      o.mode = FrameOptions::Mode::kBank;
                                      return o;
                                    }())
                   .ok());
}

TEST(Frames, ClosedLoopRmfClosesAtTheSeam) {
  // A closed, non-planar loop: plain RMF comes back twisted; the twist is spread along s.
  std::vector<BezierCurve> segs;
  const int n = 6;
  const auto p = [](double a) {
    return Vec3(5 * std::cos(a), 5 * std::sin(a), 2 * std::sin(2 * a));
  };
  const auto d = [](double a) {
    return Vec3(-5 * std::sin(a), 5 * std::cos(a), 4 * std::cos(2 * a));
  };
  for (int i = 0; i < n; ++i) {
    const double a0 = 2 * M_PI * i / n, a1 = 2 * M_PI * (i + 1) / n, h = a1 - a0;
    segs.emplace_back(
        std::vector<Vec3>{p(a0), p(a0) + d(a0) * h / 3, p(a1) - d(a1) * h / 3, p(a1)});
  }
  const ArcLengthMap map =
      build_arc_length_map(std::make_shared<const Path>(std::move(segs), true)).value();
  const auto q = frames(map, 500, FrameOptions::Mode::kRmf);
  EXPECT_LT(q.front().angularDistance(q.back()), 1e-6);
  expect_unit_continuous_and_aligned(map, q, 0.1);
}

TEST(Frames, KeyRollTurnsTheFrameAboutTheTangent) {
  const auto line = std::make_shared<const Path>(std::vector<BezierCurve>{
      BezierCurve({Vec3(0, 0, 0), Vec3(1, 0, 0)}), BezierCurve({Vec3(1, 0, 0), Vec3(2, 0, 0)})});
  const ArcLengthMap map = build_arc_length_map(line).value();
  FrameOptions o;
  o.mode = FrameOptions::Mode::kUp;
  const auto q =
      compute_orientations(map, {0.0, 1.0, 1.5, 2.0}, {}, {0.0, 1.0, 2.0}, {0.0, 90.0, 0.0}, o)
          .value();
  EXPECT_NEAR(up_of(q[0]).z(), 1.0, 1e-12);
  // Travel +X, roll +90° about the tangent: up turns from +Z towards +X × ... = -Y... right.
  const Vec3 rolled = up_of(q[1]);
  EXPECT_NEAR(std::abs(rolled.y()), 1.0, 1e-12);
  EXPECT_NEAR(up_of(q[3]).z(), 1.0, 1e-12);
  EXPECT_GT(up_of(q[2]).z(), 0.0);  // Between: partly rolled, smoothly.
  EXPECT_LT(up_of(q[2]).z(), 1.0);
}

}  // namespace
}  // namespace flightpath

// ReferencePath geometry against hand-worked values on a straight, an arc and a lane change.
#include "teleop/path.h"

#include <gtest/gtest.h>

#include <cmath>

namespace teleopsim::teleop {
namespace {

std::vector<Eigen::Vector2d> Arc(double r, double from, double to, int n) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i <= n; ++i) {
    const double a = from + (to - from) * i / n;
    pts.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return pts;
}

TEST(ReferencePath, StraightLengthHeadingAndSignedLateral) {
  // Straight from (0,0) to (100,0): length 100, heading 0, curvature 0.
  const auto path = ReferencePath::FromPolyline({{0, 0}, {100, 0}}, 0.5);
  EXPECT_NEAR(path.Length(), 100.0, 1e-9);
  // A point 2 m to the left (north) at x = 30: s = 30, lateral = +2.
  const auto left = path.Project({30, 2});
  EXPECT_NEAR(left.s, 30.0, 1e-9);
  EXPECT_NEAR(left.lateral, 2.0, 1e-9);
  EXPECT_NEAR(left.heading, 0.0, 1e-12);
  // Right of travel is negative.
  EXPECT_NEAR(path.Project({70, -1.5}).lateral, -1.5, 1e-9);
  const auto q = path.At(42.25);
  EXPECT_NEAR(q.x, 42.25, 1e-9);
  EXPECT_NEAR(q.curvature, 0.0, 1e-12);
}

TEST(ReferencePath, ArcCurvatureAndLength) {
  // Quarter circle of radius 20 m counter-clockwise: length pi/2 * 20 = 31.416 m, curvature
  // +1/20 = 0.05 1/m (left turn positive). Chords of 0.25 m shorten the length by
  // ~L * (c^2 / 24 R^2) < 1e-5 m; a 200-gon input adds ~3e-4 m: tolerance 1e-3 m.
  const auto path = ReferencePath::FromPolyline(Arc(20.0, -M_PI / 2, 0.0, 200), 0.25);
  EXPECT_NEAR(path.Length(), M_PI / 2 * 20.0, 1e-3);
  const auto mid = path.At(path.Length() / 2);
  EXPECT_NEAR(mid.curvature, 0.05, 1e-3);
  // Heading at the start (point (0,-20)) is east (0 rad), at the end (20,0) north (pi/2).
  EXPECT_NEAR(path.At(0.0).heading, 0.0, 2e-3);
  EXPECT_NEAR(path.At(path.Length()).heading, M_PI / 2, 2e-3);
  // The arc's centre lies 20 m to the left of any point: a point at radius 19 m is 1 m left.
  const auto p = path.Project({19.0 * std::cos(-M_PI / 4), 19.0 * std::sin(-M_PI / 4)});
  EXPECT_NEAR(p.lateral, 1.0, 1e-3);
  // Projecting a point 1 m inside the arc onto chords shifts s by up to
  // lateral * chord / (2 R): (0.25 m resampled + 0.157 m input chords) / 40 = 10 mm.
  EXPECT_NEAR(p.s, M_PI / 4 * 20.0, 1e-2);
}

TEST(ReferencePath, LateralOffsetMakesALaneChange) {
  // Shift a 100 m straight by a smooth 3.5 m step between s = 40 and 60 (cosine ramp).
  const auto base = ReferencePath::FromPolyline({{0, 0}, {100, 0}}, 0.25);
  const auto dlc = base.WithLateralOffset([](double s) {
    if (s < 40) return 0.0;
    if (s > 60) return 3.5;
    return 3.5 * 0.5 * (1 - std::cos(M_PI * (s - 40) / 20));
  });
  EXPECT_NEAR(dlc.At(10).y, 0.0, 1e-9);
  EXPECT_NEAR(dlc.Project({90, 3.5}).lateral, 0.0, 1e-6);
  // The base centre line lies 3.5 m to the right of the shifted reference after the change.
  EXPECT_NEAR(dlc.Project({90, 0}).lateral, -3.5, 1e-6);
  // Peak slope of the ramp: 3.5 * pi / 40 = 0.2749 -> heading atan(0.2749) = 0.2684 rad at s ~ 50.
  double max_heading = 0;
  for (const auto& q : dlc.Samples()) max_heading = std::max(max_heading, q.heading);
  EXPECT_NEAR(max_heading, std::atan(3.5 * M_PI / 40), 2e-3);
  // The arc length grows by the integral of sqrt(1 + y'^2) - 1 ~ 0.36 m; must exceed 100.
  EXPECT_GT(dlc.Length(), 100.2);
  EXPECT_LT(dlc.Length(), 100.6);
}

TEST(ReferencePath, HintKeepsProjectionLocalOnAHairpin) {
  // A hairpin: east 50 m, U-turn of radius 5, back west 50 m. The point (25, 4) is 4 m from
  // the outbound leg and 6 m from the return leg; with a hint on the return leg (s ~ 90) the
  // projection must stay on the return leg.
  std::vector<Eigen::Vector2d> pts{{0, 0}, {50, 0}};
  for (int i = 1; i < 50; ++i) {
    const double a = -M_PI / 2 + M_PI * i / 50;
    pts.emplace_back(50 + 5 * std::cos(a), 5 + 5 * std::sin(a));
  }
  pts.emplace_back(50, 10);
  pts.emplace_back(0, 10);
  const auto path = ReferencePath::FromPolyline(pts, 0.25);
  EXPECT_NEAR(path.Project({25, 4}).lateral, 4.0, 1e-3);  // global: outbound leg, left of travel
  const double s_return = 50 + M_PI * 5 + 25;             // x = 25 on the return leg
  const auto local = path.Project({25, 4}, s_return, 20.0);
  EXPECT_NEAR(local.s, s_return, 0.05);
  EXPECT_NEAR(local.lateral, 6.0, 1e-3);  // travelling west, the point is south: left is south
}

TEST(ReferencePath, SmoothingRemovesAKinkButKeepsEnds) {
  // A 90 degree corner (kink) smoothed over 6 m: curvature bounded by ~pi/2 / 6 m * 1.5.
  const auto path = ReferencePath::FromPolyline({{0, 0}, {50, 0}, {50, 50}}, 0.25, 6.0);
  double kmax = 0;
  for (const auto& q : path.Samples()) kmax = std::max(kmax, std::abs(q.curvature));
  EXPECT_LT(kmax, 0.5);
  EXPECT_GT(kmax, 0.2);  // a 90 deg turn over ~6 m needs ~0.26 1/m at least
  EXPECT_NEAR(path.Samples().front().x, 0.0, 1e-9);
  EXPECT_NEAR(path.Samples().back().y, 50.0, 1e-9);
}

}  // namespace
}  // namespace teleopsim::teleop

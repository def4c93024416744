#include "src/sumo/footprint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace teleopsim::sumo {
namespace {

constexpr double kPi = std::numbers::pi;

OrientedBox Box(double x, double y, double yaw, double l, double w) { return {{x, y}, yaw, l, w}; }

TEST(FootprintTest, CornersOfAnEgoFromItsCg) {
  // CG at the origin heading north, length 3.9, width 1.7, CG 2.3 m behind the front:
  // centre 2.3 - 1.95 = 0.35 m ahead of the CG -> (0, 0.35); front-left corner
  // (-0.85, 0.35 + 1.95) = (-0.85, 2.3).
  const OrientedBox b = FootprintFromPose({0, 0, kPi / 2}, 3.9, 1.7, 2.3);
  EXPECT_NEAR(b.centre.x(), 0.0, 1e-12);
  EXPECT_NEAR(b.centre.y(), 0.35, 1e-12);
  const auto c = b.Corners();
  EXPECT_NEAR(c[0].x(), -0.85, 1e-12);
  EXPECT_NEAR(c[0].y(), 2.3, 1e-12);
  EXPECT_NEAR(c[2].x(), 0.85, 1e-12);  // rear-right
  EXPECT_NEAR(c[2].y(), -1.6, 1e-12);  // 0.35 - 1.95
}

TEST(FootprintTest, AxisAlignedGapAndOverlap) {
  // Two 4 x 2 boxes side by side along x: they touch when the centres are 4 m apart.
  const OrientedBox a = Box(0, 0, 0, 4, 2);
  EXPECT_TRUE(Overlap(a, Box(3.9, 0, 0, 4, 2)));   // 0.1 m overlap
  EXPECT_FALSE(Overlap(a, Box(4.1, 0, 0, 4, 2)));  // 0.1 m gap
  EXPECT_TRUE(Overlap(a, Box(0, 1.95, 0, 4, 2)));  // lateral: touch at 2 m
  EXPECT_FALSE(Overlap(a, Box(0, 2.05, 0, 4, 2)));
}

TEST(FootprintTest, RotatedSquareAgainstBox) {
  // A 2 x 2 square rotated 45 deg reaches sqrt(2) = 1.41421 m from its centre along x; the
  // 4 x 2 box ends at x = 2: overlap iff the square's centre x < 3.41421.
  const OrientedBox a = Box(0, 0, 0, 4, 2);
  EXPECT_TRUE(Overlap(a, Box(3.40, 0, kPi / 4, 2, 2)));
  EXPECT_FALSE(Overlap(a, Box(3.43, 0, kPi / 4, 2, 2)));
  EXPECT_TRUE(Overlap(Box(3.40, 0, kPi / 4, 2, 2), a));  // symmetric
}

TEST(FootprintTest, SeparatedAlthoughBoundingBoxesOverlap) {
  // 2 x 2 square at the origin and a 45-deg square at (2.3, 2.3): their axis-aligned bounds
  // overlap ([0.886, 3.714] against [-1, 1] in x and y) but on the normal (1, 1)/sqrt 2 the
  // first reaches 2/sqrt 2 = 1.414 and the second starts at 4.6/sqrt 2 - 1 = 2.253: separated.
  EXPECT_FALSE(Overlap(Box(0, 0, 0, 2, 2), Box(2.3, 2.3, kPi / 4, 2, 2)));
  // Moved in to (1.6, 1.6): 3.2/sqrt 2 - 1 = 1.263 < 1.414, overlapping.
  EXPECT_TRUE(Overlap(Box(0, 0, 0, 2, 2), Box(1.6, 1.6, kPi / 4, 2, 2)));
}

}  // namespace
}  // namespace teleopsim::sumo

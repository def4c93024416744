#include "src/render/world_to_pixel.h"

#include <gtest/gtest.h>

namespace teleopsim::render {
namespace {

constexpr double kTol = 1e-9;  // round-off only: the transform is two multiply-adds

TEST(WorldToPixel, FitToBoundsCentresAtEqualScale) {
  // 100 m x 50 m into 1000 x 500 px: 10 px/m on both axes. Pixel centres are integers, so
  // the viewport spans [-0.5, 999.5] x [-0.5, 499.5] and the box corners land on its edges.
  Bounds b;
  b.Extend(Eigen::Vector2d(0, 0));
  b.Extend(Eigen::Vector2d(100, 50));
  const WorldToPixel t = WorldToPixel::FitToBounds(b, cv::Rect(0, 0, 1000, 500));
  EXPECT_NEAR(t.px_per_m, 10.0, kTol);
  const Eigen::Vector2d sw = t.ToPixel(Eigen::Vector2d(0, 0));  // south-west: bottom-left
  EXPECT_NEAR(sw.x(), -0.5, kTol);
  EXPECT_NEAR(sw.y(), 499.5, kTol);
  const Eigen::Vector2d ne = t.ToPixel(Eigen::Vector2d(100, 50));  // north-east: top-right
  EXPECT_NEAR(ne.x(), 999.5, kTol);
  EXPECT_NEAR(ne.y(), -0.5, kTol);
  // North is up: larger y, smaller v.
  EXPECT_LT(t.ToPixel(Eigen::Vector2d(50, 40)).y(), t.ToPixel(Eigen::Vector2d(50, 10)).y());
}

TEST(WorldToPixel, NarrowBoundsAreLimitedByTheirLongAxisAndCentred) {
  // 200 m x 20 m into 1000 x 500 px: x limits, 5 px/m; the 20 m (100 px) sit centred at
  // v = 249.5 +- 50.
  Bounds b;
  b.Extend(Eigen::Vector2d(-100, 0));
  b.Extend(Eigen::Vector2d(100, 20));
  const WorldToPixel t = WorldToPixel::FitToBounds(b, cv::Rect(0, 100, 1000, 500));
  EXPECT_NEAR(t.px_per_m, 5.0, kTol);
  EXPECT_NEAR(t.ToPixel(Eigen::Vector2d(0, 10)).y(), 100 + 249.5, kTol);
  EXPECT_NEAR(t.ToPixel(Eigen::Vector2d(0, 20)).y(), 100 + 199.5, kTol);
  EXPECT_EQ(t.ToPixelIndex(Eigen::Vector2d(0, 10)), cv::Point(500, 350));  // 499.5 rounds away from zero
}

TEST(WorldToPixel, ToWorldInvertsToPixel) {
  Bounds b;
  b.Extend(Eigen::Vector2d(12.5, -40));
  b.Extend(Eigen::Vector2d(80, 3));
  const WorldToPixel t = WorldToPixel::FitToBounds(b, cv::Rect(10, 64, 1600, 900));
  const Eigen::Vector2d p(33.3, -7.7);
  EXPECT_NEAR((t.ToWorld(t.ToPixel(p)) - p).norm(), 0.0, 1e-9);
}

TEST(WorldToPixel, EmptyAndDegenerateBoundsStillGiveAScale) {
  // Invalid bounds: a 100 m square at the origin, 200 px -> 2 px/m, origin at the centre.
  const WorldToPixel t = WorldToPixel::FitToBounds(Bounds{}, cv::Rect(0, 0, 200, 200));
  EXPECT_NEAR(t.px_per_m, 2.0, kTol);
  EXPECT_NEAR(t.ToPixel(Eigen::Vector2d(0, 0)).x(), 99.5, kTol);
  // A single point: widened to 1 m, so 100 px/m in a 100 px viewport.
  Bounds point;
  point.Extend(Eigen::Vector2d(5, 5));
  EXPECT_NEAR(WorldToPixel::FitToBounds(point, cv::Rect(0, 0, 100, 100)).px_per_m, 100.0, kTol);
}

TEST(Bounds, ExtendIgnoresNonFiniteAndPadGrowsEverySide) {
  Bounds b;
  EXPECT_FALSE(b.Valid());
  b.Extend(Eigen::Vector2d(std::nan(""), 1));
  EXPECT_FALSE(b.Valid());
  b.Extend(Eigen::Vector2d(1, 2));
  b.Extend(Eigen::Vector2d(3, -2));
  b.Pad(1.0);
  EXPECT_NEAR(b.min.x(), 0.0, kTol);
  EXPECT_NEAR(b.max.y(), 3.0, kTol);
  EXPECT_NEAR(b.Width(), 4.0, kTol);
  EXPECT_NEAR(b.Height(), 6.0, kTol);
}

}  // namespace
}  // namespace teleopsim::render

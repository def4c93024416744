#include "src/render/label_placer.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <vector>

#include "src/render/style.h"

namespace teleopsim::render {
namespace {

using Eigen::Vector2d;

// A 400 x 300 white image whose map is below a 40 px title band.
const cv::Rect kMap(0, 40, 400, 260);
cv::Mat White() { return cv::Mat(300, 400, CV_8UC3, palette::kWhite); }

bool Inside(const cv::Rect& r, const cv::Rect& map) { return (r & map) == r; }

TEST(LabelPlacer, FirstFreeCandidateWins) {
  LabelPlacer p;
  p.Build(White(), kMap);
  // Centre (100, 100), 60 x 20: the box (70, 90) - (130, 110).
  EXPECT_EQ(p.Place({60, 20}, {Vector2d(100, 100), Vector2d(200, 200)}), cv::Rect(70, 90, 60, 20));
  // The same spot again: a full overlap costs 4 x 1200, so the second candidate (score 2) wins.
  EXPECT_EQ(p.Place({60, 20}, {Vector2d(100, 100), Vector2d(100, 130)}), cv::Rect(70, 120, 60, 20));
}

TEST(LabelPlacer, AvoidsInkAndReservedBoxes) {
  cv::Mat img = White();
  cv::line(img, {0, 200}, {399, 200}, palette::kTextMuted, 2);  // a drawn line across the map
  LabelPlacer p;
  p.Build(img, kMap);
  EXPECT_GT(p.Ink(cv::Rect(70, 190, 60, 20)), 60.0);  // the line crosses the whole box
  EXPECT_EQ(p.Ink(cv::Rect(70, 230, 60, 20)), 0.0);
  EXPECT_EQ(p.Place({60, 20}, {Vector2d(100, 200), Vector2d(100, 240)}), cv::Rect(70, 230, 60, 20));
  p.Reserve(cv::Rect(250, 60, 100, 50));  // e.g. the legend
  EXPECT_EQ(p.Place({60, 20}, {Vector2d(300, 80), Vector2d(300, 140)}), cv::Rect(270, 130, 60, 20));
}

TEST(LabelPlacer, InkCountsAsphaltInFullResolutionPixels) {
  cv::Mat img = White();
  cv::rectangle(img, cv::Rect(100, 100, 40, 40), palette::kAsphalt, cv::FILLED);
  LabelPlacer p;
  p.Build(img, kMap);
  // 20 x 20 half-resolution pixels of asphalt = 1600 full-resolution pixels.
  EXPECT_DOUBLE_EQ(p.Ink(cv::Rect(100, 100, 40, 40)), 1600.0);
  EXPECT_DOUBLE_EQ(p.Ink(cv::Rect(200, 200, 40, 40)), 0.0);
}

TEST(LabelPlacer, StaysInsideTheMap) {
  LabelPlacer p;
  p.Build(White(), kMap);
  // (390, 50) would stick out right and into the title band: skipped for (300, 150).
  EXPECT_EQ(p.Place({60, 20}, {Vector2d(390, 50), Vector2d(300, 150)}), cv::Rect(270, 140, 60, 20));
  // No candidate fits: the first is clamped in, x to 400 - 60 = 340, y to the band's edge 40.
  EXPECT_EQ(p.Place({60, 20}, {Vector2d(390, 10)}), cv::Rect(340, 40, 60, 20));
}

TEST(LabelPlacer, ManyLabelsAroundOnePointDoNotOverlap) {
  LabelPlacer p;
  p.Build(White(), kMap);
  // Twelve 50 x 16 labels naming things near (200, 170), each with the same 5 x 5 grid of
  // candidates 60 px x 20 px apart (inside the map): room for all without overlap.
  std::vector<Vector2d> cands;
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j) cands.emplace_back(200 + 60 * i, 170 + 20 * j);
  std::vector<cv::Rect> boxes;
  for (int k = 0; k < 12; ++k) boxes.push_back(p.Place({50, 16}, cands));
  for (std::size_t a = 0; a < boxes.size(); ++a) {
    EXPECT_TRUE(Inside(boxes[a], kMap)) << a;
    for (std::size_t b = a + 1; b < boxes.size(); ++b)
      EXPECT_EQ((boxes[a] & boxes[b]).area(), 0) << a << " " << b;
  }
  // On white every free box scores 2 i: the labels take the first twelve candidates in order.
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    EXPECT_EQ(boxes[k].x, static_cast<int>(cands[k].x()) - 25) << k;
    EXPECT_EQ(boxes[k].y, static_cast<int>(cands[k].y()) - 8) << k;
  }
}

TEST(LabelPlacer, AroundPolygonPushesVerticesOutward) {
  // Square (0, 0)-(100, 100), centroid (50, 50); a 40 x 20 label pushed 8 px: the vertex
  // (100, 0) goes along (1, -1) / sqrt 2 by (8 + 20, 8 + 10) per axis.
  const std::vector<Vector2d> sq = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  const auto c = AroundPolygon(sq, 8, {40, 20});
  ASSERT_EQ(c.size(), 5u);  // four vertices and the centroid
  const double h = 1.0 / std::sqrt(2.0);
  EXPECT_NEAR(c[1].x(), 100 + 28 * h, 1e-12);
  EXPECT_NEAR(c[1].y(), 0 - 18 * h, 1e-12);
  EXPECT_NEAR(c[3].x(), 0 - 28 * h, 1e-12);
  EXPECT_NEAR(c[3].y(), 100 + 18 * h, 1e-12);
  EXPECT_EQ(c[4], Vector2d(50, 50));
}

}  // namespace
}  // namespace teleopsim::render

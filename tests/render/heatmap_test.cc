// The sweep's heatmaps (src/render/heatmap.h): colours at the ends of the scales, and the
// marking of cells (bold black border) landing in the marked cell only.
#include "src/render/heatmap.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "src/render/style.h"

namespace teleopsim::render {
namespace {

TEST(Heatmap, ScaleEnds) {
  EXPECT_EQ(SequentialColor(0.0), cv::Scalar(84, 1, 68));     // viridis' dark violet (BGR)
  EXPECT_EQ(SequentialColor(1.0), cv::Scalar(37, 231, 253));  // its yellow
  EXPECT_EQ(SequentialColor(7.0), SequentialColor(1.0));      // clamped
  EXPECT_EQ(DivergingColor(0.0), cv::Scalar(247, 247, 247));  // white at 0
  EXPECT_EQ(DivergingColor(-1.0), cv::Scalar(172, 102, 33));  // blue below
  EXPECT_EQ(DivergingColor(1.0), cv::Scalar(43, 24, 178));    // red above
}

Heatmap TwoCells() {
  Heatmap h;
  h.title = "t";
  h.x_label = "k";
  h.x_values = {"1", "2"};
  h.y_values = {""};
  h.values = {-0.02, 0.01};
  h.signed_values = true;
  h.width_px = 800;
  h.height_px = 500;
  return h;
}

// The x range of the pixels that differ between a and b (first > last when none differ),
// and whether every differing pixel of `marked` is the text colour of the border.
struct Diff {
  int first = 1 << 30, last = -1;
  bool all_border = true;
};
Diff Compare(const cv::Mat& plain, const cv::Mat& marked) {
  Diff d;
  const cv::Vec3b border(palette::kText[0], palette::kText[1], palette::kText[2]);
  for (int y = 0; y < plain.rows; ++y)
    for (int x = 0; x < plain.cols; ++x)
      if (plain.at<cv::Vec3b>(y, x) != marked.at<cv::Vec3b>(y, x)) {
        d.first = std::min(d.first, x);
        d.last = std::max(d.last, x);
        d.all_border &= marked.at<cv::Vec3b>(y, x) == border;
      }
  return d;
}

TEST(Heatmap, MarkedCellGetsABorderInsideItself) {
  const cv::Mat plain = DrawHeatmap(TwoCells());
  Heatmap left = TwoCells(), right = TwoCells();
  left.marked = {true, false};
  right.marked = {false, true};
  const Diff l = Compare(plain, DrawHeatmap(left)), r = Compare(plain, DrawHeatmap(right));
  ASSERT_LE(l.first, l.last);
  ASSERT_LE(r.first, r.last);
  EXPECT_TRUE(l.all_border);
  EXPECT_TRUE(r.all_border);
  EXPECT_LT(l.last, r.first);  // the left cell's border is left of the right cell's
  // The same input, the same pixels.
  EXPECT_EQ(cv::norm(DrawHeatmap(right), DrawHeatmap(right), cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace teleopsim::render

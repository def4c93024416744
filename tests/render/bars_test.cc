#include "src/render/bars.h"

#include <gtest/gtest.h>

#include "src/render/style.h"

namespace teleopsim::render {
namespace {

// Height in pixels of the tallest run of exactly `color` in any column: the bar of that
// colour (legend swatches are 16 px tall, far shorter than the bars used here).
int TallestColumnRun(const cv::Mat& img, const cv::Scalar& color) {
  const cv::Vec3b c(static_cast<uchar>(color[0]), static_cast<uchar>(color[1]), static_cast<uchar>(color[2]));
  int best = 0;
  for (int u = 0; u < img.cols; ++u) {
    int run = 0;
    for (int v = 0; v < img.rows; ++v) {
      run = img.at<cv::Vec3b>(v, u) == c ? run + 1 : 0;
      best = std::max(best, run);
    }
  }
  return best;
}

TEST(RmsBars, BarHeightsAreProportionalToValues) {
  const std::vector<std::string> modes = {"nodelay", "smith", "srpt"};
  // One group; the y axis covers 0 .. nice(0.4 x 1.08) = 0.5, so bars are 20, 40 and 80 %
  // of the plot height (hundreds of pixels).
  const std::vector<BarGroup> groups = {{"C", {0.1, 0.2, 0.4}, {}}};
  const cv::Mat img = DrawRmsBars(modes, groups, "test");
  ASSERT_EQ(img.size(), cv::Size(1600, 900));
  const int h_nodelay = TallestColumnRun(img, ModeColor("nodelay"));
  const int h_smith = TallestColumnRun(img, ModeColor("smith"));
  const int h_srpt = TallestColumnRun(img, ModeColor("srpt"));
  ASSERT_GT(h_srpt, 300);
  // Pixels per metre from the tallest bar; each bar within 2 px (rounding of both ends).
  const double k = h_srpt / 0.4;
  EXPECT_NEAR(h_nodelay, k * 0.1, 2.0);
  EXPECT_NEAR(h_smith, k * 0.2, 2.0);
}

TEST(RmsBars, ErrorBarsAndMissingValuesDoNotChangeTheBars) {
  const std::vector<std::string> modes = {"smith", "srpt"};
  const cv::Mat plain = DrawRmsBars(modes, {{"D", {0.3, 0.15}, {}}}, "plain");
  // Same values with error bars that do not raise the axis (0.3 + 0.05 < 0.4 either way),
  // and a second group with a missing value.
  const cv::Mat with_err =
      DrawRmsBars(modes, {{"D", {0.3, 0.15}, {0.05, 0.02}}, {"E", {std::nan(""), 0.1}, {}}}, "errors");
  EXPECT_NEAR(TallestColumnRun(with_err, ModeColor("smith")), TallestColumnRun(plain, ModeColor("smith")),
              1.0);
  EXPECT_NEAR(TallestColumnRun(with_err, ModeColor("srpt")), TallestColumnRun(plain, ModeColor("srpt")), 1.0);
}

TEST(RmsBars, EmptyInputsDoNotCrash) {
  EXPECT_EQ(DrawRmsBars({}, {}, "nothing").size(), cv::Size(1600, 900));
  EXPECT_EQ(DrawRmsBars({"srpt"}, {{"A", {}, {}}}, "no values").size(), cv::Size(1600, 900));
}

}  // namespace
}  // namespace teleopsim::render

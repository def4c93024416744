#include "src/render/plot.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "src/render/canvas.h"
#include "src/render/style.h"

namespace teleopsim::render {
namespace {

constexpr double kTol = 1e-12;  // tick values are exact multiples computed in double

TEST(NiceTicks, StepsAreOneTwoFiveTimesAPowerOfTen) {
  // [0, 0.93] in ~5 intervals: raw 0.186 -> 0.2; range widened to [0, 1.0], 6 ticks.
  const Ticks a = NiceTicks(0, 0.93, 5);
  EXPECT_NEAR(a.step, 0.2, kTol);
  EXPECT_NEAR(a.lo, 0.0, kTol);
  EXPECT_NEAR(a.hi, 1.0, 1e-12);
  EXPECT_EQ(a.values.size(), 6u);
  EXPECT_EQ(a.decimals, 1);
  // [-3.2, 7.9]: raw 2.22 -> 5; [-5, 10], 4 ticks, integers.
  const Ticks b = NiceTicks(-3.2, 7.9, 5);
  EXPECT_NEAR(b.step, 5.0, kTol);
  EXPECT_NEAR(b.lo, -5.0, kTol);
  EXPECT_NEAR(b.hi, 10.0, kTol);
  EXPECT_EQ(b.values.size(), 4u);
  EXPECT_EQ(b.decimals, 0);
  // Bounds already on the grid are not widened: [0, 800] by 100.
  const Ticks c = NiceTicks(0, 800, 8);
  EXPECT_NEAR(c.hi, 800.0, kTol);
  EXPECT_EQ(c.values.size(), 9u);
}

TEST(NiceTicks, DegenerateAndNonFiniteRanges) {
  const Ticks flat = NiceTicks(20, 20, 4);  // widened by |20| / 10 = 2 each way
  EXPECT_LE(flat.lo, 18.0);
  EXPECT_GE(flat.hi, 22.0);
  const Ticks bad = NiceTicks(std::nan(""), 1, 4);
  EXPECT_NEAR(bad.lo, 0.0, kTol);
  EXPECT_NEAR(bad.hi, 1.0, kTol);
}

TEST(FormatNumber, NoNegativeZero) {
  EXPECT_EQ(FormatNumber(-0.0001, 2), "0.00");
  EXPECT_EQ(FormatNumber(-1.26, 1), "-1.3");
  EXPECT_EQ(FormatNumber(42, 0), "42");
}

TEST(Style, ModeColoursAreDistinctAndStable) {
  // Distinct at a glance: at least 100 apart in RGB (Euclidean) from each other and from the
  // reference green, so no two lines can be confused.
  const std::vector<cv::Scalar> colors = {ModeColor("nodelay"), ModeColor("delayed"), ModeColor("smith"),
                                          ModeColor("srpt"), palette::kReference};
  for (std::size_t i = 0; i < colors.size(); ++i) {
    for (std::size_t j = i + 1; j < colors.size(); ++j) {
      EXPECT_GT(cv::norm(colors[i] - colors[j]), 100.0) << i << " vs " << j;
    }
  }
  // SRPT is blue (paper Fig. 10): B dominates in BGR.
  EXPECT_GT(ModeColor("srpt")[0], ModeColor("srpt")[2] + 100);
  EXPECT_EQ(ModeColor("my_mode"), ModeColor("my_mode"));
}

TEST(Style, SmallestTextIsAtLeastFourteenPixelsTall) {
  // Cap height of "H" at the smallest text style: the brief asks for >= 14 px.
  EXPECT_GE(
      cv::getTextSize("H", cv::FONT_HERSHEY_SIMPLEX, text::kSmall.scale, text::kSmall.thickness, nullptr)
          .height,
      14);
}

}  // namespace
}  // namespace teleopsim::render

#include "src/render/signals.h"

#include <gtest/gtest.h>

#include "src/render/style.h"

namespace teleopsim::render {
namespace {

int CountColor(const cv::Mat& img, const cv::Scalar& color, double tol) {
  int n = 0;
  for (int v = 0; v < img.rows; ++v) {
    for (int u = 0; u < img.cols; ++u) {
      const cv::Vec3b p = img.at<cv::Vec3b>(v, u);
      if (std::abs(p[0] - color[0]) <= tol && std::abs(p[1] - color[1]) <= tol &&
          std::abs(p[2] - color[2]) <= tol)
        ++n;
    }
  }
  return n;
}

// Constant signals, different per mode in every panel (k = +-1) so no line hides another.
ModeTrace Trace(const std::string& mode, double k) {
  ModeTrace m;
  m.mode = mode;
  for (int i = 0; i <= 10000; ++i) {
    m.s_m.push_back(0.01 * i);  // 0 .. 100 m
    m.lateral_m.push_back(0.2 * k);
    m.steer_rad.push_back(0.01 * k);
    m.steer_rate_radps.push_back(0.05 * k);
    m.speed_mps.push_back(5.5 + k);
    m.ay_mps2.push_back(0.2 * k);
  }
  return m;
}

TEST(Signals, SizeIsTheFixedLayout) {
  SignalsOptions o;
  // 56 title + 40 legend + 5 x (280 panel + 40 gap) + 84 axis = 1780.
  EXPECT_EQ(SignalsHeight(o), 1780);
  Scene scene;
  scene.modes = {Trace("smith", 1.0), Trace("srpt", -1.0)};
  const cv::Mat img = DrawSignals(scene, o);
  EXPECT_EQ(img.size(), cv::Size(1600, 1780));
}

TEST(Signals, EveryModeIsDrawnInItsColourInEveryPanel) {
  Scene scene;
  scene.modes = {Trace("smith", 1.0), Trace("srpt", -1.0)};
  const cv::Mat img = DrawSignals(scene);
  // A horizontal 2 px line across the 1410 px plot width in each of 5 panels gives
  // >= 5 x 1410 pixels of the colour (exact-colour core of the anti-aliased line); the
  // legend adds ~100. Far fewer would mean a panel is missing.
  for (const std::string mode : {"smith", "srpt"}) {
    EXPECT_GT(CountColor(img, ModeColor(mode), 10), 5 * 1300) << mode;
  }
}

TEST(Signals, EmptyAndRaggedInputsDoNotCrash) {
  EXPECT_EQ(DrawSignals(Scene{}).cols, 1600);
  Scene ragged;
  ModeTrace m = Trace("delayed", 1.0);
  m.steer_rad.resize(10);  // shorter series: drawn up to its length
  m.ay_mps2.clear();       // missing series: not drawn
  m.lateral_m[500] = std::nan("");
  ragged.modes = {m};
  ragged.sections.push_back({"A", "cornering", "cornering", 10, 40});
  ragged.steer_rate_limit_radps = 0.1745;
  EXPECT_EQ(DrawSignals(ragged).rows, SignalsHeight({}));
}

}  // namespace
}  // namespace teleopsim::render

// safety.png (src/render/safety_plot.h) on a hand-made trace: where the lines land follows
// from the fixed layout, so pixels are checked at computed positions.
#include "src/render/safety_plot.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/render/style.h"

namespace teleopsim::render {
namespace {

bool Near(const cv::Vec3b& p, const cv::Scalar& c, double tol) {
  return std::abs(p[0] - c[0]) <= tol && std::abs(p[1] - c[1]) <= tol && std::abs(p[2] - c[2]) <= tol;
}

// Any pixel of colour c in column u between rows v0 and v1 (inclusive).
bool ColumnHas(const cv::Mat& img, int u, int v0, int v1, const cv::Scalar& c) {
  for (int v = v0; v <= v1; ++v)
    if (Near(img.at<cv::Vec3b>(v, u), c, 30)) return true;
  return false;
}

// 0.01 .. 10 s: 10 m/s, commanded 12 m/s; a leader 20 m ahead from 2 to 6 s, closing at
// TTC 5 s from 2 to 4 s and TTC 50 s (clipped to 10) from 4 to 6 s.
ModeTrace Trace() {
  ModeTrace m;
  m.mode = "srpt";
  for (int i = 1; i <= 1000; ++i) {
    const double t = 0.01 * i;
    m.t_s.push_back(t);
    m.speed_mps.push_back(10);
    m.cmd_speed_mps.push_back(12);
    const bool leader = t >= 2 && t < 6;
    m.gap_m.push_back(leader ? 20.0 : std::nan(""));
    m.ttc_s.push_back(!leader ? std::nan("") : t < 4 ? 5.0 : 50.0);
  }
  return m;
}

TEST(SafetyPlot, LinesLandWhereTheLayoutPutsThem) {
  SafetyPlotOptions o;
  // 56 title + 40 legend + 3 x (300 panel + 40 gap) + 84 axis = 1200.
  EXPECT_EQ(SafetyPlotHeight(o), 1200);
  Scene scene;
  scene.modes.push_back(Trace());
  const cv::Mat img = DrawSafetyPlot(scene, o);
  ASSERT_EQ(img.size(), cv::Size(1600, 1200));
  const cv::Scalar c = ModeColor("srpt");
  // Time axis 0..10 s over the 1410 px wide panels from u = 150: U(t) = 150 + t / 10 x 1409.
  const auto u = [](double t) { return static_cast<int>(std::lround(150 + t / 10 * 1409)); };
  // Panel (c) from v = 56 + 40 + 40 + 2 x 340 = 816, 300 px, y 0..10 s:
  // V(y) = 816 + (10 - y) / 10 x 299. TTC 5 s at t = 3 s: v = 965.5.
  EXPECT_TRUE(ColumnHas(img, u(3), 963, 968, c));
  // TTC 50 s clipped to the top edge (v = 816) at t = 5 s.
  EXPECT_TRUE(ColumnHas(img, u(5), 814, 819, c));
  EXPECT_FALSE(ColumnHas(img, u(5), 830, 1110, c));
  // No leader at t = 8 s: nothing in panel (b) (v = 476 .. 775) nor (c).
  EXPECT_FALSE(ColumnHas(img, u(8), 478, 773, c));
  EXPECT_FALSE(ColumnHas(img, u(8), 818, 1113, c));
  // Gap 20 m at t = 4 s; panel (b): y 0 .. 20.8 -> NiceTicks step 10, 0..30:
  // V = 476 + (30 - 20) / 30 x 299 = 575.7.
  EXPECT_TRUE(ColumnHas(img, u(4), 573, 578, c));
  // (a) from v = 136: y 0 .. 44.93 (43.2 + 4 %) -> step 20, 0..60. Speed 36 km/h solid at
  // V = 136 + (60 - 36) / 60 x 299 = 255.6 in every column; 43.2 km/h commanded, dashed, at
  // V = 219.7: in some of 20 columns and not in all of them.
  for (double t : {1.0, 5.0, 9.0}) EXPECT_TRUE(ColumnHas(img, u(t), 253, 258, c)) << t;
  int dashed = 0;
  for (int du = 0; du < 20; ++du) dashed += ColumnHas(img, u(5) + du, 217, 222, c) ? 1 : 0;
  EXPECT_GT(dashed, 0);
  EXPECT_LT(dashed, 20);
}

TEST(SafetyPlot, EmptySceneStillDraws) {
  const cv::Mat img = DrawSafetyPlot(Scene{});
  EXPECT_EQ(img.rows, SafetyPlotHeight({}));
}

}  // namespace
}  // namespace teleopsim::render

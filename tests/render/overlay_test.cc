#include "src/render/overlay.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/errors.h"
#include "src/render/style.h"

namespace teleopsim::render {
namespace {

using Eigen::Vector2d;

// Anti-aliasing and the 3-bit fixed-point position leave the centre pixel of a 2-3 px line
// within a few levels of its colour; 40 per channel still separates every palette colour.
constexpr double kColorTol = 40;

bool Near(const cv::Vec3b& px, const cv::Scalar& c, double tol = kColorTol) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(px[k] - c[k]) > tol) return false;
  }
  return true;
}

std::string TmpPng(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "teleopsim_render_test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

Scene StraightScene() {
  Scene s;
  s.reference = teleop::ReferencePath::FromPolyline({Vector2d(0, 0), Vector2d(100, 0)}, 0.5);
  return s;
}

TEST(Overlay, ReferencePixelsAreWhereTheGeometrySays) {
  const Scene scene = StraightScene();
  OverlayOptions o;
  o.width_px = 1000;
  o.height_px = 700;
  const std::string path = TmpPng("reference.png");
  const OverlayResult r = RenderOverlayAll(scene, path, o);
  const cv::Mat img = cv::imread(path);
  ASSERT_EQ(img.size(), cv::Size(1000, 700));
  EXPECT_EQ(r.size, img.size());
  // View: x in [0, 100], y = 0, padded by max(8 m, 6 % of 100 m) = 8 m -> 116 m x 16 m into
  // the 1000 x 636 px map: x limits, 1000 / 116 px/m.
  EXPECT_NEAR(r.world_to_pixel.px_per_m, 1000.0 / 116.0, 1e-9);

  // The reference is dashed from its start: dash k is centred at on/2 + k (on + off) px.
  const double period = o.reference_dash_on_px + o.reference_dash_off_px;
  const int row = r.world_to_pixel.ToPixelIndex(Vector2d(0, 0)).y;
  int dashes = 0;
  for (int k = 0;; ++k) {
    const double s_m = (0.5 * o.reference_dash_on_px + k * period) / r.world_to_pixel.px_per_m;
    if (s_m > 100) break;
    const cv::Point on = r.world_to_pixel.ToPixelIndex(Vector2d(s_m, 0));
    if (r.legend_px.contains(on)) continue;
    EXPECT_TRUE(Near(img.at<cv::Vec3b>(on), palette::kReference)) << "dash " << k << " at " << on;
    // Gap centre: no reference colour.
    const double gap_m = s_m + 0.5 * period / r.world_to_pixel.px_per_m;
    const cv::Point off = r.world_to_pixel.ToPixelIndex(Vector2d(gap_m, 0));
    if (gap_m < 100 && !r.legend_px.contains(off)) {
      EXPECT_FALSE(Near(img.at<cv::Vec3b>(off), palette::kReference)) << "gap " << k;
    }
    // Nowhere else in that column, beyond the 2 px line and its anti-aliased edge.
    for (int v = o.title_band_px; v < img.rows; ++v) {
      if (std::abs(v - row) <= 2 || r.legend_px.contains({on.x, v})) continue;
      ASSERT_FALSE(Near(img.at<cv::Vec3b>(v, on.x), palette::kReference))
          << "column " << on.x << " row " << v;
    }
    ++dashes;
  }
  EXPECT_GE(dashes, 30);  // 862 px of line / 22 px period = 39 dashes, a few under the legend
}

TEST(Overlay, ModesLanesAndFootprintsLandToScale) {
  Scene scene = StraightScene();
  // A 4 m lane along the reference, two modes 3 m either side, a parked car at x = 50.
  scene.lanes.push_back({{Vector2d(-10, 0), Vector2d(110, 0)}, 4.0, false, "e0", 0});
  ModeTrace a, b;
  a.mode = "smith";
  b.mode = "srpt";
  for (int i = 0; i <= 100; ++i) {
    a.x_m.push_back(i);
    a.y_m.push_back(3.0);
    b.x_m.push_back(i);
    b.y_m.push_back(-3.0);
  }
  scene.modes = {a, b};
  scene.traffic.push_back({50, 6, 0, 4.0, 2.0, 0, false, ""});
  OverlayOptions o;
  o.width_px = 1200;
  o.height_px = 900;
  const std::string path = TmpPng("modes.png");
  const OverlayResult r = RenderOverlayAll(scene, path, o);
  const cv::Mat img = cv::imread(path);
  ASSERT_FALSE(img.empty());
  const WorldToPixel& t = r.world_to_pixel;
  const auto at = [&](double x, double y) { return img.at<cv::Vec3b>(t.ToPixelIndex(Vector2d(x, y))); };
  // Mode paths in their colours, at x = 30 (clear of the legend, which takes a corner).
  EXPECT_TRUE(Near(at(30, 3.0), ModeColor("smith")));
  EXPECT_TRUE(Near(at(30, -3.0), ModeColor("srpt")));
  // Asphalt 1.5 m from the lane centre (inside its 2 m half-width), ground at 2.6 m.
  EXPECT_TRUE(Near(at(30, 1.4), palette::kAsphalt, 4));
  EXPECT_TRUE(Near(at(30, 2.6), palette::kBackground, 4));
  // The solid road edge (white marking) at y = +2 m, as the lane is at least 10 px wide.
  ASSERT_GE(4.0 * t.px_per_m, o.markings_min_lane_px);
  EXPECT_TRUE(Near(at(30, 2.0), palette::kMarking, 60));
  // Parked car: 45 % violet over the ground at its centre, untouched ground 1.5 m beyond
  // its 2 m width.
  const cv::Vec3b car = at(50, 6);
  const cv::Scalar expect = 0.45 * palette::kTraffic + 0.55 * palette::kBackground;
  EXPECT_TRUE(Near(car, expect, 4)) << car;
  EXPECT_TRUE(Near(at(50, 8.5), palette::kBackground, 4));
}

TEST(Overlay, DefaultSizeFollowsTheViewAspect) {
  // 116 m x 16 m view: aspect 0.14, clamped to 0.5 -> 1600 x (64 + 800).
  const std::string path = TmpPng("default.png");
  const OverlayResult r = RenderOverlayAll(StraightScene(), path);
  EXPECT_EQ(r.size, cv::Size(1600, 864));
  const cv::Mat img = cv::imread(path);
  EXPECT_EQ(img.size(), cv::Size(1600, 864));
}

TEST(Overlay, SectionViewIsTheSectionPlusItsMargins) {
  Scene scene = StraightScene();
  scene.sections.push_back({"C", "double lane change", "double_lane_change", 20, 40});
  // Reference within [20 - 15, 40 + 15] m = [5, 55] m; padded by max(5 m, 6 % of 50 m) = 5 m.
  const Bounds v = SectionView(scene, scene.sections[0]);
  EXPECT_NEAR(v.min.x(), 0.0, 1e-9);
  EXPECT_NEAR(v.max.x(), 60.0, 1e-9);
  EXPECT_NEAR(v.min.y(), -5.0, 1e-9);
  EXPECT_NEAR(v.max.y(), 5.0, 1e-9);
  const std::string path = TmpPng(OverlayFileName(scene.sections[0]));
  EXPECT_THAT(path, ::testing::EndsWith("overlay_C.png"));
  const OverlayResult r = RenderOverlaySection(scene, scene.sections[0], path);
  // 1600 px over 60 m.
  EXPECT_NEAR(r.world_to_pixel.px_per_m, 1600.0 / 60.0, 1e-9);
  EXPECT_FALSE(cv::imread(path).empty());
}

TEST(Overlay, EmptySceneRendersWithoutGeometry) {
  const std::string path = TmpPng("empty.png");
  const OverlayResult r = RenderOverlayAll(Scene{}, path);
  EXPECT_EQ(cv::imread(path).size(), r.size);
  EXPECT_EQ(r.size.width, 1600);
  // A section on an empty scene falls back to the (empty) overall view.
  EXPECT_NO_THROW(RenderOverlaySection(Scene{}, {"A", "", "", 0, 10}, TmpPng("empty_A.png")));
}

TEST(Overlay, UnwritablePathIsAnInputErrorNamingIt) {
  const std::string bad = "/nonexistent_dir_teleopsim/overlay_all.png";
  EXPECT_THAT([&] { RenderOverlayAll(StraightScene(), bad); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr(bad)));
}

TEST(Overlay, FileNamesAreSanitised) {
  EXPECT_EQ(OverlayFileName({"C/1 b", "", "", 0, 1}), "overlay_C_1_b.png");
  EXPECT_EQ(OverlayFileName({"", "", "", 0, 1}), "overlay_section.png");
}

// A 200 m road; srpt drives along y = 0 at 10 m/s (x = 10 t, t in 0.01 .. 20 s). Snapshots
// every 0.5 s: one car 20 m ahead of the ego at y = 5 (x = 10 t + 20) and the ego itself.
Scene PassingScene() {
  Scene s;
  s.reference = teleop::ReferencePath::FromPolyline({Vector2d(0, 0), Vector2d(200, 0)}, 0.5);
  ModeTrace m;
  m.mode = "srpt";
  for (int i = 1; i <= 2000; ++i) {
    const double t = 0.01 * i;
    m.t_s.push_back(t), m.s_m.push_back(10 * t), m.x_m.push_back(10 * t), m.y_m.push_back(0);
  }
  s.modes.push_back(m);
  for (int k = 0; k <= 40; ++k) {
    const double t = 0.5 * k;
    s.traffic.push_back({10 * t + 20, 5, 0, 4.0, 1.8, t, false, ""});
    s.traffic.push_back({10 * t, 0, 0, 4.0, 1.8, t, true, "srpt"});
  }
  return s;
}

// View x 30 .. 90 m, y -15 .. 15 m at 20 px/m (1200 x 600 map under the 64 px title band).
cv::Mat DrawPassing(const Scene& scene, WorldToPixel* w2p) {
  Bounds view;
  view.Extend(Vector2d(30, -15));
  view.Extend(Vector2d(90, 15));
  OverlayOptions o;
  o.width_px = 1200;
  o.height_px = 664;
  OverlayResult r;
  cv::Mat img = DrawOverlay(scene, view, "passing", nullptr, o, &r);
  *w2p = r.world_to_pixel;
  return img;
}

TEST(Overlay, TrafficIsDrawnAsItWasWhenTheEgoPassed) {
  Scene scene = PassingScene();
  scene.traffic_mode = "srpt";
  WorldToPixel t;
  const cv::Mat img = DrawPassing(scene, &t);
  EXPECT_NEAR(t.px_per_m, 20.0, 1e-9);
  const auto at = [&](double x, double y) { return img.at<cv::Vec3b>(t.ToPixelIndex(Vector2d(x, y))); };
  const cv::Scalar car = 0.45 * palette::kTraffic + 0.55 * palette::kBackground;
  // The ego is inside the view from t = 3 to 9 s; the three instants are t = 3, 6, 9 s, when
  // the car was at x = 50, 80 and 110 m (outside the view).
  EXPECT_TRUE(Near(at(50, 5), car, 4)) << at(50, 5);
  EXPECT_TRUE(Near(at(80, 5), car, 4)) << at(80, 5);
  // Where the car was at other times (t = 2, 4, 5 s: x = 40, 60, 70 m) there is nothing.
  for (double x : {40.0, 60.0, 70.0}) EXPECT_TRUE(Near(at(x, 5), palette::kBackground, 4)) << x;
  // The ego's own footprints at the three instants (x = 30, 60, 90 m), 1.5 m off its path line.
  const cv::Scalar ego = 0.45 * ModeColor("srpt") + 0.55 * palette::kBackground;
  EXPECT_TRUE(Near(at(60, 0.7), ego, 4)) << at(60, 0.7);
  EXPECT_TRUE(Near(at(45, 0.7), palette::kBackground, 4));
}

TEST(Overlay, WithoutATrafficModeEveryFootprintIsDrawn) {
  WorldToPixel t;
  const cv::Mat img = DrawPassing(PassingScene(), &t);
  const cv::Scalar car = 0.45 * palette::kTraffic + 0.55 * palette::kBackground;
  for (double x : {40.0, 60.0, 70.0})
    EXPECT_TRUE(Near(img.at<cv::Vec3b>(t.ToPixelIndex(Vector2d(x, 5))), car, 4)) << x;
}

TEST(Overlay, TrafficOfAnEgoThatNeverEnteredTheViewIsNotDrawn) {
  Scene scene = PassingScene();
  scene.traffic_mode = "srpt";
  for (auto& y : scene.modes[0].y_m) y = 100;  // the ego drives 100 m north of the view
  WorldToPixel t;
  const cv::Mat img = DrawPassing(scene, &t);
  for (double x : {40.0, 50.0, 80.0})
    EXPECT_TRUE(Near(img.at<cv::Vec3b>(t.ToPixelIndex(Vector2d(x, 5))), palette::kBackground, 4)) << x;
}

TEST(Overlay, EventsAtOnePlaceShareOneMarkerAndOneLabel) {
  std::vector<Event> events;
  for (int k = 0; k < 17; ++k) events.push_back({50 + 0.01 * k, 0, "srpt: collision", "srpt", "collision"});
  events.push_back({50.2, 0, "smith: collision", "smith", "collision"});
  events.push_back({50.1, 0.1, "srpt: aeb", "srpt", "aeb"});
  events.push_back({80, 10, "delayed: left_road", "delayed", "left_road"});
  std::vector<const Event*> here;
  for (std::size_t i = 0; i + 1 < events.size(); ++i) here.push_back(&events[i]);
  EXPECT_EQ(MergedEventLabel(here), "srpt: 17 collisions, AEB activation; smith: collision");
  EXPECT_EQ(MergedEventLabel({&events.back()}), "delayed: left road");
  const Event plain{0, 0, "fallback", "", ""};
  EXPECT_EQ(MergedEventLabel({&plain, &plain}), "fallback x2");

  Scene scene = PassingScene();
  scene.traffic.clear();
  scene.events = events;
  WorldToPixel t;
  const cv::Mat img = DrawPassing(scene, &t);
  // Markers (palette::kEvent, filled 10 px discs): 19 events 0.2 m = 4 px apart make one, the
  // one at (80, 10) another; the legend's swatch is a third.
  cv::Mat mask;
  cv::inRange(img, palette::kEvent - cv::Scalar(10, 10, 10), palette::kEvent + cv::Scalar(10, 10, 10), mask);
  // The marker's black cross cuts a disc into four; closing (7 x 7) makes it one blob again.
  cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {7, 7}));
  cv::Mat labels;
  const int components = cv::connectedComponents(mask, labels) - 1;  // minus the background
  EXPECT_EQ(components, 3);
}

}  // namespace
}  // namespace teleopsim::render

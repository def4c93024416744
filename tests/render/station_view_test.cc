// The station's window (src/render/station_view.h) on a straight two-lane road along x: where
// things land on the image (bird's-eye pixels computed here from the header's formula, the
// chase camera's from the camera geometry in docs/rendering.md), the HUD's bars, the banner,
// and the path before the first frame.
#include "src/render/station_view.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "src/render/style.h"

namespace teleopsim::render {
namespace {

// Edge e0: lane 0 (right) centred at y = -1.75, lane 1 at y = +1.75, 3.5 m wide, x in [-500, 500].
std::vector<LaneShape> Road() {
  std::vector<LaneShape> lanes;
  for (int i = 0; i < 2; ++i) {
    LaneShape l;
    const double y = i == 0 ? -1.75 : 1.75;
    l.shape = {Eigen::Vector2d(-500, y), Eigen::Vector2d(500, y)};
    l.width_m = 3.5;
    l.edge_id = "e0";
    l.index = i;
    lanes.push_back(l);
  }
  return lanes;
}

// The latest frame: the ego CG at (100, -1.75) heading east at 10 m/s, captured at 10 s.
teleop::StationDisplay Display() {
  teleop::StationDisplay d;
  teleop::StateFrame f;
  f.capture_time = FromSeconds(10.0);
  f.x = 100;
  f.y = -1.75;
  f.speed = 10;
  d.latest = f;
  d.latest_received = FromSeconds(10.08);
  d.uplink_nominal_ms = 80;
  d.input.device = "test pad";
  return d;
}

bool Near(const cv::Vec3b& p, const cv::Scalar& c, double tol) {
  return std::abs(p[0] - c[0]) <= tol && std::abs(p[1] - c[1]) <= tol && std::abs(p[2] - c[2]) <= tol;
}
cv::Vec3b At(const cv::Mat& img, double u, double v) {
  return img.at<cv::Vec3b>(static_cast<int>(std::lround(v)), static_cast<int>(std::lround(u)));
}

StationViewOptions BirdsEye(const std::string& mode) {
  StationViewOptions o;
  o.camera = StationCamera::kBirdsEye;
  o.mode = mode;
  return o;
}

TEST(StationView, ImageHasTheSizeAskedForWithAndWithoutAFrame) {
  for (const auto cam : {StationCamera::kChase, StationCamera::kBirdsEye}) {
    StationViewOptions o;
    o.camera = cam;
    o.width_px = 800;
    o.height_px = 500;
    o.mode = "delayed";
    const auto d = Display();
    const cv::Mat with = DrawStationView(Road(), d, FromSeconds(10.2), o);
    EXPECT_EQ(with.size(), cv::Size(800, 500));
    EXPECT_EQ(with.type(), CV_8UC3);
    const cv::Mat without = DrawStationView(Road(), teleop::StationDisplay{}, 0, o);
    EXPECT_EQ(without.size(), cv::Size(800, 500));
  }
}

TEST(StationView, BeforeTheFirstFrameTheViewIsDarkWithoutStreet) {
  teleop::StationDisplay d;  // no frame
  d.input.device = "keyboard";
  for (const auto cam : {StationCamera::kChase, StationCamera::kBirdsEye}) {
    StationViewOptions o;
    o.camera = cam;
    const cv::Mat img = DrawStationView(Road(), d, FromSeconds(1), o);
    int dark = 0, grass = 0;
    for (int v = 0; v < img.rows; ++v) {
      for (int u = 0; u < img.cols; ++u) {
        dark += Near(img.at<cv::Vec3b>(v, u), cv::Scalar(48, 48, 48), 0) ? 1 : 0;
        grass += Near(img.at<cv::Vec3b>(v, u), cv::Scalar(170, 200, 170), 0) ? 1 : 0;
      }
    }
    // The view above the 124 px HUD is 960 x 476; the caption panel and the two lines of text
    // cover well under a fifth of it.
    EXPECT_GT(dark, 960 * 476 * 8 / 10);
    EXPECT_EQ(grass, 0);  // both cameras draw grass around the road once a frame is there
  }
}

// The bird's-eye view is the 960 x 476 px above the 124 px HUD; the ego CG on its centre
// column at 0.7 x 476 = 333.2 px from the top.
constexpr double kEgoRow = 0.7 * 476;

// Bird's-eye, heading up: a car 15 m ahead in the ego's lane sits 15 / 0.08 = 187.5 px above
// the ego CG's row, on the centre column; turned north with the car 5 m west of the ego's line
// it is 62.5 px left of centre. Its 1.8 m width is 22.5 px.
TEST(StationView, BirdsEyeDrawsARoadUserAheadAtItsPixelToScale) {
  auto d = Display();
  d.latest->street.users.push_back({"car.1", teleop::RoadUserKind::kVehicle, 115, -1.75, 0, 8, 4.5, 1.8});
  const cv::Mat img = DrawStationView(Road(), d, FromSeconds(10.2), BirdsEye("delayed"));
  const double v = kEgoRow - 15 / 0.08;
  EXPECT_TRUE(Near(At(img, 480, v), palette::kTraffic, 2));
  // Across the car: inside at +-8 px, asphalt at +-16 px (its edge at 11.25 px).
  EXPECT_TRUE(Near(At(img, 472, v), palette::kTraffic, 2));
  EXPECT_TRUE(Near(At(img, 488, v), palette::kTraffic, 2));
  EXPECT_TRUE(Near(At(img, 464, v), palette::kAsphalt, 2));
  EXPECT_TRUE(Near(At(img, 496, v), palette::kAsphalt, 2));

  // The same street turned: ego at the origin heading north, the car 15 m north, 5 m west.
  teleop::StationDisplay n;
  n.latest = teleop::StateFrame{};
  n.latest->yaw = std::numbers::pi / 2;
  n.latest->street.users.push_back(
      {"car.1", teleop::RoadUserKind::kVehicle, -5, 15, std::numbers::pi / 2, 8, 4.5, 1.8});
  std::vector<LaneShape> north(1);
  north[0].shape = {Eigen::Vector2d(-3, -100), Eigen::Vector2d(-3, 100)};
  north[0].width_m = 10;
  const cv::Mat turned = DrawStationView(north, n, 0, BirdsEye("delayed"));
  EXPECT_TRUE(Near(At(turned, 480 - 62.5, v), palette::kTraffic, 2));
  EXPECT_TRUE(Near(At(turned, 480 - 62.5 - 16, v), palette::kAsphalt, 2));
}

// The Smith ghost 10 m ahead of the latest frame: its footprint centre (CG + 0.35 m) maps to
// v = 333.2 - 10.35 / 0.08 = 203.8 px; there it is 45 % of smith's colour over asphalt (one
// unit of rounding per channel in the blend). A predicted road user is an outline only: its
// inside stays asphalt.
TEST(StationView, BirdsEyeDrawsTheSmithGhostTranslucentAtThePredictedPose) {
  auto d = Display();
  teleop::StateFrame p = *d.latest;
  p.x += 10;
  p.street.users.push_back({"car.1", teleop::RoadUserKind::kVehicle, 118, 1.75, 0, 8, 4.5, 1.8});
  d.predicted = p;
  const cv::Mat img = DrawStationView(Road(), d, FromSeconds(10.2), BirdsEye("smith"));
  const cv::Scalar ghost = kGhostAlpha * ModeColor("smith") + (1 - kGhostAlpha) * palette::kAsphalt;
  const double v = kEgoRow - 10.35 / 0.08;
  EXPECT_TRUE(Near(At(img, 480, v), ghost, 1.5)) << At(img, 480, v);
  // 1.35 m right of the ghost's centre line (its half width 0.85 m): asphalt.
  EXPECT_TRUE(Near(At(img, 480 + 1.35 / 0.08, v), palette::kAsphalt, 2));
  // The predicted car's centre (18 m ahead, 3.5 m left): asphalt, not filled.
  EXPECT_TRUE(Near(At(img, 480 - 3.5 / 0.08, kEgoRow - 18 / 0.08), palette::kAsphalt, 2));
  // The ego itself (solid) at its centre, 0.35 m ahead of the CG.
  EXPECT_TRUE(Near(At(img, 480, kEgoRow - 0.35 / 0.08), ModeColor("smith"), 2));
}

// SRPT: the target's ring (radius 0.9 m = 11.25 px) in srpt's colour around the target pose.
TEST(StationView, BirdsEyeMarksTheSrptTargetPose) {
  auto d = Display();
  d.target = teleop::PoseCommand{0, 115, -1.75, 0, 10, 0.9};
  const cv::Mat img = DrawStationView(Road(), d, FromSeconds(10.2), BirdsEye("srpt"));
  const double v = kEgoRow - 15 / 0.08;
  EXPECT_TRUE(Near(At(img, 480 - 11.25, v), ModeColor("srpt"), 12)) << At(img, 480 - 11.25, v);
  EXPECT_TRUE(Near(At(img, 480 + 11.25, v), ModeColor("srpt"), 12)) << At(img, 480 + 11.25, v);
}

// The frame-age bar fills age / 500 ms of its width in the age's colour, clamped at 500 ms.
TEST(StationView, DelayBarFillsAgeOverFiveHundredMillisecondsOfItsWidth) {
  for (const double age_ms : {100.0, 200.0, 420.0, 650.0}) {
    auto d = Display();
    const SimTime now = d.latest->capture_time + FromMillis(age_ms);
    const StationViewOptions o = BirdsEye("srpt");
    const cv::Mat img = DrawStationView(Road(), d, now, o);
    const cv::Rect bar = LayoutStationView(o).delay_bar;
    const cv::Scalar c = DelayColor(age_ms);
    int last = -1;
    const int row = bar.y + bar.height / 2;
    for (int u = bar.x; u < bar.br().x; ++u) {
      if (Near(img.at<cv::Vec3b>(row, u), c, 0)) last = u;
    }
    ASSERT_GE(last, bar.x) << age_ms;
    const double expected = std::min(age_ms, 500.0) / 500.0 * bar.width;
    EXPECT_NEAR(last - bar.x + 1, expected, 2.0) << age_ms;
  }
  EXPECT_EQ(DelayColor(149), cv::Scalar(70, 190, 60));
  EXPECT_EQ(DelayColor(150), cv::Scalar(0, 185, 255));
  EXPECT_EQ(DelayColor(300), cv::Scalar(50, 50, 235));
}

// Steer +0.5 (half left): the input row fills from its centre a quarter of its width to the left.
TEST(StationView, SteerGaugeFillsLeftForALeftInput) {
  auto d = Display();
  d.input.steer = 0.5;
  const StationViewOptions o = BirdsEye("delayed");
  const cv::Mat img = DrawStationView(Road(), d, FromSeconds(10.1), o);
  const cv::Rect r = LayoutStationView(o).steer_input;
  const int row = r.y + r.height / 2, mid = r.x + r.width / 2;
  int lo = r.br().x, hi = r.x - 1;
  for (int u = r.x; u < r.br().x; ++u) {
    if (std::abs(u - mid) <= 1) continue;  // the centre tick
    if (!Near(img.at<cv::Vec3b>(row, u), cv::Scalar(78, 78, 78), 0)) {
      lo = std::min(lo, u);
      hi = std::max(hi, u);
    }
  }
  EXPECT_NEAR(lo, mid - 0.25 * r.width, 2.0);
  EXPECT_LE(hi, mid + 1);
}

int CountBannerRed(const cv::Mat& img) {
  int n = 0;
  for (int v = 0; v < img.rows; ++v) {
    for (int u = 0; u < img.cols; ++u) {
      const cv::Vec3b p = img.at<cv::Vec3b>(v, u);
      n += (p[2] > 150 && p[1] < 70 && p[0] < 70) ? 1 : 0;
    }
  }
  return n;
}

// The banner: a red band (86 % of (30, 30, 190)) at least 60 px tall across the whole width;
// nothing of that red without it (srpt's blue ego, a green frame age, no signal).
TEST(StationView, BannerOnlyWhenSet) {
  for (const auto cam : {StationCamera::kChase, StationCamera::kBirdsEye}) {
    StationViewOptions o;
    o.camera = cam;
    o.mode = "srpt";
    const auto d = Display();
    EXPECT_EQ(CountBannerRed(DrawStationView(Road(), d, FromSeconds(10.1), o)), 0);
    o.banner = "CONTROLLER UNPLUGGED - the station sends nothing";
    EXPECT_GT(CountBannerRed(DrawStationView(Road(), d, FromSeconds(10.1), o)), 960 * 60);
  }
}

// Chase: the camera 10 m behind and 5 m above the CG, pitched down to the ground 20 m ahead,
// 75 deg wide, its image the 960 x 476 px view (principal point at (480, 238)). The ground 3 m ahead of
// and 1.3 m beside the CG (inside the ego's 3.5 m lane, seen past its 1.7 m wide box, above the HUD) is
// asphalt; 20 m ahead in the lane too, and a car there is drawn.
TEST(StationView, ChaseShowsTheLaneUnderTheEgo) {
  const auto pixel = [](double xe, double ye) {
    const double pitch = std::atan2(5.0, 30.0), sp = std::sin(pitch), cp = std::cos(pitch);
    const double fpx = 480 / std::tan(37.5 * std::numbers::pi / 180);
    const double x = -ye, y = (xe + 10) * sp - 5 * cp, z = (xe + 10) * cp + 5 * sp;
    return Eigen::Vector2d(480 + fpx * x / z, 238 - fpx * y / z);
  };
  auto d = Display();
  StationViewOptions o;
  o.mode = "delayed";
  const cv::Mat img = DrawStationView(Road(), d, FromSeconds(10.1), o);
  for (const auto& [xe, ye] : {std::pair{3.0, 1.3}, std::pair{3.0, -1.3}, std::pair{20.0, 0.0}}) {
    const auto px = pixel(xe, ye);
    EXPECT_TRUE(Near(At(img, px.x(), px.y()), palette::kAsphalt, 3))
        << xe << " " << ye << " " << px.transpose();
  }
  // Off the road (6 m right of the CG: the road is y in [-3.5, 3.5]): grass.
  const auto grass = pixel(5, -6);
  EXPECT_TRUE(Near(At(img, grass.x(), grass.y()), cv::Scalar(170, 200, 170), 3));
  d.latest->street.users.push_back({"car.1", teleop::RoadUserKind::kVehicle, 120, -1.75, 0, 8, 4.5, 1.8});
  const cv::Mat with_car = DrawStationView(Road(), d, FromSeconds(10.1), o);
  const auto car = pixel(20, 0);  // the car's footprint centre on the ground: hidden by its rear face
  EXPECT_FALSE(Near(At(with_car, car.x(), car.y()), palette::kAsphalt, 3));
}

}  // namespace
}  // namespace teleopsim::render

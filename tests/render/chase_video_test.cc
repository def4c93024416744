// chase.mp4 (src/render/chase_video.h): a short video from synthetic view samples, read back
// with cv::VideoCapture (frame count and size are exact; the pixels are lossy, so they are
// checked on the drawn frame instead).
#include "src/render/chase_video.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/videoio.hpp>

#include "src/render/style.h"

namespace teleopsim::render {
namespace {

std::vector<LaneShape> Road() {
  LaneShape lane;
  // Two points 1 km apart (SUMO's straight edges): drawn though no vertex is near the camera.
  lane.shape = {Eigen::Vector2d(-500, 0), Eigen::Vector2d(500, 0)};
  lane.width_m = 3.5;
  lane.edge_id = "e0";
  return {lane};
}

// 1.5 s at 10 fps: the ego at 10 m/s along x, a car 25 m ahead, a red signal 60 m ahead; the
// station's frame 0.3 s old from the fourth sample on, none before.
std::vector<ViewFrame> Frames() {
  std::vector<ViewFrame> v;
  for (int k = 0; k < 15; ++k) {
    ViewFrame f;
    f.t_s = 0.1 * k;
    f.truth.capture_time = FromSeconds(f.t_s);
    f.truth.x = 10 * f.t_s;
    f.truth.speed = 10;
    f.truth.street.users.push_back(
        {"car.1", teleop::RoadUserKind::kVehicle, f.truth.x + 25, 0, 0, 8, 4.5, 1.8});
    f.truth.street.signal = teleop::SignalAhead{"J1", 'r', 60 - f.truth.x};
    if (k >= 3) {
      teleop::StateFrame s = f.truth;
      s.capture_time = FromSeconds(f.t_s - 0.3);
      s.x -= 3;
      f.station = s;
    }
    f.cmd_speed_mps = 10;
    v.push_back(f);
  }
  return v;
}

bool Near(const cv::Vec3b& p, const cv::Scalar& c, double tol) {
  return std::abs(p[0] - c[0]) <= tol && std::abs(p[1] - c[1]) <= tol && std::abs(p[2] - c[2]) <= tol;
}

int CountNear(const cv::Mat& img, const cv::Scalar& c, double tol) {
  int n = 0;
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.cols; ++u) n += Near(img.at<cv::Vec3b>(v, u), c, tol) ? 1 : 0;
  return n;
}

TEST(ChaseVideo, WritesOneFramePerViewSampleAtTheVideoSize) {
  const auto path = (std::filesystem::temp_directory_path() / "teleopsim_chase_test.mp4").string();
  std::filesystem::remove(path);
  ChaseOptions o;
  o.mode = "srpt";
  WriteChaseVideo(Road(), Frames(), o, path);
  cv::VideoCapture cap(path);
  ASSERT_TRUE(cap.isOpened());
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_WIDTH), 1280);
  EXPECT_EQ(cap.get(cv::CAP_PROP_FRAME_HEIGHT), 480);
  EXPECT_NEAR(cap.get(cv::CAP_PROP_FPS), 10.0, 1e-6);
  int frames = 0;
  cv::Mat m;
  while (cap.read(m)) {
    EXPECT_EQ(m.size(), cv::Size(1280, 480));
    ++frames;
  }
  EXPECT_EQ(frames, 15);
  std::filesystem::remove(path);
}

TEST(ChaseVideo, TruthAndStationHalvesShowWhatTheirFramesHold) {
  ChaseOptions o;
  o.mode = "srpt";
  const auto frames = Frames();
  // Before the first station frame: the right half is the dark "no frame yet" panel.
  const cv::Mat first = DrawChaseFrame(Road(), frames[0], o);
  const cv::Mat left = first(cv::Rect(0, 0, 640, 480)), right = first(cv::Rect(640, 0, 640, 480));
  EXPECT_GT(CountNear(left, palette::kAsphalt, 0), 1000);
  // The ego box (mode colour; its top face unshaded) and the car 25 m ahead (violet; its top
  // face is about 20 x 5 px there) in the left half.
  EXPECT_GT(CountNear(left, ModeColor("srpt"), 3), 200);
  EXPECT_GT(CountNear(left, cv::Scalar(150, 90, 120), 3), 20);
  // The red signal dot, 34 px in from the top right corner.
  EXPECT_TRUE(Near(left.at<cv::Vec3b>(34, 640 - 34), cv::Scalar(40, 40, 220), 5));
  EXPECT_GT(CountNear(right, cv::Scalar(60, 60, 60), 0), 640 * 480 / 2);
  // With a station frame the right half is a street too (asphalt, ego box).
  const cv::Mat later = DrawChaseFrame(Road(), frames[5], o);
  const cv::Mat right5 = later(cv::Rect(640, 0, 640, 480));
  EXPECT_GT(CountNear(right5, palette::kAsphalt, 0), 1000);
  EXPECT_GT(CountNear(right5, ModeColor("srpt"), 3), 200);
}

}  // namespace
}  // namespace teleopsim::render

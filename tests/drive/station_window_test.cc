// StationWindow and RequireDisplay under SDL's dummy video driver (no display needed).
#include "src/drive/station_window.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "common/errors.h"
#include "src/drive/display_check.h"

namespace teleopsim::drive {
namespace {

// Restores an environment variable when it goes out of scope.
class EnvGuard {
 public:
  explicit EnvGuard(const char* name) : name_(name) {
    if (const char* v = std::getenv(name)) old_ = v;
  }
  ~EnvGuard() {
    if (old_)
      setenv(name_, old_->c_str(), 1);
    else
      unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

// A test picture: left half pure red, right half pure blue, one green pixel row at the top.
cv::Mat Picture(int w, int h) {
  cv::Mat m(h, w, CV_8UC3, cv::Scalar(0, 0, 255));
  m(cv::Rect(w / 2, 0, w - w / 2, h)).setTo(cv::Scalar(255, 0, 0));
  m.row(0).setTo(cv::Scalar(0, 255, 0));
  return m;
}

TEST(StationWindow, ShowUnderTheDummyDriver) {
  EnvGuard g("SDL_VIDEODRIVER");
  setenv("SDL_VIDEODRIVER", "dummy", 1);
  StationWindow w("teleopsim drive test", 64, 48);
  EXPECT_EQ(w.RendererName(), "software");  // the dummy driver has no accelerated renderer
  const cv::Mat pic = Picture(64, 48);
  w.Show(pic);
  EXPECT_EQ(w.FramesShown(), 1);
  EXPECT_EQ(w.TextureSize(), cv::Size(64, 48));
  // The picture at the window's size reads back pixel for pixel (no scaling: same size), in
  // BGR order (SDL_PIXELFORMAT_BGR24 is OpenCV's byte order).
  const cv::Mat back = w.ReadBack();
  ASSERT_EQ(back.size(), pic.size());
  EXPECT_EQ(cv::norm(back, pic, cv::NORM_INF), 0.0);

  // A new size re-creates the texture; a non-continuous picture (an ROI) uploads by its step.
  const cv::Mat big = Picture(200, 48);
  const cv::Mat roi = big(cv::Rect(68, 0, 64, 48));
  ASSERT_FALSE(roi.isContinuous());
  w.Show(Picture(32, 24));
  EXPECT_EQ(w.TextureSize(), cv::Size(32, 24));
  w.Show(roi);
  EXPECT_EQ(w.TextureSize(), cv::Size(64, 48));
  EXPECT_EQ(cv::norm(w.ReadBack(), roi, cv::NORM_INF), 0.0);
  EXPECT_EQ(w.FramesShown(), 3);
}

TEST(StationWindow, LetterboxedWhenTheAspectDiffers) {
  EnvGuard g("SDL_VIDEODRIVER");
  setenv("SDL_VIDEODRIVER", "dummy", 1);
  StationWindow w("teleopsim drive test", 100, 50);
  w.Show(cv::Mat(50, 50, CV_8UC3, cv::Scalar(255, 255, 255)));  // square picture in a 2:1 window
  const cv::Mat back = w.ReadBack();
  ASSERT_EQ(back.size(), cv::Size(100, 50));
  EXPECT_EQ(back.at<cv::Vec3b>(25, 50), cv::Vec3b(255, 255, 255));  // centre: the picture
  EXPECT_EQ(back.at<cv::Vec3b>(25, 5), cv::Vec3b(0, 0, 0));         // bars: black
  EXPECT_EQ(back.at<cv::Vec3b>(25, 94), cv::Vec3b(0, 0, 0));
}

TEST(DisplayCheck, MissingDisplayCases) {
  EXPECT_NE(MissingDisplay(nullptr, nullptr, nullptr), "");
  EXPECT_NE(MissingDisplay(nullptr, "", ""), "");  // set but empty counts as unset
  EXPECT_EQ(MissingDisplay(nullptr, ":0", nullptr), "");
  EXPECT_EQ(MissingDisplay(nullptr, nullptr, "wayland-0"), "");
  EXPECT_NE(MissingDisplay("x11", nullptr, "wayland-0"), "");
  EXPECT_NE(MissingDisplay("wayland", ":0", nullptr), "");
  EXPECT_EQ(MissingDisplay("dummy", nullptr, nullptr), "");
  EXPECT_EQ(MissingDisplay("offscreen", nullptr, nullptr), "");
}

TEST(DisplayCheck, RequireDisplayWithoutDisplayThrowsOneLine) {
  EnvGuard g1("SDL_VIDEODRIVER"), g2("DISPLAY"), g3("WAYLAND_DISPLAY");
  unsetenv("SDL_VIDEODRIVER");
  unsetenv("DISPLAY");
  unsetenv("WAYLAND_DISPLAY");
  try {
    RequireDisplay();
    ADD_FAILURE() << "no error without DISPLAY";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos);
    EXPECT_EQ(what.rfind("drive: DISPLAY: not set", 0), 0u) << what;
    EXPECT_NE(what.find("xvfb-run"), std::string::npos) << what;
  }
  setenv("SDL_VIDEODRIVER", "dummy", 1);
  EXPECT_NO_THROW(RequireDisplay());
}

}  // namespace
}  // namespace teleopsim::drive

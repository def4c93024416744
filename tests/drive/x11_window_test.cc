// The station window and the display check on a real X server: the private Xvfb of the ctest
// fixture xvfb_display (tools/xvfb-local; label `drive`, tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <opencv2/core.hpp>
#include <string>

#include "common/errors.h"
#include "src/drive/display_check.h"
#include "src/drive/station_window.h"

namespace teleopsim::drive {
namespace {

class X11Test : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* dir = std::getenv("TELEOPSIM_XVFB_DIR");
    ASSERT_NE(dir, nullptr) << "run through ctest -L drive (the xvfb_display fixture)";
    std::ifstream in(std::string(dir) + "/display");
    ASSERT_TRUE(std::getline(in, display_)) << "no " << dir << "/display: did tools/xvfb-local up run?";
    setenv("DISPLAY", display_.c_str(), 1);
    setenv("SDL_VIDEODRIVER", "x11", 1);
  }
  std::string display_;
};

TEST_F(X11Test, RequireDisplayPasses) { EXPECT_NO_THROW(RequireDisplay()) << display_; }

TEST_F(X11Test, NoServerOnTheDisplayIsOneLine) {
  setenv("DISPLAY", ":987", 1);  // no server there (Xvfb -displayfd picked a low free number)
  try {
    RequireDisplay();
    ADD_FAILURE();
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos);
    EXPECT_EQ(what.rfind("drive: DISPLAY: SDL's video does not start with DISPLAY=:987: ", 0), 0u) << what;
  }
}

TEST_F(X11Test, ShowAndReadBack) {
  StationWindow w("teleopsim drive x11 test", 80, 60);
  cv::Mat pic(60, 80, CV_8UC3, cv::Scalar(10, 20, 200));
  pic(cv::Rect(40, 0, 40, 60)).setTo(cv::Scalar(200, 30, 5));
  for (int i = 0; i < 3; ++i) w.Show(pic);
  EXPECT_EQ(w.FramesShown(), 3);
  const cv::Mat back = w.ReadBack();
  ASSERT_EQ(back.size(), pic.size()) << w.RendererName();
  // Exact: the same size (no scaling) and an 8-bit-per-channel X visual (Xvfb -screen 24 bit).
  EXPECT_EQ(cv::norm(back, pic, cv::NORM_INF), 0.0) << w.RendererName();
}

}  // namespace
}  // namespace teleopsim::drive

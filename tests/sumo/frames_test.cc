#include "src/sumo/frames.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace teleopsim::sumo {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-12;  // round-off only: a few trig evaluations on O(10 m) values

// Hand-worked: CG at (10, 20), d = 2.3 m (vehicle/params.h cg_to_front_bumper_m).
TEST(FramesTest, CardinalHeadings) {
  const double d = 2.3;
  struct Case {
    double yaw, bx, by, angle;
  };
  const Case cases[] = {
      {0.0, 12.3, 20.0, 90.0},        // east: bumper 2.3 m east, angle 90 - 0 = 90
      {kPi / 2, 10.0, 22.3, 0.0},     // north: angle 90 - 90 = 0
      {kPi, 7.7, 20.0, 270.0},        // west: 90 - 180 = -90 -> 270
      {-kPi / 2, 10.0, 17.7, 180.0},  // south: 90 + 90 = 180
  };
  for (const Case& c : cases) {
    const SumoPose s = CgToSumo({10.0, 20.0, c.yaw}, d);
    EXPECT_NEAR(s.x, c.bx, kTol) << c.yaw;
    EXPECT_NEAR(s.y, c.by, kTol) << c.yaw;
    EXPECT_NEAR(s.angle_deg, c.angle, 1e-10) << c.yaw;
  }
}

TEST(FramesTest, ObliqueHeadingAndWrap) {
  // yaw = 30 deg CCW from east: angle 90 - 30 = 60; bumper (10 + 2.3 cos 30, 20 + 2.3 sin 30)
  // = (10 + 1.99186, 20 + 1.15).
  const SumoPose s = CgToSumo({10.0, 20.0, kPi / 6}, 2.3);
  EXPECT_NEAR(s.x, 11.991858428704209, kTol);
  EXPECT_NEAR(s.y, 21.15, kTol);
  EXPECT_NEAR(s.angle_deg, 60.0, 1e-10);
  // yaw = 135 deg: 90 - 135 = -45 -> 315 (north-west).
  EXPECT_NEAR(YawToSumoAngleDeg(3 * kPi / 4), 315.0, 1e-10);
  // A yaw beyond 2 pi wraps: 2 pi + 30 deg is still angle 60.
  EXPECT_NEAR(YawToSumoAngleDeg(2 * kPi + kPi / 6), 60.0, 1e-10);
  // And back: 315 -> -225 deg -> 135 deg; 270 -> -180 deg -> +180 deg (range (-pi, pi]).
  EXPECT_NEAR(SumoAngleDegToYaw(315.0), 3 * kPi / 4, kTol);
  EXPECT_NEAR(SumoAngleDegToYaw(270.0), kPi, kTol);
  EXPECT_NEAR(SumoAngleDegToYaw(0.0), kPi / 2, kTol);
}

TEST(FramesTest, RoundTripIsIdentity) {
  for (int i = -36; i <= 36; ++i) {
    const PlanarPose cg{-3.5 + i, 100.25 - 2 * i, i * 10.0 * kPi / 180.0 + 0.001};
    const PlanarPose back = SumoToCg(CgToSumo(cg, 2.3), 2.3);
    EXPECT_NEAR(back.x, cg.x, 1e-9);
    EXPECT_NEAR(back.y, cg.y, 1e-9);
    EXPECT_NEAR(std::remainder(back.yaw - cg.yaw, 2 * kPi), 0.0, 1e-12);
    EXPECT_GT(back.yaw, -kPi);
    EXPECT_LE(back.yaw, kPi);
  }
}

// A background vehicle: SUMO front bumper at (100, 50), angle 180 (driving south), length
// 4.5 m: its footprint centre is 2.25 m north of the bumper.
TEST(FramesTest, BackgroundVehicleCentre) {
  const PlanarPose c = SumoToCg({100.0, 50.0, 180.0}, 0.5 * 4.5);
  EXPECT_NEAR(c.x, 100.0, kTol);
  EXPECT_NEAR(c.y, 52.25, kTol);
  EXPECT_NEAR(c.yaw, -kPi / 2, kTol);
}

}  // namespace
}  // namespace teleopsim::sumo

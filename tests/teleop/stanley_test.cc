// Stanley operator (paper eq. stanley) with hand-worked values.
#include "teleop/stanley.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace teleopsim::teleop {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kLf = 1.515;
// Straight polylines are exact after resampling: only round-off remains.
constexpr double kStraightTol = 1e-12;
// On a resampled circle of R = 20 m at 0.25 m spacing the chord sagitta is
// h^2 / (8R) = 3.9e-4 m and the interpolated heading is second-order accurate (~1e-4 rad).
constexpr double kArcTol = 1e-3;

ReferencePath Line(Eigen::Vector2d a, Eigen::Vector2d b) { return ReferencePath::FromPolyline({a, b}); }

TEST(Stanley, OffsetLeftOfAStraightPathSteersRight) {
  const ReferencePath path = Line({0, 0}, {100, 0});
  StanleyOperator op(&path);
  // Front axle 1 m left, aligned, 5 m/s: delta = 0 + atan(0.7 * (-1) / 5) = -0.1390959 rad.
  EXPECT_NEAR(op.Steer(10, 1, 0, 5), -0.1390959414820713, kStraightTol);
  EXPECT_NEAR(op.last_cross_track_error(), -1.0, kStraightTol);
  // Mirror: 1 m right steers left by the same amount.
  op.Reset();
  EXPECT_NEAR(op.Steer(10, -1, 0, 5), 0.1390959414820713, kStraightTol);
}

TEST(Stanley, ALateralOffsetShiftsTheSteeredLine) {
  // The operator's nudge (teleop/traffic_operator.h): on the path with the line 1 m to the right
  // it steers as a car 1 m left of the path does; 1 m left of the path on that line, straight.
  const ReferencePath path = Line({0, 0}, {100, 0});
  StanleyOperator op(&path);
  EXPECT_NEAR(op.Steer(10, 0, 0, 5, -1.0), -0.1390959414820713, kStraightTol);
  op.Reset();
  EXPECT_NEAR(op.Steer(10, 1, 0, 5, 1.0), 0.0, kStraightTol);
}

TEST(Stanley, HeadingErrorSteersBack) {
  const ReferencePath path = Line({0, 0}, {100, 0});
  StanleyOperator op(&path, StanleyParams{.lf_m = 0.0});  // CG = front axle: heading term alone
  EXPECT_NEAR(op.Steer(10, 0, 0.1, 5), -0.1, kStraightTol);
  EXPECT_NEAR(op.last_heading_error(), -0.1, kStraightTol);
}

TEST(Stanley, CrossTrackErrorIsTakenAtTheFrontAxle) {
  const ReferencePath path = Line({0, 0}, {100, 0});
  StanleyOperator op(&path);
  // CG on the path, yawed 0.2 rad left: the front axle is lf sin(0.2) = 0.30099 m left, so
  // delta = -0.2 + atan(0.7 * (-0.30099) / 5) = -0.2421129 rad.
  EXPECT_NEAR(op.Steer(10, 0, 0.2, 5), -0.2421128517821648, kStraightTol);
  EXPECT_NEAR(op.last_projection().s, 10 + kLf * std::cos(0.2), kStraightTol * 100);
}

TEST(Stanley, SaturatesAtDeltaMax) {
  const ReferencePath path = Line({0, 0}, {100, 0});
  StanleyOperator op(&path);
  const double max = 25.0 * kPi / 180.0;
  EXPECT_DOUBLE_EQ(op.Steer(10, 5, 0, 1), -max);  // atan(-3.5) = -74 deg -> -25 deg
  EXPECT_DOUBLE_EQ(op.Steer(10, -5, 0, 1), max);
  EXPECT_DOUBLE_EQ(op.Steer(10, 0, -1.0, 5), max);  // heading error 1 rad alone
}

TEST(Stanley, SpeedFloorKeepsTheGainFiniteAtStandstill) {
  const ReferencePath path = Line({0, 0}, {100, 0});
  StanleyOperator op(&path);
  // V = 0 -> V_floor = 1 m/s: delta = atan(-0.7 * 0.5 / 1) = -0.3366748 rad.
  EXPECT_NEAR(op.Steer(10, 0.5, 0, 0.0), -0.33667481938672716, kStraightTol);
}

TEST(Stanley, HeadingErrorIsWrappedAcrossPi) {
  const ReferencePath path = Line({100, 0}, {0, 0});  // heading pi (westwards)
  StanleyOperator op(&path, StanleyParams{.lf_m = 0.0});
  // yaw = -pi + 0.05 is 0.05 rad counter-clockwise of west: steer right by 0.05.
  EXPECT_NEAR(op.Steer(50, 0, -kPi + 0.05, 5), -0.05, 1e-12);
}

TEST(Stanley, OnAnArcInsideTheCurve) {
  // Counter-clockwise circle, R = 20 m, centre (0, 0), from angle 0 to pi.
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i <= 400; ++i) {
    const double a = kPi * i / 400.0;
    pts.emplace_back(20 * std::cos(a), 20 * std::sin(a));
  }
  const ReferencePath path = ReferencePath::FromPolyline(pts);
  StanleyOperator op(&path);
  // Front axle at angle 1 rad, radius 19.5 m (0.5 m left, inside), yaw along the tangent:
  // psi_e = 0, e = -0.5: delta = atan(-0.7 * 0.5 / 5) = -0.0698860 rad.
  const double phi = 1.0, yaw = phi + kPi / 2;
  const double fx = 19.5 * std::cos(phi), fy = 19.5 * std::sin(phi);
  EXPECT_NEAR(op.Steer(fx - kLf * std::cos(yaw), fy - kLf * std::sin(yaw), yaw, 5), -0.0698860016346425,
              kArcTol);
  EXPECT_NEAR(op.last_projection().s, 20 * phi, 0.01);
}

TEST(Stanley, SearchHintKeepsTheProjectionOnTheCurrentBranch) {
  // Hairpin: east along y = 0 to x = 50, half circle of radius 2 to (50, 4), west along y = 4.
  std::vector<Eigen::Vector2d> pts{{0, 0}, {50, 0}};
  for (int i = 1; i < 40; ++i) {
    const double a = -kPi / 2 + kPi * i / 40.0;
    pts.emplace_back(50 + 2 * std::cos(a), 2 + 2 * std::sin(a));
  }
  pts.emplace_back(50, 4);
  pts.emplace_back(0, 4);
  const ReferencePath path = ReferencePath::FromPolyline(pts);
  StanleyOperator op(&path, StanleyParams{.lf_m = 0.0});
  op.Steer(9, 0, 0, 5);  // on the first branch: hint s ~ 9
  // At (10, 2.2) the second branch (1.8 m away) is closer than the first (2.2 m); the hint
  // keeps the projection on the branch the car is driving on.
  op.Steer(10, 2.2, 0, 5);
  EXPECT_NEAR(op.last_projection().s, 10, 0.01);
  EXPECT_NEAR(op.last_projection().lateral, 2.2, 1e-9);
  op.Reset();
  op.Steer(10, 2.2, 0, 5);
  EXPECT_GT(op.last_projection().s, 56);  // without the hint: the nearest, wrong branch
}

}  // namespace
}  // namespace teleopsim::teleop

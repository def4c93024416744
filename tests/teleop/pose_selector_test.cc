// Look-ahead pose selector (paper Section III) with hand-worked values.
#include "teleop/pose_selector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace teleopsim::teleop {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kStraightTol = 1e-9;  // exact geometry, round-off only
// Resampled circle R = 20 m at 0.25 m chords: a point 0.3 m inside projects onto a chord
// tilted by up to half the chord angle (0.25/20/2 = 6.25e-3 rad) against the tangent, which
// moves its s by up to 0.3 * 6.25e-3 = 1.9 mm (1.2 mm here); 3 mm covers it. Heading ~1e-4 rad.
constexpr double kArcTol = 3e-3;

StateFrame Frame(SimTime t_c, double x, double y, double yaw, double v) {
  StateFrame f;
  f.capture_time = t_c;
  f.x = x;
  f.y = y;
  f.yaw = yaw;
  f.speed = v;
  return f;
}

ReferencePath Circle() {  // counter-clockwise, R = 20 m about the origin, angle 0 .. pi
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i <= 400; ++i) pts.emplace_back(20 * std::cos(kPi * i / 400), 20 * std::sin(kPi * i / 400));
  return ReferencePath::FromPolyline(pts);
}

TEST(PoseSelector, StraightPathLooksAheadByVTimesTheTotalDelayAndHorizon) {
  const ReferencePath path = ReferencePath::FromPolyline({{0, 0}, {100, 0}});
  LookAheadPoseSelector sel(&path);
  // Frame captured at 1.0 s, received/used at 1.2 s: tau2 = 0.2 s. V = 5 m/s:
  // L = 5 (0.2 + 0.06 + 1.0) = 6.3 m; the delayed pose projects to s = 10 (its 0.5 m
  // lateral offset does not move s): target (16.3, 0), heading 0.
  const PoseCommand c = sel.Select(Frame(1'000'000, 10, 0.5, 0.05, 5), 1'200'000, 5.56, 0.9);
  EXPECT_NEAR(c.x, 16.3, kStraightTol);
  EXPECT_NEAR(c.y, 0.0, kStraightTol);
  EXPECT_NEAR(c.yaw, 0.0, kStraightTol);
  EXPECT_NEAR(sel.last_lookahead_m(), 6.3, kStraightTol);
  EXPECT_EQ(c.send_time, 1'200'000);
  EXPECT_DOUBLE_EQ(c.speed_ref_mps, 5.56);
  EXPECT_DOUBLE_EQ(c.mu_cons, 0.9);
  // The same frame used 100 ms later (no newer frame yet): tau2 = 0.3 s, L = 6.8 m.
  EXPECT_NEAR(sel.Select(Frame(1'000'000, 10, 0.5, 0.05, 5), 1'300'000, 5.56, 0.9).x, 16.8, kStraightTol);
}

TEST(PoseSelector, ArcTargetLiesOnTheArcWithTheTangentHeading) {
  const ReferencePath path = Circle();
  LookAheadPoseSelector sel(&path);
  // Delayed pose at angle 0.5 rad (s = 10 m), 0.3 m inside; V = 4 m/s, tau2 = 0.24 s:
  // L = 4 (0.24 + 0.06 + 1) = 5.2 m -> s* = 15.2 m, angle 0.76 rad:
  // (20 cos 0.76, 20 sin 0.76) = (14.495, 13.780), heading 0.76 + pi/2 = 2.3308 rad.
  const double a = 0.5;
  const PoseCommand c =
      sel.Select(Frame(0, 19.7 * std::cos(a), 19.7 * std::sin(a), a + kPi / 2, 4), 240'000, 5.56, 0.25);
  EXPECT_NEAR(c.x, 20 * std::cos(0.76), kArcTol);
  EXPECT_NEAR(c.y, 20 * std::sin(0.76), kArcTol);
  EXPECT_NEAR(c.yaw, 0.76 + kPi / 2, kArcTol);
  EXPECT_DOUBLE_EQ(c.mu_cons, 0.25);
}

TEST(PoseSelector, MinimumLookaheadAtStandstill) {
  const ReferencePath path = ReferencePath::FromPolyline({{0, 0}, {100, 0}});
  LookAheadPoseSelector sel(&path);
  // V = 0: V (tau2 + tau1 + T) = 0 < L_min = 3 m -> target at s = 10 + 3.
  EXPECT_NEAR(sel.Select(Frame(0, 10, 0, 0, 0), 200'000, 5.56, 0.9).x, 13.0, kStraightTol);
}

TEST(PoseSelector, ReferenceSpeedOptionUsesVRef) {
  const ReferencePath path = ReferencePath::FromPolyline({{0, 0}, {100, 0}});
  PoseSelectorConfig cfg;
  cfg.speed_source = PoseSelectorConfig::SpeedSource::kReference;
  LookAheadPoseSelector sel(&path, cfg);
  // V_ref = 5.5 m/s, tau2 = 0.2 s: L = 5.5 * 1.26 = 6.93 m whatever the received speed.
  EXPECT_NEAR(sel.Select(Frame(0, 10, 0, 0, 1.0), 200'000, 5.5, 0.9).x, 16.93, kStraightTol);
}

TEST(PoseSelector, TargetIsClampedAtThePathEnd) {
  const ReferencePath path = ReferencePath::FromPolyline({{0, 0}, {100, 0}});
  LookAheadPoseSelector sel(&path);
  const PoseCommand c = sel.Select(Frame(0, 97, 0, 0, 5), 200'000, 5.56, 0.9);
  EXPECT_NEAR(c.x, 100.0, kStraightTol);
  EXPECT_TRUE(sel.at_path_end());
}

}  // namespace
}  // namespace teleopsim::teleop

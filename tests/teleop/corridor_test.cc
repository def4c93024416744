// The leader in the path corridor (teleop/corridor.h) on hand-placed road users.
#include "teleop/corridor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace teleopsim::teleop {
namespace {

// Straight paths resample exactly; projections of corners are exact to round-off. Gaps are
// read off a 0.25 m sampled path with linear interpolation: exact on a straight line.
constexpr double kTol = 1e-9;

RoadUser Car(const char* id, double x, double y, double yaw, double v) {
  return RoadUser{id, RoadUserKind::kVehicle, x, y, yaw, v, 4.0, 1.8};
}

TEST(Corridor, NearestUserInTheBandIsTheLeaderWithBumperGapAndPathSpeed) {
  const ReferencePath path = ReferencePath::FromPolyline({{0, 0}, {200, 0}});
  CorridorConfig c;  // half width 1.15 m
  // Ego CG at s = 10, front bumper 2.3 m ahead at 12.3. A car centred at x = 30 (rear at 28)
  // and a nearer one at 20 (rear 18) but 3 m to the left (right edge at 2.1 > 1.15: outside).
  const auto leader =
      LeaderInCorridor(path, 10.0, 2.3, {Car("far", 30, 0.5, 0, 5), Car("aside", 20, 3.0, 0, 0)}, c);
  ASSERT_TRUE(leader);
  EXPECT_EQ(leader->id, "far");
  EXPECT_NEAR(leader->gap_m, 28.0 - 12.3, kTol);
  EXPECT_NEAR(leader->speed_mps, 5.0, kTol);
}

TEST(Corridor, AUserWhoseEdgeReachesTheBandCountsAndOneJustOutsideDoesNot) {
  const ReferencePath path = ReferencePath::FromPolyline({{0, 0}, {200, 0}});
  CorridorConfig c;
  c.half_width_m = 1.15;
  // Centre 2.0 m left, half width 0.9: right edge at 1.1 < 1.15 -> in.
  EXPECT_TRUE(LeaderInCorridor(path, 0.0, 2.3, {Car("in", 20, 2.0, 0, 0)}, c));
  // Centre 2.1 m left: right edge at 1.2 > 1.15 -> out.
  EXPECT_FALSE(LeaderInCorridor(path, 0.0, 2.3, {Car("out", 20, 2.1, 0, 0)}, c));
}

TEST(Corridor, ACarCrossingThePathIsALeaderWithNoSpeedAlongIt) {
  const ReferencePath path = ReferencePath::FromPolyline({{0, 0}, {200, 0}});
  // Crossing at right angles at x = 40: its footprint spans x in [39.1, 40.9].
  const auto leader =
      LeaderInCorridor(path, 10.0, 2.3, {Car("cross", 40, 0, std::numbers::pi / 2, 10)}, CorridorConfig{});
  ASSERT_TRUE(leader);
  EXPECT_NEAR(leader->gap_m, 39.1 - 12.3, kTol);
  EXPECT_NEAR(leader->speed_mps, 0.0, 1e-12);
}

TEST(Corridor, UsersBehindTheFrontBumperOrBeyondRangeAreIgnored) {
  const ReferencePath path = ReferencePath::FromPolyline({{0, 0}, {300, 0}});
  CorridorConfig c;
  c.range_m = 50.0;
  // Behind: rear at 3 < front bumper 12.3. Beyond range: gap 70 m.
  EXPECT_FALSE(LeaderInCorridor(path, 10.0, 2.3, {Car("behind", 5, 0, 0, 0), Car("far", 84.3, 0, 0, 0)}, c));
}

TEST(Corridor, ACarAlreadyPassedIsNotProjectedAhead) {
  // The paper track's case: the parked car 33 m behind the ego, on the same line. A search
  // window placed ahead of the ego must not find it there.
  const ReferencePath path = ReferencePath::FromPolyline({{0, 0}, {300, 0}});
  EXPECT_FALSE(LeaderInCorridor(path, 100.0, 2.3, {Car("passed", 67, 0, 0, 0)}, CorridorConfig{}));
}

TEST(Corridor, TheReferenceSwervingAroundAParkedCarLeavesItOutside) {
  // The path jogs 3.5 m left between x = 20 and 60 (a double lane change) around a car
  // parked on the original centre line at x = 40: it is no leader there.
  const ReferencePath path =
      ReferencePath::FromPolyline({{0, 0}, {20, 0}, {30, 3.5}, {50, 3.5}, {60, 0}, {200, 0}});
  const auto leader = LeaderInCorridor(path, 31.0, 2.3, {Car("parked", 40, 0, 0, 0)}, CorridorConfig{});
  EXPECT_FALSE(leader);
}

// The room a leader drives off into (clearance_gap_m): its footprint swept drive_off_m (5 m)
// ahead along its own heading, where that sweep is inside the corridor.
TEST(Corridor, TheClearanceGapOfACarAheadInTheEgosDirectionOrCrossingIsItsGap) {
  const ReferencePath path = ReferencePath::FromPolyline({{0, 0}, {200, 0}});
  const auto ahead = LeaderInCorridor(path, 10.0, 2.3, {Car("ahead", 30, 0, 0, 0)}, CorridorConfig{});
  ASSERT_TRUE(ahead);
  EXPECT_NEAR(ahead->clearance_gap_m, ahead->gap_m, kTol);
  // Crossing at right angles: the sweep leaves the corridor sideways at the same arc length.
  const auto cross =
      LeaderInCorridor(path, 10.0, 2.3, {Car("cross", 40, 0, std::numbers::pi / 2, 0)}, CorridorConfig{});
  ASSERT_TRUE(cross);
  EXPECT_NEAR(cross->clearance_gap_m, 39.1 - 12.3, kTol);
}

TEST(Corridor, ACarFacingTheEgoIsKeptADriveOffLengthFurtherAway) {
  // Centred at x = 30 facing -x: its front bumper (the nearest corner) at 28, the room it drives
  // off into reaches 5 m nearer, to 23. The gap stays the physical one (the safety record's).
  const ReferencePath path = ReferencePath::FromPolyline({{0, 0}, {200, 0}});
  const auto facing =
      LeaderInCorridor(path, 10.0, 2.3, {Car("facing", 30, 0.5, std::numbers::pi, 0)}, CorridorConfig{});
  ASSERT_TRUE(facing);
  EXPECT_NEAR(facing->gap_m, 28.0 - 12.3, kTol);
  EXPECT_NEAR(facing->clearance_gap_m, 23.0 - 12.3, kTol);
  // Closer than the drive-off length: the ego is already in its room, clearance gap 0.
  const auto close =
      LeaderInCorridor(path, 10.0, 2.3, {Car("close", 17, 0, std::numbers::pi, 0)}, CorridorConfig{});
  ASSERT_TRUE(close);
  EXPECT_NEAR(close->gap_m, 15.0 - 12.3, kTol);
  EXPECT_EQ(close->clearance_gap_m, 0.0);
  // drive_off_m = 0 turns it off.
  CorridorConfig off;
  off.drive_off_m = 0.0;
  const auto plain = LeaderInCorridor(path, 10.0, 2.3, {Car("facing", 30, 0.5, std::numbers::pi, 0)}, off);
  ASSERT_TRUE(plain);
  EXPECT_NEAR(plain->clearance_gap_m, plain->gap_m, kTol);
}

}  // namespace
}  // namespace teleopsim::teleop

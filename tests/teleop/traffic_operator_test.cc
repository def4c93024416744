// The operator's longitudinal law (teleop/traffic_operator.h): hand-worked IDM values, the
// reaction time, stopping for red on a point-mass car, the amber rule and gap acceptance.
#include "teleop/traffic_operator.h"

#include <gtest/gtest.h>

#include <cmath>

namespace teleopsim::teleop {
namespace {

constexpr double kCmdPeriod = 1.0 / 30.0;
constexpr SimTime kCmdTick = 33'333;
constexpr double kCgToFront = 2.3;

TrafficOperatorParams Traffic() {
  TrafficOperatorParams p;
  p.law = Longitudinal::kTraffic;
  return p;
}

ReferencePath Straight() { return ReferencePath::FromPolyline({{0, 0}, {1000, 0}}); }

TEST(TrafficOperator, CruiseCommandsVrefWhateverTheStreetShows) {
  const ReferencePath path = Straight();
  TrafficOperatorParams p;  // law = cruise
  LongitudinalOperator op(&path, p, 8.0, kCgToFront, kCmdPeriod);
  StreetView street;
  street.signal = SignalAhead{"J", 'r', 5.0};
  street.users.push_back({"lead", RoadUserKind::kVehicle, 20, 0, 0, 0, 4, 1.8});
  EXPECT_EQ(op.Command(0, 10, 0, 8.0, street), 8.0);
  EXPECT_EQ(op.accel_cmd(), 0.0);
  EXPECT_EQ(op.reason(), LongitudinalReason::kCruise);
}

TEST(TrafficOperator, IdmAccelerationMatchesHandWorkedValues) {
  const ReferencePath path = Straight();
  LongitudinalOperator op(&path, Traffic(), 10.0, kCgToFront, kCmdPeriod);
  // v = v0 = 10 behind a leader at the same speed, 20 m: s* = 2 + 10 * 1.6 = 18,
  // a = 0.73 (1 - 1 - (18 / 20)^2) = -0.5913.
  EXPECT_NEAR(op.IdmAccel(10, 20, 10, 2), -0.73 * 0.81, 1e-12);
  // v = 5 closing on a standing obstacle 30 m ahead: s* = 2 + 8 + 25 / (2 sqrt(0.73 * 1.67)),
  // a = 0.73 (1 - 0.5^4 - (s* / 30)^2).
  const double s_star = 2 + 8 + 25 / (2 * std::sqrt(0.73 * 1.67));
  EXPECT_NEAR(op.IdmAccel(5, 30, 0, 2), 0.73 * (1 - 0.0625 - (s_star / 30) * (s_star / 30)), 1e-12);
}

TEST(TrafficOperator, ARedLightChangesTheCommandOnlyAfterTheReactionTime) {
  const ReferencePath path = Straight();
  LongitudinalOperator op(&path, Traffic(), 10.0, kCgToFront, kCmdPeriod);
  StreetView street;
  street.signal = SignalAhead{"J", 'r', 30.0};
  // At v = v0 with no obstacle the IDM is 0; the red at 30 m asks for braking from t = 0, but
  // the reaction time (0.7 s) keeps the applied acceleration at 0 till then: the command ticks
  // at 0, 33.333 ms, ..., 699.993 ms (22 of them) are all before 0.7 s.
  SimTime t = 0;
  for (int k = 0; k < 22; ++k, t += kCmdTick) {
    EXPECT_EQ(op.Command(t, 0, 0, 10.0, street), 10.0) << "tick " << k;
    EXPECT_EQ(op.accel_cmd(), 0.0);
  }
  op.Command(t, 0, 0, 10.0, street);  // 733.326 ms: the decision of t = 0 is applied now
  EXPECT_LT(op.accel_cmd(), -1.0);
  EXPECT_EQ(op.reason(), LongitudinalReason::kRed);
  EXPECT_LT(op.v_cmd(), 10.0);
}

// A point mass that does what the pedal says: v' = a_cmd (the car's cruise PI is tested in
// vehicle/), position of the front bumper x + 2.3.
struct PointCar {
  double x = 0, v = 0;
  void Step(double a, double dt) {
    v = std::max(0.0, v + a * dt);
    x += v * dt;
  }
};

TEST(TrafficOperator, StopsBeforeARedStopLineAndHoldsThere) {
  const ReferencePath path = Straight();
  LongitudinalOperator op(&path, Traffic(), 8.0, kCgToFront, kCmdPeriod);
  PointCar car{0.0, 8.0};
  const double line = 80.0;
  double min_remaining = 1e9;
  SimTime t = 0;
  for (int k = 0; k < 30 * 60; ++k, t += kCmdTick) {
    StreetView street;
    street.signal = SignalAhead{"J", 'r', line - (car.x + kCgToFront)};
    op.Command(t, car.x, 0, car.v, street);
    car.Step(op.accel_cmd(), kCmdPeriod);
    min_remaining = std::min(min_remaining, line - (car.x + kCgToFront));
  }
  // Stops before the line: at most s0_stop + hold gap = 6 m short of it, never past it.
  EXPECT_GT(min_remaining, 0.0);
  EXPECT_LT(min_remaining, 6.0);
  EXPECT_NEAR(car.v, 0.0, 1e-9);
  EXPECT_EQ(op.v_cmd(), 0.0);
}

TEST(TrafficOperator, AmberStopsWhenComfortableAndGoesOtherwise) {
  const ReferencePath path = Straight();
  // v = 10: the comfortable stopping distance is 100 / (2 * 1.67) = 29.9 m.
  for (const auto& [distance, stops] : {std::pair{40.0, true}, std::pair{20.0, false}}) {
    TrafficOperatorParams p = Traffic();
    p.reaction_s = 0.0;
    LongitudinalOperator op(&path, p, 10.0, kCgToFront, kCmdPeriod);
    StreetView street;
    street.signal = SignalAhead{"J", 'y', distance};
    op.Command(0, 0, 0, 10.0, street);
    if (stops) {
      EXPECT_EQ(op.reason(), LongitudinalReason::kAmber) << distance;
      EXPECT_LT(op.accel_cmd(), 0.0);
    } else {
      EXPECT_EQ(op.reason(), LongitudinalReason::kFree) << distance;
      EXPECT_EQ(op.accel_cmd(), 0.0);
    }
  }
}

TEST(TrafficOperator, YieldsToAFoeInsideTheCriticalGapOnly) {
  const ReferencePath path = Straight();
  TrafficOperatorParams p = Traffic();
  p.reaction_s = 0.0;
  // Foe at 13.9 m/s: 50 m away is 3.6 s (< 6.5 s: yield); 95 m away is 6.83 s (go).
  for (const auto& [foe_distance, yields] : {std::pair{50.0, true}, std::pair{95.0, false}}) {
    LongitudinalOperator op(&path, p, 8.0, kCgToFront, kCmdPeriod);
    StreetView street;
    street.yield = YieldAhead{"C", 15.0, {{"major.3", foe_distance, 13.9, false}}};
    op.Command(0, 0, 0, 8.0, street);
    EXPECT_EQ(op.reason() == LongitudinalReason::kYield, yields) << foe_distance;
  }
}

// The steer to give back: on a straight (steady-state steer 0) with the wheel at 0.4 rad the
// curve speed caps v0' at 0.7 * 10 deg/s * 5 m / 0.4 = 1.527 m/s, so the operator brakes from
// 5 m/s; with the wheel straight it keeps 5 m/s. Both after the 0.7 s reaction time.
TEST(TrafficOperator, CurveSpeedWaitsForTheWheelToUnwind) {
  const ReferencePath path = Straight();
  TrafficOperatorParams p = Traffic();
  p.curve_lateral_accel_mps2 = 2.5;
  p.wheelbase_m = 3.0;
  p.steer_rate_max_rad_s = 10.0 * M_PI / 180.0;
  const double cap = 0.7 * p.steer_rate_max_rad_s * 5.0 / 0.4;
  ASSERT_NEAR(cap, 1.527, 1e-3);
  for (const double steer : {0.0, 0.4}) {
    LongitudinalOperator op(&path, p, 5.0, kCgToFront, kCmdPeriod);
    double v_cmd = 0;
    for (int k = 0; k <= 30; ++k) v_cmd = op.Command(k * kCmdTick, 100, 0, 5.0, StreetView{}, steer);
    if (steer == 0.0) {
      EXPECT_DOUBLE_EQ(v_cmd, 5.0);
      EXPECT_EQ(op.reason(), LongitudinalReason::kFree);
    } else {
      // a = 0.73 (1 - (5 / 1.527)^4) = -83 m/s^2, clamped to the full pedal -8 m/s^2 for the
      // ticks applied after the reaction time: the command has dropped below 5 m/s.
      EXPECT_LT(v_cmd, 5.0 - 8.0 * kCmdPeriod * 0.5);
      EXPECT_NEAR(op.accel_cmd(), -8.0, 1e-9);
      EXPECT_EQ(op.reason(), LongitudinalReason::kCurve);
    }
  }
}

// The lateral nudge past a standing car that pokes into the corridor from one side (the
// adlershof_a seed 2 case: a U-turning car's corner 0.84 m left of the path, the corridor half
// width 1.15 m).
TEST(TrafficOperator, ACarPokingInFromOneSideIsPassedWithALateralNudge) {
  const ReferencePath path = Straight();
  TrafficOperatorParams p = Traffic();
  p.corridor.half_width_m = 1.15;
  LongitudinalOperator op(&path, p, 5.0, kCgToFront, kCmdPeriod);
  StreetView street;
  // Standing, centred 1.74 m left at x = 40: its right edge at 0.84 m.
  street.users.push_back({"poke", RoadUserKind::kVehicle, 40, 1.74, 0, 0, 4, 1.8});
  // Ego CG at x = 30: front bumper 32.3, the car's rear at 38: gap 5.7 m < nudge_range 10 m.
  op.Command(0, 30, 0, 5.0, street);
  EXPECT_FALSE(op.leader());  // passed, not followed
  // o = 0.84 - 1.15 - 0.05 = -0.36 m (right); full from 0.5 m before its rear (37.5) until the
  // ego's rear has passed its front (42 + 3.9 = 45.9), ramped in from the bumper (32.3).
  EXPECT_NEAR(op.LateralOffsetAt(40.0), -0.36, 1e-9);
  EXPECT_NEAR(op.LateralOffsetAt(32.3 + 0.5 * (37.5 - 32.3)), -0.18, 1e-9);
  EXPECT_NEAR(op.LateralOffsetAt(45.9 + 1.5), -0.18, 1e-9);
  EXPECT_EQ(op.LateralOffsetAt(45.9 + 3.0), 0.0);
  // The stations steer by the offset at the front axle (CG s 30 + lf 1.5 = 31.5: before the ramp).
  EXPECT_EQ(op.SteerOffset(1.5), 0.0);
}

TEST(TrafficOperator, NoNudgeWhenTheCarStraddlesTheCentreMovesOrLeavesTooLittleRoom) {
  const ReferencePath path = Straight();
  TrafficOperatorParams p = Traffic();
  p.corridor.half_width_m = 1.15;
  const auto leader_after = [&](RoadUser u) {
    LongitudinalOperator op(&path, p, 5.0, kCgToFront, kCmdPeriod);
    StreetView street;
    street.users.push_back(u);
    op.Command(0, 30, 0, 5.0, street);
    return op.leader().has_value() && op.LateralOffsetAt(40.0) == 0.0;
  };
  EXPECT_TRUE(leader_after({"centre", RoadUserKind::kVehicle, 40, 0.3, 0, 0, 4, 1.8}));   // on both sides
  EXPECT_TRUE(leader_after({"deep", RoadUserKind::kVehicle, 40, 1.2, 0, 0, 4, 1.8}));     // o = -0.9 > 0.5
  EXPECT_TRUE(leader_after({"moving", RoadUserKind::kVehicle, 40, 1.74, 0, 2, 4, 1.8}));  // 2 m/s
  EXPECT_TRUE(leader_after({"far", RoadUserKind::kVehicle, 60, 1.74, 0, 0, 4, 1.8}));     // gap 25.7 m
}

}  // namespace
}  // namespace teleopsim::teleop

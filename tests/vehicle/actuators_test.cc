// SteerActuator limits and servo shape, torque distribution, cruise controller.
#include "vehicle/actuators.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "vehicle/cruise.h"

namespace teleopsim::vehicle {
namespace {

constexpr double kDt = 1e-3;
constexpr double kDeg = std::numbers::pi / 180.0;
// Limits are enforced by clamps, so only round-off in delta + rate dt can exceed them.
constexpr double kRoundOff = 1e-12;

TEST(SteerActuatorTest, NeverExceedsRateOrAngleLimit) {
  const VehicleParams p;
  SteerActuator act(p);
  std::mt19937 rng(42);  // seeded: the same command sequence every run
  std::uniform_real_distribution<double> target(-60 * kDeg, 60 * kDeg);
  std::uniform_real_distribution<double> rate(-100 * kDeg, 100 * kDeg);
  double prev = act.angle(), max_abs = 0.0, max_rate = 0.0;
  for (int k = 0; k < 40000; ++k) {
    // New command every 3 s (long enough to reach the angle limit at 10 deg/s), modes
    // alternating every 6 s; the commands go far beyond both limits.
    static double tgt = 0.0, rt = 0.0;
    if (k % 3000 == 0) {
      tgt = target(rng);
      rt = rate(rng);
    }
    if ((k / 6000) % 2 == 0) {
      act.StepAngle(kDt, tgt);
    } else {
      act.StepRate(kDt, rt);
    }
    max_abs = std::max(max_abs, std::abs(act.angle()));
    max_rate = std::max(max_rate, std::abs(act.rate()));
    max_rate = std::max(max_rate, std::abs(act.angle() - prev) / kDt - kRoundOff * 1e3);
    prev = act.angle();
  }
  EXPECT_LE(max_abs, 25 * kDeg + kRoundOff);
  EXPECT_LE(max_rate, 10 * kDeg + 1e-9);
  // The random commands are large, so both limits are actually reached (within 1 %).
  EXPECT_GT(max_abs, 0.99 * 25 * kDeg);
  EXPECT_GT(max_rate, 0.99 * 10 * kDeg);
}

TEST(SteerActuatorTest, TracksTargetWithoutOvershoot) {
  const VehicleParams p;
  SteerActuator act(p);
  const double target = 5 * kDeg;
  double t_reach = -1.0;
  for (int k = 1; k <= 3000; ++k) {
    act.StepAngle(kDt, target);
    ASSERT_LE(act.angle(), target + kRoundOff) << "overshoot at step " << k;
    if (t_reach < 0 && act.angle() > target - 0.01 * kDeg) t_reach = k * kDt;
  }
  // Rate-limited ramp 5 deg / 10 deg/s = 0.5 s, then the servo's exponential tail
  // (gain 20/s) from the point gain*err = rate_max (err 0.5 deg) down to 0.01 deg:
  // ln(0.5/0.01)/20 = 0.196 s -> 0.45 + 0.196 = 0.646 s (ramp ends at err = 0.5 deg, 0.45 s).
  EXPECT_NEAR(t_reach, 0.646, 0.01);
  EXPECT_NEAR(act.angle(), target, 1e-9);
}

TEST(SteerActuatorTest, NonFiniteCommandHoldsAngle) {
  const VehicleParams p;
  SteerActuator act(p);
  for (int k = 0; k < 100; ++k) act.StepAngle(kDt, 0.1);
  const double held = act.angle();
  act.StepAngle(kDt, std::nan(""));
  EXPECT_EQ(act.angle(), held);
  act.StepRate(kDt, std::numeric_limits<double>::infinity());
  EXPECT_EQ(act.angle(), held);
}

TEST(SteerActuatorTest, RateModeClampsAtAngleLimit) {
  const VehicleParams p;
  SteerActuator act(p);
  for (int k = 0; k < 4000; ++k) act.StepRate(kDt, 10 * kDeg);  // 40 deg worth of rate
  EXPECT_NEAR(act.angle(), 25 * kDeg, kRoundOff);
  EXPECT_EQ(act.rate(), 0.0);
}

TEST(TorqueDistributionTest, OpenDiffAndBrakeBias) {
  const VehicleParams p;
  const WheelTorques t = DistributeTorques(p, 600.0, 1000.0, 5.0);
  EXPECT_DOUBLE_EQ(t.drive[kFL], 300.0);
  EXPECT_DOUBLE_EQ(t.drive[kFR], 300.0);
  EXPECT_DOUBLE_EQ(t.drive[kRL], 0.0);
  EXPECT_DOUBLE_EQ(t.brake[kFL] + t.brake[kFR], 600.0);  // gamma = 0.6 front
  EXPECT_DOUBLE_EQ(t.brake[kRL] + t.brake[kRR], 400.0);
  // Power limit: 55 kW at 30 m/s -> 55000 * 0.295 / 30 = 540.8 N m at the axle.
  const WheelTorques hi = DistributeTorques(p, 5000.0, 0.0, 30.0);
  EXPECT_NEAR(hi.drive[kFL] + hi.drive[kFR], 540.83, 0.01);
}

TEST(CruiseControllerTest, AntiWindupLimitsIntegralDuringSaturation) {
  const VehicleParams p;
  CruiseController c(p, 1226.0);
  // Reference far above the speed for 10 s with the speed held: a = kp*e saturates at
  // 2.5 m/s^2. With back-calculation the integral settles where
  // ki e + (a_ach - a)/Tt = 0, i.e. a - a_ach = ki e Tt; a_ach = 2.5, e = 20:
  // I = 2.5 + 0.15*20*1.0 - 0.8*20 = -10.5 m/s^2 (bounded, not 0.15*20*10 = +30).
  LongitudinalOutput out;
  for (int k = 0; k < 10000; ++k) out = c.Step(kDt, 25.0, 0.0, 5.0);
  EXPECT_NEAR(c.integral(), -10.5, 0.05);
  EXPECT_NEAR(out.accel_cmd_mps2, 2.5, 1e-9);
}

TEST(CruiseControllerTest, TracksTheAppliedTorqueNotTheCommand) {
  const VehicleParams p;
  CruiseController c(p, 1226.0);
  // Traction control lets only 100 N m through: a_ach = (100/0.295 - F_res(5))/1226 =
  // (339.0 - 299.4)/1226 = 0.032 m/s^2 with F_res = 289.4 tanh(10) + 0.4*25. Steady state
  // of the integral: a = a_ach + ki e Tt = 0.032 + 0.15*1*1 = 0.182 -> I = 0.182 - 0.8 = -0.618.
  for (int k = 0; k < 20000; ++k) {
    c.Command(6.0, 0.0, 5.0);
    c.Track(kDt, 100.0, 0.0);
  }
  EXPECT_NEAR(c.integral(), -0.618, 0.002);
}

TEST(CruiseControllerTest, FeedForwardAtSteadySpeed) {
  const VehicleParams p;
  CruiseController c(p, 1226.0);
  // e = 0, I = 0: drive torque = F_res R_e = (0.025*1180*9.81*tanh(11.1) + 0.4*5.556^2)*0.295
  //   = (289.4 + 12.35) * 0.295 = 89.0 N m.
  const LongitudinalOutput out = c.Step(kDt, 20.0 / 3.6, 0.0, 20.0 / 3.6);
  EXPECT_NEAR(out.drive_nm, 89.0, 0.1);
  EXPECT_EQ(out.brake_nm, 0.0);
}

}  // namespace
}  // namespace teleopsim::vehicle

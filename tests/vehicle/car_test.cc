// Validation of the 14-dof Car against closed forms and physical bounds (issue 2, "Tests
// that must hold"). Each tolerance states what it allows for.
#include "vehicle/car.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace teleopsim::vehicle {
namespace {

constexpr double kDt = 1e-3;  // the plant's 1 kHz step
constexpr double kG = 9.81;
constexpr double kDeg = std::numbers::pi / 180.0;

CarCommand Coast() {
  CarCommand c;
  c.longitudinal_mode = CarCommand::LongitudinalMode::kTorque;  // no drive, no brake
  return c;
}

TEST(CarTest, StaticWheelLoadsSumToWeightAndSplitByLfLr) {
  const VehicleParams p;
  Car car(p, 0, 0, 0, 0);
  const UniformEnvironment env;
  CarCommand cmd;  // cruise at v_ref 0: standstill hold
  for (int k = 0; k < 2000; ++k) ASSERT_TRUE(car.Step(kDt, cmd, env));
  const double front = car.WheelLoad(kFL) + car.WheelLoad(kFR);
  const double rear = car.WheelLoad(kRL) + car.WheelLoad(kRR);
  const double mg = p.mass_kg * kG;
  const double L = p.lf_m + p.lr_m;
  // 0.1 % (the tolerance); the loads come out of the spring/tyre equilibrium.
  EXPECT_NEAR(front + rear, mg, 1e-3 * mg);
  EXPECT_NEAR(front, mg * p.lr_m / L, 1e-3 * mg * p.lr_m / L);  // 5767 N
  EXPECT_NEAR(rear, mg * p.lf_m / L, 1e-3 * mg * p.lf_m / L);   // 5809 N
  EXPECT_NEAR(car.WheelLoad(kFL), car.WheelLoad(kFR), 1e-6);
}

TEST(CarTest, AtRestTenSecondsNoDriftNoBounce) {
  const VehicleParams p;
  const UniformEnvironment env;
  for (const bool hold : {true, false}) {
    Car car(p, 3.0, -2.0, 0.7, 0);
    const CarCommand cmd = hold ? CarCommand{} : Coast();
    double max_drift = 0.0, max_vz = 0.0;
    for (int k = 0; k < 10000; ++k) {
      ASSERT_TRUE(car.Step(kDt, cmd, env));
      const CarState s = car.State();
      max_drift = std::max(max_drift, std::hypot(s.x - 3.0, s.y + 2.0));
      max_vz = std::max(max_vz, std::abs(car.plant_state()[kVz]));
    }
    EXPECT_LT(max_drift, 1e-3) << "hold=" << hold;  // the 1 mm
    // Starts in static equilibrium: heave velocity stays at round-off level (no bounce).
    EXPECT_LT(max_vz, 1e-9) << "hold=" << hold;
  }
}

// Linear bicycle with the 14-dof tyres' own effective axle cornering stiffnesses: the sum of
// the two tyres' C_alpha(Fz) at the wheel loads of the current (steady) state, so the
// lateral and the drive-force (pitch) load transfer are in the stiffnesses, as in a
// test-track identification. One more effect is included because the plant has it and
// it is not small: rolling resistance f_r Fz differs left/right under lateral load transfer
// and gives a yaw moment M = f_r sum_i y_i Fz_i = -k a_y (15 N m at 1 m/s^2). In the
// steady-state balance (Fyf + Fyr = m a_y, lf Fyf - lr Fyr = -M) it adds
// k / L (1/Cf + 1/Cr) to the understeer gradient K = m/L (lr/Cf - lf/Cr).
double BicycleYawGain(const Car& car, double v, double ay) {
  const VehicleParams& p = car.params();
  const MagicFormulaTyre& t = car.plant().tyre();
  const double cf = t.CorneringStiffness(car.WheelLoad(kFL)) + t.CorneringStiffness(car.WheelLoad(kFR));
  const double cr = t.CorneringStiffness(car.WheelLoad(kRL)) + t.CorneringStiffness(car.WheelLoad(kRR));
  const double L = p.lf_m + p.lr_m;
  double m_roll = 0.0;
  for (int i = 0; i < kNumWheels; ++i) {
    m_roll += p.rolling_resistance * car.plant().corner_y(i) * car.WheelLoad(i);
  }
  const double k_roll = -m_roll / ay;
  const double K = p.mass_kg / L * (p.lr_m / cf - p.lf_m / cr) + k_roll / L * (1 / cf + 1 / cr);
  return v / (L + K * v * v);
}

TEST(CarTest, LinearRangeYawGainMatchesBicycle) {
  const VehicleParams p;
  const UniformEnvironment env;
  for (const double v_kmh : {20.0, 50.0, 80.0}) {
    const double v = v_kmh / 3.6;
    Car car(p, 0, 0, 0, v);
    CarCommand cmd;
    cmd.speed_ref_mps = v;
    // Steer so that a_y = V^2 delta / L ~ 1 m/s^2 (linear range, < 2 m/s^2).
    cmd.steer_angle_rad = std::min(1.0 * (p.lf_m + p.lr_m) / (v * v), 2.0 * kDeg);
    for (int k = 0; k < 10000; ++k) ASSERT_TRUE(car.Step(kDt, cmd, env));
    const CarState s = car.State();
    ASSERT_LT(std::abs(s.ay), 2.0);
    const double gain = s.yaw_rate / s.steer;
    const double formula = BicycleYawGain(car, v, s.ay);
    // 0.75 %: what the bicycle still leaves out - the front drive force's lateral part
    // Fx sin(delta) (+3 N m of yaw moment at 80 km/h) and the aerodynamic side force on the
    // side slip at x_cp (+2 N m), combined-slip loss of Fy, small angles. Measured: +0.18 %,
    // +0.21 %, +0.56 % at 20, 50, 80 km/h.
    EXPECT_NEAR(gain, formula, 0.0075 * formula) << v_kmh << " km/h";
    std::printf("yaw-rate gain %.0f km/h: 14-dof %.4f 1/s, bicycle %.4f 1/s (%+.2f %%)\n", v_kmh, gain,
                formula, 100.0 * (gain - formula) / formula);
  }
}

TEST(CarTest, CoastDownMatchesClosedForm) {
  const VehicleParams p;
  const UniformEnvironment env;
  const double v0 = 20.0 / 3.6;
  Car car(p, 0, 0, 0, v0);
  const CarCommand cmd = Coast();
  int k = 0;
  for (; k < 40000; ++k) {
    ASSERT_TRUE(car.Step(kDt, cmd, env));
    if (car.State().vx < 1e-3) break;
  }
  // m_eff a = -(F + c v^2), F = f_r m g, m_eff = m + 4 J / R_e^2:
  // t = m_eff/sqrt(F c) atan(v0 sqrt(c/F)), x = m_eff/(2c) ln(1 + c v0^2 / F).
  const double m_eff = car.plant().EffectiveMass();
  const double F = p.rolling_resistance * p.mass_kg * kG, c = p.aero_drag_n_per_mps2;
  const double t_cf = m_eff / std::sqrt(F * c) * std::atan(v0 * std::sqrt(c / F));  // 23.21 s
  const double x_cf = m_eff / (2 * c) * std::log(1 + c * v0 * v0 / F);              // 64.02 m
  // 0.5 %: tyre slip losses, the stop threshold (1 mm/s = 4 ms at 0.25 m/s^2).
  EXPECT_NEAR(k * kDt, t_cf, 0.005 * t_cf);
  EXPECT_NEAR(car.State().x, x_cf, 0.005 * x_cf);
  // And it stays stopped (rolling resistance cannot reverse the wheels): 5 s more.
  const double x_stop = car.State().x;
  for (int j = 0; j < 5000; ++j) ASSERT_TRUE(car.Step(kDt, cmd, env));
  EXPECT_NEAR(car.State().x, x_stop, 1e-3);
}

TEST(CarTest, EnergyNeverIncreasesWithoutInput) {
  const VehicleParams p;
  const UniformEnvironment env;
  Car car(p, 0, 0, 0, 60.0 / 3.6);
  CarCommand cmd;
  cmd.speed_ref_mps = 60.0 / 3.6;
  cmd.steer_angle_rad = 1.5 * kDeg;  // a_y ~ 2.4 m/s^2 once settled
  for (int k = 0; k < 3000; ++k) ASSERT_TRUE(car.Step(kDt, cmd, env));
  // Inputs off (steer held, no torque): only dissipation and exchange remain.
  CarCommand coast = Coast();
  coast.steer_angle_rad = cmd.steer_angle_rad;
  double e_prev = car.MechanicalEnergy(), max_rise = 0.0;
  const double e0 = e_prev;
  for (int k = 0; k < 10000; ++k) {
    ASSERT_TRUE(car.Step(kDt, coast, env));
    const double e = car.MechanicalEnergy();
    max_rise = std::max(max_rise, e - e_prev);
    e_prev = e;
  }
  // 1e-6 of the energy per step: the tyre-deflection energy is a linear-range estimate of
  // the Magic Formula's stored energy, everything else is exact up to RK4 truncation.
  // (Measured: every step loses at least 5 J of 170 kJ.)
  EXPECT_LT(max_rise, 1e-6 * e0);
  EXPECT_LT(e_prev, 0.9 * e0);  // and it really dissipated (rolling, aero, slip)
}

TEST(CarTest, LowFrictionLimitsLateralAcceleration) {
  const VehicleParams p;
  const UniformEnvironment ice(0.3);
  Car car(p, 0, 0, 0, 50.0 / 3.6);
  CarCommand cmd;
  cmd.speed_ref_mps = 50.0 / 3.6;
  cmd.steer_angle_rad = 10 * kDeg;  // far beyond the friction limit
  double max_ay = 0.0;
  for (int k = 0; k < 10000; ++k) {
    ASSERT_TRUE(car.Step(kDt, cmd, ice));
    max_ay = std::max(max_ay, std::abs(car.State().ay));
  }
  // mu g = 2.94 m/s^2; 5 % above for the aerodynamic side force share and round-off, and
  // it must actually reach 85 % of it (the tyres saturate, not the steering).
  EXPECT_LT(max_ay, 1.05 * 0.3 * kG);
  EXPECT_GT(max_ay, 0.85 * 0.3 * kG);
}

TEST(CarTest, CrossWindSideForce) {
  const VehicleParams p;
  // 100 km/h wind from the north (pointing south), car heading east at 20 km/h: relative
  // wind 28.3 m/s at 78.7 deg, q = 492 Pa. Side force 492 * 4.5 * C_s(78.7) = 0.881 ->
  // 1950 N plus the drag's lateral part 0.4 * 28.3 * 27.8 = 315 N: ~2.26 kN (note: 1.6-2.4).
  const UniformEnvironment wind(1.0, Eigen::Vector2d(0.0, -100.0 / 3.6));
  Car car(p, 0, 0, 0, 20.0 / 3.6);
  CarCommand cmd;
  cmd.speed_ref_mps = 20.0 / 3.6;
  ASSERT_TRUE(car.Step(kDt, cmd, wind));
  EXPECT_NEAR(car.outputs().aero_fy, -2264.0, 15.0);  // 15 N: table interpolation round-off
  for (int k = 0; k < 3000; ++k) ASSERT_TRUE(car.Step(kDt, cmd, wind));
  EXPECT_LT(car.State().y, -0.05);  // drifts with the wind (to the south), steering fixed
}

TEST(CarTest, BrakeToStopDeceleratesAtSafeStopRateAndHolds) {
  const VehicleParams p;
  const UniformEnvironment env;
  const double v0 = 50.0 / 3.6;
  Car car(p, 0, 0, 0, v0);
  CarCommand cmd;
  cmd.brake_to_stop = true;
  int k = 0;
  for (; k < 20000; ++k) {
    ASSERT_TRUE(car.Step(kDt, cmd, env));
    if (car.State().vx < 1e-3) break;
  }
  // v0 / 3 m/s^2 = 4.63 s; 3 %: brake build-up through the tyre slip and pitch transient.
  EXPECT_NEAR(k * kDt, v0 / p.safe_stop_decel_mps2, 0.03 * v0 / p.safe_stop_decel_mps2);
  // After the stop the body pitches back from its nose-dive (0.011 rad x h = 6 mm of CG
  // travel over locked tyres, a real effect); give it 2 s, then the hold must be exact.
  for (int j = 0; j < 2000; ++j) ASSERT_TRUE(car.Step(kDt, cmd, env));
  const double x_settled = car.State().x;
  double max_v = 0.0;
  for (int j = 0; j < 10000; ++j) {
    ASSERT_TRUE(car.Step(kDt, cmd, env));
    max_v = std::max(max_v, std::abs(car.State().vx));
  }
  EXPECT_NEAR(car.State().x, x_settled, 1e-3);  // held: < 1 mm in 10 s
  EXPECT_LT(max_v, 1e-4);                       // no chatter
}

TEST(CarTest, CruiseHoldsReferenceWithoutOvershoot) {
  const VehicleParams p;
  const UniformEnvironment env;
  Car car(p, 0, 0, 0, 15.0 / 3.6);
  CarCommand cmd;
  cmd.speed_ref_mps = 20.0 / 3.6;
  double vmax = 0.0;
  for (int k = 0; k < 20000; ++k) {
    ASSERT_TRUE(car.Step(kDt, cmd, env));
    vmax = std::max(vmax, car.State().vx);
  }
  // PI on an integrator plant (resistances fed forward): poles s^2 + kp s + ki (zeta 1.03)
  // but the controller zero at -ki/kp = -0.19/s gives ~13 % overshoot on a reference step
  // (linear analysis); allow 15 % of the 1.39 m/s step. Integral action removes the error.
  EXPECT_NEAR(car.State().vx, cmd.speed_ref_mps, 0.01);
  EXPECT_LT(vmax, cmd.speed_ref_mps + 0.15 * (5.0 / 3.6));
}

TEST(CarTest, LaunchOnIceTractionControlBoundsWheelSpin) {
  const VehicleParams p;
  const UniformEnvironment ice(0.3);
  Car car(p, 0, 0, 0, 0);
  CarCommand cmd;
  cmd.speed_ref_mps = 20.0 / 3.6;  // asks for 2.5 m/s^2; the front axle can give ~1.4
  double max_slip = 0.0, max_v = 0.0;
  for (int k = 0; k < 25000; ++k) {
    ASSERT_TRUE(car.Step(kDt, cmd, ice));
    if (k > 500) {
      max_slip = std::max(max_slip, car.plant().WheelSlip(car.plant_state(), kFL, 0.0, 1.0));
    }
    max_v = std::max(max_v, car.State().vx);
  }
  // TCS holds the slip near threshold + part of the band (0.05 .. 0.20) instead of the
  // runaway spin (slip > 100) an uncontrolled 1 kN m on mu = 0.3 gives.
  EXPECT_LT(max_slip, 0.3);
  // Anti-windup tracks the TCS-reduced torque: no overshoot beyond the PI zero's 15 %.
  EXPECT_LT(max_v, cmd.speed_ref_mps + 0.15 * cmd.speed_ref_mps);
  EXPECT_NEAR(car.State().vx, cmd.speed_ref_mps, 0.05);
}

TEST(CarTest, SafeStopOnIceAbsKeepsWheelsRolling) {
  const VehicleParams p;
  const UniformEnvironment ice(0.2);  // mu g = 1.96 < 3 m/s^2 requested
  Car car(p, 0, 0, 0, 50.0 / 3.6);
  CarCommand cmd;
  cmd.brake_to_stop = true;
  double min_slip = 0.0;
  int k = 0;
  for (; k < 20000; ++k) {
    ASSERT_TRUE(car.Step(kDt, cmd, ice));
    const double v = car.State().vx;
    if (v < 1e-3) break;
    if (v > p.abs_min_speed_mps + 0.5) {
      for (int i = 0; i < kNumWheels; ++i) {
        min_slip = std::min(min_slip, car.plant().WheelSlip(car.plant_state(), i, 0.0, 1.0));
      }
    }
  }
  // No wheel locks (slip -1) while ABS is active: the release/apply cycle keeps the slip
  // within a few threshold widths (release in 50 ms against a wheel that locks in ~20 ms).
  EXPECT_GT(min_slip, -0.3);
  // Deceleration near the friction limit: t >= v0 / (mu g) = 7.1 s, and within 20 % of it
  // (measured 7.9 s):
  // the fixed 5 % threshold sits past the 2.3 % peak slip on mu = 0.2 (~80 % of the peak
  // force) and the pressure cycling spends time below the peak.
  const double t_min = 50.0 / 3.6 / (0.2 * kG);
  EXPECT_GT(k * kDt, t_min);
  EXPECT_LT(k * kDt, 1.2 * t_min);
  std::printf("safe stop on mu 0.2 from 50 km/h: %.2f s (friction limit %.2f s)\n", k * kDt, t_min);
}

TEST(CarTest, StepSteerAndSineDwellBounded) {
  const VehicleParams p;
  const UniformEnvironment env;
  Car car(p, 0, 0, 0, 80.0 / 3.6);
  CarCommand cmd;
  cmd.speed_ref_mps = 80.0 / 3.6;
  double max_r = 0.0;
  for (int k = 0; k < 8000; ++k) {
    const double t = k * kDt;
    // Step to the angle limit, then alternate full left/right every 1.5 s.
    cmd.steer_angle_rad = (static_cast<int>(t / 1.5) % 2 == 0 ? 1.0 : -1.0) * 25 * kDeg;
    ASSERT_TRUE(car.Step(kDt, cmd, env));
    max_r = std::max(max_r, std::abs(car.State().yaw_rate));
    ASSERT_LT(std::abs(car.State().ay), 1.1 * kG);  // mu = 1 bounds it
  }
  EXPECT_LT(max_r, 1.5);  // a_y <= mu g = 9.8 at 22 m/s -> r ~ 0.44 rad/s, spin-out bound
}

}  // namespace
}  // namespace teleopsim::vehicle

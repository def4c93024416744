// The open-loop manoeuvres (vehicle/maneuvers.h): metrics against closed forms where one
// exists, contract keys in the JSON, input errors by message.
#include "vehicle/maneuvers.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "common/errors.h"

namespace teleopsim::vehicle {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

ManeuverResult RunType(ManeuverType t, ManeuverModel m, double speed_kmh = -1.0) {
  ManeuverOptions o;
  o.type = t;
  o.model = m;
  o.speed_kmh = speed_kmh;
  return RunManeuver(o);
}

TEST(ManeuversTest, CoastDownMatchesClosedFormBothModels) {
  for (const ManeuverModel m : {ManeuverModel::k14Dof, ManeuverModel::kSingleTrack}) {
    const ManeuverResult r = RunType(ManeuverType::kCoastDown, m);
    ASSERT_TRUE(r.finite);
    // Closed forms (note): 23.21 s / 64.02 m with the wheels' inertia (14dof), 22.34 s /
    // 61.62 m without (single-track, V' = a). 0.5 %: tyre slip, 1 mm/s stop threshold.
    const double t_cf = r.metrics.at("closed_form_stop_time_s");
    const double x_cf = r.metrics.at("closed_form_stop_distance_m");
    EXPECT_NEAR(t_cf, m == ManeuverModel::k14Dof ? 23.21 : 22.34, 0.01);
    EXPECT_NEAR(r.metrics.at("stop_time_s"), t_cf, 0.005 * t_cf) << r.model;
    EXPECT_NEAR(r.metrics.at("stop_distance_m"), x_cf, 0.005 * x_cf) << r.model;
  }
}

TEST(ManeuversTest, StandstillDoesNotDrift) {
  const ManeuverResult r = RunType(ManeuverType::kStandstill, ManeuverModel::k14Dof);
  EXPECT_TRUE(r.finite);
  EXPECT_LT(r.metrics.at("max_drift_m"), 1e-3);  // the 1 mm in 10 s
  EXPECT_EQ(r.speed_kmh, 0.0);
}

TEST(ManeuversTest, StepSteerSingleTrackGainMatchesPaperBicycle) {
  // Paper parameters, linear bicycle: r/delta = V/(L + K V^2) = 7.475 1/s at 80 km/h with
  // K = -9.35e-5 (note). 1 %: the model's atan slip angles and the F_x sin(delta) term at
  // the ISO 7401 level of a_y = 4 m/s^2.
  const ManeuverResult r = RunType(ManeuverType::kStepSteer, ManeuverModel::kSingleTrack);
  ASSERT_TRUE(r.finite);
  EXPECT_NEAR(r.metrics.at("yaw_rate_gain_per_s"), 7.475, 0.01 * 7.475);
}

TEST(ManeuversTest, StepSteer14DofResponse) {
  const ManeuverResult r = RunType(ManeuverType::kStepSteer, ManeuverModel::k14Dof);
  ASSERT_TRUE(r.finite);
  // ISO 7401 level: a_y ~ 4 m/s^2 from the neutral-steer angle; the car is slightly
  // understeering so it lands a little below (5 %).
  EXPECT_NEAR(r.metrics.at("lateral_accel_ss_mps2"), 4.0, 0.3);
  // Response time from 50 % steer to 90 % yaw rate: passenger cars 0.15-0.4 s in ISO 7401
  // tests; here the 10 deg/s actuator adds ~0.07 s (half of its 0.14 s ramp).
  EXPECT_GT(r.metrics.at("response_time_s"), 0.1);
  EXPECT_LT(r.metrics.at("response_time_s"), 0.45);
  EXPECT_LT(r.metrics.at("yaw_rate_overshoot"), 0.2);  // well damped at 80 km/h
}

TEST(ManeuversTest, SteadyCircleSingleTrackUndersteerGradient) {
  ManeuverOptions o;
  o.type = ManeuverType::kSteadyCircle;
  o.model = ManeuverModel::kSingleTrack;
  o.circle_radius_m = 100.0;
  o.speed_kmh = 100.0;  // levels up to 0.5..3.5 m/s^2 within V^2/R
  const ManeuverResult r = RunManeuver(o);
  ASSERT_TRUE(r.finite);
  // Paper K = (m/L)(lr/Cf - lf/Cr) = -9.35e-5 rad/(m/s^2). 1.5e-5: the model's zeta (F_x of
  // the aero drag cuts C_alpha) and F_x sin(delta) bend delta(a_y) slightly; measured
  // -9.8e-5 at 100 m (-7.9e-5 at 40 m, -7.6e-5 at 200 m).
  EXPECT_NEAR(r.metrics.at("understeer_gradient_rad_per_mps2"), -9.35e-5, 1.5e-5);
  // Intercept = Ackermann steer L/R within 1 %.
  EXPECT_NEAR(r.metrics.at("steer_intercept_rad"), r.metrics.at("ackermann_steer_rad"),
              0.01 * r.metrics.at("ackermann_steer_rad"));
}

TEST(ManeuversTest, SteadyCircle14DofMildUndersteer) {
  ManeuverOptions o;
  o.type = ManeuverType::kSteadyCircle;
  o.speed_kmh = 60.0;  // R = 40 m: levels 0.5 .. 6.5 m/s^2
  const ManeuverResult r = RunManeuver(o);
  ASSERT_TRUE(r.finite);
  const double K = r.metrics.at("understeer_gradient_rad_per_mps2");
  // Equal tyres, 50/50 mass (paper): the bicycle part is neutral (-1e-6); understeer comes
  // from the rolling-resistance yaw moment under load transfer (~1.1e-4, car_test) and the
  // drive force unloading the front; measured 2.1e-4. Bounds: positive, below 0.5 deg/g.
  EXPECT_GT(K, 1.0e-4);
  EXPECT_LT(K, 0.5 * std::numbers::pi / 180.0 / 9.81);
  // Steer rises steeply near the limit (0.8 g): the last level needs more than the linear
  // extrapolation.
  const auto& ay = r.tables.at("level_lateral_accel_mps2");
  const auto& d = r.tables.at("level_steer_deg");
  ASSERT_GE(ay.size(), 10u);
  const double lin =
      r.metrics.at("steer_intercept_rad") * 180 / std::numbers::pi + K * 180 / std::numbers::pi * ay.back();
  EXPECT_GT(d.back(), lin);
}

TEST(ManeuversTest, SineDwellAndCrosswindBounded) {
  const ManeuverResult s = RunType(ManeuverType::kSineDwell, ManeuverModel::k14Dof);
  ASSERT_TRUE(s.finite);
  // FMVSS 126 stability: yaw rate 1 s after the end of steer below 35 % of the peak.
  EXPECT_LT(s.metrics.at("yaw_rate_ratio_1s"), 0.35);
  EXPECT_LT(s.metrics.at("max_lateral_accel_mps2"), 9.81 * 1.05);
  const ManeuverResult w = RunType(ManeuverType::kCrosswind, ManeuverModel::k14Dof);
  ASSERT_TRUE(w.finite);
  // 100 km/h perpendicular wind at 20 km/h: side force ~2.26 kN (note: 1.6-2.4 kN).
  EXPECT_GT(w.metrics.at("max_aero_side_force_n"), 1600.0);
  EXPECT_LT(w.metrics.at("max_aero_side_force_n"), 2400.0);
  // Drift: a_y ~ 1.9 m/s^2 acting for ~4 s, opposed by the tyres once the car yaws and
  // slips: well below the free 0.5 a t^2 = 15 m, but noticeable (> 0.2 m).
  EXPECT_GT(w.metrics.at("max_lateral_drift_m"), 0.2);
  EXPECT_LT(w.metrics.at("max_lateral_drift_m"), 15.0);
}

TEST(ManeuversTest, WritesContractKeys) {
  const std::string dir = std::string(TELEOPSIM_BINARY_DIR) + "/maneuvers_test_out";
  const ManeuverResult r = RunType(ManeuverType::kStepSteer, ManeuverModel::k14Dof, 60.0);
  WriteManeuverResult(r, "small_fwd_car", dir);
  std::ifstream in(dir + "/maneuver.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("type"), "step-steer");
  EXPECT_EQ(j.at("model"), "14dof");
  EXPECT_EQ(j.at("speed_kmh"), 60.0);
  EXPECT_EQ(j.at("finite"), true);
  EXPECT_NEAR(j.at("yaw_rate_gain_per_s").get<double>(), r.metrics.at("yaw_rate_gain_per_s"), 1e-12);
  EXPECT_TRUE(j.contains("response_time_s"));
  std::ifstream csv(dir + "/maneuver.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "t_s,x_m,y_m,yaw_rad,vx_mps,vy_mps,yaw_rate_radps,ax_mps2,ay_mps2,steer_rad,speed_mps");
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 800);  // 8 s at 100 Hz
}

TEST(ManeuversTest, BadOptionsRejectedByMessage) {
  EXPECT_THAT([] { ParseManeuverType("fishhook"); }, ThrowsMessage<InputError>(HasSubstr("--type")));
  EXPECT_THAT([] { ParseManeuverModel("8dof"); }, ThrowsMessage<InputError>(HasSubstr("--model")));
  ManeuverOptions o;
  o.mu = 0.0;
  EXPECT_THAT([&] { RunManeuver(o); }, ThrowsMessage<InputError>(HasSubstr("--mu")));
  o.mu = 1.0;
  o.type = ManeuverType::kCrosswind;
  o.model = ManeuverModel::kSingleTrack;
  EXPECT_THAT([&] { RunManeuver(o); }, ThrowsMessage<InputError>(HasSubstr("no wind input")));
  o.model = ManeuverModel::k14Dof;
  o.params.mass_kg = -5.0;
  EXPECT_THAT([&] { RunManeuver(o); }, ThrowsMessage<InputError>(HasSubstr("mass_kg")));
}

}  // namespace
}  // namespace teleopsim::vehicle

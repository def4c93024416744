// Tests of the vehicle-side SRPT controller (teleop/srpt_controller.h).
#include "teleop/srpt_controller.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/errors.h"

namespace teleopsim::teleop {
namespace {

namespace vs = vehicle;
constexpr double kDeg = M_PI / 180.0;

NmpcConfig Deterministic() {
  NmpcConfig c;
  c.deadline_ms = 0;  // no wall-clock effects in tests
  return c;
}
SrptConfig NoBudget() {
  SrptConfig c;
  c.time_budget_ms = 0;
  return c;
}

vs::CarState Driving(double x, double y, double yaw, double V) {
  vs::CarState s;
  s.x = x, s.y = y, s.yaw = yaw;
  s.vx = V;
  return s;
}

PoseCommand PoseAt(double x, double y, double yaw, double v_ref, double mu = 0.9) {
  PoseCommand p;
  p.x = x, p.y = y, p.yaw = yaw;
  p.speed_ref_mps = v_ref;
  p.mu_cons = mu;
  return p;
}

// Near standstill the NMPC gets the kinematic sideslip atan(lr tan(delta) / L), not the
// direction of a mm/s velocity; rolling backwards (the pitch rebound after a safe stop) is
// standstill for the forward-only model. Exact formulas: 1e-12.
TEST(SrptController, LowSpeedStateUsesKinematicSideslipAndNoReverse) {
  const vs::SingleTrackParams p = vs::SingleTrackParams::Paper();
  SrptController ctl(p, Deterministic(), NoBudget());
  ctl.OnPose(0, PoseAt(20.0, 0.0, 0.0, 5.0));
  vs::CarState s = Driving(0.0, 0.0, 0.0, 0.0);
  s.steer = 0.1;
  const double kinematic = std::atan(p.lr * std::tan(0.1) / p.L());
  s.vx = -0.04;  // rolling back at 4 cm/s: atan2 would say beta = pi
  s.vy = 0.0;
  NmpcProblem prob = ctl.MakeProblem(s, 0.0);
  EXPECT_EQ(prob.x0[vs::kSpeed], 0.0);
  EXPECT_NEAR(prob.x0[vs::kBeta], kinematic, 1e-12);
  s.vx = 0.001;  // creeping forwards with as much lateral as longitudinal velocity
  s.vy = 0.001;
  prob = ctl.MakeProblem(s, 0.0);
  EXPECT_NEAR(prob.x0[vs::kSpeed], std::hypot(0.001, 0.001), 1e-15);
  EXPECT_NEAR(prob.x0[vs::kBeta], kinematic, 1e-12);
  s.vx = 1.0;  // above 0.5 m/s the measured direction is used
  s.vy = 0.02;
  prob = ctl.MakeProblem(s, 0.0);
  EXPECT_NEAR(prob.x0[vs::kBeta], std::atan2(0.02, 1.0), 1e-12);
}

// x0 from CarState: with a_y and yaw acceleration taken from the single-track model's own
// state, the force estimate inverts eq. (statesDot) rows 1-2 exactly (round-off only).
TEST(SrptController, InitialStateEstimatesTyreForcesFromMeasuredAccelerations) {
  const vs::SingleTrackParams p = vs::SingleTrackParams::Paper();
  SrptController ctl(p, Deterministic(), NoBudget());
  ctl.OnPose(0, PoseAt(20.0, 5.0, 0.0, 5.0));
  // A cornering state of the model (a = 0).
  double x[vs::kSt9Size] = {0.01, 0.25, 0.0, 1500.0, 1400.0, 0.0, 0.0, 0.05, 5.5};
  const double u[vs::kStInputSize] = {0.0, 0.0};
  double f[vs::kSt9Size];
  vs::SingleTrack9Derivative(p, 0.9, x, u, f);
  vs::CarState s = Driving(10.0, 2.0, 0.3, 0.0);
  s.vx = 5.5 * std::cos(0.01);
  s.vy = 5.5 * std::sin(0.01);
  s.yaw_rate = 0.25;
  s.steer = 0.05;
  s.ay = 5.5 * (f[vs::kBeta] + x[vs::kYawRate]);  // a_y = V (beta' + r), eq. (Fy2)
  const NmpcProblem prob = ctl.MakeProblem(s, f[vs::kYawRate]);
  EXPECT_NEAR(prob.x0[vs::kBeta], 0.01, 1e-12);
  EXPECT_NEAR(prob.x0[vs::kSpeed], 5.5, 1e-12);
  // The model divides by the smooth max(0.01, V) = V + 5e-8 m/s at 5.5 m/s: 1e-8 relative.
  EXPECT_NEAR(prob.x0[vs::kFyF], 1500.0, 1e-4);
  EXPECT_NEAR(prob.x0[vs::kFyR], 1400.0, 1e-4);
  EXPECT_EQ(prob.x0[vs::kPosX], 0.0);
  EXPECT_EQ(prob.x0[vs::kYaw], 0.0);
  // Target (20, 5, 0) seen from (10, 2) heading 0.3 rad: rotate (10, 3) by -0.3.
  EXPECT_NEAR(prob.target_V.x, 10 * std::cos(0.3) + 3 * std::sin(0.3), 1e-12);
  EXPECT_NEAR(prob.target_V.y, -10 * std::sin(0.3) + 3 * std::cos(0.3), 1e-12);
  EXPECT_NEAR(prob.target_V.yaw, -0.3, 1e-12);
}

// Straight road, pose 1 s ahead at the current speed: zero steer rate, speed held.
TEST(SrptController, StraightAheadHoldsSpeedAndWheel) {
  SrptController ctl(vs::SingleTrackParams::Paper(), Deterministic(), NoBudget());
  const double V = 5.0;
  ctl.OnPose(0, PoseAt(V * 1.0, 0.0, 0.0, V));
  const vs::CarCommand c = ctl.Update(0, Driving(0, 0, 0, V));
  EXPECT_EQ(c.steer_mode, vs::CarCommand::SteerMode::kRate);
  EXPECT_FALSE(c.brake_to_stop);
  EXPECT_NEAR(c.steer_rate_radps, 0.0, 1e-6);
  EXPECT_NEAR(c.accel_ff_mps2, 0.0, 1e-4);  // NMPC tol 1e-4 (nmpc_test.cc StraightAhead...)
  EXPECT_NEAR(c.speed_ref_mps, V, 1e-4);
  EXPECT_EQ(ctl.Stats().solves, 1);
  EXPECT_EQ(ctl.Stats().failures, 0);
}

// A forced failure (NaN in the state) applies the previous plan shifted by one interval;
// after max_consecutive_failures the car is told to stop; a good solve on a fresh pose
// resumes driving.
TEST(SrptController, FallsBackToShiftedPlanThenStops) {
  SrptConfig cfg = NoBudget();
  cfg.max_consecutive_failures = 3;
  SrptController ctl(vs::SingleTrackParams::Paper(), Deterministic(), cfg);
  ctl.OnPose(0, PoseAt(6.0, 0.8, 0.0, 5.0));
  const vs::CarCommand first = ctl.Update(0, Driving(0, 0, 0, 5.0));
  ASSERT_FALSE(first.brake_to_stop);
  const NmpcResult plan = ctl.LastResult();
  ASSERT_EQ(plan.inputs.size(), 50u);
  vs::CarState bad = Driving(0.1, 0, 0, 5.0);
  bad.yaw_rate = std::numeric_limits<double>::quiet_NaN();
  const SimTime dt = FromSeconds(0.02);
  const vs::CarCommand fb = ctl.Update(dt, bad);
  EXPECT_FALSE(fb.brake_to_stop);
  EXPECT_DOUBLE_EQ(fb.steer_rate_radps, plan.inputs[1][vs::kSteerRate]);
  EXPECT_DOUBLE_EQ(fb.accel_ff_mps2, plan.inputs[1][vs::kAccel]);
  EXPECT_DOUBLE_EQ(fb.speed_ref_mps, plan.states[2][vs::kSpeed]);
  EXPECT_EQ(ctl.Stats().failures, 1);
  EXPECT_EQ(ctl.Stats().fallbacks, 1);
  EXPECT_EQ(ctl.Stats().status_counts[static_cast<int>(SolveStatus::kNumericalFailure)], 1);
  const vs::CarCommand fb2 = ctl.Update(2 * dt, bad);
  EXPECT_DOUBLE_EQ(fb2.steer_rate_radps, plan.inputs[2][vs::kSteerRate]);
  const vs::CarCommand stop = ctl.Update(3 * dt, bad);  // third consecutive failure
  EXPECT_TRUE(stop.brake_to_stop);
  EXPECT_EQ(ctl.Stats().safe_stops, 1);
  EXPECT_EQ(ctl.Stats().fallbacks, 2);
  // Good state but no fresh pose: stays stopped; a fresh pose resumes.
  EXPECT_TRUE(ctl.Update(4 * dt, Driving(0.4, 0, 0, 5.0)).brake_to_stop);
  ctl.OnPose(4 * dt, PoseAt(6.4, 0.8, 0.0, 5.0));
  EXPECT_FALSE(ctl.Update(5 * dt, Driving(0.5, 0, 0, 5.0)).brake_to_stop);
  EXPECT_EQ(ctl.Stats().safe_stops, 1);
}

// No pose for longer than pose_timeout_s (1 s): safe stop, counted once.
TEST(SrptController, PoseTimeoutBrakesToStop) {
  SrptController ctl(vs::SingleTrackParams::Paper(), Deterministic(), NoBudget());
  ctl.OnPose(0, PoseAt(10.0, 0.0, 0.0, 5.0));
  EXPECT_FALSE(ctl.Update(FromSeconds(0.98), Driving(4.9, 0, 0, 5.0)).brake_to_stop);
  EXPECT_TRUE(ctl.Update(FromSeconds(1.02), Driving(5.0, 0, 0, 5.0)).brake_to_stop);
  EXPECT_TRUE(ctl.Update(FromSeconds(1.04), Driving(5.1, 0, 0, 5.0)).brake_to_stop);
  EXPECT_EQ(ctl.Stats().safe_stops, 1);
  // Before any pose: hold until the timeout after the first update, then stop.
  SrptController idle(vs::SingleTrackParams::Paper(), Deterministic(), NoBudget());
  EXPECT_FALSE(idle.Update(0, Driving(0, 0, 0, 3.0)).brake_to_stop);
  EXPECT_TRUE(idle.Update(FromSeconds(1.1), Driving(0, 0, 0, 3.0)).brake_to_stop);
  EXPECT_EQ(idle.Stats().solves, 0);
}

// Nearest-rank percentiles of 1..10 ms: p50 = 5, p90 = 9, p99 = 10; mean 5.5.
TEST(NmpcStats, NearestRankPercentiles) {
  NmpcStats s;
  for (int i = 1; i <= 10; ++i) s.solve_ms.push_back(11 - i);
  EXPECT_DOUBLE_EQ(s.PercentileMs(50), 5.0);
  EXPECT_DOUBLE_EQ(s.PercentileMs(90), 9.0);
  EXPECT_DOUBLE_EQ(s.PercentileMs(99), 10.0);
  EXPECT_DOUBLE_EQ(s.MeanMs(), 5.5);
  EXPECT_DOUBLE_EQ(s.MaxMs(), 10.0);
}

TEST(SrptConfig, RejectsPeriodDifferentFromNmpcInterval) {
  SrptConfig c = NoBudget();
  c.update_period_s = 0.01;
  EXPECT_THAT([&] { SrptController ctl(vs::SingleTrackParams::Paper(), Deterministic(), c); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("update_period_s")));
}

}  // namespace
}  // namespace teleopsim::teleop

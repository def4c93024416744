// Tests of the SRPT NMPC block (teleop/nmpc.h): solutions, constraints, warm starts, failures.
// The OCP's functions and derivatives: nmpc_ocp_test.cc and nmpc_hessian_test.cc.
#include "teleop/nmpc.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/errors.h"
#include "teleop/cubic_spline.h"
#include "tests/teleop/nmpc_test_util.h"

namespace teleopsim::teleop {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using vehicle::SingleTrackParams;
namespace vs = vehicle;
using testing_problems::Straight;
using testing_problems::TestConfig;

constexpr double kDeg = M_PI / 180.0;

TEST(PoseFrames, VehicleFrameWorkedExample) {
  // Vehicle at (10, 5) heading 90 deg (north); a target 3 m north and 1 m west of it, heading
  // 100 deg, is 3 m ahead and 1 m to the left, heading +10 deg, in the vehicle frame.
  const Pose2 v_W{10.0, 5.0, 90.0 * kDeg};
  const Pose2 t_V = ToVehicleFrame(v_W, Pose2{9.0, 8.0, 100.0 * kDeg});
  EXPECT_NEAR(t_V.x, 3.0, 1e-12);
  EXPECT_NEAR(t_V.y, 1.0, 1e-12);
  EXPECT_NEAR(t_V.yaw, 10.0 * kDeg, 1e-12);
  const Pose2 back = ToWorldFrame(v_W, t_V);
  EXPECT_NEAR(back.x, 9.0, 1e-12);
  EXPECT_NEAR(back.y, 8.0, 1e-12);
  // Yaw is wrapped: 350 deg relative heading is -10 deg.
  EXPECT_NEAR(ToVehicleFrame(Pose2{0, 0, 0.0}, Pose2{1, 0, 350.0 * kDeg}).yaw, -10.0 * kDeg, 1e-12);
}

// Reference pose straight ahead at the distance covered in the horizon at the current speed,
// V_ref = V: the optimum is zero steer and zero acceleration (cost exactly 0 there; the
// problem is symmetric in y, so steer is zero to round-off). Speed and acceleration: Ipopt's
// tol = 1e-4 on the scaled KKT error leaves V within ~2e-5 m/s (measured); 1e-4 asserted.
TEST(Nmpc, StraightAheadGivesZeroSteerAndHoldsSpeed) {
  Nmpc nmpc(SingleTrackParams::Paper(), TestConfig());
  const double V = 20.0 / 3.6;
  for (int i = 0; i < 3; ++i) {  // cold, then two warm starts
    const NmpcResult r = nmpc.Solve(Straight(V, Pose2{V * 1.0, 0.0, 0.0}, V));
    ASSERT_TRUE(IsUsable(r.status)) << r.reason;
    EXPECT_NEAR(r.steer_rate_radps, 0.0, 1e-6);
    EXPECT_NEAR(r.accel_mps2, 0.0, 1e-4);
    ASSERT_EQ(r.states.size(), 51u);
    for (const auto& x : r.states) {
      EXPECT_NEAR(x[vs::kDelta], 0.0, 1e-6);
      EXPECT_NEAR(x[vs::kSpeed], V, 1e-4);
    }
    EXPECT_NEAR(r.states.back()[vs::kPosX], V * 1.0, 1e-4);
  }
}

// A pose 1 m to the left, 6 m ahead: the car steers left at the full 10 deg/s first. The
// steer-rate limit makes 1 m in 1 s unreachable: a triangular steer pulse of peak
// 10 deg/s * 0.5 s = 5 deg gives a_y <= V^2/L * 0.087 = 0.89 m/s^2 and y_N of about 0.4 m,
// so the end point falls short of the target.
TEST(Nmpc, LateralTargetSteersTowardsItAtTheRateLimit) {
  Nmpc nmpc(SingleTrackParams::Paper(), TestConfig());
  const NmpcResult r = nmpc.Solve(Straight(5.56, Pose2{6.0, 1.0, 0.0}, 5.56));
  ASSERT_TRUE(IsUsable(r.status)) << r.reason;
  // At the bound up to the interior-point offset (barrier mu 1e-6 / bound multiplier): 1e-5.
  EXPECT_NEAR(r.steer_rate_radps, 10.0 * kDeg, 1e-5);
  EXPECT_GT(r.states.back()[vs::kPosY], 0.3);
  EXPECT_LT(r.states.back()[vs::kPosY], 0.6);
}

// Checks every bound and the friction ellipse on a returned plan, and that the plan obeys
// the RK4 dynamics (constraint tolerance 1e-6 scaled; tyre forces are in kN inside).
void ExpectPlanFeasible(const NmpcResult& r, const NmpcProblem& prob) {
  const SingleTrackParams p = SingleTrackParams::Paper();
  const NmpcConfig c = TestConfig();
  constexpr double kBoundTol = 1e-7;  // Ipopt's bound_relax_factor 1e-8 times O(1) bounds
  ASSERT_EQ(r.inputs.size(), 50u);
  double worst_util = 0.0;
  for (std::size_t k = 0; k < r.inputs.size(); ++k) {
    const auto& u = r.inputs[k];
    const auto& x = r.states[k];
    EXPECT_LE(std::abs(u[vs::kSteerRate]), 10.0 * kDeg + kBoundTol) << k;
    EXPECT_LE(u[vs::kAccel], 1.0 * prob.mu_cons + kBoundTol) << k;
    EXPECT_GE(u[vs::kAccel], -4.0 * prob.mu_cons - kBoundTol) << k;
    if (k > 0) {
      EXPECT_LE(std::abs(x[vs::kDelta]), 25.0 * kDeg + kBoundTol) << k;
      EXPECT_GE(x[vs::kSpeed], -kBoundTol) << k;
    }
    const auto t = vs::SingleTrackTyres<double>(p, prob.mu_cons, x[vs::kBeta], x[vs::kYawRate], x[vs::kDelta],
                                                x[vs::kSpeed], u[vs::kAccel]);
    const double uf = std::hypot(t.zeta_F * p.C_alpha_f * t.alpha_F, t.Fx_F) / (p.mF() * p.g);
    const double ur = std::hypot(t.zeta_R * p.C_alpha_r * t.alpha_R, t.Fx_R) / (p.mR() * p.g);
    worst_util = std::max({worst_util, uf, ur});
    // The paper's ellipse, with the soft constraint's slack (0 when it held).
    EXPECT_LE(uf * uf, prob.mu_cons * prob.mu_cons + r.max_ellipse_slack + 1e-6) << k;
    EXPECT_LE(ur * ur, prob.mu_cons * prob.mu_cons + r.max_ellipse_slack + 1e-6) << k;
    double next[vs::kSt9Size];
    vs::SingleTrack9Rk4Step(p, prob.mu_cons, x.data(), u.data(), c.dt(), next);
    for (int j = 0; j < vs::kSt9Size; ++j) {
      const double scale = (j == vs::kFyF || j == vs::kFyR) ? 1000.0 : 1.0;
      EXPECT_NEAR(r.states[k + 1][j], next[j], 1e-5 * scale) << "node " << k << " state " << j;
    }
  }
  for (int j = 0; j < vs::kSt9Size; ++j)
    EXPECT_NEAR(r.states[0][j], prob.x0[j], 1e-6 * (1 + std::abs(prob.x0[j])));
}

// Constraints hold on every solution of a warm-started sequence of lane-change targets, and
// on a low-friction case where the ellipse binds (mu_cons = 0.25, 1 m offset in 8.8 m at
// 8 m/s: the front axle reaches its 0.25 limit).
TEST(Nmpc, ConstraintsRespectedInEverySolution) {
  Nmpc nmpc(SingleTrackParams::Paper(), TestConfig());
  NmpcProblem prob = Straight(5.56, Pose2{6.0, 0.0, 0.0}, 5.56);
  for (int i = 0; i < 12; ++i) {
    prob.target_V = Pose2{6.0, 1.5 * std::sin(0.5 * i), 0.3 * std::cos(0.5 * i)};
    const NmpcResult r = nmpc.Solve(prob);
    ASSERT_TRUE(IsUsable(r.status)) << i << " " << r.reason;
    ExpectPlanFeasible(r, prob);
    // Feed the predicted next state back as if the car followed the plan (pose reset).
    prob.x0 = r.states[1];
    prob.x0[vs::kPosX] = prob.x0[vs::kPosY] = prob.x0[vs::kYaw] = 0.0;
  }
  Nmpc slippery(SingleTrackParams::Paper(), TestConfig());
  const NmpcProblem snow = Straight(8.0, Pose2{8.8, 1.0, 2 * std::atan(1.0 / 8.8)}, 8.0, 0.25);
  const NmpcResult r = slippery.Solve(snow);
  ASSERT_TRUE(IsUsable(r.status)) << r.reason;
  EXPECT_LT(r.max_ellipse_slack, 1e-4);  // hard ellipse feasible here: the L1 penalty is exact
  ExpectPlanFeasible(r, snow);
  // The ellipse is active: some node uses (almost) all of mu_cons, and the car brakes.
  double max_util = 0.0;
  const SingleTrackParams p = SingleTrackParams::Paper();
  for (std::size_t k = 0; k < r.inputs.size(); ++k) {
    const auto& x = r.states[k];
    const auto t = vs::SingleTrackTyres<double>(p, 0.25, x[vs::kBeta], x[vs::kYawRate], x[vs::kDelta],
                                                x[vs::kSpeed], r.inputs[k][vs::kAccel]);
    max_util = std::max(max_util, std::hypot(t.zeta_F * p.C_alpha_f * t.alpha_F, t.Fx_F) / (p.mF() * p.g));
  }
  EXPECT_GT(max_util, 0.24);
}

// Unreachable poses give a status, never an exception, and no NaN in a usable plan.
// The acados cost convention (stage terms times h) is the same optimum as the unscaled sum
// with the terminal weights times 1 / h = N / T = 50: both solves give the same plan (to
// Ipopt's tolerance, 1e-6 on the inputs; the two NLPs differ only in how the product
// 50 * P is rounded). Against the unscaled sum with the Appendix weights, the terminal
// residual weighs 50x more, so on a reachable lateral target (0.3 m at 6 m, heading 0.1 rad)
// the end point lies closer to the spline: measured 0.4 mm against 25 mm (lateral residual).
TEST(Nmpc, AcadosCostScalingEqualsTerminalWeightsTimesN) {
  const NmpcProblem prob = Straight(5.56, Pose2{6.0, 0.3, 0.1}, 5.56);
  NmpcConfig acados = TestConfig();
  acados.stage_cost_times_dt = true;
  NmpcConfig heavy = TestConfig();
  heavy.p_lateral *= heavy.num_intervals / heavy.horizon_s;
  heavy.p_heading *= heavy.num_intervals / heavy.horizon_s;
  Nmpc a(SingleTrackParams::Paper(), acados), h(SingleTrackParams::Paper(), heavy),
      s(SingleTrackParams::Paper(), TestConfig());
  const NmpcResult ra = a.Solve(prob), rh = h.Solve(prob), rs = s.Solve(prob);
  ASSERT_TRUE(IsUsable(ra.status) && IsUsable(rh.status) && IsUsable(rs.status))
      << ra.reason << rh.reason << rs.reason;
  for (std::size_t k = 0; k < ra.inputs.size(); ++k) {
    EXPECT_NEAR(ra.inputs[k][vs::kSteerRate], rh.inputs[k][vs::kSteerRate], 1e-6) << k;
    EXPECT_NEAR(ra.inputs[k][vs::kAccel], rh.inputs[k][vs::kAccel], 1e-6) << k;
  }
  const CubicSpline spline =
      CubicSpline::FromPoseTarget(prob.target_V.x, prob.target_V.y, prob.target_V.yaw, 0.0);
  auto lateral_residual = [&](const NmpcResult& r) {
    const auto& xN = r.states.back();
    return std::abs(spline.Value(xN[vs::kPosX]) - xN[vs::kPosY]);
  };
  RecordProperty("residual_acados_m", std::to_string(lateral_residual(ra)));
  RecordProperty("residual_sum_m", std::to_string(lateral_residual(rs)));
  EXPECT_LT(lateral_residual(ra), 0.2 * lateral_residual(rs));
  EXPECT_GT(lateral_residual(rs), 0.005);  // the unscaled sum trades the end point for input cost
  ExpectPlanFeasible(ra, prob);
}

TEST(Nmpc, UnreachablePoseGivesStatus) {
  Nmpc nmpc(SingleTrackParams::Paper(), TestConfig());
  // 3 m ahead, heading 90 deg to the left: tan(psi_ref) is clamped at 80 deg.
  NmpcResult r;
  ASSERT_NO_THROW(r = nmpc.Solve(Straight(5.56, Pose2{3.0, 0.0, 90.0 * kDeg}, 5.56)));
  EXPECT_FALSE(r.reason.empty());
  if (IsUsable(r.status)) {
    ExpectPlanFeasible(r, Straight(5.56, Pose2{3.0, 0.0, 90.0 * kDeg}, 5.56));
  }
  // 3 m to the side (90 deg off the heading): the spline is undefined at x_ref = 0.
  ASSERT_NO_THROW(r = nmpc.Solve(Straight(5.56, Pose2{0.0, 3.0, 90.0 * kDeg}, 5.56)));
  EXPECT_EQ(r.status, SolveStatus::kInfeasible);
  EXPECT_THAT(r.reason, HasSubstr("not ahead"));
  // Behind the car.
  EXPECT_EQ(nmpc.Solve(Straight(5.56, Pose2{-4.0, 0.0, 0.0}, 5.56)).status, SolveStatus::kInfeasible);
}

// A NaN in x0 is a numerical failure, and the next good problem solves again.
TEST(Nmpc, NanInStateIsNumericalFailureAndRecovers) {
  Nmpc nmpc(SingleTrackParams::Paper(), TestConfig());
  const NmpcProblem good = Straight(5.56, Pose2{5.6, 0.3, 0.0}, 5.56);
  ASSERT_TRUE(IsUsable(nmpc.Solve(good).status));
  NmpcProblem bad = good;
  bad.x0[vs::kYawRate] = std::numeric_limits<double>::quiet_NaN();
  NmpcResult r;
  ASSERT_NO_THROW(r = nmpc.Solve(bad));
  EXPECT_EQ(r.status, SolveStatus::kNumericalFailure);
  const NmpcResult again = nmpc.Solve(good);
  EXPECT_TRUE(IsUsable(again.status)) << again.reason;
  EXPECT_TRUE(std::isfinite(again.steer_rate_radps));
}

// The wall-clock deadline (intermediate_callback) stops a warm-started solve with kTimeLimit;
// the cold first solve is exempt (initialisation). 1 us is always exceeded by one iteration.
TEST(Nmpc, DeadlineGivesTimeLimitOnWarmSolves) {
  NmpcConfig c = TestConfig();
  c.deadline_ms = 1e-3;
  Nmpc nmpc(SingleTrackParams::Paper(), c);
  EXPECT_TRUE(IsUsable(nmpc.Solve(Straight(5.56, Pose2{5.6, 0.0, 0.0}, 5.56)).status));
  const NmpcResult r = nmpc.Solve(Straight(5.56, Pose2{5.6, 0.8, 0.2}, 5.56));
  EXPECT_EQ(r.status, SolveStatus::kTimeLimit) << r.reason;
}

TEST(NmpcConfig, ValidateNamesTheField) {
  NmpcConfig c;
  c.num_intervals = 1;
  EXPECT_THAT([&] { c.Validate(); }, ThrowsMessage<InputError>(HasSubstr("num_intervals")));
  c = NmpcConfig{};
  c.deadline_ms = -1;
  EXPECT_THAT([&] { c.Validate(); }, ThrowsMessage<InputError>(HasSubstr("deadline_ms")));
}

}  // namespace
}  // namespace teleopsim::teleop

// Tests of the SRPT NMPC (teleop/nmpc.h): NLP derivatives, solutions, constraints, failures.
#include "teleop/nmpc.h"

#include <cmath>
#include <limits>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "teleop/cubic_spline.h"
#include "vehicle/errors.h"

namespace teleopsim::teleop {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using vehicle::SingleTrackParams;
namespace vs = vehicle;

constexpr double kDeg = M_PI / 180.0;

NmpcProblem Straight(double V, Pose2 target, double v_ref, double mu = 0.9) {
  NmpcProblem p;
  p.x0.fill(0.0);
  p.x0[vs::kSpeed] = V;
  p.target_V = target;
  p.v_ref_mps = v_ref;
  p.mu_cons = mu;
  return p;
}

NmpcConfig TestConfig() {
  NmpcConfig c;
  c.deadline_ms = 0;  // tests must not depend on machine speed
  return c;
}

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

// A problem in the middle of a left turn, used for the derivative checks.
NmpcProblem Cornering() {
  NmpcProblem p = Straight(5.5, Pose2{5.0, 1.5, 0.5}, 6.0, 0.9);
  p.x0[vs::kBeta] = 0.01;
  p.x0[vs::kYawRate] = 0.2;
  p.x0[vs::kFyF] = 700.0;
  p.x0[vs::kFyR] = 600.0;
  p.x0[vs::kDelta] = 0.06;
  return p;
}

// Random points near a rollout: every variable perturbed (seeded, so reproducible).
std::vector<Eigen::VectorXd> RandomPoints(const NmpcNlpProbe& probe) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  std::vector<Eigen::VectorXd> pts;
  for (int t = 0; t < 3; ++t) {
    Eigen::VectorXd w = probe.Rollout(0.05 * (t - 1), 0.3 * (t - 1) + 0.05);
    for (int i = 0; i < w.size(); ++i) w[i] += 0.02 * uni(rng) * (1.0 + std::abs(w[i]));
    pts.push_back(w);
  }
  return pts;
}

// Central differences have error h^2 f'''/6 + eps f / h ~ 1e-7 relative at h = 1e-5 for
// these O(1)-scaled variables; 2e-5 relative (+2e-6 absolute) covers the worst entries.
constexpr double kFdStep = 1e-5;
constexpr double kFdRelTol = 2e-5, kFdAbsTol = 2e-6;

TEST(NmpcNlp, GradientMatchesFiniteDifferences) {
  const NmpcNlpProbe probe(SingleTrackParams::Paper(), TestConfig(), Cornering());
  for (const Eigen::VectorXd& w : RandomPoints(probe)) {
    const Eigen::VectorXd g = probe.Gradient(w);
    for (int i = 0; i < w.size(); ++i) {
      Eigen::VectorXd a = w, b = w;
      a[i] += kFdStep;
      b[i] -= kFdStep;
      const double fd = (probe.Objective(a) - probe.Objective(b)) / (2 * kFdStep);
      ASSERT_NEAR(g[i], fd, kFdAbsTol + kFdRelTol * std::abs(fd)) << "variable " << i;
    }
  }
}

// The sparse Jacobian (structure kDep in nmpc.cc) against a dense finite-difference one: an
// entry missing from the sparsity pattern would show up as a mismatch here.
TEST(NmpcNlp, ConstraintJacobianMatchesFiniteDifferences) {
  const NmpcNlpProbe probe(SingleTrackParams::Paper(), TestConfig(), Cornering());
  for (const Eigen::VectorXd& w : RandomPoints(probe)) {
    const Eigen::MatrixXd J = probe.ConstraintJacobian(w);
    ASSERT_EQ(J.rows(), probe.num_constraints());
    double worst = 0.0;
    for (int i = 0; i < w.size(); ++i) {
      Eigen::VectorXd a = w, b = w;
      a[i] += kFdStep;
      b[i] -= kFdStep;
      const Eigen::VectorXd fd = (probe.Constraints(a) - probe.Constraints(b)) / (2 * kFdStep);
      for (int r = 0; r < fd.size(); ++r) {
        const double err = std::abs(J(r, i) - fd[r]) / (kFdAbsTol + kFdRelTol * std::abs(fd[r]));
        worst = std::max(worst, err);
        ASSERT_LE(err, 1.0) << "row " << r << " col " << i << " J " << J(r, i) << " fd " << fd[r];
      }
    }
    EXPECT_LE(worst, 1.0);
  }
}

// Where the terminal residuals vanish the Gauss-Newton Hessian equals the exact Hessian of
// the cost (the stage terms are quadratic), so it must match finite differences of the
// gradient there.
TEST(NmpcNlp, GaussNewtonHessianIsExactAtZeroResidual) {
  const NmpcProblem prob = Cornering();
  NmpcConfig config = TestConfig();
  config.hessian = NmpcHessian::kGaussNewton;
  const NmpcNlpProbe probe(SingleTrackParams::Paper(), config, prob);
  Eigen::VectorXd w = probe.Rollout(0.02, 0.1);
  const int n = probe.num_variables();
  // Terminal node: the last 9 state variables before the 2N slacks.
  const int xN = n - 2 * TestConfig().num_intervals - vs::kSt9Size;
  const CubicSpline s = CubicSpline::FromPoseTarget(prob.target_V.x, prob.target_V.y,
                                                    prob.target_V.yaw, prob.x0[vs::kBeta]);
  w[xN + vs::kPosY] = s.Value(w[xN + vs::kPosX]);
  w[xN + vs::kYaw] = std::atan(s.Slope(w[xN + vs::kPosX]));
  const Eigen::MatrixXd H = probe.Hessian(w, Eigen::VectorXd::Zero(probe.num_constraints()));
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd a = w, b = w;
    a[i] += kFdStep;
    b[i] -= kFdStep;
    const Eigen::VectorXd fd = (probe.Gradient(a) - probe.Gradient(b)) / (2 * kFdStep);
    for (int j = 0; j < n; ++j)
      ASSERT_NEAR(H(j, i), fd[j], 1e-4 * (1.0 + std::abs(fd[j]))) << j << "," << i;
  }
}

// The kinematic curvature term approximates lambda' d2g for the position rows at Euler level;
// against the exact curvature of the RK4 step (finite differences of J' lambda) the
// (beta, yaw, V) blocks agree within 10 % (h = 20 ms: the RK4 stages move theta by h r, V by
// h a, and beta/yaw also enter through the other rows of the step).
TEST(NmpcNlp, KinematicCurvatureApproximatesPositionRows) {
  const NmpcProblem prob = Cornering();
  const NmpcNlpProbe probe(SingleTrackParams::Paper(), TestConfig(), prob);
  const Eigen::VectorXd w = probe.Rollout(0.02, 0.1);
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(probe.num_constraints());
  const int k = 10, row_x = (k + 1) * vs::kSt9Size + vs::kPosX;  // node k+1's x, y rows
  lambda[row_x] = 30.0;
  lambda[row_x + 1] = -20.0;
  const Eigen::MatrixXd H = probe.Hessian(w, lambda) - probe.Hessian(w, 0 * lambda);
  const int base = k * (vs::kSt9Size + int{vs::kStInputSize});
  const int idx[3] = {base + vs::kBeta, base + vs::kYaw, base + vs::kSpeed};
  for (int a : idx) {
    Eigen::VectorXd p = w, m = w;
    p[a] += kFdStep;
    m[a] -= kFdStep;
    const Eigen::VectorXd fd = (probe.ConstraintJacobian(p).transpose() * lambda -
                                probe.ConstraintJacobian(m).transpose() * lambda) / (2 * kFdStep);
    for (int b : idx) {
      if (a == idx[2] && b == idx[2]) continue;  // d2/dV2 = 0 in both
      EXPECT_NEAR(H(b, a), fd[b], 0.1 * std::abs(fd[b]) + 1e-6) << a << "," << b;
    }
  }
}

// kEulerExact: the dynamics block equals -h S (sum_j lambda_j / S_j d2 f_j) S with f the
// continuous eq. (statesDot), checked against second central differences of f (step 1e-4:
// truncation ~1e-8 relative, round-off eps |f| / step^2 ~ 1e-6 N-scale, hence the tolerance);
// and it approximates the exact curvature of the RK4 step (finite differences of J' lambda)
// only to the O(h) error of the Euler-level model: measured 51 % worst entrywise on the
// entries above 10 % of the largest (h V / lambda = 0.37 for the tyre lag at 5.5 m/s, so
// the RK4 stages' higher-order terms are not small); 60 % is asserted. It is a Hessian
// approximation for Ipopt's Newton steps, not a derivative Ipopt relies on for feasibility.
TEST(NmpcNlp, EulerExactCurvatureMatchesContinuousModel) {
  const SingleTrackParams p = SingleTrackParams::Paper();
  const NmpcProblem prob = Cornering();
  NmpcConfig config = TestConfig();
  config.hessian = NmpcHessian::kEulerExact;
  const NmpcNlpProbe probe(p, config, prob);
  const Eigen::VectorXd w = probe.Rollout(0.05, -0.3);
  constexpr int kNx = vs::kSt9Size, kNu = vs::kStInputSize, kNz = kNx + kNu;
  const int k = 7;
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(probe.num_constraints());
  const double lam_node[kNx] = {3.0, -2.0, 1.5, 0.7, -0.4, 20.0, -15.0, 0.5, 2.0};
  lambda.segment<kNx>((k + 1) * kNx) = Eigen::Map<const Eigen::Matrix<double, kNx, 1>>(lam_node);
  const Eigen::MatrixXd H = probe.Hessian(w, lambda) - probe.Hessian(w, 0 * lambda);
  const double scale[kNz] = {1, 1, 1, 1000, 1000, 1, 1, 1, 1, 1, 1};
  const int base = k * kNz;
  // phi(z) = sum_j (lambda_j / S_j) f_j(S z)
  const auto phi = [&](const Eigen::VectorXd& ww) {
    double x[kNx], u[2], fx[kNx];
    for (int j = 0; j < kNx; ++j) x[j] = ww[base + j] * scale[j];
    u[0] = ww[base + kNx];
    u[1] = ww[base + kNx + 1];
    vs::SingleTrack9Derivative(p, prob.mu_cons, x, u, fx);
    double s = 0;
    for (int j = 0; j < kNx; ++j) s += lam_node[j] / scale[j] * fx[j];
    return s;
  };
  const double h = config.dt(), st = 1e-4;
  const int curved[9] = {vs::kBeta, vs::kYawRate, vs::kYaw, vs::kFyF, vs::kFyR, vs::kDelta,
                         vs::kSpeed, kNx + vs::kSteerRate, kNx + vs::kAccel};
  double worst_rk4 = 0;
  for (int a : curved)
    for (int b : curved) {
      Eigen::VectorXd pp = w, pm = w, mp = w, mm = w;
      pp[base + a] += st, pp[base + b] += st;
      pm[base + a] += st, pm[base + b] -= st;
      mp[base + a] -= st, mp[base + b] += st;
      mm[base + a] -= st, mm[base + b] -= st;
      const double d2 = (phi(pp) - phi(pm) - phi(mp) + phi(mm)) / (4 * st * st);
      EXPECT_NEAR(H(base + a, base + b), -h * d2, 1e-6 + 1e-4 * std::abs(h * d2)) << a << "," << b;
    }
  // Against the RK4 step's exact curvature on the dominant (largest) entries.
  Eigen::MatrixXd exact(kNz, kNz);
  for (int a = 0; a < kNz; ++a) {
    Eigen::VectorXd pa = w, ma = w;
    pa[base + a] += kFdStep;
    ma[base + a] -= kFdStep;
    const Eigen::VectorXd g = (probe.ConstraintJacobian(pa).transpose() * lambda -
                               probe.ConstraintJacobian(ma).transpose() * lambda) / (2 * kFdStep);
    exact.col(a) = g.segment(base, kNz);
  }
  const double big = exact.cwiseAbs().maxCoeff();
  for (int a = 0; a < kNz; ++a)
    for (int b = 0; b < kNz; ++b)
      if (std::abs(exact(a, b)) > 0.1 * big)
        worst_rk4 = std::max(worst_rk4, std::abs(H(base + a, base + b) - exact(a, b)) / std::abs(exact(a, b)));
  EXPECT_LT(worst_rk4, 0.6);
  RecordProperty("worst_relative_vs_rk4", std::to_string(worst_rk4));
}

// The Jet2 evaluation of the dynamics curvature (teleop/jet2.h, used) against Eigen's
// nested AutoDiffScalar over the same 9 variables (the reference, kept for this test): the
// same derivatives by two implementations of the same rules, so they agree to round-off;
// 1e-12 relative to the largest entry (measured differences ~1e-15).
TEST(NmpcNlp, JetCurvatureEqualsNestedAutoDiff) {
  NmpcConfig config = TestConfig();
  config.hessian = NmpcHessian::kEulerExact;
  NmpcNlpProbe probe(SingleTrackParams::Paper(), config, Cornering());
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> uni(-3.0, 3.0);
  Eigen::VectorXd lambda(probe.num_constraints());
  for (int i = 0; i < lambda.size(); ++i) lambda[i] = uni(rng);
  std::vector<double> fast(probe.num_hessian_entries()), ref(fast.size());
  for (const Eigen::VectorXd& w : RandomPoints(probe)) {
    probe.set_reference_curvature(false);
    probe.HessianValues(w, lambda, fast.data());
    probe.set_reference_curvature(true);
    probe.HessianValues(w, lambda, ref.data());
    double big = 0, worst = 0;
    for (std::size_t e = 0; e < ref.size(); ++e) big = std::max(big, std::abs(ref[e]));
    for (std::size_t e = 0; e < ref.size(); ++e) worst = std::max(worst, std::abs(fast[e] - ref[e]));
    EXPECT_GT(big, 1e-3);
    EXPECT_LT(worst, 1e-12 * big);
  }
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
    const auto t = vs::SingleTrackTyres<double>(p, prob.mu_cons, x[vs::kBeta], x[vs::kYawRate],
                                                x[vs::kDelta], x[vs::kSpeed], u[vs::kAccel]);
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
  for (int j = 0; j < vs::kSt9Size; ++j) EXPECT_NEAR(r.states[0][j], prob.x0[j], 1e-6 * (1 + std::abs(prob.x0[j])));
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
    const auto t = vs::SingleTrackTyres<double>(p, 0.25, x[vs::kBeta], x[vs::kYawRate],
                                                x[vs::kDelta], x[vs::kSpeed], r.inputs[k][vs::kAccel]);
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
  Nmpc a(SingleTrackParams::Paper(), acados), h(SingleTrackParams::Paper(), heavy), s(SingleTrackParams::Paper(), TestConfig());
  const NmpcResult ra = a.Solve(prob), rh = h.Solve(prob), rs = s.Solve(prob);
  ASSERT_TRUE(IsUsable(ra.status) && IsUsable(rh.status) && IsUsable(rs.status)) << ra.reason << rh.reason << rs.reason;
  for (std::size_t k = 0; k < ra.inputs.size(); ++k) {
    EXPECT_NEAR(ra.inputs[k][vs::kSteerRate], rh.inputs[k][vs::kSteerRate], 1e-6) << k;
    EXPECT_NEAR(ra.inputs[k][vs::kAccel], rh.inputs[k][vs::kAccel], 1e-6) << k;
  }
  const CubicSpline spline = CubicSpline::FromPoseTarget(prob.target_V.x, prob.target_V.y, prob.target_V.yaw, 0.0);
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

TEST(NmpcProblemJson, RoundTripsExactly) {
  NmpcProblem p = Cornering();
  p.x0[vs::kFyF] = 1234.5678901234567;
  const NmpcProblem q = NmpcProblemFromJsonLine(ToJsonLine(p));
  for (int i = 0; i < vs::kSt9Size; ++i) EXPECT_EQ(p.x0[i], q.x0[i]);
  EXPECT_EQ(p.target_V.x, q.target_V.x);
  EXPECT_EQ(p.target_V.yaw, q.target_V.yaw);
  EXPECT_EQ(p.v_ref_mps, q.v_ref_mps);
  EXPECT_EQ(p.mu_cons, q.mu_cons);
}

TEST(NmpcProblemJson, BadLinesNameTheField) {
  EXPECT_THAT([] { NmpcProblemFromJsonLine(R"({"x0":[1,2],"target":[1,2,3],"v_ref":1,"mu_cons":0.9})", "p.jsonl", 3); },
              ThrowsMessage<InputError>(HasSubstr("p.jsonl: line 3: x0")));
  EXPECT_THAT([] { NmpcProblemFromJsonLine(R"({"x0":[0,0,0,0,0,0,0,0,5],"target":[1,2,3],"v_ref":1,"mu_cons":0})", "p.jsonl", 4); },
              ThrowsMessage<InputError>(HasSubstr("line 4: mu_cons")));
  EXPECT_THAT([] { NmpcProblemFromJsonLine("{not json", "p.jsonl", 5); },
              ThrowsMessage<InputError>(HasSubstr("line 5")));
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

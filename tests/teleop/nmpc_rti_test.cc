// Tests of the real-time-iteration NMPC solver (teleop/nmpc_rti.h): one RTI step against the
// SQP step computed densely from the OCP's own functions (tests/teleop/dense_qp.h), and
// repeated RTI steps against Ipopt's optimum.
#include "teleop/nmpc_rti.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "teleop/nmpc.h"
#include "teleop/nmpc_io.h"
#include "tests/teleop/dense_qp.h"
#include "tests/teleop/nmpc_test_util.h"

namespace teleopsim::teleop {
namespace {

using testing_problems::DenseNlp;
using testing_problems::Straight;
using testing_problems::TestConfig;
using vehicle::SingleTrackParams;

NmpcConfig GaussNewtonConfig() {
  NmpcConfig c = TestConfig();
  c.hessian = NmpcHessian::kGaussNewton;  // DenseNlp's Hessian with lambda = 0: the QP's
  return c;
}

NmpcConfig RtiConfig() {
  NmpcConfig c = TestConfig();
  c.solver = NmpcSolver::kRti;
  return c;
}

// Ipopt's optimum of `prob` to tol 1e-9 (the reference the RTI must reach).
NmpcResult IpoptOptimum(const NmpcProblem& prob) {
  NmpcConfig c = TestConfig();
  c.tol = 1e-9;
  c.max_iter = 300;
  Nmpc ipopt(SingleTrackParams::Paper(), c);
  return ipopt.Solve(prob);
}

// A cold RTI solve of `prob` (SQP to rti_step_tol) with a fresh solver.
NmpcResult ColdRti(const NmpcProblem& prob) {
  Nmpc rti(SingleTrackParams::Paper(), RtiConfig());
  return rti.Solve(prob);
}

// The largest difference of any input at any interval [rad/s or m/s^2].
double MaxInputError(const NmpcResult& a, const NmpcResult& b) {
  double err = 0;
  for (std::size_t k = 0; k < b.inputs.size(); ++k)
    for (int j = 0; j < 2; ++j) err = std::max(err, std::abs(a.inputs[k][j] - b.inputs[k][j]));
  return err;
}

// The SQP subproblem at w, built densely from NmpcOcp's cost gradient, constraint values,
// Jacobian triplets and bounds and NmpcLagrangianHessian's Gauss-Newton Hessian: everything
// the RTI assembles per stage, without its stage code.
testing_qp::DenseQp DenseSqpQp(const DenseNlp& nlp, const Eigen::VectorXd& w) {
  const NmpcLayout& ly = nlp.layout();
  const int n = ly.n(), m = ly.m(), me = (ly.N + 1) * NmpcLayout::kNx;
  Eigen::VectorXd xl(n), xu(n), gl(m), gu(m);
  nlp.ocp().Bounds(xl.data(), xu.data(), gl.data(), gu.data());
  const Eigen::VectorXd g = nlp.Constraints(w);
  const Eigen::MatrixXd J = nlp.ConstraintJacobian(w);
  testing_qp::DenseQp qp;
  qp.H = nlp.Hessian(w, Eigen::VectorXd::Zero(m));
  qp.g = nlp.Gradient(w);
  qp.Aeq = J.topRows(me);
  qp.beq = gl.head(me) - g.head(me);
  std::vector<Eigen::VectorXd> rows;
  std::vector<double> rhs;
  for (int r = me; r < m; ++r) {  // ellipse rows: g <= mu^2
    rows.push_back(J.row(r).transpose());
    rhs.push_back(gu[r] - g[r]);
  }
  for (int i = 0; i < n; ++i) {
    if (xl[i] > -1e19) {
      rows.push_back(-Eigen::VectorXd::Unit(n, i));
      rhs.push_back(-(xl[i] - w[i]));
    }
    if (xu[i] < 1e19) {
      rows.push_back(Eigen::VectorXd::Unit(n, i));
      rhs.push_back(xu[i] - w[i]);
    }
  }
  qp.Ain.resize(static_cast<int>(rows.size()), n);
  qp.bin.resize(static_cast<int>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    qp.Ain.row(static_cast<int>(i)) = rows[i].transpose();
    qp.bin[static_cast<int>(i)] = rhs[i];
  }
  return qp;
}

// One RTI step (cold QP, one SQP step) from a perturbed rollout (non-zero defects, a
// non-trivial linearisation) equals the dense SQP step: on the active set where the RTI's
// step ends, the dense KKT solve is feasible with non-negative multipliers (so it is the
// QP's optimum) and within 1e-6 of the RTI's step (scaled NLP variables; the IPM is run to
// complementarity 1e-10 here). Two problems: a 1 m lateral target at 20 km/h (steer-rate bound
// active) and a low-friction one (mu_cons 0.25) where the linearised ellipse binds.
TEST(NmpcRti, OneStepEqualsTheDenseSqpStep) {
  const NmpcProblem problems[] = {Straight(5.56, Pose2{6.0, 1.0, 0.0}, 5.56),
                                  Straight(8.0, Pose2{8.8, 1.0, 2 * std::atan(1.0 / 8.8)}, 8.0, 0.25)};
  for (const NmpcProblem& prob : problems) {
    const DenseNlp nlp(SingleTrackParams::Paper(), GaussNewtonConfig(), prob);
    const NmpcLayout& ly = nlp.layout();
    Eigen::VectorXd w = nlp.Rollout(0.05, 0.0);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    for (int k = 1; k <= ly.N; ++k)
      for (int j = 0; j < NmpcLayout::kNx; ++j) w[ly.X(k, j)] += 1e-3 * uni(rng);
    for (int k = 0; k < ly.N; ++k)
      for (int a = 0; a < NmpcLayout::kAxles; ++a) w[ly.S(k, a)] = 0.01;
    NmpcRtiSolver rti(&nlp.ocp());
    // Tight QP tolerances: at the defaults (largest t_i l_i <= 1e-6, chosen for speed) an
    // almost-active steer-rate bound late in the horizon (slack 1e-4, multiplier 1e-2) moves
    // that input by ~7e-3 rad/s from the QP's exact optimum; u_0 is unaffected (docs/nmpc.md).
    rti.ipm_options().tol_complementarity = 1e-10;
    rti.ipm_options().tol_stationarity = 1e-9;
    rti.ipm_options().tol_feasibility = 1e-10;
    NmpcWarmStart point = NmpcWarmStart::Zeros(ly);
    point.primal.assign(w.data(), w.data() + w.size());
    const NmpcRtiRun run = rti.Solve(&point, /*warm=*/false, /*max_steps=*/1);
    ASSERT_NE(run.status, SolveStatus::kNumericalFailure) << run.reason;
    const Eigen::VectorXd step = Eigen::Map<const Eigen::VectorXd>(point.primal.data(), ly.n()) - w;
    const testing_qp::DenseQp qp = DenseSqpQp(nlp, w);
    const std::vector<int> act = testing_qp::ActiveRows(qp, step, 1e-6);
    const testing_qp::DenseSolution ref = testing_qp::SolveOnActiveSet(qp, act);
    EXPECT_LE(ref.max_violation, 1e-8);
    EXPECT_GE(ref.min_multiplier, -1e-7);
    EXPECT_LE((step - ref.d).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_GE(act.size(), 5u);  // bounds (and, at mu 0.25, ellipse rows) active
  }
}

// Ipopt's optimum (tol 1e-9, the default Euler-exact Hessian) of five problems (straight,
// the 1 m lateral target at the steer-rate limit, cornering, the low-friction target where
// the ellipse binds, and one recorded on the paper track: update 1503 of a default srpt run,
// `run --record-nmpc`, the sharpest target of the run, 1.3 m right at -0.39 rad in 5.4 m)
// and the RTI's: both a cold RTI solve (SQP to rti_step_tol) and 40 single RTI steps
// with warm-started multipliers from the rollout on the fixed problem reach it, every input
// of the horizon within 1e-4 (rad/s, m/s^2). Gauss-Newton SQP converges linearly to the
// same KKT point; Ipopt's interior point leaves active bounds ~1e-6 inside.
TEST(NmpcRti, RepeatedStepsConvergeToIpoptsOptimum) {
  const NmpcProblem problems[] = {
      Straight(5.56, Pose2{5.56, 0.0, 0.0}, 5.56), Straight(5.56, Pose2{6.0, 1.0, 0.0}, 5.56),
      testing_problems::Cornering(), Straight(8.0, Pose2{8.8, 0.5, 2 * std::atan(0.5 / 8.8)}, 8.0, 0.25),
      NmpcProblemFromJsonLine(R"({"mu_cons":0.9,"target":[5.376621447477546,-1.3042604683002237,)"
                              R"(-0.39176663392563493],"v_ref":5.555555555555555,"x0":[-0.07558077653507647,)"
                              R"(-0.31897586525128885,0.0,-1045.9421985651716,-1049.653676488537,0.0,0.0,)"
                              R"(-0.172779884518254,5.555223209224552]})")};
  for (const NmpcProblem& prob : problems) {
    const NmpcResult ref = IpoptOptimum(prob);
    ASSERT_EQ(ref.status, SolveStatus::kConverged) << ref.reason;

    const NmpcConfig cr = RtiConfig();
    const NmpcResult cold = ColdRti(prob);
    ASSERT_EQ(cold.status, SolveStatus::kConverged) << cold.reason;
    double err = MaxInputError(cold, ref);
    EXPECT_LE(err, 1e-4) << "cold RTI, x_ref " << prob.target_V.x << ", " << cold.iterations << " SQP steps";
    // Ipopt relaxes bounds by its bound_relax_factor (1e-8): its 100 slacks may end at -1e-8,
    // worth rho 100 1e-8 = 1e-3 of cost.
    EXPECT_NEAR(cold.cost, ref.cost, 2e-3 + 1e-4 * std::abs(ref.cost));

    NmpcOcp ocp(SingleTrackParams::Paper(), cr);
    ocp.SetProblem(prob);
    NmpcRtiSolver solver(&ocp);
    NmpcWarmStart point = NmpcWarmStart::Zeros(ocp.layout());
    ocp.Rollout(0.0, 0.0, 0.0, point.primal.data());
    for (int i = 0; i < 40; ++i) {
      const NmpcRtiRun run = solver.Solve(&point, /*warm=*/i > 0, 1);
      ASSERT_TRUE(IsUsable(run.status) || run.status == SolveStatus::kIterationLimit) << run.reason;
    }
    const NmpcLayout& ly = ocp.layout();
    err = 0;
    for (int k = 0; k < ly.N; ++k)
      for (int j = 0; j < 2; ++j) err = std::max(err, std::abs(point.primal[ly.U(k, j)] - ref.inputs[k][j]));
    EXPECT_LE(err, 1e-4) << "40 RTI steps, x_ref " << prob.target_V.x;
  }
}

// A target beyond reach on low friction (1 m offset in 8.8 m at 8 m/s, mu 0.25; Ipopt's own
// Gauss-Newton mode fails here, docs/nmpc.md): full Gauss-Newton steps oscillate with a
// growing amplitude (measured: 40 undamped single steps end 0.11 rad/s from Ipopt's inputs,
// 30 full steps from the rollout never meet rti_step_tol), so the cold solve damps its SQP
// iterations by the L1 merit line search once they stop contracting; it then converges to
// Ipopt's optimum (tol 1e-9), every input within 1e-4.
TEST(NmpcRti, ColdSolveConvergesWhereFullGaussNewtonStepsOscillate) {
  const NmpcProblem prob = Straight(8.0, Pose2{8.8, 1.0, 2 * std::atan(1.0 / 8.8)}, 8.0, 0.25);
  const NmpcResult ref = IpoptOptimum(prob);
  ASSERT_EQ(ref.status, SolveStatus::kConverged) << ref.reason;
  const NmpcResult cold = ColdRti(prob);
  ASSERT_EQ(cold.status, SolveStatus::kConverged) << cold.reason;
  EXPECT_LE(cold.iterations, RtiConfig().rti_cold_max_iterations);
  EXPECT_LE(MaxInputError(cold, ref), 1e-4) << cold.iterations << " SQP steps";
}

// Failures are statuses: a target behind the car and NaN data, as with Ipopt.
// A restart from standstill recorded on the A10 motorway net (scenarios/osm/a10kw.yaml, seed
// 1, `run --record-nmpc`: the first solve after a stop, so cold; 1.0 m/s, target 2.6 m ahead
// and 0.7 m left at 0.29 rad, steer 0.155 rad). With the warm floor 0.995 of the interior
// point's fraction to the boundary, its first QP jammed (one steer-rate box's two multipliers
// swapping at a complementarity of ~0.3, 50 iterations, then 400 when allowed: the run's one
// failed rti update); with the cold floor 0.95 the cold solve converges in 5 SQP steps, 16
// IPM iterations in all (measured), to Ipopt's optimum: every input within 1e-4 (as the tests
// above).
TEST(NmpcRti, ColdRestartFromStandstillOnTheA10NetConverges) {
  const NmpcProblem prob = NmpcProblemFromJsonLine(
      R"({"mu_cons":0.9,"target":[2.6478348440340795,0.6813674327008544,0.28999854505468026],)"
      R"("v_ref":0.9390832705612557,"x0":[0.0741823876906013,0.05170714015409833,0.0,118.27789899078701,)"
      R"(61.489863192431145,0.0,0.0,0.15535693940490308,1.0016344997288504]})");
  const NmpcResult r = ColdRti(prob);
  ASSERT_EQ(r.status, SolveStatus::kConverged) << r.reason;
  EXPECT_LE(r.iterations, 8);
  EXPECT_LE(r.qp_iterations, 30);
  const NmpcResult ref = IpoptOptimum(prob);
  ASSERT_TRUE(IsUsable(ref.status));
  EXPECT_LE(MaxInputError(r, ref), 1e-4);
}

// A restart from standstill at the steer limit recorded in Adlershof (adlershof_a.yaml, seed
// 3; 1.0 m/s, steer -0.436 rad, target 2.5 m ahead and 1.15 m right at -0.59 rad): the cold
// Gauss-Newton SQP circles the optimum (measured: objective 4.48500 +- 4e-5 from step 2 on,
// defects <= 4e-9, steps 2e-5..6e-4, 120 steps without meeting rti_step_tol 1e-6), so it
// ends at the acceptable tolerance: a usable plan, whose applied inputs u_0 are within 1e-3
// of Ipopt's optimum (the steps' size) instead of a failed update and a safe stop.
TEST(NmpcRti, ColdSqpCirclingTheOptimumEndsAcceptable) {
  const NmpcProblem prob = NmpcProblemFromJsonLine(
      R"({"mu_cons":0.9,"target":[2.5024763001799486,-1.153541462729642,-0.5853438205611234],)"
      R"("v_ref":1.5115998914552327,"x0":[-0.22424029300318404,-0.148198059361177,0.0,-152.98667196310979,)"
      R"(-99.68251864247956,0.0,0.0,-0.4355195796745957,1.0073578244850006]})");
  const NmpcResult r = ColdRti(prob);
  EXPECT_EQ(r.status, SolveStatus::kAcceptable) << r.reason;
  EXPECT_EQ(r.iterations, RtiConfig().rti_cold_max_iterations);
  const NmpcResult ref = IpoptOptimum(prob);
  ASSERT_TRUE(IsUsable(ref.status));
  EXPECT_NEAR(r.steer_rate_radps, ref.steer_rate_radps, 1e-3);
  EXPECT_NEAR(r.accel_mps2, ref.accel_mps2, 1e-3);
}

TEST(NmpcRti, FailuresAreStatusesNotExceptions) {
  Nmpc nmpc(SingleTrackParams::Paper(), RtiConfig());
  EXPECT_EQ(nmpc.Solve(Straight(5.0, Pose2{-1.0, 0.0, 0.0}, 5.0)).status, SolveStatus::kInfeasible);
  NmpcProblem nan = Straight(5.0, Pose2{5.0, 0.0, 0.0}, 5.0);
  nan.x0[vehicle::kBeta] = std::nan("");
  EXPECT_EQ(nmpc.Solve(nan).status, SolveStatus::kNumericalFailure);
  EXPECT_TRUE(IsUsable(nmpc.Solve(Straight(5.0, Pose2{5.0, 0.2, 0.0}, 5.0)).status));
}

}  // namespace
}  // namespace teleopsim::teleop

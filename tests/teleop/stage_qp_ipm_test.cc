// Tests of the stage-structured interior-point QP solver (teleop/stage_qp_ipm.h) against a
// dense solve of the same QP (tests/teleop/dense_qp.h).
#include "teleop/stage_qp_ipm.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "tests/teleop/dense_qp.h"

namespace teleopsim::teleop {
namespace {

using Ipm = StageQpIpm<9, 4, 2>;
constexpr int kX = 9, kW = 4, kZ = Ipm::kNz;

// A random stage QP shaped like the NMPC's: w = (two inputs, two slacks), the inputs boxed
// at +-0.3, slacks >= 0 with a linear cost (like the ellipse's L1 penalty), state 0 bounded
// above by 0.4 at nodes 1..N, two general rows per stage D z - s <= d (feasible for any
// inputs thanks to the slack). The gradient pushes the inputs beyond their boxes, so
// bounds and general rows are active at the solution.
Ipm::Qp RandomQp(int N, std::mt19937& rng) {
  std::normal_distribution<double> n01;
  Ipm::Qp qp;
  qp.Resize(N);
  for (int k = 0; k < N; ++k) {
    Ipm::MatZ M;
    for (int i = 0; i < kZ; ++i)
      for (int j = 0; j < kZ; ++j) M(i, j) = n01(rng);
    M.bottomRows<2>().setZero();  // slacks: linear cost only (H stays PSD)
    qp.H[k] = 0.1 * M * M.transpose();
    qp.H[k].block<2, 2>(kX, kX) += Eigen::Matrix2d::Identity();
    for (int i = 0; i < kZ; ++i) qp.q[k][i] = 3.0 * n01(rng);
    qp.q[k][kX + 2] = qp.q[k][kX + 3] = 10.0;
    for (int i = 0; i < kX; ++i)
      for (int j = 0; j < kX; ++j) qp.A[k](i, j) = (i == j ? 1.0 : 0.0) + 0.05 * n01(rng);
    for (int i = 0; i < kX; ++i)
      for (int j = 0; j < 2; ++j) qp.B[k](i, j) = 0.2 * n01(rng);
    for (int i = 0; i < kX; ++i) qp.c[k][i] = 0.01 * n01(rng);
    for (int j = 0; j < 2; ++j) {
      qp.lb[k][kX + j] = -0.3;
      qp.ub[k][kX + j] = 0.3;
      qp.lb[k][kX + 2 + j] = 0.0;
    }
    if (k >= 1) qp.ub[k][0] = 0.4;
    for (int a = 0; a < 2; ++a) {
      for (int j = 0; j < kX + 2; ++j) qp.D[k](a, j) = n01(rng);
      qp.D[k](a, kX + 2 + a) = -1.0;
      qp.d[k][a] = 0.2 + 0.1 * n01(rng);
    }
  }
  qp.ubN[0] = 0.4;
  Ipm::MatX M;
  for (int i = 0; i < kX; ++i)
    for (int j = 0; j < kX; ++j) M(i, j) = n01(rng);
  qp.HN = M * M.transpose();
  for (int i = 0; i < kX; ++i) qp.qN[i] = n01(rng);
  for (int i = 0; i < kX; ++i) qp.x0[i] = 0.1 * n01(rng);
  return qp;
}

// The same QP over z = [z_0 .. z_{N-1} x_N] as dense matrices.
testing_qp::DenseQp Dense(const Ipm::Qp& qp) {
  const int N = qp.N, n = N * kZ + kX, me = (N + 1) * kX;
  testing_qp::DenseQp d;
  d.H = Eigen::MatrixXd::Zero(n, n);
  d.g = Eigen::VectorXd::Zero(n);
  d.Aeq = Eigen::MatrixXd::Zero(me, n);
  d.beq = Eigen::VectorXd::Zero(me);
  std::vector<Eigen::VectorXd> rows;
  std::vector<double> rhs;
  const auto ineq = [&](int col, double sign, double b) {  // sign * z_col <= b
    Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
    r[col] = sign;
    rows.push_back(r);
    rhs.push_back(b);
  };
  for (int k = 0; k < N; ++k) {
    d.H.block(k * kZ, k * kZ, kZ, kZ) = qp.H[k];
    d.g.segment(k * kZ, kZ) = qp.q[k];
    const int row = (k + 1) * kX;
    d.Aeq.block(row, (k + 1) * kZ, kX, kX) = Eigen::MatrixXd::Identity(kX, kX);
    d.Aeq.block(row, k * kZ, kX, kX) = -qp.A[k];
    d.Aeq.block(row, k * kZ + kX, kX, kW) = -qp.B[k];
    d.beq.segment(row, kX) = qp.c[k];
    for (int i = 0; i < kZ; ++i) {
      if (qp.lb[k][i] > -Ipm::kNoBound) ineq(k * kZ + i, -1.0, -qp.lb[k][i]);
      if (qp.ub[k][i] < Ipm::kNoBound) ineq(k * kZ + i, 1.0, qp.ub[k][i]);
    }
    for (int a = 0; a < 2; ++a) {
      Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
      r.segment(k * kZ, kZ) = qp.D[k].row(a).transpose();
      rows.push_back(r);
      rhs.push_back(qp.d[k][a]);
    }
  }
  d.H.block(N * kZ, N * kZ, kX, kX) = qp.HN;
  d.g.segment(N * kZ, kX) = qp.qN;
  d.Aeq.block(0, 0, kX, kX) = Eigen::MatrixXd::Identity(kX, kX);
  d.beq.head(kX) = qp.x0;
  for (int i = 0; i < kX; ++i) {
    if (qp.lbN[i] > -Ipm::kNoBound) ineq(N * kZ + i, -1.0, -qp.lbN[i]);
    if (qp.ubN[i] < Ipm::kNoBound) ineq(N * kZ + i, 1.0, qp.ubN[i]);
  }
  d.Ain.resize(static_cast<int>(rows.size()), n);
  d.bin.resize(static_cast<int>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    d.Ain.row(static_cast<int>(i)) = rows[i].transpose();
    d.bin[static_cast<int>(i)] = rhs[i];
  }
  return d;
}

Eigen::VectorXd Stack(const Ipm::Solution& s) {
  const int N = static_cast<int>(s.z.size());
  Eigen::VectorXd z(N * kZ + kX);
  for (int k = 0; k < N; ++k) z.segment(k * kZ, kZ) = s.z[k];
  z.tail(kX) = s.xN;
  return z;
}

// Tolerances of these tests: every product t_i l_i <= 1e-10, stationarity 1e-9 (the NMPC's
// defaults, 1e-6 on the products, leave an almost-active bound up to ~1e-2 off on these
// random QPs, whose curvature is O(1): a multiplier of 1e-2 at a slack of 1e-4 passes).
Ipm::Options Tight() {
  Ipm::Options o;
  o.tol_complementarity = 1e-10;
  o.tol_stationarity = 1e-9;
  o.tol_feasibility = 1e-10;
  return o;
}

// The IPM's solution is the dense QP's: the active set it ends on, solved densely as
// equalities, gives a feasible point with non-negative multipliers (so the optimum of this
// convex QP), equal to the IPM's within 1e-6 (at the tight tolerances above the solution
// is ~1e-9 from the optimum; 1e-6 leaves room for the conditioning). Seeds 1-5, N = 6; at
// least 10 inequalities active in each.
TEST(StageQpIpm, SolvesARandomStageQpWithActiveBoundsLikeADenseKktSolve) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    std::mt19937 rng(seed);
    const Ipm::Qp qp = RandomQp(6, rng);
    Ipm ipm;
    Ipm::Solution sol;
    ASSERT_EQ(ipm.Solve(qp, nullptr, Tight(), &sol), Ipm::Status::kConverged) << "seed " << seed;
    EXPECT_LT(sol.iterations, 30) << "seed " << seed;
    const testing_qp::DenseQp dense = Dense(qp);
    const Eigen::VectorXd z = Stack(sol);
    const std::vector<int> act = testing_qp::ActiveRows(dense, z, 1e-6);
    EXPECT_GE(act.size(), 10u) << "seed " << seed;
    const testing_qp::DenseSolution ref = testing_qp::SolveOnActiveSet(dense, act);
    EXPECT_LE(ref.max_violation, 1e-9) << "seed " << seed;
    EXPECT_GE(ref.min_multiplier, -1e-8) << "seed " << seed;
    EXPECT_LE((z - ref.d).cwiseAbs().maxCoeff(), 1e-6) << "seed " << seed;
  }
}

// A warm start from the solution's own multipliers converges in fewer iterations to the
// same point (the use across NMPC updates: multipliers of the last QP).
TEST(StageQpIpm, WarmStartFromTheSolutionsMultipliersTakesFewerIterations) {
  std::mt19937 rng(3);
  const Ipm::Qp qp = RandomQp(6, rng);
  Ipm ipm;
  Ipm::Solution cold, warm;
  Ipm::Options o = Tight();
  o.warm_active_set = false;  // the interior point's own warm start
  ASSERT_EQ(ipm.Solve(qp, nullptr, o, &cold), Ipm::Status::kConverged);
  ASSERT_EQ(ipm.Solve(qp, &cold.lam, o, &warm), Ipm::Status::kConverged);
  EXPECT_LT(warm.iterations, cold.iterations);
  EXPECT_LE((Stack(warm) - Stack(cold)).cwiseAbs().maxCoeff(), 1e-6);
}

// Without inequalities the first Newton step is the exact equality-constrained solution.
TEST(StageQpIpm, WithoutInequalitiesOneNewtonStepSolves) {
  std::mt19937 rng(7);
  Ipm::Qp qp = RandomQp(5, rng);
  for (int k = 0; k < qp.N; ++k) {
    qp.lb[k].setConstant(-Ipm::kNoBound);
    qp.ub[k].setConstant(Ipm::kNoBound);
    qp.d[k].setConstant(Ipm::kNoBound);
    qp.H[k].bottomRightCorner<2, 2>() = Eigen::Matrix2d::Identity();  // slacks now free: give them curvature
  }
  qp.ubN.setConstant(Ipm::kNoBound);
  Ipm ipm;
  Ipm::Solution sol;
  ASSERT_EQ(ipm.Solve(qp, nullptr, Tight(), &sol), Ipm::Status::kConverged);
  EXPECT_EQ(sol.iterations, 1);
  const testing_qp::DenseSolution ref = testing_qp::SolveOnActiveSet(Dense(qp), {});
  EXPECT_LE((Stack(sol) - ref.d).cwiseAbs().maxCoeff(), 1e-9);
}

// RandomQp with only the input boxes and the slacks' bounds able to bind: the general rows
// and the state bounds moved out of reach (the NMPC's usual QP: friction ellipse and speed
// bounds inactive, a steer-rate or acceleration bound hit in places).
Ipm::Qp InputBoundQp(int N, std::mt19937& rng) {
  Ipm::Qp qp = RandomQp(N, rng);
  for (int k = 0; k < N; ++k) {
    qp.d[k].setConstant(50.0);
    qp.ub[k][0] = Ipm::kNoBound;
  }
  qp.ubN[0] = Ipm::kNoBound;
  return qp;
}

// The same QP in the step from the point p (z = p + d, a QP in d), as the NMPC's SQP builds
// each QP around its current iterate: the predicted active set reads distances to the
// bounds at d = 0, i.e. at p.
Ipm::Qp Recentre(const Ipm::Qp& qp, const Ipm::Solution& p) {
  Ipm::Qp r = qp;
  for (int k = 0; k < qp.N; ++k) {
    const Ipm::VecZ& z = p.z[k];
    r.q[k] += qp.H[k] * z;
    for (int i = 0; i < kZ; ++i) {
      if (qp.lb[k][i] > -Ipm::kNoBound) r.lb[k][i] -= z[i];
      if (qp.ub[k][i] < Ipm::kNoBound) r.ub[k][i] -= z[i];
    }
    for (int a = 0; a < 2; ++a)
      if (qp.d[k][a] < Ipm::kNoBound) r.d[k][a] -= qp.D[k].row(a).dot(z);
    const Ipm::VecX xn = k + 1 < qp.N ? Ipm::VecX(p.z[k + 1].head<kX>()) : p.xN;
    r.c[k] += qp.A[k] * z.head<kX>() + qp.B[k] * z.tail<kW>() - xn;
  }
  r.x0 -= p.z[0].head<kX>();
  r.qN += qp.HN * p.xN;
  for (int i = 0; i < kX; ++i) {
    if (qp.lbN[i] > -Ipm::kNoBound) r.lbN[i] -= p.xN[i];
    if (qp.ubN[i] < Ipm::kNoBound) r.ubN[i] -= p.xN[i];
  }
  return r;
}

// Checks z against the dense QP: its active rows solved densely as equalities give a
// feasible point with non-negative multipliers equal to z (so z is the optimum).
void ExpectDenseOptimum(const Ipm::Qp& qp, const Eigen::VectorXd& z, double tol, const std::string& what) {
  const testing_qp::DenseQp dense = Dense(qp);
  const std::vector<int> act = testing_qp::ActiveRows(dense, z, 1e-6);
  const testing_qp::DenseSolution ref = testing_qp::SolveOnActiveSet(dense, act);
  EXPECT_LE(ref.max_violation, 1e-9) << what;
  EXPECT_GE(ref.min_multiplier, -1e-8) << what;
  EXPECT_LE((z - ref.d).cwiseAbs().maxCoeff(), tol) << what;
}

// Warm from the interior point's multipliers, the predicted active set (the input bounds and
// slacks the multipliers mark) is the solution's: one Riccati solve, no interior-point
// iteration, and the point is the exact optimum (1e-9 of the dense active-set solve, where
// the interior point at its tight tolerances is 1e-6 off; at least 4 input bounds active
// besides the slacks). Seeds 1-5, N = 8.
TEST(StageQpIpm, PredictedActiveSetFromWarmMultipliersIsTheExactSolution) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    std::mt19937 rng(seed);
    const Ipm::Qp qp = InputBoundQp(8, rng);
    Ipm ipm;
    Ipm::Solution cold, warm;
    ASSERT_EQ(ipm.Solve(qp, nullptr, Tight(), &cold), Ipm::Status::kConverged) << "seed " << seed;
    const Ipm::Qp step = Recentre(qp, cold);  // the next SQP step's QP: d = 0 is ~optimal
    ASSERT_EQ(ipm.Solve(step, &cold.lam, Tight(), &warm), Ipm::Status::kConverged) << "seed " << seed;
    EXPECT_TRUE(warm.active_set) << "seed " << seed;
    EXPECT_EQ(warm.iterations, 0) << "seed " << seed;
    ExpectDenseOptimum(step, Stack(warm), 1e-9, "seed " + std::to_string(seed));
    EXPECT_LE(Stack(warm).cwiseAbs().maxCoeff(), 1e-6) << "seed " << seed;  // the interior point's 1e-6
    int input_bounds = 0;
    for (int k = 0; k < qp.N; ++k)
      for (int j = 0; j < 2; ++j) input_bounds += (warm.lam.lb[k][kX + j] > 0) + (warm.lam.ub[k][kX + j] > 0);
    EXPECT_GE(input_bounds, 4) << "seed " << seed;
    // Its multipliers are the dense solve's: stationarity of the full QP holds with them.
    for (int k = 0; k < qp.N; ++k)
      for (int j = 0; j < 2; ++j) {
        EXPECT_NEAR(warm.lam.lb[k][kX + j], cold.lam.lb[k][kX + j], 1e-5) << "seed " << seed << " k " << k;
        EXPECT_NEAR(warm.lam.ub[k][kX + j], cold.lam.ub[k][kX + j], 1e-5) << "seed " << seed << " k " << k;
      }
  }
}

// A wrong prediction (the solution and multipliers of another QP, whose input gradients
// differ by N(0, 0.5^2): the problem moved between two NMPC updates) is corrected by the
// active-set trials or handed to the interior point; either way the result is the optimum
// (1e-9 of the dense solve when the trials settle it, else 1e-6, the interior point's
// accuracy). Measured over seeds 1-10 with 3 trials: 9 settled, 5 of them with a set other
// than the predicted one; asserted at least 7 and 3 (so that the trials' corrections are
// exercised) -- correctness is checked on every seed.
TEST(StageQpIpm, WrongPredictionIsCorrectedOrLeftToTheInteriorPoint) {
  int settled = 0, corrected = 0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    std::mt19937 rng(seed);
    const Ipm::Qp qp = InputBoundQp(8, rng);
    Ipm::Qp other = qp;
    std::normal_distribution<double> n01;
    for (int k = 0; k < qp.N; ++k)
      for (int j = 0; j < 2; ++j) other.q[k][kX + j] += 0.5 * n01(rng);
    Ipm ipm;
    Ipm::Solution guess, sol;
    ASSERT_EQ(ipm.Solve(other, nullptr, Tight(), &guess), Ipm::Status::kConverged) << "seed " << seed;
    const Ipm::Qp step = Recentre(qp, guess);  // qp around the other QP's solution
    ASSERT_EQ(ipm.Solve(step, &guess.lam, Tight(), &sol), Ipm::Status::kConverged) << "seed " << seed;
    settled += sol.active_set;
    // Did the prediction (guess's active input bounds) differ from the solution's?
    bool differs = false;
    for (int k = 0; k < qp.N; ++k)
      for (int j = 0; j < 2; ++j) {
        const int i = kX + j;
        differs |= (guess.lam.lb[k][i] > -step.lb[k][i]) != (sol.lam.lb[k][i] > 1e-9);
        differs |= (guess.lam.ub[k][i] > step.ub[k][i]) != (sol.lam.ub[k][i] > 1e-9);
      }
    corrected += sol.active_set && differs;
    ExpectDenseOptimum(step, Stack(sol), sol.active_set ? 1e-9 : 1e-6, "seed " + std::to_string(seed));
  }
  EXPECT_GE(settled, 7);
  EXPECT_GE(corrected, 3);
}

// Where a state bound or a general row binds, the prediction is not tried (only inputs are
// fixed): the interior point solves, from the same warm start (RandomQp's active rows).
TEST(StageQpIpm, ActiveStateBoundsOrGeneralRowsGoToTheInteriorPoint) {
  std::mt19937 rng(3);
  const Ipm::Qp qp = RandomQp(6, rng);
  Ipm ipm;
  Ipm::Solution cold, warm;
  ASSERT_EQ(ipm.Solve(qp, nullptr, Tight(), &cold), Ipm::Status::kConverged);
  ASSERT_EQ(ipm.Solve(qp, &cold.lam, Tight(), &warm), Ipm::Status::kConverged);
  EXPECT_FALSE(warm.active_set);
  EXPECT_GT(warm.iterations, 0);
  ExpectDenseOptimum(qp, Stack(warm), 1e-6, "seed 3");
}

}  // namespace
}  // namespace teleopsim::teleop

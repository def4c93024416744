// Tests of the NMPC's optimal control problem (teleop/nmpc_ocp.h, layout teleop/nmpc_layout.h)
// without a solver: layout, cost, defects, bounds and the first derivatives.
#include "teleop/nmpc_ocp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "tests/teleop/nmpc_test_util.h"

namespace teleopsim::teleop {
namespace {

using namespace testing_problems;  // NOLINT: test fixtures
using vehicle::SingleTrackParams;
namespace vs = vehicle;

constexpr double kDeg = M_PI / 180.0;

// N = 50: n = 11 N + 9 + 2 N = 659 variables, m = 9 (N + 1) + 2 N = 559 rows
// (docs/nmpc.md); the stage-major order is a permutation that puts x_k, u_k, s_F,k, s_R,k of
// stage k at 13 k .. 13 k + 12.
TEST(NmpcLayout, SizesAndStageMajorOrder) {
  NmpcLayout L;
  L.N = 50;
  EXPECT_EQ(L.n(), 659);
  EXPECT_EQ(L.m(), 559);
  EXPECT_EQ(L.X(L.N, 0), 550);
  EXPECT_EQ(L.S(0, NmpcLayout::kFront), 559);
  EXPECT_EQ(L.S(L.N - 1, NmpcLayout::kRear), 658);
  EXPECT_EQ(L.RowEllipse(0, NmpcLayout::kFront), 459);
  std::vector<int> z = L.StageMajorIndex();
  EXPECT_EQ(z[L.U(3, vs::kAccel)], 13 * 3 + 9 + 1);
  EXPECT_EQ(z[L.S(3, NmpcLayout::kRear)], 13 * 3 + 12);
  EXPECT_EQ(z[L.X(L.N, vs::kSpeed)], 13 * 50 + 8);
  std::sort(z.begin(), z.end());
  std::vector<int> iota(L.n());
  std::iota(iota.begin(), iota.end(), 0);
  EXPECT_EQ(z, iota);
}

// The Jacobian's structure: 9 for x_0 = x0, (65 kDep + 9 identity) per interval, 6 per
// ellipse row: 9 + 50 * 74 + 100 * 6 = 4309 entries (docs/nmpc.md).
TEST(NmpcOcp, JacobianStructureSize) {
  const NmpcOcp ocp(SingleTrackParams::Paper(), TestConfig());
  EXPECT_EQ(ocp.jacobian_rows().size(), 4309u);
  EXPECT_EQ(ocp.jacobian_cols().size(), 4309u);
}

// On a rollout every defect x_{k+1} - F(x_k, u_k) is exactly zero (the rollout computes
// x_{k+1} by the same F), and the x_0 rows equal x0 in scaled units (Fy in kN). Moving one
// state changes its own node's defect by the move and the next node's through F, and no
// other row.
TEST(NmpcOcp, DefectsVanishOnARollout) {
  const DenseNlp nlp(SingleTrackParams::Paper(), TestConfig(), Cornering());
  const NmpcLayout& L = nlp.layout();
  const Eigen::VectorXd w = nlp.Rollout(0.05, -0.3);
  const Eigen::VectorXd g = nlp.Constraints(w);
  EXPECT_EQ(g[L.RowNode(0, vs::kFyF)], 0.7);
  EXPECT_EQ(g[L.RowNode(0, vs::kSpeed)], 5.5);
  for (int k = 1; k <= L.N; ++k)
    for (int j = 0; j < NmpcLayout::kNx; ++j) ASSERT_EQ(g[L.RowNode(k, j)], 0.0) << k << "," << j;
  Eigen::VectorXd moved = w;
  const int k = 20;
  moved[L.X(k, vs::kSpeed)] += 0.01;
  const Eigen::VectorXd dg = nlp.Constraints(moved) - g;
  EXPECT_NEAR(dg[L.RowNode(k, vs::kSpeed)], 0.01, 1e-15);
  // V_{k+1} = V_k + h a: its defect moves by -0.01 exactly up to rounding.
  EXPECT_NEAR(dg[L.RowNode(k + 1, vs::kSpeed)], -0.01, 1e-12);
  EXPECT_GT(std::abs(dg[L.RowNode(k + 1, vs::kPosX)]), 0.01 * 0.02 * 0.5);  // x moves by ~h dV
  for (int r = 0; r < L.m(); ++r) {
    const bool own = r == L.RowNode(k, vs::kSpeed);
    const bool next = r >= L.RowNode(k + 1, 0) && r < L.RowNode(k + 2, 0);
    const bool ellipse = r == L.RowEllipse(k, NmpcLayout::kFront) || r == L.RowEllipse(k, NmpcLayout::kRear);
    if (!own && !next && !ellipse) {
      ASSERT_EQ(dg[r], 0.0) << "row " << r;
    }
  }
}

// Driving straight at V = V_ref with zero inputs towards a target straight ahead at V T:
// inputs and speed error vanish, x_N = V T and y_N = psi_N = 0 lie on the spline y = 0, so
// only the slack penalty is left: f = rho * 2 N * s = 1000 * 100 * 0.1 = 10 000.
TEST(NmpcOcp, ObjectiveWorkedExample) {
  const double V = 5.0;
  const DenseNlp nlp(SingleTrackParams::Paper(), TestConfig(), Straight(V, Pose2{V * 1.0, 0, 0}, V));
  const Eigen::VectorXd w = nlp.Rollout(0.0, 0.0);
  EXPECT_NEAR(w[nlp.layout().X(50, vs::kPosX)], V * 1.0, 1e-9);
  EXPECT_NEAR(nlp.Objective(w), 10000.0, 1e-6);
}

// Bounds at mu_cons = 0.5: a in [-4, 1] * 0.5 m/s^2, |delta_dot| <= 10 deg/s, |delta| <=
// 25 deg and V >= 0 from node 1 on (node 0 is fixed by its rows), ellipse rows <= 0.25.
TEST(NmpcOcp, BoundsWorkedExample) {
  NmpcProblem prob = Cornering();
  prob.mu_cons = 0.5;
  NmpcOcp ocp(SingleTrackParams::Paper(), TestConfig());
  ocp.SetProblem(prob);
  const NmpcLayout& L = ocp.layout();
  std::vector<double> xl(L.n()), xu(L.n()), gl(L.m()), gu(L.m());
  ocp.Bounds(xl.data(), xu.data(), gl.data(), gu.data());
  EXPECT_DOUBLE_EQ(xl[L.U(7, vs::kAccel)], -2.0);
  EXPECT_DOUBLE_EQ(xu[L.U(7, vs::kAccel)], 0.5);
  EXPECT_DOUBLE_EQ(xu[L.U(7, vs::kSteerRate)], 10.0 * kDeg);
  EXPECT_EQ(xu[L.X(0, vs::kDelta)], NmpcOcp::kInf);
  EXPECT_DOUBLE_EQ(xu[L.X(1, vs::kDelta)], 25.0 * kDeg);
  EXPECT_EQ(xl[L.X(1, vs::kSpeed)], 0.0);
  EXPECT_EQ(xl[L.S(3, NmpcLayout::kRear)], 0.0);
  EXPECT_EQ(gl[L.RowNode(0, vs::kFyR)], 0.6);
  EXPECT_EQ(gu[L.RowNode(0, vs::kFyR)], 0.6);
  EXPECT_EQ(gu[L.RowNode(9, vs::kYaw)], 0.0);
  EXPECT_DOUBLE_EQ(gu[L.RowEllipse(9, NmpcLayout::kFront)], 0.25);
  EXPECT_EQ(gl[L.RowEllipse(9, NmpcLayout::kFront)], -NmpcOcp::kInf);
}

TEST(NmpcOcp, GradientMatchesFiniteDifferences) {
  const DenseNlp probe(SingleTrackParams::Paper(), TestConfig(), Cornering());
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

// The sparse Jacobian (structure kDep in nmpc_ocp.cc) against a dense finite-difference one: an
// entry missing from the sparsity pattern would show up as a mismatch here.
TEST(NmpcOcp, ConstraintJacobianMatchesFiniteDifferences) {
  const DenseNlp probe(SingleTrackParams::Paper(), TestConfig(), Cornering());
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

}  // namespace
}  // namespace teleopsim::teleop

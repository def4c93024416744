// Tests of the NMPC's warm start (teleop/nmpc_warm_start.h): the shift by one interval.
#include "teleop/nmpc_warm_start.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/teleop/nmpc_test_util.h"

namespace teleopsim::teleop {
namespace {

using namespace testing_problems;  // NOLINT: test fixtures
using vehicle::SingleTrackParams;
namespace vs = vehicle;

// A rollout shifted by one interval is the rollout from its node 1, re-expressed in node 1's
// frame: node 0 sits at the origin with zero heading, node k is the old node k+1 rotated by
// -psi_1 about p_1 (rigid motion: distances from node 0 kept), every defect of the shifted
// plan is zero to round-off (the last node is re-simulated, the rest was consistent: the
// model is invariant under rigid motions of the pose), slacks move one interval.
TEST(NmpcWarmStart, ShiftedRolloutIsTheRolloutFromNodeOne) {
  const DenseNlp nlp(SingleTrackParams::Paper(), TestConfig(), Cornering());
  const NmpcLayout& L = nlp.layout();
  NmpcWarmStart s = NmpcWarmStart::Zeros(L);
  const Eigen::VectorXd w = nlp.Rollout(0.05, -0.3);
  for (int i = 0; i < L.n(); ++i) s.primal[i] = w[i];
  s.primal[L.S(3, NmpcLayout::kFront)] = 0.4;  // tells the intervals apart (no defect row)
  ASSERT_TRUE(s.Fits(L));
  const Eigen::VectorXd before = Eigen::Map<const Eigen::VectorXd>(s.primal.data(), L.n());
  s.Shift(nlp.ocp());
  const Eigen::VectorXd after = Eigen::Map<const Eigen::VectorXd>(s.primal.data(), L.n());
  constexpr double kTol = 1e-12;  // round-off of one rotation of O(10 m) positions
  EXPECT_NEAR(after[L.X(0, vs::kPosX)], 0.0, kTol);
  EXPECT_NEAR(after[L.X(0, vs::kPosY)], 0.0, kTol);
  EXPECT_NEAR(after[L.X(0, vs::kYaw)], 0.0, kTol);
  for (int k = 0; k + 1 < L.N; ++k) {
    const double d_old = std::hypot(before[L.X(k + 1, vs::kPosX)] - before[L.X(1, vs::kPosX)],
                                    before[L.X(k + 1, vs::kPosY)] - before[L.X(1, vs::kPosY)]);
    EXPECT_NEAR(std::hypot(after[L.X(k, vs::kPosX)], after[L.X(k, vs::kPosY)]), d_old, kTol) << k;
    EXPECT_EQ(after[L.X(k, vs::kSpeed)], before[L.X(k + 1, vs::kSpeed)]) << k;
    EXPECT_NEAR(after[L.X(k, vs::kYaw)], before[L.X(k + 1, vs::kYaw)] - before[L.X(1, vs::kYaw)], kTol);
  }
  EXPECT_EQ(after[L.S(2, NmpcLayout::kFront)], 0.4);
  EXPECT_EQ(after[L.U(L.N - 1, vs::kAccel)], before[L.U(L.N - 1, vs::kAccel)]);
  const Eigen::VectorXd g = nlp.Constraints(after);
  for (int k = 1; k <= L.N; ++k)
    for (int j = 0; j < NmpcLayout::kNx; ++j)
      EXPECT_NEAR(g[L.RowNode(k, j)], 0.0, 1e-11) << "node " << k << " state " << j;
}

// Multipliers follow their rows, and the position rows' (lx, ly) rotate with the frame:
// with psi_1 = 90 deg, R^T (lx, ly) = (ly, -lx). Bound multipliers follow their variables.
TEST(NmpcWarmStart, MultipliersFollowTheirRowsAndRotate) {
  const DenseNlp nlp(SingleTrackParams::Paper(), TestConfig(), Cornering());
  const NmpcLayout& L = nlp.layout();
  NmpcWarmStart s = NmpcWarmStart::Zeros(L);
  s.primal[L.X(1, vs::kYaw)] = M_PI / 2;
  s.lambda[L.RowNode(5, vs::kPosX)] = 3.0;
  s.lambda[L.RowNode(5, vs::kPosY)] = 4.0;
  s.lambda[L.RowNode(5, vs::kSpeed)] = 7.0;
  s.lambda[L.RowEllipse(5, NmpcLayout::kRear)] = 9.0;
  s.z_L[L.U(5, vs::kAccel)] = 2.5;
  s.z_U[L.X(5, vs::kDelta)] = 1.5;
  s.Shift(nlp.ocp());
  constexpr double kTol = 1e-15;  // cos(pi/2) = 6e-17
  EXPECT_NEAR(s.lambda[L.RowNode(4, vs::kPosX)], 4.0, kTol);
  EXPECT_NEAR(s.lambda[L.RowNode(4, vs::kPosY)], -3.0, kTol);
  EXPECT_EQ(s.lambda[L.RowNode(4, vs::kSpeed)], 7.0);
  EXPECT_EQ(s.lambda[L.RowNode(5, vs::kSpeed)], 0.0);
  EXPECT_EQ(s.lambda[L.RowEllipse(4, NmpcLayout::kRear)], 9.0);
  EXPECT_EQ(s.z_L[L.U(4, vs::kAccel)], 2.5);
  EXPECT_EQ(s.z_U[L.X(4, vs::kDelta)], 1.5);
}

}  // namespace
}  // namespace teleopsim::teleop

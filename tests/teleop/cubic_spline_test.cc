// The terminal-cost spline of the NMPC, paper eq. (spline2), against the matrix form.
#include "teleop/cubic_spline.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

namespace teleopsim::teleop {
namespace {

// Round-off only: coefficients of order 1 / X^3 with X >= 2 m, 4x4 LU solve.
constexpr double kTol = 1e-12;

TEST(CubicSpline, CoefficientsMatchMatrixFormOfEqSpline2) {
  struct Case {
    double x, y, psi, beta;
  };
  for (const Case c : {Case{7.0, 0.0, 0.0, 0.0}, Case{6.5, 1.2, 0.3, 0.02}, Case{5.0, -2.0, -0.6, -0.05},
                       Case{2.0, 0.4, 1.2, 0.1}}) {
    // Eq. (spline2): [A B C D]' = M^-1 [0 y_ref tan(beta) tan(psi_ref)]'.
    Eigen::Matrix4d M;
    M << 0, 0, 0, 1, c.x * c.x * c.x, c.x * c.x, c.x, 1, 0, 0, 1, 0, 3 * c.x * c.x, 2 * c.x, 1, 0;
    const Eigen::Vector4d rhs(0.0, c.y, std::tan(c.beta), std::tan(c.psi));
    const Eigen::Vector4d abcd = M.partialPivLu().solve(rhs);
    const CubicSpline s = CubicSpline::FromPoseTarget(c.x, c.y, c.psi, c.beta);
    EXPECT_NEAR(s.A, abcd[0], kTol);
    EXPECT_NEAR(s.B, abcd[1], kTol);
    EXPECT_NEAR(s.C, abcd[2], kTol);
    EXPECT_NEAR(s.D, abcd[3], kTol);
    // G1 at both ends: position and tangent direction.
    EXPECT_NEAR(s.Value(0.0), 0.0, kTol);
    EXPECT_NEAR(std::atan(s.Slope(0.0)), c.beta, kTol);
    EXPECT_NEAR(s.Value(c.x), c.y, 1e-11);
    EXPECT_NEAR(std::atan(s.Slope(c.x)), c.psi, 1e-11);
  }
}

// A lateral offset y_ref = 1 m at X = 5 m with both ends parallel to x: the classic
// S-curve y = 3 (x/X)^2 - 2 (x/X)^3, so B = 3/25 = 0.12, A = -2/125 = -0.016.
TEST(CubicSpline, LaneChangeIsTheSmoothstepCubic) {
  const CubicSpline s = CubicSpline::FromPoseTarget(5.0, 1.0, 0.0, 0.0);
  EXPECT_NEAR(s.A, -0.016, kTol);
  EXPECT_NEAR(s.B, 0.12, kTol);
  EXPECT_NEAR(s.Value(2.5), 0.5, kTol);             // symmetric: half way at mid-distance
  EXPECT_NEAR(s.SecondDerivative(2.5), 0.0, kTol);  // inflexion at mid-distance
}

}  // namespace
}  // namespace teleopsim::teleop

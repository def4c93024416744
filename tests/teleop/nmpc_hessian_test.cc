// Tests of the Hessian of the NMPC's Lagrangian (teleop/nmpc_hessian.h) in each mode, against
// finite differences of the OCP's derivatives (teleop/nmpc_ocp.h) and against the nested
// AutoDiff reference.
#include "teleop/nmpc_hessian.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "teleop/cubic_spline.h"
#include "tests/teleop/nmpc_test_util.h"

namespace teleopsim::teleop {
namespace {

using namespace testing_problems;  // NOLINT: test fixtures
using vehicle::SingleTrackParams;
namespace vs = vehicle;

// Where the terminal residuals vanish the Gauss-Newton Hessian equals the exact Hessian of
// the cost (the stage terms are quadratic), so it must match finite differences of the
// gradient there.
TEST(NmpcHessian, GaussNewtonHessianIsExactAtZeroResidual) {
  const NmpcProblem prob = Cornering();
  NmpcConfig config = TestConfig();
  config.hessian = NmpcHessian::kGaussNewton;
  const DenseNlp probe(SingleTrackParams::Paper(), config, prob);
  Eigen::VectorXd w = probe.Rollout(0.02, 0.1);
  const int n = probe.num_variables();
  const int xN = probe.layout().X(probe.layout().N, 0);
  const CubicSpline s =
      CubicSpline::FromPoseTarget(prob.target_V.x, prob.target_V.y, prob.target_V.yaw, prob.x0[vs::kBeta]);
  w[xN + vs::kPosY] = s.Value(w[xN + vs::kPosX]);
  w[xN + vs::kYaw] = std::atan(s.Slope(w[xN + vs::kPosX]));
  const Eigen::MatrixXd H = probe.Hessian(w, Eigen::VectorXd::Zero(probe.num_constraints()));
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd a = w, b = w;
    a[i] += kFdStep;
    b[i] -= kFdStep;
    const Eigen::VectorXd fd = (probe.Gradient(a) - probe.Gradient(b)) / (2 * kFdStep);
    for (int j = 0; j < n; ++j) ASSERT_NEAR(H(j, i), fd[j], 1e-4 * (1.0 + std::abs(fd[j]))) << j << "," << i;
  }
}

// The kinematic curvature term approximates lambda' d2g for the position rows at Euler level;
// against the exact curvature of the RK4 step (finite differences of J' lambda) the
// (beta, yaw, V) blocks agree within 10 % (h = 20 ms: the RK4 stages move theta by h r, V by
// h a, and beta/yaw also enter through the other rows of the step).
TEST(NmpcHessian, KinematicCurvatureApproximatesPositionRows) {
  const NmpcProblem prob = Cornering();
  const DenseNlp probe(SingleTrackParams::Paper(), TestConfig(), prob);
  const Eigen::VectorXd w = probe.Rollout(0.02, 0.1);
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(probe.num_constraints());
  const int k = 10;  // node k+1's x, y rows
  lambda[probe.layout().RowNode(k + 1, vs::kPosX)] = 30.0;
  lambda[probe.layout().RowNode(k + 1, vs::kPosY)] = -20.0;
  const Eigen::MatrixXd H = probe.Hessian(w, lambda) - probe.Hessian(w, 0 * lambda);
  const int base = probe.layout().Z(k, 0);
  const int idx[3] = {base + vs::kBeta, base + vs::kYaw, base + vs::kSpeed};
  for (int a : idx) {
    Eigen::VectorXd p = w, m = w;
    p[a] += kFdStep;
    m[a] -= kFdStep;
    const Eigen::VectorXd fd = (probe.ConstraintJacobian(p).transpose() * lambda -
                                probe.ConstraintJacobian(m).transpose() * lambda) /
                               (2 * kFdStep);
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
TEST(NmpcHessian, EulerExactCurvatureMatchesContinuousModel) {
  const SingleTrackParams p = SingleTrackParams::Paper();
  const NmpcProblem prob = Cornering();
  NmpcConfig config = TestConfig();
  config.hessian = NmpcHessian::kEulerExact;
  const DenseNlp probe(p, config, prob);
  const Eigen::VectorXd w = probe.Rollout(0.05, -0.3);
  constexpr int kNx = NmpcLayout::kNx, kNz = NmpcLayout::kNz;
  const int k = 7;
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(probe.num_constraints());
  const double lam_node[kNx] = {3.0, -2.0, 1.5, 0.7, -0.4, 20.0, -15.0, 0.5, 2.0};
  const int row0 = probe.layout().RowNode(k + 1, 0);  // node k+1's defect rows
  lambda.segment<kNx>(row0) = Eigen::Map<const Eigen::Matrix<double, kNx, 1>>(lam_node);
  const Eigen::MatrixXd H = probe.Hessian(w, lambda) - probe.Hessian(w, 0 * lambda);
  const double scale[kNz] = {1, 1, 1, 1000, 1000, 1, 1, 1, 1, 1, 1};
  const int base = probe.layout().Z(k, 0);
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
  const int curved[9] = {vs::kBeta,  vs::kYawRate,         vs::kYaw,        vs::kFyF, vs::kFyR, vs::kDelta,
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
                               probe.ConstraintJacobian(ma).transpose() * lambda) /
                              (2 * kFdStep);
    exact.col(a) = g.segment(base, kNz);
  }
  const double big = exact.cwiseAbs().maxCoeff();
  for (int a = 0; a < kNz; ++a)
    for (int b = 0; b < kNz; ++b)
      if (std::abs(exact(a, b)) > 0.1 * big)
        worst_rk4 =
            std::max(worst_rk4, std::abs(H(base + a, base + b) - exact(a, b)) / std::abs(exact(a, b)));
  EXPECT_LT(worst_rk4, 0.6);
  RecordProperty("worst_relative_vs_rk4", std::to_string(worst_rk4));
}

// The Jet2 evaluation of the dynamics curvature (teleop/jet2.h, used) against Eigen's
// nested AutoDiffScalar over the same 9 variables (the reference, kept for this test): the
// same derivatives by two implementations of the same rules, so they agree to round-off;
// 1e-12 relative to the largest entry (measured differences ~1e-15).
TEST(NmpcHessian, JetCurvatureEqualsNestedAutoDiff) {
  NmpcConfig config = TestConfig();
  config.hessian = NmpcHessian::kEulerExact;
  DenseNlp probe(SingleTrackParams::Paper(), config, Cornering());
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

}  // namespace
}  // namespace teleopsim::teleop

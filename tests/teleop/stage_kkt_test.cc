// Tests of the Riccati recursion (teleop/stage_kkt.h) against dense linear algebra, and of
// the Ipopt plug-in (teleop/stage_kkt_ipopt.h) against Ipopt's own MUMPS path. The stage map
// between them: stage_kkt_map_test.cc.
#include "teleop/stage_kkt.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "teleop/nmpc.h"
#include "teleop/stage_kkt_ipopt.h"

namespace teleopsim::teleop {
namespace {

using Riccati = StageRiccati<9, 4>;
constexpr int kX = 9, kZ = Riccati::kNz;

// A random stage-structured system: H_k = M M' + shift I (shift < 0 makes some blocks
// indefinite), dynamics blocks G, L random, F diagonal (as Ipopt's scaled +I) or a general
// invertible matrix.
Riccati::System RandomSystem(int N, double shift, bool diagonal_f, std::mt19937& rng) {
  std::normal_distribution<double> n01;
  const auto rnd = [&](auto& m) {
    for (int i = 0; i < m.rows(); ++i)
      for (int j = 0; j < m.cols(); ++j) m(i, j) = n01(rng);
  };
  Riccati::System s;
  s.Resize(N);
  for (int k = 0; k < N; ++k) {
    Riccati::MatZ M;
    rnd(M);
    s.H[k] = 0.2 * M * M.transpose() + shift * Riccati::MatZ::Identity();
    rnd(s.G[k]);
    rnd(s.L[k]);
    s.G[k] *= 0.3;
    s.G[k] += Riccati::MatX::Identity();  // a stable-ish transition, as a discretised model
    if (diagonal_f) {
      s.F[k] = Riccati::MatX::Zero();
      for (int i = 0; i < kX; ++i) s.F[k](i, i) = -(0.5 + std::abs(n01(rng)));
    } else {
      rnd(s.F[k]);
      s.F[k] += 4.0 * Riccati::MatX::Identity();
    }
  }
  Riccati::MatX M;
  rnd(M);
  s.HN = 0.2 * M * M.transpose() + std::max(shift, 0.0) * Riccati::MatX::Identity();
  s.C0 = Riccati::MatX::Identity() * 2.0;
  return s;
}

// The same system as one dense symmetric matrix, order [z; y].
Eigen::MatrixXd Dense(const Riccati::System& s) {
  const int N = s.N, nz = Riccati::NumZ(N), ny = Riccati::NumY(N);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nz + ny, nz + ny);
  for (int k = 0; k < N; ++k) K.block(k * kZ, k * kZ, kZ, kZ) = s.H[k];
  K.block(N * kZ, N * kZ, kX, kX) = s.HN;
  const auto J = [&](int row, int col, const Eigen::MatrixXd& B) {
    K.block(nz + row, col, B.rows(), B.cols()) += B;
    K.block(col, nz + row, B.cols(), B.rows()) += B.transpose();
  };
  J(0, 0, s.C0);
  for (int k = 0; k < N; ++k) {
    J((k + 1) * kX, k * kZ, s.G[k]);
    J((k + 1) * kX, k * kZ + kX, s.L[k]);
    J((k + 1) * kX, (k + 1) * kZ, s.F[k]);
  }
  return K;
}

// The Riccati solution against a dense LU solve of the whole KKT matrix. Tolerance: the
// systems have condition numbers ~1e4-1e6 (random blocks over 20 stages); 1e-8 relative
// to the solution's size is a few hundred times the round-off of either method.
TEST(StageRiccati, SolvesTheKktSystemLikeDenseLu) {
  std::mt19937 rng(7);
  for (bool diagonal_f : {true, false}) {
    const Riccati::System s = RandomSystem(20, 0.1, diagonal_f, rng);
    Riccati r;
    ASSERT_TRUE(r.Factorize(s));
    const Eigen::MatrixXd K = Dense(s);
    std::normal_distribution<double> n01;
    Eigen::VectorXd rhs(K.rows());
    for (int i = 0; i < rhs.size(); ++i) rhs[i] = n01(rng);
    const Eigen::VectorXd ref = K.fullPivLu().solve(rhs);
    const int nz = Riccati::NumZ(s.N);
    Eigen::VectorXd sol(K.rows());
    r.Solve(rhs.data(), rhs.data() + nz, sol.data(), sol.data() + nz);
    EXPECT_LT((sol - ref).norm(), 1e-8 * ref.norm()) << "diagonal F: " << diagonal_f;
    EXPECT_LT((K * sol - rhs).norm(), 1e-9 * rhs.norm());
  }
}

// Factorize skips the exact zeros of A = -F^-1 G and B = -F^-1 L (the NMPC's A has 32 of
// 81, its B two empty slack columns) and, with same_dynamics, reuses the dynamics blocks of
// the last call. On systems with that kind of structure (zero columns in L, a zero pattern
// in G) and a second set of stage Hessians: the solution against the dense LU solve (the
// tolerance of SolvesTheKktSystemLikeDenseLu), and the reusing factorisation against a
// fresh one of the same system, which runs the same arithmetic: equal bit for bit.
TEST(StageRiccati, SparseDynamicsAndReusedDynamicsBlocksSolveLikeDenseLu) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n01;
  for (bool diagonal_f : {true, false}) {
    Riccati::System s = RandomSystem(20, 0.1, diagonal_f, rng);
    for (int k = 0; k < s.N; ++k) {
      s.L[k].col(2).setZero();
      s.L[k].col(3).setZero();
      for (int i = 0; i < kX; ++i)
        for (int j = 0; j < kX; ++j)
          if ((i * 7 + j * 3 + k) % 5 < 2 && i != j) s.G[k](i, j) = 0.0;
    }
    Riccati::System s2 = RandomSystem(20, 0.3, diagonal_f, rng);
    s2.G = s.G;
    s2.L = s.L;
    s2.F = s.F;
    s2.C0 = s.C0;
    Riccati r, fresh;
    ASSERT_TRUE(r.Factorize(s));
    ASSERT_TRUE(r.Factorize(s2, /*same_dynamics=*/true));
    ASSERT_TRUE(fresh.Factorize(s2));
    const Eigen::MatrixXd K = Dense(s2);
    Eigen::VectorXd rhs(K.rows());
    for (int i = 0; i < rhs.size(); ++i) rhs[i] = n01(rng);
    const Eigen::VectorXd ref = K.fullPivLu().solve(rhs);
    const int nz = Riccati::NumZ(s2.N);
    Eigen::VectorXd sol(K.rows()), sol_fresh(K.rows());
    r.Solve(rhs.data(), rhs.data() + nz, sol.data(), sol.data() + nz);
    fresh.Solve(rhs.data(), rhs.data() + nz, sol_fresh.data(), sol_fresh.data() + nz);
    EXPECT_LT((sol - ref).norm(), 1e-8 * ref.norm()) << "diagonal F: " << diagonal_f;
    EXPECT_LT((K * sol - rhs).norm(), 1e-9 * rhs.norm());
    EXPECT_EQ(sol, sol_fresh);
  }
}

// Inertia: Factorize succeeds exactly when the KKT matrix has nz positive and ny negative
// eigenvalues (what Ipopt's inertia check needs). Checked on systems whose stage Hessians
// are shifted down until some become indefinite: the dense eigenvalue count must agree
// with the Riccati verdict on every one, and both outcomes must occur.
TEST(StageRiccati, SucceedsExactlyWhenTheInertiaIsCorrect) {
  std::mt19937 rng(11);
  int correct = 0, wrong = 0;
  for (int t = 0; t < 24; ++t) {
    const double shift = 0.05 - 0.1 * t;  // 0.05 .. -2.25
    const Riccati::System s = RandomSystem(6, shift, t % 2 == 0, rng);
    const Eigen::MatrixXd K = Dense(s);
    const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(K).eigenvalues();
    int neg = 0;
    for (int i = 0; i < ev.size(); ++i) neg += ev[i] < 0;
    const bool inertia_ok = neg == Riccati::NumY(s.N);
    Riccati r;
    EXPECT_EQ(r.Factorize(s), inertia_ok) << "shift " << shift << ", negative eigenvalues " << neg;
    (inertia_ok ? correct : wrong) += 1;
  }
  EXPECT_GT(correct, 0);
  EXPECT_GT(wrong, 0);
}

TEST(StageRiccati, SingularDynamicsBlockIsRejected) {
  std::mt19937 rng(3);
  Riccati::System s = RandomSystem(4, 0.1, true, rng);
  s.F[2](5, 5) = 0.0;
  Riccati r;
  EXPECT_FALSE(r.Factorize(s));
}

// The NMPC with the Riccati solver inside Ipopt against Ipopt's MUMPS path on a warm-started
// sequence of lane-change targets (the same sequence as Nmpc.ConstraintsRespectedInEverySolution):
// same statuses and iteration counts, the same plan to 1e-7 (both solve the same Newton
// systems; they differ by round-off, which Ipopt's tolerance 1e-4 does not amplify), and
// every KKT system went through the Riccati path.
TEST(StageKktInIpopt, SameIterationsAndPlansAsMumps) {
  NmpcConfig c;
  c.deadline_ms = 0;
  NmpcConfig cm = c;
  cm.kkt = NmpcKkt::kMumps;
  Nmpc riccati(vehicle::SingleTrackParams::Paper(), c), mumps(vehicle::SingleTrackParams::Paper(), cm);
  // When the configure-time Ipopt ABI probe passed (it does on Debian 12) the Riccati path is on.
  ASSERT_EQ(riccati.uses_riccati_kkt(), StageKktPlugin::Available());
  if (!riccati.uses_riccati_kkt()) GTEST_SKIP() << "the Ipopt ABI probe failed at configure time: MUMPS only";
  EXPECT_FALSE(mumps.uses_riccati_kkt());
  NmpcProblem prob;
  prob.x0[vehicle::kSpeed] = 5.56;
  prob.v_ref_mps = 5.56;
  int total_iterations = 0;
  for (int i = 0; i < 12; ++i) {
    prob.target_V = Pose2{6.0, 1.5 * std::sin(0.5 * i), 0.3 * std::cos(0.5 * i)};
    const NmpcResult a = riccati.Solve(prob), b = mumps.Solve(prob);
    ASSERT_EQ(a.status, b.status) << i;
    ASSERT_EQ(a.iterations, b.iterations) << i;
    ASSERT_TRUE(IsUsable(a.status)) << i << " " << a.reason;
    total_iterations += a.iterations;
    for (std::size_t k = 0; k < a.inputs.size(); ++k)
      for (int j = 0; j < vehicle::kStInputSize; ++j)
        ASSERT_NEAR(a.inputs[k][j], b.inputs[k][j], 1e-7) << i << " interval " << k;
    for (std::size_t k = 0; k < a.states.size(); ++k)
      ASSERT_NEAR(a.states[k][vehicle::kPosY], b.states[k][vehicle::kPosY], 1e-7) << i << " node " << k;
    prob.x0 = a.states[1];
    prob.x0[vehicle::kPosX] = prob.x0[vehicle::kPosY] = prob.x0[vehicle::kYaw] = 0.0;
  }
  const KktSolverStats& st = riccati.kkt_stats();
  EXPECT_TRUE(st.structure_ok);
  EXPECT_GE(st.riccati_factorizations, total_iterations);  // >= one per Newton step
  EXPECT_EQ(st.general_factorizations, 0);
  EXPECT_GT(st.solves, st.riccati_factorizations);  // iterative refinement re-uses factors
  EXPECT_EQ(mumps.kkt_stats().riccati_factorizations, 0);
}

// ipopt_extra_options are read once: an option the NMPC also sets (max_iter) must not make
// Ipopt print its "disallow clobbering" warning on stdout (bench nmpc prints JSON there), and
// a linear_solver given there wins over the Riccati default.
TEST(StageKktInIpopt, ExtraOptionsReadOnceAndLinearSolverWins) {
  NmpcConfig c;
  c.deadline_ms = 0;
  c.ipopt_extra_options = "max_iter 30\n";
  testing::internal::CaptureStdout();
  {
    Nmpc nmpc(vehicle::SingleTrackParams::Paper(), c);
    NmpcProblem prob;
    prob.x0[vehicle::kSpeed] = 5.0;
    prob.target_V = Pose2{5.5, 0.2, 0.05};
    prob.v_ref_mps = 5.0;
    EXPECT_TRUE(IsUsable(nmpc.Solve(prob).status));
    EXPECT_EQ(nmpc.uses_riccati_kkt(), StageKktPlugin::Available());
  }
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(out.find("WARNING"), std::string::npos) << out;
  c.ipopt_extra_options = "linear_solver mumps\n";
  Nmpc mumps(vehicle::SingleTrackParams::Paper(), c);
  EXPECT_FALSE(mumps.uses_riccati_kkt());
}

}  // namespace
}  // namespace teleopsim::teleop

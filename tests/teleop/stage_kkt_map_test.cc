// Tests of the stage map (teleop/stage_kkt_map.h) without Ipopt: an augmented system with
// stage structure, written as Ipopt would hand it over (variables in a permuted, non-stage
// order, triplets shuffled), solved by the stage map + Riccati recursion and by the sparse
// LDL', both against a dense LU solve of the same matrix.
#include "teleop/stage_kkt_map.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <numeric>
#include <random>
#include <utility>

namespace teleopsim::teleop {
namespace {

constexpr int kX = StageKktMap::kX, kZ = StageKktMap::kZ;

struct Problem {
  StageLayout layout;
  AugSystemPattern pattern;
  AugSystemValues values;
  double delta_d = 1e-3;
};

// N stages; W: random positive definite stage blocks; J_c: C0 = 2 I on x_0 and per row block
// b = 1..N: random G on x_{b-1}, random L on w_{b-1}, diagonal F on x_b; J_d: 2 rows per
// stage with 6 random entries each; D_x, D_s positive diagonals.
Problem MakeProblem(int N, std::mt19937& rng) {
  std::normal_distribution<double> n01;
  std::uniform_real_distribution<double> pos(0.5, 2.0);
  Problem P;
  const int nz = StageRiccati<9, 4>::NumZ(N);
  std::vector<int> perm(nz);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  P.layout.N = N;
  P.layout.z_index = perm;  // NLP variable j sits at z = perm[j]
  std::vector<int> nlp_of(nz);
  for (int j = 0; j < nz; ++j) nlp_of[perm[j]] = j;
  AugSystemPattern& p = P.pattern;
  AugSystemValues& v = P.values;
  v.w_factor = 0.5;
  p.n_x = nz;
  for (int k = 0; k <= N; ++k) {
    const int len = k < N ? kZ : kX;
    Eigen::MatrixXd M(len, len);
    for (int i = 0; i < len; ++i)
      for (int j = 0; j < len; ++j) M(i, j) = n01(rng);
    const Eigen::MatrixXd H = 0.2 * M * M.transpose();
    for (int a = 0; a < len; ++a)
      for (int b = 0; b <= a; ++b) {
        p.w_row.push_back(nlp_of[k * kZ + a]);  // either triangle: the map mirrors
        p.w_col.push_back(nlp_of[k * kZ + b]);
        v.w.push_back(H(a, b));
      }
  }
  const auto add_c = [&](int row, int z, double val) {
    p.c_row.push_back(row);
    p.c_col.push_back(nlp_of[z]);
    v.c.push_back(val);
  };
  p.n_c = (N + 1) * kX;
  for (int i = 0; i < kX; ++i) add_c(i, i, 2.0);
  for (int b = 1; b <= N; ++b)
    for (int i = 0; i < kX; ++i) {
      for (int j = 0; j < kX; ++j) add_c(b * kX + i, (b - 1) * kZ + j, 0.3 * n01(rng) + (i == j));
      for (int j = kX; j < kZ; ++j) add_c(b * kX + i, (b - 1) * kZ + j, n01(rng));
      add_c(b * kX + i, b * kZ + i, -pos(rng));
    }
  p.n_d = 2 * N;
  for (int r = 0; r < p.n_d; ++r) {
    std::vector<int> local(kZ);
    std::iota(local.begin(), local.end(), 0);
    std::shuffle(local.begin(), local.end(), rng);
    for (int e = 0; e < 6; ++e) {
      p.d_row.push_back(r);
      p.d_col.push_back(nlp_of[(r / 2) * kZ + local[e]]);
      v.d.push_back(n01(rng));
    }
  }
  for (int i = 0; i < nz; ++i) v.dx.push_back(0.1 * pos(rng));
  for (int r = 0; r < p.n_d; ++r) v.ds.push_back(pos(rng));
  // Shuffle the order of each triplet list (values along).
  const auto shuffle = [&](std::vector<int>& rows, std::vector<int>& cols, std::vector<double>& vals) {
    std::vector<std::size_t> order(rows.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<int> r2, c2;
    std::vector<double> v2;
    for (std::size_t e : order) r2.push_back(rows[e]), c2.push_back(cols[e]), v2.push_back(vals[e]);
    rows = std::move(r2), cols = std::move(c2), vals = std::move(v2);
  };
  shuffle(p.w_row, p.w_col, v.w);
  shuffle(p.c_row, p.c_col, v.c);
  shuffle(p.d_row, p.d_col, v.d);
  return P;
}

// The augmented matrix of teleop/stage_kkt_map.h, order [x s c d], with -dc on the c block
// and -dd on the d block.
Eigen::MatrixXd Dense(const Problem& P, double dc, double dd) {
  const AugSystemPattern& p = P.pattern;
  const AugSystemValues& v = P.values;
  const int os = p.n_x, oc = p.n_x + p.n_d, od = oc + p.n_c, dim = od + p.n_d;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(dim, dim);
  for (std::size_t e = 0; e < p.w_row.size(); ++e) {
    K(p.w_row[e], p.w_col[e]) += v.w_factor * v.w[e];
    if (p.w_row[e] != p.w_col[e]) K(p.w_col[e], p.w_row[e]) += v.w_factor * v.w[e];
  }
  for (int j = 0; j < p.n_x; ++j) K(j, j) += v.dx[j];
  for (int r = 0; r < p.n_d; ++r) {
    K(os + r, os + r) = v.ds[r];
    K(od + r, os + r) = K(os + r, od + r) = -1.0;
    K(od + r, od + r) = -dd;
  }
  for (std::size_t e = 0; e < p.c_row.size(); ++e) {
    K(oc + p.c_row[e], p.c_col[e]) += v.c[e];
    K(p.c_col[e], oc + p.c_row[e]) += v.c[e];
  }
  for (int r = 0; r < p.n_c; ++r) K(oc + r, oc + r) = -dc;
  for (std::size_t e = 0; e < p.d_row.size(); ++e) {
    K(od + p.d_row[e], p.d_col[e]) += v.d[e];
    K(p.d_col[e], od + p.d_row[e]) += v.d[e];
  }
  return K;
}

Eigen::VectorXd RandomRhs(int dim, std::mt19937& rng) {
  std::normal_distribution<double> n01;
  Eigen::VectorXd b(dim);
  for (int i = 0; i < dim; ++i) b[i] = n01(rng);
  return b;
}

// Condition numbers of these random systems are ~1e3-1e5; 1e-8 relative is far above the
// round-off of either solve and far below any mapping error (which gives O(1) differences).
constexpr double kSolveRelTol = 1e-8;

TEST(StageKktMap, SolvesThePermutedAugmentedSystemLikeDenseLu) {
  std::mt19937 rng(21);
  const Problem P = MakeProblem(5, rng);
  const AugSystemPattern& p = P.pattern;
  StageKktMap map;
  ASSERT_TRUE(map.Analyse(P.layout, p));
  ASSERT_TRUE(map.Factor(p, P.values, P.delta_d));
  const Eigen::MatrixXd K = Dense(P, 0.0, P.delta_d);
  const Eigen::VectorXd rhs = RandomRhs(static_cast<int>(K.rows()), rng);
  const Eigen::VectorXd ref = K.fullPivLu().solve(rhs);
  const int os = p.n_x, oc = p.n_x + p.n_d, od = oc + p.n_c;
  Eigen::VectorXd sol(K.rows());
  map.Solve(p, P.values, rhs.data(), rhs.data() + os, rhs.data() + oc, rhs.data() + od, sol.data(),
            sol.data() + os, sol.data() + oc, sol.data() + od);
  EXPECT_LT((sol - ref).norm(), kSolveRelTol * ref.norm());
}

// The sparse LDL' of the whole matrix on a quasi-definite system (delta_c = 1e-2 > 0,
// delta_d > 0, W + D_x positive definite): same solution, and inertia (n_x + n_d
// positive, n_c + n_d negative).
TEST(AugSystemLdlt, SolvesAQuasiDefiniteSystemAndCountsItsInertia) {
  std::mt19937 rng(22);
  const Problem P = MakeProblem(4, rng);
  const AugSystemPattern& p = P.pattern;
  const double delta_c = 1e-2;
  AugSystemLdlt ldlt;
  ASSERT_TRUE(
      ldlt.Factor(p, P.values, std::vector<double>(p.n_c, -delta_c), std::vector<double>(p.n_d, -P.delta_d)));
  EXPECT_EQ(ldlt.negative_eigenvalues(), p.n_c + p.n_d);
  const Eigen::MatrixXd K = Dense(P, delta_c, P.delta_d);
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(K).eigenvalues();
  EXPECT_EQ((ev.array() < 0).count(), p.n_c + p.n_d);
  const Eigen::VectorXd rhs = RandomRhs(static_cast<int>(K.rows()), rng);
  const Eigen::VectorXd ref = K.fullPivLu().solve(rhs);
  const int os = p.n_x, oc = p.n_x + p.n_d, od = oc + p.n_c;
  Eigen::VectorXd sol(K.rows());
  ldlt.Solve(p, rhs.data(), rhs.data() + os, rhs.data() + oc, rhs.data() + od, sol.data(), sol.data() + os,
             sol.data() + oc, sol.data() + od);
  EXPECT_LT((sol - ref).norm(), kSolveRelTol * ref.norm());
}

// Patterns without the stage structure are refused (the plug-in then sends every system to
// the sparse LDL'): a Hessian entry coupling stages 0 and 2, an inequality row spanning two
// stages, a layout of the wrong size.
TEST(StageKktMap, RefusesPatternsWithoutStageStructure) {
  std::mt19937 rng(23);
  const Problem P = MakeProblem(3, rng);
  const std::vector<int>& z = P.layout.z_index;
  const auto nlp_at = [&](int zi) { return static_cast<int>(std::find(z.begin(), z.end(), zi) - z.begin()); };
  StageKktMap map;
  ASSERT_TRUE(map.Analyse(P.layout, P.pattern));
  AugSystemPattern coupled = P.pattern;
  coupled.w_row.push_back(nlp_at(2 * kZ + 1));
  coupled.w_col.push_back(nlp_at(0 * kZ + 1));
  EXPECT_FALSE(map.Analyse(P.layout, coupled));
  EXPECT_FALSE(map.structured());
  AugSystemPattern spanning = P.pattern;
  spanning.d_row.push_back(0);  // row 0 lies in stage 0
  spanning.d_col.push_back(nlp_at(1 * kZ + 3));
  EXPECT_FALSE(map.Analyse(P.layout, spanning));
  StageLayout short_layout = P.layout;
  short_layout.z_index.pop_back();
  EXPECT_FALSE(map.Analyse(short_layout, P.pattern));
}

}  // namespace
}  // namespace teleopsim::teleop

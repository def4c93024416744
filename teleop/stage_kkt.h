// StageRiccati: the Riccati solution of the KKT system of an equality-constrained,
// stage-structured LQ problem (the Newton step of a multiple-shooting optimal-control
// problem). Pure linear algebra: no Ipopt. How Ipopt's augmented systems are reduced to this
// form: teleop/stage_kkt_map.h; the Ipopt plug-in: teleop/stage_kkt_ipopt.h (docs/nmpc.md,
// "Structured KKT solver").
//
// Inputs: System (stage Hessians H_k, dynamics blocks G_k, L_k, F_k, C0) to Factorize;
//   right-hand sides (r, b) to Solve. Outputs: (z, y); Factorize's verdict on the inertia.
// Equations (stage-major z = [x_0 w_0 ... x_{N-1} w_{N-1} x_N]): see the class comment and
// the recursion in stage_kkt.cc. Cost O(N (nx + nw)^3) with fixed-size blocks, no fill-in
// and no symbolic phase (with MUMPS a solve of our NMPC cost ~1 ms of symbolic analysis
// redone at every ReOptimizeTNLP and ~0.4 ms per factorisation of the 1 318 x 1 318 system).
//
// Inertia: the KKT matrix has the inertia Ipopt asks for (n positive, m negative) if
// and only if every Riccati block R + B'PB is positive definite (the recursion is a block
// LDL' of the reduced Hessian on the null space of the dynamics, whose rows have full rank
// because their x_{k+1} block is invertible). Factorize returns false otherwise, which the
// plug-in reports as "wrong inertia, too many negative eigenvalues", so that Ipopt adds
// delta_x I, exactly as with MUMPS.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <vector>

namespace teleopsim::teleop {

// The reduced (equality-only) KKT system in stage-major order,
//   z = [x_0 w_0 x_1 w_1 ... x_{N-1} w_{N-1} x_N],  y = [y_0 y_1 ... y_N] (NX rows each):
//   [ H  J' ] [z]   [r]     H = blockdiag(H_0 .. H_{N-1}, H_N),  H_k over (x_k, w_k)
//   [ J  0  ] [y] = [b]     row block 0: C0 x_0 = b_0
//                           row block k+1: G_k x_k + L_k w_k + F_{k+1} x_{k+1} = b_{k+1}
template <int NX, int NW>
class StageRiccati {
 public:
  static constexpr int kNz = NX + NW;
  using MatX = Eigen::Matrix<double, NX, NX>;
  using MatXW = Eigen::Matrix<double, NX, NW>;
  using MatWX = Eigen::Matrix<double, NW, NX>;
  using MatW = Eigen::Matrix<double, NW, NW>;
  using MatZ = Eigen::Matrix<double, kNz, kNz>;
  using VecX = Eigen::Matrix<double, NX, 1>;
  using VecW = Eigen::Matrix<double, NW, 1>;

  struct System {
    int N = 0;
    std::vector<MatZ> H;  // N stage Hessians
    MatX HN = MatX::Zero();
    MatX C0 = MatX::Identity();
    std::vector<MatX> G, F;  // G[k], F[k]: blocks of row block k+1 on x_k and x_{k+1}
    std::vector<MatXW> L;    // L[k]: block of row block k+1 on w_k
    void Resize(int n) {
      N = n;
      H.assign(n, MatZ::Zero());
      G.assign(n, MatX::Zero());
      F.assign(n, MatX::Identity());
      L.assign(n, MatXW::Zero());
      HN.setZero();
      C0.setIdentity();
    }
  };

  static int NumZ(int N) { return N * kNz + NX; }
  static int NumY(int N) { return (N + 1) * NX; }

  // False if a dynamics block (C0 or F) is singular or a Riccati block R + B'PB is not
  // positive definite (the KKT matrix then does not have the inertia (n, m, 0)).
  // same_dynamics: C0, G, L, F (and N) are those of the last call, which got past the
  // dynamics blocks (an interior point's iterations change only H); their inverses,
  // A_k, B_k and sparsity patterns are then reused.
  bool Factorize(const System& s, bool same_dynamics = false);

  // Solves with the last successful factorisation. r: NumZ(N), b: NumY(N).
  void Solve(const double* r, const double* b, double* z, double* y) const;

 private:
  // A dynamics block: diagonal in practice (the +I on x_{k+1}, scaled by Ipopt's constraint
  // scaling), then inverted entrywise; otherwise by full-pivoting LU.
  struct Block {
    bool diagonal = true;
    VecX inv_diag = VecX::Ones();
    Eigen::FullPivLU<MatX> lu;
    bool Compute(const MatX& M);  // false if singular
    template <class Rhs>
    Rhs Solve(const Rhs& b) const {
      if (diagonal) return Rhs(inv_diag.asDiagonal() * b);
      return Rhs(lu.solve(b));
    }
    VecX SolveTransposed(const VecX& b) const {
      if (diagonal) return inv_diag.cwiseProduct(b);
      return lu.transpose().solve(b);
    }
  };
  // The structural nonzeros of A_k (columns 0..NX-1) and B_k (columns NX..NX+NW-1) as
  // row lists per column: the products with P skip exact zeros (the model's A has 32 of
  // 81, B its two slack columns), which changes nothing but the summation's rounding.
  struct Pattern {
    unsigned char start[NX + NW + 1];
    unsigned char row[NX * (NX + NW)];
    void From(const MatX& A, const MatXW& B);
  };
  bool DynamicsBlocks(const System& s);
  int N_ = 0;
  bool dynamics_ready_ = false;  // f_, c0_, A_, B_, pattern_ hold the last System's
  std::vector<Pattern> pattern_;
  Block c0_;
  std::vector<Block> f_;                  // F[k]
  std::vector<MatX> A_, P_;               // A_k = -F^-1 G_k; P_k, k = 0..N
  std::vector<MatXW> B_;                  // B_k = -F^-1 L_k
  std::vector<MatWX> K_, Mt_;             // K_k = Rt^-1 Mt_k, Mt_k = S_k + B'P_{k+1}A
  std::vector<Eigen::LLT<MatW>> rt_llt_;  // Rt_k = R_k + B'P_{k+1}B
  // Work vectors for Solve.
  mutable std::vector<VecX> c_, p_, x_;
  mutable std::vector<VecW> kff_, w_;
};

extern template class StageRiccati<9, 4>;

}  // namespace teleopsim::teleop

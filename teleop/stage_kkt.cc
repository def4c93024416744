#include "teleop/stage_kkt.h"

#include <algorithm>
#include <cmath>

namespace teleopsim::teleop {

// ------------------------------------------------------------------------------------------
// StageRiccati
// ------------------------------------------------------------------------------------------
//
// With x_{k+1} = A_k x_k + B_k w_k + c_k (A = -F^-1 G, B = -F^-1 L, c = F^-1 b_{k+1}) and
// pi_k = F_k' y_k (pi_0 = C0' y_0), the stationarity rows read
//   Q_k x + S_k' w + pi_k - A_k' pi_{k+1} = rx_k,   S_k x + R_k w - B_k' pi_{k+1} = rw_k,
//   H_N x_N + pi_N = rx_N.
// With pi_k = p_k - P_k x_k: P_N = H_N, p_N = rx_N and, backwards,
//   Rt = R + B'PB,  Mt = S + B'PA,  K = Rt^-1 Mt,  P_k = Q + A'PA - Mt'K,
//   q = p_{k+1} - P_{k+1} c_k,  kff = Rt^-1 (rw + B'q),  p_k = rx + A'q - Mt' kff;
// forwards x_0 = C0^-1 b_0, w_k = kff_k - K_k x_k, x_{k+1} = A x + B w + c.

template <int NX, int NW>
bool StageRiccati<NX, NW>::Block::Compute(const MatX& M) {
  diagonal = true;
  for (int j = 0; j < NX && diagonal; ++j)
    for (int i = 0; i < NX; ++i)
      if (i != j && M(i, j) != 0.0) {
        diagonal = false;
        break;
      }
  if (diagonal) {
    const double big = M.diagonal().cwiseAbs().maxCoeff();
    if (!(big > 0.0) || M.diagonal().cwiseAbs().minCoeff() <= 1e-14 * big) return false;
    inv_diag = M.diagonal().cwiseInverse();
    return true;
  }
  lu.compute(M);
  return lu.isInvertible();
}

namespace {

// GCC's SLP vectoriser turns the scalar substitution chains below into scalar stores that are
// reloaded as pairs, every one a failed store-to-load forwarding (perf annotate: most of the
// back-solve's time in them); these loops are dependency chains with nothing to vectorise.
#if defined(__GNUC__) && !defined(__clang__)
#define TELEOPSIM_NO_SLP __attribute__((optimize("no-tree-slp-vectorize")))
#else
#define TELEOPSIM_NO_SLP
#endif

// X <- (L L')^-1 X for the lower Cholesky factor stored in the lower triangle of LL (fixed
// size n): each column substituted in a local array (writing X in place made every step a
// failed store-to-load forwarding, a third of Factorize's time), times 1 / L_ii.
template <class M, class X>
TELEOPSIM_NO_SLP void CholeskySolveInPlace(const M& LL, X* x) {
  constexpr int n = M::RowsAtCompileTime;
  static_assert(n > 0, "fixed-size factor");
  double inv[n];
  for (int i = 0; i < n; ++i) inv[i] = 1.0 / LL(i, i);
  for (int c = 0; c < x->cols(); ++c) {
    double v[n];
    for (int i = 0; i < n; ++i) v[i] = (*x)(i, c);
    for (int i = 0; i < n; ++i) {
      double t = v[i];
      for (int j = 0; j < i; ++j) t -= LL(i, j) * v[j];
      v[i] = t * inv[i];
    }
    for (int i = n - 1; i >= 0; --i) {
      double t = v[i];
      for (int j = i + 1; j < n; ++j) t -= LL(j, i) * v[j];
      v[i] = t * inv[i];
    }
    for (int i = 0; i < n; ++i) (*x)(i, c) = v[i];
  }
}

// The same for many right-hand sides, given transposed: Xt (m x n, column i = row i of X).
// Row operations of the substitution become axpys on Xt's contiguous columns; the scalar
// version above, on 9 columns, kept GCC's SLP vectoriser storing scalars and reloading them
// as pairs (failed store forwarding again).
template <class M, class XT>
void CholeskySolveTransposedInPlace(const M& LL, XT* xt) {
  constexpr int n = M::RowsAtCompileTime;
  static_assert(n > 0 && XT::ColsAtCompileTime == n, "fixed-size factor");
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < i; ++j) xt->col(i) -= LL(i, j) * xt->col(j);
    xt->col(i) *= 1.0 / LL(i, i);
  }
  for (int i = n - 1; i >= 0; --i) {
    for (int j = i + 1; j < n; ++j) xt->col(i) -= LL(j, i) * xt->col(j);
    xt->col(i) *= 1.0 / LL(i, i);
  }
}

}  // namespace

template <int NX, int NW>
void StageRiccati<NX, NW>::Pattern::From(const MatX& A, const MatXW& B) {
  int e = 0;
  for (int j = 0; j < NX + NW; ++j) {
    start[j] = static_cast<unsigned char>(e);
    for (int i = 0; i < NX; ++i)
      if ((j < NX ? A(i, j) : B(i, j - NX)) != 0.0) row[e++] = static_cast<unsigned char>(i);
  }
  start[NX + NW] = static_cast<unsigned char>(e);
}

template <int NX, int NW>
bool StageRiccati<NX, NW>::DynamicsBlocks(const System& s) {
  const int N = s.N;
  dynamics_ready_ = false;
  N_ = N;
  f_.resize(N);
  A_.resize(N);
  B_.resize(N);
  pattern_.resize(N);
  if (!c0_.Compute(s.C0)) return false;
  for (int k = N - 1; k >= 0; --k) {
    if (s.F[k] == MatX::Identity()) {  // the RTI's QP (F = I): A = -G, B = -L, nothing to invert
      f_[k].diagonal = true;
      f_[k].inv_diag.setOnes();
      A_[k] = -s.G[k];
      B_[k] = -s.L[k];
    } else {
      if (!f_[k].Compute(s.F[k])) return false;
      A_[k] = -f_[k].Solve(s.G[k]);
      B_[k] = -f_[k].Solve(s.L[k]);
    }
    pattern_[k].From(A_[k], B_[k]);
  }
  dynamics_ready_ = true;
  return true;
}

template <int NX, int NW>
bool StageRiccati<NX, NW>::Factorize(const System& s, bool same_dynamics) {
  const int N = s.N;
  if (!(same_dynamics && dynamics_ready_ && N == N_) && !DynamicsBlocks(s)) return false;
  K_.resize(N);
  Mt_.resize(N);
  rt_llt_.resize(N);
  P_.resize(N + 1);
  c_.resize(N);
  p_.resize(N + 1);
  x_.resize(N + 1);
  kff_.resize(N);
  w_.resize(N);
  MatX P = s.HN;
  if (!P.allFinite()) return false;
  P_[N] = P;
  // Column-wise products over the patterns: out(:, j) = sum_{l in col j} M(l, j) in(:, l),
  // axpys on contiguous columns of length NX (or NW) that the compiler vectorises.
  const auto axpy_cols = [](const Pattern& pt, int col0, const auto& M, int ncols, const double* in, int len,
                            double* out) {
    for (int j = 0; j < ncols; ++j) {
      double* o = out + j * len;
      for (int i = 0; i < len; ++i) o[i] = 0.0;
      for (int e = pt.start[col0 + j]; e < pt.start[col0 + j + 1]; ++e) {
        const int l = pt.row[e];
        const double m = M(l, j);
        const double* c = in + l * len;
        for (int i = 0; i < len; ++i) o[i] += m * c[i];
      }
    }
  };
  for (int k = N - 1; k >= 0; --k) {
    const Pattern& pt = pattern_[k];
    const MatX& A = A_[k];
    const MatXW& B = B_[k];
    const MatZ& H = s.H[k];
    // Fixed-size blocks: coefficient-based products over the nonzeros of A and B and
    // substitution loops, not Eigen's blocked GEMM / TRSM kernels, whose packing dominates
    // at these sizes.
    MatX PA, AtPA;
    MatXW PB;
    Eigen::Matrix<double, NW, NW> BtPB;
    MatWX BtPA;
    axpy_cols(pt, 0, A, NX, P.data(), NX, PA.data());
    axpy_cols(pt, NX, B, NW, P.data(), NX, PB.data());
    const MatX AtP = PA.transpose();   // A'P (P symmetric)
    const MatWX BtP = PB.transpose();  // B'P
    axpy_cols(pt, 0, A, NX, AtP.data(), NX, AtPA.data());
    axpy_cols(pt, NX, B, NW, BtP.data(), NW, BtPB.data());
    axpy_cols(pt, 0, A, NX, BtP.data(), NW, BtPA.data());
    MatW Rt = H.template bottomRightCorner<NW, NW>() + BtPB;
    Rt = 0.5 * (Rt + Rt.transpose()).eval();
    rt_llt_[k].compute(Rt);
    if (rt_llt_[k].info() != Eigen::Success) return false;
    // LLT accepts tiny positive pivots; a pivot below this relative size is a singular block.
    const double scale = std::max(1.0, Rt.diagonal().cwiseAbs().maxCoeff());
    if (rt_llt_[k].matrixLLT().diagonal().minCoeff() <= 1e-10 * std::sqrt(scale)) return false;
    Mt_[k] = H.template bottomLeftCorner<NW, NX>() + BtPA;
    MatXW Kt = Mt_[k].transpose();
    CholeskySolveTransposedInPlace(rt_llt_[k].matrixLLT(), &Kt);
    K_[k] = Kt.transpose();
    P = H.template topLeftCorner<NX, NX>() + AtPA - Mt_[k].transpose().lazyProduct(K_[k]);
    P = 0.5 * (P + P.transpose()).eval();
    if (!P.allFinite()) return false;
    P_[k] = P;
  }
  return true;
}

template <int NX, int NW>
void StageRiccati<NX, NW>::Solve(const double* r, const double* b, double* z, double* y) const {
  const int N = N_;
  using MapX = Eigen::Map<const VecX>;
  using MapW = Eigen::Map<const VecW>;
  for (int k = 0; k < N; ++k) c_[k] = f_[k].Solve(VecX(MapX(b + (k + 1) * NX)));
  p_[N] = MapX(r + N * kNz);
  for (int k = N - 1; k >= 0; --k) {
    const VecX q = p_[k + 1] - P_[k + 1].lazyProduct(c_[k]);
    kff_[k] = MapW(r + k * kNz + NX) + B_[k].transpose().lazyProduct(q);
    CholeskySolveInPlace(rt_llt_[k].matrixLLT(), &kff_[k]);
    p_[k] = MapX(r + k * kNz) + A_[k].transpose().lazyProduct(q) - Mt_[k].transpose().lazyProduct(kff_[k]);
  }
  x_[0] = c0_.Solve(VecX(MapX(b)));
  for (int k = 0; k < N; ++k) {
    w_[k] = kff_[k] - K_[k].lazyProduct(x_[k]);
    x_[k + 1] = A_[k].lazyProduct(x_[k]) + B_[k].lazyProduct(w_[k]) + c_[k];
  }
  for (int k = 0; k <= N; ++k) {
    Eigen::Map<VecX>(z + k * kNz) = x_[k];
    if (k < N) Eigen::Map<VecW>(z + k * kNz + NX) = w_[k];
    const VecX pi = p_[k] - P_[k].lazyProduct(x_[k]);
    // y_k = F_k^-T pi_k (C0^-T for k = 0); F of row block k is F[k - 1].
    Eigen::Map<VecX>(y + k * NX) = k == 0 ? c0_.SolveTransposed(pi) : f_[k - 1].SolveTransposed(pi);
  }
}

template class StageRiccati<9, 4>;

}  // namespace teleopsim::teleop

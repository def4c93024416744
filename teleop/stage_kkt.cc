#include "teleop/stage_kkt.h"

#include "teleop/stage_kkt_ipopt.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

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
  const MatX off = M - MatX(M.diagonal().asDiagonal());
  diagonal = off.isZero(0.0);
  if (diagonal) {
    const double big = M.diagonal().cwiseAbs().maxCoeff();
    if (!(big > 0.0) || M.diagonal().cwiseAbs().minCoeff() <= 1e-14 * big) return false;
    inv_diag = M.diagonal().cwiseInverse();
    return true;
  }
  lu.compute(M);
  return lu.isInvertible();
}

template <int NX, int NW>
bool StageRiccati<NX, NW>::Factorize(const System& s) {
  const int N = s.N;
  N_ = N;
  f_.resize(N);
  A_.resize(N);
  B_.resize(N);
  K_.resize(N);
  Mt_.resize(N);
  rt_llt_.resize(N);
  P_.resize(N + 1);
  c_.resize(N);
  p_.resize(N + 1);
  x_.resize(N + 1);
  kff_.resize(N);
  w_.resize(N);
  if (!c0_.Compute(s.C0)) return false;
  MatX P = s.HN;
  P_[N] = P;
  for (int k = N - 1; k >= 0; --k) {
    if (!f_[k].Compute(s.F[k])) return false;
    A_[k] = -f_[k].Solve(s.G[k]);
    B_[k] = -f_[k].Solve(s.L[k]);
    const MatZ& H = s.H[k];
    const MatX Q = H.template topLeftCorner<NX, NX>();
    const MatWX S = H.template bottomLeftCorner<NW, NX>();
    const MatW R = H.template bottomRightCorner<NW, NW>();
    const MatX PA = P * A_[k];
    const MatXW PB = P * B_[k];
    MatW Rt = R + B_[k].transpose() * PB;
    Rt = 0.5 * (Rt + Rt.transpose()).eval();
    rt_llt_[k].compute(Rt);
    if (rt_llt_[k].info() != Eigen::Success) return false;
    // LLT accepts tiny positive pivots; a pivot below this relative size is a singular block.
    const double scale = std::max(1.0, Rt.diagonal().cwiseAbs().maxCoeff());
    if (rt_llt_[k].matrixLLT().diagonal().minCoeff() <= 1e-10 * std::sqrt(scale)) return false;
    Mt_[k] = S + B_[k].transpose() * PA;
    K_[k] = rt_llt_[k].solve(Mt_[k]);
    P = Q + A_[k].transpose() * PA - Mt_[k].transpose() * K_[k];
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
    const VecX q = p_[k + 1] - P_[k + 1] * c_[k];
    kff_[k] = rt_llt_[k].solve(VecW(MapW(r + k * kNz + NX) + B_[k].transpose() * q));
    p_[k] = MapX(r + k * kNz) + A_[k].transpose() * q - Mt_[k].transpose() * kff_[k];
  }
  x_[0] = c0_.Solve(VecX(MapX(b)));
  for (int k = 0; k < N; ++k) {
    w_[k] = kff_[k] - K_[k] * x_[k];
    x_[k + 1] = A_[k] * x_[k] + B_[k] * w_[k] + c_[k];
  }
  for (int k = 0; k <= N; ++k) {
    Eigen::Map<VecX>(z + k * kNz) = x_[k];
    if (k < N) Eigen::Map<VecW>(z + k * kNz + NX) = w_[k];
    const VecX pi = p_[k] - P_[k] * x_[k];
    // y_k = F_k^-T pi_k (C0^-T for k = 0); F of row block k is F[k - 1].
    Eigen::Map<VecX>(y + k * NX) = k == 0 ? c0_.SolveTransposed(pi) : f_[k - 1].SolveTransposed(pi);
  }
}

template class StageRiccati<9, 4>;

#if TELEOPSIM_IPOPT_CUSTOM_KKT

namespace {

using Ipopt::ESymSolverStatus;
using Ipopt::Index;
using Ipopt::Number;
using Riccati = StageRiccati<9, 4>;
constexpr int kX = 9, kZ = Riccati::kNz;  // states and stage variables (x_k, w_k)

class StageKktAugSolver final : public Ipopt::AugSystemSolver {
 public:
  StageKktAugSolver(StageLayout layout, KktSolverStats* stats)
      : layout_(std::move(layout)), stats_(stats) {
    sys_.Resize(layout_.N);
  }

  bool InitializeImpl(const Ipopt::OptionsList&, const std::string&) override {
    have_factor_ = false;
    // libipopt's inline Initialize() stored the journalist before calling us: a null one
    // would mean that ipopt_abi.h's layout does not match the library.
    return JournalistOrNull() != nullptr;
  }

  // A function-try-block: no exception may cross into Ipopt.
  ESymSolverStatus Solve(const Ipopt::SymMatrix* W, Number W_factor, const Ipopt::Vector* D_x,
                         Number delta_x, const Ipopt::Vector* D_s, Number delta_s,
                         const Ipopt::Matrix* J_c, const Ipopt::Vector* D_c, Number delta_c,
                         const Ipopt::Matrix* J_d, const Ipopt::Vector* D_d, Number delta_d,
                         const Ipopt::Vector& rhs_x, const Ipopt::Vector& rhs_s,
                         const Ipopt::Vector& rhs_c, const Ipopt::Vector& rhs_d,
                         Ipopt::Vector& sol_x, Ipopt::Vector& sol_s, Ipopt::Vector& sol_c,
                         Ipopt::Vector& sol_d, bool check_NegEVals,
                         Index numberOfNegEVals) override try {
    if (J_c == nullptr || J_d == nullptr) return Ipopt::SYMSOLVER_FATAL_ERROR;
    const int n_x = rhs_x.Dim(), n_c = rhs_c.Dim(), n_d = rhs_d.Dim();
    if (rhs_s.Dim() != n_d) return Ipopt::SYMSOLVER_FATAL_ERROR;
    const Index nnz_w = W ? Ipopt::TripletHelper::GetNumberEntries(*W) : 0;
    if (!analysed_ || n_x != n_x_ || n_c != n_c_ || n_d != n_d_ || nnz_w != nnz_w_ ||
        Ipopt::TripletHelper::GetNumberEntries(*J_c) != nnz_c_ ||
        Ipopt::TripletHelper::GetNumberEntries(*J_d) != nnz_d_) {
      Analyse(W, *J_c, *J_d, n_x, n_c, n_d);
      analysed_ = true;
      have_factor_ = false;
      if (stats_) stats_->structure_ok = structured_;
    }
    Key key{TagOf(W), TagOf(J_c), TagOf(J_d), TagOf(D_x), TagOf(D_s), TagOf(D_c), TagOf(D_d),
            W, J_c, J_d, D_x, D_s, D_c, D_d, W_factor, delta_x, delta_s, delta_c, delta_d};
    if (!have_factor_ || !(key == key_)) {
      have_factor_ = false;
      key_ = key;
      if (W) Ipopt::TripletHelper::FillValues(nnz_w_, *W, w_val_.data());
      Ipopt::TripletHelper::FillValues(nnz_c_, *J_c, c_val_.data());
      Ipopt::TripletHelper::FillValues(nnz_d_, *J_d, d_val_.data());
      dx_.assign(n_x, 0.0);
      ds_.assign(n_d, 0.0);
      if (D_x) Ipopt::TripletHelper::FillValuesFromVector(n_x, *D_x, dx_.data());
      if (D_s) Ipopt::TripletHelper::FillValuesFromVector(n_d, *D_s, ds_.data());
      for (double& v : dx_) v += delta_x;
      for (double& v : ds_) v += delta_s;
      // The Riccati path needs exact equality rows (no delta_c, no D_c) and positive
      // slack curvature; Ipopt's main iterations always give that.
      use_riccati_ = structured_ && D_c == nullptr && D_d == nullptr && delta_c == 0.0 &&
                     delta_d >= 0.0 &&
                     (ds_.empty() || *std::min_element(ds_.begin(), ds_.end()) > 0.0);
      if (use_riccati_) {
        const bool ok = FactorRiccati(W_factor, delta_d);
        if (stats_) ++stats_->riccati_factorizations;
        if (!ok) {
          if (stats_) ++stats_->riccati_not_positive_definite;
          neg_evals_ = numberOfNegEVals + 1;  // "too many": Ipopt then raises delta_x
          if (check_NegEVals) return Ipopt::SYMSOLVER_WRONG_INERTIA;
          use_riccati_ = false;  // asked without inertia check: solve it the general way
        }
      }
      if (!use_riccati_) {
        std::vector<double> dc(n_c, -delta_c), dd(n_d, -delta_d);
        if (D_c) {
          std::vector<double> v(n_c);
          Ipopt::TripletHelper::FillValuesFromVector(n_c, *D_c, v.data());
          for (int i = 0; i < n_c; ++i) dc[i] += v[i];
        }
        if (D_d) {
          std::vector<double> v(n_d);
          Ipopt::TripletHelper::FillValuesFromVector(n_d, *D_d, v.data());
          for (int i = 0; i < n_d; ++i) dd[i] += v[i];
        }
        if (stats_) ++stats_->general_factorizations;
        const ESymSolverStatus st = FactorGeneral(W_factor, dc, dd);
        if (st != Ipopt::SYMSOLVER_SUCCESS) return st;
        if (check_NegEVals && neg_evals_ != numberOfNegEVals) return Ipopt::SYMSOLVER_WRONG_INERTIA;
      } else {
        neg_evals_ = n_c + n_d;  // Riccati succeeded: the inertia is (n_x + n_d, n_c + n_d, 0)
      }
      have_factor_ = true;
    }
    if (check_NegEVals && neg_evals_ != numberOfNegEVals) return Ipopt::SYMSOLVER_WRONG_INERTIA;
    if (stats_) ++stats_->solves;
    rx_.resize(n_x);
    rs_.resize(n_d);
    rc_.resize(n_c);
    rd_.resize(n_d);
    Ipopt::TripletHelper::FillValuesFromVector(n_x, rhs_x, rx_.data());
    Ipopt::TripletHelper::FillValuesFromVector(n_d, rhs_s, rs_.data());
    Ipopt::TripletHelper::FillValuesFromVector(n_c, rhs_c, rc_.data());
    Ipopt::TripletHelper::FillValuesFromVector(n_d, rhs_d, rd_.data());
    sx_.resize(n_x);
    ss_.resize(n_d);
    sc_.resize(n_c);
    sd_.resize(n_d);
    if (use_riccati_) {
      SolveRiccati();
    } else {
      SolveGeneral();
    }
    for (const std::vector<double>* v : {&sx_, &ss_, &sc_, &sd_})
      for (double x : *v)
        if (!std::isfinite(x)) return Ipopt::SYMSOLVER_SINGULAR;
    Ipopt::TripletHelper::PutValuesInVector(n_x, sx_.data(), sol_x);
    Ipopt::TripletHelper::PutValuesInVector(n_d, ss_.data(), sol_s);
    Ipopt::TripletHelper::PutValuesInVector(n_c, sc_.data(), sol_c);
    Ipopt::TripletHelper::PutValuesInVector(n_d, sd_.data(), sol_d);
    return Ipopt::SYMSOLVER_SUCCESS;
  } catch (...) {
    return Ipopt::SYMSOLVER_FATAL_ERROR;
  }

  Index NumberOfNegEVals() const override { return neg_evals_; }
  bool ProvidesInertia() const override { return true; }
  bool IncreaseQuality() override { return false; }  // direct solves: nothing to tighten

 private:
  struct Key {
    Ipopt::TaggedObject::Tag w = 0, jc = 0, jd = 0, dx = 0, ds = 0, dc = 0, dd = 0;
    const void* pw = nullptr;
    const void* pjc = nullptr;
    const void* pjd = nullptr;
    const void* pdx = nullptr;
    const void* pds = nullptr;
    const void* pdc = nullptr;
    const void* pdd = nullptr;
    double w_factor = 0, dx_s = 0, ds_s = 0, dc_s = 0, dd_s = 0;
    bool operator==(const Key&) const = default;
  };
  template <class T>
  static Ipopt::TaggedObject::Tag TagOf(const T* p) {
    return p ? p->GetTag() : 0;
  }

  // Entry e of a triplet list goes to matrix `which` of block `blk` at column-major offset
  // `off` (and `off2` for the mirrored entry of a symmetric block, -1 if none).
  struct Dest {
    int which = 0, blk = 0, off = 0, off2 = -1;
  };
  enum Which { kH = 0, kHN, kC0, kG, kF, kL };

  int Stage(int z) const { return std::min(z / kZ, layout_.N); }
  int Local(int z) const { return z - Stage(z) * kZ; }
  bool IsState(int z) const { return Local(z) < kX; }

  double* Ptr(const Dest& d) {
    switch (d.which) {
      case kH: return sys_.H[d.blk].data();
      case kHN: return sys_.HN.data();
      case kC0: return sys_.C0.data();
      case kG: return sys_.G[d.blk].data();
      case kF: return sys_.F[d.blk].data();
      default: return sys_.L[d.blk].data();
    }
  }

  // Reads the triplet structure once per structure and maps it onto the stage blocks.
  bool Analyse(const Ipopt::SymMatrix* W, const Ipopt::Matrix& J_c, const Ipopt::Matrix& J_d,
               int n_x, int n_c, int n_d) {
    const int N = layout_.N;
    n_x_ = n_x;
    n_c_ = n_c;
    n_d_ = n_d;
    nnz_w_ = W ? Ipopt::TripletHelper::GetNumberEntries(*W) : 0;
    nnz_c_ = Ipopt::TripletHelper::GetNumberEntries(J_c);
    nnz_d_ = Ipopt::TripletHelper::GetNumberEntries(J_d);
    w_row_.resize(nnz_w_);
    w_col_.resize(nnz_w_);
    c_row_.resize(nnz_c_);
    c_col_.resize(nnz_c_);
    d_row_.resize(nnz_d_);
    d_col_.resize(nnz_d_);
    if (W) Ipopt::TripletHelper::FillRowCol(nnz_w_, *W, w_row_.data(), w_col_.data());
    Ipopt::TripletHelper::FillRowCol(nnz_c_, J_c, c_row_.data(), c_col_.data());
    Ipopt::TripletHelper::FillRowCol(nnz_d_, J_d, d_row_.data(), d_col_.data());
    for (auto* v : {&w_row_, &w_col_, &c_row_, &c_col_, &d_row_, &d_col_})
      for (Index& i : *v) --i;  // Ipopt's triplets are 1-based
    w_val_.resize(nnz_w_);
    c_val_.resize(nnz_c_);
    d_val_.resize(nnz_d_);
    structured_ = false;
    general_analysed_ = false;
    if (n_x != static_cast<int>(layout_.z_index.size()) || n_c != Riccati::NumY(N)) return false;
    for (int z : layout_.z_index)
      if (z < 0 || z >= Riccati::NumZ(N)) return false;
    const auto z_of = [&](Index j) { return layout_.z_index[j]; };
    for (Index e = 0; e < nnz_w_; ++e)
      if (w_row_[e] < 0 || w_row_[e] >= n_x || w_col_[e] < 0 || w_col_[e] >= n_x) return false;
    // Hessian: every entry inside one stage block.
    w_dst_.assign(nnz_w_, Dest{});
    for (Index e = 0; e < nnz_w_; ++e) {
      const int zi = z_of(w_row_[e]), zj = z_of(w_col_[e]);
      if (Stage(zi) != Stage(zj)) return false;
      const int k = Stage(zi), li = Local(zi), lj = Local(zj);
      const int ld = k < N ? kZ : kX;
      w_dst_[e] = Dest{k < N ? kH : kHN, k, li + ld * lj, li != lj ? lj + ld * li : -1};
    }
    // Equality rows: a row block b is the rows whose highest state node is b; its entries
    // lie on x_b (F, or C0 for b = 0), x_{b-1} (G) and w_{b-1} (L).
    std::vector<int> row_block(n_c, -1);
    for (Index e = 0; e < nnz_c_; ++e) {
      if (c_row_[e] < 0 || c_row_[e] >= n_c || c_col_[e] < 0 || c_col_[e] >= n_x) return false;
      const int z = z_of(c_col_[e]);
      const int b = IsState(z) ? Stage(z) : Stage(z) + 1;
      row_block[c_row_[e]] = std::max(row_block[c_row_[e]], b);
    }
    std::vector<int> count(N + 1, 0);
    c_y_.assign(n_c, 0);
    for (int r = 0; r < n_c; ++r) {
      const int b = row_block[r];
      if (b < 0 || b > N || count[b] >= kX) return false;
      c_y_[r] = b * kX + count[b]++;
    }
    c_dst_.assign(nnz_c_, Dest{});
    for (Index e = 0; e < nnz_c_; ++e) {
      const int r = c_row_[e], b = row_block[r], lr = c_y_[r] - b * kX;
      const int z = z_of(c_col_[e]), k = Stage(z), lc = Local(z);
      if (IsState(z) && k == b) {
        c_dst_[e] = b == 0 ? Dest{kC0, 0, lr + kX * lc, -1} : Dest{kF, b - 1, lr + kX * lc, -1};
      } else if (IsState(z) && k == b - 1) {
        c_dst_[e] = Dest{kG, k, lr + kX * lc, -1};
      } else if (!IsState(z) && k == b - 1) {
        c_dst_[e] = Dest{kL, k, lr + kX * (lc - kX), -1};
      } else {
        return false;
      }
    }
    // Inequality rows: each inside one stage.
    d_stage_.assign(n_d, -1);
    for (Index e = 0; e < nnz_d_; ++e) {
      if (d_row_[e] < 0 || d_row_[e] >= n_d || d_col_[e] < 0 || d_col_[e] >= n_x) return false;
      const int k = Stage(z_of(d_col_[e]));
      int& s = d_stage_[d_row_[e]];
      if (s >= 0 && s != k) return false;
      s = k;
    }
    for (int& s : d_stage_)
      if (s < 0) s = 0;  // an empty row
    structured_ = true;
    return true;
  }


  // Eliminates each inequality row d with its slack s: with sigma = D_s + delta_s and
  // gamma = 1 / (1/sigma + delta_d), y_d = gamma (J_d x - rhs_d - rhs_s / sigma) and the
  // stage Hessian gains gamma J_d' J_d (each such 2x2 pair adds one positive and one
  // negative eigenvalue). Then factorises the stage system.
  bool FactorRiccati(double W_factor, double delta_d) {
    const int N = layout_.N;
    for (auto& H : sys_.H) H.setZero();
    sys_.HN.setZero();
    sys_.C0.setZero();
    for (int k = 0; k < N; ++k) {
      sys_.G[k].setZero();
      sys_.F[k].setZero();
      sys_.L[k].setZero();
    }
    for (Index e = 0; e < nnz_w_; ++e) {
      double* p = Ptr(w_dst_[e]);
      const double v = W_factor * w_val_[e];
      p[w_dst_[e].off] += v;
      if (w_dst_[e].off2 >= 0) p[w_dst_[e].off2] += v;
    }
    for (int j = 0; j < n_x_; ++j) {
      const int z = layout_.z_index[j], k = Stage(z), l = Local(z);
      if (k < N) sys_.H[k](l, l) += dx_[j];
      else sys_.HN(l, l) += dx_[j];
    }
    for (Index e = 0; e < nnz_c_; ++e) Ptr(c_dst_[e])[c_dst_[e].off] += c_val_[e];
    drow_.assign(static_cast<std::size_t>(n_d_) * kZ, 0.0);
    gamma_.resize(n_d_);
    for (Index e = 0; e < nnz_d_; ++e)
      drow_[static_cast<std::size_t>(d_row_[e]) * kZ + Local(layout_.z_index[d_col_[e]])] += d_val_[e];
    for (int r = 0; r < n_d_; ++r) {
      gamma_[r] = 1.0 / (1.0 / ds_[r] + delta_d);
      const Eigen::Map<const Eigen::Matrix<double, kZ, 1>> d(&drow_[static_cast<std::size_t>(r) * kZ]);
      const int k = d_stage_[r];
      if (k < N) {
        sys_.H[k].noalias() += gamma_[r] * d * d.transpose();
      } else {
        sys_.HN += gamma_[r] * d.head<kX>() * d.head<kX>().transpose();
      }
    }
    return riccati_.Factorize(sys_);
  }

  void SolveRiccati() {
    const int N = layout_.N;
    r_.assign(Riccati::NumZ(N), 0.0);
    b_.assign(Riccati::NumY(N), 0.0);
    z_.resize(Riccati::NumZ(N));
    y_.resize(Riccati::NumY(N));
    for (int j = 0; j < n_x_; ++j) r_[layout_.z_index[j]] = rx_[j];
    for (int r = 0; r < n_d_; ++r) {
      const double t = gamma_[r] * (rd_[r] + rs_[r] / ds_[r]);
      const int base = d_stage_[r] * kZ, len = d_stage_[r] < N ? kZ : kX;
      for (int l = 0; l < len; ++l) r_[base + l] += drow_[static_cast<std::size_t>(r) * kZ + l] * t;
    }
    for (int i = 0; i < n_c_; ++i) b_[c_y_[i]] = rc_[i];
    riccati_.Solve(r_.data(), b_.data(), z_.data(), y_.data());
    for (int j = 0; j < n_x_; ++j) sx_[j] = z_[layout_.z_index[j]];
    for (int i = 0; i < n_c_; ++i) sc_[i] = y_[c_y_[i]];
    for (int r = 0; r < n_d_; ++r) {
      const int base = d_stage_[r] * kZ, len = d_stage_[r] < N ? kZ : kX;
      double dz = 0;
      for (int l = 0; l < len; ++l) dz += drow_[static_cast<std::size_t>(r) * kZ + l] * z_[base + l];
      sd_[r] = gamma_[r] * (dz - rd_[r] - rs_[r] / ds_[r]);
      ss_[r] = (rs_[r] + sd_[r]) / ds_[r];
    }
  }

  // The whole augmented matrix, lower triangle, order [x s c d], by sparse LDL' (no
  // pivoting: fine for the quasi-definite systems that come here, i.e. with delta_c > 0 or
  // the restoration phase's D_c, D_d < 0; a zero pivot is reported as singular). Inertia from
  // the signs of D.
  ESymSolverStatus FactorGeneral(double W_factor, const std::vector<double>& dc,
                                 const std::vector<double>& dd) {
    const int ox = 0, os = n_x_, oc = n_x_ + n_d_, od = n_x_ + n_d_ + n_c_;
    const int dim = od + n_d_;
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(nnz_w_ + nnz_c_ + nnz_d_ + 2 * dim);
    for (Index e = 0; e < nnz_w_; ++e)
      t.emplace_back(ox + std::max(w_row_[e], w_col_[e]), ox + std::min(w_row_[e], w_col_[e]),
                     W_factor * w_val_[e]);
    for (int j = 0; j < n_x_; ++j) t.emplace_back(ox + j, ox + j, dx_[j]);
    for (int r = 0; r < n_d_; ++r) t.emplace_back(os + r, os + r, ds_[r]);
    for (Index e = 0; e < nnz_c_; ++e) t.emplace_back(oc + c_row_[e], ox + c_col_[e], c_val_[e]);
    for (int r = 0; r < n_c_; ++r) t.emplace_back(oc + r, oc + r, dc[r]);
    for (Index e = 0; e < nnz_d_; ++e) t.emplace_back(od + d_row_[e], ox + d_col_[e], d_val_[e]);
    for (int r = 0; r < n_d_; ++r) {
      t.emplace_back(od + r, os + r, -1.0);
      t.emplace_back(od + r, od + r, dd[r]);
    }
    Eigen::SparseMatrix<double> K(dim, dim);
    K.setFromTriplets(t.begin(), t.end());
    if (!general_analysed_) {
      ldlt_.analyzePattern(K);
      general_analysed_ = true;
    }
    ldlt_.factorize(K);
    if (ldlt_.info() != Eigen::Success) return Ipopt::SYMSOLVER_SINGULAR;
    const Eigen::VectorXd& D = ldlt_.vectorD();
    int neg = 0;
    for (Eigen::Index i = 0; i < D.size(); ++i) {
      if (!std::isfinite(D[i]) || std::abs(D[i]) < 1e-300) return Ipopt::SYMSOLVER_SINGULAR;
      neg += D[i] < 0;
    }
    neg_evals_ = neg;
    return Ipopt::SYMSOLVER_SUCCESS;
  }

  void SolveGeneral() {
    const int os = n_x_, oc = n_x_ + n_d_, od = n_x_ + n_d_ + n_c_;
    Eigen::VectorXd rhs(od + n_d_);
    for (int j = 0; j < n_x_; ++j) rhs[j] = rx_[j];
    for (int r = 0; r < n_d_; ++r) rhs[os + r] = rs_[r];
    for (int i = 0; i < n_c_; ++i) rhs[oc + i] = rc_[i];
    for (int r = 0; r < n_d_; ++r) rhs[od + r] = rd_[r];
    const Eigen::VectorXd sol = ldlt_.solve(rhs);
    for (int j = 0; j < n_x_; ++j) sx_[j] = sol[j];
    for (int r = 0; r < n_d_; ++r) ss_[r] = sol[os + r];
    for (int i = 0; i < n_c_; ++i) sc_[i] = sol[oc + i];
    for (int r = 0; r < n_d_; ++r) sd_[r] = sol[od + r];
  }

  StageLayout layout_;
  KktSolverStats* stats_;
  Riccati::System sys_;
  Riccati riccati_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;

  bool analysed_ = false, structured_ = false, general_analysed_ = false;
  bool have_factor_ = false, use_riccati_ = false;
  Key key_;
  Index neg_evals_ = 0;
  int n_x_ = 0, n_c_ = 0, n_d_ = 0;
  Index nnz_w_ = 0, nnz_c_ = 0, nnz_d_ = 0;
  std::vector<Index> w_row_, w_col_, c_row_, c_col_, d_row_, d_col_;
  std::vector<double> w_val_, c_val_, d_val_, dx_, ds_;
  std::vector<Dest> w_dst_, c_dst_;
  std::vector<int> c_y_, d_stage_;
  std::vector<double> drow_, gamma_;
  std::vector<double> rx_, rs_, rc_, rd_, sx_, ss_, sc_, sd_, r_, b_, z_, y_;
};

}  // namespace

Ipopt::SmartPtr<Ipopt::AugSystemSolver> MakeStageKktSolver(StageLayout layout,
                                                            KktSolverStats* stats) {
  return new StageKktAugSolver(std::move(layout), stats);
}

#endif  // TELEOPSIM_IPOPT_CUSTOM_KKT

}  // namespace teleopsim::teleop

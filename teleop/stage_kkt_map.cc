#include "teleop/stage_kkt_map.h"

#include <cmath>

namespace teleopsim::teleop {

// ------------------------------------------------------------------------------------------
// StageKktMap
// ------------------------------------------------------------------------------------------

double* StageKktMap::Ptr(const Dest& d) {
  switch (d.which) {
    case kH:
      return sys_.H[d.blk].data();
    case kHN:
      return sys_.HN.data();
    case kC0:
      return sys_.C0.data();
    case kG:
      return sys_.G[d.blk].data();
    case kF:
      return sys_.F[d.blk].data();
    default:
      return sys_.L[d.blk].data();
  }
}

bool StageKktMap::Analyse(const StageLayout& layout, const AugSystemPattern& p) {
  layout_ = layout;
  sys_.Resize(layout_.N);
  structured_ = false;
  const int N = layout_.N;
  const int n_x = p.n_x, n_c = p.n_c, n_d = p.n_d;
  const int nnz_w = static_cast<int>(p.w_row.size()), nnz_c = static_cast<int>(p.c_row.size());
  const int nnz_d = static_cast<int>(p.d_row.size());
  if (n_x != static_cast<int>(layout_.z_index.size()) || n_c != Riccati::NumY(N)) return false;
  for (int z : layout_.z_index)
    if (z < 0 || z >= Riccati::NumZ(N)) return false;
  const auto z_of = [&](int j) { return layout_.z_index[j]; };
  for (int e = 0; e < nnz_w; ++e)
    if (p.w_row[e] < 0 || p.w_row[e] >= n_x || p.w_col[e] < 0 || p.w_col[e] >= n_x) return false;
  // Hessian: every entry inside one stage block.
  w_dst_.assign(nnz_w, Dest{});
  for (int e = 0; e < nnz_w; ++e) {
    const int zi = z_of(p.w_row[e]), zj = z_of(p.w_col[e]);
    if (Stage(zi) != Stage(zj)) return false;
    const int k = Stage(zi), li = Local(zi), lj = Local(zj);
    const int ld = k < N ? kZ : kX;
    w_dst_[e] = Dest{k < N ? kH : kHN, k, li + ld * lj, li != lj ? lj + ld * li : -1};
  }
  // Equality rows: a row block b is the rows whose highest state node is b; its entries
  // lie on x_b (F, or C0 for b = 0), x_{b-1} (G) and w_{b-1} (L).
  std::vector<int> row_block(n_c, -1);
  for (int e = 0; e < nnz_c; ++e) {
    if (p.c_row[e] < 0 || p.c_row[e] >= n_c || p.c_col[e] < 0 || p.c_col[e] >= n_x) return false;
    const int z = z_of(p.c_col[e]);
    const int b = IsState(z) ? Stage(z) : Stage(z) + 1;
    row_block[p.c_row[e]] = std::max(row_block[p.c_row[e]], b);
  }
  std::vector<int> count(N + 1, 0);
  c_y_.assign(n_c, 0);
  for (int r = 0; r < n_c; ++r) {
    const int b = row_block[r];
    if (b < 0 || b > N || count[b] >= kX) return false;
    c_y_[r] = b * kX + count[b]++;
  }
  c_dst_.assign(nnz_c, Dest{});
  for (int e = 0; e < nnz_c; ++e) {
    const int r = p.c_row[e], b = row_block[r], lr = c_y_[r] - b * kX;
    const int z = z_of(p.c_col[e]), k = Stage(z), lc = Local(z);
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
  for (int e = 0; e < nnz_d; ++e) {
    if (p.d_row[e] < 0 || p.d_row[e] >= n_d || p.d_col[e] < 0 || p.d_col[e] >= n_x) return false;
    const int k = Stage(z_of(p.d_col[e]));
    int& s = d_stage_[p.d_row[e]];
    if (s >= 0 && s != k) return false;
    s = k;
  }
  for (int& s : d_stage_)
    if (s < 0) s = 0;  // an empty row
  structured_ = true;
  return true;
}

bool StageKktMap::Factor(const AugSystemPattern& p, const AugSystemValues& v, double delta_d) {
  const int N = layout_.N;
  for (auto& H : sys_.H) H.setZero();
  sys_.HN.setZero();
  sys_.C0.setZero();
  for (int k = 0; k < N; ++k) {
    sys_.G[k].setZero();
    sys_.F[k].setZero();
    sys_.L[k].setZero();
  }
  for (std::size_t e = 0; e < w_dst_.size(); ++e) {
    double* ptr = Ptr(w_dst_[e]);
    const double val = v.w_factor * v.w[e];
    ptr[w_dst_[e].off] += val;
    if (w_dst_[e].off2 >= 0) ptr[w_dst_[e].off2] += val;
  }
  for (int j = 0; j < p.n_x; ++j) {
    const int z = layout_.z_index[j], k = Stage(z), l = Local(z);
    if (k < N)
      sys_.H[k](l, l) += v.dx[j];
    else
      sys_.HN(l, l) += v.dx[j];
  }
  for (std::size_t e = 0; e < c_dst_.size(); ++e) Ptr(c_dst_[e])[c_dst_[e].off] += v.c[e];
  drow_.assign(static_cast<std::size_t>(p.n_d) * kZ, 0.0);
  gamma_.resize(p.n_d);
  for (std::size_t e = 0; e < p.d_row.size(); ++e)
    drow_[static_cast<std::size_t>(p.d_row[e]) * kZ + Local(layout_.z_index[p.d_col[e]])] += v.d[e];
  for (int r = 0; r < p.n_d; ++r) {
    gamma_[r] = 1.0 / (1.0 / v.ds[r] + delta_d);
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

void StageKktMap::Solve(const AugSystemPattern& p, const AugSystemValues& v, const double* rx,
                        const double* rs, const double* rc, const double* rd, double* sx, double* ss,
                        double* sc, double* sd) {
  const int N = layout_.N;
  r_.assign(Riccati::NumZ(N), 0.0);
  b_.assign(Riccati::NumY(N), 0.0);
  z_.resize(Riccati::NumZ(N));
  y_.resize(Riccati::NumY(N));
  for (int j = 0; j < p.n_x; ++j) r_[layout_.z_index[j]] = rx[j];
  for (int r = 0; r < p.n_d; ++r) {
    const double t = gamma_[r] * (rd[r] + rs[r] / v.ds[r]);
    const int base = d_stage_[r] * kZ, len = d_stage_[r] < N ? kZ : kX;
    for (int l = 0; l < len; ++l) r_[base + l] += drow_[static_cast<std::size_t>(r) * kZ + l] * t;
  }
  for (int i = 0; i < p.n_c; ++i) b_[c_y_[i]] = rc[i];
  riccati_.Solve(r_.data(), b_.data(), z_.data(), y_.data());
  for (int j = 0; j < p.n_x; ++j) sx[j] = z_[layout_.z_index[j]];
  for (int i = 0; i < p.n_c; ++i) sc[i] = y_[c_y_[i]];
  for (int r = 0; r < p.n_d; ++r) {
    const int base = d_stage_[r] * kZ, len = d_stage_[r] < N ? kZ : kX;
    double dz = 0;
    for (int l = 0; l < len; ++l) dz += drow_[static_cast<std::size_t>(r) * kZ + l] * z_[base + l];
    sd[r] = gamma_[r] * (dz - rd[r] - rs[r] / v.ds[r]);
    ss[r] = (rs[r] + sd[r]) / v.ds[r];
  }
}

// ------------------------------------------------------------------------------------------
// AugSystemLdlt
// ------------------------------------------------------------------------------------------

bool AugSystemLdlt::Factor(const AugSystemPattern& p, const AugSystemValues& v, const std::vector<double>& dc,
                           const std::vector<double>& dd) {
  const int n_x = p.n_x, n_c = p.n_c, n_d = p.n_d;
  const int ox = 0, os = n_x, oc = n_x + n_d, od = n_x + n_d + n_c;
  const int dim = od + n_d;
  const std::size_t nnz_w = p.w_row.size(), nnz_c = p.c_row.size(), nnz_d = p.d_row.size();
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(nnz_w + nnz_c + nnz_d + 2 * dim);
  for (std::size_t e = 0; e < nnz_w; ++e)
    t.emplace_back(ox + std::max(p.w_row[e], p.w_col[e]), ox + std::min(p.w_row[e], p.w_col[e]),
                   v.w_factor * v.w[e]);
  for (int j = 0; j < n_x; ++j) t.emplace_back(ox + j, ox + j, v.dx[j]);
  for (int r = 0; r < n_d; ++r) t.emplace_back(os + r, os + r, v.ds[r]);
  for (std::size_t e = 0; e < nnz_c; ++e) t.emplace_back(oc + p.c_row[e], ox + p.c_col[e], v.c[e]);
  for (int r = 0; r < n_c; ++r) t.emplace_back(oc + r, oc + r, dc[r]);
  for (std::size_t e = 0; e < nnz_d; ++e) t.emplace_back(od + p.d_row[e], ox + p.d_col[e], v.d[e]);
  for (int r = 0; r < n_d; ++r) {
    t.emplace_back(od + r, os + r, -1.0);
    t.emplace_back(od + r, od + r, dd[r]);
  }
  Eigen::SparseMatrix<double> K(dim, dim);
  K.setFromTriplets(t.begin(), t.end());
  if (!analysed_) {
    ldlt_.analyzePattern(K);
    analysed_ = true;
  }
  ldlt_.factorize(K);
  if (ldlt_.info() != Eigen::Success) return false;
  const Eigen::VectorXd& D = ldlt_.vectorD();
  int neg = 0;
  for (Eigen::Index i = 0; i < D.size(); ++i) {
    if (!std::isfinite(D[i]) || std::abs(D[i]) < 1e-300) return false;
    neg += D[i] < 0;
  }
  neg_ = neg;
  return true;
}

void AugSystemLdlt::Solve(const AugSystemPattern& p, const double* rx, const double* rs, const double* rc,
                          const double* rd, double* sx, double* ss, double* sc, double* sd) const {
  const int n_x = p.n_x, n_c = p.n_c, n_d = p.n_d;
  const int os = n_x, oc = n_x + n_d, od = n_x + n_d + n_c;
  Eigen::VectorXd rhs(od + n_d);
  for (int j = 0; j < n_x; ++j) rhs[j] = rx[j];
  for (int r = 0; r < n_d; ++r) rhs[os + r] = rs[r];
  for (int i = 0; i < n_c; ++i) rhs[oc + i] = rc[i];
  for (int r = 0; r < n_d; ++r) rhs[od + r] = rd[r];
  const Eigen::VectorXd sol = ldlt_.solve(rhs);
  for (int j = 0; j < n_x; ++j) sx[j] = sol[j];
  for (int r = 0; r < n_d; ++r) ss[r] = sol[os + r];
  for (int i = 0; i < n_c; ++i) sc[i] = sol[oc + i];
  for (int r = 0; r < n_d; ++r) sd[r] = sol[od + r];
}

}  // namespace teleopsim::teleop

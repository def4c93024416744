#include "teleop/stage_qp_ipm.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace teleopsim::teleop {

namespace {

template <class V>
double InfNorm(const V& v) {
  return v.size() == 0 ? 0.0 : v.cwiseAbs().maxCoeff();
}

}  // namespace

template <int NX, int NW, int NG>
void StageQpIpm<NX, NW, NG>::Qp::Resize(int n) {
  N = n;
  H.assign(n, MatZ::Zero());
  q.assign(n, VecZ::Zero());
  HN.setZero();
  qN.setZero();
  x0.setZero();
  A.assign(n, MatX::Identity());
  B.assign(n, MatXW::Zero());
  c.assign(n, VecX::Zero());
  lb.assign(n, VecZ::Constant(-kNoBound));
  ub.assign(n, VecZ::Constant(kNoBound));
  lbN = VecX::Constant(-kNoBound);
  ubN = VecX::Constant(kNoBound);
  D.assign(n, MatG::Zero());
  d.assign(n, VecG::Constant(kNoBound));
}

template <int NX, int NW, int NG>
void StageQpIpm<NX, NW, NG>::Multipliers::Resize(int n) {
  lb.assign(n, VecZ::Zero());
  ub.assign(n, VecZ::Zero());
  lbN.setZero();
  ubN.setZero();
  g.assign(n, VecG::Zero());
}

template <int NX, int NW, int NG>
void StageQpIpm<NX, NW, NG>::Residuals(const Qp& qp, const Solution& s) {
  const int N = qp.N;
  for (int k = 0; k < N; ++k) {
    const VecZ& z = s.z[k];
    const Ineq& in = in_[k];
    VecZ r = qp.H[k].lazyProduct(z) + qp.q[k];
    r -= in.ml.cwiseProduct(in.ll);
    r += in.mu.cwiseProduct(in.lu);
    r += qp.D[k].transpose().lazyProduct(in.mg.cwiseProduct(in.lg));
    r.template head<NX>() += s.y[k] - qp.A[k].transpose().lazyProduct(s.y[k + 1]);
    r.template tail<NW>() -= qp.B[k].transpose().lazyProduct(s.y[k + 1]);
    rd_[k] = r;
    ri_l_[k] = in.ml.cwiseProduct(z - qp.lb[k] - in.tl);
    ri_u_[k] = in.mu.cwiseProduct(qp.ub[k] - z - in.tu);
    ri_g_[k] = in.mg.cwiseProduct(qp.d[k] - qp.D[k].lazyProduct(z) - in.tg);
    const VecX xn = k + 1 < N ? VecX(s.z[k + 1].template head<NX>()) : s.xN;
    re_[k + 1] = xn - qp.A[k].lazyProduct(z.template head<NX>()) -
                 qp.B[k].lazyProduct(z.template tail<NW>()) - qp.c[k];
  }
  const VecX x0 = N > 0 ? VecX(s.z[0].template head<NX>()) : s.xN;
  re_[0] = x0 - qp.x0;
  const auto mlN = inN_.ml.template head<NX>(), muN = inN_.mu.template head<NX>();
  rdN_ = qp.HN.lazyProduct(s.xN) + qp.qN + s.y[N] - mlN.cwiseProduct(inN_.ll.template head<NX>()) +
         muN.cwiseProduct(inN_.lu.template head<NX>());
  ri_lN_ = mlN.cwiseProduct(s.xN - qp.lbN - inN_.tl.template head<NX>());
  ri_uN_ = muN.cwiseProduct(qp.ubN - s.xN - inN_.tu.template head<NX>());
}

template <int NX, int NW, int NG>
bool StageQpIpm<NX, NW, NG>::Factorize(const Qp& qp, bool same_dynamics) {
  const int N = qp.N;
  for (int k = 0; k < N; ++k) {
    const Ineq& in = in_[k];
    Inv& iv = inv_[k];  // masked 1 / t, shared with the two back-substitutions
    iv.il = in.ml.cwiseQuotient(in.tl);
    iv.iu = in.mu.cwiseQuotient(in.tu);
    iv.ig = in.mg.cwiseQuotient(in.tg);
    // Into the Riccati system directly (a named copy in between cost two rep-movs copies of
    // the 13 x 13 block per stage, a third of this function).
    MatZ& H = sys_.H[k];
    H = qp.H[k];
    H.diagonal() += in.ll.cwiseProduct(iv.il) + in.lu.cwiseProduct(iv.iu);
    // D' diag(l_g / t_g) D over the columns where D has nonzeros (d_cols_: the ellipse's
    // dependencies and slacks); the other entries of the product are exact zeros.
    const VecG wg = in.lg.cwiseProduct(iv.ig);
    const MatG& D = qp.D[k];
    const DCols& dc = d_cols_[k];
    for (int b = 0; b < dc.n; ++b) {
      const int j = dc.col[b];
      VecG wdj;
      for (int g = 0; g < NG; ++g) wdj[g] = wg[g] * D(g, j);
      for (int a = 0; a < dc.n; ++a) {
        const int i = dc.col[a];
        double v = 0.0;
        for (int g = 0; g < NG; ++g) v += D(g, i) * wdj[g];
        H(i, j) += v;
      }
    }
  }
  MatX& HN = sys_.HN;
  HN = qp.HN;
  invN_.il = inN_.ml.cwiseQuotient(inN_.tl);
  invN_.iu = inN_.mu.cwiseQuotient(inN_.tu);
  invN_.ig.setZero();
  HN.diagonal() += (inN_.ll.cwiseProduct(invN_.il) + inN_.lu.cwiseProduct(invN_.iu)).template head<NX>();
  return riccati_.Factorize(sys_, same_dynamics);
}

template <int NX, int NW, int NG>
void StageQpIpm<NX, NW, NG>::AffineRhs() {
  for (std::size_t k = 0; k < in_.size(); ++k) {
    rc_[k].tl = in_[k].tl.cwiseProduct(in_[k].ll);
    rc_[k].tu = in_[k].tu.cwiseProduct(in_[k].lu);
    rc_[k].tg = in_[k].tg.cwiseProduct(in_[k].lg);
  }
  rcN_.tl = inN_.tl.cwiseProduct(inN_.ll);
  rcN_.tu = inN_.tu.cwiseProduct(inN_.lu);
}

template <int NX, int NW, int NG>
void StageQpIpm<NX, NW, NG>::SolveStep(const Qp& qp, const std::vector<Ineq>& rc, const Ineq& rcN, Step* st) {
  const int N = qp.N;
  for (int k = 0; k < N; ++k) {
    const Ineq& in = in_[k];
    const Ineq& c = rc[k];
    VecZ r = -rd_[k];
    const Inv& iv = inv_[k];
    r -= iv.il.cwiseProduct(c.tl + in.ll.cwiseProduct(ri_l_[k]));
    r += iv.iu.cwiseProduct(c.tu + in.lu.cwiseProduct(ri_u_[k]));
    r += qp.D[k].transpose().lazyProduct(VecG(iv.ig.cwiseProduct(c.tg + in.lg.cwiseProduct(ri_g_[k]))));
    Eigen::Map<VecZ>{&rhs_r_[k * kNz]} = r;
  }
  {
    const auto ml = inN_.ml.template head<NX>(), mu = inN_.mu.template head<NX>();
    VecX r = -rdN_;
    r -= ml.cwiseProduct(rcN.tl.template head<NX>() + inN_.ll.template head<NX>().cwiseProduct(ri_lN_))
             .cwiseQuotient(inN_.tl.template head<NX>());
    r += mu.cwiseProduct(rcN.tu.template head<NX>() + inN_.lu.template head<NX>().cwiseProduct(ri_uN_))
             .cwiseQuotient(inN_.tu.template head<NX>());
    Eigen::Map<VecX>{&rhs_r_[N * kNz]} = r;
  }
  for (int k = 0; k <= N; ++k) Eigen::Map<VecX>{&rhs_b_[k * NX]} = -re_[k];
  riccati_.Solve(rhs_r_.data(), rhs_b_.data(), sol_z_.data(), sol_y_.data());
  for (int k = 0; k < N; ++k) {
    const Ineq& in = in_[k];
    const Ineq& c = rc[k];
    Ineq& d = st->d[k];
    const VecZ dz = Eigen::Map<const VecZ>(&sol_z_[k * kNz]);
    st->dz[k] = dz;
    d.tl = in.ml.cwiseProduct(dz + ri_l_[k]);
    d.tu = in.mu.cwiseProduct(-dz + ri_u_[k]);
    d.tg = in.mg.cwiseProduct(ri_g_[k] - qp.D[k].lazyProduct(dz));
    const Inv& iv = inv_[k];
    d.ll = -iv.il.cwiseProduct(c.tl + in.ll.cwiseProduct(d.tl));
    d.lu = -iv.iu.cwiseProduct(c.tu + in.lu.cwiseProduct(d.tu));
    d.lg = -iv.ig.cwiseProduct(c.tg + in.lg.cwiseProduct(d.tg));
  }
  st->dzN = Eigen::Map<const VecX>(&sol_z_[N * kNz]);
  for (int k = 0; k <= N; ++k) st->dy[k] = Eigen::Map<const VecX>(&sol_y_[k * NX]);
  VecZ dzN = VecZ::Zero();
  dzN.template head<NX>() = st->dzN;
  VecZ ri_lN = VecZ::Zero(), ri_uN = VecZ::Zero();
  ri_lN.template head<NX>() = ri_lN_;
  ri_uN.template head<NX>() = ri_uN_;
  Ineq& d = st->dN;
  d.tl = inN_.ml.cwiseProduct(dzN + ri_lN);
  d.tu = inN_.mu.cwiseProduct(-dzN + ri_uN);
  d.ll = -invN_.il.cwiseProduct(rcN.tl + inN_.ll.cwiseProduct(d.tl));
  d.lu = -invN_.iu.cwiseProduct(rcN.tu + inN_.lu.cwiseProduct(d.tu));
  d.tg.setZero();
  d.lg.setZero();
}

template <int NX, int NW, int NG>
double StageQpIpm<NX, NW, NG>::MaxStep(const Step& st) const {
  double alpha = std::numeric_limits<double>::max();  // the largest step keeping t, l >= 0
  const auto limit = [&alpha](const auto& v, const auto& dv, const auto& mask) {
    for (int i = 0; i < v.size(); ++i)
      if (mask[i] != 0.0 && dv[i] < 0.0) alpha = std::min(alpha, -v[i] / dv[i]);
  };
  const auto ineq = [&](const Ineq& in, const Ineq& d) {
    limit(in.tl, d.tl, in.ml);
    limit(in.ll, d.ll, in.ml);
    limit(in.tu, d.tu, in.mu);
    limit(in.lu, d.lu, in.mu);
    limit(in.tg, d.tg, in.mg);
    limit(in.lg, d.lg, in.mg);
  };
  for (std::size_t k = 0; k < in_.size(); ++k) ineq(in_[k], st.d[k]);
  ineq(inN_, st.dN);
  return alpha;
}

template <int NX, int NW, int NG>
bool StageQpIpm<NX, NW, NG>::SolvePredictedActiveSet(const Qp& qp, const Multipliers& warm, const Options& o,
                                                     Solution* s) {
  const int N = qp.N;
  // The prediction: l_i > t_i at z = 0 (t = the distance to the bound there).
  fixed_.assign(static_cast<std::size_t>(N) * NW, 0);
  const auto predicted = [](double lower, double upper, double l_lo, double l_up, signed char* f) {
    const bool lo = lower > -kNoBound && l_lo > -lower;  // z >= lower: t = 0 - lower
    const bool up = upper < kNoBound && l_up > upper;    // z <= upper: t = upper - 0
    if (lo && up) return false;
    *f = lo ? -1 : up ? 1 : 0;
    return true;
  };
  for (int k = 0; k < N; ++k) {
    for (int i = 0; i < kNz; ++i) {
      signed char f = 0;
      if (!predicted(qp.lb[k][i], qp.ub[k][i], warm.lb[k][i], warm.ub[k][i], &f)) return false;
      if (f == 0) continue;
      if (i < NX) return false;  // a state bound: not an input to fix
      fixed_[k * NW + (i - NX)] = f;
    }
    for (int a = 0; a < NG; ++a)
      if (qp.d[k][a] < kNoBound && warm.g[k][a] > qp.d[k][a]) return false;
  }
  for (int i = 0; i < NX; ++i) {
    signed char f = 0;
    if (!predicted(qp.lbN[i], qp.ubN[i], warm.lbN[i], warm.ubN[i], &f) || f != 0) return false;
  }
  // Primal-dual active-set iterations on the inputs' bounds from that prediction: solve
  // with the set fixed; then fix every free input bound the solution crosses and free every
  // fixed one whose multiplier is negative; stop when nothing changes (the QP's solution).
  Multipliers& lam = s->lam;
  lam.Resize(N);                      // the fixed bounds' entries are written per trial, zeroed when freed
  applied_.assign(fixed_.size(), 2);  // the set sys_ and the right-hand sides hold (2: none yet)
  for (int trial = 0;; ++trial) {
    if (trial >= o.active_set_max_trials) return false;
    // The equality-constrained QP with the set fixed: r = -q, b = (x0, c), a fixed w_kj = v
    // moved to the right-hand side (r -= H_k e_j v, b_{k+1} += B_k e_j v). Only the stages
    // whose set changed since the last trial are rebuilt.
    for (int k = 0; k < N; ++k) {
      if (std::equal(&fixed_[k * NW], &fixed_[k * NW] + NW, &applied_[k * NW])) continue;
      std::copy(&fixed_[k * NW], &fixed_[k * NW] + NW, &applied_[k * NW]);
      MatZ& H = sys_.H[k];
      H = qp.H[k];
      VecZ r = -qp.q[k];
      VecX b = qp.c[k];
      sys_.L[k] = -qp.B[k];
      for (int j = 0; j < NW; ++j) {
        const signed char f = fixed_[k * NW + j];
        if (f == 0) continue;
        const double v = f < 0 ? qp.lb[k][NX + j] : qp.ub[k][NX + j];
        r -= qp.H[k].col(NX + j) * v;
        b += qp.B[k].col(j) * v;
      }
      for (int j = 0; j < NW; ++j) {
        const signed char f = fixed_[k * NW + j];
        if (f == 0) continue;
        H.row(NX + j).setZero();
        H.col(NX + j).setZero();
        H(NX + j, NX + j) = 1.0;
        r[NX + j] = f < 0 ? qp.lb[k][NX + j] : qp.ub[k][NX + j];
        sys_.L[k].col(j).setZero();
      }
      Eigen::Map<VecZ>{&rhs_r_[k * kNz]} = r;
      Eigen::Map<VecX>{&rhs_b_[(k + 1) * NX]} = b;
    }
    sys_.HN = qp.HN;
    Eigen::Map<VecX>{&rhs_r_[N * kNz]} = -qp.qN;
    Eigen::Map<VecX>{&rhs_b_[0]} = qp.x0;
    if (!riccati_.Factorize(sys_, /*same_dynamics=*/false)) return false;
    riccati_.Solve(rhs_r_.data(), rhs_b_.data(), sol_z_.data(), sol_y_.data());
    // A state bound or a general inequality crossed ends the trials; input bounds update the
    // set; the fixed bounds' multipliers are read off their stationarity rows.
    bool changed = false;
    for (int k = 0; k < N; ++k) {
      const VecZ z = Eigen::Map<const VecZ>(&sol_z_[k * kNz]);
      if (!z.allFinite()) return false;
      for (int i = 0; i < kNz; ++i) {
        if (i >= NX && fixed_[k * NW + (i - NX)] != 0) continue;
        const bool below = qp.lb[k][i] > -kNoBound && z[i] < qp.lb[k][i];
        const bool above = qp.ub[k][i] < kNoBound && z[i] > qp.ub[k][i];
        if (!below && !above) continue;
        if (i < NX) return false;  // a state bound
        fixed_[k * NW + (i - NX)] = below ? -1 : 1;
        changed = true;
      }
      const VecG g = qp.D[k].lazyProduct(z);
      for (int a = 0; a < NG; ++a)
        if (qp.d[k][a] < kNoBound && g[a] > qp.d[k][a]) return false;
      const VecX y1 = Eigen::Map<const VecX>(&sol_y_[(k + 1) * NX]);
      for (int j = 0; j < NW; ++j) {
        signed char& f = fixed_[k * NW + j];
        if (f == 0) continue;
        // Stationarity row NX + j of the full QP: (H z + q)_j - (B' y_{k+1})_j = l_lb - l_ub.
        const double row = qp.H[k].row(NX + j).dot(z) + qp.q[k][NX + j] - qp.B[k].col(j).dot(y1);
        const double l = f < 0 ? row : -row;
        if (!std::isfinite(l)) return false;
        if (l < 0.0) {
          (f < 0 ? lam.lb[k][NX + j] : lam.ub[k][NX + j]) = 0.0;
          f = 0;
          changed = true;
          continue;
        }
        (f < 0 ? lam.lb[k][NX + j] : lam.ub[k][NX + j]) = l;
      }
    }
    const VecX xN = Eigen::Map<const VecX>(&sol_z_[N * kNz]);
    if (!xN.allFinite()) return false;
    for (int i = 0; i < NX; ++i)
      if ((qp.lbN[i] > -kNoBound && xN[i] < qp.lbN[i]) || (qp.ubN[i] < kNoBound && xN[i] > qp.ubN[i]))
        return false;
    if (!changed) break;
  }
  for (int k = 0; k < N; ++k) s->z[k] = Eigen::Map<const VecZ>(&sol_z_[k * kNz]);
  s->xN = Eigen::Map<const VecX>(&sol_z_[N * kNz]);
  for (int k = 0; k <= N; ++k) s->y[k] = Eigen::Map<const VecX>(&sol_y_[k * NX]);
  s->iterations = 0;
  s->mu = 0;
  s->active_set = true;
  s->status = Status::kConverged;
  return true;
}

template <int NX, int NW, int NG>
typename StageQpIpm<NX, NW, NG>::Status StageQpIpm<NX, NW, NG>::Solve(const Qp& qp, const Multipliers* warm,
                                                                      const Options& o, Solution* s) {
  const int N = qp.N;
  if (static_cast<int>(sys_.H.size()) != N) sys_.Resize(N);
  rhs_r_.resize(Riccati::NumZ(N));  // fully written before every back-solve
  sol_z_.resize(Riccati::NumZ(N));
  rhs_b_.resize(Riccati::NumY(N));
  sol_y_.resize(Riccati::NumY(N));
  for (int k = 0; k < N; ++k) sys_.G[k] = -qp.A[k];  // the same through every factorisation
  s->z.resize(N);
  s->y.resize(N + 1);
  s->iterations = 0;
  s->mu = 0;
  s->active_set = false;
  const bool is_warm = warm != nullptr && static_cast<int>(warm->lb.size()) == N &&
                       static_cast<int>(warm->ub.size()) == N && static_cast<int>(warm->g.size()) == N;
  if (is_warm && o.warm_active_set && SolvePredictedActiveSet(qp, *warm, o, s)) return Status::kConverged;

  // The interior point, from z = 0, y = 0.
  in_.resize(N);
  inv_.resize(N);
  rc_.resize(N);
  rd_.resize(N);
  ri_l_.resize(N);
  ri_u_.resize(N);
  ri_g_.resize(N);
  re_.resize(N + 1);
  for (Step* st : {&aff_, &cor_}) {
    st->dz.resize(N);
    st->dy.resize(N + 1);
    st->d.resize(N);
  }
  d_cols_.resize(N);
  for (int k = 0; k < N; ++k) {
    sys_.L[k] = -qp.B[k];
    DCols& dc = d_cols_[k];
    dc.n = 0;
    for (int j = 0; j < kNz; ++j)
      if ((qp.D[k].col(j).array() != 0.0).any()) dc.col[dc.n++] = j;
  }
  s->z.assign(N, VecZ::Zero());
  s->xN.setZero();
  s->y.assign(N + 1, VecX::Zero());

  // Initial slacks and multipliers (z = 0: t = b).
  const double t_min = is_warm ? o.warm_min_slack : 1.0;
  const auto init = [&](double b, bool present, double l_warm, double* t, double* l, double* mask) {
    *mask = present ? 1.0 : 0.0;
    if (!present) {
      *t = 1.0;
      *l = 0.0;
      return;
    }
    *t = std::max(b, t_min);
    *l = is_warm ? std::max(l_warm, o.warm_min_complementarity / *t) : 1.0;
  };
  m_ = 0;
  for (int k = 0; k < N; ++k) {
    Ineq& in = in_[k];
    for (int i = 0; i < kNz; ++i) {
      const bool pl = qp.lb[k][i] > -kNoBound, pu = qp.ub[k][i] < kNoBound;
      init(-qp.lb[k][i], pl, is_warm ? warm->lb[k][i] : 0.0, &in.tl[i], &in.ll[i], &in.ml[i]);
      init(qp.ub[k][i], pu, is_warm ? warm->ub[k][i] : 0.0, &in.tu[i], &in.lu[i], &in.mu[i]);
      m_ += pl + pu;
    }
    for (int i = 0; i < NG; ++i) {
      const bool pg = qp.d[k][i] < kNoBound;
      init(qp.d[k][i], pg, is_warm ? warm->g[k][i] : 0.0, &in.tg[i], &in.lg[i], &in.mg[i]);
      m_ += pg;
    }
  }
  {
    Ineq& in = inN_;
    in.tl.setOnes();
    in.tu.setOnes();
    in.ll.setZero();
    in.lu.setZero();
    in.ml.setZero();
    in.mu.setZero();
    in.tg.setOnes();
    in.lg.setZero();
    in.mg.setZero();
    for (int i = 0; i < NX; ++i) {
      const bool pl = qp.lbN[i] > -kNoBound, pu = qp.ubN[i] < kNoBound;
      init(-qp.lbN[i], pl, is_warm ? warm->lbN[i] : 0.0, &in.tl[i], &in.ll[i], &in.ml[i]);
      init(qp.ubN[i], pu, is_warm ? warm->ubN[i] : 0.0, &in.tu[i], &in.lu[i], &in.mu[i]);
      m_ += pl + pu;
    }
  }
  const auto complementarity = [&]() {
    double sum = 0;
    for (const Ineq& in : in_)
      sum += in.ml.dot(in.tl.cwiseProduct(in.ll)) + in.mu.dot(in.tu.cwiseProduct(in.lu)) +
             in.mg.dot(in.tg.cwiseProduct(in.lg));
    sum += inN_.ml.dot(inN_.tl.cwiseProduct(inN_.ll)) + inN_.mu.dot(inN_.tu.cwiseProduct(inN_.lu));
    return m_ > 0 ? sum / m_ : 0.0;
  };
  // The largest single product t_i l_i (the stopping test: an average could hide one
  // inequality far from complementary).
  const auto max_complementarity = [&]() {
    double mx = 0;
    const auto upd = [&mx](const auto& t, const auto& l, const auto& m) {
      mx = std::max(mx, m.cwiseProduct(t).cwiseProduct(l).maxCoeff());
    };
    for (const Ineq& in : in_) {
      upd(in.tl, in.ll, in.ml);
      upd(in.tu, in.lu, in.mu);
      upd(in.tg, in.lg, in.mg);
    }
    upd(inN_.tl, inN_.ll, inN_.ml);
    upd(inN_.tu, inN_.lu, inN_.mu);
    return mx;
  };
  const auto export_multipliers = [&]() {
    s->lam.Resize(N);
    for (int k = 0; k < N; ++k) {
      s->lam.lb[k] = in_[k].ll;
      s->lam.ub[k] = in_[k].lu;
      s->lam.g[k] = in_[k].lg;
    }
    s->lam.lbN = inN_.ll.template head<NX>();
    s->lam.ubN = inN_.lu.template head<NX>();
  };
  const auto finish = [&](Status st) {
    export_multipliers();
    s->mu = complementarity();
    s->status = st;
    return st;
  };

  // The KKT conditions are linear but for t l: a Newton step of length alpha (primal and dual
  // alike) scales r_d, r_e and r_i by exactly (1 - alpha), so they are recomputed only at
  // the start (and after the cold start's heuristic changes t and l).
  bool residuals_current = false;
  for (int it = 0;; ++it) {
    if (!residuals_current) Residuals(qp, *s);
    residuals_current = false;
    double stat = InfNorm(rdN_), feas = std::max({InfNorm(ri_lN_), InfNorm(ri_uN_), InfNorm(re_[0])});
    for (int k = 0; k < N; ++k) {
      stat = std::max(stat, InfNorm(rd_[k]));
      feas = std::max({feas, InfNorm(ri_l_[k]), InfNorm(ri_u_[k]), InfNorm(ri_g_[k]), InfNorm(re_[k + 1])});
    }
    const double mu = complementarity();
    if (!std::isfinite(stat) || !std::isfinite(feas) || !std::isfinite(mu)) return finish(Status::kNonFinite);
    if (stat <= o.tol_stationarity && feas <= o.tol_feasibility &&
        max_complementarity() <= o.tol_complementarity)
      return finish(Status::kConverged);
    if (it >= o.max_iter) return finish(Status::kIterationLimit);
    if (!Factorize(qp, it > 0)) return finish(Status::kFactorizationFailed);
    if (it == 0 && !is_warm && m_ > 0) {
      // Cold start (after Mehrotra's starting-point heuristic, as in Gertz and Wright's OOQP):
      // the affine step from t = l = 1 predicts where the slacks and multipliers go; start
      // from its magnitudes, at least 1, and re-factorise.
      AffineRhs();
      SolveStep(qp, rc_, rcN_, &aff_);
      const auto push = [](auto& v, const auto& dv, const auto& m) {
        for (int i = 0; i < v.size(); ++i)
          if (m[i] != 0.0) v[i] = std::max(1.0, std::abs(v[i] + dv[i]));
      };
      const auto push_all = [&](Ineq& in, const Ineq& d) {
        push(in.tl, d.tl, in.ml);
        push(in.ll, d.ll, in.ml);
        push(in.tu, d.tu, in.mu);
        push(in.lu, d.lu, in.mu);
        push(in.tg, d.tg, in.mg);
        push(in.lg, d.lg, in.mg);
      };
      for (int k = 0; k < N; ++k) push_all(in_[k], aff_.d[k]);
      push_all(inN_, aff_.dN);
      Residuals(qp, *s);
      if (!Factorize(qp, true)) return finish(Status::kFactorizationFailed);
    }
    // Predictor (affine scaling): r_c = t l.
    AffineRhs();
    SolveStep(qp, rc_, rcN_, &aff_);
    const double a_aff = std::min(1.0, MaxStep(aff_));
    double mu_aff = 0;
    if (m_ > 0) {
      double sum = 0;
      const auto acc = [&](const auto& t, const auto& dt, const auto& l, const auto& dl, const auto& m) {
        sum += m.dot((t + a_aff * dt).cwiseProduct(l + a_aff * dl));
      };
      for (int k = 0; k < N; ++k) {
        const Ineq& in = in_[k];
        const Ineq& d = aff_.d[k];
        acc(in.tl, d.tl, in.ll, d.ll, in.ml);
        acc(in.tu, d.tu, in.lu, d.lu, in.mu);
        acc(in.tg, d.tg, in.lg, d.lg, in.mg);
      }
      acc(inN_.tl, aff_.dN.tl, inN_.ll, aff_.dN.ll, inN_.ml);
      acc(inN_.tu, aff_.dN.tu, inN_.lu, aff_.dN.lu, inN_.mu);
      mu_aff = sum / m_;
    }
    const double sigma = mu > 0 ? std::pow(std::clamp(mu_aff / mu, 0.0, 1.0), 3) : 0.0;
    const double target = sigma * mu;
    // Corrector: r_c = t l + dt_aff dl_aff - sigma mu.
    for (int k = 0; k < N; ++k) {
      const Ineq& d = aff_.d[k];
      rc_[k].tl += d.tl.cwiseProduct(d.ll) - VecZ::Constant(target);
      rc_[k].tu += d.tu.cwiseProduct(d.lu) - VecZ::Constant(target);
      rc_[k].tg += d.tg.cwiseProduct(d.lg) - VecG::Constant(target);
    }
    rcN_.tl += aff_.dN.tl.cwiseProduct(aff_.dN.ll) - VecZ::Constant(target);
    rcN_.tu += aff_.dN.tu.cwiseProduct(aff_.dN.lu) - VecZ::Constant(target);
    SolveStep(qp, rc_, rcN_, &cor_);
    // Fraction to the boundary max(tau_min, 1 - mu) (as Ipopt), at most tau_max: close to 1
    // near the solution, so the last steps are almost full and the linear residuals vanish
    // with them (2.0 instead of 2.6 warm iterations); the cap keeps the slacks from
    // collapsing onto the bounds, where l / t overflows the Riccati blocks' pivot test.
    const double floor = is_warm ? o.fraction_to_boundary : o.cold_fraction_to_boundary;
    const double tau = std::max(floor, std::min(1.0 - mu, o.max_fraction_to_boundary));
    const double alpha = std::min(1.0, tau * MaxStep(cor_));
    if (!std::isfinite(alpha)) return finish(Status::kNonFinite);
    for (int k = 0; k < N; ++k) {
      s->z[k] += alpha * cor_.dz[k];
      Ineq& in = in_[k];
      const Ineq& d = cor_.d[k];
      in.tl += alpha * d.tl;
      in.tu += alpha * d.tu;
      in.tg += alpha * d.tg;
      in.ll += alpha * d.ll;
      in.lu += alpha * d.lu;
      in.lg += alpha * d.lg;
    }
    s->xN += alpha * cor_.dzN;
    for (int k = 0; k <= N; ++k) s->y[k] += alpha * cor_.dy[k];
    inN_.tl += alpha * cor_.dN.tl;
    inN_.tu += alpha * cor_.dN.tu;
    inN_.ll += alpha * cor_.dN.ll;
    inN_.lu += alpha * cor_.dN.lu;
    s->iterations = it + 1;
    const double keep = 1.0 - alpha;
    for (int k = 0; k < N; ++k) {
      rd_[k] *= keep;
      ri_l_[k] *= keep;
      ri_u_[k] *= keep;
      ri_g_[k] *= keep;
    }
    for (VecX& r : re_) r *= keep;
    rdN_ *= keep;
    ri_lN_ *= keep;
    ri_uN_ *= keep;
    residuals_current = true;
  }
}

template class StageQpIpm<9, 4, 2>;

}  // namespace teleopsim::teleop

#include "teleop/nmpc_rti.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>

namespace teleopsim::teleop {

namespace {

using L = NmpcLayout;
constexpr int kNx = L::kNx, kNu = L::kNu, kNz = L::kNz;
constexpr int kStage = L::kStageStates + L::kStageInputs;  // 13

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Stage component c of stage k (c < kNx: state; then u, then the two slacks) in the NLP.
int NlpIndex(const NmpcLayout& ly, int k, int c) {
  if (c < kNx) return ly.X(k, c);
  if (c < kNx + kNu) return ly.U(k, c - kNx);
  return ly.S(k, c - kNx - kNu);
}

}  // namespace

NmpcRtiSolver::NmpcRtiSolver(const NmpcOcp* ocp) : ocp_(ocp) {
  opts_.warm_active_set = ocp_->config().rti_active_set;
  const NmpcLayout& ly = ocp_->layout();
  qp_.Resize(ly.N);
  xl_.resize(ly.n());
  xu_.resize(ly.n());
  gl_.resize(ly.m());
  gu_.resize(ly.m());
  grad_.resize(ly.n());
  g_.resize(ly.m());
  step_.resize(ly.n());
}

void NmpcRtiSolver::BuildQp(const double* w, const double* ellipse_multipliers, Ipm::Qp* qp) const {
  using vehicle::kPosX;
  using vehicle::kPosY;
  using vehicle::kSpeed;
  using vehicle::kYaw;
  const NmpcLayout& ly = ocp_->layout();
  const NmpcConfig& c = ocp_->config();
  const int N = ly.N;
  // Resize zeroes H, B and D; below only their structural entries are written (the same
  // set at every call: three diagonal entries and the ellipse's 5 x 5 dependency block of
  // H, B's two input columns, D's dependency and slack columns), so the rest stays zero
  // without clearing the blocks at every update.
  if (qp->N != N) qp->Resize(N);
  std::vector<double>&xl = xl_, &xu = xu_, &grad = grad_;
  ocp_->Bounds(xl.data(), xu.data(), gl_.data(), gu_.data());
  ocp_->Gradient(w, grad.data());
  const auto bound = [&](double b, double v, double none) { return std::abs(b) >= 1e19 ? none : b - v; };
  const double mu2 = ocp_->problem().mu_cons * ocp_->problem().mu_cons;
  for (int k = 0; k < N; ++k) {
    double next[kNx], jac[kNx * kNz], util[L::kAxles], ej[L::kAxles * 5], vj[4 * 5];
    ocp_->IntervalJacobian(&w[ly.Z(k, 0)], next, jac, util, ej, vj);
    Ipm::MatX& A = qp->A[k];
    auto& B = qp->B[k];
    for (int i = 0; i < kNx; ++i) {
      for (int j = 0; j < kNx; ++j) A(i, j) = jac[i * kNz + j];
      for (int j = 0; j < kNu; ++j) B(i, j) = jac[i * kNz + kNx + j];
      qp->c[k][i] = next[i] - w[ly.X(k + 1, i)];
    }
    Ipm::MatZ& H = qp->H[k];
    for (const int i : NmpcOcp::kEllipseDeps)
      for (const int j : NmpcOcp::kEllipseDeps) H(i, j) = 0.0;
    H(L::kZSteerRate, L::kZSteerRate) = 2.0 * c.r_steer_rate;
    H(L::kZAccel, L::kZAccel) = 2.0 * c.r_accel;
    H(kSpeed, kSpeed) = 2.0 * c.q_speed;
    for (int s = 0; s < kStage; ++s) {
      const int idx = NlpIndex(ly, k, s);
      qp->q[k][s] = grad[idx];
      qp->lb[k][s] = bound(xl[idx], w[idx], -Ipm::kNoBound);
      qp->ub[k][s] = bound(xu[idx], w[idx], Ipm::kNoBound);
    }
    // Generalised Gauss-Newton curvature of the ellipse rows, 2 lambda_A J_v' J_v (PSD,
    // lambda_A >= 0 from the last QP): without it, full Gauss-Newton steps cycle or diverge
    // where the ellipse binds (as Ipopt did with pure Gauss-Newton, docs/nmpc.md).
    if (ellipse_multipliers != nullptr)
      for (int a = 0; a < L::kAxles; ++a) {
        const double lam = std::max(0.0, ellipse_multipliers[ly.RowEllipse(k, a)]);
        if (lam == 0.0) continue;
        for (int q = 2 * a; q < 2 * a + 2; ++q)
          for (int i = 0; i < 5; ++i)
            for (int j = 0; j < 5; ++j)
              H(NmpcOcp::kEllipseDeps[i], NmpcOcp::kEllipseDeps[j]) +=
                  2.0 * lam * vj[q * 5 + i] * vj[q * 5 + j];
      }
    Ipm::MatG& D = qp->D[k];
    for (int a = 0; a < L::kAxles; ++a) {
      for (int d = 0; d < 5; ++d) D(a, NmpcOcp::kEllipseDeps[d]) = ej[a * 5 + d];
      D(a, kNx + kNu + a) = -1.0;
      qp->d[k][a] = mu2 - (util[a] - w[ly.S(k, a)]);
    }
  }
  for (int i = 0; i < kNx; ++i) {
    const int idx = ly.X(N, i);
    qp->qN[i] = grad[idx];
    qp->lbN[i] = bound(xl[idx], w[idx], -Ipm::kNoBound);
    qp->ubN[i] = bound(xu[idx], w[idx], Ipm::kNoBound);
    qp->x0[i] = ocp_->problem().x0[i] / L::kScale[i] - w[ly.X(0, i)];
  }
  double r1, r2, J1[3], J2[3];
  ocp_->TerminalResiduals(w, &r1, &r2, J1, J2);
  const int t[3] = {kPosX, kPosY, kYaw};
  const double tw = 2.0 * c.TerminalCostScale();
  qp->HN.setZero();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      qp->HN(t[i], t[j]) = tw * (c.p_lateral * J1[i] * J1[j] + c.p_heading * J2[i] * J2[j]);
}

void NmpcRtiSolver::ScatterStep(const Ipm::Solution& sol, double* step) const {
  const NmpcLayout& ly = ocp_->layout();
  for (int k = 0; k < ly.N; ++k)
    for (int s = 0; s < kStage; ++s) step[NlpIndex(ly, k, s)] = sol.z[k][s];
  for (int i = 0; i < kNx; ++i) step[ly.X(ly.N, i)] = sol.xN[i];
}

void NmpcRtiSolver::GatherMultipliers(const NmpcWarmStart& p, Ipm::Multipliers* m) const {
  const NmpcLayout& ly = ocp_->layout();
  m->Resize(ly.N);
  for (int k = 0; k < ly.N; ++k) {
    for (int s = 0; s < kStage; ++s) {
      const int idx = NlpIndex(ly, k, s);
      m->lb[k][s] = p.z_L[idx];
      m->ub[k][s] = p.z_U[idx];
    }
    for (int a = 0; a < L::kAxles; ++a) m->g[k][a] = p.lambda[ly.RowEllipse(k, a)];
  }
  for (int i = 0; i < kNx; ++i) {
    m->lbN[i] = p.z_L[ly.X(ly.N, i)];
    m->ubN[i] = p.z_U[ly.X(ly.N, i)];
  }
}

void NmpcRtiSolver::ScatterMultipliers(const Ipm::Solution& sol, NmpcWarmStart* p) const {
  const NmpcLayout& ly = ocp_->layout();
  for (int k = 0; k < ly.N; ++k) {
    for (int s = 0; s < kStage; ++s) {
      const int idx = NlpIndex(ly, k, s);
      p->z_L[idx] = sol.lam.lb[k][s];
      p->z_U[idx] = sol.lam.ub[k][s];
    }
    for (int a = 0; a < L::kAxles; ++a) p->lambda[ly.RowEllipse(k, a)] = sol.lam.g[k][a];
  }
  for (int i = 0; i < kNx; ++i) {
    p->z_L[ly.X(ly.N, i)] = sol.lam.lbN[i];
    p->z_U[ly.X(ly.N, i)] = sol.lam.ubN[i];
  }
  for (int k = 0; k <= ly.N; ++k)
    for (int i = 0; i < kNx; ++i) p->lambda[ly.RowNode(k, i)] = sol.y[k][i];
}

double NmpcRtiSolver::MaxViolation(const double* w) const {
  const NmpcLayout& ly = ocp_->layout();
  ocp_->Constraints(w, g_.data());
  ocp_->Bounds(xl_.data(), xu_.data(), gl_.data(), gu_.data());
  double viol = 0;
  for (int r = 0; r < ly.m(); ++r) viol = std::max({viol, g_[r] - gu_[r], gl_[r] - g_[r]});
  for (int i = 0; i < ly.n(); ++i) viol = std::max({viol, w[i] - xu_[i], xl_[i] - w[i]});
  return viol;
}

double NmpcRtiSolver::Merit(const double* w, double nu) const {
  const NmpcLayout& ly = ocp_->layout();
  ocp_->Constraints(w, g_.data());
  ocp_->Bounds(xl_.data(), xu_.data(), gl_.data(), gu_.data());
  double viol = 0;
  for (int r = 0; r < ly.m(); ++r) viol += std::max(0.0, g_[r] - gu_[r]) + std::max(0.0, gl_[r] - g_[r]);
  return ocp_->Objective(w) + nu * viol;
}

double NmpcRtiSolver::MeritStep(const double* w, const double* d) {
  const NmpcLayout& ly = ocp_->layout();
  // Penalty above the QP's multipliers (equality and ellipse rows), so that the SQP step
  // (Gauss-Newton Hessian: PSD) is a descent direction of the L1 merit.
  double ymax = 0;
  for (const auto& y : sol_.y) ymax = std::max(ymax, y.cwiseAbs().maxCoeff());
  for (const auto& l : sol_.lam.g) ymax = std::max(ymax, l.cwiseAbs().maxCoeff());
  merit_nu_ = std::max(merit_nu_, 1.5 * ymax + 1.0);
  const double phi0 = Merit(w, merit_nu_);
  double viol0 = 0;
  for (int r = 0; r < ly.m(); ++r) viol0 += std::max(0.0, g_[r] - gu_[r]) + std::max(0.0, gl_[r] - g_[r]);
  ocp_->Gradient(w, grad_.data());
  double slope = -merit_nu_ * viol0;
  for (int i = 0; i < ly.n(); ++i) slope += grad_[i] * d[i];
  if (!(slope < 0)) return 1.0;  // not a descent direction of the merit: take the full step
  trial_.resize(ly.n());
  double alpha = 1.0;
  for (int t = 0; t < 5; ++t, alpha *= 0.5) {  // 1, 1/2, ..., 1/16, then 1/32 accepted
    for (int i = 0; i < ly.n(); ++i) trial_[i] = w[i] + alpha * d[i];
    if (Merit(trial_.data(), merit_nu_) <= phi0 + 1e-4 * alpha * slope) return alpha;
  }
  return alpha;
}

NmpcRtiRun NmpcRtiSolver::Solve(NmpcWarmStart* point, bool warm, int max_steps) {
  merit_nu_ = 0;
  NmpcRtiRun run;
  const NmpcLayout& ly = ocp_->layout();
  const double tol = ocp_->config().rti_step_tol;
  try {
    if (!point->Fits(ly)) {
      run.reason = "starting point of the wrong size";
      return run;
    }
    // Multipliers for the QP's warm start: the point's on a warm update and on every SQP
    // step after the first; a cold start's first QP starts from the IPM's cold point.
    bool have_multipliers = warm;
    double prev_norm = 0;
    for (int it = 0; it < max_steps; ++it) {
      const auto t0 = std::chrono::steady_clock::now();
      BuildQp(point->primal.data(), have_multipliers ? point->lambda.data() : nullptr, &qp_);
      if (have_multipliers) GatherMultipliers(*point, &warm_);
      run.linearize_ms += MsSince(t0);
      const auto t1 = std::chrono::steady_clock::now();
      Ipm::Status st = ipm_.Solve(qp_, have_multipliers ? &warm_ : nullptr, opts_, &sol_);
      run.qp_iterations += sol_.iterations;
      if (st == Ipm::Status::kIterationLimit && have_multipliers) {
        // A warm start that jams (seen once in ~60 000 city updates: 50 iterations at a
        // stuck complementarity) gets one cold retry, whose step rule is the cautious one.
        st = ipm_.Solve(qp_, nullptr, opts_, &sol_);
        run.qp_iterations += sol_.iterations;
        ++run.qp_cold_retries;
      }
      run.qp_ms += MsSince(t1);
      run.qp_active_set += sol_.active_set ? 1 : 0;
      if (st != Ipm::Status::kConverged) {
        run.status = SolveStatus::kNumericalFailure;
        run.reason = st == Ipm::Status::kIterationLimit        ? "qp: interior-point iteration limit"
                     : st == Ipm::Status::kFactorizationFailed ? "qp: Riccati factorisation failed"
                                                               : "qp: non-finite values";
        return run;
      }
      ScatterStep(sol_, step_.data());
      double norm = 0;
      for (int i = 0; i < ly.n(); ++i) norm = std::max(norm, std::abs(step_[i]));
      // Warm updates take the full step (the real-time iteration); a cold solve's SQP
      // iterations are damped by the L1 merit line search, but only once they stop
      // contracting (||d|| > ||d_prev|| / 2): near a solution the full steps converge and a
      // merit test could reject them (Maratos effect).
      const bool damp = !warm && it > 0 && std::isfinite(norm) && norm > 0.5 * prev_norm;
      const double alpha = damp ? MeritStep(point->primal.data(), step_.data()) : 1.0;
      prev_norm = norm;
      for (int i = 0; i < ly.n(); ++i) point->primal[i] += alpha * step_[i];
      ScatterMultipliers(sol_, point);
      have_multipliers = true;
      run.sqp_iterations = it + 1;
      run.step_norm = norm;
      if (!std::isfinite(norm)) {
        run.status = SolveStatus::kNumericalFailure;
        run.reason = "non-finite step";
        return run;
      }
      if (norm <= tol) {
        run.status = SolveStatus::kConverged;
        run.reason = "rti: step below rti_step_tol";
        return run;
      }
    }
    if (warm) {
      run.status = SolveStatus::kAcceptable;
      run.reason = "rti: real-time iterate";
    } else if (run.step_norm <= ocp_->config().rti_acceptable_step_tol &&
               MaxViolation(point->primal.data()) <= ocp_->config().rti_acceptable_violation) {
      // Gauss-Newton SQP without the dynamics' curvature can circle the optimum at the 1e-4
      // level where a bound and the ellipse meet (a restart from standstill at the steer
      // limit in Adlershof: objective constant to 1e-5, defects 1e-9, steps 2e-5..6e-4 for
      // 120 steps); that point is a plan as good as Ipopt's acceptable level.
      run.status = SolveStatus::kAcceptable;
      run.reason = "rti: cold SQP at the acceptable step tolerance";
    } else {
      run.status = SolveStatus::kIterationLimit;
      run.reason = "rti: cold SQP iteration limit";
    }
  } catch (const std::exception& e) {
    run.status = SolveStatus::kNumericalFailure;
    run.reason = std::string("exception: ") + e.what();
  }
  return run;
}

}  // namespace teleopsim::teleop

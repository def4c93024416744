#include "teleop/nmpc.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "teleop/nmpc_hessian.h"
#include "teleop/nmpc_ipopt.h"
#include "teleop/nmpc_ocp.h"
#include "teleop/nmpc_rti.h"

namespace teleopsim::teleop {

namespace {

double ThreadCpuMs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Nmpc::Nmpc(const vehicle::SingleTrackParams& params, const NmpcConfig& config)
    : params_(params), config_(config) {
  params_.Validate();
  config_.Validate();
  ocp_ = std::make_unique<NmpcOcp>(params_, config_);
  if (config_.solver == NmpcSolver::kRti) {
    rti_ = std::make_unique<NmpcRtiSolver>(ocp_.get());
  } else {
    hessian_ = std::make_unique<NmpcLagrangianHessian>(ocp_.get());
    solver_ = std::make_unique<NmpcIpoptSolver>(ocp_.get(), hessian_.get());
  }
  start_ = NmpcWarmStart::Zeros(ocp_->layout());
}

Nmpc::~Nmpc() = default;

const KktSolverStats& Nmpc::kkt_stats() const {
  static const KktSolverStats kNone;
  return solver_ ? solver_->kkt_stats() : kNone;
}
// The RTI's Newton systems all go to the Riccati recursion (inside its QP solver).
bool Nmpc::uses_riccati_kkt() const { return solver_ ? solver_->uses_riccati_kkt() : true; }

NmpcResult Nmpc::Solve(const NmpcProblem& problem) {
  using vehicle::kAccel;
  using vehicle::kSteerRate;
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = ThreadCpuMs();
  NmpcResult r;
  const NmpcLayout& L = ocp_->layout();
  // The stored plan ages by one interval per call whatever happens below. It is shifted
  // with the previous problem still in ocp_ (its mu_cons re-simulates the last node).
  bool warm = false;
  // A plan that has aged by half the horizon without a new solution is a poor start.
  if (shifts_since_solution_ >= L.N / 2) have_plan_ = false;
  if (have_plan_ && config_.warm_start) {
    plan_.Shift(*ocp_);
    ++shifts_since_solution_;
    warm = true;
  }
  const auto finish = [&](SolveStatus st, std::string why) {
    r.status = st;
    r.reason = std::move(why);
    r.wall_ms = MsSince(t0);
    r.cpu_ms = ThreadCpuMs() - cpu0;
    return r;
  };
  bool finite = std::isfinite(problem.v_ref_mps) && std::isfinite(problem.mu_cons) &&
                std::isfinite(problem.target_V.x) && std::isfinite(problem.target_V.y) &&
                std::isfinite(problem.target_V.yaw);
  for (double v : problem.x0) finite = finite && std::isfinite(v);
  if (!finite) return finish(SolveStatus::kNumericalFailure, "non-finite problem data");
  if (problem.mu_cons <= 0.0) return finish(SolveStatus::kInfeasible, "mu_cons <= 0");
  if (problem.target_V.x < config_.min_target_ahead_m)
    return finish(SolveStatus::kInfeasible, "target not ahead of the vehicle");

  try {
    ocp_->SetProblem(problem);
    if (warm) {
      start_ = plan_;
    } else {
      ocp_->Rollout(0.0, 0.0, 0.0, start_.primal.data());
    }
    // The deadline applies to warm-started solves; a cold solve is the initialisation (first
    // call, or after N/2 intervals without a solution) and may take several times longer.
    const auto deadline = warm ? t0 + std::chrono::microseconds(static_cast<long>(config_.deadline_ms * 1000))
                               : std::chrono::steady_clock::time_point::max();
    if (rti_) {
      const NmpcRtiRun run =
          rti_->Solve(&start_, warm, warm ? config_.rti_warm_iterations : config_.rti_cold_max_iterations);
      r.iterations = run.sqp_iterations;
      r.qp_iterations = run.qp_iterations;
      r.qp_active_set = run.qp_active_set;
      r.eval_ms = run.linearize_ms;
      r.linear_solver_ms = run.qp_ms;
      r.status = run.status;
      r.reason = run.reason;
    } else {
      const NmpcIpoptRun run = solver_->Solve(start_, warm, deadline);
      r.linear_solver_ms = run.linear_solver_ms;
      r.iterations = run.iterations;
      r.eval_ms = run.eval_ms;
      r.status = run.status;
      r.reason = "ipopt status " + std::to_string(run.ipopt_status);
    }
  } catch (const std::exception& e) {
    r.status = SolveStatus::kNumericalFailure;
    r.reason = std::string("exception: ") + e.what();
  } catch (...) {
    r.status = SolveStatus::kNumericalFailure;
    r.reason = "unknown exception";
  }
  // The final iterate: Ipopt's solution, or the RTI's point (updated in place).
  NmpcWarmStart* point = nullptr;
  if (rti_) {
    point = &start_;
  } else if (NmpcIpoptSolution* sol = solver_->solution()) {
    point = &sol->point;
  }
  if (point != nullptr && static_cast<int>(point->primal.size()) == L.n()) {
    const std::vector<double>& w = point->primal;
    bool ok = true;
    for (double v : w) ok = ok && std::isfinite(v);
    if (!ok && IsUsable(r.status)) {
      r.status = SolveStatus::kNumericalFailure;
      r.reason = "non-finite solution";
    }
    r.states.resize(L.N + 1);
    r.inputs.resize(L.N);
    for (int k = 0; k <= L.N; ++k)
      for (int j = 0; j < NmpcLayout::kNx; ++j) r.states[k][j] = w[L.X(k, j)] * NmpcLayout::kScale[j];
    for (int k = 0; k < L.N; ++k) {
      for (int j = 0; j < NmpcLayout::kNu; ++j) r.inputs[k][j] = w[L.U(k, j)];
      r.max_ellipse_slack =
          std::max({r.max_ellipse_slack, w[L.S(k, NmpcLayout::kFront)], w[L.S(k, NmpcLayout::kRear)]});
    }
    r.steer_rate_radps = r.inputs[0][kSteerRate];
    r.accel_mps2 = r.inputs[0][kAccel];
    r.cost = rti_ ? ocp_->Objective(w.data()) : solver_->solution()->objective;
  }
  if (IsUsable(r.status)) {
    // This solution is the next warm start (a failed solve keeps the shifted plan instead).
    if (point != nullptr) std::swap(plan_, *point);
    have_plan_ = true;
    shifts_since_solution_ = 0;
  }
  r.wall_ms = MsSince(t0);
  r.cpu_ms = ThreadCpuMs() - cpu0;
  return r;
}

}  // namespace teleopsim::teleop

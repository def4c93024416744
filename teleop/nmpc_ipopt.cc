#include "teleop/nmpc_ipopt.h"

#include <algorithm>
#include <cmath>
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpIpoptData.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>
#include <coin/IpTNLPAdapter.hpp>
#include <coin/IpTimingStatistics.hpp>
#include <sstream>
#include <string>

#include "common/errors.h"
#include "teleop/stage_kkt_ipopt.h"

namespace teleopsim::teleop {

namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

bool AllFinite(const double* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

SolveStatus ToSolveStatus(Ipopt::ApplicationReturnStatus st) {
  switch (st) {
    case Ipopt::Solve_Succeeded:
      return SolveStatus::kConverged;
    case Ipopt::Solved_To_Acceptable_Level:
      return SolveStatus::kAcceptable;
    case Ipopt::Maximum_Iterations_Exceeded:
      return SolveStatus::kIterationLimit;
    case Ipopt::User_Requested_Stop:
    case Ipopt::Maximum_CpuTime_Exceeded:
      return SolveStatus::kTimeLimit;
    case Ipopt::Infeasible_Problem_Detected:
    case Ipopt::Restoration_Failed:
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return SolveStatus::kInfeasible;
    default:
      return SolveStatus::kNumericalFailure;
  }
}

// The TNLP adapter: Ipopt's callbacks on NmpcOcp and NmpcLagrangianHessian, the starting
// point, the final iterate, the evaluation clock and the deadline.
class NmpcTnlp : public Ipopt::TNLP {
 public:
  using Index = Ipopt::Index;
  using Number = Ipopt::Number;

  NmpcTnlp(const NmpcOcp* ocp, const NmpcLagrangianHessian* hessian)
      : ocp_(*ocp), hess_(*hessian), c_(ocp->config()) {}

  // Per solve: the starting point (must outlive the solve) and the deadline.
  void Prepare(const NmpcWarmStart* start, std::chrono::steady_clock::time_point deadline) {
    start_ = start;
    deadline_ = deadline;
    iterations_ = 0;
    eval_ms_ = 0;
    have_solution_ = false;
  }
  const NmpcConfig& config() const { return c_; }
  int iterations() const { return iterations_; }
  double eval_ms() const { return eval_ms_; }
  NmpcIpoptSolution* solution() { return have_solution_ ? &solution_ : nullptr; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = ocp_.layout().n();
    m = ocp_.layout().m();
    nnz_jac_g = static_cast<Index>(ocp_.jacobian_rows().size());
    nnz_h_lag = c_.hessian != NmpcHessian::kLimitedMemory ? hess_.num_entries() : 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    ocp_.Bounds(x_l, x_u, g_l, g_u);
    return true;
  }
  bool get_starting_point(Index, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index,
                          bool init_lambda, Number* lambda) override {
    if (init_x) std::copy(start_->primal.begin(), start_->primal.end(), x);
    if (init_z) {
      std::copy(start_->z_L.begin(), start_->z_L.end(), z_L);
      std::copy(start_->z_U.begin(), start_->z_U.end(), z_U);
    }
    if (init_lambda) std::copy(start_->lambda.begin(), start_->lambda.end(), lambda);
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& obj_value) override {
    const auto t0 = std::chrono::steady_clock::now();
    obj_value = ocp_.Objective(x);
    eval_ms_ += MsSince(t0);
    return std::isfinite(obj_value);
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    const auto t0 = std::chrono::steady_clock::now();
    ocp_.Gradient(x, grad_f);
    eval_ms_ += MsSince(t0);
    return AllFinite(grad_f, n);
  }
  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    const auto t0 = std::chrono::steady_clock::now();
    ocp_.Constraints(x, g);
    eval_ms_ += MsSince(t0);
    return AllFinite(g, m);
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index nele_jac, Index* iRow, Index* jCol,
                  Number* values) override {
    if (values == nullptr) {
      std::copy(ocp_.jacobian_rows().begin(), ocp_.jacobian_rows().end(), iRow);
      std::copy(ocp_.jacobian_cols().begin(), ocp_.jacobian_cols().end(), jCol);
      return true;
    }
    const auto t0 = std::chrono::steady_clock::now();
    ocp_.JacobianValues(x, values);
    eval_ms_ += MsSince(t0);
    return AllFinite(values, nele_jac);
  }
  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool,
              Index nele_hess, Index* iRow, Index* jCol, Number* values) override {
    if (c_.hessian == NmpcHessian::kLimitedMemory) return false;
    if (values == nullptr) {
      std::copy(hess_.rows().begin(), hess_.rows().end(), iRow);
      std::copy(hess_.cols().begin(), hess_.cols().end(), jCol);
      return true;
    }
    const auto t0 = std::chrono::steady_clock::now();
    hess_.Values(x, obj_factor, lambda, values);
    eval_ms_ += MsSince(t0);
    return AllFinite(values, nele_hess);
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L, const Number* z_U,
                         Index m, const Number*, const Number* lambda, Number obj_value,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    NmpcWarmStart& p = solution_.point;
    p.primal.assign(x, x + n);
    p.z_L.assign(z_L, z_L + n);
    p.z_U.assign(z_U, z_U + n);
    p.lambda.assign(lambda, lambda + m);
    solution_.objective = obj_value;
    have_solution_ = true;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number, Number, Number,
                             Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    // Wall-clock deadline: max_cpu_time accumulates across ReOptimizeTNLP in Ipopt 3.11.9
    // and there is no max_wall_time (docs/nmpc.md, the Ipopt note).
    return !(c_.deadline_ms > 0 && std::chrono::steady_clock::now() > deadline_);
  }

 private:
  const NmpcOcp& ocp_;
  const NmpcLagrangianHessian& hess_;
  const NmpcConfig& c_;
  const NmpcWarmStart* start_ = nullptr;
  std::chrono::steady_clock::time_point deadline_;
  NmpcIpoptSolution solution_;
  bool have_solution_ = false;
  int iterations_ = 0;
  double eval_ms_ = 0;
};

}  // namespace

struct NmpcIpoptSolver::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<NmpcTnlp> nlp;
  bool initialized = false;  // OptimizeTNLP called once; afterwards ReOptimizeTNLP
  KktSolverStats kkt;
  std::unique_ptr<StageKktPlugin> riccati;  // null: Ipopt's own linear solver (MUMPS)
  Ipopt::SmartPtr<Ipopt::NLP> adapter;      // TNLPAdapter around nlp, for the plug-in
};

NmpcIpoptSolver::NmpcIpoptSolver(const NmpcOcp* ocp, const NmpcLagrangianHessian* hessian)
    : impl_(std::make_unique<Impl>()) {
  const NmpcConfig& config = ocp->config();
  impl_->nlp = new NmpcTnlp(ocp, hessian);
  impl_->app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *impl_->app->Options();
  o.SetIntegerValue("print_level", config.print_level);
  o.SetStringValue("sb", "yes");
  o.SetIntegerValue("max_iter", config.max_iter);
  o.SetNumericValue("tol", config.tol);
  o.SetStringValue("mu_strategy", "monotone");
  o.SetStringValue("hessian_approximation",
                   config.hessian == NmpcHessian::kLimitedMemory ? "limited-memory" : "exact");
  // Warm start: keep the shifted iterate and its multipliers as they are (tiny pushes).
  o.SetNumericValue("warm_start_bound_push", 1e-9);
  o.SetNumericValue("warm_start_bound_frac", 1e-9);
  o.SetNumericValue("warm_start_slack_bound_push", 1e-9);
  o.SetNumericValue("warm_start_slack_bound_frac", 1e-9);
  o.SetNumericValue("warm_start_mult_bound_push", 1e-9);
  // MUMPS settings measured faster in the Ipopt note's second probe.
  o.SetIntegerValue("mumps_scaling", 0);
  o.SetIntegerValue("mumps_pivot_order", 6);
  o.SetIntegerValue("mumps_mem_percent", 10);
  if (!config.ipopt_extra_options.empty()) {
    std::istringstream is(config.ipopt_extra_options);
    if (!o.ReadFromStream(*impl_->app->Jnlst(), is))
      throw InputError("nmpc", "ipopt_extra_options", "Ipopt rejected an option");
  }
  if (config.kkt == NmpcKkt::kRiccati && config.hessian != NmpcHessian::kLimitedMemory &&
      StageKktPlugin::Available()) {
    static_assert(NmpcLayout::kStageStates == StageKktMap::kX &&
                      NmpcLayout::kStageStates + NmpcLayout::kStageInputs == StageKktMap::kZ,
                  "StageRiccati<9, 4> is instantiated");
    // A linear_solver given in ipopt_extra_options (read above) wins; GetStringValue is true
    // only for a value that was set, not for Ipopt's default.
    std::string solver;
    if (!o.GetStringValue("linear_solver", solver, "")) {
      solver = "custom";
      o.SetStringValue("linear_solver", solver);
    }
    if (solver == "custom") {
      const NmpcLayout& L = ocp->layout();
      impl_->riccati = StageKktPlugin::Create(StageLayout{L.N, L.StageMajorIndex()}, &impl_->kkt);
    }
  }
  const Ipopt::ApplicationReturnStatus st = impl_->app->Initialize();
  TELEOPSIM_CHECK(st == Ipopt::Solve_Succeeded, "Ipopt initialisation failed");
}

NmpcIpoptSolver::~NmpcIpoptSolver() = default;

const KktSolverStats& NmpcIpoptSolver::kkt_stats() const { return impl_->kkt; }
bool NmpcIpoptSolver::uses_riccati_kkt() const { return impl_->riccati != nullptr; }
NmpcIpoptSolution* NmpcIpoptSolver::solution() { return impl_->nlp->solution(); }

NmpcIpoptRun NmpcIpoptSolver::Solve(const NmpcWarmStart& start, bool warm,
                                    std::chrono::steady_clock::time_point deadline) {
  Impl& s = *impl_;
  const NmpcConfig& config = s.nlp->config();
  Ipopt::OptionsList& o = *s.app->Options();
  o.SetStringValue("warm_start_init_point", warm ? "yes" : "no");
  o.SetNumericValue("mu_init", warm ? config.mu_init_warm : config.mu_init_cold);
  s.nlp->Prepare(&start, deadline);
  double lin_before = 0;
  if (s.initialized && Ipopt::IsValid(s.app->IpoptDataObject()))
    lin_before = s.app->IpoptDataObject()->TimingStats().PDSystemSolverTotal().TotalCpuTime();
  Ipopt::ApplicationReturnStatus st;
  if (s.riccati) {
    // What OptimizeTNLP does, with the plug-in's algorithm builder (linear_solver custom).
    if (!Ipopt::IsValid(s.adapter))
      s.adapter = new Ipopt::TNLPAdapter(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(s.nlp)),
                                         Ipopt::ConstPtr(s.app->Jnlst()));
    st = s.riccati->Optimize(*s.app, s.adapter);
  } else {
    const Ipopt::SmartPtr<Ipopt::TNLP> tnlp(Ipopt::GetRawPtr(s.nlp));
    st = s.initialized ? s.app->ReOptimizeTNLP(tnlp) : s.app->OptimizeTNLP(tnlp);
  }
  s.initialized = true;
  NmpcIpoptRun run;
  if (Ipopt::IsValid(s.app->IpoptDataObject())) {
    const double lin = s.app->IpoptDataObject()->TimingStats().PDSystemSolverTotal().TotalCpuTime();
    run.linear_solver_ms = 1e3 * (lin >= lin_before ? lin - lin_before : lin);
  }
  run.iterations = s.nlp->iterations();
  run.eval_ms = s.nlp->eval_ms();
  run.status = ToSolveStatus(st);
  run.ipopt_status = static_cast<int>(st);
  return run;
}

}  // namespace teleopsim::teleop

#pragma once
// NmpcIpoptSolver: solves the NMPC's NLP (teleop/nmpc_ocp.h, Hessian teleop/nmpc_hessian.h)
// with Ipopt 3.11 through its TNLP interface (docs/nmpc.md, "Ipopt options and why"). This
// header names no Ipopt type; nmpc_ipopt.cc is the only NMPC unit that includes Ipopt's TNLP
// headers.
//
// Inputs per solve: a starting point (NmpcWarmStart: primal, and with warm = true also the
//   duals), whether it is warm, a wall-clock deadline (config deadline_ms > 0 only).
// Outputs: NmpcIpoptRun (typed status, Ipopt's code, iterations, evaluation and KKT time) and
//   solution(): Ipopt's final iterate (primal and duals) and objective, if it reported one.
// State: one IpoptApplication and one TNLP (first solve OptimizeTNLP, later ReOptimizeTNLP),
//   and the Riccati KKT plug-in (teleop/stage_kkt_ipopt.h) when config.kkt is kRiccati and
//   the Ipopt version has it.
// Options: print_level, max_iter, tol from the config; mu_strategy monotone, mu_init warm /
//   cold, warm_start_init_point yes on warm solves with every warm_start_*_push/frac 1e-9;
//   MUMPS options of the Ipopt note's probe; then config.ipopt_extra_options.
#include <chrono>
#include <memory>

#include "teleop/nmpc_hessian.h"
#include "teleop/nmpc_ocp.h"
#include "teleop/nmpc_problem.h"
#include "teleop/nmpc_warm_start.h"
#include "teleop/stage_kkt_map.h"

namespace teleopsim::teleop {

struct NmpcIpoptRun {
  SolveStatus status = SolveStatus::kNumericalFailure;
  int ipopt_status = 0;  // Ipopt's ApplicationReturnStatus
  int iterations = 0;
  double eval_ms = 0;           // in our function and derivative evaluations
  double linear_solver_ms = 0;  // Ipopt's KKT factorisations and back-solves (CPU)
};

struct NmpcIpoptSolution {
  NmpcWarmStart point;  // final primal and duals
  double objective = 0;
};

class NmpcIpoptSolver {
 public:
  // ocp and hessian must outlive the solver; the problem is whatever ocp holds at Solve.
  // Throws InputError("nmpc", "ipopt_extra_options", ...) if Ipopt rejects an option.
  NmpcIpoptSolver(const NmpcOcp* ocp, const NmpcLagrangianHessian* hessian);
  ~NmpcIpoptSolver();
  NmpcIpoptSolver(const NmpcIpoptSolver&) = delete;
  NmpcIpoptSolver& operator=(const NmpcIpoptSolver&) = delete;

  // May throw what Ipopt throws (the caller turns it into a status).
  NmpcIpoptRun Solve(const NmpcWarmStart& start, bool warm, std::chrono::steady_clock::time_point deadline);
  // The last Solve's final iterate; nullptr if Ipopt did not report one. The caller may
  // take its vectors (swap): the next Solve overwrites them.
  NmpcIpoptSolution* solution();

  const KktSolverStats& kkt_stats() const;
  bool uses_riccati_kkt() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace teleopsim::teleop

#pragma once
// Nmpc: the on-vehicle NMPC of successive reference-pose tracking (paper Section II-C,
// Appendix weights), solved with Ipopt 3.11 through its C++ TNLP interface, or
// (NmpcConfig::solver = kRti) by the real-time iteration of teleop/nmpc_rti.h: one
// Gauss-Newton SQP step per update on the same shifted warm start.
//
// Inputs (one NmpcProblem per solve): x0 (9-state single-track state, pose already reset to
//   x = y = psi = 0), the target pose in the vehicle frame, V_ref and mu_cons.
// Outputs (NmpcResult): a typed status, iterations, wall time, the first interval's inputs
//   (steer rate, acceleration), the predicted states x_0..x_N and inputs u_0..u_{N-1}.
// State: the last usable plan (NmpcWarmStart: primal and duals) for the shifted warm start,
//   how many intervals it has aged, and the solver's own state (NmpcIpoptSolver or
//   NmpcRtiSolver).
// Update per Solve: shift the plan one interval (if warm starting), check the problem data,
//   solve from the shifted plan (warm) or from a zero-input rollout of x0 (cold), keep the
//   new solution as the plan if it is usable; after N/2 shifts without one, start cold.
//
// Optimal control problem (multiple shooting, h = T/N, T = 1 s, N = 50):
//   min  sum_{i<N} [ u_i' R u_i + Q (V_ref - V_i)^2 ] + r_N' P r_N + rho sum_i (s_F,i + s_R,i)
//   r_N = [ S(x_N) - y_N ,  atan(S'(x_N)) - psi_N ],  S = CubicSpline(x_ref, y_ref, psi_ref, beta0)
//   s.t. x_0 = x0 (equality constraints),  x_{i+1} = F(x_i, u_i) (RK4, eq. statesDot),
//        |delta_dot_i| <= 10 deg/s,  -4 mu_cons <= a_i <= 1 mu_cons,
//        |delta_i| <= 25 deg, V_i >= 0 (i >= 1; node 0 is fixed by x0),
//        ((zeta_A C_A alpha_A)^2 + Fx_A^2) / (m_A g)^2 - s_A,i <= mu_cons^2, s >= 0, A = F, R,
//        i = 0..N-1 (eq. constraints, squared so it is differentiable at zero force).
// The friction ellipse is softened with an exact L1 penalty (rho): the measured initial state
// of the real car can already be outside the model's ellipse (the plant's tyres differ from
// the model's, the road can be more slippery than mu_cons), and a hard constraint would then
// make every solve infeasible. For rho above the constraint multiplier the solution equals the
// hard-constrained one whenever that is feasible.
// Units (docs/nmpc.md, "Where the code is"): problem and config teleop/nmpc_problem.h,
// variable layout teleop/nmpc_layout.h, the OCP's functions teleop/nmpc_ocp.h, the Hessian
// teleop/nmpc_hessian.h, the warm start teleop/nmpc_warm_start.h, the Ipopt adapter
// teleop/nmpc_ipopt.h, problem records teleop/nmpc_io.h.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "teleop/nmpc_problem.h"
#include "teleop/nmpc_warm_start.h"
#include "teleop/stage_kkt_map.h"
#include "vehicle/single_track.h"

namespace teleopsim::teleop {

class NmpcOcp;
class NmpcLagrangianHessian;
class NmpcIpoptSolver;
class NmpcRtiSolver;

struct NmpcResult {
  SolveStatus status = SolveStatus::kNumericalFailure;
  std::string reason;           // Ipopt's return status or our check that failed
  int iterations = 0;           // Ipopt iterations, or the RTI's SQP steps
  int qp_iterations = 0;        // RTI: interior-point iterations of its QPs (0 with Ipopt)
  int qp_active_set = 0;        // RTI: QPs solved on their predicted active set, no IPM iteration
  double wall_ms = 0;           // whole Solve() call
  double cpu_ms = 0;            // its thread CPU time (what an idle core would take; robust to load)
  double eval_ms = 0;           // of which in our function/derivative evaluations
  double linear_solver_ms = 0;  // of which in Ipopt's KKT factorisation + back-solves (CPU); RTI: in its QPs
  double steer_rate_radps = 0;  // u_0
  double accel_mps2 = 0;
  double cost = 0;
  double max_ellipse_slack = 0;                                   // largest s (0 when the hard ellipse held)
  std::vector<std::array<double, vehicle::kSt9Size>> states;      // x_0..x_N (vehicle frame)
  std::vector<std::array<double, vehicle::kStInputSize>> inputs;  // u_0..u_{N-1}
};

class Nmpc {
 public:
  Nmpc(const vehicle::SingleTrackParams& params, const NmpcConfig& config);
  ~Nmpc();
  Nmpc(const Nmpc&) = delete;
  Nmpc& operator=(const Nmpc&) = delete;

  // Never throws: Ipopt exceptions, NaN data and degenerate targets become a status.
  // Not thread-safe, and no two Nmpc objects may solve at once in one process (MUMPS in
  // Ipopt 3.11.9 is not thread-safe; docs/nmpc.md).
  NmpcResult Solve(const NmpcProblem& problem);
  // Forget the previous solution: the next solve starts cold.
  void ResetWarmStart() { have_plan_ = false; }

  const NmpcConfig& config() const { return config_; }
  const vehicle::SingleTrackParams& params() const { return params_; }
  // What the KKT solver did over all solves so far (zero with MUMPS).
  const KktSolverStats& kkt_stats() const;
  // True if Ipopt's KKT systems go to the Riccati solver (config kRiccati and Ipopt 3.11.9);
  // always true with the RTI, whose QP's Newton systems are Riccati solves.
  bool uses_riccati_kkt() const;

 private:
  vehicle::SingleTrackParams params_;
  NmpcConfig config_;
  std::unique_ptr<NmpcOcp> ocp_;
  std::unique_ptr<NmpcLagrangianHessian> hessian_;
  std::unique_ptr<NmpcIpoptSolver> solver_;  // config solver kIpopt
  std::unique_ptr<NmpcRtiSolver> rti_;       // config solver kRti
  NmpcWarmStart start_;  // the point handed to Ipopt; a cold solve rewrites only its primal
  NmpcWarmStart plan_;   // the last usable solution, shifted once per Solve since
  bool have_plan_ = false;
  int shifts_since_solution_ = 0;  // intervals the plan has aged without a new solution
};

}  // namespace teleopsim::teleop

#pragma once
// NmpcRtiSolver: the real-time iteration (RTI) for the NMPC's NLP (teleop/nmpc_ocp.h): one
// Gauss-Newton SQP step per update from the shifted warm start, or SQP iterated to
// convergence (bounded) on a cold start; the QP of each step is solved by the
// stage-structured interior-point method StageQpIpm (teleop/stage_qp_ipm.h), whose Newton
// systems go to the Riccati recursion (teleop/stage_kkt.h). No Ipopt. docs/nmpc.md,
// "Real-time iteration solver".
//
// Inputs per Solve: the NLP point (NmpcWarmStart: primal w, and as the QP's warm start the
//   inequality multipliers z_L, z_U (bounds) and lambda (ellipse rows; the node rows hold
//   the QP's equality multipliers)), whether it is warm, the number of SQP steps allowed.
// Outputs: NmpcRtiRun (typed status, SQP and QP iterations, time in linearisation and in
//   the QP) and the new iterate, written back into the point (primal and multipliers).
// State: the QP and the IPM's work space (no state across Solve calls beyond allocation).
//
// Equations: the QP in the step d = (dx_k, du_k, ds_k) around w (scaled NLP variables,
//   teleop/nmpc_layout.h), stage z_k = (x_k; u_k, s_F,k, s_R,k):
//   min  sum_k 1/2 d_k' H_k d_k + g_k' d_k + 1/2 dx_N' H_N dx_N + g_N' dx_N
//        H_k = diag(2 r_dd, 2 r_a on u_k; 2 q on V_k)       (Gauss-Newton of the stage terms)
//              + sum_A 2 lambda_A J_vA' J_vA   (generalised Gauss-Newton of the ellipse rows,
//                v_A = (lat, lon)_A / (m_A g), lambda_A >= 0 the last QP's multiplier)
//        H_N = 2 c_N (p_lat J1 J1' + p_head J2 J2') on (x, y, psi)_N   (Gauss-Newton terminal)
//        g = grad f(w)  (rho on the slacks)
//   s.t. dx_0 = x0 - x_0
//        dx_{k+1} = A_k dx_k + B_k du_k + (F(x_k, u_k) - x_{k+1})    A, B: dF (AutoDiff)
//        lb - w <= d <= ub - w   (bounds of NmpcOcp::Bounds: steer rate, accel, slacks >= 0,
//                                 delta and V >= 0 at nodes 1..N)
//        e_A(z_k) + de_A dz_k - (s_A,k + ds_A,k) <= mu_cons^2   (the ellipse, linearised;
//                                 one general inequality per axle and stage)
//   then w <- w + alpha d, multipliers <- the QP's; alpha = 1 on warm updates (the
//   real-time iteration) and on cold SQP iterations while ||d|| <= ||d_prev|| / 2; else the
//   Armijo step (halving, at least 1/32) on the L1 merit f + nu (||c_eq||_1 +
//   sum max(0, g_ell - mu^2)), nu >= 1.5 max |QP multiplier| + 1.
// Status: a cold solve is kConverged when ||d||_inf <= rti_step_tol within
//   rti_cold_max_iterations steps; kAcceptable if its last step was below
//   rti_acceptable_step_tol at a point violating no constraint by more than
//   rti_acceptable_violation; else kIterationLimit. A warm update (rti_warm_iterations
//   steps) is kConverged if its last step met that tolerance, else kAcceptable (the RTI
//   iterate). A QP that fails (IPM iteration limit, Riccati failure, non-finite values) is
//   kNumericalFailure (the point keeps the previous steps' iterate; the caller
//   discards it); a warm QP at the IPM's iteration limit is first re-solved once cold.
#include <string>

#include "teleop/nmpc_ocp.h"
#include "teleop/nmpc_problem.h"
#include "teleop/nmpc_warm_start.h"
#include "teleop/stage_qp_ipm.h"

namespace teleopsim::teleop {

struct NmpcRtiRun {
  SolveStatus status = SolveStatus::kNumericalFailure;
  std::string reason;
  int sqp_iterations = 0;
  int qp_iterations = 0;    // IPM iterations, all SQP steps
  int qp_active_set = 0;    // QPs solved on their predicted active set (no IPM iteration)
  int qp_cold_retries = 0;  // warm QPs that hit the IPM's iteration limit and were re-solved cold
  double linearize_ms = 0;  // building the QPs (dynamics and ellipse Jacobians, gradient)
  double qp_ms = 0;         // in the IPM
  double step_norm = 0;     // ||d||_inf of the last step
};

class NmpcRtiSolver {
 public:
  using Ipm = StageQpIpm<NmpcLayout::kNx, NmpcLayout::kStageInputs, NmpcLayout::kAxles>;

  // ocp must outlive the solver; the problem is whatever ocp holds at Solve.
  explicit NmpcRtiSolver(const NmpcOcp* ocp);

  // max_steps SQP steps at most (see the header comment). Never throws (bad_alloc aside).
  NmpcRtiRun Solve(NmpcWarmStart* point, bool warm, int max_steps);

  // The QP at w (for tests): stage-major, as described above; ellipse_multipliers (the
  // NLP's constraint multipliers, m of them; null = none) give the ellipse curvature.
  // *qp: fresh (N = 0), or as a previous BuildQp of this solver's layout left it.
  void BuildQp(const double* w, const double* ellipse_multipliers, Ipm::Qp* qp) const;
  // The QP's solution as an NLP step (layout of w) and its multipliers into `point`.
  void ScatterStep(const Ipm::Solution& sol, double* step) const;

  // The QP solver's settings (tests tighten its tolerances).
  Ipm::Options& ipm_options() { return opts_; }

 private:
  // The largest violation of a constraint or bound at w (scaled NLP units).
  double MaxViolation(const double* w) const;
  // L1 merit f + nu (constraint violation) and the Armijo step length along d (cold SQP).
  double Merit(const double* w, double nu) const;
  double MeritStep(const double* w, const double* d);
  void GatherMultipliers(const NmpcWarmStart& point, Ipm::Multipliers* m) const;
  void ScatterMultipliers(const Ipm::Solution& sol, NmpcWarmStart* point) const;

  const NmpcOcp* ocp_;
  Ipm ipm_;
  Ipm::Options opts_;
  Ipm::Qp qp_;
  Ipm::Solution sol_;
  Ipm::Multipliers warm_;
  mutable std::vector<double> xl_, xu_, gl_, gu_, grad_, g_;  // BuildQp's and Merit's work space
  std::vector<double> trial_;
  double merit_nu_ = 0;
  std::vector<double> step_;
};

}  // namespace teleopsim::teleop

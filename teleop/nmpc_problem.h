#pragma once
// The NMPC's problem definition, shared by its model, problem and solver units: the
// configuration (NmpcConfig: horizon, bounds, Appendix weights, Hessian and KKT choices,
// Ipopt settings), one problem instance (NmpcProblem: x0, target pose, V_ref, mu_cons), the
// pose reset of paper Section II-C (ToVehicleFrame / ToWorldFrame) and the solve status.
// The optimal control problem itself: teleop/nmpc_ocp.h; the block that solves it:
// teleop/nmpc.h.
#include <array>
#include <string>

#include "common/choices.h"
#include "teleop/srpt_defaults.h"
#include "vehicle/single_track.h"

namespace teleopsim::teleop {

// A planar pose. _W / _V suffixes at call sites say the frame (world, vehicle).
struct Pose2 {
  double x = 0, y = 0, yaw = 0;
};

// Expresses target_W in the frame of the vehicle at vehicle_W (x forward, y left), the pose
// reset of paper Section II-C. Yaw is wrapped to (-pi, pi].
Pose2 ToVehicleFrame(const Pose2& vehicle_W, const Pose2& target_W);
// Inverse of ToVehicleFrame: a pose given in the vehicle frame, expressed in the world frame.
Pose2 ToWorldFrame(const Pose2& vehicle_W, const Pose2& pose_V);

enum class SolveStatus {
  kConverged,         // Ipopt Solve_Succeeded
  kAcceptable,        // Solved_To_Acceptable_Level
  kIterationLimit,    // Maximum_Iterations_Exceeded
  kTimeLimit,         // wall-clock deadline hit (intermediate_callback stop)
  kInfeasible,        // infeasible problem / restoration failed / target not ahead
  kNumericalFailure,  // anything else: NaN in data, evaluation error, Ipopt exception
};
const char* ToString(SolveStatus s);
// The solution can be applied (converged or acceptable).
inline bool IsUsable(SolveStatus s) { return s == SolveStatus::kConverged || s == SolveStatus::kAcceptable; }

enum class NmpcHessian {
  kGaussNewton,  // cost Gauss-Newton, zero constraint curvature
  // Gauss-Newton plus the curvature of the position rows' kinematics V cos(psi + beta),
  // V sin(psi + beta) (Euler-level, weighted by their multipliers) and the generalised
  // Gauss-Newton curvature of the friction-ellipse rows.
  kGaussNewtonKinematic,
  // Gauss-Newton cost + the exact Hessian of the continuous dynamics weighted by the
  // multipliers at Euler level (h * d2 f, second-order forward AutoDiff) + the ellipse's
  // generalised Gauss-Newton curvature. Default: the only mode that converged on targets
  // beyond the steer-rate limit (large terminal residual, docs/nmpc.md).
  kEulerExact,
  kLimitedMemory,  // Ipopt's L-BFGS (for comparison; fails often, see the Ipopt note)
};

// Who solves Ipopt's KKT (augmented) systems (docs/nmpc.md, "Structured KKT solver";
// names in common/choices.h): kRiccati, the stage-wise Riccati elimination
// (teleop/stage_kkt.h) plugged into Ipopt as its augmented-system solver (same Ipopt
// iterations, no MUMPS symbolic analysis per solve; only where the configure-time ABI probe
// passed, else MUMPS), or kMumps, Ipopt's own path: MUMPS on the whole sparse system.
using NmpcKkt = KktSolver;

// Who solves the NLP (names in common/choices.h): kIpopt (teleop/nmpc_ipopt.h) or kRti, the
// real-time iteration (teleop/nmpc_rti.h; docs/nmpc.md, "Real-time iteration solver").
using NmpcSolver = NmpcSolverKind;

struct NmpcConfig {
  NmpcSolver solver = NmpcSolver::kIpopt;
  int num_intervals = 50;              // N (paper)
  double horizon_s = 1.0;              // T (paper)
  int rk4_substeps = 1;                // RK4 steps per interval (h = T / N / substeps)
  double steer_rate_max_deg_s = 10.0;  // paper eq. (inputConstraints)
  double steer_max_deg = 25.0;         // paper eq. (constraints)
  double accel_max_per_mu = 1.0;       // a_max = mu_cons * 1 m/s^2
  double decel_max_per_mu = 4.0;       // a_min = -mu_cons * 4 m/s^2
  // Appendix weights: R = diag(1, 0.1), Q = 1, P = diag(50, 3).
  double r_steer_rate = 1.0, r_accel = 0.1, q_speed = 1.0;
  double p_lateral = 50.0, p_heading = 3.0;
  // Stage costs times the interval length h = T / N, as acados (the paper's solver) does by
  // default: it scales every stage cost by its time step and the terminal cost by 1
  // (AcadosOcpOptions.cost_scaling, default [time_steps, 1]; the paper does not give its
  // acados version or options), so the cost minimised with the Appendix
  // weights is sum_i h (u_i' R u_i + Q (V_ref - V_i)^2) + r_N' P r_N. false: the stage terms
  // summed unscaled, as eq. (cost0) reads on paper (50x heavier against P at N = 50;
  // docs/nmpc.md compares the two). Implemented as the same optimum divided by h: the
  // stage terms unscaled and the terminal term times 1 / h = N / T, which keeps the stage
  // terms' curvature (and Ipopt's scaled tolerances) as they were; the soft-ellipse penalty
  // (ours, not the paper's) stays as it is against the stage terms.
  bool stage_cost_times_dt = false;
  double ellipse_penalty = 1000.0;  // rho of the soft friction ellipse [cost / (mu^2)]
  NmpcHessian hessian = NmpcHessian::kEulerExact;
  NmpcKkt kkt = NmpcKkt::kRiccati;  // kLimitedMemory always uses MUMPS
  // Ipopt settings (docs/nmpc.md, "Ipopt options and why", for the reasons).
  int max_iter = 50;
  double tol = 1e-4;           // scaled NLP error; 1e-6 cost 2.4x the iterations (docs/nmpc.md)
  double mu_init_warm = 1e-6;  // barrier start with a warm start (monotone strategy)
  double mu_init_cold = 1e-1;  // first solve / after a reset
  bool warm_start = true;      // shifted primal and duals from the previous solve
  double deadline_ms = 18.0;   // wall-clock stop via intermediate_callback; 0 = none
  int print_level = 0;
  // Further Ipopt options in ipopt.opt syntax ("name value" per line), applied last; for
  // experiments and `bench nmpc` (docs/nmpc.md lists the measured alternatives).
  std::string ipopt_extra_options;
  // Real-time iteration (solver kRti; docs/nmpc.md, "Real-time iteration solver"): SQP steps
  // per warm update, the bound on SQP iterations of a cold solve (first solve, after a
  // reset), and the step size (infinity norm over the scaled NLP variables) below which the
  // SQP iteration counts as converged.
  int rti_warm_iterations = 1;
  int rti_cold_max_iterations = 30;
  double rti_step_tol = 1e-6;
  // A cold solve that ends its iterations with a step below rti_acceptable_step_tol at a
  // point within rti_acceptable_violation of every constraint is usable (kAcceptable).
  double rti_acceptable_step_tol = 1e-3;
  double rti_acceptable_violation = 1e-6;
  // Warm QPs first solved on the active set their warm start predicts (StageQpIpm::Solve,
  // "Predicted active set"), the interior point only where that fails.
  bool rti_active_set = true;
  // Targets closer than this along the vehicle's x axis cannot define the spline
  // (eq. spline2 is singular at x_ref = 0): the solve returns kInfeasible without Ipopt.
  double min_target_ahead_m = 0.5;
  // tan(psi_ref) in eq. (spline2) is clamped to this heading (a 90 deg target is unbounded).
  double max_target_heading_deg = 80.0;

  double dt() const { return horizon_s / num_intervals; }
  double TerminalCostScale() const { return stage_cost_times_dt ? 1.0 / dt() : 1.0; }
  // Throws teleopsim::InputError("nmpc", field, message).
  void Validate() const;
};

// One NMPC problem, as recorded by runs and replayed by `teleopsim bench nmpc`.
struct NmpcProblem {
  std::array<double, vehicle::kSt9Size> x0{};  // St9 order; x0[kPosX,kPosY,kYaw] = 0 (reset)
  Pose2 target_V;                              // reference pose in the vehicle frame
  double v_ref_mps = 0;                        // operator's speed reference
  double mu_cons = kDefaultMuCons;             // conservative friction (teleop/srpt_defaults.h)
};

}  // namespace teleopsim::teleop

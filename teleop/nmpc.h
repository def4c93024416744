#pragma once
// Nmpc: the on-vehicle NMPC of successive reference-pose tracking (paper Section II-C,
// Appendix weights), solved with Ipopt 3.11 through its C++ TNLP interface.
//
// Inputs (one NmpcProblem per solve): x0 (9-state single-track state, pose already reset to
//   x = y = psi = 0), the target pose in the vehicle frame, V_ref and mu_cons.
// Outputs (NmpcResult): a typed status, iterations, wall time, the first interval's inputs
//   (steer rate, acceleration), the predicted states x_0..x_N and inputs u_0..u_{N-1}.
// State: the Ipopt application and the TNLP (built once, re-solved with ReOptimizeTNLP) and
//   the previous solution (primal and duals) for the shifted warm start.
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
// Details (variable layout, sparsity, derivatives, Hessian, options): docs/nmpc.md.
#include <array>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "teleop/stage_kkt.h"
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
inline bool IsUsable(SolveStatus s) {
  return s == SolveStatus::kConverged || s == SolveStatus::kAcceptable;
}

enum class NmpcHessian {
  kGaussNewton,    // cost Gauss-Newton, zero constraint curvature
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

// Who solves Ipopt's KKT (augmented) systems (docs/nmpc.md, "Structured KKT solver").
enum class NmpcKkt {
  // Stage-wise Riccati elimination (teleop/stage_kkt.h) plugged into Ipopt as its
  // augmented-system solver; same Ipopt iterations, no MUMPS symbolic analysis per solve.
  // Needs Ipopt 3.11.9 (teleop/ipopt_abi.h); with any other version it is MUMPS.
  kRiccati,
  kMumps,  // Ipopt's own path: MUMPS on the whole sparse system
};

struct NmpcConfig {
  int num_intervals = 50;      // N (paper)
  double horizon_s = 1.0;      // T (paper)
  int rk4_substeps = 1;        // RK4 steps per interval (h = T / N / substeps)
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
  double ellipse_penalty = 1000.0;     // rho of the soft friction ellipse [cost / (mu^2)]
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
  Pose2 target_V;         // reference pose in the vehicle frame
  double v_ref_mps = 0;   // operator's speed reference
  double mu_cons = 0.9;   // conservative friction
};
// JSON-lines record: {"x0":[9 numbers],"target":[x,y,yaw],"v_ref":..,"mu_cons":..}.
std::string ToJsonLine(const NmpcProblem& p);
// Throws teleopsim::InputError(source, "line N: field", message) on malformed input.
NmpcProblem NmpcProblemFromJsonLine(const std::string& line, const std::string& source = "",
                                    int line_number = 0);
std::vector<NmpcProblem> ReadNmpcProblems(const std::string& path);  // blank lines skipped

struct NmpcResult {
  SolveStatus status = SolveStatus::kNumericalFailure;
  std::string reason;      // Ipopt's return status or our check that failed
  int iterations = 0;
  double wall_ms = 0;      // whole Solve() call
  double cpu_ms = 0;       // its thread CPU time (what an idle core would take; robust to load)
  double eval_ms = 0;      // of which in our function/derivative evaluations
  double linear_solver_ms = 0;  // of which in Ipopt's KKT factorisation + back-solves (CPU)
  double steer_rate_radps = 0;  // u_0
  double accel_mps2 = 0;
  double cost = 0;
  double max_ellipse_slack = 0;  // largest s (0 when the hard ellipse held)
  std::vector<std::array<double, vehicle::kSt9Size>> states;  // x_0..x_N (vehicle frame)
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
  void ResetWarmStart();

  const NmpcConfig& config() const { return config_; }
  const vehicle::SingleTrackParams& params() const { return params_; }
  // What the KKT solver did over all solves so far (zero with MUMPS).
  const KktSolverStats& kkt_stats() const;
  // True if Ipopt's KKT systems go to the Riccati solver (config kRiccati and Ipopt 3.11.9).
  bool uses_riccati_kkt() const;

 private:
  friend class NmpcNlpProbe;
  class Nlp;
  void ShiftStoredSolution();
  vehicle::SingleTrackParams params_;
  NmpcConfig config_;
  struct IpoptState;
  std::unique_ptr<IpoptState> ipopt_;
};

// The NLP's functions at arbitrary points, for derivative tests (dense; not for real time).
// Variables are the scaled NLP variables (tyre forces in kN), layout in docs/nmpc.md.
class NmpcNlpProbe {
 public:
  NmpcNlpProbe(const vehicle::SingleTrackParams& params, const NmpcConfig& config,
               const NmpcProblem& problem);
  ~NmpcNlpProbe();
  int num_variables() const;
  int num_constraints() const;
  double Objective(const Eigen::VectorXd& w) const;
  Eigen::VectorXd Gradient(const Eigen::VectorXd& w) const;
  Eigen::VectorXd Constraints(const Eigen::VectorXd& w) const;
  Eigen::MatrixXd ConstraintJacobian(const Eigen::VectorXd& w) const;  // from the sparse triplets
  // Hessian of the Lagrangian as given to Ipopt (config's approximation), full symmetric;
  // lambda = multipliers of the constraints (used by kGaussNewtonKinematic only).
  Eigen::MatrixXd Hessian(const Eigen::VectorXd& w, const Eigen::VectorXd& lambda) const;
  // The Hessian's sparse values (Ipopt's triplet order), as eval_h fills them.
  void HessianValues(const Eigen::VectorXd& w, const Eigen::VectorXd& lambda, double* values) const;
  int num_hessian_entries() const;
  // Evaluate the dynamics curvature by nested AutoDiff over all 9 curved variables (the
  // reference the split tyre evaluation is tested against) instead of the fast path.
  void set_reference_curvature(bool on);
  // A plausible point: x0 propagated with the given constant inputs, slacks 0.1.
  Eigen::VectorXd Rollout(double steer_rate, double accel) const;

 private:
  std::unique_ptr<Nmpc::Nlp> nlp_;
};

}  // namespace teleopsim::teleop

#pragma once
// StageQpIpm: a primal-dual interior-point method (Mehrotra predictor-corrector) for the
// inequality-constrained, stage-structured QP of one SQP step of a multiple-shooting optimal
// control problem (the QP of the real-time-iteration NMPC solver, teleop/nmpc_rti.h;
// docs/nmpc.md, "Real-time iteration solver"). Its Newton systems are the KKT systems of an
// equality-constrained LQ problem, solved by the stage Riccati recursion StageRiccati
// (teleop/stage_kkt.h) with the inequalities' barrier terms condensed into the stage
// Hessians and gradients. Pure linear algebra: no NMPC, no Ipopt.
//
// Inputs (Qp): stage Hessians H_k over z_k = (x_k, w_k) and H_N over x_N, gradients q_k,
//   q_N, the initial state x0, the dynamics x_{k+1} = A_k x_k + B_k w_k + c_k, box bounds
//   lb_k <= z_k <= ub_k and lb_N <= x_N <= ub_N (an entry with |bound| >= kNoBound is no
//   bound), NG general inequalities per stage D_k z_k <= d_k; optionally the multipliers of
//   a previous solve as a warm start (Multipliers).
// Outputs (Solution): z_k, x_N, the equality multipliers y (row block 0: x_0 = x0, row block
//   k+1: the dynamics of interval k), the inequality multipliers, iterations, status.
// State: work vectors and the Riccati factorisation only (no state across Solve calls: the
//   warm start is passed in).
//
// Equations: every inequality is written a_i' z + b_i = t_i >= 0 with multiplier l_i >= 0
//   (lower box: a = e_j, b = -lb; upper: a = -e_j, b = ub; general: a = -D_row, b = d):
//     r_d = H z + q + J' y - sum_i a_i l_i = 0,   r_e = J z - b_eq = 0,
//     r_i = a' z + b - t = 0,                     t_i l_i = tau,   t, l >= 0.
//   Newton step, dt and dl eliminated (W = diag(l / t), stage-local):
//     [ H + C' W C   J' ] [dz]   [ -r_d - C' T^-1 (r_c + L r_i) ]
//     [ J            0  ] [dy] = [ -r_e                          ]
//     dt = C dz + r_i,   dl = -T^-1 (r_c + L dt),
//   with r_c = t l (predictor) and r_c = t l + dt_aff dl_aff - sigma mu (corrector),
//   sigma = (mu_aff / mu)^3 (Mehrotra), one common step length alpha <= tau_b of the
//   distance to the boundary, tau_b = max(0.995, min(1 - mu, 0.9999)). Two Riccati
//   back-solves per factorisation.
// Convergence: ||r_d||_inf <= tol_stationarity, ||r_e||_inf, ||r_i||_inf <= tol_feasibility,
//   max_i t_i l_i <= tol_complementarity (the largest product, not the mean mu = t' l / m:
//   a mean let one inequality end far from complementary, 1e-2 off in a steer rate).
#include <Eigen/Core>
#include <vector>

#include "teleop/stage_kkt.h"

namespace teleopsim::teleop {

template <int NX, int NW, int NG>
class StageQpIpm {
 public:
  static constexpr int kNz = NX + NW;
  static constexpr double kNoBound = 1e19;
  using Riccati = StageRiccati<NX, NW>;
  using MatZ = Eigen::Matrix<double, kNz, kNz>;
  using MatX = Eigen::Matrix<double, NX, NX>;
  using MatXW = Eigen::Matrix<double, NX, NW>;
  using MatG = Eigen::Matrix<double, NG, kNz>;
  using VecZ = Eigen::Matrix<double, kNz, 1>;
  using VecX = Eigen::Matrix<double, NX, 1>;
  using VecW = Eigen::Matrix<double, NW, 1>;
  using VecG = Eigen::Matrix<double, NG, 1>;

  struct Qp {
    int N = 0;
    std::vector<MatZ> H;
    std::vector<VecZ> q;
    MatX HN = MatX::Zero();
    VecX qN = VecX::Zero();
    VecX x0 = VecX::Zero();
    std::vector<MatX> A;
    std::vector<MatXW> B;
    std::vector<VecX> c;
    std::vector<VecZ> lb, ub;  // +-kNoBound: none
    VecX lbN, ubN;
    std::vector<MatG> D;  // D_k z_k <= d_k
    std::vector<VecG> d;
    void Resize(int n);  // zeros, no bounds, D = 0, d = +kNoBound (inactive)
  };

  // Inequality multipliers (>= 0), the form of a warm start and of the solution's duals.
  struct Multipliers {
    std::vector<VecZ> lb, ub;
    VecX lbN = VecX::Zero(), ubN = VecX::Zero();
    std::vector<VecG> g;
    void Resize(int n);
  };

  struct Options {
    // Stopping test (absolute; the NMPC's variables are O(1), its multipliers up to ~1e3):
    // measured on the paper track's recorded problems, 1e-6 / 1e-7 / 1e-6 takes 3 warm
    // iterations instead of 4 at 1e-7 / 1e-8 / 1e-8 with the same applied inputs to 1e-9
    // (docs/nmpc.md, "Real-time iteration solver").
    int max_iter = 50;
    double tol_stationarity = 1e-6;
    double tol_feasibility = 1e-7;
    double tol_complementarity = 1e-6;    // on the largest single product t_i l_i
    double fraction_to_boundary = 0.995;  // tau_b's floor (warm solves)
    // tau_b's floor on a cold solve, far from the solution (mu >> 1, so the floor is what
    // applies): 0.995 there jammed a restart from standstill on the A10 net, one steer-rate
    // box's multipliers swapping at a complementarity of ~0.3 for 400 iterations; 0.95
    // solved it in 12 (docs/nmpc.md, "Real-time iteration solver").
    double cold_fraction_to_boundary = 0.95;
    double max_fraction_to_boundary = 0.9999;  // tau_b's cap (see Solve)
    // Warm start: slacks t_i = max(a_i' z + b_i, warm_min_slack), multipliers
    // l_i = max(l_warm_i, warm_min_complementarity / t_i). Cold: Mehrotra's starting-point
    // heuristic from t = l = 1 (see Solve).
    // Measured on the paper track's problems (mean warm IPM iterations): 1e-3 / 1e-4: 3.01,
    // 1e-4 / 1e-6: 3.01, 1e-5 / 1e-7: 2.37, 1e-7 / 1e-9: 2.19 but a slower worst case.
    double warm_min_slack = 1e-5;
    double warm_min_complementarity = 1e-7;
    // Warm solves first try the active set the warm start predicts ("Predicted active set"
    // in Solve): one Riccati factorisation and back-solve instead of the interior point
    // wherever the prediction holds.
    bool warm_active_set = true;
    int active_set_max_trials = 3;  // Riccati solves before the interior point takes over
  };

  enum class Status { kConverged, kIterationLimit, kFactorizationFailed, kNonFinite };

  struct Solution {
    std::vector<VecZ> z;
    VecX xN = VecX::Zero();
    std::vector<VecX> y;  // N + 1 row blocks
    Multipliers lam;
    Status status = Status::kNonFinite;
    int iterations = 0;       // interior-point iterations (0 when solved on the predicted active set)
    double mu = 0;            // final complementarity t' l / m
    bool active_set = false;  // solved exactly on the warm start's predicted active set
  };

  // Solves from z = 0, y = 0 with the given multipliers (warm != nullptr) or cold.
  // Never throws.
  //
  // Predicted active set (warm, Options::warm_active_set): bound i is predicted active when
  // its warm multiplier exceeds its distance from the bound at z = 0 (l_i > t_i, the usual
  // interior-point indicator; an iterate that a previous step put on the bound has t_i = 0).
  // If only bounds on stage inputs w_k are predicted (no state bound, no general
  // inequality), those components are fixed at their bounds and the equality-constrained
  // QP in the rest is solved by one Riccati factorisation and back-solve (a fixed w_kj:
  // its row and column of H_k replaced by e_j, its column of L_k moved to the right-hand
  // side). If that point satisfies every other inequality and each fixed bound's
  // multiplier, read off its stationarity row, is >= 0, it meets the KKT conditions with
  // exact complementarity: the QP's (unique, the reduced Hessian being positive definite)
  // solution, returned with iterations = 0 and active_set = true. Otherwise the interior
  // point runs from the same warm start (the trial costs one factorisation).
  Status Solve(const Qp& qp, const Multipliers* warm, const Options& options, Solution* out);

 private:
  struct Ineq {                   // one stage's inequalities: lower box, upper box, general
    VecZ tl, tu, ll, lu, ml, mu;  // slacks, multipliers, masks (1 = bound present)
    VecG tg, lg, mg;
  };
  struct Step {
    std::vector<VecZ> dz;
    VecX dzN;
    std::vector<VecX> dy;
    std::vector<Ineq> d;  // dt in t*, dl in l*
    Ineq dN;
  };
  void Residuals(const Qp& qp, const Solution& s);
  // The predicted active set's solve (see Solve); true if it is the QP's solution, written
  // to *s. Changes sys_'s H and L blocks (the interior point sets them again).
  bool SolvePredictedActiveSet(const Qp& qp, const Multipliers& warm, const Options& o, Solution* s);
  // Assemble and factorise the condensed system at the current iterate; false on failure.
  // same_dynamics: not the first factorisation of this Solve (A, B are unchanged, so the
  // Riccati recursion reuses its dynamics blocks).
  bool Factorize(const Qp& qp, bool same_dynamics);
  // The predictor's (affine-scaling) complementarity right-hand side r_c = t l into rc_, rcN_.
  void AffineRhs();
  // One back-solve for the complementarity right-hand side r_c (per inequality) into *st.
  void SolveStep(const Qp& qp, const std::vector<Ineq>& rc, const Ineq& rcN, Step* st);
  double MaxStep(const Step& st) const;

  Riccati riccati_;
  typename Riccati::System sys_;
  std::vector<Ineq> in_;  // current slacks and multipliers (stage k < N)
  Ineq inN_;              // node N (only the x part is used)
  struct Inv {            // mask / t per inequality, set by Factorize
    VecZ il, iu;
    VecG ig;
  };
  std::vector<Inv> inv_;
  Inv invN_;
  struct DCols {  // the columns of D_k with a nonzero entry (set per Solve)
    int n = 0;
    int col[kNz];
  };
  std::vector<DCols> d_cols_;
  std::vector<signed char> fixed_;    // per stage input: 0 free, -1 at its lower, +1 at its upper bound
  std::vector<signed char> applied_;  // the fixed_ that sys_ holds
  // Residuals at the current iterate.
  std::vector<VecZ> rd_, ri_l_, ri_u_;
  VecX rdN_, ri_lN_, ri_uN_;
  std::vector<VecG> ri_g_;
  std::vector<VecX> re_;
  int m_ = 0;  // number of inequalities present
  std::vector<double> rhs_r_, rhs_b_, sol_z_, sol_y_;
  Step aff_, cor_;
  std::vector<Ineq> rc_;
  Ineq rcN_;
};

extern template class StageQpIpm<9, 4, 2>;

}  // namespace teleopsim::teleop

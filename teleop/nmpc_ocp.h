#pragma once
// NmpcOcp: the NMPC's optimal control problem as functions of the NLP vector w (layout:
// teleop/nmpc_layout.h): cost, defect and friction-ellipse constraints, their first
// derivatives, bounds and a rollout. No solver here: teleop/nmpc_ipopt.cc hands these
// functions to Ipopt, teleop/nmpc_hessian.h adds the Hessian of the Lagrangian.
// Paper Section II-C and Appendix; docs/nmpc.md, "Formulation" and "Derivatives".
//
// Inputs: SingleTrackParams (prediction model, eq. statesDot), NmpcConfig, and per solve an
//   NmpcProblem (x0, target pose in the vehicle frame, V_ref, mu_cons).
// Outputs: f(w), grad f(w), g(w), the sparse Jacobian of g (fixed structure), bounds.
// State: the problem and its spline S (eq. spline2, computed once in SetProblem).
//
// Equations (h = T / N, one RK4 step F per interval unless rk4_substeps > 1; tyre forces
// in kN inside w):
//   f = sum_{k<N} [ r_dd dd_k^2 + r_a a_k^2 + q (V_ref - V_k)^2 + rho (s_F,k + s_R,k) ]
//       + c_N [ p_lat r1^2 + p_head r2^2 ]
//   r1 = S(x_N) - y_N,  r2 = atan(S'(x_N)) - psi_N,   c_N = NmpcConfig::TerminalCostScale()
//   g_node(0)   = x_0                                   = x0 / scale  (x_0 = x0 as rows)
//   g_node(k+1) = x_{k+1} - F(x_k, u_k)                 = 0           (defects)
//   g_ell(k, A) = ((zeta_A C_A alpha_A)^2 + Fx_A^2) / (m_A g)^2 - s_A,k <= mu_cons^2
// Bounds: |dd_k| <= steer_rate_max, -decel mu_cons <= a_k <= accel mu_cons, s >= 0;
//   |delta_k| <= steer_max and V_k >= 0 for k >= 1 (node 0 is fixed by its rows).
// Derivatives: the defect blocks by forward AutoDiff through the RK4 step (fixed-size
//   9-direction derivative vectors, no heap; the positions x, y enter only their own rows,
//   whose unit columns are set directly), the ellipse rows by 5-direction AutoDiff, the
//   cost gradient analytically. Jacobian structure: kDep in nmpc_ocp.cc per interval, +I on
//   x_{k+1}, kEllipseDeps and -1 on the slack per ellipse row.
#include <array>
#include <vector>

#include "teleop/cubic_spline.h"
#include "teleop/nmpc_layout.h"
#include "teleop/nmpc_problem.h"
#include "vehicle/single_track.h"

namespace teleopsim::teleop {

class NmpcOcp {
 public:
  using L = NmpcLayout;
  // The ellipse rows of node k depend on these components of z_k (beta, r, delta, V, a).
  static constexpr std::array<int, 5> kEllipseDeps = {vehicle::kBeta, vehicle::kYawRate, vehicle::kDelta,
                                                      vehicle::kSpeed, L::kZAccel};

  NmpcOcp(const vehicle::SingleTrackParams& params, const NmpcConfig& config);

  // Problem data for the next evaluations; the spline is computed here (eq. spline2).
  void SetProblem(const NmpcProblem& problem);

  const NmpcLayout& layout() const { return layout_; }
  const vehicle::SingleTrackParams& params() const { return p_; }
  const NmpcConfig& config() const { return c_; }
  const NmpcProblem& problem() const { return prob_; }
  const CubicSpline& spline() const { return spline_; }

  // ---- dynamics: one interval x_{k+1} = F(x_k, u_k) in scaled variables, z = z_k ----
  void IntervalValue(const double* z, double* x_next) const;
  // Value and dense nx x nz Jacobian (row-major) by forward AutoDiff. If util is not null,
  // also EllipseJacobian's outputs (util, ellipse_jac, component_jac), read off the tyre
  // terms of the first RK4 slope at z_k (the same values; one tyre evaluation fewer).
  void IntervalJacobian(const double* z, double* x_next, double* jac, double* util = nullptr,
                        double* ellipse_jac = nullptr, double* component_jac = nullptr) const;

  // Squared friction utilisation of both axles of node k (without the slack) and its
  // gradient over kEllipseDeps (row-major 2 x 5; by 5-direction AutoDiff), z = z_k; if
  // component_jac is not null, also the gradients (4 x 5) of the normalised components
  // v = (lat_F, lon_F, lat_R, lon_R) with util_A = |v_A|^2 (for Gauss-Newton curvature).
  void EllipseJacobian(const double* z, double* util, double* jac, double* component_jac = nullptr) const;

  // ---- cost ----
  double Objective(const double* w) const;
  void Gradient(const double* w, double* grad) const;
  // r1, r2 and (if J1 is not null) their gradients over (x_N, y_N, psi_N).
  void TerminalResiduals(const double* w, double* r1, double* r2, double* J1, double* J2) const;

  // ---- constraints ----
  void Constraints(const double* w, double* g) const;
  // Jacobian triplets (fixed for the configuration) and their values at w.
  const std::vector<int>& jacobian_rows() const { return jac_rows_; }
  const std::vector<int>& jacobian_cols() const { return jac_cols_; }
  void JacobianValues(const double* w, double* values) const;

  // Variable and constraint bounds for the current problem; infinite ones are +-kInf.
  static constexpr double kInf = 2e19;  // beyond Ipopt's nlp_upper_bound_inf (1e19)
  void Bounds(double* w_lower, double* w_upper, double* g_lower, double* g_upper) const;

  // x0 propagated with constant inputs (the steer rate clamped to its bound), slacks = slack.
  void Rollout(double steer_rate, double accel, double slack, double* w) const;

 private:
  void BuildJacobianStructure();

  vehicle::SingleTrackParams p_;
  NmpcConfig c_;
  NmpcLayout layout_;
  double h_ = 0;  // RK4 step: T / N / rk4_substeps
  NmpcProblem prob_;
  CubicSpline spline_;
  std::vector<int> jac_rows_, jac_cols_;
};

}  // namespace teleopsim::teleop

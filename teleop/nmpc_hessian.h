#pragma once
// NmpcLagrangianHessian: the Hessian of the Lagrangian sigma f + lambda' g of the NMPC's NLP
// (teleop/nmpc_ocp.h) in the approximation NmpcConfig::hessian selects, as Ipopt's
// hessian_approximation = exact consumes it (docs/nmpc.md, "Hessian: choice and
// measurements").
//
// Inputs: w (NLP vector), sigma (objective factor), lambda (constraint multipliers).
// Outputs: the lower triangle as triplets (structure fixed by the mode; duplicates sum).
// Equations, per stage k (theta = psi + beta, h = T / N, S = NmpcLayout::kScale):
//   all modes     2 sigma diag(r_dd, r_a, q) on (dd_k, a_k, V_k);  terminal Gauss-Newton
//                 2 sigma c_N (p_lat J1 J1' + p_head J2 J2') over (x_N, y_N, psi_N)
//   kGaussNewtonKinematic: the position rows at Euler level, F_x ~ x + h V cos(theta),
//                 F_y ~ y + h V sin(theta), weighted by their multipliers lx, ly:
//                 d2/dtheta2 = h V (lx cos + ly sin), d2/dtheta dV = h (lx sin - ly cos)
//   kEulerExact:  -h S (d2 sum_j (lambda_j / S_j) f_j) S, f = continuous eq. (statesDot),
//                 over the 9 components of z_k that enter f nonlinearly (45 entries), by
//                 second-order forward AD (teleop/jet2.h; the tyre terms in 5 directions)
//   both of these + the ellipse rows' generalised Gauss-Newton 2 lambda_A J_v' J_v,
//                 v = (lat, lon)_A / (m_A g), lambda_A clipped at 0 (15 entries)
// The nested-AutoDiff evaluation of the kEulerExact block over all 9 variables is kept as
// the reference the Jet2 one is tested against (set_reference_curvature).
#include <vector>

#include "teleop/nmpc_ocp.h"

namespace teleopsim::teleop {

class NmpcLagrangianHessian {
 public:
  // Reads the problem (mu_cons, spline) from *ocp at every evaluation; ocp must outlive this.
  explicit NmpcLagrangianHessian(const NmpcOcp* ocp);

  // (Built for every mode; with kLimitedMemory Ipopt is told there is none.)
  const std::vector<int>& rows() const { return rows_; }
  const std::vector<int>& cols() const { return cols_; }
  int num_entries() const { return static_cast<int>(rows_.size()); }
  // values[e] for the entry (rows()[e], cols()[e]).
  void Values(const double* w, double obj_factor, const double* lambda, double* values) const;

  // Tests and benchmarks: evaluate the kEulerExact block by the nested AutoDiff reference.
  void set_reference_curvature(bool on) { reference_curvature_ = on; }

 private:
  int EllipseCurvature(const double* w, int k, const double* lambda, double* v) const;
  int DynamicsCurvature(const double* w, int k, const double* lambda, double* v) const;
  int DynamicsCurvatureNested(const double* w, int k, const double* lambda, double* v) const;
  void BuildStructure();

  const NmpcOcp* ocp_;
  std::vector<int> rows_, cols_;
  bool reference_curvature_ = false;
};

}  // namespace teleopsim::teleop

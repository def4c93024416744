#pragma once
// NmpcWarmStart: a primal-dual point of the NMPC's NLP (layout: teleop/nmpc_layout.h), the
// form in which one solve's solution becomes the next solve's starting point
// (docs/nmpc.md, "Ipopt options and why", warm start).
//
// State: primal w (n), bound multipliers z_L, z_U (n), constraint multipliers lambda (m).
// Shift (one interval h = T / N on, the receding horizon):
//   node k <- node k+1 (k = 0..N-1), u_k <- u_{k+1}, s_k <- s_{k+1} (the last kept),
//   then nodes 0..N-1 re-expressed in the frame of the old node 1 (the next solve's pose
//   reset, paper Section II-C): p' = R(psi_1)^T (p - p_1), psi' = psi - psi_1;
//   x_N = F(x_{N-1}, u_{N-1}) re-simulated with the current problem of `ocp`;
//   multipliers follow their constraints; the position rows' multipliers rotate with the
//   frame, lambda' = R^T lambda, which keeps lambda' c' = lambda c.
#include <vector>

#include "teleop/nmpc_ocp.h"

namespace teleopsim::teleop {

struct NmpcWarmStart {
  std::vector<double> primal;  // w
  std::vector<double> z_L;     // lower-bound multipliers
  std::vector<double> z_U;     // upper-bound multipliers
  std::vector<double> lambda;  // constraint multipliers

  // All four sized for `layout` (zeros).
  static NmpcWarmStart Zeros(const NmpcLayout& layout);
  bool Fits(const NmpcLayout& layout) const;
  // See the header comment. Needs Fits(ocp.layout()).
  void Shift(const NmpcOcp& ocp);
};

}  // namespace teleopsim::teleop

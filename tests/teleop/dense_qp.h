#pragma once
// A dense convex QP and its solution on a given active set, the reference for the
// interior-point tests (stage_qp_ipm_test.cc, nmpc_rti_test.cc):
//   min 1/2 d' H d + g' d   s.t.  Aeq d = beq,  Ain d <= bin.
// SolveOnActiveSet solves the KKT system with the active rows as equalities by full-pivoting
// LU; Verify checks that the result is the QP's optimum: primal feasible and every active
// row's multiplier >= 0 (for a convex QP these KKT conditions are sufficient).
#include <Eigen/Dense>
#include <vector>

namespace teleopsim::teleop::testing_qp {

struct DenseQp {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd Aeq;
  Eigen::VectorXd beq;
  Eigen::MatrixXd Ain;
  Eigen::VectorXd bin;
};

struct DenseSolution {
  Eigen::VectorXd d;
  std::vector<int> active;
  Eigen::VectorXd nu_active;  // multipliers of the active rows (>= 0 at the optimum)
  double max_violation = 0;   // max(Ain d - bin) over all rows, and |Aeq d - beq|
  double min_multiplier = 0;  // min over nu_active (0 if none)
};

// The rows of Ain with bin - Ain d <= slack_tol at d.
inline std::vector<int> ActiveRows(const DenseQp& qp, const Eigen::VectorXd& d, double slack_tol) {
  std::vector<int> act;
  const Eigen::VectorXd s = qp.bin - qp.Ain * d;
  for (int i = 0; i < s.size(); ++i)
    if (s[i] <= slack_tol) act.push_back(i);
  return act;
}

inline DenseSolution SolveOnActiveSet(const DenseQp& qp, const std::vector<int>& active) {
  const int n = static_cast<int>(qp.g.size()), me = static_cast<int>(qp.beq.size());
  const int ma = static_cast<int>(active.size());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + me + ma, n + me + ma);
  Eigen::VectorXd rhs(n + me + ma);
  K.topLeftCorner(n, n) = qp.H;
  K.block(n, 0, me, n) = qp.Aeq;
  K.block(0, n, n, me) = qp.Aeq.transpose();
  rhs.head(n) = -qp.g;
  rhs.segment(n, me) = qp.beq;
  for (int a = 0; a < ma; ++a) {
    K.block(n + me + a, 0, 1, n) = qp.Ain.row(active[a]);
    K.block(0, n + me + a, n, 1) = qp.Ain.row(active[a]).transpose();
    rhs[n + me + a] = qp.bin[active[a]];
  }
  const Eigen::VectorXd sol = K.fullPivLu().solve(rhs);
  DenseSolution out;
  out.d = sol.head(n);
  out.active = active;
  out.nu_active = sol.tail(ma);
  out.max_violation =
      std::max((qp.Ain * out.d - qp.bin).maxCoeff(), (qp.Aeq * out.d - qp.beq).cwiseAbs().maxCoeff());
  out.min_multiplier = ma > 0 ? out.nu_active.minCoeff() : 0.0;
  return out;
}

}  // namespace teleopsim::teleop::testing_qp

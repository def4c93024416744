#pragma once
// NMPC problems, configuration and a dense view of the NLP shared by the NMPC tests
// (nmpc_*_test.cc).
#include <Eigen/Core>
#include <cmath>
#include <random>
#include <vector>

#include "teleop/nmpc_hessian.h"
#include "teleop/nmpc_ocp.h"
#include "teleop/nmpc_problem.h"
#include "vehicle/single_track.h"

namespace teleopsim::teleop::testing_problems {

// Driving straight at V with zero tyre forces; target pose in the vehicle frame.
inline NmpcProblem Straight(double V, Pose2 target, double v_ref, double mu = 0.9) {
  NmpcProblem p;
  p.x0.fill(0.0);
  p.x0[vehicle::kSpeed] = V;
  p.target_V = target;
  p.v_ref_mps = v_ref;
  p.mu_cons = mu;
  return p;
}

// A problem in the middle of a left turn, used for the derivative checks.
inline NmpcProblem Cornering() {
  NmpcProblem p = Straight(5.5, Pose2{5.0, 1.5, 0.5}, 6.0, 0.9);
  p.x0[vehicle::kBeta] = 0.01;
  p.x0[vehicle::kYawRate] = 0.2;
  p.x0[vehicle::kFyF] = 700.0;
  p.x0[vehicle::kFyR] = 600.0;
  p.x0[vehicle::kDelta] = 0.06;
  return p;
}

inline NmpcConfig TestConfig() {
  NmpcConfig c;
  c.deadline_ms = 0;  // tests must not depend on machine speed
  return c;
}

// NmpcOcp and NmpcLagrangianHessian at arbitrary points as dense Eigen objects, for the
// derivative tests (variables are the scaled NLP variables, NmpcLayout).
class DenseNlp {
 public:
  DenseNlp(const vehicle::SingleTrackParams& params, const NmpcConfig& config, const NmpcProblem& problem)
      : ocp_(params, config), hessian_(&ocp_) {
    ocp_.SetProblem(problem);
  }
  DenseNlp(const DenseNlp&) = delete;
  DenseNlp& operator=(const DenseNlp&) = delete;

  const NmpcOcp& ocp() const { return ocp_; }
  const NmpcLayout& layout() const { return ocp_.layout(); }
  int num_variables() const { return layout().n(); }
  int num_constraints() const { return layout().m(); }
  double Objective(const Eigen::VectorXd& w) const { return ocp_.Objective(w.data()); }
  Eigen::VectorXd Gradient(const Eigen::VectorXd& w) const {
    Eigen::VectorXd g(num_variables());
    ocp_.Gradient(w.data(), g.data());
    return g;
  }
  Eigen::VectorXd Constraints(const Eigen::VectorXd& w) const {
    Eigen::VectorXd g(num_constraints());
    ocp_.Constraints(w.data(), g.data());
    return g;
  }
  // From the sparse triplets (duplicates summed).
  Eigen::MatrixXd ConstraintJacobian(const Eigen::VectorXd& w) const {
    std::vector<double> v(ocp_.jacobian_rows().size());
    ocp_.JacobianValues(w.data(), v.data());
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(num_constraints(), num_variables());
    for (std::size_t e = 0; e < v.size(); ++e) J(ocp_.jacobian_rows()[e], ocp_.jacobian_cols()[e]) += v[e];
    return J;
  }
  // Hessian of the Lagrangian f + lambda' g as given to Ipopt, full symmetric.
  Eigen::MatrixXd Hessian(const Eigen::VectorXd& w, const Eigen::VectorXd& lambda) const {
    std::vector<double> v(hessian_.num_entries());
    hessian_.Values(w.data(), 1.0, lambda.data(), v.data());
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(num_variables(), num_variables());
    for (std::size_t e = 0; e < v.size(); ++e) {
      const int i = hessian_.rows()[e], j = hessian_.cols()[e];
      H(i, j) += v[e];
      if (i != j) H(j, i) += v[e];
    }
    return H;
  }
  void HessianValues(const Eigen::VectorXd& w, const Eigen::VectorXd& lambda, double* values) const {
    hessian_.Values(w.data(), 1.0, lambda.data(), values);
  }
  int num_hessian_entries() const { return hessian_.num_entries(); }
  void set_reference_curvature(bool on) { hessian_.set_reference_curvature(on); }
  // x0 propagated with the given constant inputs, slacks 0.1.
  Eigen::VectorXd Rollout(double steer_rate, double accel) const {
    Eigen::VectorXd w(num_variables());
    ocp_.Rollout(steer_rate, accel, 0.1, w.data());
    return w;
  }

 private:
  NmpcOcp ocp_;
  NmpcLagrangianHessian hessian_;
};

// Random points near a rollout: every variable perturbed (seeded, so reproducible).
inline std::vector<Eigen::VectorXd> RandomPoints(const DenseNlp& nlp) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  std::vector<Eigen::VectorXd> pts;
  for (int t = 0; t < 3; ++t) {
    Eigen::VectorXd w = nlp.Rollout(0.05 * (t - 1), 0.3 * (t - 1) + 0.05);
    for (int i = 0; i < w.size(); ++i) w[i] += 0.02 * uni(rng) * (1.0 + std::abs(w[i]));
    pts.push_back(w);
  }
  return pts;
}

// Central differences have error h^2 f'''/6 + eps f / h ~ 1e-7 relative at h = 1e-5 for
// these O(1)-scaled variables; 2e-5 relative (+2e-6 absolute) covers the worst entries.
constexpr double kFdStep = 1e-5;
constexpr double kFdRelTol = 2e-5, kFdAbsTol = 2e-6;

}  // namespace teleopsim::teleop::testing_problems

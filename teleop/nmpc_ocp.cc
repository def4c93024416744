#include "teleop/nmpc_ocp.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"
#include "common/units.h"
#include "vehicle/autodiff_atan.h"  // before the model is instantiated on AutoDiffScalar

namespace teleopsim::teleop {

namespace {

using vehicle::kAccel;
using vehicle::kBeta;
using vehicle::kDelta;
using vehicle::kPosX;
using vehicle::kPosY;
using vehicle::kSpeed;
using vehicle::kSteerRate;
using vehicle::kYaw;
using vehicle::kYawRate;

using L = NmpcLayout;
constexpr int kNx = L::kNx, kNu = L::kNu, kNz = L::kNz;

// Structural dependencies of one RK4 interval x_{k+1} = F(x_k, u_k): row = component of
// x_{k+1}, column = component of z_k = (x_k, u_k). Yaw and position enter only the position
// rows (and yaw its own row); delta and V are pure integrators. Derived from eq. (statesDot);
// verified against a dense finite-difference Jacobian in tests/teleop/nmpc_ocp_test.cc.
constexpr bool kDep[kNx][kNz] = {
    //         beta r  yaw FyF FyR x  y  del V  ddot a
    /*beta*/ {1, 1, 0, 1, 1, 0, 0, 1, 1, 1, 1},
    /*r   */ {1, 1, 0, 1, 1, 0, 0, 1, 1, 1, 1},
    /*yaw */ {1, 1, 1, 1, 1, 0, 0, 1, 1, 1, 1},
    /*FyF */ {1, 1, 0, 1, 1, 0, 0, 1, 1, 1, 1},
    /*FyR */ {1, 1, 0, 1, 1, 0, 0, 1, 1, 1, 1},
    /*x   */ {1, 1, 1, 1, 1, 1, 0, 1, 1, 1, 1},
    /*y   */ {1, 1, 1, 1, 1, 0, 1, 1, 1, 1, 1},
    /*del */ {0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0},
    /*V   */ {0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1},
};

// The interval Jacobian's derivative directions: every component of z_k but the positions
// x, y, on which eq. (statesDot) does not depend (kDep: their columns are +1 on their own
// row and 0 elsewhere, set directly in IntervalJacobian).
constexpr int kAdDirs = kNz - 2;
constexpr int AdDir(int c) { return c < kPosX ? c : c - 2; }  // z component -> direction (not x, y)
using AdInterval = Eigen::AutoDiffScalar<Eigen::Matrix<double, kAdDirs, 1>>;
using AdEllipse = Eigen::AutoDiffScalar<Eigen::Matrix<double, 5, 1>>;

// Squared friction utilisation of both axles (without the slack), eq. (constraints):
// ((zeta_A C_A alpha_A)^2 + Fx_A^2) / (m_A g)^2.
// The normalised force components v = (lat_F, lon_F, lat_R, lon_R) of both axles from the
// tyre terms; util_A = |v_A|^2.
template <class T>
void EllipseComponents(const vehicle::SingleTrackParams& p, const vehicle::SingleTrackTyreTerms<T>& t, T* v) {
  const double nf = 1.0 / (p.mF() * p.g), nr = 1.0 / (p.mR() * p.g);
  v[0] = t.zeta_F * p.C_alpha_f * t.alpha_F * nf;
  v[1] = t.Fx_F * nf;
  v[2] = t.zeta_R * p.C_alpha_r * t.alpha_R * nr;
  v[3] = t.Fx_R * nr;
}

template <class T>
void Utilisation(const vehicle::SingleTrackParams& p, double mu_cons, const T& beta, const T& r,
                 const T& delta, const T& V, const T& a, T* util) {
  const vehicle::SingleTrackTyreTerms<T> t = vehicle::SingleTrackTyres<T>(p, mu_cons, beta, r, delta, V, a);
  T v[4];
  EllipseComponents<T>(p, t, v);
  util[L::kFront] = v[0] * v[0] + v[1] * v[1];
  util[L::kRear] = v[2] * v[2] + v[3] * v[3];
}

// EllipseJacobian's outputs from AutoDiff tyre terms t whose derivative direction of
// NmpcOcp::kEllipseDeps[d] is dir(d): util, its gradient (2 x 5) and, if not null, the
// components' gradients (4 x 5).
template <class T, class Dir>
void EllipseOutputs(const vehicle::SingleTrackParams& p, const vehicle::SingleTrackTyreTerms<T>& t,
                    const Dir& dir, double* util, double* jac, double* component_jac) {
  T v[4];
  EllipseComponents<T>(p, t, v);
  for (int a = 0; a < L::kAxles; ++a) {
    const T u = v[2 * a] * v[2 * a] + v[2 * a + 1] * v[2 * a + 1];
    util[a] = u.value();
    for (int d = 0; d < 5; ++d) jac[a * 5 + d] = u.derivatives()[dir(d)];
  }
  if (component_jac != nullptr)
    for (int q = 0; q < 4; ++q)
      for (int d = 0; d < 5; ++d) component_jac[q * 5 + d] = v[q].derivatives()[dir(d)];
}

}  // namespace

NmpcOcp::NmpcOcp(const vehicle::SingleTrackParams& params, const NmpcConfig& config)
    : p_(params), c_(config) {
  layout_.N = c_.num_intervals;
  h_ = c_.dt() / c_.rk4_substeps;
  BuildJacobianStructure();
}

void NmpcOcp::SetProblem(const NmpcProblem& prob) {
  prob_ = prob;
  const double psi_max = c_.max_target_heading_deg * kRadPerDeg;
  const double psi_ref = std::clamp(prob.target_V.yaw, -psi_max, psi_max);
  spline_ = CubicSpline::FromPoseTarget(prob.target_V.x, prob.target_V.y, psi_ref, prob.x0[kBeta]);
}

// ------------------------------------------------------------------------------------------
// Dynamics
// ------------------------------------------------------------------------------------------

void NmpcOcp::IntervalValue(const double* z, double* out) const {
  double x[kNx], xn[kNx];
  for (int j = 0; j < kNx; ++j) x[j] = z[j] * L::kScale[j];
  const double u[kNu] = {z[L::kZSteerRate], z[L::kZAccel]};
  for (int s = 0; s < c_.rk4_substeps; ++s) {
    vehicle::SingleTrack9Rk4Step<double>(p_, prob_.mu_cons, x, u, h_, xn);
    std::copy(xn, xn + kNx, x);
  }
  for (int j = 0; j < kNx; ++j) out[j] = x[j] / L::kScale[j];
}

// Fixed-size derivative vectors: no heap (2 us per RK4 step in the Ipopt note's probe), 9
// directions (the positions' columns are exact: d x_{k+1} / d x_k = 1, d (other) / d x_k =
// 0, as forward AutoDiff over all 11 directions computed them).
void NmpcOcp::IntervalJacobian(const double* z, double* out, double* jac, double* util, double* ellipse_jac,
                               double* component_jac) const {
  AdInterval x[kNx], xn[kNx], u[kNu];
  for (int j = 0; j < kNx; ++j) {
    x[j].value() = z[j] * L::kScale[j];
    x[j].derivatives().setZero();
    if (j != kPosX && j != kPosY) x[j].derivatives()[AdDir(j)] = L::kScale[j];
  }
  for (int j = 0; j < kNu; ++j) {
    u[j].value() = z[kNx + j];
    u[j].derivatives().setZero();
    u[j].derivatives()[AdDir(kNx + j)] = 1.0;
  }
  const auto f = [&](const AdInterval* xs, AdInterval* xdot) {
    vehicle::SingleTrack9Derivative<AdInterval>(p_, prob_.mu_cons, xs, u, xdot);
  };
  AdInterval k1[kNx];
  const AdInterval* k1_given = nullptr;
  if (util != nullptr) {
    // The first slope's tyre terms at z_k give the friction utilisation and its derivatives
    // (its dependencies beta, r, delta, V, a are unscaled NLP variables: direction = z).
    const vehicle::SingleTrackTyreTerms<AdInterval> t = vehicle::SingleTrackTyres<AdInterval>(
        p_, prob_.mu_cons, x[kBeta], x[kYawRate], x[kDelta], x[kSpeed], u[kAccel]);
    vehicle::SingleTrack9DerivativeGivenTyres<AdInterval>(p_, x, u, t, k1);
    k1_given = k1;
    EllipseOutputs(
        p_, t, [](int d) { return AdDir(kEllipseDeps[d]); }, util, ellipse_jac, component_jac);
  }
  for (int s = 0; s < c_.rk4_substeps; ++s) {
    vehicle::single_track_detail::Rk4<kNx>(f, x, h_, xn, s == 0 ? k1_given : nullptr);
    std::copy(xn, xn + kNx, x);
  }
  for (int j = 0; j < kNx; ++j) {
    const double scale = L::kScale[j];  // 1 or 1000; x / 1 skipped (exact either way)
    out[j] = scale == 1.0 ? x[j].value() : x[j].value() / scale;
    for (int c = 0; c < kNz; ++c) {
      const double v = c == kPosX || c == kPosY ? (c == j ? 1.0 : 0.0) : x[j].derivatives()[AdDir(c)];
      jac[j * kNz + c] = scale == 1.0 ? v : v / scale;
    }
  }
}

// ------------------------------------------------------------------------------------------
// Cost
// ------------------------------------------------------------------------------------------

double NmpcOcp::Objective(const double* w) const {
  const NmpcLayout& ly = layout_;
  double f = 0.0;
  for (int k = 0; k < ly.N; ++k) {
    const double dd = w[ly.U(k, kSteerRate)], a = w[ly.U(k, kAccel)];
    const double ev = prob_.v_ref_mps - w[ly.X(k, kSpeed)];
    f += c_.r_steer_rate * dd * dd + c_.r_accel * a * a + c_.q_speed * ev * ev;
    f += c_.ellipse_penalty * (w[ly.S(k, L::kFront)] + w[ly.S(k, L::kRear)]);
  }
  double r1, r2;
  TerminalResiduals(w, &r1, &r2, nullptr, nullptr);
  const double tw = c_.TerminalCostScale();
  return f + tw * (c_.p_lateral * r1 * r1 + c_.p_heading * r2 * r2);
}

void NmpcOcp::Gradient(const double* w, double* g) const {
  const NmpcLayout& ly = layout_;
  std::fill(g, g + ly.n(), 0.0);
  for (int k = 0; k < ly.N; ++k) {
    g[ly.U(k, kSteerRate)] = 2.0 * c_.r_steer_rate * w[ly.U(k, kSteerRate)];
    g[ly.U(k, kAccel)] = 2.0 * c_.r_accel * w[ly.U(k, kAccel)];
    g[ly.X(k, kSpeed)] = -2.0 * c_.q_speed * (prob_.v_ref_mps - w[ly.X(k, kSpeed)]);
    g[ly.S(k, L::kFront)] = c_.ellipse_penalty;
    g[ly.S(k, L::kRear)] = c_.ellipse_penalty;
  }
  double r1, r2, J1[3], J2[3];
  TerminalResiduals(w, &r1, &r2, J1, J2);
  const int idx[3] = {ly.X(ly.N, kPosX), ly.X(ly.N, kPosY), ly.X(ly.N, kYaw)};
  const double tw = c_.TerminalCostScale();
  for (int i = 0; i < 3; ++i) g[idx[i]] += tw * 2.0 * (c_.p_lateral * r1 * J1[i] + c_.p_heading * r2 * J2[i]);
}

void NmpcOcp::TerminalResiduals(const double* w, double* r1, double* r2, double* J1, double* J2) const {
  const NmpcLayout& ly = layout_;
  const double xN = w[ly.X(ly.N, kPosX)];
  const double slope = spline_.Slope(xN);
  *r1 = spline_.Value(xN) - w[ly.X(ly.N, kPosY)];
  *r2 = std::atan(slope) - w[ly.X(ly.N, kYaw)];
  if (J1) {
    J1[0] = slope, J1[1] = -1.0, J1[2] = 0.0;
    J2[0] = spline_.SecondDerivative(xN) / (1.0 + slope * slope), J2[1] = 0.0, J2[2] = -1.0;
  }
}

// ------------------------------------------------------------------------------------------
// Constraints
// ------------------------------------------------------------------------------------------

void NmpcOcp::Constraints(const double* w, double* g) const {
  const NmpcLayout& ly = layout_;
  for (int j = 0; j < kNx; ++j) g[ly.RowNode(0, j)] = w[ly.X(0, j)];
  for (int k = 0; k < ly.N; ++k) {
    double next[kNx];
    IntervalValue(&w[ly.Z(k, 0)], next);
    for (int j = 0; j < kNx; ++j) g[ly.RowNode(k + 1, j)] = w[ly.X(k + 1, j)] - next[j];
    double util[L::kAxles];
    Utilisation<double>(p_, prob_.mu_cons, w[ly.X(k, kBeta)], w[ly.X(k, kYawRate)], w[ly.X(k, kDelta)],
                        w[ly.X(k, kSpeed)], w[ly.U(k, kAccel)], util);
    for (int a = 0; a < L::kAxles; ++a) g[ly.RowEllipse(k, a)] = util[a] - w[ly.S(k, a)];
  }
}

void NmpcOcp::BuildJacobianStructure() {
  const NmpcLayout& ly = layout_;
  const auto add = [&](int r, int c) {
    jac_rows_.push_back(r);
    jac_cols_.push_back(c);
  };
  for (int j = 0; j < kNx; ++j) add(ly.RowNode(0, j), ly.X(0, j));
  for (int k = 0; k < ly.N; ++k)
    for (int j = 0; j < kNx; ++j) {
      for (int c = 0; c < kNz; ++c)
        if (kDep[j][c]) add(ly.RowNode(k + 1, j), ly.Z(k, c));
      add(ly.RowNode(k + 1, j), ly.X(k + 1, j));
    }
  for (int k = 0; k < ly.N; ++k)
    for (int a = 0; a < L::kAxles; ++a) {
      for (int d : kEllipseDeps) add(ly.RowEllipse(k, a), ly.Z(k, d));
      add(ly.RowEllipse(k, a), ly.S(k, a));
    }
}

// Values in the order BuildJacobianStructure lists the entries.
void NmpcOcp::JacobianValues(const double* w, double* v) const {
  const NmpcLayout& ly = layout_;
  int e = 0;
  for (int j = 0; j < kNx; ++j) v[e++] = 1.0;
  for (int k = 0; k < ly.N; ++k) {
    double next[kNx], jac[kNx * kNz];
    IntervalJacobian(&w[ly.Z(k, 0)], next, jac);
    for (int j = 0; j < kNx; ++j) {
      for (int c = 0; c < kNz; ++c)
        if (kDep[j][c]) v[e++] = -jac[j * kNz + c];
      v[e++] = 1.0;  // x_{k+1, j}
    }
  }
  for (int k = 0; k < ly.N; ++k) {
    double util[L::kAxles], jac[L::kAxles * 5];
    EllipseJacobian(&w[ly.Z(k, 0)], util, jac);
    for (int a = 0; a < L::kAxles; ++a) {
      for (int d = 0; d < 5; ++d) v[e++] = jac[a * 5 + d];
      v[e++] = -1.0;  // slack
    }
  }
  TELEOPSIM_CHECK(e == static_cast<int>(jac_rows_.size()), "Jacobian value count");
}

void NmpcOcp::EllipseJacobian(const double* z, double* util, double* jac, double* component_jac) const {
  AdEllipse in[5];
  for (int d = 0; d < 5; ++d) {
    in[d].value() = z[kEllipseDeps[d]];
    in[d].derivatives().setZero();
    in[d].derivatives()[d] = 1.0;
  }
  const vehicle::SingleTrackTyreTerms<AdEllipse> t =
      vehicle::SingleTrackTyres<AdEllipse>(p_, prob_.mu_cons, in[0], in[1], in[2], in[3], in[4]);
  EllipseOutputs(
      p_, t, [](int d) { return d; }, util, jac, component_jac);
}

// ------------------------------------------------------------------------------------------
// Bounds and rollout
// ------------------------------------------------------------------------------------------

void NmpcOcp::Bounds(double* x_l, double* x_u, double* g_l, double* g_u) const {
  const NmpcLayout& ly = layout_;
  std::fill(x_l, x_l + ly.n(), -kInf);
  std::fill(x_u, x_u + ly.n(), kInf);
  const double steer_max = c_.steer_max_deg * kRadPerDeg, rate_max = c_.steer_rate_max_deg_s * kRadPerDeg;
  for (int k = 0; k < ly.N; ++k) {
    x_l[ly.U(k, kSteerRate)] = -rate_max;
    x_u[ly.U(k, kSteerRate)] = rate_max;
    x_l[ly.U(k, kAccel)] = -c_.decel_max_per_mu * prob_.mu_cons;
    x_u[ly.U(k, kAccel)] = c_.accel_max_per_mu * prob_.mu_cons;
    x_l[ly.S(k, L::kFront)] = x_l[ly.S(k, L::kRear)] = 0.0;
  }
  for (int k = 1; k <= ly.N; ++k) {  // node 0 is fixed by the x0 equality constraints
    x_l[ly.X(k, kDelta)] = -steer_max;
    x_u[ly.X(k, kDelta)] = steer_max;
    x_l[ly.X(k, kSpeed)] = 0.0;
  }
  for (int j = 0; j < kNx; ++j) g_l[ly.RowNode(0, j)] = g_u[ly.RowNode(0, j)] = prob_.x0[j] / L::kScale[j];
  for (int k = 1; k <= ly.N; ++k)
    for (int j = 0; j < kNx; ++j) g_l[ly.RowNode(k, j)] = g_u[ly.RowNode(k, j)] = 0.0;
  const double mu2 = prob_.mu_cons * prob_.mu_cons;
  for (int k = 0; k < ly.N; ++k)
    for (int a = 0; a < L::kAxles; ++a) {
      g_l[ly.RowEllipse(k, a)] = -kInf;
      g_u[ly.RowEllipse(k, a)] = mu2;
    }
}

void NmpcOcp::Rollout(double steer_rate, double accel, double slack, double* w) const {
  const NmpcLayout& ly = layout_;
  for (int j = 0; j < kNx; ++j) w[ly.X(0, j)] = prob_.x0[j] / L::kScale[j];
  const double rate_max = c_.steer_rate_max_deg_s * kRadPerDeg;
  for (int k = 0; k < ly.N; ++k) {
    w[ly.U(k, kSteerRate)] = std::clamp(steer_rate, -rate_max, rate_max);
    w[ly.U(k, kAccel)] = accel;
    IntervalValue(&w[ly.Z(k, 0)], &w[ly.X(k + 1, 0)]);
    w[ly.S(k, L::kFront)] = w[ly.S(k, L::kRear)] = slack;
  }
}

}  // namespace teleopsim::teleop

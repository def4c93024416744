#include "teleop/nmpc_hessian.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "teleop/jet2.h"
#include "vehicle/autodiff_atan.h"  // before the model is instantiated on AutoDiffScalar

namespace teleopsim::teleop {

namespace {

using vehicle::kBeta;
using vehicle::kDelta;
using vehicle::kFyF;
using vehicle::kFyR;
using vehicle::kPosX;
using vehicle::kPosY;
using vehicle::kSpeed;
using vehicle::kYaw;
using vehicle::kYawRate;

using L = NmpcLayout;
constexpr int kNx = L::kNx, kNz = L::kNz;
constexpr std::array<int, 5> kEllipseDeps = NmpcOcp::kEllipseDeps;

// Components of z_k that enter eq. (statesDot) nonlinearly (x, y do not enter it at all).
constexpr int kNc = 9;
constexpr std::array<int, kNc> kCurvedVars = {kBeta,  kYawRate, kYaw,           kFyF,      kFyR,
                                              kDelta, kSpeed,   L::kZSteerRate, L::kZAccel};
// Where each tyre-model input (kEllipseDeps) sits among kCurvedVars (increasing).
constexpr std::array<int, 5> kTyreInCurved = [] {
  std::array<int, 5> r{};
  for (int i = 0; i < 5; ++i)
    for (int q = 0; q < kNc; ++q)
      if (kCurvedVars[q] == kEllipseDeps[i]) r[i] = q;
  return r;
}();
static_assert(kTyreInCurved[0] < kTyreInCurved[1] && kTyreInCurved[1] < kTyreInCurved[2] &&
              kTyreInCurved[2] < kTyreInCurved[3] && kTyreInCurved[3] < kTyreInCurved[4]);
// Second order over kCurvedVars for the reference (forward over forward; 9 instead of 11
// directions costs (9/11)^2 = 0.67 of the full nested evaluation).
using AdInner = Eigen::AutoDiffScalar<Eigen::Matrix<double, kNc, 1>>;
using AdOuter = Eigen::AutoDiffScalar<Eigen::Matrix<AdInner, kNc, 1>>;
using AdEllipse = Eigen::AutoDiffScalar<Eigen::Matrix<double, 5, 1>>;

// (x_N, y_N, psi_N) index pairs of the terminal 3 x 3 block, each unordered pair once.
constexpr std::array<std::pair<int, int>, 6> kTerminalPairs = {
    {{0, 0}, {1, 0}, {1, 1}, {2, 0}, {2, 1}, {2, 2}}};

}  // namespace

NmpcLagrangianHessian::NmpcLagrangianHessian(const NmpcOcp* ocp) : ocp_(ocp) { BuildStructure(); }

void NmpcLagrangianHessian::BuildStructure() {
  const NmpcLayout& ly = ocp_->layout();
  const NmpcHessian mode = ocp_->config().hessian;
  const auto add = [&](int r, int c) {
    rows_.push_back(std::max(r, c));  // lower triangle: row >= col
    cols_.push_back(std::min(r, c));
  };
  for (int k = 0; k < ly.N; ++k) {
    for (int idx : {ly.U(k, vehicle::kSteerRate), ly.U(k, vehicle::kAccel), ly.X(k, kSpeed)}) add(idx, idx);
    if (mode == NmpcHessian::kGaussNewtonKinematic) {
      add(ly.X(k, kBeta), ly.X(k, kBeta));
      add(ly.X(k, kYaw), ly.X(k, kBeta));
      add(ly.X(k, kYaw), ly.X(k, kYaw));
      add(ly.X(k, kSpeed), ly.X(k, kBeta));
      add(ly.X(k, kSpeed), ly.X(k, kYaw));
    }
    if (mode == NmpcHessian::kEulerExact)
      for (int a = 0; a < kNc; ++a)
        for (int b = 0; b <= a; ++b) add(ly.Z(k, kCurvedVars[a]), ly.Z(k, kCurvedVars[b]));
    if (mode != NmpcHessian::kGaussNewton)
      for (int a = 0; a < 5; ++a)
        for (int b = 0; b <= a; ++b)
          add(ly.Z(k, kEllipseDeps[a]), ly.Z(k, kEllipseDeps[b]));  // duplicates sum
  }
  const int idx[3] = {ly.X(ly.N, kPosX), ly.X(ly.N, kPosY), ly.X(ly.N, kYaw)};
  for (const auto& [a, b] : kTerminalPairs) add(idx[a], idx[b]);
}

// Lower triangle, in BuildStructure's order. The kinematic term enters with a minus sign
// because g = x_{k+1} - F:
//   d2/dtheta2 = -h V (lx cos + ly sin),  d2/dtheta dV = h (-lx sin + ly cos),  d2/dV2 = 0.
void NmpcLagrangianHessian::Values(const double* w, double obj_factor, const double* lambda,
                                   double* v) const {
  const NmpcLayout& ly = ocp_->layout();
  const NmpcConfig& c = ocp_->config();
  int e = 0;
  const bool kin = c.hessian == NmpcHessian::kGaussNewtonKinematic;
  const bool euler = c.hessian == NmpcHessian::kEulerExact;
  const double hk = c.dt();
  for (int k = 0; k < ly.N; ++k) {
    v[e++] = obj_factor * 2.0 * c.r_steer_rate;
    v[e++] = obj_factor * 2.0 * c.r_accel;
    v[e++] = obj_factor * 2.0 * c.q_speed;
    if (kin) {
      const double th = w[ly.X(k, kYaw)] + w[ly.X(k, kBeta)], V = w[ly.X(k, kSpeed)];
      const double lx = lambda[ly.RowNode(k + 1, kPosX)], lyy = lambda[ly.RowNode(k + 1, kPosY)];
      const double co = std::cos(th), si = std::sin(th);
      const double tt = hk * V * (lx * co + lyy * si);  // theta-theta
      const double tv = hk * (lx * si - lyy * co);      // theta-V
      // entries (beta,beta), (yaw,beta), (yaw,yaw), (V,beta), (V,yaw)
      v[e++] = tt;
      v[e++] = tt;
      v[e++] = tt;
      v[e++] = tv;
      v[e++] = tv;
    }
    if (euler) e += DynamicsCurvature(w, k, lambda, &v[e]);
    if (c.hessian != NmpcHessian::kGaussNewton) e += EllipseCurvature(w, k, lambda, &v[e]);
  }
  double r1, r2, J1[3], J2[3];  // over (x_N, y_N, psi_N)
  ocp_->TerminalResiduals(w, &r1, &r2, J1, J2);
  for (const auto& [a, b] : kTerminalPairs)
    v[e++] = obj_factor * c.TerminalCostScale() * 2.0 *
             (c.p_lateral * J1[a] * J1[b] + c.p_heading * J2[a] * J2[b]);
}

// Generalised Gauss-Newton curvature of the friction ellipse rows (convex-over-nonlinear:
// g = |v|^2 with v = (lat, lon) / (m_A g), so lambda d2g ~ 2 lambda J_v' J_v, PSD for the
// lambda >= 0 of an active upper bound): the dropped curvature of active ellipse rows made
// Ipopt cycle on low-friction problems. 15 lower-triangle entries over kEllipseDeps.
int NmpcLagrangianHessian::EllipseCurvature(const double* w, int k, const double* lambda, double* v) const {
  const NmpcLayout& ly = ocp_->layout();
  const vehicle::SingleTrackParams& p = ocp_->params();
  AdEllipse in[5];
  for (int d = 0; d < 5; ++d) {
    in[d].value() = w[ly.Z(k, kEllipseDeps[d])];
    in[d].derivatives().setZero();
    in[d].derivatives()[d] = 1.0;
  }
  const vehicle::SingleTrackTyreTerms<AdEllipse> t =
      vehicle::SingleTrackTyres<AdEllipse>(p, ocp_->problem().mu_cons, in[0], in[1], in[2], in[3], in[4]);
  const double nf = 1.0 / (p.mF() * p.g), nr = 1.0 / (p.mR() * p.g);
  const AdEllipse comp[4] = {AdEllipse(t.zeta_F * p.C_alpha_f * t.alpha_F * nf), AdEllipse(t.Fx_F * nf),
                             AdEllipse(t.zeta_R * p.C_alpha_r * t.alpha_R * nr), AdEllipse(t.Fx_R * nr)};
  const double lf = std::max(0.0, lambda[ly.RowEllipse(k, L::kFront)]);
  const double lr = std::max(0.0, lambda[ly.RowEllipse(k, L::kRear)]);
  int e = 0;
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b <= a; ++b) {
      double h = 0.0;
      for (int q = 0; q < 4; ++q)
        h += (q < 2 ? lf : lr) * comp[q].derivatives()[a] * comp[q].derivatives()[b];
      v[e++] = 2.0 * h;
    }
  return e;
}

// Euler-level exact curvature of the dynamics rows: with F ~ x + h f(x, u) (continuous
// eq. statesDot) and g_j = z_{k+1,j} - F_j / S_j, lambda' d2g = -h S (d2 sum_j (lambda_j /
// S_j) f_j) S. The RK4 step's exact Hessian differs by O(h). 45 entries over kCurvedVars.
int NmpcLagrangianHessian::DynamicsCurvature(const double* w, int k, const double* lambda, double* v) const {
  if (reference_curvature_) return DynamicsCurvatureNested(w, k, lambda, v);
  const NmpcLayout& ly = ocp_->layout();
  const vehicle::SingleTrackParams& p = ocp_->params();
  using J = Jet2<kNc>;
  J z[kNz], f[kNx];
  for (int c = 0; c < kNz; ++c) z[c] = J(w[ly.Z(k, c)] * L::ZScale(c));
  for (int q = 0; q < kNc; ++q) {  // seed d/dz_q (physical = scale * NLP variable)
    const int c = kCurvedVars[q];
    z[c].g[q] = L::ZScale(c);
  }
  // The tyre terms (most of the arithmetic) depend on 5 of the 9 variables: evaluated with
  // 5 directions (15 second-order entries instead of 45), then embedded (exact: the other
  // 4 variables enter them with zero derivatives).
  using J5 = Jet2<5>;
  J5 in[5];
  for (int i = 0; i < 5; ++i) {
    const int c = kEllipseDeps[i];
    in[i] = J5::Variable(z[c].v, i, L::ZScale(c));
  }
  const vehicle::SingleTrackTyreTerms<J5> t5 =
      vehicle::SingleTrackTyres<J5>(p, ocp_->problem().mu_cons, in[0], in[1], in[2], in[3], in[4]);
  const auto lift = [](const J5& a) {
    J b(a.v);
    for (int i = 0, e = 0; i < 5; ++i) {
      b.g[kTyreInCurved[i]] = a.g[i];
      for (int j = 0; j <= i; ++j, ++e) {
        const int qi = kTyreInCurved[i], qj = kTyreInCurved[j];  // qi >= qj: increasing map
        b.h[qi * (qi + 1) / 2 + qj] = a.h[e];
      }
    }
    return b;
  };
  vehicle::SingleTrackTyreTerms<J> t;
  t.Fx_F = lift(t5.Fx_F);
  t.Fx_R = lift(t5.Fx_R);
  t.zeta_F = lift(t5.zeta_F);
  t.zeta_R = lift(t5.zeta_R);
  t.alpha_F = lift(t5.alpha_F);
  t.alpha_R = lift(t5.alpha_R);
  t.v_den = lift(t5.v_den);
  vehicle::SingleTrack9DerivativeGivenTyres<J>(p, z, z + kNx, t, f);
  J::Hess H = J::Hess::Zero();  // packed lower triangle: (a, b <= a) in the order Ipopt gets
  for (int j = 0; j < kNx; ++j) {
    const double mu = -ocp_->config().dt() * lambda[ly.RowNode(k + 1, j)] / L::kScale[j];
    if (mu != 0.0) H += mu * f[j].h;
  }
  std::copy(H.data(), H.data() + J::kPacked, v);
  return J::kPacked;
}

// The same by Eigen's nested AutoDiffScalar over all 9 curved variables: the reference the
// Jet2 evaluation is tested against (~1.8x slower over the whole Hessian, docs/nmpc.md).
int NmpcLagrangianHessian::DynamicsCurvatureNested(const double* w, int k, const double* lambda,
                                                   double* v) const {
  const NmpcLayout& ly = ocp_->layout();
  AdOuter z[kNz], f[kNx];
  for (int c = 0; c < kNz; ++c) {
    z[c].value() = AdInner(w[ly.Z(k, c)] * L::ZScale(c));
    z[c].value().derivatives().setZero();
    z[c].derivatives().setConstant(AdInner(0.0));
    for (int q = 0; q < kNc; ++q) z[c].derivatives()[q].derivatives().setZero();
  }
  for (int q = 0; q < kNc; ++q) {  // seed d/dz_q (physical = scale * NLP variable)
    const int c = kCurvedVars[q];
    const double scale = L::ZScale(c);
    z[c].value().derivatives()[q] = scale;
    z[c].derivatives()[q] = AdInner(scale);
    z[c].derivatives()[q].derivatives().setZero();
  }
  vehicle::SingleTrack9Derivative<AdOuter>(ocp_->params(), ocp_->problem().mu_cons, z, z + kNx, f);
  Eigen::Matrix<double, kNc, kNc> H = Eigen::Matrix<double, kNc, kNc>::Zero();
  for (int j = 0; j < kNx; ++j) {
    const double mu = -ocp_->config().dt() * lambda[ly.RowNode(k + 1, j)] / L::kScale[j];
    if (mu == 0.0) continue;
    for (int a = 0; a < kNc; ++a) H.row(a) += mu * f[j].derivatives()[a].derivatives().transpose();
  }
  int e = 0;
  for (int a = 0; a < kNc; ++a)
    for (int b = 0; b <= a; ++b) v[e++] = H(a, b);
  return e;
}

}  // namespace teleopsim::teleop

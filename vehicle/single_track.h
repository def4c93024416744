#pragma once
// The paper's dynamic single-track model with tyre relaxation, eq. (statesDot), templated on
// the scalar so the NMPC can evaluate it with Eigen::AutoDiffScalar (or analytic Jacobians).
//
// 9 states  x = [beta, yaw_rate, yaw, Fy_F, Fy_R, x, y, delta, V]   (NMPC prediction model)
// inputs    u = [delta_dot, a]
// 7 states  x = [beta, yaw_rate, yaw, Fy_F, Fy_R, x, y] with delta and V as parameters, a = 0
//           (the Smith predictor's P', paper Section II-B).
// Parameters: paper Table I (m, Iz, lf, lr, C_alpha, lambda, gamma, C_aero, f_V).
//
// Equations (paper Section II-C), with L = lf + lr, m_F = m lr / L, m_R = m lf / L and
// Vd = max(0.01, V) wherever V divides:
//   beta_dot  = (Fy_F cos(delta) + Fx_F sin(delta) + Fy_R) / (m Vd) - beta a / Vd - yaw_rate
//   r_dot     = ((Fy_F cos(delta) + Fx_F sin(delta)) lf - Fy_R lr) / Iz
//   yaw_dot   = yaw_rate
//   FyF_dot   = V / lambda (zeta_F C_alpha_F alpha_F - Fy_F)          (first-order relaxation)
//   FyR_dot   = V / lambda (zeta_R C_alpha_R alpha_R - Fy_R)
//   x_dot     = V cos(yaw + beta),  y_dot = V sin(yaw + beta)
//   delta_dot = u[kSteerRate],      V_dot = u[kAccel]
//   alpha_F   = atan(tan(delta) - beta - yaw_rate lf / Vd),  alpha_R = atan(-beta + yaw_rate lr / Vd)
//   zeta_A    = sqrt(1 - (Fx_A / (mu_cons m_A g))^2)                        eq. (zeta)
//   Fx_F, Fx_R: eq. (Fxf), piecewise in a (drive on the front axle for a >= 0, braking split
//               by gamma for a < 0).
//
// Smoothing (documented deviations, all needed for the NMPC's exact derivatives):
//  - max(0.01, V) is the smooth max 0.5 (V + 0.01 + sqrt((V - 0.01)^2 + e^2)), e = 1e-3 m/s;
//    it differs from the hard max by at most e/2 = 5e-4 m/s (at V = 0.01) and by
//    e^2 / (4 (V - 0.01)) < 5e-8 m/s above 5 m/s.
//  - eq. (Fxf) jumps at a = 0 (the two branches disagree there by up to ~270 N at the rear
//    axle). The a >= 0 branch is kept exactly for a >= 0 (so the 7-state P' with a = 0 and the
//    9-state model agree) and exactly the a < 0 branch for a <= -accel_blend_mps2; in between
//    the two are blended by the C1 smoothstep s = 3t^2 - 2t^3, t = (a + eps) / eps. Fx only
//    enters through Fx_F sin(delta) and zeta, so the blend changes the dynamics by < 0.1 %.
//    eps = 0.5 m/s^2: with 0.1 m/s^2 the blend's curvature (a jump of ~265 N over 0.1 m/s^2)
//    sits exactly where the NMPC's speed-holding accelerations are (a ~ 0) and made Ipopt cycle
//    (4 of 12 test solves hit 50 iterations); 0.5 m/s^2 converged all (docs/nmpc.md).
//  - the sqrt argument in zeta is floored smoothly at zeta_min^2 (zeta >= ~zeta_min), so zeta
//    stays real and differentiable when |Fx| approaches mu_cons m_A g.
#include <cmath>
#include <string>

#include "vehicle/paper_table1.h"

namespace teleopsim::vehicle {

enum St9 { kBeta = 0, kYawRate, kYaw, kFyF, kFyR, kPosX, kPosY, kDelta, kSpeed, kSt9Size };
enum StInput { kSteerRate = 0, kAccel, kStInputSize };
inline constexpr int kSt7Size = 7;  // the first seven entries of St9 (kBeta .. kPosY)

// Defaults: paper Table I (vehicle/paper_table1.h). A file can give another set
// (LoadSingleTrackParams, vehicle/params/paper_table1_single_track.yaml).
struct SingleTrackParams {
  double m = paper_table1::kMassKg;                                  // [kg]
  double Iz = paper_table1::kYawInertiaKgm2;                         // [kg m^2]
  double lf = paper_table1::kLfM, lr = paper_table1::kLrM;           // CG -> axle [m]
  double C_alpha_f = paper_table1::kCorneringStiffnessFrontNPerRad;  // [N/rad]
  double C_alpha_r = paper_table1::kCorneringStiffnessRearNPerRad;   // [N/rad]
  double relaxation_m = paper_table1::kRelaxationLengthM;            // lambda [m]
  double brake_bias = paper_table1::kBrakeBiasFront;                 // gamma [-]
  double c_aero = paper_table1::kAeroDragNPerMps2;                   // [N/(m/s)^2]
  double f_roll = paper_table1::kRollingResistance;                  // f_V [-]
  double g = 9.81;                                                   // [m/s^2]
  // Numerical guards (see the header comment).
  double v_floor_mps = 0.01;         // paper: max(0.01, V) in denominators
  double v_floor_smooth_mps = 1e-3;  // width e of the smooth max
  double accel_blend_mps2 = 0.5;     // width of the eq. (Fxf) branch blend below a = 0
  double zeta_min = 0.01;            // floor of the friction reduction factor

  // Paper Table I: the member defaults (a named constructor so call sites say which
  // parameter set they mean).
  static SingleTrackParams Paper() { return SingleTrackParams{}; }
  double L() const { return lf + lr; }
  double mF() const { return m * lr / L(); }  // static front-axle mass [kg]
  double mR() const { return m * lf / L(); }  // static rear-axle mass [kg]
  // Programmer-error check (aborts): every value positive/in range.
  void Validate() const;
};

// Reads a single-track parameter file (vehicle/params/paper_table1_single_track.yaml is the
// shipped one): a flat YAML mapping whose keys are spelled like the fields above (m, Iz, lf,
// lr, C_alpha_f, C_alpha_r, relaxation_m, brake_bias, c_aero, f_roll, g: required; the
// numerical guards v_floor_mps, v_floor_smooth_mps, accel_blend_mps2, zeta_min: optional,
// defaults above). Throws teleopsim::InputError(path, field, message) for a missing,
// unknown, repeated, non-numeric or out-of-range field.
SingleTrackParams LoadSingleTrackParams(const std::string& path);

// Quantities of eq. (Fxf), (zeta), (slips) at one state; also used by the NMPC's friction
// ellipse constraint ||(zeta_A C_alpha_A alpha_A, Fx_A)|| / (m_A g) <= mu_cons.
template <class T>
struct SingleTrackTyreTerms {
  T Fx_F, Fx_R;        // longitudinal axle forces [N]
  T zeta_F, zeta_R;    // cornering-stiffness reduction factors [-]
  T alpha_F, alpha_R;  // slip angles [rad]
  T v_den;             // max(0.01, V) (smooth) [m/s]
};

namespace single_track_detail {

// Smooth max(lo, v) of width e: 0.5 (v + lo + sqrt((v - lo)^2 + e^2)).
template <class T>
T SmoothMax(const T& v, double lo, double e) {
  using std::sqrt;
  const T d = v - lo;
  return 0.5 * (v + lo + sqrt(d * d + e * e));
}

// atan for double and for any scalar type T that provides atan via ADL (vehicle/autodiff_atan.h
// declares one for Eigen::AutoDiffScalar, which Eigen 3.4 lacks).
template <class T>
T Atan(const T& z) {
  using std::atan;
  return atan(z);
}

}  // namespace single_track_detail

// Eq. (Fxf) (with the blend described above), (zeta) and (slips).
template <class T>
SingleTrackTyreTerms<T> SingleTrackTyres(const SingleTrackParams& p, double mu_cons, const T& beta,
                                         const T& yaw_rate, const T& delta, const T& V, const T& a) {
  using std::sqrt;
  using std::tan;
  namespace d = single_track_detail;
  const double mF = p.mF(), mR = p.mR();
  SingleTrackTyreTerms<T> t;
  t.v_den = d::SmoothMax(V, p.v_floor_mps, p.v_floor_smooth_mps);
  const T aero = p.c_aero * V * V;
  // a >= 0: the front axle drives the car and the rear rolls.
  const T fx_f_drive = p.m * a + p.f_roll * mR * p.g + aero;
  const T fx_r_drive = T(-p.f_roll * mR * p.g);
  // a < 0: the total braking force split front/rear by gamma.
  const T brake_total = p.m * a + p.f_roll * p.m * p.g + aero;
  const T fx_f_brake = p.brake_bias * brake_total;
  const T fx_r_brake = (1.0 - p.brake_bias) * brake_total;
  if (a >= 0.0) {
    t.Fx_F = fx_f_drive;
    t.Fx_R = fx_r_drive;
  } else if (a <= -p.accel_blend_mps2) {
    t.Fx_F = fx_f_brake;
    t.Fx_R = fx_r_brake;
  } else {
    const T s_in = (a + p.accel_blend_mps2) / p.accel_blend_mps2;  // 0 at -eps, 1 at 0
    const T s = s_in * s_in * (3.0 - 2.0 * s_in);
    t.Fx_F = s * fx_f_drive + (1.0 - s) * fx_f_brake;
    t.Fx_R = s * fx_r_drive + (1.0 - s) * fx_r_brake;
  }
  const T rf = t.Fx_F / (mu_cons * mF * p.g);
  const T rr = t.Fx_R / (mu_cons * mR * p.g);
  const double z2 = p.zeta_min * p.zeta_min;
  t.zeta_F = sqrt(d::SmoothMax(T(1.0 - rf * rf), z2, z2));
  t.zeta_R = sqrt(d::SmoothMax(T(1.0 - rr * rr), z2, z2));
  t.alpha_F = d::Atan(T(tan(delta) - beta - yaw_rate * p.lf / t.v_den));
  t.alpha_R = d::Atan(T(-beta + yaw_rate * p.lr / t.v_den));
  return t;
}

// Paper eq. (statesDot) given the tyre terms t = SingleTrackTyres(x, u) (the NMPC's Hessian
// evaluates those with fewer derivative directions, teleop/nmpc.cc).
template <class T>
void SingleTrack9DerivativeGivenTyres(const SingleTrackParams& p, const T* x, const T* u,
                                      const SingleTrackTyreTerms<T>& t, T* xdot) {
  using std::cos;
  using std::sin;
  const T& beta = x[kBeta];
  const T& r = x[kYawRate];
  const T& delta = x[kDelta];
  const T& V = x[kSpeed];
  const T& a = u[kAccel];
  const T cd = cos(delta), sd = sin(delta);
  const T front_lat = x[kFyF] * cd + t.Fx_F * sd;  // front force normal to the body x axis
  xdot[kBeta] = (front_lat + x[kFyR]) / (p.m * t.v_den) - beta * a / t.v_den - r;
  xdot[kYawRate] = (front_lat * p.lf - x[kFyR] * p.lr) / p.Iz;
  xdot[kYaw] = r;
  xdot[kFyF] = V / p.relaxation_m * (t.zeta_F * p.C_alpha_f * t.alpha_F - x[kFyF]);
  xdot[kFyR] = V / p.relaxation_m * (t.zeta_R * p.C_alpha_r * t.alpha_R - x[kFyR]);
  const T course = x[kYaw] + beta;
  xdot[kPosX] = V * cos(course);
  xdot[kPosY] = V * sin(course);
  xdot[kDelta] = u[kSteerRate];
  xdot[kSpeed] = a;
}

// Paper eq. (statesDot): xdot = f(x, u), x indexed by St9, u by StInput.
template <class T>
void SingleTrack9Derivative(const SingleTrackParams& p, double mu_cons, const T* x, const T* u, T* xdot) {
  const SingleTrackTyreTerms<T> t =
      SingleTrackTyres<T>(p, mu_cons, x[kBeta], x[kYawRate], x[kDelta], x[kSpeed], u[kAccel]);
  SingleTrack9DerivativeGivenTyres<T>(p, x, u, t, xdot);
}

// The Smith predictor's P' (paper Section II-B): the first seven rows of eq. (statesDot) with
// a = 0 and delta, V given (held over the step by the caller).
template <class T>
void SingleTrack7Derivative(const SingleTrackParams& p, double mu_cons, const T* x, T delta, T V, T* xdot) {
  T x9[kSt9Size];
  for (int i = 0; i < kSt7Size; ++i) x9[i] = x[i];
  x9[kDelta] = delta;
  x9[kSpeed] = V;
  const T u[kStInputSize] = {T(0.0), T(0.0)};
  T f9[kSt9Size];
  SingleTrack9Derivative<T>(p, mu_cons, x9, u, f9);
  for (int i = 0; i < kSt7Size; ++i) xdot[i] = f9[i];
}

namespace single_track_detail {

// One classical RK4 step x_next = x + h/6 (k1 + 2 k2 + 2 k3 + k4) of xdot = f(x) (inputs held),
// n states; x and x_next may not alias. k1_given: f(x), if the caller has it already.
template <int n, class T, class F>
void Rk4(const F& f, const T* x, double h, T* x_next, const T* k1_given = nullptr) {
  T k1[n], k2[n], k3[n], k4[n], xs[n];
  if (k1_given != nullptr) {
    for (int i = 0; i < n; ++i) k1[i] = k1_given[i];
  } else {
    f(x, k1);
  }
  for (int i = 0; i < n; ++i) xs[i] = x[i] + (0.5 * h) * k1[i];
  f(xs, k2);
  for (int i = 0; i < n; ++i) xs[i] = x[i] + (0.5 * h) * k2[i];
  f(xs, k3);
  for (int i = 0; i < n; ++i) xs[i] = x[i] + h * k3[i];
  f(xs, k4);
  for (int i = 0; i < n; ++i) x_next[i] = x[i] + (h / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

}  // namespace single_track_detail

// One RK4 step of the 9-state model with u held over [t, t + h].
template <class T>
void SingleTrack9Rk4Step(const SingleTrackParams& p, double mu_cons, const T* x, const T* u, double h,
                         T* x_next) {
  single_track_detail::Rk4<kSt9Size>(
      [&](const T* xs, T* f) { SingleTrack9Derivative<T>(p, mu_cons, xs, u, f); }, x, h, x_next);
}

// One RK4 step of the 7-state P' with delta and V held over the step.
template <class T>
void SingleTrack7Rk4Step(const SingleTrackParams& p, double mu_cons, const T* x, T delta, T V, double h,
                         T* x_next) {
  single_track_detail::Rk4<kSt7Size>(
      [&](const T* xs, T* f) { SingleTrack7Derivative<T>(p, mu_cons, xs, delta, V, f); }, x, h, x_next);
}

}  // namespace teleopsim::vehicle

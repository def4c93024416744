#pragma once
// The paper's dynamic single-track model with tyre relaxation, eq. (statesDot), templated on
// the scalar so the NMPC can evaluate it with Eigen::AutoDiffScalar (or analytic Jacobians).
//
// 9 states  x = [beta, yaw_rate, yaw, Fy_F, Fy_R, x, y, delta, V]   (NMPC prediction model)
// inputs    u = [delta_dot, a]
// 7 states  x = [beta, yaw_rate, yaw, Fy_F, Fy_R, x, y] with delta and V as parameters, a = 0
//           (the Smith predictor's P', paper Section II-B).
// Parameters: paper Table I (m, Iz, lf, lr, C_alpha, lambda, gamma, C_aero, f_V).
// Helper-owned: the templated derivative functions are declared/defined here.

namespace teleopsim::vehicle {

enum St9 { kBeta = 0, kYawRate, kYaw, kFyF, kFyR, kPosX, kPosY, kDelta, kSpeed, kSt9Size };
enum StInput { kSteerRate = 0, kAccel, kStInputSize };
inline constexpr int kSt7Size = 7;

struct SingleTrackParams {
  double m = 1180.0, Iz = 2066.0, lf = 1.515, lr = 1.504;
  double C_alpha_f = 46000.0, C_alpha_r = 46000.0;  // [N/rad]
  double relaxation_m = 0.3;                         // lambda
  double brake_bias = 0.6;                           // gamma
  double c_aero = 0.4;                               // [N/(m/s)^2]
  double f_roll = 0.025;
  double g = 9.81;
};

}  // namespace teleopsim::vehicle

#pragma once
// CruiseController: the vehicle-side PI speed controller with back-calculation (tracking)
// anti-windup and feed-forward (paper Section III: "PI control with tracking windup and
// feed-forward gains to maintain cruise speed").
//
// Inputs:  v_ref [m/s] (>= 0), a_ff [m/s^2] (the NMPC's acceleration, 0 otherwise), measured
//          longitudinal speed v [m/s]. State: integral I [m/s^2]. Output: drive torque at the
//          front axle and total brake torque [N m] (both >= 0).
// Equations, per step dt:
//   e = v_ref - v,  a = a_ff + kp e + I,  a_sat = clamp(a, -a_dec_max, a_acc_max)
//   F = m_eff a_sat + F_res(v),  F_res = f_r m g tanh(v / 0.5 m/s) + C_aero v |v|
//       (feed-forward of the modelled resistances; m_eff includes the wheels' inertia)
//   F >= 0: drive = min(F R_e, T_max(v));  F < 0: brake = min(-F R_e, T_brake_max)
//   a_ach = (F_ach - F_res) / m_eff  (what the actuators deliver: the torques after the
//           drive/brake limits *and* traction control/ABS, fed back through Track)
//   I <- I + dt (ki e + (a_ach - a) / T_t)          (tracking anti-windup)
// Standstill: v_ref ~ 0 and |v| < 0.1 m/s holds the car with the brakes, I reset.
// SafeStop: brake at safe_stop_decel_mps2 (less the resistances) to rest, then hold.
#include "vehicle/params.h"

namespace teleopsim::vehicle {

struct LongitudinalOutput {
  double drive_nm = 0.0;  // front axle, total
  double brake_nm = 0.0;  // all wheels, total
  double accel_cmd_mps2 = 0.0;
};

class CruiseController {
 public:
  CruiseController(const VehicleParams& p, double effective_mass_kg);

  // Command then Track with the command's own (limit-clamped) torques.
  LongitudinalOutput Step(double dt, double v_ref, double a_ff, double v);
  // The two halves: Command computes the torques (no integration); Track integrates with
  // the torques actually applied (after traction control / ABS), so the integral tracks
  // the real actuator output. Call Track once after each Command.
  LongitudinalOutput Command(double v_ref, double a_ff, double v);
  void Track(double dt, double applied_drive_nm, double applied_brake_nm);
  LongitudinalOutput SafeStop(double v);
  void Reset() { integral_ = 0.0; }
  double integral() const { return integral_; }
  // The feed-forward resistance F_res(v) [N].
  double ResistanceForce(double v) const;

 private:
  LongitudinalOutput Hold() const;

  VehicleParams p_;
  double m_eff_;
  double integral_ = 0.0;
  // From the last Command: error, unsaturated acceleration, resistance feed-forward, and
  // whether the integrator runs (false at standstill hold).
  double e_ = 0.0, a_ = 0.0, f_res_ = 0.0;
  bool active_ = false;
};

}  // namespace teleopsim::vehicle

#pragma once
// Actuators between the commands and the plant (paper Section II-C and Section III):
//
// SteerActuator: the road-wheel steer servo.
//   Inputs: target angle (kAngle) or commanded rate (kRate). State: delta. Output: the rate
//   held over the next step, delta_dot.
//   kAngle: delta_dot = clamp(k_servo (clamp(target, +-max) - delta), +-rate_max), and never
//           more than reaches the target in one step (no overshoot).
//   kRate:  delta_dot = clamp(rate_cmd, +-rate_max).
//   Both: delta_dot is cut so delta + delta_dot dt stays within +-max; a non-finite command
//   holds the angle. Hence |delta| <= max
//   and |delta_dot| <= rate_max at every step, whatever the command.
//
// DistributeTorques: front-axle drive through an open differential (equal split) and the
//   brake torque split gamma : (1 - gamma) front : rear, equal left/right.
#include <array>

#include "vehicle/params.h"
#include "vehicle/plant14.h"

namespace teleopsim::vehicle {

class SteerActuator {
 public:
  explicit SteerActuator(const VehicleParams& p);

  // Computes the rate for a step of dt and advances delta by rate * dt. Returns the rate.
  double StepAngle(double dt, double target_rad);
  double StepRate(double dt, double rate_cmd_radps);

  double angle() const { return delta_; }
  double rate() const { return rate_; }
  double max_angle() const { return max_; }
  double max_rate() const { return rate_max_; }

 private:
  double Apply(double dt, double rate);

  double max_, rate_max_, gain_;
  double delta_ = 0.0, rate_ = 0.0;
};

// Per-wheel drive and brake torques (wheel order FL, FR, RL, RR).
struct WheelTorques {
  std::array<double, kNumWheels> drive{}, brake{};
};

// Largest drive torque at the front axle [N m]: min(max_drive_torque_nm, P R_e / V), the
// speed floored at 1 m/s.
double MaxDriveTorque(const VehicleParams& p, double speed_mps);

// drive_nm >= 0 at the front axle (split 1/2 : 1/2), brake_nm >= 0 in total (split by
// brake_bias_front). Both are clamped to the vehicle's limits (max torque, power at speed).
WheelTorques DistributeTorques(const VehicleParams& p, double drive_nm, double brake_nm, double speed_mps);

}  // namespace teleopsim::vehicle

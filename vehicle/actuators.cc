#include "vehicle/actuators.h"

#include <algorithm>
#include <cmath>

#include "common/units.h"

namespace teleopsim::vehicle {

SteerActuator::SteerActuator(const VehicleParams& p)
    : max_(DegToRad(p.steer_max_deg)),
      rate_max_(DegToRad(p.steer_rate_max_deg_s)),
      gain_(p.steer_servo_gain_per_s) {}

double SteerActuator::StepAngle(double dt, double target_rad) {
  // A non-finite target holds the current angle (the limits must hold whatever arrives).
  const double target = std::isfinite(target_rad) ? std::clamp(target_rad, -max_, max_) : delta_;
  const double err = target - delta_;
  double rate = std::clamp(gain_ * err, -rate_max_, rate_max_);
  // No overshoot: never go past the target within the step.
  if (std::abs(rate) * dt > std::abs(err)) rate = err / dt;
  return Apply(dt, rate);
}

double SteerActuator::StepRate(double dt, double rate_cmd_radps) {
  const double rate = std::isfinite(rate_cmd_radps) ? std::clamp(rate_cmd_radps, -rate_max_, rate_max_) : 0.0;
  return Apply(dt, rate);
}

double SteerActuator::Apply(double dt, double rate) {
  // Keep delta + rate dt inside [-max, max]; |rate| only shrinks here.
  const double next = delta_ + rate * dt;
  if (next > max_) rate = std::max(0.0, (max_ - delta_) / dt);
  if (next < -max_) rate = std::min(0.0, (-max_ - delta_) / dt);
  rate_ = rate;
  delta_ = std::clamp(delta_ + rate * dt, -max_, max_);
  return rate_;
}

double MaxDriveTorque(const VehicleParams& p, double speed_mps) {
  // Power limit at the wheels: T <= P R_e / V (floored speed so it is finite at rest).
  const double power_torque =
      p.max_drive_power_w * p.tyre_rolling_radius_m / std::max(std::abs(speed_mps), 1.0);
  return std::min(p.max_drive_torque_nm, power_torque);
}

WheelTorques DistributeTorques(const VehicleParams& p, double drive_nm, double brake_nm, double speed_mps) {
  WheelTorques t;
  const double drive = std::clamp(drive_nm, 0.0, MaxDriveTorque(p, speed_mps));
  const double brake = std::clamp(brake_nm, 0.0, p.max_brake_torque_nm);
  t.drive[kFL] = t.drive[kFR] = 0.5 * drive;  // open differential
  t.brake[kFL] = t.brake[kFR] = 0.5 * p.brake_bias_front * brake;
  t.brake[kRL] = t.brake[kRR] = 0.5 * (1.0 - p.brake_bias_front) * brake;
  return t;
}

}  // namespace teleopsim::vehicle

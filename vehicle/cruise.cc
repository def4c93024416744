#include "vehicle/cruise.h"

#include <algorithm>
#include <cmath>

#include "vehicle/actuators.h"
#include "vehicle/plant14.h"

namespace teleopsim::vehicle {
namespace {
constexpr double kStandstillMps = 0.1;    // below this the car counts as stopped
constexpr double kRefZeroMps = 0.05;      // a reference below this asks for standstill
constexpr double kRollingBlendMps = 0.5;  // tanh blend of the rolling-resistance feed-forward
}  // namespace

CruiseController::CruiseController(const VehicleParams& p, double effective_mass_kg)
    : p_(p), m_eff_(effective_mass_kg) {}

double CruiseController::ResistanceForce(double v) const {
  return p_.rolling_resistance * p_.mass_kg * Plant14::kG * std::tanh(v / kRollingBlendMps) +
         p_.aero_drag_n_per_mps2 * v * std::abs(v);
}

LongitudinalOutput CruiseController::Hold() const {
  LongitudinalOutput out;
  out.brake_nm =
      std::min(p_.max_brake_torque_nm, m_eff_ * p_.safe_stop_decel_mps2 * p_.tyre_rolling_radius_m);
  return out;
}

LongitudinalOutput CruiseController::Command(double v_ref, double a_ff, double v) {
  v_ref = std::max(v_ref, 0.0);
  if (v_ref < kRefZeroMps && std::abs(v) < kStandstillMps && a_ff <= 0.0) {
    integral_ = 0.0;
    active_ = false;
    return Hold();
  }
  active_ = true;
  e_ = v_ref - v;
  a_ = a_ff + p_.cruise_kp_per_s * e_ + integral_;
  const double a_sat = std::clamp(a_, -p_.cruise_max_decel_mps2, p_.cruise_max_accel_mps2);
  f_res_ = ResistanceForce(v);
  const double force = m_eff_ * a_sat + f_res_;
  const double re = p_.tyre_rolling_radius_m;
  LongitudinalOutput out;
  if (force >= 0.0) {
    out.drive_nm = std::min(force * re, MaxDriveTorque(p_, v));
  } else {
    out.brake_nm = std::min(-force * re, p_.max_brake_torque_nm);
  }
  out.accel_cmd_mps2 = a_sat;
  return out;
}

void CruiseController::Track(double dt, double applied_drive_nm, double applied_brake_nm) {
  if (!active_) return;
  const double f_ach = (applied_drive_nm - applied_brake_nm) / p_.tyre_rolling_radius_m;
  const double a_ach = (f_ach - f_res_) / m_eff_;
  integral_ += dt * (p_.cruise_ki_per_s2 * e_ + (a_ach - a_) / p_.cruise_tracking_time_s);
  active_ = false;
}

LongitudinalOutput CruiseController::Step(double dt, double v_ref, double a_ff, double v) {
  const LongitudinalOutput out = Command(v_ref, a_ff, v);
  Track(dt, out.drive_nm, out.brake_nm);
  return out;
}

LongitudinalOutput CruiseController::SafeStop(double v) {
  integral_ = 0.0;
  active_ = false;
  if (std::abs(v) < kStandstillMps) return Hold();
  LongitudinalOutput out;
  const double force = m_eff_ * p_.safe_stop_decel_mps2 - ResistanceForce(std::abs(v));
  out.brake_nm = std::clamp(force * p_.tyre_rolling_radius_m, 0.0, p_.max_brake_torque_nm);
  out.accel_cmd_mps2 = -p_.safe_stop_decel_mps2;
  return out;
}

}  // namespace teleopsim::vehicle

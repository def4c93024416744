// Car: Synchronize (sample environment, actuators, cruise) then Advance (Plant14 RK4).
#include "vehicle/car.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"
#include "vehicle/actuators.h"
#include "vehicle/cruise.h"

namespace teleopsim::vehicle {

double CarState::speed() const { return std::hypot(vx, vy); }
double CarState::beta() const {
  constexpr double kStandstill = 1e-3;  // [m/s] below this the side slip is undefined
  return speed() < kStandstill ? 0.0 : std::atan2(vy, vx);
}

namespace {

// Traction control and ABS (params.h). TCS scales the engine torque by the worse front
// wheel (open differential: equal torques) with factor 1 - (slip - threshold) / band in
// [0, 1]. ABS modulates each wheel's brake with a pressure factor abs[i] in [0, 1] that
// falls while |slip| > threshold and recovers otherwise; inactive (factor 1) below
// abs_min_speed_mps so the car can stop and hold. Slip speed floored at 1 m/s.
void ApplySlipControl(const Plant14& plant, const P14Vector& x, double delta, double dt,
                      std::array<double, kNumWheels>* abs, WheelTorques* t) {
  const VehicleParams& p = plant.params();
  constexpr double kSlipFloorMps = 1.0;
  if (t->drive[kFL] > 0.0 || t->drive[kFR] > 0.0) {
    const double slip = std::max(plant.WheelSlip(x, kFL, delta, kSlipFloorMps),
                                 plant.WheelSlip(x, kFR, delta, kSlipFloorMps));
    const double f = std::clamp(1.0 - (slip - p.tcs_slip_threshold) / p.tcs_slip_band, 0.0, 1.0);
    t->drive[kFL] *= f;
    t->drive[kFR] *= f;
  }
  const bool abs_active = std::abs(x[kVx]) >= p.abs_min_speed_mps;
  for (int i = 0; i < kNumWheels; ++i) {
    double& f = (*abs)[i];
    if (!abs_active || t->brake[i] <= 0.0) {
      f = 1.0;
      continue;
    }
    const double slip = plant.WheelSlip(x, i, delta, kSlipFloorMps);
    f += slip < -p.abs_slip_threshold ? -dt / p.abs_release_time_s : dt / p.abs_apply_time_s;
    f = std::clamp(f, 0.0, 1.0);
    t->brake[i] *= f;
  }
}

}  // namespace

struct Car::Impl {
  Impl(const VehicleParams& p, double x, double y, double yaw, double speed)
      : plant(p), state(plant.Equilibrium(x, y, yaw, speed)), steer(p), cruise(p, plant.EffectiveMass()) {
    PlantInput u;
    plant.Derivative(state, u, 0.0, &scratch, &out);
  }
  Plant14 plant;
  P14Vector state;
  SteerActuator steer;
  CruiseController cruise;
  PlantOutputs out;
  P14Vector scratch{};
  std::array<double, kNumWheels> abs_factor{1.0, 1.0, 1.0, 1.0};
};

Car::Car(const VehicleParams& params, double x, double y, double yaw, double speed_mps)
    : impl_(std::make_unique<Impl>(params, x, y, yaw, speed_mps)) {}
Car::~Car() = default;
Car::Car(Car&&) noexcept = default;
Car& Car::operator=(Car&&) noexcept = default;

bool Car::Step(double dt, const CarCommand& cmd, const Environment& env) {
  // 2 ms at most: the stability argument (docs/vehicle.md) covers h <= 2 ms with margin
  // (RK4 |lambda| h <= 0.38; the traction-control loop gain stays < 1 at 1 ms, < 2 at 2 ms).
  TELEOPSIM_CHECK(dt > 0.0 && dt <= 0.002, "Car::Step: dt must be in (0, 2 ms]");
  Impl& m = *impl_;
  P14Vector& x = m.state;
  const VehicleParams& p = m.plant.params();

  // Synchronize: environment at each contact patch (once per step), actuators, cruise.
  PlantInput u;
  const double c = std::cos(x[kPsi]), s = std::sin(x[kPsi]);
  for (int i = 0; i < kNumWheels; ++i) {
    const double cx = m.plant.corner_x(i), cy = m.plant.corner_y(i);
    u.mu[i] = env.Friction(x[kPx] + c * cx - s * cy, x[kPy] + s * cx + c * cy);
  }
  const Eigen::Vector2d wind = env.Wind(x[kPx], x[kPy]);
  u.wind_x = wind.x();
  u.wind_y = wind.y();

  u.steer = m.steer.angle();
  u.steer_rate = cmd.steer_mode == CarCommand::SteerMode::kAngle ? m.steer.StepAngle(dt, cmd.steer_angle_rad)
                                                                 : m.steer.StepRate(dt, cmd.steer_rate_radps);

  const double v = x[kVx];
  LongitudinalOutput lon;
  if (cmd.brake_to_stop) {
    lon = m.cruise.SafeStop(v);
  } else if (cmd.longitudinal_mode == CarCommand::LongitudinalMode::kTorque) {
    m.cruise.Reset();
    lon.drive_nm = cmd.drive_torque_nm;
    lon.brake_nm = cmd.brake_torque_nm;
  } else {
    lon = m.cruise.Command(cmd.speed_ref_mps, cmd.accel_ff_mps2, v);
  }
  // The engine turns with the driven wheels (open differential: their mean), so its power
  // limit applies at that speed, not at the body's.
  const double wheel_speed = 0.5 * p.tyre_rolling_radius_m * (x[kOmega0] + x[kOmega0 + 1]);  // FL, FR
  WheelTorques t = DistributeTorques(p, lon.drive_nm, lon.brake_nm, std::max(v, wheel_speed));
  ApplySlipControl(m.plant, x, u.steer, dt, &m.abs_factor, &t);
  u.drive_torque = t.drive;
  u.brake_torque = t.brake;
  // Tracking anti-windup on what is really applied (no-op unless Command ran this step).
  double drive_sum = 0.0, brake_sum = 0.0;
  for (int i = 0; i < kNumWheels; ++i) {
    drive_sum += t.drive[i];
    brake_sum += t.brake[i];
  }
  m.cruise.Track(dt, drive_sum, brake_sum);

  // Advance.
  m.plant.Step(dt, u, &x);

  // Outputs at the end of the step (accelerations, tyre forces).
  PlantInput u_end = u;
  u_end.steer = m.steer.angle();
  m.plant.Derivative(x, u_end, 0.0, &m.scratch, &m.out);
  for (double v_i : x) {
    if (!std::isfinite(v_i)) return false;
  }
  return std::isfinite(m.out.ax) && std::isfinite(m.out.ay);
}

CarState Car::State() const {
  const P14Vector& x = impl_->state;
  CarState s;
  s.x = x[kPx];
  s.y = x[kPy];
  s.yaw = x[kPsi];
  s.vx = x[kVx];
  s.vy = x[kVy];
  s.yaw_rate = x[kR];
  s.ax = impl_->out.ax;
  s.ay = impl_->out.ay;
  s.steer = impl_->steer.angle();
  s.steer_rate = impl_->steer.rate();
  return s;
}

const VehicleParams& Car::params() const { return impl_->plant.params(); }
double Car::WheelLoad(int wheel) const {
  TELEOPSIM_CHECK(wheel >= 0 && wheel < kNumWheels, "Car::WheelLoad: wheel index 0..3");
  return impl_->plant.TyreLoad(impl_->state, wheel);
}
double Car::KineticEnergy() const { return impl_->plant.KineticEnergy(impl_->state); }
double Car::MechanicalEnergy() const {
  const P14Vector& x = impl_->state;
  return impl_->plant.KineticEnergy(x) + impl_->plant.PotentialEnergy(x) +
         impl_->plant.TyreDeflectionEnergy(x);
}
const Plant14& Car::plant() const { return impl_->plant; }
const P14Vector& Car::plant_state() const { return impl_->state; }
const PlantOutputs& Car::outputs() const { return impl_->out; }

}  // namespace teleopsim::vehicle

#pragma once
// Car: the 14-dof plant with its steering actuator, FWD powertrain, brakes and PI cruise
// control, stepped at 1 kHz. This is the contract the simulation loop (src/) drives; the
// plant internals live in plant14.h, tyre.h, actuators.h, cruise.h (docs/vehicle.md).
//
// Inputs (held constant over a step): CarCommand; the Environment's friction at the four
//   contact patches and wind at the CG, sampled once at the start of the step.
// State: Plant14's 32 states, the steer angle, the cruise integral, the ABS factors.
// Outputs: CarState (CG pose in the world frame, heading-frame velocities and
//   accelerations, road-wheel steer angle and rate).
// Per tick, Car::Step(dt, cmd, env): Synchronize (environment, SteerActuator, cruise or
//   safe stop or open-loop torques, drive/brake split, traction control/ABS, cruise
//   anti-windup on the applied torques) then Advance (Plant14 RK4 + brake projection).
#include <memory>
#include <string>

#include "vehicle/environment.h"
#include "vehicle/params.h"
#include "vehicle/plant14.h"

namespace teleopsim::vehicle {

struct CarCommand {
  enum class SteerMode { kAngle, kRate };
  SteerMode steer_mode = SteerMode::kAngle;
  double steer_angle_rad = 0.0;   // kAngle: road-wheel angle target; actuator rate-limits to it
  double steer_rate_radps = 0.0;  // kRate: commanded road-wheel steer rate (clamped to limit)
  double speed_ref_mps = 0.0;     // cruise PI speed reference
  double accel_ff_mps2 = 0.0;     // feed-forward longitudinal acceleration (NMPC's a), 0 otherwise
  bool brake_to_stop = false;     // safe stop: cruise disabled, brakes at params.safe_stop_decel
  // Open-loop longitudinal input for validation manoeuvres (coast-down, fixed torque):
  // kTorque bypasses the cruise controller and applies these torques (clamped to limits).
  enum class LongitudinalMode { kCruise, kTorque };
  LongitudinalMode longitudinal_mode = LongitudinalMode::kCruise;
  double drive_torque_nm = 0.0;  // kTorque: front-axle drive torque (>= 0)
  double brake_torque_nm = 0.0;  // kTorque: total brake torque (>= 0), split by brake bias
};

struct CarState {
  double x = 0, y = 0, yaw = 0;  // CG position [m] and yaw [rad], world frame (x east, CCW)
  double vx = 0, vy = 0;         // CG velocity in the body frame [m/s]
  double yaw_rate = 0;           // [rad/s]
  double ax = 0, ay = 0;         // CG acceleration in the body frame [m/s^2] (incl. centripetal)
  double steer = 0;              // road-wheel steer angle [rad]
  double steer_rate = 0;         // [rad/s]
  double speed() const;          // |v| [m/s]
  double beta() const;           // side-slip angle atan2(vy, vx) [rad], 0 at standstill
};

class Car {
 public:
  // Starts at rest on flat road (static equilibrium: suspension pre-loaded, no transient),
  // CG at (x, y), heading yaw, moving at speed_mps along its heading (wheels spinning to match).
  Car(const VehicleParams& params, double x, double y, double yaw, double speed_mps);
  ~Car();
  Car(Car&&) noexcept;
  Car& operator=(Car&&) noexcept;

  // Advance by dt (normally 1 ms; at most 2 ms, else a programmer-error abort). Returns
  // false if the state became non-finite (the caller records outcome "non_finite_state"
  // and stops the run).
  bool Step(double dt, const CarCommand& cmd, const Environment& env);

  CarState State() const;
  const VehicleParams& params() const;

  // Diagnostics for validation tests and plots.
  double WheelLoad(int wheel) const;  // vertical tyre force [N], wheel 0 FL, 1 FR, 2 RL, 3 RR
  double KineticEnergy() const;       // body + wheel spin [J]
  // Kinetic + potential (springs, bars, tyres, gravity; 0 at rest) + tyre deflection [J].
  double MechanicalEnergy() const;
  const Plant14& plant() const;
  const P14Vector& plant_state() const;
  // Tyre forces and accelerations at the current state (last Step's end).
  const PlantOutputs& outputs() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace teleopsim::vehicle

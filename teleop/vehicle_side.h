#pragma once
// VehicleSide: what runs on the car in one mode, a block of the loop's diagram
// (docs/architecture.md, "The loop as a diagram"). Ports:
//
//   Input  (uplink):  every UplinkMessage the uplink delivers, oldest first: OnMessage.
//   Input  (local):   the car's own, undelayed state at its update instants: Update.
//   Output (plant):   the actuator command held until it changes: Actuation().
//   Event:            a periodic update every UpdatePeriod() (0: none), at t = k * period,
//                     after the tick's uplink messages (the loop's phase 4).
//
// Implementations (made by the mode factory, src/sim/modes.h):
//   SteerVehicleSide  nodelay, delayed, smith: the last steer command and speed reference,
//                     through the car's steer actuator and cruise PI (vehicle::Car).
//   SrptVehicleSide   srpt: the NMPC at 50 Hz on the local state, tracking the latest
//                     reference pose (teleop::SrptController; its fallback and safe stop).
#include <memory>
#include <optional>
#include <string>

#include "common/sim_time.h"
#include "teleop/messages.h"
#include "teleop/srpt_controller.h"
#include "vehicle/car.h"

namespace teleopsim::teleop {

// What the NMPC of a vehicle side did in one run (summary.json's "nmpc" block).
struct NmpcReport {
  NmpcStats stats;
  std::string kkt_solver;  // "riccati" or "mumps" (docs/nmpc.md)
};

class VehicleSide {
 public:
  virtual ~VehicleSide() = default;
  virtual const char* Name() const = 0;  // the implementation, for the printed diagram
  virtual void OnMessage(SimTime now, const UplinkMessage& message) = 0;
  virtual SimTime UpdatePeriod() const { return 0; }
  virtual void Update(SimTime now, const vehicle::CarState& local) {}
  virtual const vehicle::CarCommand& Actuation() const = 0;
  virtual std::optional<NmpcReport> Nmpc() const { return std::nullopt; }
};

// Applies SteerCommands as they arrive: steer angle target and cruise speed reference.
//   State: the held CarCommand (kAngle), initially steer 0 at the start speed.
class SteerVehicleSide final : public VehicleSide {
 public:
  explicit SteerVehicleSide(double initial_speed_ref_mps);
  const char* Name() const override { return "SteerVehicleSide"; }
  void OnMessage(SimTime now, const UplinkMessage& message) override;
  const vehicle::CarCommand& Actuation() const override { return command_; }

 private:
  vehicle::CarCommand command_;
};

// SRPT's vehicle side: poses go to the controller; every update period the NMPC solves on
// the local state and its first interval becomes the held command (kRate).
class SrptVehicleSide final : public VehicleSide {
 public:
  SrptVehicleSide(std::unique_ptr<SrptController> controller, double initial_speed_ref_mps);
  const char* Name() const override { return "SrptVehicleSide"; }
  void OnMessage(SimTime now, const UplinkMessage& message) override;
  SimTime UpdatePeriod() const override { return period_; }
  void Update(SimTime now, const vehicle::CarState& local) override;
  const vehicle::CarCommand& Actuation() const override { return command_; }
  std::optional<NmpcReport> Nmpc() const override;
  const SrptController& controller() const { return *controller_; }

 private:
  std::unique_ptr<SrptController> controller_;
  SimTime period_;
  vehicle::CarCommand command_;
};

}  // namespace teleopsim::teleop

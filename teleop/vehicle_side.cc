#include "teleop/vehicle_side.h"

#include <utility>

#include "common/errors.h"

namespace teleopsim::teleop {

SteerVehicleSide::SteerVehicleSide(double initial_speed_ref_mps) {
  command_.steer_mode = vehicle::CarCommand::SteerMode::kAngle;
  command_.speed_ref_mps = initial_speed_ref_mps;
}

void SteerVehicleSide::OnMessage(SimTime, const UplinkMessage& message) {
  const auto* c = std::get_if<SteerCommand>(&message);
  TELEOPSIM_CHECK(c != nullptr, "SteerVehicleSide received a pose: the mode factory paired the wrong blocks");
  command_.steer_angle_rad = c->steer_rad;
  command_.speed_ref_mps = c->speed_ref_mps;
  command_.accel_ff_mps2 = c->accel_mps2;
}

SrptVehicleSide::SrptVehicleSide(std::unique_ptr<SrptController> controller, double initial_speed_ref_mps)
    : controller_(std::move(controller)) {
  TELEOPSIM_CHECK(controller_ != nullptr, "SrptVehicleSide needs a controller");
  period_ = FromSeconds(controller_->UpdatePeriodS());
  TELEOPSIM_CHECK(period_ > 0 && period_ % kPlantTick == 0, "SRPT update period must be whole plant ticks");
  // Until the first update (at t = 0) the car holds its start: straight ahead at V_ref.
  command_.steer_mode = vehicle::CarCommand::SteerMode::kAngle;
  command_.speed_ref_mps = initial_speed_ref_mps;
}

void SrptVehicleSide::OnMessage(SimTime now, const UplinkMessage& message) {
  const auto* p = std::get_if<PoseCommand>(&message);
  TELEOPSIM_CHECK(p != nullptr,
                  "SrptVehicleSide received a steer command: the mode factory paired the wrong blocks");
  controller_->OnPose(now, *p);
}

void SrptVehicleSide::Update(SimTime now, const vehicle::CarState& local) {
  command_ = controller_->Update(now, local);
}

std::optional<NmpcReport> SrptVehicleSide::Nmpc() const {
  return NmpcReport{controller_->Stats(), controller_->KktSolverName()};
}

}  // namespace teleopsim::teleop

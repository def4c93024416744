#pragma once
// Packets exchanged between the vehicle and the control station. Every packet carries the
// time it was sent (for frames: the capture time stamp, paper Section II-A), so the
// receiver knows its downlink delay tau2 = arrival - capture.
#include <variant>

#include "common/sim_time.h"
#include "teleop/srpt_defaults.h"
#include "teleop/street.h"

namespace teleopsim::teleop {

// Downlink, vehicle -> station, 30 fps (the "image frame" with its pose telemetry).
struct StateFrame {
  SimTime capture_time = 0;       // [us]
  double x = 0, y = 0, yaw = 0;   // CG pose, world frame
  double speed = 0;               // [m/s]
  double beta = 0, yaw_rate = 0;  // for the Smith predictor's P' initial state
  double steer = 0;               // road-wheel angle [rad]
  StreetView street;              // road users and the signal/yield ahead (teleop/street.h)
};

// Uplink, station -> vehicle, 30 Hz: steer command (nodelay, delayed, smith modes).
struct SteerCommand {
  SimTime send_time = 0;
  double steer_rad = 0;      // road-wheel angle target
  double speed_ref_mps = 0;  // cruise speed reference
  // The operator's acceleration (the pedal): the cruise PI's feed-forward around the speed
  // reference; 0 with the cruise operator (teleop/traffic_operator.h).
  double accel_mps2 = 0;
};

// Uplink, station -> vehicle, 30 Hz: reference pose (srpt mode, paper Section II-C).
struct PoseCommand {
  SimTime send_time = 0;
  double x = 0, y = 0, yaw = 0;  // target pose, world frame
  double speed_ref_mps = 0;
  double mu_cons = kDefaultMuCons;  // conservative friction the operator assigns
};

// The uplink port's type: one message per command tick, whichever kind the mode's station
// sends (a steer command or a reference pose). The vehicle side of the mode knows which.
using UplinkMessage = std::variant<SteerCommand, PoseCommand>;

inline SimTime SendTime(const UplinkMessage& m) {
  return std::visit([](const auto& c) { return c.send_time; }, m);
}

}  // namespace teleopsim::teleop

#pragma once
// StreetView: what the vehicle's camera shows of the street at one instant, carried whole in
// every downlink frame (teleop/messages.h StateFrame::street) and time-stamped with the
// frame's capture time (docs/operators.md, "Driving in traffic").
//
//   users   the road users within the perception range of the ego's CG (vehicles and, where
//           the network has them, pedestrians): id, footprint centre pose, speed, size;
//   signal  the next traffic signal on the ego's route (SUMO's next-TLS of the ego):
//           its state letter and the distance from the ego's front bumper to its stop line;
//   yield   the next junction on the route where the ego's link has no priority (SUMO's
//           link priority of the ego's connection), with the distance to its stop line and
//           the vehicles approaching it on lanes that have priority over the ego (SUMO's
//           lane foes; a lane whose every link shows red is skipped: its signal holds them),
//           each with its distance to the junction and speed, and those already on a
//           junction-internal foe lane.
// The station works only from received frames; the loop's safety metrics read the same
// view of the true street at the same instants (src/sim/loop.h).
#include <optional>
#include <string>
#include <vector>

namespace teleopsim::teleop {

enum class RoadUserKind { kVehicle, kPedestrian };

struct RoadUser {
  std::string id;
  RoadUserKind kind = RoadUserKind::kVehicle;
  double x = 0, y = 0, yaw = 0;  // footprint centre [m], heading CCW from east [rad]
  double speed_mps = 0;
  double length_m = 0, width_m = 0;
};

struct SignalAhead {
  std::string tls_id;
  char state = 'G';       // SUMO link state: r red, y amber, g/G green, o/O off, u red-amber
  double distance_m = 0;  // ego front bumper to the stop line [m]
  bool IsRed() const { return state == 'r' || state == 'u'; }
  bool IsAmber() const { return state == 'y' || state == 'Y'; }
};

struct YieldAhead {
  std::string junction_id;
  double distance_m = 0;  // ego front bumper to the stop line of the minor link [m]
  struct Foe {
    std::string id;
    double distance_m = 0;  // front bumper to the end of its approach lane (the junction) [m]
    double speed_mps = 0;
    bool in_junction = false;  // already on a junction-internal foe lane
  };
  std::vector<Foe> foes;
};

struct StreetView {
  std::vector<RoadUser> users;
  std::optional<SignalAhead> signal;
  std::optional<YieldAhead> yield;
};

}  // namespace teleopsim::teleop

#pragma once
// StreetPerception: what the ego's camera shows of the SUMO street after a traffic step, as a
// teleop::StreetView (teleop/street.h). The bridge runs it once per SUMO step; the loop copies
// the latest view into every downlink frame it captures and scores the run's safety on it.
//
//   users   background vehicles (already read by the bridge every step) and pedestrians
//           (SUMO persons, where the demand has any) whose centre is within range_m of the
//           ego's CG: only those near the ego are kept.
//   signal  the first entry of SUMO's next-TLS list of the ego (Vehicle::getNextTLS: the
//           signals on its route ahead, with the distance from its front bumper to each stop
//           line) if within range_m.
//   yield   the next junction on the route (from the route centre line: approach lane A,
//           junction-internal via lanes, exit lane B) whose stop line is at most range_m ahead
//           of the front bumper, when the link A -> B has no priority now (Lane::getLinks'
//           hasPrio, which for a signal follows its state: 'g' permissive green yields, 'G'
//           does not). Its foes are the vehicles on the incoming lanes whose links have right
//           of way over A -> B (Lane::getFoes, static per junction, cached) within
//           foe_range_m of the junction, and the vehicles on the junction-internal lanes
//           crossing the ego's via lane (Lane::getInternalFoes), marked in_junction.
// Per step this costs: one distance test per background vehicle, one getNextTLS, one
// getPersonIDList, and only near a minor link a getLinks plus one vehicle list per foe lane
// (bench: `teleopsim bench run` reports the perception share; docs/operators.md).
#include <string>
#include <unordered_map>
#include <vector>

#include "src/sumo/network.h"
#include "src/sumo/traffic.h"
#include "teleop/street.h"

namespace teleopsim::sumo {

class Backend;

class StreetPerception {
 public:
  struct Config {
    double range_m = 80.0;       // users, signal and yield junction within this of the ego
    double foe_range_m = 100.0;  // foe vehicles within this of the junction
    bool enabled = true;         // false: no view (the co-simulation benchmark's baseline)
  };
  // One junction crossing of the route: approach lane, first via lane, exit lane.
  struct Crossing {
    std::string junction_id, from_lane, via_lane, to_lane;
    double stop_s = 0;  // arc length of the stop line (end of the approach lane) [m]
  };

  StreetPerception(Config config, Backend& api, const RouteCentreLine& centre_line, std::string ego_id);

  // The view after a step: ego CG pose and front-bumper arc length at the step, and the
  // background vehicles the bridge read after it.
  teleop::StreetView Perceive(const PlanarPose& ego_cg, double ego_front_s,
                              const std::vector<BackgroundVehicle>& vehicles);
  const std::vector<Crossing>& Crossings() const { return crossings_; }

 private:
  Config config_;
  Backend& api_;
  std::string ego_id_;
  std::vector<Crossing> crossings_;
  std::unordered_map<std::string, std::vector<std::string>> foe_lanes_;      // by from_lane->to_lane
  std::unordered_map<std::string, std::vector<std::string>> internal_foes_;  // by via lane
  std::unordered_map<std::string, std::pair<double, double>> person_sizes_;
};

}  // namespace teleopsim::sumo

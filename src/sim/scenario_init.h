#pragma once
// `teleopsim scenario init`: a runnable scenario from any SUMO network and two edges.
//
// What it decides, and how (docs/networks.md, "Scenarios from your own network"):
//  - the route: SUMO's own router (Simulation::findRoute for a passenger car) from --from
//    through every --via to --to, so it is the route SUMO would drive;
//  - the lanes: `lane: passenger`, the rightmost lane that allows passenger cars on each edge
//    (sumo::PlanLanes): no sidewalk, bike or bus lane; lane changes only where no connected
//    sequence of such lanes exists;
//  - the sections: one per junction the route crosses where the ego turns (more than 30 deg),
//    meets a signal, or yields (a minor link, or foes crossing its junction lane), from 20 m
//    before the junction to 20 m after it, named after the junction; overlapping ones merge;
//  - the warm-up: measured, SUMO run alone on the demand (1 s steps) until the number of
//    vehicles in the network stops growing (less than 5 % more over 60 s), at most 900 s;
//  - the reference: smoothed in a 0.5 m tube, widened in steps of 0.25 m up to 1.5 m until
//    its curvature stays within 2 % of the car's turning-circle bound (a corner tighter than
//    the car needs the car to swing out of the lane centre); the header states the tube;
//  - demand on request: SUMO's randomTrips.py + duarouter at a stated seed and period.
// Every problem with the input is an InputError naming the option or file.
#include <string>
#include <vector>

#include "src/sumo/network.h"
#include "teleop/reference_smoothing.h"

namespace teleopsim::sim {

struct InitRequest {
  std::string sumocfg;  // either this, or net_file (+ demand, additional)
  std::string net_file;
  std::vector<std::string> demand_files, additional_files;
  std::string from, to;
  std::vector<std::string> via;
  double speed_kmh = 30.0;
  std::string vehicle_file;          // "" = the shipped small_fwd_car.yaml
  std::string out_file;              // the scenario written
  double random_trips_period_s = 0;  // > 0: generate demand with randomTrips.py
  std::uint64_t random_trips_seed = 42;
  double random_trips_end_s = 3600;
};

struct InitSection {
  std::string id, name, kind;
  double start_m = 0, end_m = 0;
};

struct InitResult {
  std::string yaml;  // the scenario text written to out_file
  std::vector<std::string> edges;
  sumo::LanePlan lanes;
  std::vector<InitSection> sections;
  double length_m = 0;
  double warmup_s = 0;
  int peak_vehicles = 0;             // in the warm-up measurement
  std::string random_trips_file;     // the generated demand, if any
  int signals = 0;                   // signalised junctions on the route
  teleop::ReferenceQuality quality;  // the tube reference against the lane centre line
  double tube_m = 0.5;               // the tube it was smoothed in (widened where 0.5 m is too tight)
};

// Builds the scenario and writes it (and the generated demand) next to out_file. `progress`
// gets one line per phase (may be null).
InitResult InitScenario(const InitRequest& request, void (*progress)(const std::string&) = nullptr);

// "$SUMO_HOME/..." for a path inside $SUMO_HOME, else the path relative to the directory of
// `scenario_file` (or absolute when that is shorter to state).
std::string PathForScenario(const std::string& path, const std::string& scenario_file);

}  // namespace teleopsim::sim

#pragma once
// Scenario: everything one teleoperation study needs, loaded from one YAML file and
// validated in one place (LoadScenario). The schema, with every field, unit and default, is
// documented in scenarios/README.md; errors name the file and the field, e.g.
// "scenarios/x.yaml: sections[2].end_m: must be greater than start_m (120 <= 150)".
// Paths inside a scenario may name environment variables ($VAR or ${VAR}, e.g.
// $SUMO_HOME/tools/game/DRT/osm.net.xml), expanded first; then a relative path is relative
// to the scenario file.
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/choices.h"
#include "src/sumo/network.h"
#include "src/sumo/scripted_events.h"
#include "teleop/delay.h"
#include "teleop/link_impairments.h"
#include "teleop/srpt_defaults.h"
#include "teleop/traffic_operator.h"

namespace teleopsim::sim {

// Lateral-offset profile added to the lane centre line inside a section (left positive).
struct Maneuver {
  enum class Type { kNone, kDoubleLaneChange, kSlalom };
  Type type = Type::kNone;
  double begin_m = 0.0;  // start of the profile, from the section start [m]
  // double lane change: ramp over ramp_m to offset_m, hold hold_m, ramp back over ramp_m.
  double offset_m = 3.5, ramp_m = 15.0, hold_m = 15.0;
  // slalom: amplitude_m * (1 - cos(2 pi u / wavelength_m)) for `cycles` periods: swings
  // between 0 and 2 amplitude_m, zero slope at both ends (continuous heading).
  double amplitude_m = 1.2, wavelength_m = 24.0;
  int cycles = 3;
  double Offset(double u) const;  // u: metres from the profile start
  double Length() const;
};

struct Section {
  std::string id, name,
      kind;  // kind: cornering, double_lane_change, low_adhesion, crosswind, slalom, straight, urban
  double start_m = 0, end_m = 0;            // along the lane centre line of the ego route [m]
  double mu_cons = teleop::kDefaultMuCons;  // conservative friction the operator assigns (SRPT)
  Maneuver maneuver;
};

// Friction patch: a band along the route (start_m..end_m, |lateral| <= half_width_m) or a
// polygon in world coordinates; mu blends linearly to the base value over blend_m.
struct FrictionPatch {
  double mu = 0.3;
  double start_m = 0, end_m = 0, half_width_m = 8.0;
  std::vector<Eigen::Vector2d> polygon;  // if non-empty, used instead of the band
  double blend_m = 2.0;
};

// Wind zone: uniform wind inside a band or polygon, blended over blend_m at its edges.
struct WindZone {
  double speed_kmh = 100.0;
  double from_deg = 315.0;  // compass direction the wind blows FROM (0 = north, 90 = east)
  double start_m = 0, end_m = 0, half_width_m = 15.0;
  std::vector<Eigen::Vector2d> polygon;
  double blend_m = 5.0;
  Eigen::Vector2d Velocity() const;  // air velocity in the world frame [m/s]
};

struct LinkConfig {
  teleop::DelaySpec uplink, downlink;
  // network.<direction>.loss and .jitter (teleop/link_impairments.h); none by default, as the
  // paper observed on its stable link.
  teleop::LossSpec uplink_loss, downlink_loss;
  teleop::JitterSpec uplink_jitter, downlink_jitter;
  double frame_rate_hz = 30.0;    // downlink state frames
  double command_rate_hz = 30.0;  // uplink commands / poses
  struct Outage {
    LinkDirection direction = LinkDirection::kBoth;
    double from_s = 0, to_s = 0;
  };
  std::vector<Outage> outages;
};

// The operator parameters a scenario starts from: the traffic law with its stated defaults.
inline teleop::TrafficOperatorParams TrafficOperatorDefaults() {
  teleop::TrafficOperatorParams p;
  p.law = Longitudinal::kTraffic;
  return p;
}

// One `teleopsim run --set KEY=VALUE`: KEY a path into the scenario YAML
// ("network.downlink.mu_ms", "sections[F].maneuver.wavelength_m"), VALUE a YAML scalar put
// there before the scenario is read (src/sim/scenario_override.h).
struct ScenarioOverride {
  std::string key, value;
};

struct Scenario {
  std::string file;                         // the YAML it came from
  std::vector<ScenarioOverride> overrides;  // applied to it, in order (summary.json "overrides")
  std::string name;
  std::uint64_t seed = 1;
  // SUMO
  std::string net_file;
  std::vector<std::string> demand_files;  // a .sumocfg's route files, then sumo.demand
  // A .sumocfg's additional files, then sumo.additional; those that only define SUMO outputs
  // are left out (sumo/sumo_inputs.h CheckSumoInputs, noted in sumo_notes).
  std::vector<std::string> additional_files;
  std::string sumo_config_file;  // sumo.config: the .sumocfg read ("" without one)
  // The .sumocfg's <processing> and <routing> options as SUMO arguments, less those that
  // sumo.options sets too (sumo.options wins); passed before sumo_options.
  std::vector<std::string> sumo_config_options;
  // What teleopsim did with the SUMO inputs (parts of the .sumocfg not carried over, additional
  // files left out, outputs SUMO will write), one line each, for the run's OUT/sumo.log.
  std::vector<std::string> sumo_notes;
  double sumo_step_s = 0.02;
  double sumo_warmup_s = 0.0;             // SUMO runs this long without the ego first (fills the network)
  std::vector<std::string> sumo_options;  // sumo.options
  // Actions on named background vehicles at run times (sumo/scripted_events.h), in at_s order.
  std::vector<sumo::ScriptedEvent> scripted_events;
  // Ego
  std::string vehicle_file;
  // The single-track model of the station's Smith predictor and of the SRPT NMPC: a file
  // (vehicle::LoadSingleTrackParams), or "" for the paper's Table I.
  std::string controller_model_file;
  // ego.plant_cornering_stiffness_scale: the plant's tyre cornering stiffness (pky1) times this,
  // the controllers' model unchanged (docs/vehicle.md, "Plant and model"): 1 = the shipped
  // tyres (94 kN/rad per axle, twice Table I's), 0.488 = Table I's 46 kN/rad per axle.
  double plant_cornering_stiffness_scale = 1.0;
  std::vector<std::string> route_edges;
  sumo::LaneChoice route_lane;  // ego.route.lane: index, one per edge, or a vehicle class
  double start_m = 5.0;         // initial position along the reference
  std::optional<double> end_m;  // finish line along the reference (default: length - 15 m)
  double reference_spacing_m = 0.25;
  double reference_smoothing_m = 4.0;  // moving_average: the window
  ReferenceMethod reference_method = ReferenceMethod::kMovingAverage;
  double reference_tube_m = 0.5;  // tube: the reference stays this close to the lane centre [m]
  // Speeds
  double speed_kmh = 20.0;
  std::map<Mode, double> mode_speed_kmh;  // per-mode override, e.g. delayed: 12
  // Study
  std::vector<Section> sections;
  double base_mu = 1.0;  // road friction outside patches
  std::vector<FrictionPatch> friction;
  std::vector<WindZone> wind;
  LinkConfig link;
  // Operators and vehicle controller
  double stanley_k = 0.7;
  // The operator's longitudinal law and its parameters (operator.*; teleop/traffic_operator.h).
  // Default: traffic; the paper track sets cruise so that its conditions stay the paper's.
  teleop::TrafficOperatorParams longitudinal = TrafficOperatorDefaults();
  double perception_range_m = 80.0;  // the camera's range: road users, signal, yield junction
  bool signal_priority = false;      // sumo.signal_priority: pre-empt signals for the ego
  // vehicle_side.aeb: automatic emergency braking on local sensing (src/sim/loop.h LoopBlocks::Aeb).
  bool aeb = false;
  double aeb_ttc_s = 1.0;
  double srpt_horizon_s = 1.0;
  double srpt_pose_timeout_s = 1.0;
  // NMPC cost convention (teleop::NmpcConfig::stage_cost_times_dt): "sum" = eq. (cost0) as
  // written, stage terms summed; "acados" = stage terms times h, as acados solves it.
  CostScaling srpt_cost_scaling = CostScaling::kAcados;
  SmithFormChoice smith_form = SmithFormChoice::kSe2;  // smith.form (docs/operators.md: why not paper)
  // Who solves Ipopt's KKT systems (teleop::NmpcKkt = KktSolver): "riccati" (stage-wise, the default;
  // the same iterations as MUMPS, 2.4x faster) or "mumps" (Ipopt's own path, to cross-check).
  KktSolver srpt_kkt_solver = KktSolver::kRiccati;
  // Who solves the NMPC (teleop::NmpcSolver): "ipopt" (the default) or "rti", one Gauss-Newton SQP
  // step per update (docs/nmpc.md, "Real-time iteration solver"); srpt.solver.
  NmpcSolverKind srpt_solver = NmpcSolverKind::kIpopt;
  // The NMPC's deceleration bound a_min = -decel_max_per_mu * mu_cons (paper: 4, i.e.
  // a in [-4 mu, mu] m/s^2); srpt.decel_max_per_mu.
  double srpt_decel_max_per_mu = 4.0;
  // End conditions
  double left_road_m = 4.0;  // |lateral deviation| beyond which the ego has left the road
  bool stop_on_collision = true;
  double max_time_s = 0.0;  // 0: 3 x (route length / speed) + 30 s

  double SpeedKmh(Mode mode) const;
};

// Throws InputError(file, field, message) on any problem; never returns a half-read scenario.
// The overrides are applied to the YAML tree first (ApplyOverride), so a bad value fails the
// same checks as in the file; a KEY whose field the scenario then does not read (another
// delay model's parameter, a key of no block) is an InputError too.
Scenario LoadScenario(const std::string& path, const std::vector<ScenarioOverride>& overrides = {});

// SRPT settings shared by the scenario loader and `teleopsim run`'s overrides. The NMPC runs
// every teleop::kNmpcPeriodS (teleop/srpt_defaults.h, 50 Hz), which is also its interval,
// so N = horizon / teleop::kNmpcPeriodS.
// Why horizon_s is unusable ("" if it is usable): outside [0.1, 5] s or not whole intervals.
std::string SrptHorizonProblem(double horizon_s);

}  // namespace teleopsim::sim

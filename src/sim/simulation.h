#pragma once
// One scenario, one mode, one run. All four modes run on the same World (reference,
// environment, network), the same plant and the same seed. RunMode builds the mode's
// diagram (src/sim/modes.h), starts SUMO with the ego at the start pose, runs the loop
// (src/sim/loop.h: blocks, ports, schedule table, phase order) and turns its record into a
// RunResult with per-section metrics.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/choices.h"
#include "src/sim/environment_field.h"
#include "src/sim/loop.h"
#include "src/sim/metrics.h"
#include "src/sim/safety.h"
#include "src/sim/scenario.h"
#include "src/sumo/network.h"
#include "teleop/human_station.h"
#include "teleop/path.h"
#include "teleop/srpt_controller.h"
#include "vehicle/params.h"
#include "vehicle/single_track.h"

namespace teleopsim::sim {

using teleopsim::Mode;  // common/choices.h
inline constexpr Mode kAllModes[] = {Mode::kNoDelay, Mode::kDelayed, Mode::kSmith, Mode::kSrpt};
inline const char* ModeName(Mode m) { return ChoiceName(kModeNames, m); }
inline std::optional<Mode> ParseMode(const std::string& s) { return ParseChoice(kModeNames, s); }

struct LaneGeometry {
  std::string id, edge_id;
  int index = 0;  // lane index within its edge, 0 = rightmost
  std::vector<Eigen::Vector2d> shape;
  double width_m = 3.2;
  bool internal = false;
};

// Everything the modes share, built once per scenario.
struct World {
  Scenario scenario;
  vehicle::VehicleParams vehicle;
  // The single-track model the station's predictor and the NMPC use: the paper's Table I,
  // or the scenario's ego.controller_model file.
  vehicle::SingleTrackParams controller_model = vehicle::SingleTrackParams::Paper();
  teleop::ReferencePath centre_line;   // lane centre line of the ego route
  teleop::ReferencePath reference;     // centre line + section manoeuvres: what is tracked
  std::vector<SectionRange> sections;  // ranges mapped onto the reference
  std::unique_ptr<ScenarioEnvironment> environment;
  std::vector<LaneGeometry> lanes;  // the network, for rendering
  double start_s = 0, end_s = 0;    // along the reference
  // Section index at reference distance s, -1 outside every section.
  int SectionAt(double s) const;
};

// Loads the vehicle, reads the network through SUMO, builds the reference and environment.
World BuildWorld(const Scenario& scenario);

// The lane centre line the ego follows, from the route's lane shapes (ego.reference): a
// moving average, or smoothed in a tube with its curvature bounded by the car's turning circle
// (docs/networks.md, "Smoothing the reference on real networks").
teleop::ReferencePath BuildReferenceLine(const sumo::RouteCentreLine& line, const Scenario& sc,
                                         const vehicle::VehicleParams& vehicle);
// The tube method's curvature bound: 1 / (1.08 R_min), R_min = L / tan(steer_max) [1/m].
double ReferenceCurvatureBound(const vehicle::VehicleParams& vehicle);
inline const char* ReferenceMethodName(ReferenceMethod m) { return ChoiceName(kReferenceMethodNames, m); }

struct SectionResult {
  SectionRange range;
  RangeMetrics metrics;
};

// `drive`'s pacing, measured (metrics.json "realtime"; src/drive/pacer.h measures it).
// A deadline is a command instant t: due at wall time start + t; its lateness is how far past
// it the loop reached it (0 when on time).
struct RealtimeStats {
  long deadlines = 0;  // command instants paced
  long missed = 0;     // of those, reached more than 1 ms late
  double late_p50_ms = 0, late_p99_ms = 0, late_max_ms = 0;
  long frames_shown = 0;   // window frames drawn
  double display_fps = 0;  // frames_shown / wall time of the loop
  double wall_s = 0;       // the paced loop's wall time
};

struct RunResult {
  Mode mode = Mode::kNoDelay;
  double speed_kmh = 0;
  Outcome outcome = Outcome::kFinished;
  bool completed = false;
  double sim_s = 0, wall_s = 0;
  int collisions = 0;
  std::vector<TrajectorySample> trajectory;
  std::vector<Event> events;
  std::vector<SectionResult> sections;
  RangeMetrics overall;
  SafetyMetrics safety;  // from the trajectory and events (src/sim/safety.h)
  std::optional<teleop::NmpcStats> nmpc;
  CostScaling nmpc_cost_scaling = CostScaling::kSum;  // srpt: Scenario::srpt_cost_scaling
  std::string nmpc_kkt_solver;  // srpt: "riccati" or "mumps", the path that ran (docs/nmpc.md)
  NmpcSolverKind nmpc_solver = NmpcSolverKind::kIpopt;  // srpt: Scenario::srpt_solver
  std::vector<TrafficSnapshot> traffic;                 // a few instants, for the overlays
  std::vector<ViewSample> views;                        // run --video only (RunOptions::record_views)
  TimeBreakdown time;
  std::uint64_t frames_sent = 0, frames_received = 0, commands_sent = 0, commands_received = 0;
  std::uint64_t frames_lost = 0, commands_lost = 0;  // of those sent: lost (loss model, trace)
  int sumo_warnings = 0;  // SUMO's warnings in this run's session (its messages: OUT/sumo.log)
  // `drive` only: how well the loop kept to the wall clock (metrics.json "realtime").
  std::optional<RealtimeStats> realtime;
};

struct RunOptions {
  std::optional<double> speed_kmh;  // overrides the scenario's speed for this mode
  bool quiet = false;
  bool gui = false;              // show the run live in sumo-gui (libtraci)
  std::string nmpc_record_path;  // SRPT: write every NMPC problem here (JSON lines)
  bool record_views = false;     // fill RunResult::views every kViewPeriod (run --video)
  // Progress callback (mode, section name, percent of route, real-time factor).
  std::function<void(const std::string&)> progress;
  // A person drives (`drive`, `run --replay-inputs`; teleop/human_station.h): the mode's
  // station is a HumanStation on this input, with the mode's link and vehicle side. Its
  // params' fields left at 0 are the car's (steer_max, steer rate), the mode's V_ref (full
  // pedal speed) and the scenario's command rate.
  teleop::OperatorInputSource* human_input = nullptr;
  teleop::HumanInputParams human_params;
  // Called once before the loop with the HumanStation (the window reads its Display()) and
  // after the loop with its record (inputs.csv).
  std::function<void(const teleop::HumanStation&)> on_human_station;
  std::function<void(const teleop::HumanStation&)> after_human_station;
  // Called at the start of every loop tick (LoopOptions::before_tick: `drive`'s pacing).
  std::function<void(SimTime)> before_tick;
};

// The period of RunResult::views with RunOptions::record_views: 0.1 s, the 10 fps of chase.mp4.
inline constexpr SimTime kViewPeriod = 100'000;

RunResult RunMode(const World& world, Mode mode, const RunOptions& options);

}  // namespace teleopsim::sim

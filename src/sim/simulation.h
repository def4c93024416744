#pragma once
// The closed loop: one scenario, one mode, one run. All four modes run on the same World
// (reference, environment, network), the same plant and the same seed.
//
// One loop on the integer microsecond clock, 1 ms ticks, fixed order per tick
// (docs/architecture.md, "The loop"):
//   1. SUMO step due (every sumo_step_s): move the ego to the plant pose, step SUMO, read
//      background traffic, check footprints for collisions.
//   2. Frame due (30 fps): the vehicle captures a StateFrame and sends it on the downlink.
//   3. Control station: receive the frames that have arrived; command due (30 Hz): compute
//      the mode's command (Stanley on true / delayed / Smith-predicted state, or the
//      look-ahead pose) and send it on the uplink (nodelay: applied at once).
//   4. Vehicle: receive uplink packets and apply them; SRPT: NMPC update due (50 Hz).
//   5. Plant: integrate 1 ms with the held command (RK4).
//   6. Record (100 Hz) and check the end conditions.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "src/sim/environment_field.h"
#include "src/sim/metrics.h"
#include "src/sim/scenario.h"
#include "teleop/path.h"
#include "teleop/srpt_controller.h"
#include "vehicle/params.h"

namespace teleopsim::sim {

enum class Mode { kNoDelay, kDelayed, kSmith, kSrpt };
inline constexpr Mode kAllModes[] = {Mode::kNoDelay, Mode::kDelayed, Mode::kSmith, Mode::kSrpt};
const char* ModeName(Mode m);
std::optional<Mode> ParseMode(const std::string& s);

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
  teleop::ReferencePath centre_line;  // lane centre line of the ego route
  teleop::ReferencePath reference;    // centre line + section manoeuvres: what is tracked
  std::vector<SectionRange> sections; // ranges mapped onto the reference
  std::unique_ptr<ScenarioEnvironment> environment;
  std::vector<LaneGeometry> lanes;    // the network, for rendering
  double start_s = 0, end_s = 0;      // along the reference
  // Section index at reference distance s, -1 outside every section.
  int SectionAt(double s) const;
};

// Loads the vehicle, reads the network through SUMO, builds the reference and environment.
World BuildWorld(const Scenario& scenario);

struct Event {
  double t_s = 0, s_m = 0, x_m = 0, y_m = 0;
  std::string kind;    // collision, left_road, end_of_route, safe_stop, non_finite_state, timeout, finished
  std::string detail;  // e.g. the other vehicle's id
};

struct TrafficSnapshot {
  double t_s = 0;
  struct Vehicle { std::string id; double x, y, yaw, length, width; };
  std::vector<Vehicle> vehicles;
};

struct SectionResult {
  SectionRange range;
  RangeMetrics metrics;
};

struct TimeBreakdown {
  double plant_s = 0, sumo_s = 0, control_s = 0, nmpc_s = 0, other_s = 0;
};

struct RunResult {
  Mode mode = Mode::kNoDelay;
  double speed_kmh = 0;
  std::string outcome = "finished";  // finished, left_road, collision, timeout, non_finite_state, end_of_route, stopped
  bool completed = false;
  double sim_s = 0, wall_s = 0;
  int collisions = 0;
  std::vector<TrajectorySample> trajectory;
  std::vector<Event> events;
  std::vector<SectionResult> sections;
  RangeMetrics overall;
  std::optional<teleop::NmpcStats> nmpc;
  std::string nmpc_cost_scaling;  // srpt: "sum" or "acados" (Scenario::srpt_cost_scaling)
  std::string nmpc_kkt_solver;    // srpt: "riccati" or "mumps" (docs/nmpc.md)
  std::vector<TrafficSnapshot> traffic;  // a few instants, for the overlays
  TimeBreakdown time;
  std::uint64_t frames_sent = 0, frames_received = 0, commands_sent = 0, commands_received = 0;
};

struct RunOptions {
  std::optional<double> speed_kmh;  // overrides the scenario's speed for this mode
  bool quiet = false;
  bool gui = false;                 // show the run live in sumo-gui (libtraci)
  std::string nmpc_record_path;     // SRPT: write every NMPC problem here (JSON lines)
  // Progress callback (mode, section name, percent of route, real-time factor).
  std::function<void(const std::string&)> progress;
};

RunResult RunMode(const World& world, Mode mode, const RunOptions& options);

}  // namespace teleopsim::sim

#pragma once
// The closed loop as a diagram of blocks, run by one loop on one schedule table
// (docs/architecture.md, "The loop as a diagram"):
//
//        Traffic (SUMO) <── ego pose ─────────────────────────────┐
//             │ background vehicles, ego status                     │
//             ▼                                                     │
//   collisions, snapshots          Plant (vehicle::Car, 1 kHz) ─────┤ CarState
//                                     ▲ CarCommand                  │
//                                     │                             ▼
//   Station ──uplink (UplinkMessage)──► VehicleSide      capture: StateFrame
//      ▲                                                            │
//      └─────────────────── downlink (StateFrame) ◄─────────────────┘
//
// Blocks (ports in their headers): sumo::Traffic, teleop::Station, teleop::VehicleSide,
// vehicle::Car with its Environment, and the two link directions (teleop::FifoChannel).
// The loop knows no mode: which station, vehicle side and link a mode has is the factory's
// business (src/sim/modes.h). nodelay is a station behind zero-delay link directions.
//
// Phases of one tick at time t (fixed order; each phase sees the others' outputs of
// earlier phases only, Chrono's synchronise-then-advance):
//   1. traffic  (traffic schedule)   MoveEgo(plant pose at t), Step(); ego status; ego
//                                    footprint against the background vehicles (collision
//                                    counted on its first step of overlap); snapshot due
//                                    (vehicles within kSnapshotRadiusM of the ego).
//   2. frame    (frame schedule)     capture StateFrame(t, plant state) -> downlink.Send.
//   3. station                       downlink.Receive(t) -> Station::OnFrame, each;
//               (command schedule)   Station::Command(t) -> uplink.Send.
//   4. vehicle                       uplink.Receive(t) -> VehicleSide::OnMessage, each;
//               (update schedule)    VehicleSide::Update(t, plant state at t).
//   4b. aeb (optional)               override Actuation() by full braking on a short TTC.
//   5. plant                         Car::Step(1 ms, VehicleSide::Actuation()); t += 1 ms.
//   6. record   (record schedule,    project the CG on the reference, trajectory sample,
//                at the new t)       end conditions (finished, left road, timeout).
// A zero-delay link delivers in the same tick (phase 2 -> 3, 3 -> 4).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "src/sim/metrics.h"
#include "src/sim/schedule.h"
#include "src/sumo/traffic.h"
#include "teleop/channel.h"
#include "teleop/corridor.h"
#include "teleop/messages.h"
#include "teleop/path.h"
#include "teleop/station.h"
#include "teleop/vehicle_side.h"
#include "vehicle/car.h"
#include "vehicle/environment.h"

namespace teleopsim::sim {

// How a run ended (summary.json "outcome": OutcomeName).
enum class Outcome {
  kFinished,        // crossed the finish line
  kLeftRoad,        // |lateral deviation| > left_road_m, or the ego left SUMO's network
  kCollision,       // footprint overlap with a background vehicle (stop_on_collision)
  kTimeout,         // max time reached while moving
  kStopped,         // max time reached at standstill (< 0.05 m/s)
  kNonFiniteState,  // the plant's state became NaN/inf
  kEndOfRoute,      // SUMO's route ended or SUMO removed the ego before the finish line
  kInterrupted,     // the station ended the session (a person closed the window, Ctrl-C)
};
inline constexpr Outcome kAllOutcomes[] = {
    Outcome::kFinished, Outcome::kLeftRoad,       Outcome::kCollision,  Outcome::kTimeout,
    Outcome::kStopped,  Outcome::kNonFiniteState, Outcome::kEndOfRoute, Outcome::kInterrupted};
const char* OutcomeName(Outcome o);
std::optional<Outcome> ParseOutcome(const std::string& s);

enum class Phase { kTraffic, kFrame, kStation, kVehicle, kVehicleUpdate, kPlant, kRecord };
const char* PhaseName(Phase p);

struct Event {
  double t_s = 0, s_m = 0, x_m = 0, y_m = 0;
  // collision, red_light_violation, aeb, left_road, end_of_route, non_finite_state, timeout,
  // finished, interrupted, and what the station reports (device_unplugged, device_replugged)
  std::string kind;
  std::string detail;  // e.g. the other vehicle's id and pose
  // Collisions: the other party and who ran into whom ("ego_ran_into_other": the other was
  // ahead of the ego's front half in the ego frame and the moving ego was closing;
  // "other_ran_into_ego": behind the rear half and closing, or ahead and coming at the
  // standing ego (< 0.3 m/s); "side": anything else). Empty for other kinds.
  std::string other_id, role;
};

// One instant of the street as it was and as the station had it (run --video): the truth is a
// frame captured at t (ego state and street), the station's the latest frame delivered by t.
struct ViewSample {
  double t_s = 0;
  teleop::StateFrame truth;
  std::optional<teleop::StateFrame> station;
  double cmd_speed_mps = 0;  // the speed reference the car is applying at t
};

// A snapshot keeps the background vehicles whose footprint centre is within this distance of
// the ego's CG (the overlays draw the street around the ego as it passed; src/render/overlay.h).
inline constexpr double kSnapshotRadiusM = 100.0;

struct TrafficSnapshot {
  double t_s = 0;
  struct Vehicle {
    std::string id;
    double x, y, yaw, length, width;
  };
  std::vector<Vehicle> vehicles;
};

struct TimeBreakdown {
  double plant_s = 0, sumo_s = 0, control_s = 0, nmpc_s = 0, other_s = 0;
  // Parts: of sumo_s (the bridge's Step: SUMO's step, reading the vehicles, perception) and of
  // other_s (the footprint collision check against every vehicle).
  double sumo_step_s = 0, sumo_read_s = 0, perception_s = 0, collision_s = 0;
  double start_s = 0;  // loading SUMO and the warm-up, before the loop (not in the parts above)
  long traffic_steps = 0, vehicle_reads = 0;  // mean vehicles in the network = reads / steps
  long halting_reads = 0;                     // of vehicle_reads, standing (< 0.1 m/s)
  long min_vehicles = 0, max_vehicles = 0;    // background vehicles after a traffic step
};

// The wiring, built once per run; the loop owns none of it.
struct LoopBlocks {
  const teleop::ReferencePath* reference = nullptr;  // what the run is measured against
  const std::vector<SectionRange>* sections = nullptr;
  vehicle::Car* plant = nullptr;
  const vehicle::Environment* environment = nullptr;
  sumo::Traffic* traffic = nullptr;
  teleop::Station* station = nullptr;
  teleop::VehicleSide* vehicle_side = nullptr;
  teleop::FifoChannel<teleop::StateFrame>* downlink = nullptr;
  teleop::FifoChannel<teleop::UplinkMessage>* uplink = nullptr;
  // Ego footprint for the collision check (vehicle params).
  double length_m = 3.9, width_m = 1.7, cg_to_front_bumper_m = 2.3;
  // The path corridor in which the safety record looks for the leader (teleop/corridor.h):
  // the same as the operator's.
  teleop::CorridorConfig corridor;
  // Vehicle-side automatic emergency braking on local, undelayed sensing (optional; the
  // scenario's vehicle_side.aeb): between phases 4 and 5, when the time to collision with the
  // leader in the path corridor (the true street of the last traffic step) falls below
  // ttc_trigger_s while closing, the vehicle side's command is overridden by full braking
  // (speed reference 0, feed-forward -decel_mps2) until the car stands and the path ahead is
  // clear (no leader within release_gap_m, or the leader drives off at > 0.5 m/s); each
  // activation is an "aeb" event.
  struct Aeb {
    bool enabled = false;
    double ttc_trigger_s = 1.0, release_gap_m = 5.0, decel_mps2 = 8.0;
  } aeb;
};

struct LoopLimits {
  double start_s = 0, end_s = 0;  // along the reference; the run finishes at end_s
  double left_road_m = 4.0;
  bool stop_on_collision = true;
  SimTime max_time = 0;
};

// Observes the loop (tests, diagnostics): called as each phase runs, never changes it.
class LoopObserver {
 public:
  virtual ~LoopObserver() = default;
  virtual void OnPhase(Phase phase, SimTime t) = 0;
};

struct LoopRecord {
  Outcome outcome = Outcome::kFinished;
  SimTime end_time = 0;
  int collisions = 0;
  std::vector<TrajectorySample> trajectory;
  std::vector<Event> events;
  std::vector<TrafficSnapshot> traffic;
  std::vector<ViewSample> views;  // every LoopOptions::view_period (empty if 0)
  TimeBreakdown time;             // wall time per block; other_s is left to the caller
};

struct LoopOptions {
  LoopObserver* observer = nullptr;
  // Progress line roughly every 0.5 s of wall time (label, section, percent, real-time factor).
  std::function<void(const std::string&)> progress;
  std::string label;        // e.g. the mode name, at the start of progress lines
  SimTime view_period = 0;  // record a ViewSample this often (run --video); 0: none
  // Called at the start of every tick with its time, before phase 1 (`drive`: pacing to the
  // wall clock, the window, the input device's events). It never changes a block.
  std::function<void(SimTime)> before_tick;
};

LoopRecord RunLoop(const LoopBlocks& blocks, const ScheduleTable& schedule, const LoopLimits& limits,
                   const LoopOptions& options = {});

}  // namespace teleopsim::sim

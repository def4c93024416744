#pragma once
// SumoBridge: the co-simulation with SUMO through libsumo, in-process (or, for a live view,
// through libtraci with a separate sumo-gui process: Config::use_traci; sumo/backend.h).
//
// Inputs per SUMO step:  the plant's CG pose (x, y, yaw) in the world frame.
// Outputs per SUMO step: the ego's status (EgoStatus), the background vehicles (pose of the
//                        footprint centre, size, speed), the simulation time.
// State:                 the SUMO simulation (process-wide singleton, one bridge at a time),
//                        the ego's progress s along its route centre line, the signal
//                        pre-emption block of the junctions on the ego's route
//                        (sumo/signal_preemption.h).
//
// Per step (the loop, src/sim/loop.h, through the Traffic port, sumo/traffic.h):
//   MoveEgo(pose)  ->  Vehicle::moveToXY(ego, "", -1, x_b, y_b, angle, keep_route_mode)
//                      with (x_b, y_b, angle) = CgToSumo(pose, cg_to_front_bumper_m)
//                      (sumo/frames.h; docs/networks.md "SUMO facts ...")
//   Step()         ->  Simulation::step() once, then reads the background vehicles.
//
// Keeping the ego's route ahead (sumo-cosim.md: after a remap the route is just the current
// edge and junctions ignore the ego, #6140/#6152; a vehicle moved past the end of its route
// aborts the Debian libsumo): the ego is added with the FULL scenario route and moved with
// keepRoute = 3 by default = bit 1 (exact x, y, may leave the lanes; the "keepRoute = 2" of
// the notes) plus bit 0 (map only onto the current route). With bit 0 SUMO never replaces the
// ego's route (libsumo Vehicle::moveToXY keeps `edges` empty on the route-matching path), so
// the route always holds every edge ahead and junction logic sees the ego coming. If a
// caller picks keep_route_mode = 2, the bridge re-sets the remaining route edges after each
// step whenever SUMO has shortened it.
//
// Guards so no libsumo call is made in a state SUMO rejects with an assertion:
//  - the ego's front bumper is tracked on the route centre line (our own projection, searched
//    from 20 m behind to 50 m ahead of the last progress, so a route passing near itself
//    does not snap to another part, and a jump of more than 50 m counts as leaving); within
//    end_of_route_margin_m of the route end -> kEgoEndOfRoute, farther than
//    off_route_distance_m from the centre line -> kEgoOffNetwork. In both cases the ego is
//    removed from SUMO once and never moved again; Step() keeps the background running.
//  - the ego disappearing from SUMO for any other reason -> kEgoRemoved.
//  - every libsumo::TraCIException (and, with libtraci, a lost connection) is caught: at
//    start it becomes an InputError, during the run kEgoRemoved with the message in
//    LastError().
//  - the process-wide singleton: a second simulation while one is loaded is a programmer
//    error (checked, sumo/session.h); bridges one after another are fine.
//
// Red lights (docs/networks.md "Red lights and the ego"): with ego_signal_priority, a
// signalised junction the ego approaches (front bumper within signal_priority_distance_m of
// the end of its approach lane) is pre-empted: links from other approaches go yellow
// (signal_yellow_s), then all red except the ego's approach (signal_all_red_s), then the ego's
// approach gets green; once the ego has left the junction the fixed-time program is restored.
// The bridge owns one SignalPreemption block (sumo/signal_preemption.h) and updates it after
// each MoveEgo with the SUMO time and EgoFrontS().
//
// Standing at a junction: the ego runs with SUMO's checks off (speed mode 0), so SUMO's model
// of it always claims its next link (its approach says "will pass") and vehicles that must
// yield to that link wait for it. While the ego stands (front bumper moved less than
// kStandSpeed * step in the last step) that claim is false, and on a permissive turn it
// deadlocks with a foe that waits inside the junction for the ego while the ego's operator
// waits for the foe (measured on SUMO's DRT import). So while the ego stands the bridge gives
// it SUMO's full right-of-way model (speed mode 31: it then claims a link only when SUMO's
// junction logic would let it go) and from kMoveSpeed on the checks are off again; the
// ego's motion is never SUMO's (moveToXY sets the position either way).
//
// Collisions are not taken from SUMO (it misses those with remote-controlled vehicles,
// #6327/#10952): use Vehicles() with sumo/footprint.h, e.g. CollidingVehicles().
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "src/sumo/footprint.h"
#include "src/sumo/frames.h"
#include "src/sumo/network.h"
#include "src/sumo/perception.h"
#include "src/sumo/scripted_events.h"
#include "src/sumo/signal_preemption.h"
#include "src/sumo/traffic.h"

namespace teleopsim::sumo {

class Backend;
class SumoSession;

class SumoBridge final : public Traffic {
 public:
  struct Config {
    // Error messages about the route fields name this file (the scenario); default net_file.
    std::string source_file;
    std::string net_file;
    std::vector<std::string> demand_files;
    // SUMO additional files (vehicle types, signal programs, detectors, stops, polygons),
    // loaded with --additional-files (scenario keys sumo.additional and a .sumocfg's).
    std::vector<std::string> additional_files;
    double step_s = 0.02;    // SUMO step length [s]
    std::uint64_t seed = 1;  // SUMO's --seed
    // Appended to the SUMO command line, e.g. {"--time-to-teleport", "-1"} (a .sumocfg's
    // <processing> and <routing> options, then sumo.options). The bridge already passes
    // --collision.action warn, --step-length, --seed, --begin 0, and the session its log
    // options (sumo/session.h).
    std::vector<std::string> extra_options;
    // Ego, passed in as numbers (vehicle/params.h owns them).
    std::string ego_id = "ego";
    double ego_length_m = 3.9, ego_width_m = 1.7;
    double ego_max_speed_mps = 30.0;  // SUMO keeps the old speed above the vType max
    double cg_to_front_bumper_m = 2.3;
    std::vector<std::string> route_edges;
    LaneChoice route_lane;    // ego.route.lane (sumo/network.h): an index, one per edge, or a class
    int keep_route_mode = 3;  // moveToXY keepRoute bits: 2 (exact) | 1 (route only)
    double end_of_route_margin_m = 10.0;  // front bumper this close to the route end -> kEgoEndOfRoute
    double off_route_distance_m = 15.0;   // front bumper farther from the centre line -> kEgoOffNetwork
    // SUMO runs this long before the ego is added (background traffic reaches its steady
    // state; the urban demand needs ~3 min), then until no vehicle is within 3 m of the ego's
    // start footprint (at most 60 s more). Time() then starts at the warm-up's end.
    double warmup_s = 0.0;
    // Signal pre-emption for the ego (off by default: the operator stops for red; the
    // scenario key sumo.signal_priority turns it on).
    bool ego_signal_priority = false;
    double signal_priority_distance_m = 60.0;
    double signal_yellow_s = 3.0, signal_all_red_s = 1.0;
    StreetPerception::Config perception;  // what the ego sees (sumo/perception.h)
    // Optional live view: run SUMO as a separate process through libtraci (same calls,
    // sumo/backend.h) instead of libsumo in-process. traci_binary "sumo-gui" shows the run
    // (started and closed automatically); "sumo" runs headless over TraCI. Default libsumo.
    bool use_traci = false;
    std::string traci_binary = "sumo-gui";
    // Actions on named background vehicles at stated run times, applied once per Step()
    // (sumo/scripted_events.h; scenario key sumo.scripted_events).
    std::vector<ScriptedEvent> scripted_events;
    // Throws InputError(source_file or net_file, field, ...) on a bad value.
    void Validate() const;
  };

  explicit SumoBridge(Config config);
  ~SumoBridge();  // closes the simulation (if Close() has not), so another bridge can follow

  SumoBridge(const SumoBridge&) = delete;
  SumoBridge& operator=(const SumoBridge&) = delete;

  // Validates the config and files, loads SUMO, builds the route centre line (throws
  // InputError on any problem), runs the warm-up, adds the ego at `ego_cg`, and steps once
  // so it is inserted. Time() is one step after the warm-up on return (0.02 s without one).
  void Start(const PlanarPose& ego_cg);

  // Moves the ego to the plant pose for the coming step. Returns kOk, or the event that
  // ended the ego's presence in SUMO (sticky: once not kOk, every later call returns it and
  // makes no libsumo call).
  EgoStatus MoveEgo(const PlanarPose& ego_cg) override;
  // Advances SUMO by one step and refreshes Vehicles(). Returns the ego status after it.
  EgoStatus Step() override;

  // Closes the SUMO simulation, files its messages in the SUMO log (sumo/session.h) and
  // returns the number of SUMO warnings it logged; no other call may follow. Repeated calls
  // return the same count.
  int Close();

  double Time() const;  // SUMO simulation time [s]
  double StepLength() const { return config_.step_s; }
  EgoStatus Status() const { return status_; }
  const std::string& LastError() const override { return last_error_; }
  // Background vehicles after the last Step() (the ego excluded), at Time(): the same
  // instant as the pose given to the last MoveEgo, so footprints compare directly.
  const std::vector<BackgroundVehicle>& Vehicles() const override { return vehicles_; }
  // Ids of background vehicles whose footprint overlaps `ego` (sumo/footprint.h).
  std::vector<std::string> CollidingVehicles(const OrientedBox& ego) const override;
  const teleop::StreetView& Street() const override { return street_; }
  const StreetPerception* Perception() const { return perception_ ? &*perception_ : nullptr; }
  // Wall time spent in StreetPerception::Perceive so far [s] (its share of Step; the
  // co-simulation benchmark reports it per step).
  double PerceptionSeconds() const { return perception_s_; }
  Timing StepTiming() const override {
    return {step_s_, read_s_, perception_s_, vehicle_reads_, halting_reads_, min_vehicles_, max_vehicles_};
  }
  // Arc length of the ego's front bumper along the route centre line at the last MoveEgo.
  double EgoFrontS() const { return ego_front_s_; }
  const RouteCentreLine& CentreLine() const { return centre_line_; }
  NetworkGeometry Geometry() const;  // lanes and junctions of the loaded network
  // Number of junction pre-emptions started so far (signal priority).
  int SignalPreemptions() const { return signals_ ? signals_->Preemptions() : 0; }

 private:
  void EnterRemoved(EgoStatus status, const std::string& why);
  void ReadVehicles();
  struct Size {
    double length_m = 0, width_m = 0;
  };

  Config config_;
  // Declared after config_, so it is built from it (sumo/scripted_events.h).
  ScriptedEvents scripted_{config_.scripted_events,
                           config_.source_file.empty() ? config_.net_file : config_.source_file,
                           config_.step_s};
  std::unique_ptr<SumoSession> session_;
  Backend* api_ = nullptr;  // session_'s backend
  RouteCentreLine centre_line_;
  std::optional<SignalPreemption> signals_;     // from Start on; uses session_'s backend
  std::optional<StreetPerception> perception_;  // from Start on; uses session_'s backend
  teleop::StreetView street_;
  double perception_s_ = 0;
  double step_s_ = 0, read_s_ = 0;
  long vehicle_reads_ = 0, halting_reads_ = 0;
  long min_vehicles_ = 0, max_vehicles_ = 0;
  bool counted_ = false;  // min_vehicles_ / max_vehicles_ hold a step
  PlanarPose ego_cg_;     // the last pose given to MoveEgo
  std::vector<BackgroundVehicle> vehicles_;
  std::unordered_map<std::string, Size> sizes_;  // vehicle sizes do not change: read once
  bool sim_failed_ = false;
  EgoStatus status_ = EgoStatus::kOk;
  std::string last_error_;
  double ego_front_s_ = 0;
  bool ego_in_sumo_ = false;
  // SUMO's right-of-way model for the ego (see "Standing at a junction" above): on while the
  // ego stands, off while it moves; the front bumper of the last MoveEgo, to tell which.
  bool ego_yields_in_sumo_ = false;
  std::optional<std::pair<double, double>> last_bumper_;
  std::optional<int> closed_warnings_;  // set by Close()
};

}  // namespace teleopsim::sumo

#include "src/sim/simulation.h"

#include <algorithm>
#include <chrono>

#include "common/units.h"
#include "src/sim/modes.h"
#include "src/sumo/bridge.h"
#include "src/sumo/session.h"
#include "vehicle/car.h"

namespace teleopsim::sim {
namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// SUMO for one run: the scenario's network, demand and options, the ego's route and
// footprint, and the live view if asked for.
sumo::SumoBridge::Config SumoConfigFor(const World& world, double v_ref_mps, const RunOptions& options) {
  const Scenario& sc = world.scenario;
  const vehicle::VehicleParams& vp = world.vehicle;
  sumo::SumoBridge::Config bc;
  bc.source_file = sc.file;
  bc.net_file = sc.net_file;
  bc.demand_files = sc.demand_files;
  bc.additional_files = sc.additional_files;
  bc.step_s = sc.sumo_step_s;
  bc.seed = sc.seed;
  bc.extra_options = sc.sumo_config_options;  // the .sumocfg's, then sumo.options
  bc.extra_options.insert(bc.extra_options.end(), sc.sumo_options.begin(), sc.sumo_options.end());
  bc.route_edges = sc.route_edges;
  bc.route_lane = sc.route_lane;
  bc.ego_length_m = vp.length_m;
  bc.ego_width_m = vp.width_m;
  bc.cg_to_front_bumper_m = vp.cg_to_front_bumper_m;
  bc.ego_max_speed_mps = std::max(30.0, 2 * v_ref_mps);
  bc.warmup_s = sc.sumo_warmup_s;
  bc.ego_signal_priority = sc.signal_priority;
  bc.perception.range_m = sc.perception_range_m;
  bc.scripted_events = sc.scripted_events;
  if (options.gui) {
    bc.use_traci = true;
    bc.traci_binary = "sumo-gui";
  }
  return bc;
}

}  // namespace

int World::SectionAt(double s) const {
  for (std::size_t i = 0; i < sections.size(); ++i)
    if (s >= sections[i].start_m && s < sections[i].end_m) return static_cast<int>(i);
  return -1;
}

RunResult RunMode(const World& world, Mode mode, const RunOptions& options) {
  const Scenario& sc = world.scenario;
  const vehicle::VehicleParams& vp = world.vehicle;
  const auto wall_start = Clock::now();
  RunResult res;
  res.mode = mode;
  res.speed_kmh = options.speed_kmh ? *options.speed_kmh : sc.SpeedKmh(mode);
  const double v_ref = KmhToMps(res.speed_kmh);

  // The plant, placed on the reference at start_s, heading along it, at V_ref.
  const teleop::PathSample start = world.reference.At(world.start_s);
  vehicle::Car car(vp, start.x, start.y, start.heading, v_ref);

  // SUMO with the ego inserted at its pose; its messages go to the SUMO log under the mode's name.
  sumo::SumoBridge bridge(SumoConfigFor(world, v_ref, options));
  double start_s = 0;
  {
    const sumo::SumoLogPurpose purpose(std::string("mode ") + ModeName(mode));
    const auto s0 = car.State();
    const auto t0 = Clock::now();
    bridge.Start(sumo::PlanarPose{s0.x, s0.y, s0.yaw});
    start_s = Seconds(Clock::now() - t0);
  }

  ModeDiagram diagram = MakeModeDiagram(world, mode, v_ref, options);
  LoopBlocks blocks;
  blocks.reference = &world.reference;
  blocks.sections = &world.sections;
  blocks.plant = &car;
  blocks.environment = world.environment.get();
  blocks.traffic = &bridge;
  blocks.station = diagram.station.get();
  blocks.vehicle_side = diagram.vehicle_side.get();
  blocks.downlink = diagram.downlink.get();
  blocks.uplink = diagram.uplink.get();
  blocks.length_m = vp.length_m;
  blocks.width_m = vp.width_m;
  blocks.cg_to_front_bumper_m = vp.cg_to_front_bumper_m;
  blocks.corridor = sc.longitudinal.corridor;
  blocks.corridor.half_width_m = 0.5 * vp.width_m + sc.longitudinal.corridor_margin_m;
  blocks.aeb.enabled = sc.aeb;
  blocks.aeb.ttc_trigger_s = sc.aeb_ttc_s;

  LoopLimits limits;
  limits.start_s = world.start_s;
  limits.end_s = world.end_s;
  limits.left_road_m = sc.left_road_m;
  limits.stop_on_collision = sc.stop_on_collision;
  limits.max_time =
      FromSeconds(sc.max_time_s > 0 ? sc.max_time_s : 3.0 * (world.end_s - world.start_s) / v_ref + 30.0);

  LoopOptions lo;
  lo.progress = options.progress;
  lo.label = ModeName(mode);
  lo.view_period = options.record_views ? kViewPeriod : 0;
  lo.before_tick = options.before_tick;
  const auto* human = dynamic_cast<const teleop::HumanStation*>(diagram.station.get());
  if (human && options.on_human_station) options.on_human_station(*human);
  LoopRecord rec = RunLoop(blocks, diagram.schedule, limits, lo);
  if (human && options.after_human_station) options.after_human_station(*human);
  res.sumo_warnings = bridge.Close();  // SUMO writes its messages when it closes

  res.outcome = rec.outcome;
  res.completed = rec.outcome == Outcome::kFinished;
  res.sim_s = ToSeconds(rec.end_time);
  res.collisions = rec.collisions;
  res.trajectory = std::move(rec.trajectory);
  res.events = std::move(rec.events);
  res.traffic = std::move(rec.traffic);
  res.views = std::move(rec.views);
  res.time = rec.time;
  {
    const sumo::Traffic::Timing t = bridge.StepTiming();
    res.time.sumo_step_s = t.step_s;
    res.time.sumo_read_s = t.read_s;
    res.time.perception_s = t.perception_s;
    res.time.vehicle_reads = t.vehicle_reads;
    res.time.halting_reads = t.halting_reads;
    res.time.min_vehicles = t.min_vehicles;
    res.time.max_vehicles = t.max_vehicles;
    res.time.start_s = start_s;
  }
  // Packets that entered the link (not lost in an outage) and packets delivered.
  res.frames_sent = diagram.downlink->Sent() - diagram.downlink->Dropped();
  res.frames_received = diagram.downlink->Delivered();
  res.commands_sent = diagram.uplink->Sent() - diagram.uplink->Dropped();
  res.commands_received = diagram.uplink->Delivered();
  res.frames_lost = diagram.downlink->Lost();
  res.commands_lost = diagram.uplink->Lost();
  for (const auto& r : world.sections)
    res.sections.push_back({r, ComputeRangeMetrics(res.trajectory, r.start_m, r.end_m)});
  res.overall = ComputeRangeMetrics(res.trajectory, world.start_s, world.end_s);
  res.safety = ComputeSafety(res.trajectory, res.events, world.start_s);
  if (const auto nmpc = diagram.vehicle_side->Nmpc()) {
    res.nmpc = nmpc->stats;
    res.nmpc_cost_scaling = sc.srpt_cost_scaling;
    res.nmpc_kkt_solver = nmpc->kkt_solver;
    res.nmpc_solver = sc.srpt_solver;
  }
  res.wall_s = Seconds(Clock::now() - wall_start);
  res.time.other_s = std::max(0.0, res.wall_s - res.time.start_s - res.time.plant_s - res.time.sumo_s -
                                       res.time.control_s - res.time.nmpc_s);
  return res;
}

}  // namespace teleopsim::sim

#include "src/sim/simulation.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "common/units.h"
#include "src/sumo/bridge.h"
#include "src/sumo/footprint.h"
#include "teleop/channel.h"
#include "teleop/delay.h"
#include "teleop/messages.h"
#include "teleop/pose_selector.h"
#include "teleop/smith.h"
#include "teleop/stanley.h"
#include "vehicle/car.h"
#include "vehicle/single_track.h"

namespace teleopsim::sim {
namespace {

using Clock = std::chrono::steady_clock;
constexpr SimTime kRecordPeriod = 10'000;      // 100 Hz trajectory and metrics samples [us]
using teleop::kNmpcPeriod;                     // 50 Hz SRPT NMPC (teleop/srpt_defaults.h)
constexpr SimTime kTrafficSnapshotPeriod = 5 * kMicrosPerSecond;  // footprints drawn on overlays
constexpr double kProjectionWindow = 15.0;     // [m] local Frenet search around the last s

// Schedule of period 1/rate on the integer clock: event k at floor(k * 1e6 / rate) us, so a
// 30 Hz schedule has no drift (33333, 66666, 100000, ...).
class Schedule {
 public:
  explicit Schedule(double rate_hz) : rate_(rate_hz) {}
  bool Due(SimTime t) {
    if (t < next_) return false;
    ++k_;
    next_ = static_cast<SimTime>(std::floor(static_cast<double>(k_) * 1e6 / rate_ + 1e-6));
    return true;
  }

 private:
  double rate_;
  std::int64_t k_ = 0;
  SimTime next_ = 0;
};

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

std::uint64_t StreamSeed(std::uint64_t seed, std::uint64_t stream) {
  // SplitMix64 of (seed, stream): independent, reproducible streams per channel.
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + stream + 0x632BE59BD9B4E5ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

teleop::StateFrame Capture(SimTime t, const vehicle::CarState& s) {
  teleop::StateFrame f;
  f.capture_time = t;
  f.x = s.x, f.y = s.y, f.yaw = s.yaw;
  f.speed = s.speed();
  f.beta = s.beta();
  f.yaw_rate = s.yaw_rate;
  f.steer = s.steer;
  return f;
}

}  // namespace

const char* ModeName(Mode m) {
  switch (m) {
    case Mode::kNoDelay: return "nodelay";
    case Mode::kDelayed: return "delayed";
    case Mode::kSmith: return "smith";
    case Mode::kSrpt: return "srpt";
  }
  return "?";
}

std::optional<Mode> ParseMode(const std::string& s) {
  for (Mode m : kAllModes)
    if (s == ModeName(m)) return m;
  return std::nullopt;
}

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
  res.speed_kmh = options.speed_kmh ? *options.speed_kmh : sc.SpeedKmh(ModeName(mode));
  const double v_ref = KmhToMps(res.speed_kmh);

  // --- The plant, placed on the reference at start_s, heading along it, at V_ref.
  const teleop::PathSample start = world.reference.At(world.start_s);
  vehicle::Car car(vp, start.x, start.y, start.heading, v_ref);
  vehicle::CarCommand cmd;
  cmd.steer_mode = vehicle::CarCommand::SteerMode::kAngle;
  cmd.speed_ref_mps = v_ref;

  // --- SUMO with the ego inserted at its pose.
  sumo::SumoBridge::Config bc;
  bc.source_file = sc.file;
  bc.net_file = sc.net_file;
  bc.demand_files = sc.demand_files;
  bc.step_s = sc.sumo_step_s;
  bc.seed = sc.seed;
  bc.extra_options = sc.sumo_options;
  bc.route_edges = sc.route_edges;
  bc.route_lane = sc.route_lane;
  bc.ego_length_m = vp.length_m;
  bc.ego_width_m = vp.width_m;
  bc.cg_to_front_bumper_m = vp.cg_to_front_bumper_m;
  bc.ego_max_speed_mps = std::max(30.0, 2 * v_ref);
  bc.warmup_s = sc.sumo_warmup_s;
  if (options.gui) {
    bc.use_traci = true;
    bc.traci_binary = "sumo-gui";
  }
  sumo::SumoBridge bridge(bc);
  {
    const auto s0 = car.State();
    bridge.Start(sumo::PlanarPose{s0.x, s0.y, s0.yaw});
  }
  const SimTime sumo_period = FromSeconds(sc.sumo_step_s);

  // --- The link (not used by nodelay): seeded per direction.
  teleop::FifoChannel<teleop::StateFrame> downlink(
      teleop::MakeDelayModel(sc.link.downlink, StreamSeed(sc.seed, 1)));
  teleop::FifoChannel<teleop::SteerCommand> uplink_steer(
      teleop::MakeDelayModel(sc.link.uplink, StreamSeed(sc.seed, 2)));
  teleop::FifoChannel<teleop::PoseCommand> uplink_pose(
      teleop::MakeDelayModel(sc.link.uplink, StreamSeed(sc.seed, 2)));
  for (const auto& o : sc.link.outages) {
    const SimTime from = FromSeconds(o.from_s), to = FromSeconds(o.to_s);
    if (o.direction != "uplink") downlink.AddOutage(from, to);
    if (o.direction != "downlink") uplink_steer.AddOutage(from, to), uplink_pose.AddOutage(from, to);
  }
  // tau1 as the station knows it: the uplink's nominal constant (paper Section II-A).
  const double tau1_s = sc.link.uplink.kind == teleop::DelaySpec::Kind::kConstant
                            ? sc.link.uplink.constant_ms * 1e-3
                            : sc.link.uplink.mu_ms * 1e-3;

  // --- Control station and vehicle-side controllers.
  teleop::StanleyParams sp;
  sp.k = sc.stanley_k;
  sp.steer_max_rad = DegToRad(vp.steer_max_deg);
  sp.lf_m = vp.lf_m;
  teleop::StanleyOperator stanley(&world.reference, sp);
  const vehicle::SingleTrackParams stp;  // paper Table I: the station's and NMPC's model
  teleop::SmithConfig smith_cfg;
  smith_cfg.tau1 = FromSeconds(tau1_s);
  smith_cfg.initial_speed_mps = v_ref;  // P' starts in the same steady state as the car
  teleop::SmithPredictor smith(stp, vp, smith_cfg);
  teleop::PoseSelectorConfig psc;
  psc.tau1 = FromSeconds(tau1_s);
  psc.horizon_s = sc.srpt_horizon_s;
  teleop::LookAheadPoseSelector selector(&world.reference, psc);
  std::unique_ptr<teleop::SrptController> srpt;
  if (mode == Mode::kSrpt) {
    teleop::NmpcConfig nc;
    nc.horizon_s = sc.srpt_horizon_s;
    // One NMPC interval per update (teleop/srpt_defaults.h): N = 50 for the paper's 1 s.
    nc.num_intervals = static_cast<int>(std::lround(sc.srpt_horizon_s / teleop::kNmpcPeriodS));
    nc.stage_cost_times_dt = sc.srpt_cost_scaling == "acados";
    nc.kkt = sc.srpt_kkt_solver == "mumps" ? teleop::NmpcKkt::kMumps : teleop::NmpcKkt::kRiccati;
    nc.steer_rate_max_deg_s = vp.steer_rate_max_deg_s;
    nc.steer_max_deg = vp.steer_max_deg;
    // Reproducibility: a wall-clock deadline would make the applied plan depend on the
    // machine's load, and the metrics with it. In simulation each solve is bounded by
    // Ipopt's iteration limit instead; its wall time is measured and reported (nmpc block),
    // and `bench nmpc` checks the real-time budget. docs/nmpc.md.
    nc.deadline_ms = 0.0;
    teleop::SrptConfig rc;
    rc.update_period_s = teleop::kNmpcPeriodS;
    rc.pose_timeout_s = sc.srpt_pose_timeout_s;
    rc.time_budget_ms = 0.0;
    rc.record_path = options.nmpc_record_path;
    srpt = std::make_unique<teleop::SrptController>(stp, nc, rc);
  }
  std::optional<teleop::StateFrame> latest_frame;

  Schedule frames(sc.link.frame_rate_hz), commands(sc.link.command_rate_hz);
  const SimTime max_time = FromSeconds(sc.max_time_s > 0 ? sc.max_time_s
                                                         : 3.0 * (world.end_s - world.start_s) / v_ref + 30.0);
  double s_hint = world.start_s;
  SimTime t = 0;
  SimTime last_snapshot = -kTrafficSnapshotPeriod;
  std::string outcome;
  auto last_progress = Clock::now();
  bool in_collision = false;

  auto event = [&](const std::string& kind, const std::string& detail, const vehicle::CarState& s, double s_ref) {
    res.events.push_back(Event{ToSeconds(t), s_ref, s.x, s.y, kind, detail});
  };

  while (outcome.empty()) {
    // 1. SUMO step.
    if (t % sumo_period == 0) {
      const auto c0 = Clock::now();
      const auto s = car.State();
      sumo::EgoStatus st = bridge.MoveEgo(sumo::PlanarPose{s.x, s.y, s.yaw});
      if (st == sumo::EgoStatus::kOk) st = bridge.Step();
      res.time.sumo_s += Seconds(Clock::now() - c0);
      if (st != sumo::EgoStatus::kOk) {
        // Off the network is a road departure; the end of the route or a removal by SUMO
        // ends the run as end_of_route. Either way the ego is already out of SUMO.
        const std::string kind = st == sumo::EgoStatus::kEgoOffNetwork ? "left_road" : "end_of_route";
        outcome = kind;
        event(kind, std::string(sumo::EgoStatusName(st)) + (bridge.LastError().empty() ? "" : ": " + bridge.LastError()), s, s_hint);
        break;
      }
      // Collision: ego footprint (rectangle about its geometric centre) against traffic.
      const auto ego = sumo::FootprintFromPose(sumo::PlanarPose{s.x, s.y, s.yaw}, vp.length_m, vp.width_m,
                                               vp.cg_to_front_bumper_m);
      const auto hits = bridge.CollidingVehicles(ego);
      if (!hits.empty() && !in_collision) {
        ++res.collisions;
        std::string who = hits.front();
        for (const auto& v : bridge.Vehicles()) {
          if (v.id != who) continue;
          char buf[96];
          std::snprintf(buf, sizeof buf, " at (%.2f, %.2f) yaw %.1f deg", v.pose.x, v.pose.y, RadToDeg(v.pose.yaw));
          who += buf;
        }
        event("collision", who, s, s_hint);
      }
      in_collision = !hits.empty();
      if (in_collision && sc.stop_on_collision) {
        outcome = "collision";
        break;
      }
      if (t - last_snapshot >= kTrafficSnapshotPeriod) {
        last_snapshot = t;
        TrafficSnapshot snap;
        snap.t_s = ToSeconds(t);
        for (const auto& v : bridge.Vehicles())
          snap.vehicles.push_back({v.id, v.pose.x, v.pose.y, v.pose.yaw, v.length_m, v.width_m});
        res.traffic.push_back(std::move(snap));
      }
    }

    const auto c1 = Clock::now();
    const vehicle::CarState state = car.State();
    // 2. Downlink frame.
    if (frames.Due(t) && mode != Mode::kNoDelay) {
      if (downlink.Send(t, Capture(t, state))) ++res.frames_sent;
    }
    // 3. Control station.
    for (auto& f : downlink.Receive(t)) {
      ++res.frames_received;
      latest_frame = f;
      if (mode == Mode::kSmith) smith.OnFrame(f);
    }
    if (commands.Due(t)) {
      const double v_cmd = v_ref;
      switch (mode) {
        case Mode::kNoDelay:
          cmd.steer_angle_rad = stanley.Steer(state.x, state.y, state.yaw, state.speed());
          ++res.commands_sent, ++res.commands_received;
          break;
        case Mode::kDelayed:
          if (latest_frame) {
            const auto& f = *latest_frame;
            const double steer = stanley.Steer(f.x, f.y, f.yaw, f.speed);
            if (uplink_steer.Send(t, teleop::SteerCommand{t, steer, v_cmd})) ++res.commands_sent;
          }
          break;
        case Mode::kSmith:
          if (latest_frame) {
            smith.Advance(t);
            const auto p = smith.Predict(t);
            const double steer = p ? stanley.Steer(*p) : stanley.Steer(*latest_frame);
            smith.OnCommand(t, steer);
            if (uplink_steer.Send(t, teleop::SteerCommand{t, steer, v_cmd})) ++res.commands_sent;
          }
          break;
        case Mode::kSrpt:
          if (latest_frame) {
            const int sec = world.SectionAt(world.reference.Project(Eigen::Vector2d(latest_frame->x, latest_frame->y),
                                                                    s_hint, 60.0).s);
            const double mu_cons = sec >= 0 ? sc.sections[static_cast<std::size_t>(sec)].mu_cons : teleop::kDefaultMuCons;
            if (uplink_pose.Send(t, selector.Select(*latest_frame, t, v_cmd, mu_cons))) ++res.commands_sent;
          }
          break;
      }
    }
    // 4. Vehicle side: apply what arrived.
    for (auto& c : uplink_steer.Receive(t)) {
      ++res.commands_received;
      cmd.steer_angle_rad = c.steer_rad;
      cmd.speed_ref_mps = c.speed_ref_mps;
    }
    for (auto& p : uplink_pose.Receive(t)) {
      ++res.commands_received;
      srpt->OnPose(t, p);
    }
    res.time.control_s += Seconds(Clock::now() - c1);
    if (srpt && t % kNmpcPeriod == 0) {
      const auto c2 = Clock::now();
      cmd = srpt->Update(t, state);
      res.time.nmpc_s += Seconds(Clock::now() - c2);
    }

    // 5. Plant.
    const auto c3 = Clock::now();
    const bool finite = car.Step(ToSeconds(kPlantTick), cmd, *world.environment);
    res.time.plant_s += Seconds(Clock::now() - c3);
    t += kPlantTick;
    const vehicle::CarState s = car.State();
    if (!finite) {
      event("non_finite_state", "", state, s_hint);
      outcome = "non_finite_state";
      break;
    }

    // 6. Record and end conditions.
    if (t % kRecordPeriod == 0) {
      const auto pr = world.reference.Project(Eigen::Vector2d(s.x, s.y), s_hint, kProjectionWindow);
      s_hint = pr.s;
      TrajectorySample q;
      q.t_s = ToSeconds(t);
      q.s_m = pr.s;
      q.x_m = s.x, q.y_m = s.y, q.yaw_rad = s.yaw;
      q.speed_mps = s.speed();
      q.lateral_m = pr.lateral;
      q.steer_rad = s.steer;
      q.steer_rate_radps = s.steer_rate;
      q.ay_mps2 = s.ay;
      q.section = world.SectionAt(pr.s);
      res.trajectory.push_back(q);
      if (pr.s >= world.end_s) {
        outcome = "finished";
      } else if (std::abs(pr.lateral) > sc.left_road_m) {
        event("left_road", "lateral deviation " + std::to_string(pr.lateral) + " m", s, pr.s);
        outcome = "left_road";
      } else if (t >= max_time) {
        event("timeout", "", s, pr.s);
        outcome = (s.speed() < 0.05) ? "stopped" : "timeout";
      }
      if (options.progress && Seconds(Clock::now() - last_progress) > 0.5) {
        last_progress = Clock::now();
        const double wall = Seconds(last_progress - wall_start);
        char buf[160];
        const int sec = q.section;
        std::snprintf(buf, sizeof buf, "%-8s section %-3s %5.1f%%  %6.1fx real time", ModeName(mode),
                      sec >= 0 ? world.sections[static_cast<std::size_t>(sec)].id.c_str() : "-",
                      100.0 * (pr.s - world.start_s) / (world.end_s - world.start_s), ToSeconds(t) / wall);
        options.progress(buf);
      }
    }
  }

  res.outcome = outcome;
  res.completed = outcome == "finished";
  if (res.completed && !res.trajectory.empty()) {
    const auto& q = res.trajectory.back();
    res.events.push_back(Event{q.t_s, q.s_m, q.x_m, q.y_m, "finished", ""});
  }
  res.sim_s = ToSeconds(t);
  for (const auto& r : world.sections) res.sections.push_back({r, ComputeRangeMetrics(res.trajectory, r.start_m, r.end_m)});
  res.overall = ComputeRangeMetrics(res.trajectory, world.start_s, world.end_s);
  if (srpt) {
    res.nmpc = srpt->Stats();
    res.nmpc_cost_scaling = sc.srpt_cost_scaling;
    res.nmpc_kkt_solver = srpt->KktSolverName();
  }
  res.wall_s = Seconds(Clock::now() - wall_start);
  res.time.other_s = std::max(0.0, res.wall_s - res.time.plant_s - res.time.sumo_s - res.time.control_s - res.time.nmpc_s);
  return res;
}

}  // namespace teleopsim::sim

#include "src/sim/loop.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/units.h"
#include "src/sumo/footprint.h"
#include "teleop/corridor.h"

namespace teleopsim::sim {
namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// Search window of the recorder's projection of the CG onto the reference around the last
// recorded s [m]: 100 Hz samples move < 0.5 m at any speed this simulator drives.
constexpr double kRecordProjectionWindowM = 15.0;
constexpr double kStandstillMps = 0.05;  // below this at max_time the outcome is "stopped"

teleop::StateFrame Capture(SimTime t, const vehicle::CarState& s, const teleop::StreetView& street) {
  teleop::StateFrame f;
  f.street = street;
  f.capture_time = t;
  f.x = s.x, f.y = s.y, f.yaw = s.yaw;
  f.speed = s.speed();
  f.beta = s.beta();
  f.yaw_rate = s.yaw_rate;
  f.steer = s.steer;
  return f;
}

// Who ran into whom, from the other's centre in the ego's body frame (x forward): beyond the
// front half of the ego, the ego moving and closing on it -> the ego ran into it; beyond the
// front half and it coming at the standing ego (a car crossing a junction into the front of
// an ego that waits there), or beyond the rear half and it closing on the ego -> it ran into
// the ego; anything else is a side impact.
std::string CollisionRole(const sumo::OrientedBox& ego, const vehicle::CarState& s,
                          const sumo::BackgroundVehicle& v) {
  const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
  const double dx = v.pose.x - ego.centre.x(), dy = v.pose.y - ego.centre.y();
  const double fwd = c * dx + sn * dy;
  const double v_other = v.speed_mps * std::cos(v.pose.yaw - s.yaw);  // along the ego's heading
  constexpr double kMoving = 0.3;                                     // [m/s] slower counts as standing
  if (fwd > 0.5 * ego.length_m) {
    if (s.speed() >= kMoving && s.speed() > v_other) return "ego_ran_into_other";
    if (s.speed() < kMoving && v_other <= -kMoving) return "other_ran_into_ego";
  }
  if (fwd < -0.5 * ego.length_m && v_other > s.speed()) return "other_ran_into_ego";
  return "side";
}

int SectionAt(const std::vector<SectionRange>& sections, double s) {
  for (std::size_t i = 0; i < sections.size(); ++i)
    if (s >= sections[i].start_m && s < sections[i].end_m) return static_cast<int>(i);
  return -1;
}

}  // namespace

const char* OutcomeName(Outcome o) {
  switch (o) {
    case Outcome::kFinished:
      return "finished";
    case Outcome::kLeftRoad:
      return "left_road";
    case Outcome::kCollision:
      return "collision";
    case Outcome::kTimeout:
      return "timeout";
    case Outcome::kStopped:
      return "stopped";
    case Outcome::kNonFiniteState:
      return "non_finite_state";
    case Outcome::kEndOfRoute:
      return "end_of_route";
    case Outcome::kInterrupted:
      return "interrupted";
  }
  return "?";
}

std::optional<Outcome> ParseOutcome(const std::string& s) {
  for (Outcome o : kAllOutcomes)
    if (s == OutcomeName(o)) return o;
  return std::nullopt;
}

const char* PhaseName(Phase p) {
  switch (p) {
    case Phase::kTraffic:
      return "traffic";
    case Phase::kFrame:
      return "frame";
    case Phase::kStation:
      return "station";
    case Phase::kVehicle:
      return "vehicle";
    case Phase::kVehicleUpdate:
      return "vehicle_update";
    case Phase::kPlant:
      return "plant";
    case Phase::kRecord:
      return "record";
  }
  return "?";
}

void ScheduleTable::Check() const {
  TELEOPSIM_CHECK(plant_tick > 0, "ScheduleTable.plant_tick must be > 0");
  for (SimTime p : {traffic_period, record_period, snapshot_period})
    TELEOPSIM_CHECK(p > 0 && p % plant_tick == 0, "ScheduleTable: every period must be whole plant ticks");
  TELEOPSIM_CHECK(vehicle_update_period >= 0 && vehicle_update_period % plant_tick == 0,
                  "ScheduleTable.vehicle_update_period must be whole plant ticks");
  TELEOPSIM_CHECK(frame_rate_hz > 0 && command_rate_hz > 0, "ScheduleTable rates must be > 0");
}

std::string ScheduleTable::Describe() const {
  std::ostringstream o;
  char buf[160];
  const auto row = [&](const char* phase, const char* name, const std::string& when) {
    std::snprintf(buf, sizeof buf, "  %-16s %-16s %s\n", phase, name, when.c_str());
    o << buf;
  };
  const auto period = [](SimTime p) {
    char b[64];
    std::snprintf(b, sizeof b, "every %.6g ms (%.6g Hz)", p * 1e-3, 1e6 / static_cast<double>(p));
    return std::string(b);
  };
  const auto rate = [](double hz) {
    char b[64];
    std::snprintf(b, sizeof b, "at floor(k 1e6 / %.6g) us (%.6g Hz)", hz, hz);
    return std::string(b);
  };
  o << "  phase            schedule         instants\n";
  row("1 traffic", "traffic step", period(traffic_period));
  row("1 traffic", "snapshot", period(snapshot_period) + ", at traffic steps");
  row("2 frame", "frames", rate(frame_rate_hz));
  row("3 station", "commands", rate(command_rate_hz));
  row("4 vehicle", "vehicle update", vehicle_update_period > 0 ? period(vehicle_update_period) : "none");
  row("5 plant", "plant tick", period(plant_tick));
  row("6 record", "record", period(record_period) + ", after the plant step");
  return o.str();
}

LoopRecord RunLoop(const LoopBlocks& b, const ScheduleTable& table, const LoopLimits& limits,
                   const LoopOptions& options) {
  TELEOPSIM_CHECK(b.reference && b.sections && b.plant && b.environment && b.traffic && b.station &&
                      b.vehicle_side && b.downlink && b.uplink,
                  "RunLoop: every block must be wired");
  table.Check();
  TELEOPSIM_CHECK(b.vehicle_side->UpdatePeriod() == table.vehicle_update_period,
                  "RunLoop: the schedule's vehicle update period must be the vehicle side's");
  const auto wall_start = Clock::now();
  LoopObserver* obs = options.observer;

  Schedule traffic_steps = Schedule::FromPeriod(table.traffic_period);
  Schedule snapshots = Schedule::FromPeriod(table.snapshot_period);
  Schedule frames = Schedule::FromRate(table.frame_rate_hz);
  Schedule commands = Schedule::FromRate(table.command_rate_hz);
  Schedule updates =
      table.vehicle_update_period > 0 ? Schedule::FromPeriod(table.vehicle_update_period) : Schedule::Never();
  // Recorded after the plant step, at the new time: the first sample is at one period.
  Schedule records = Schedule::FromPeriod(table.record_period, table.record_period);

  LoopRecord rec;
  double s_recorded = limits.start_s;  // the recorder's own projection hint (measurement)
  SimTime t = 0;
  std::optional<Outcome> outcome;
  bool in_collision = false;
  auto last_progress = Clock::now();
  Schedule views = options.view_period > 0 ? Schedule::FromPeriod(options.view_period) : Schedule::Never();
  std::optional<teleop::StateFrame> station_latest;  // the latest frame delivered (views)
  // The true street's longitudinal picture, refreshed every traffic step (safety record).
  std::optional<teleop::PathLeader> leader;
  std::optional<teleop::SignalAhead> prev_signal;
  bool aeb_active = false;

  const auto event = [&](const char* kind, const std::string& detail, const vehicle::CarState& s,
                         double s_ref) {
    rec.events.push_back(Event{ToSeconds(t), s_ref, s.x, s.y, kind, detail, "", ""});
  };

  while (!outcome) {
    if (options.before_tick) options.before_tick(t);
    // 1. Traffic.
    if (traffic_steps.Due(t)) {
      if (obs) obs->OnPhase(Phase::kTraffic, t);
      const auto c0 = Clock::now();
      const auto s = b.plant->State();
      sumo::EgoStatus st = b.traffic->MoveEgo(sumo::PlanarPose{s.x, s.y, s.yaw});
      if (st == sumo::EgoStatus::kOk) st = b.traffic->Step();
      rec.time.sumo_s += Seconds(Clock::now() - c0);
      if (st != sumo::EgoStatus::kOk) {
        // Off the network is a road departure; the end of the route or a removal by the
        // traffic simulation ends the run as end_of_route. Either way the ego is out of it.
        outcome = st == sumo::EgoStatus::kEgoOffNetwork ? Outcome::kLeftRoad : Outcome::kEndOfRoute;
        const std::string& why = b.traffic->LastError();
        event(OutcomeName(*outcome), std::string(sumo::EgoStatusName(st)) + (why.empty() ? "" : ": " + why),
              s, s_recorded);
        break;
      }
      // Collision: ego footprint (rectangle about its geometric centre) against traffic.
      const auto ego = sumo::FootprintFromPose(sumo::PlanarPose{s.x, s.y, s.yaw}, b.length_m, b.width_m,
                                               b.cg_to_front_bumper_m);
      const auto k0 = Clock::now();
      const auto hits = b.traffic->CollidingVehicles(ego);
      rec.time.collision_s += Seconds(Clock::now() - k0);
      ++rec.time.traffic_steps;
      if (!hits.empty() && !in_collision) {
        ++rec.collisions;
        std::string who = hits.front();
        std::string role = "side";
        for (const auto& v : b.traffic->Vehicles()) {
          if (v.id != who) continue;
          char buf[96];
          std::snprintf(buf, sizeof buf, " at (%.2f, %.2f) yaw %.1f deg", v.pose.x, v.pose.y,
                        RadToDeg(v.pose.yaw));
          who += buf;
          role = CollisionRole(ego, s, v);
        }
        event("collision", who, s, s_recorded);
        rec.events.back().other_id = hits.front();
        rec.events.back().role = role;
      }
      in_collision = !hits.empty();
      // The true street: the leader in the path corridor, and a red light run (the front
      // bumper crossed the stop line while it showed red: the signal was ahead at the last
      // step and is not now).
      const teleop::StreetView& street = b.traffic->Street();
      const auto pr_cg =
          b.reference->Project(Eigen::Vector2d(s.x, s.y), s_recorded, kRecordProjectionWindowM);
      leader =
          teleop::LeaderInCorridor(*b.reference, pr_cg.s, b.cg_to_front_bumper_m, street.users, b.corridor);
      if (prev_signal && prev_signal->distance_m > 0 && prev_signal->IsRed() &&
          (!street.signal || street.signal->tls_id != prev_signal->tls_id ||
           street.signal->distance_m <= 0)) {
        event("red_light_violation", prev_signal->tls_id, s, s_recorded);
      }
      prev_signal = street.signal;
      if (in_collision && limits.stop_on_collision) {
        outcome = Outcome::kCollision;
        break;
      }
      if (snapshots.Due(t)) {
        TrafficSnapshot snap;
        snap.t_s = ToSeconds(t);
        for (const auto& v : b.traffic->Vehicles())
          if (std::hypot(v.pose.x - s.x, v.pose.y - s.y) <= kSnapshotRadiusM)
            snap.vehicles.push_back({v.id, v.pose.x, v.pose.y, v.pose.yaw, v.length_m, v.width_m});
        rec.traffic.push_back(std::move(snap));
      }
    }

    const auto c1 = Clock::now();
    const vehicle::CarState state = b.plant->State();
    // 2. Frame: the vehicle's camera and telemetry, stamped at capture.
    if (frames.Due(t)) {
      if (obs) obs->OnPhase(Phase::kFrame, t);
      b.downlink->Send(t, Capture(t, state, b.traffic->Street()));
    }
    // 3. Station: what arrived, then the command if one is due.
    for (auto& f : b.downlink->Receive(t)) {
      b.station->OnFrame(t, f);
      if (options.view_period > 0) station_latest = std::move(f);
    }
    if (commands.Due(t)) {
      if (obs) obs->OnPhase(Phase::kStation, t);
      if (auto m = b.station->Command(t)) b.uplink->Send(t, std::move(*m));
      for (auto& [kind, detail] : b.station->DrainEvents()) event(kind.c_str(), detail, state, s_recorded);
      if (const auto why = b.station->EndRequested()) {
        event("interrupted", *why, state, s_recorded);
        outcome = Outcome::kInterrupted;
        break;
      }
    }
    // 4. Vehicle side: what arrived, then its own update on the local, undelayed state.
    for (auto& m : b.uplink->Receive(t)) {
      if (obs) obs->OnPhase(Phase::kVehicle, t);
      b.vehicle_side->OnMessage(t, m);
    }
    rec.time.control_s += Seconds(Clock::now() - c1);
    if (views.Due(t)) {
      rec.views.push_back(ViewSample{ToSeconds(t), Capture(t, state, b.traffic->Street()), station_latest,
                                     b.vehicle_side->Actuation().speed_ref_mps});
    }
    if (updates.Due(t)) {
      if (obs) obs->OnPhase(Phase::kVehicleUpdate, t);
      const auto c2 = Clock::now();
      b.vehicle_side->Update(t, state);
      rec.time.nmpc_s += Seconds(Clock::now() - c2);
    }

    // 4b. Vehicle-side emergency braking on the local view.
    vehicle::CarCommand actuation = b.vehicle_side->Actuation();
    if (b.aeb.enabled) {
      const double v = state.speed();
      const double closing = leader ? v - leader->speed_mps : 0.0;
      const double ttc = leader && closing > 1e-3 ? std::max(0.0, leader->gap_m) / closing : 1e9;
      if (!aeb_active && ttc < b.aeb.ttc_trigger_s) {
        aeb_active = true;
        char buf[96];
        std::snprintf(buf, sizeof buf, "%s, TTC %.2f s, gap %.2f m", leader->id.c_str(), ttc, leader->gap_m);
        event("aeb", buf, state, s_recorded);
      } else if (aeb_active && v < kStandstillMps &&
                 (!leader || leader->gap_m > b.aeb.release_gap_m || leader->speed_mps > 0.5)) {
        aeb_active = false;  // standing, and the path ahead is clear or the leader drives off
      }
      if (aeb_active) {
        actuation.brake_to_stop = false;
        actuation.longitudinal_mode = vehicle::CarCommand::LongitudinalMode::kCruise;
        actuation.speed_ref_mps = 0.0;
        actuation.accel_ff_mps2 = -b.aeb.decel_mps2;
      }
    }

    // 5. Plant.
    if (obs) obs->OnPhase(Phase::kPlant, t);
    const auto c3 = Clock::now();
    const bool finite = b.plant->Step(ToSeconds(table.plant_tick), actuation, *b.environment);
    rec.time.plant_s += Seconds(Clock::now() - c3);
    t += table.plant_tick;
    if (!finite) {
      event("non_finite_state", "", state, s_recorded);
      outcome = Outcome::kNonFiniteState;
      break;
    }

    // 6. Record and end conditions.
    if (records.Due(t)) {
      if (obs) obs->OnPhase(Phase::kRecord, t);
      const vehicle::CarState s = b.plant->State();
      const auto pr = b.reference->Project(Eigen::Vector2d(s.x, s.y), s_recorded, kRecordProjectionWindowM);
      s_recorded = pr.s;
      TrajectorySample q;
      q.t_s = ToSeconds(t);
      q.s_m = pr.s;
      q.x_m = s.x, q.y_m = s.y, q.yaw_rad = s.yaw;
      q.speed_mps = s.speed();
      q.lateral_m = pr.lateral;
      q.steer_rad = s.steer;
      q.steer_rate_radps = s.steer_rate;
      q.ay_mps2 = s.ay;
      q.ax_mps2 = s.ax;
      q.cmd_speed_mps = actuation.speed_ref_mps;
      if (leader) {
        const double v = s.speed();
        q.gap_m = leader->gap_m;
        q.leader_speed_mps = leader->speed_mps;
        if (v > leader->speed_mps + 1e-3) q.ttc_s = std::max(0.0, leader->gap_m) / (v - leader->speed_mps);
        if (v > 0.1) q.headway_s = std::max(0.0, leader->gap_m) / v;
      }
      if (const auto& sig = b.traffic->Street().signal) {
        q.signal_state = sig->state;
        q.signal_distance_m = sig->distance_m;
      }
      q.section = SectionAt(*b.sections, pr.s);
      rec.trajectory.push_back(q);
      if (pr.s >= limits.end_s) {
        outcome = Outcome::kFinished;
      } else if (std::abs(pr.lateral) > limits.left_road_m) {
        event("left_road", "lateral deviation " + std::to_string(pr.lateral) + " m", s, pr.s);
        outcome = Outcome::kLeftRoad;
      } else if (t >= limits.max_time) {
        event("timeout", "", s, pr.s);
        outcome = s.speed() < kStandstillMps ? Outcome::kStopped : Outcome::kTimeout;
      }
      if (options.progress && Seconds(Clock::now() - last_progress) > 0.5) {
        last_progress = Clock::now();
        const double wall = Seconds(last_progress - wall_start);
        char buf[160];
        const int sec = q.section;
        std::snprintf(buf, sizeof buf, "%-8s section %-3s %5.1f%%  %6.1fx real time", options.label.c_str(),
                      sec >= 0 ? (*b.sections)[static_cast<std::size_t>(sec)].id.c_str() : "-",
                      100.0 * (pr.s - limits.start_s) / (limits.end_s - limits.start_s), ToSeconds(t) / wall);
        options.progress(buf);
      }
    }
  }

  rec.outcome = *outcome;
  rec.end_time = t;
  if (rec.outcome == Outcome::kFinished && !rec.trajectory.empty()) {
    const auto& q = rec.trajectory.back();
    rec.events.push_back(Event{q.t_s, q.s_m, q.x_m, q.y_m, "finished", "", "", ""});
  }
  return rec;
}

}  // namespace teleopsim::sim

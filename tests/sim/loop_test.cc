// The loop (src/sim/loop.h) on a scripted traffic backend, no SUMO: the order of the phases
// within a tick, every schedule of the table, the link's delivery times, and how each way a
// run can end becomes its Outcome.
#include "src/sim/loop.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <set>
#include <utility>
#include <vector>

#include "teleop/delay.h"
#include "vehicle/params.h"

namespace teleopsim::sim {
namespace {

constexpr double kSpeed = 10.0;  // [m/s] start speed and speed reference of the scripted runs

// Traffic with no vehicles unless scripted: counts its steps and returns the scripted status.
class ScriptedTraffic final : public sumo::Traffic {
 public:
  int steps = 0;                 // Step() calls so far
  int off_network_at_step = -1;  // MoveEgo returns kEgoOffNetwork before this step
  int end_of_route_at_step = -1;
  std::set<int> collide_at_steps;  // steps after which a vehicle overlaps the ego
  std::vector<sumo::PlanarPose> moves;
  std::vector<sumo::BackgroundVehicle> parked;  // present at every step

  sumo::EgoStatus MoveEgo(const sumo::PlanarPose& ego) override {
    moves.push_back(ego);
    if (steps == off_network_at_step) return Fail(sumo::EgoStatus::kEgoOffNetwork, "15.2 m from the route");
    if (steps == end_of_route_at_step) return Fail(sumo::EgoStatus::kEgoEndOfRoute, "");
    last_ego_ = ego;
    return sumo::EgoStatus::kOk;
  }
  sumo::EgoStatus Step() override {
    ++steps;
    vehicles_ = parked;
    if (collide_at_steps.count(steps))
      vehicles_.push_back({"car7", {last_ego_.x, last_ego_.y, last_ego_.yaw}, 4.0, 1.8, 0.0});
    return sumo::EgoStatus::kOk;
  }
  const std::vector<sumo::BackgroundVehicle>& Vehicles() const override { return vehicles_; }
  std::vector<std::string> CollidingVehicles(const sumo::OrientedBox& ego) const override {
    std::vector<std::string> ids;
    for (const auto& v : vehicles_)
      if (sumo::Overlap(ego, v.Footprint())) ids.push_back(v.id);
    return ids;
  }
  const std::string& LastError() const override { return error_; }
  const teleop::StreetView& Street() const override { return street; }
  teleop::StreetView street;  // scripted: what the frames carry

 private:
  sumo::EgoStatus Fail(sumo::EgoStatus s, const std::string& why) {
    error_ = why;
    return s;
  }
  sumo::PlanarPose last_ego_;
  std::vector<sumo::BackgroundVehicle> vehicles_;
  std::string error_;
};

// A station that remembers what arrived and sends a fixed steer command.
class ProbeStation final : public teleop::Station {
 public:
  double steer_rad = 0.0;
  std::vector<std::pair<SimTime, SimTime>> frames;  // (receive time, capture time)
  std::vector<SimTime> commands;
  const char* Name() const override { return "ProbeStation"; }
  void OnFrame(SimTime now, const teleop::StateFrame& f) override {
    frames.emplace_back(now, f.capture_time);
  }
  std::optional<teleop::UplinkMessage> Command(SimTime now) override {
    commands.push_back(now);
    if (frames.empty()) return std::nullopt;  // as every station: nothing to act on yet
    return teleop::SteerCommand{now, steer_rad, kSpeed};
  }
};

// A vehicle side that applies steer commands and has a 20 ms periodic update.
class ProbeVehicleSide final : public teleop::VehicleSide {
 public:
  ProbeVehicleSide() {
    command_.steer_mode = vehicle::CarCommand::SteerMode::kAngle;
    command_.speed_ref_mps = kSpeed;
  }
  std::vector<std::pair<SimTime, SimTime>> messages;  // (receive time, send time)
  std::vector<SimTime> updates;
  const char* Name() const override { return "ProbeVehicleSide"; }
  void OnMessage(SimTime now, const teleop::UplinkMessage& m) override {
    messages.emplace_back(now, teleop::SendTime(m));
    command_.steer_angle_rad = std::get<teleop::SteerCommand>(m).steer_rad;
  }
  void SetSpeedRef(double v) { command_.speed_ref_mps = v; }
  SimTime UpdatePeriod() const override { return 20'000; }
  void Update(SimTime now, const vehicle::CarState&) override { updates.push_back(now); }
  const vehicle::CarCommand& Actuation() const override { return command_; }

 private:
  vehicle::CarCommand command_;
};

class PhaseLog final : public LoopObserver {
 public:
  std::vector<std::pair<Phase, SimTime>> log;
  void OnPhase(Phase p, SimTime t) override { log.emplace_back(p, t); }
};

std::unique_ptr<teleop::DelayModel> Constant(double ms) {
  teleop::DelaySpec d;
  d.kind = teleop::DelaySpec::Kind::kConstant;
  d.constant_ms = ms;
  return teleop::MakeDelayModel(d, 1);
}

// One scripted run: a straight 300 m reference along x, the car at s = 5 m at 10 m/s.
struct Bench {
  teleop::ReferencePath reference =
      teleop::ReferencePath::FromPolyline({Eigen::Vector2d(0, 0), Eigen::Vector2d(300, 0)}, 0.25, 0.0);
  std::vector<SectionRange> sections = {{"A", "first", "straight", 10.0, 30.0},
                                        {"B", "second", "straight", 30.0, 60.0}};
  vehicle::VehicleParams params;
  vehicle::Car car{params, 5.0, 0.0, 0.0, kSpeed};
  vehicle::UniformEnvironment environment;
  ScriptedTraffic traffic;
  ProbeStation station;
  ProbeVehicleSide vehicle_side;
  teleop::FifoChannel<teleop::StateFrame> downlink;
  teleop::FifoChannel<teleop::UplinkMessage> uplink;
  ScheduleTable table;
  LoopLimits limits;
  PhaseLog phases;

  Bench(double downlink_ms, double uplink_ms) : downlink(Constant(downlink_ms)), uplink(Constant(uplink_ms)) {
    table.vehicle_update_period = 20'000;
    limits.start_s = 5.0;
    limits.end_s = 60.0;
    limits.max_time = 30 * kMicrosPerSecond;
  }
  LoopBlocks::Aeb aeb;  // off unless a test turns it on
  LoopRecord Run() {
    LoopBlocks b;
    b.aeb = aeb;
    b.reference = &reference;
    b.sections = &sections;
    b.plant = &car;
    b.environment = &environment;
    b.traffic = &traffic;
    b.station = &station;
    b.vehicle_side = &vehicle_side;
    b.downlink = &downlink;
    b.uplink = &uplink;
    LoopOptions o;
    o.observer = &phases;
    return RunLoop(b, table, limits, o);
  }
};

int Rank(Phase p) { return static_cast<int>(p); }

TEST(Loop, PhasesRunInTheirFixedOrderWithinEveryTick) {
  Bench b(100.0, 50.0);
  const LoopRecord r = b.Run();
  ASSERT_EQ(r.outcome, Outcome::kFinished);
  // The record phase runs after the plant step at the new time t + 1 ms: it belongs to the
  // tick that started 1 ms earlier. Within a tick the phases' ranks never decrease, and the
  // ticks follow each other in time.
  std::pair<SimTime, int> prev{-1, -1};
  std::size_t checked = 0;
  for (const auto& [p, t] : b.phases.log) {
    const SimTime tick = p == Phase::kRecord ? t - kPlantTick : t;
    const std::pair<SimTime, int> key{tick, Rank(p)};
    ASSERT_LE(prev, key) << PhaseName(p) << " at " << t << " us after rank " << prev.second << " at "
                         << prev.first;
    prev = key;
    ++checked;
  }
  // Every tick has one plant phase: 5.5 s at 1 kHz is about 5500 of them, plus the rest.
  EXPECT_GT(checked, 5500u);
  // At t = 0 everything periodic is due: traffic, frame, station command, vehicle update,
  // then the plant; no message has arrived yet (uplink 50 ms).
  const std::vector<Phase> first = {Phase::kTraffic, Phase::kFrame, Phase::kStation, Phase::kVehicleUpdate,
                                    Phase::kPlant};
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(b.phases.log[i].first, first[i]) << i;
}

TEST(Loop, EveryScheduleFiresAtItsInstants) {
  Bench b(100.0, 50.0);
  const LoopRecord r = b.Run();
  ASSERT_EQ(r.outcome, Outcome::kFinished);
  const SimTime end = r.end_time;
  // Traffic every 20 ms from t = 0, while t < end: floor((end - 1 tick) / 20 ms) + 1 steps.
  EXPECT_EQ(b.traffic.steps, (end - kPlantTick) / 20'000 + 1);
  // Vehicle updates at k * 20 ms exactly.
  ASSERT_FALSE(b.vehicle_side.updates.empty());
  for (std::size_t k = 0; k < b.vehicle_side.updates.size(); ++k)
    EXPECT_EQ(b.vehicle_side.updates[k], static_cast<SimTime>(k) * 20'000);
  // Commands at the first tick at or after floor(k 1e6 / 30) us: 0, 33333 -> 34000,
  // 66666 -> 67000, 100000, 133333 -> 134000 (the schedule does not drift: k = 3 is 100 ms
  // exactly, not 3 x 33 ms).
  const std::vector<SimTime> first_commands = {0, 34'000, 67'000, 100'000, 134'000};
  for (std::size_t k = 0; k < first_commands.size(); ++k) EXPECT_EQ(b.station.commands[k], first_commands[k]);
  EXPECT_EQ(b.station.commands[30], 1'000'000);
  // Frames are captured at the same ticks and arrive 100 ms later.
  ASSERT_GE(b.station.frames.size(), 3u);
  EXPECT_EQ(b.station.frames[0], (std::pair<SimTime, SimTime>{100'000, 0}));
  EXPECT_EQ(b.station.frames[1], (std::pair<SimTime, SimTime>{134'000, 34'000}));
  EXPECT_EQ(b.station.frames[2], (std::pair<SimTime, SimTime>{167'000, 67'000}));
  // The first command the station can send is at the first command instant with a frame:
  // 100000 (frame 0 arrived in phase 3 of that very tick); it arrives 50 ms later.
  ASSERT_FALSE(b.vehicle_side.messages.empty());
  EXPECT_EQ(b.vehicle_side.messages[0], (std::pair<SimTime, SimTime>{150'000, 100'000}));
  // Records every 10 ms from 10 ms, one trajectory sample each.
  ASSERT_FALSE(r.trajectory.empty());
  EXPECT_DOUBLE_EQ(r.trajectory[0].t_s, 0.010);
  EXPECT_DOUBLE_EQ(r.trajectory[1].t_s, 0.020);
  EXPECT_EQ(r.trajectory.size(), static_cast<std::size_t>(end / 10'000));
  // Snapshots every 0.5 s at traffic steps: t = 0, 0.5, ..., 5 s for a 5.5 s run (the run
  // ends in the record phase at 5.5 s, before another traffic step).
  ASSERT_EQ(r.traffic.size(), 11u);
  EXPECT_DOUBLE_EQ(r.traffic[1].t_s, 0.5);
  EXPECT_DOUBLE_EQ(r.traffic[10].t_s, 5.0);
}

TEST(Loop, SnapshotsKeepOnlyVehiclesNearTheEgo) {
  Bench b(0.0, 0.0);
  // The ego drives along y = 0 from x = 5 to 60 m: "near" is at most hypot(25, 40) = 47 m
  // from it, "far" at least 150 m (kSnapshotRadiusM = 100 m).
  b.traffic.parked.push_back({"near", {30, 40, 0}, 4.0, 1.8, 0.0});
  b.traffic.parked.push_back({"far", {30, 150, 0}, 4.0, 1.8, 0.0});
  const LoopRecord r = b.Run();
  ASSERT_FALSE(r.traffic.empty());
  for (const auto& snap : r.traffic) {
    ASSERT_EQ(snap.vehicles.size(), 1u) << snap.t_s;
    EXPECT_EQ(snap.vehicles[0].id, "near");
  }
}

TEST(Loop, ZeroDelayLinkDeliversInTheSameTick) {
  Bench b(0.0, 0.0);
  const LoopRecord r = b.Run();
  ASSERT_EQ(r.outcome, Outcome::kFinished);
  for (const auto& [received, captured] : b.station.frames) ASSERT_EQ(received, captured);
  for (const auto& [received, sent] : b.vehicle_side.messages) ASSERT_EQ(received, sent);
  // One message per command instant, from the first (a frame arrived before the command).
  EXPECT_EQ(b.vehicle_side.messages.size(), b.station.commands.size());
}

TEST(Loop, FinishesAtTheFinishLineWithSectionsRecorded) {
  Bench b(0.0, 0.0);
  const LoopRecord r = b.Run();
  ASSERT_EQ(r.outcome, Outcome::kFinished);
  // 55 m at 10 m/s: the first sample past s = 60 m comes at 5.5 s (the car holds 10 m/s to
  // within the cruise PI's error; 20 ms either way is 0.2 m).
  EXPECT_NEAR(ToSeconds(r.end_time), 5.5, 0.05);
  EXPECT_GE(r.trajectory.back().s_m, 60.0);
  ASSERT_FALSE(r.events.empty());
  EXPECT_EQ(r.events.back().kind, "finished");
  // Section indices: -1 before A (s < 10), 0 in A, 1 in B.
  EXPECT_EQ(r.trajectory.front().section, -1);
  int in_a = 0, in_b = 0;
  for (const auto& q : r.trajectory) (q.section == 0 ? in_a : in_b) += q.section >= 0;
  EXPECT_NEAR(in_a, 200, 3);  // 20 m at 10 m/s, 100 samples per second
  EXPECT_NEAR(in_b, 300, 3);
}

TEST(Loop, LeavingTheNetworkIsLeftRoadAtThatStep) {
  Bench b(0.0, 0.0);
  b.traffic.off_network_at_step = 10;  // the 11th MoveEgo, at t = 10 x 20 ms
  const LoopRecord r = b.Run();
  EXPECT_EQ(r.outcome, Outcome::kLeftRoad);
  EXPECT_EQ(r.end_time, 200'000);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].kind, "left_road");
  EXPECT_EQ(r.events[0].detail, "off_network: 15.2 m from the route");
  EXPECT_DOUBLE_EQ(r.events[0].t_s, 0.2);
}

TEST(Loop, EndOfRouteEndsTheRun) {
  Bench b(0.0, 0.0);
  b.traffic.end_of_route_at_step = 3;
  const LoopRecord r = b.Run();
  EXPECT_EQ(r.outcome, Outcome::kEndOfRoute);
  EXPECT_EQ(r.end_time, 60'000);
}

TEST(Loop, CollisionStopsTheRunWhenAsked) {
  Bench b(0.0, 0.0);
  b.traffic.collide_at_steps = {5, 6, 7};
  const LoopRecord r = b.Run();
  EXPECT_EQ(r.outcome, Outcome::kCollision);
  EXPECT_EQ(r.collisions, 1);
  EXPECT_EQ(r.end_time, 80'000);  // the 5th step is the one at t = 4 x 20 ms
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_THAT(r.events[0].detail, ::testing::StartsWith("car7 at ("));
}

TEST(Loop, CollisionIsCountedOncePerContactWhenTheRunGoesOn) {
  Bench b(0.0, 0.0);
  b.limits.stop_on_collision = false;
  b.traffic.collide_at_steps = {5, 6, 7, 50};  // two contacts: steps 5-7 and step 50
  const LoopRecord r = b.Run();
  EXPECT_EQ(r.outcome, Outcome::kFinished);
  EXPECT_EQ(r.collisions, 2);
}

TEST(Loop, TimeoutWhileMovingAndStoppedAtStandstill) {
  {
    Bench b(0.0, 0.0);
    b.limits.max_time = 2 * kMicrosPerSecond;
    const LoopRecord r = b.Run();
    EXPECT_EQ(r.outcome, Outcome::kTimeout);
    EXPECT_EQ(r.end_time, 2 * kMicrosPerSecond);
    EXPECT_EQ(r.events.back().kind, "timeout");
  }
  {
    // At rest with a zero speed reference: the car stays below 0.05 m/s, so "stopped".
    Bench b(0.0, 0.0);
    b.car = vehicle::Car(b.params, 5.0, 0.0, 0.0, 0.0);
    b.vehicle_side.SetSpeedRef(0.0);
    b.limits.max_time = 1 * kMicrosPerSecond;
    const LoopRecord r = b.Run();
    EXPECT_EQ(r.outcome, Outcome::kStopped);
    EXPECT_EQ(r.end_time, 1 * kMicrosPerSecond);
  }
}

TEST(Loop, LateralDeviationBeyondTheLimitIsLeftRoad) {
  Bench b(0.0, 0.0);
  b.station.steer_rad = 0.2;  // steers left and never back
  b.limits.left_road_m = 2.0;
  const LoopRecord r = b.Run();
  EXPECT_EQ(r.outcome, Outcome::kLeftRoad);
  ASSERT_FALSE(r.events.empty());
  EXPECT_EQ(r.events.back().kind, "left_road");
  EXPECT_GT(std::abs(r.trajectory.back().lateral_m), 2.0);
  EXPECT_LT(std::abs(r.trajectory[r.trajectory.size() - 2].lateral_m), 2.0);
}

TEST(Outcome, NamesRoundTrip) {
  for (Outcome o : kAllOutcomes) EXPECT_EQ(ParseOutcome(OutcomeName(o)), o);
  EXPECT_EQ(ParseOutcome("crashed"), std::nullopt);
  EXPECT_STREQ(OutcomeName(Outcome::kLeftRoad), "left_road");  // summary.json contract
}

TEST(Schedule, RateInstantsDoNotDrift) {
  const Schedule s = Schedule::FromRate(30.0);
  EXPECT_EQ(s.Instant(1), 33'333);
  EXPECT_EQ(s.Instant(3), 100'000);
  EXPECT_EQ(s.Instant(3000), 100'000'000);  // 100 s: exactly, not 99 999 900
  const Schedule p = Schedule::FromPeriod(10'000, 10'000);
  EXPECT_EQ(p.Instant(0), 10'000);
  EXPECT_EQ(p.Instant(4), 50'000);
}

// Vehicle-side AEB (LoopBlocks::Aeb) on the true street: a car standing in the path 40 m
// ahead of an ego the operator keeps at 10 m/s. The AEB fires once when the TTC drops under
// 1 s (gap ~10 m at 10 m/s), brakes at up to 8 m/s^2 (10 m/s stops in ~6.3 m plus the servo
// lag) and the ego stops short of the car: no collision; the event names the car.
TEST(Loop, AebBrakesBeforeAStandingCarTheOperatorIgnores) {
  Bench b(0.0, 0.0);
  b.aeb.enabled = true;
  b.limits.end_s = 100.0;
  b.limits.max_time = 12 * kMicrosPerSecond;
  // Standing car, centre at x = 49.3 (rear at 47.3): 40 m ahead of the front bumper at 7.3.
  b.traffic.street.users.push_back(
      {"stopped", teleop::RoadUserKind::kVehicle, 49.3, 0.0, 0.0, 0.0, 4.0, 1.8});
  const LoopRecord r = b.Run();
  int aeb = 0;
  std::string detail;
  for (const auto& e : r.events)
    if (e.kind == "aeb") ++aeb, detail = e.detail;
  EXPECT_EQ(aeb, 1);
  EXPECT_NE(detail.find("stopped"), std::string::npos) << detail;
  // Stopped behind it: front bumper (CG + 2.3 m, vehicle params default) short of 47.3 m.
  ASSERT_FALSE(r.trajectory.empty());
  const auto& last = r.trajectory.back();
  EXPECT_LT(last.speed_mps, 0.05);
  EXPECT_LT(last.x_m + b.params.cg_to_front_bumper_m, 47.3);
  EXPECT_GT(last.x_m + b.params.cg_to_front_bumper_m, 47.3 - 10.0);
  // Without the AEB the probe operator drives on through it (the gap goes to zero).
  Bench c(0.0, 0.0);
  c.limits.end_s = 100.0;
  c.limits.max_time = 12 * kMicrosPerSecond;
  c.traffic.street.users = b.traffic.street.users;
  const LoopRecord q = c.Run();
  EXPECT_GT(q.trajectory.back().x_m, 60.0);
}

}  // namespace
}  // namespace teleopsim::sim

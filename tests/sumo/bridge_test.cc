#include "src/sumo/bridge.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "common/errors.h"
#include "tests/sumo/shipped_nets.h"

namespace teleopsim::sumo {
namespace {

using ::testing::HasSubstr;

const std::string kDir = std::string(TELEOPSIM_SOURCE_DIR) + "/sumo_net/";
constexpr double kV = 20.0 / 3.6;  // 20 km/h, the paper's reference speed [m/s]

SumoBridge::Config PaperConfig() { return testing::PaperTrackNet(); }
SumoBridge::Config UrbanConfig() { return testing::UrbanNet(); }

// CG pose on the centre line at arc length s (the lane is the reference; a real run takes
// the pose from the plant).
PlanarPose OnLine(const RouteCentreLine& l, double s) { return PoseAt(l, s); }

// The CG pose at s_cg, computed from the centre line of a short-lived network session
// (before the bridge starts; only one SUMO simulation may be loaded at a time).
PlanarPose StartPose(const SumoBridge::Config& c, double s_cg) {
  return OnLine(LoadRouteCentreLine(c.net_file, c.route_edges, c.route_lane, c.source_file), s_cg);
}

TEST(BridgeTest, DrivesTenSecondsOnThePaperTrack) {
  const SumoBridge::Config c = PaperConfig();
  const double s0 = 5.0;  // CG at s = 5 m: the front bumper (2.3 m ahead) is on lane t_start_0
  SumoBridge bridge(c);
  bridge.Start(StartPose(c, s0));
  EXPECT_NEAR(bridge.Time(), 0.02, 1e-9);  // Start steps once to insert the ego
  const RouteCentreLine& line = bridge.CentreLine();
  const int steps = static_cast<int>(std::lround(10.0 / c.step_s));
  int max_vehicles = 0, collisions = 0;
  for (int k = 1; k <= steps; ++k) {
    const PlanarPose p = OnLine(line, s0 + kV * c.step_s * k);
    ASSERT_EQ(bridge.MoveEgo(p), EgoStatus::kOk) << bridge.LastError();
    ASSERT_EQ(bridge.Step(), EgoStatus::kOk) << bridge.LastError();
    max_vehicles = std::max<int>(max_vehicles, static_cast<int>(bridge.Vehicles().size()));
    collisions +=
        !bridge.CollidingVehicles(FootprintFromPose(p, c.ego_length_m, c.ego_width_m, c.cg_to_front_bumper_m))
             .empty();
  }
  EXPECT_NEAR(bridge.Time(), 0.02 * (steps + 1), 1e-9);
  // s_cg = 5 + 5.556 * 10 = 60.56 m: in junction J1 (centre at s = 60), the front bumper at
  // 62.86 m is on J1's internal lane (48.80 - 71.20).
  EXPECT_NEAR(bridge.EgoFrontS(), 5.0 + kV * 10.0 + c.cg_to_front_bumper_m, 1e-6);
  // SUMO holds the ego exactly where we put it (keepRoute bit 1: exact x, y): its position is
  // the front bumper = CG + 2.3 m east (the track runs east here, y = -5.25).
  const libsumo::TraCIPosition pos = libsumo::Vehicle::getPosition(c.ego_id);
  EXPECT_NEAR(pos.x, 5.0 + kV * 10.0 + 2.3, 1e-6);
  EXPECT_NEAR(pos.y, -5.25, 1e-6);
  EXPECT_NEAR(libsumo::Vehicle::getAngle(c.ego_id), 90.0, 1e-6);
  // SUMO infers the ego's speed from the displacement per step (sumo-cosim.md).
  EXPECT_NEAR(libsumo::Vehicle::getSpeed(c.ego_id), kV, 1e-6);
  // The route still holds every edge (keepRoute bit 0: SUMO never replaces it).
  EXPECT_EQ(libsumo::Vehicle::getRoute(c.ego_id), c.route_edges);
  // Background traffic: the parked obstacle from t = 0, then oncoming and crossing flows
  // (first departures at 0, 2, 3, 6, 9 s).
  EXPECT_GE(max_vehicles, 5);
  // The parked obstacle: front bumper at lane position 48.8 m of t_C_0 (lane from x = 169.2
  // at y = 77.75, heading east), length 4.5 m: centre at x = 169.2 + 48.8 - 2.25 = 215.75.
  const auto& v = bridge.Vehicles();
  const auto it =
      std::find_if(v.begin(), v.end(), [](const BackgroundVehicle& b) { return b.id == "obstacle_C"; });
  ASSERT_NE(it, v.end());
  EXPECT_NEAR(it->pose.x, 215.75, 1e-6);
  EXPECT_NEAR(it->pose.y, 77.75, 1e-6);
  EXPECT_NEAR(it->pose.yaw, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(it->length_m, 4.5);
  EXPECT_DOUBLE_EQ(it->width_m, 1.8);
  EXPECT_DOUBLE_EQ(it->speed_mps, 0.0);
  // The bench's traffic counts (bench run's "traffic"): the parked obstacle stands in every
  // step (Start's and these 500), so each step has at least one halting vehicle; no vehicle
  // leaves the track in 10 s, so the most after any step is the most seen here.
  const Traffic::Timing timing = bridge.StepTiming();
  EXPECT_GE(timing.halting_reads, steps + 1);
  EXPECT_LT(timing.halting_reads, timing.vehicle_reads);  // the flows move
  EXPECT_EQ(timing.max_vehicles, max_vehicles);
  EXPECT_GE(timing.min_vehicles, 1);
  EXPECT_LE(timing.min_vehicles * (steps + 1), timing.vehicle_reads);
  // Side-road traffic at J1 yields to the ego: x_J1_LR.0 (departed at t = 0 on the side road
  // north of J1) waits at the stop line while the ego is in the junction, and moves off once
  // the ego has passed (2 s more, front bumper ~11 m beyond the junction centre).
  auto crossing_speed = [&] {
    for (const auto& b : bridge.Vehicles()) {
      if (b.id == "x_J1_LR.0") return b.speed_mps;
    }
    return -1.0;
  };
  EXPECT_DOUBLE_EQ(crossing_speed(), 0.0);
  for (int k = steps + 1; k <= steps + 100; ++k) {
    const PlanarPose p = OnLine(line, s0 + kV * c.step_s * k);
    ASSERT_EQ(bridge.MoveEgo(p), EgoStatus::kOk);
    ASSERT_EQ(bridge.Step(), EgoStatus::kOk);
    collisions +=
        !bridge.CollidingVehicles(FootprintFromPose(p, c.ego_length_m, c.ego_width_m, c.cg_to_front_bumper_m))
             .empty();
  }
  EXPECT_GT(crossing_speed(), 0.5);
  EXPECT_EQ(collisions, 0);  // no footprint overlap in 12 s
}

// Section C of docs/networks.md: the documented double-lane-change offset clears the parked
// obstacle, and without it the ego hits the obstacle where the table says it stands.
TEST(BridgeTest, DoubleLaneChangeClearsTheParkedObstacle) {
  // Lateral offset (left +) of the CG reference, docs/networks.md section C.
  auto dlc = [](double s) {
    const double a = 252.54, b = 267.54, c = 292.54, d = 307.54;
    if (s < a || s > d) return 0.0;
    if (s < b) return 1.75 * (1 - std::cos(M_PI * (s - a) / 15));
    if (s < c) return 3.5;
    return 1.75 * (1 + std::cos(M_PI * (s - c) / 15));
  };
  for (bool with_dlc : {true, false}) {
    const SumoBridge::Config c = PaperConfig();
    const double s0 = 240.0;
    SumoBridge bridge(c);
    bridge.Start(StartPose(c, s0));
    double first_hit_s = -1;
    for (int k = 1; k <= 800; ++k) {  // to s = 240 + 88.9 = 328.9, past the section
      const double s = s0 + kV * c.step_s * k;
      PlanarPose p = OnLine(bridge.CentreLine(), s);
      const double off = with_dlc ? dlc(s) : 0.0;
      p.x -= off * std::sin(p.yaw);
      p.y += off * std::cos(p.yaw);
      ASSERT_EQ(bridge.MoveEgo(p), EgoStatus::kOk);
      ASSERT_EQ(bridge.Step(), EgoStatus::kOk);
      const auto hit = bridge.CollidingVehicles(FootprintFromPose(p, 3.9, 1.7, 2.3));
      if (first_hit_s < 0 && !hit.empty()) {
        EXPECT_EQ(hit.front(), "obstacle_C");
        first_hit_s = s;
      }
    }
    if (with_dlc) {
      EXPECT_LT(first_hit_s, 0) << "hit at s = " << first_hit_s;
    } else {
      // The obstacle's rear is at s = 278.04; the ego's front (CG + 2.3 m) touches it at
      // CG s = 275.74, detected within one step (0.11 m).
      EXPECT_NEAR(first_hit_s, 275.74, 0.12);
    }
  }
}

TEST(BridgeTest, EndOfRouteIsAnEventNotAnAbort) {
  const SumoBridge::Config c = PaperConfig();
  // CG at s = 700: front at 702.3; the end-of-route margin (10 m) is reached at front
  // s = 718.92, i.e. after (718.92 - 702.3) / 5.556 = 2.99 s.
  const double s0 = 700.0;
  SumoBridge bridge(c);
  bridge.Start(StartPose(c, s0));
  int k = 1;
  EgoStatus st = EgoStatus::kOk;
  for (; k <= 400 && st == EgoStatus::kOk; ++k) {
    st = bridge.MoveEgo(OnLine(bridge.CentreLine(), s0 + kV * c.step_s * k));
    if (st == EgoStatus::kOk) st = bridge.Step();
  }
  EXPECT_EQ(st, EgoStatus::kEgoEndOfRoute);
  EXPECT_NEAR((k - 1) * c.step_s, 2.99, 0.03);
  // Sticky, no further libsumo call for the ego, and the background keeps running.
  EXPECT_EQ(bridge.MoveEgo(OnLine(bridge.CentreLine(), 725.0)), EgoStatus::kEgoEndOfRoute);
  const double t = bridge.Time();
  EXPECT_EQ(bridge.Step(), EgoStatus::kEgoEndOfRoute);
  EXPECT_NEAR(bridge.Time(), t + c.step_s, 1e-9);
  const auto ids = libsumo::Vehicle::getIDList();
  EXPECT_EQ(std::count(ids.begin(), ids.end(), c.ego_id), 0);  // removed cleanly
}

TEST(BridgeTest, LeavingTheNetworkIsAnEvent) {
  const SumoBridge::Config c = PaperConfig();
  SumoBridge bridge(c);
  bridge.Start(StartPose(c, 5.0));
  // 16 m north of the lane centre (beyond off_route_distance_m = 15 m).
  EXPECT_EQ(bridge.MoveEgo({5.2, -5.25 + 16.0, 0.0}), EgoStatus::kEgoOffNetwork);
  EXPECT_THAT(bridge.LastError(), HasSubstr("from the route centre line"));
  EXPECT_EQ(bridge.Step(), EgoStatus::kEgoOffNetwork);
}

TEST(BridgeTest, TwoBridgesOneAfterAnotherInOneProcess) {
  for (int run = 0; run < 2; ++run) {
    const SumoBridge::Config c = run == 0 ? PaperConfig() : UrbanConfig();
    SumoBridge bridge(c);
    bridge.Start(StartPose(c, 5.0));
    for (int k = 1; k <= 50; ++k) {
      ASSERT_EQ(bridge.MoveEgo(OnLine(bridge.CentreLine(), 5.0 + kV * c.step_s * k)), EgoStatus::kOk);
      ASSERT_EQ(bridge.Step(), EgoStatus::kOk);
    }
    EXPECT_NEAR(bridge.Time(), 51 * c.step_s, 1e-9) << run;  // each run starts from t = 0
  }
}

TEST(BridgeTest, WarmUpFillsTheUrbanGridBeforeTheEgoStarts) {
  SumoBridge::Config c = UrbanConfig();
  c.warmup_s = 120.0;
  const PlanarPose start = StartPose(c, 5.0);
  SumoBridge bridge(c);
  bridge.Start(start);
  // 120 s of warm-up (plus a wait of at most 60 s for a clear start) and the insertion step.
  EXPECT_GE(bridge.Time(), 120.0 + c.step_s - 1e-9);
  EXPECT_LE(bridge.Time(), 180.0 + 2 * c.step_s);
  // One vehicle every 3 s, trips of a few hundred metres at up to 50 km/h with signals: after
  // 2 min dozens are on the grid (the benchmark's mean after 300 s is 47).
  EXPECT_GE(bridge.Vehicles().size(), 20u);
  const OrientedBox ego = FootprintFromPose(start, c.ego_length_m, c.ego_width_m, c.cg_to_front_bumper_m);
  EXPECT_TRUE(bridge.CollidingVehicles(ego).empty());
}

TEST(BridgeTest, SignalPriorityTurnsTheEgosApproachGreen) {
  SumoBridge::Config c = UrbanConfig();
  c.ego_signal_priority = true;  // a scenario option (sumo.signal_priority), off by default
  SumoBridge bridge(c);
  bridge.Start(StartPose(c, 5.0));
  // Junction A1 is close to the start (stop line at s = 41.6): pre-empted at once. After
  // yellow (3 s) + all red (1 s) the links from left1A1 are green and all others red.
  const auto links = libsumo::TrafficLight::getControlledLinks("A1");
  for (int k = 1; k <= 250; ++k) {  // 5 s
    ASSERT_EQ(bridge.MoveEgo(OnLine(bridge.CentreLine(), 5.0 + kV * c.step_s * k)), EgoStatus::kOk);
    ASSERT_EQ(bridge.Step(), EgoStatus::kOk);
  }
  EXPECT_EQ(bridge.SignalPreemptions(), 1);  // B1's stop line (s = 161.6) is 126 m ahead, beyond 60 m
  const std::string state = libsumo::TrafficLight::getRedYellowGreenState("A1");
  ASSERT_EQ(state.size(), links.size());
  int ego_green = 0;
  for (std::size_t k = 0; k < links.size(); ++k) {
    const bool ego = !links[k].empty() && links[k][0].fromLane.rfind("left1A1_", 0) == 0;
    EXPECT_EQ(state[k], ego ? 'G' : 'r') << "link " << k;
    ego_green += ego;
  }
  EXPECT_GE(ego_green, 3);  // right, straight x 2 lanes, left
}

// The optional live view runs SUMO as a separate process through libtraci. Launched with
// the headless "sumo" binary (no display here), the same scenario gives the same traffic as
// libsumo in-process: both are SUMO 1.15 with the same seed and the same calls.
TEST(BridgeTest, LibtraciBackendMatchesLibsumo) {
  std::vector<std::vector<BackgroundVehicle>> runs;
  for (bool traci : {false, true}) {
    SumoBridge::Config c = PaperConfig();
    c.use_traci = traci;
    c.traci_binary = "sumo";
    SumoBridge bridge(c);
    bridge.Start(StartPose(c, 5.0));
    for (int k = 1; k <= 150; ++k) {  // 3 s
      ASSERT_EQ(bridge.MoveEgo(OnLine(bridge.CentreLine(), 5.0 + kV * c.step_s * k)), EgoStatus::kOk)
          << bridge.LastError();
      ASSERT_EQ(bridge.Step(), EgoStatus::kOk) << bridge.LastError();
    }
    EXPECT_NEAR(bridge.Time(), 151 * c.step_s, 1e-9);
    runs.push_back(bridge.Vehicles());
  }
  ASSERT_EQ(runs[0].size(), runs[1].size());
  EXPECT_GE(runs[0].size(), 4u);  // obstacle, oncoming_l0.0, x_J1_LR.0, x_J4_LR.0 (t = 0, 0, 0, 2 s)
  for (std::size_t i = 0; i < runs[0].size(); ++i) {
    EXPECT_EQ(runs[0][i].id, runs[1][i].id);
    // TraCI transmits doubles exactly (8-byte IEEE): identical up to round-off.
    EXPECT_NEAR(runs[0][i].pose.x, runs[1][i].pose.x, 1e-9) << runs[0][i].id;
    EXPECT_NEAR(runs[0][i].pose.y, runs[1][i].pose.y, 1e-9) << runs[0][i].id;
    EXPECT_NEAR(runs[0][i].speed_mps, runs[1][i].speed_mps, 1e-9) << runs[0][i].id;
  }
}

TEST(BridgeTest, BadInputIsAnInputError) {
  SumoBridge::Config c = PaperConfig();
  c.net_file = kDir + "paper_track/missing.net.xml";
  try {
    SumoBridge(c).Start({0, 0, 0});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), c.net_file);
    EXPECT_THAT(e.what(), HasSubstr("does not exist"));
  }
  c = PaperConfig();
  c.route_edges = {"t_start", "t_XX"};
  try {
    SumoBridge(c).Start({5, -5.25, 0});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "paper_track.yaml");
    EXPECT_EQ(e.field(), "route.edges[1]");
  }
  // A demand file SUMO itself rejects (an unknown edge in a route): SUMO's message is kept.
  c = PaperConfig();
  c.demand_files = {kDir + "urban/urban.rou.xml"};
  try {
    SumoBridge(c).Start({5, -5.25, 0});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("SUMO could not load the simulation"));
    EXPECT_THAT(e.what(), HasSubstr("is not known"));
  }
  // After all those failures a good bridge still starts.
  SumoBridge ok(PaperConfig());
  ok.Start({5, -5.25, 0});
  EXPECT_EQ(ok.Status(), EgoStatus::kOk);
}

}  // namespace
}  // namespace teleopsim::sumo

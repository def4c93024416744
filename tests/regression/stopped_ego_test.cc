// Traffic that sees the ego (issue 12, item 3): an ego standing still in a lane, with the
// background traffic arriving behind it, gets a queue behind it and no rear-end collision.
// On the major road of sumo_net/yield: one lane each way, 500 veh/h eastbound (Poisson), so
// the vehicles behind cannot pass and must queue (on the urban grid's two-lane edges they
// change lanes and pass, and A1B1 carries only a few vehicles in 3 min). The ego is moved onto its own pose
// every step (moveToXY, keepRoute 3: exact position, mapped onto its route's lane, docs/networks.md), so
// SUMO's car-following of the vehicles behind has it as their leader.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "src/sumo/bridge.h"
#include "tests/sumo/shipped_nets.h"

namespace teleopsim::sumo {
namespace {

TEST(StoppedEgo, TrafficBehindQueuesAndNeverRunsIntoIt) {
  SumoBridge::Config c = testing::YieldNet({"WC", "CE"});
  c.warmup_s = 60.0;
  // CG at s = 200 on WC (the major road eastbound, 288.8 m to junction C): mid-road, so the
  // vehicles behind it meet it on a straight at 50 km/h.
  const PlanarPose ego =
      PoseAt(LoadRouteCentreLine(c.net_file, c.route_edges, c.route_lane, c.source_file), 200.0);
  SumoBridge bridge(c);
  bridge.Start(ego);
  const OrientedBox box = FootprintFromPose(ego, c.ego_length_m, c.ego_width_m, c.cg_to_front_bumper_m);
  int collisions = 0;
  std::set<std::string> approached;  // vehicles that came within 30 m behind it in its lane
  std::set<std::string> queued;      // ... and stood there
  const double c_yaw = std::cos(ego.yaw), s_yaw = std::sin(ego.yaw);
  for (int k = 0; k < static_cast<int>(180.0 / c.step_s); ++k) {  // 3 min standing
    ASSERT_EQ(bridge.MoveEgo(ego), EgoStatus::kOk);
    ASSERT_EQ(bridge.Step(), EgoStatus::kOk);
    collisions += static_cast<int>(bridge.CollidingVehicles(box).size());
    for (const auto& v : bridge.Vehicles()) {
      const double dx = v.pose.x - box.centre.x(), dy = v.pose.y - box.centre.y();
      const double along = c_yaw * dx + s_yaw * dy, across = -s_yaw * dx + c_yaw * dy;
      if (along < 0 && along > -30.0 && std::abs(across) < 1.0) {
        approached.insert(v.id);
        if (v.speed_mps < 0.1) queued.insert(v.id);
      }
    }
  }
  EXPECT_EQ(collisions, 0);
  // Traffic came up behind it and stood: a queue (measured: see the printed line).
  std::printf("stopped ego: %zu vehicles came up behind it in its lane, %zu of them stood behind it\n",
              approached.size(), queued.size());
  EXPECT_GE(queued.size(), 3u);
}

}  // namespace
}  // namespace teleopsim::sumo

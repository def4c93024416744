// Traffic that sees the ego (issue 12, item 3): an ego standing still in a lane of the urban
// grid, with the background traffic arriving behind it, gets a queue behind it and no
// rear-end collision. The ego is moved onto its own pose every step (moveToXY, keepRoute 3:
// exact position, mapped onto its route's lane, docs/networks.md), so SUMO's car-following of
// the vehicles behind has it as their leader.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "src/sumo/bridge.h"

namespace teleopsim::sumo {
namespace {

const std::string kDir = std::string(TELEOPSIM_SOURCE_DIR) + "/sumo_net/";

TEST(StoppedEgo, TrafficBehindQueuesAndNeverRunsIntoIt) {
  SumoBridge::Config c;
  c.source_file = "urban.yaml";
  c.net_file = kDir + "urban/urban.net.xml";
  c.demand_files = {kDir + "urban/urban.rou.xml"};
  c.route_edges = {"left1A1", "A1B1", "B1C1", "C1C0", "C0B0",    "B0B1",
                   "B1B2",    "B2C2", "C2D2", "D2E2", "E2right2"};
  c.extra_options = {"--no-warnings", "true"};
  c.warmup_s = 120.0;
  // CG at s = 150 on A1B1 lane 0 (the edge runs 78-198 m along the centre line): mid-block,
  // 48 m before B1's stop line, so the vehicles behind it meet it on a straight.
  const PlanarPose ego =
      PoseAt(LoadRouteCentreLine(c.net_file, c.route_edges, c.route_lane, c.source_file), 150.0);
  SumoBridge bridge(c);
  bridge.Start(ego);
  const OrientedBox box = FootprintFromPose(ego, c.ego_length_m, c.ego_width_m, c.cg_to_front_bumper_m);
  int collisions = 0;
  std::set<std::string> queued;  // vehicles that stood within 15 m behind the ego in its lane
  const double c_yaw = std::cos(ego.yaw), s_yaw = std::sin(ego.yaw);
  for (int k = 0; k < static_cast<int>(180.0 / c.step_s); ++k) {  // 3 min standing
    ASSERT_EQ(bridge.MoveEgo(ego), EgoStatus::kOk);
    ASSERT_EQ(bridge.Step(), EgoStatus::kOk);
    collisions += static_cast<int>(bridge.CollidingVehicles(box).size());
    for (const auto& v : bridge.Vehicles()) {
      const double dx = v.pose.x - box.centre.x(), dy = v.pose.y - box.centre.y();
      const double along = c_yaw * dx + s_yaw * dy, across = -s_yaw * dx + c_yaw * dy;
      if (along < 0 && along > -15.0 && std::abs(across) < 1.0 && v.speed_mps < 0.1) queued.insert(v.id);
    }
  }
  EXPECT_EQ(collisions, 0);
  // The test means something only if traffic came: the grid's demand sends several vehicles
  // down A1B1 lane 0 in 3 min (measured: see docs/networks.md).
  EXPECT_GE(queued.size(), 1u);
}

}  // namespace
}  // namespace teleopsim::sumo

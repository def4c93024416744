// What the ego sees of the SUMO street (sumo/perception.h), checked against libsumo's own
// answers on the shipped networks.
#include "src/sumo/perception.h"

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "src/sumo/bridge.h"
#include "tests/sumo/shipped_nets.h"

namespace teleopsim::sumo {
namespace {

using testing::UrbanNet;
using testing::YieldNet;

PlanarPose Start(const SumoBridge::Config& c, double s_cg) {
  return PoseAt(LoadRouteCentreLine(c.net_file, c.route_edges, c.route_lane, c.source_file), s_cg);
}

TEST(Perception, NextSignalAndUsersInRangeMatchSumo) {
  SumoBridge::Config c = UrbanNet();
  c.warmup_s = 120.0;
  const PlanarPose start = Start(c, 5.0);
  SumoBridge bridge(c);
  bridge.Start(start);
  const teleop::StreetView& view = bridge.Street();
  // A1's stop line is the end of left1A1_0 (s = 41.6 on the lane-0 centre line); SUMO
  // measures from the front bumper along the same lane: equal within the 0.1 m its position
  // is rounded to on insertion.
  ASSERT_TRUE(view.signal);
  EXPECT_EQ(view.signal->tls_id, "A1");
  EXPECT_NEAR(view.signal->distance_m, 41.6 - bridge.EgoFrontS(), 0.1);
  const std::string state = libsumo::TrafficLight::getRedYellowGreenState("A1");
  EXPECT_NE(state.find(view.signal->state), std::string::npos);
  // Users: exactly the background vehicles within 80 m of the CG.
  std::set<std::string> expected, seen;
  for (const auto& v : bridge.Vehicles())
    if (std::hypot(v.pose.x - start.x, v.pose.y - start.y) <= c.perception.range_m) expected.insert(v.id);
  for (const auto& u : view.users) seen.insert(u.id);
  EXPECT_EQ(seen, expected);
  EXPECT_GE(bridge.Vehicles().size(), 20u);
  EXPECT_LT(seen.size(), bridge.Vehicles().size());  // only what is near the ego
}

TEST(Perception, MinorLinkListsTheFoesApproachingOnThePriorityRoad) {
  SumoBridge::Config c = YieldNet();
  c.warmup_s = 60.0;
  // Front bumper at 250 m: the stop line of SC (s = 288.8) is 38.8 m ahead, within 80 m.
  const PlanarPose start = Start(c, 250.0 - c.cg_to_front_bumper_m);
  SumoBridge bridge(c);
  bridge.Start(start);
  const teleop::StreetView& view = bridge.Street();
  ASSERT_TRUE(view.yield);
  EXPECT_EQ(view.yield->junction_id, "C");
  EXPECT_NEAR(view.yield->distance_m, 288.8 - bridge.EgoFrontS(), 1e-6);
  // The foes are the vehicles on the major road's approaches within 100 m of C.
  std::set<std::string> expected, seen;
  for (const std::string lane : {"WC_0", "EC_0"}) {
    const double len = libsumo::Lane::getLength(lane);
    for (const std::string& id : libsumo::Lane::getLastStepVehicleIDs(lane))
      if (len - libsumo::Vehicle::getLanePosition(id) <= 100.0) expected.insert(id);
  }
  for (const auto& f : view.yield->foes)
    if (!f.in_junction) seen.insert(f.id);
  EXPECT_EQ(seen, expected);
  const auto perception = bridge.Perception();
  ASSERT_NE(perception, nullptr);
  ASSERT_EQ(perception->Crossings().size(), 1u);
  EXPECT_NEAR(perception->Crossings()[0].stop_s, 288.8, 0.05);
}

TEST(Perception, PriorityLinksAndUnsignalisedRoutesHaveNoYieldAndNoSignal) {
  SumoBridge::Config c = YieldNet({"WC", "CE"});  // the major road: priority through C
  const PlanarPose start = Start(c, 250.0);
  SumoBridge bridge(c);
  bridge.Start(start);
  EXPECT_FALSE(bridge.Street().yield);
  EXPECT_FALSE(bridge.Street().signal);
}

}  // namespace
}  // namespace teleopsim::sumo

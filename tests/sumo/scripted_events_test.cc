// The nets of issue 12 (sumo_net/straight, sumo_net/yield: the ids and priorities
// docs/networks.md states) and the parts of the scripted events (src/sumo/scripted_events.h)
// that need no braking measurement: finding a vehicle id in the demand files, and an event
// whose vehicle is not in SUMO when it is due (a warning, the run goes on). The braking
// itself is measured in tests/regression/scripted_brake_test.cc.
#include "src/sumo/scripted_events.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "src/sumo/bridge.h"
#include "src/sumo/network.h"
#include "src/sumo/session.h"
#include "tests/sumo/shipped_nets.h"

namespace teleopsim::sumo {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kDir = std::string(TELEOPSIM_SOURCE_DIR) + "/sumo_net/";

std::string WriteDemand(const std::string& text) {
  static int n = 0;
  const fs::path p = fs::temp_directory_path() / ("teleopsim_scripted_" + std::to_string(::getpid()) + "_" +
                                                  std::to_string(n++) + ".rou.xml");
  std::ofstream(p) << text;
  return p.string();
}

TEST(DemandDefinesVehicle, VehiclesTripsAndFlowVehicles) {
  const std::string f = WriteDemand(
      "<routes>\n"
      "  <vType id=\"car\"/>\n"
      "  <route id=\"r1\" edges=\"a b\"/>\n"
      "  <vehicle depart=\"0\" id=\"lead\" route=\"r1\"/>\n"  // id not the first attribute
      "  <trip id='t7' from='a' to='b' depart='1'/>\n"
      "  <flow id=\"major_eb\" route=\"r1\" begin=\"0\" end=\"100\" period=\"7.2\"/>\n"
      "  <!-- <vehicle id=\"ghost\" route=\"r1\" depart=\"0\"/> -->\n"
      "</routes>\n");
  EXPECT_TRUE(DemandDefinesVehicle({f}, "lead"));
  EXPECT_TRUE(DemandDefinesVehicle({f}, "t7"));
  EXPECT_TRUE(DemandDefinesVehicle({f}, "major_eb.0"));
  EXPECT_TRUE(DemandDefinesVehicle({f}, "major_eb.12"));
  EXPECT_FALSE(DemandDefinesVehicle({f}, "major_eb"));    // a flow id is no vehicle id
  EXPECT_FALSE(DemandDefinesVehicle({f}, "major_eb.x"));  // FLOW.N needs a number
  EXPECT_FALSE(DemandDefinesVehicle({f}, "ghost"));       // commented out
  EXPECT_FALSE(DemandDefinesVehicle({f}, "r1"));          // a route, not a vehicle
  EXPECT_FALSE(DemandDefinesVehicle({f}, "car"));         // a vType
  EXPECT_FALSE(DemandDefinesVehicle({f}, "lea"));         // whole ids only
  EXPECT_FALSE(DemandDefinesVehicle({}, "lead"));
  EXPECT_FALSE(DemandDefinesVehicle({"/nonexistent.rou.xml"}, "lead"));
  // The shipped demand of the two scenarios.
  EXPECT_TRUE(DemandDefinesVehicle({kDir + "straight/straight.rou.xml"}, "lead"));
  EXPECT_TRUE(DemandDefinesVehicle({kDir + "yield/yield.rou.xml"}, "major_eb.8"));
  EXPECT_TRUE(DemandDefinesVehicle({kDir + "yield/yield.rou.xml"}, "major_wb.0"));
}

// Route lengths and the yield junction's priorities, as docs/networks.md states them.
TEST(ScenarioNets, StraightRoadIsOneThousandMetres) {
  const RouteCentreLine l = LoadRouteCentreLine(kDir + "straight/straight.net.xml", {"s_east"}, 0, "t");
  EXPECT_NEAR(l.Length(), 1000.0, 1e-6);
  EXPECT_NEAR(l.points.front().y(), -1.6, 1e-9);  // lane centre 1.6 m right of the divider
}

TEST(ScenarioNets, YieldEgoLinkHasNoPriorityMajorRoadHas) {
  const RouteCentreLine l = LoadRouteCentreLine(kDir + "yield/yield.net.xml", {"SC", "CN"}, 0, "t");
  EXPECT_NEAR(l.Length(), 600.0, 1e-6);  // 288.8 (SC) + 22.4 (junction) + 288.8 (CN)
  ASSERT_EQ(l.pieces.size(), 3u);
  EXPECT_NEAR(l.pieces[1].s0, 288.8, 1e-6);  // the stop line
  EXPECT_NEAR(l.pieces[1].s1, 311.2, 1e-6);

  SumoSession session(kDir + "yield/yield.net.xml", {}, {"--no-warnings", "true"});
  Backend& api = session.Api();
  // For every incoming lane: to-lane -> (hasPrio, state).
  auto links = [&](const std::string& lane) {
    std::map<std::string, std::pair<bool, std::string>> out;
    for (const auto& c : api.LaneLinks(lane)) out[c.approachedLane] = {c.hasPrio, c.state};
    return out;
  };
  const auto sc = links("SC_0");  // the ego's approach (minor road)
  ASSERT_TRUE(sc.count("CN_0"));
  EXPECT_FALSE(sc.at("CN_0").first);  // straight across: yields
  EXPECT_EQ(sc.at("CN_0").second, "m");
  ASSERT_TRUE(sc.count("CW_0"));
  EXPECT_FALSE(sc.at("CW_0").first);  // left turn: yields too
  for (const char* major_lane : {"WC_0", "EC_0"}) {
    const std::string major = major_lane;
    const auto m = links(major);
    const std::string straight = major == "WC_0" ? "CE_0" : "CW_0";
    ASSERT_TRUE(m.count(straight)) << major;
    EXPECT_TRUE(m.at(straight).first) << major;  // major straight: right of way
    EXPECT_EQ(m.at(straight).second, "M") << major;
  }
}

// A vehicle that is not in SUMO when its event is due (oncoming.50 departs at 50 x 18 s =
// 900 s) is skipped with one warning naming the scenario field; the bridge goes on, and the
// lead's later brake is still applied.
TEST(ScriptedEvents, AbsentVehicleWarnsOnceAndTheRunGoesOn) {
  SumoBridge::Config c = testing::StraightNet();
  c.source_file = "lead_brake.yaml";  // the scenario that drives this net, named in the warning
  ScriptedEvent absent;
  absent.vehicle = "oncoming.50";
  absent.at_s = 0.5;
  absent.decel_mps2 = 3;
  ScriptedEvent lead;
  lead.vehicle = "lead";
  lead.at_s = 1.0;
  lead.decel_mps2 = 5;
  lead.to_speed_mps = 0;
  c.scripted_events = {absent, lead};
  const PlanarPose ego = PoseAt(LoadRouteCentreLine(c.net_file, c.route_edges, 0, c.source_file), 5.0);
  SumoBridge bridge(c);
  bridge.Start(ego);
  ::testing::internal::CaptureStderr();
  for (int k = 0; k < 150; ++k) {  // 3 s
    ASSERT_EQ(bridge.MoveEgo(ego), EgoStatus::kOk);
    ASSERT_EQ(bridge.Step(), EgoStatus::kOk);
  }
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_THAT(err,
              HasSubstr("teleopsim: warning: lead_brake.yaml: sumo.scripted_events[0]: brake at t = 0.500 s "
                        "skipped: vehicle 'oncoming.50' is not in the SUMO network"));
  EXPECT_EQ(err.find("warning", err.find("warning") + 1), std::string::npos) << err;  // once
  // The lead braked at 5 m/s^2 from 8.333 m/s at t = 1 s: stopped after 1.67 s, by t = 3 s.
  bool seen = false;
  for (const auto& v : bridge.Vehicles())
    if (v.id == "lead") {
      seen = true;
      EXPECT_EQ(v.speed_mps, 0.0);
    }
  EXPECT_TRUE(seen);
}

}  // namespace
}  // namespace teleopsim::sumo

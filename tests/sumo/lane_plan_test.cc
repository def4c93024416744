// Lanes by vehicle class (sumo::PlanLanes, LaneChoice::kClass) on the shipped urban grid and on
// an OpenStreetMap import no one here wrote: SUMO's DRT game network (a Berlin district, lane 0
// a sidewalk on most edges).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "common/errors.h"
#include "src/sumo/network.h"
#include "src/sumo/session.h"

namespace teleopsim::sumo {
namespace {

using ::testing::HasSubstr;

const std::string kUrbanNet = std::string(TELEOPSIM_SOURCE_DIR) + "/sumo_net/urban/urban.net.xml";
std::string DrtNet() {
  const char* home = std::getenv("SUMO_HOME");
  return std::string(home && *home ? home : "/usr/share/sumo") + "/tools/game/DRT/osm.net.xml";
}
// The route SUMO's router drives from 38507369#0 to 143308521#2 (teleopsim scenario init).
const std::vector<std::string> kDrtRoute = {
    "38507369#0",   "38507369#3",   "147859763#7",  "147859763#8",  "147859763#9", "172014854#0",
    "172014854#1",  "172014854#2",  "-190083608#0", "-320741893",   "320741895#0", "-190083618#2",
    "-24214694#5",  "-24214694#4",  "-24214694#3",  "143308590#0",  "143308532#0", "143308532#2",
    "-143308562#4", "-143308562#2", "-143308562#1", "-143308562#0", "143308521#2"};

InputError Catch(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", "", "");
}

TEST(LanePlan, ClassOnTheUrbanGridIsLaneZeroEverywhereAndTheSameLine) {
  // netgenerate's grid has no sidewalks: the rightmost lane allowing cars is lane 0, so the
  // class-based plan must reproduce `lane: 0` point for point.
  const std::vector<std::string> route = {"left1A1", "A1B1", "B1C1", "C1C0", "C0B0", "B0B1"};
  const RouteCentreLine by_class =
      LoadRouteCentreLine(kUrbanNet, route, LaneChoice::Class("passenger"), "u.yaml");
  const RouteCentreLine by_index = LoadRouteCentreLine(kUrbanNet, route, 0, "u.yaml");
  EXPECT_EQ(by_class.lanes.entry, std::vector<int>(route.size(), 0));
  EXPECT_EQ(by_class.lanes.LaneChanges(), 0);
  ASSERT_EQ(by_class.points.size(), by_index.points.size());
  for (std::size_t k = 0; k < by_class.points.size(); ++k) EXPECT_EQ(by_class.points[k], by_index.points[k]);
}

TEST(LanePlan, NoChangeWhenALaneSequenceConnects) {
  // Lane 0 goes straight and right, lane 1 straight and left (docs/networks.md). For the left
  // turn at B1 the plan drives lane 1 from the start: a connected sequence needs no change.
  const std::vector<std::string> route = {"left1A1", "A1B1", "B1B2"};
  const RouteCentreLine l = LoadRouteCentreLine(kUrbanNet, route, LaneChoice::Class("passenger"), "u.yaml");
  EXPECT_EQ(l.lanes.entry, (std::vector<int>{1, 1, 1}));
  EXPECT_EQ(l.lanes.LaneChanges(), 0);
}

TEST(LanePlan, ARightThenALeftTurnChangesLanesAlongTheEdgeBetween) {
  // The right turn at B1 (A1B1 -> B1B0) arrives on lane 0 only; the left turn at B0 (B1B0 ->
  // B0C0) leaves from lane 1 only: the plan changes lanes along B1B0, once.
  const std::vector<std::string> route = {"A1B1", "B1B0", "B0C0"};
  const RouteCentreLine l = LoadRouteCentreLine(kUrbanNet, route, LaneChoice::Class("passenger"), "u.yaml");
  EXPECT_EQ(l.lanes.entry, (std::vector<int>{0, 0, 1}));
  EXPECT_EQ(l.lanes.exit, (std::vector<int>{0, 1, 1}));
  EXPECT_EQ(l.lanes.LaneChanges(), 1);
  // Two pieces on B1B0: lane 0 up to the middle of the change, then lane 1.
  const auto piece = [&](const std::string& id) {
    return std::find_if(l.pieces.begin(), l.pieces.end(),
                        [&](const RoutePiece& p) { return p.lane_id == id; });
  };
  ASSERT_NE(piece("B1B0_0"), l.pieces.end());
  ASSERT_NE(piece("B1B0_1"), l.pieces.end());
  EXPECT_DOUBLE_EQ(piece("B1B0_0")->s1, piece("B1B0_1")->s0);
  // Continuous: the blend is sampled every 0.5 m (a lane shape here is one straight segment).
  for (std::size_t k = 1; k < l.points.size(); ++k) {
    if (l.s[k - 1] >= piece("B1B0_0")->s0 && l.s[k] <= piece("B1B0_1")->s1) {
      EXPECT_LT((l.points[k] - l.points[k - 1]).norm(), 0.6);
    }
  }
  // Mid-change the line is half-way between the lane centres: 1.6 m from lane 0's (3.2 m lanes).
  const PlanarPose mid = PoseAt(l, piece("B1B0_0")->s1);
  const RouteCentreLine lane0 = LoadRouteCentreLine(kUrbanNet, {"B1B0"}, 0, "u.yaml");
  const CentreLineProjection pr = ProjectOnCentreLine(lane0, {mid.x, mid.y}, 0.0, lane0.Length());
  EXPECT_NEAR(pr.distance, 1.6, 0.05);  // cosine blend at w = 0.5, lanes parallel
  // The change is spread over 30 m (kLaneChangeLengthM per lane), centred on the edge.
  const double len = piece("B1B0_1")->s1 - piece("B1B0_0")->s0;
  EXPECT_NEAR(piece("B1B0_0")->s1 - piece("B1B0_0")->s0, 0.5 * len, 0.5);
}

TEST(LanePlan, OnAnOsmDistrictTheCarLaneIsNotTheSidewalk) {
  const std::string net = DrtNet();
  SumoSession session(net, {}, {"--no-warnings", "true"});
  Backend& api = session.Api();
  // Lane 0 of the first edge is a sidewalk in this import (measured: allows only pedestrian).
  EXPECT_FALSE(LaneAllows(api, "38507369#0_0", "passenger"));
  const RouteCentreLine l = ReadRouteCentreLine(api, kDrtRoute, LaneChoice::Class("passenger"), "drt.yaml");
  for (std::size_t i = 0; i < kDrtRoute.size(); ++i) {
    EXPECT_TRUE(LaneAllows(api, kDrtRoute[i] + "_" + std::to_string(l.lanes.entry[i]), "passenger")) << i;
    EXPECT_TRUE(LaneAllows(api, kDrtRoute[i] + "_" + std::to_string(l.lanes.exit[i]), "passenger")) << i;
  }
  // Measured: one lane change (2 -> 1 along 143308532#0); lane 1 on the other 22 edges.
  EXPECT_EQ(l.lanes.LaneChanges(), 1);
  EXPECT_EQ(l.lanes.entry[16], 2);
  EXPECT_EQ(l.lanes.exit[16], 1);
  // `lane: 1` on this route fails where lane 1 is not a car lane or does not connect, with a
  // pointer to `lane: passenger`; `lane: 0` fails on the sidewalk at once.
  const InputError e0 = Catch([&] { (void)ReadRouteCentreLine(api, kDrtRoute, 0, "drt.yaml"); });
  EXPECT_EQ(e0.field(), "route.lane");
  EXPECT_THAT(e0.what(), HasSubstr("closed to passenger cars (it allows pedestrian)"));
  EXPECT_THAT(e0.what(), HasSubstr("lane: passenger"));
}

TEST(LanePlan, PerEdgeListsAreCheckedAgainstTheRoute) {
  SumoSession session(kUrbanNet, {}, {"--no-warnings", "true"});
  Backend& api = session.Api();
  const InputError e = Catch([&] {
    (void)PlanLanes(api, {"left1A1", "A1B1"}, LaneChoice::PerEdge({0}), "u.yaml");
  });
  EXPECT_EQ(e.field(), "route.lane");
  EXPECT_THAT(e.what(), HasSubstr("1 lane indices for 2 route edges"));
  const LanePlan ok = PlanLanes(api, {"left1A1", "A1B1"}, LaneChoice::PerEdge({1, 1}), "u.yaml");
  EXPECT_EQ(ok.entry, (std::vector<int>{1, 1}));
  EXPECT_EQ(ok.LaneChanges(), 0);
}

}  // namespace
}  // namespace teleopsim::sumo

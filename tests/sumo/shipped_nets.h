#pragma once
// SumoBridge configurations for the networks in sumo_net/ with the routes their scenarios
// drive, shared by the SUMO tests (tests/sumo/, tests/regression/). SUMO's warnings off.
#include <string>
#include <vector>

#include "src/sumo/bridge.h"

namespace teleopsim::sumo::testing {

inline SumoBridge::Config ShippedNet(const std::string& net, std::vector<std::string> route) {
  const std::string dir = std::string(TELEOPSIM_SOURCE_DIR) + "/sumo_net/" + net + "/";
  SumoBridge::Config c;
  c.source_file = net + ".yaml";
  c.net_file = dir + net + ".net.xml";
  c.demand_files = {dir + net + ".rou.xml"};
  c.route_edges = std::move(route);
  c.extra_options = {"--no-warnings", "true"};
  return c;
}

inline SumoBridge::Config PaperTrackNet() {
  return ShippedNet("paper_track", {"t_start", "t_AB", "t_C", "t_DE", "t_F"});
}
inline SumoBridge::Config UrbanNet() {
  return ShippedNet("urban", {"left1A1", "A1B1", "B1C1", "C1C0", "C0B0", "B0B1", "B1B2", "B2C2", "C2D2",
                              "D2E2", "E2right2"});
}
// The minor road across the priority road (scenarios/yield.yaml); {"WC", "CE"} is the major road.
inline SumoBridge::Config YieldNet(std::vector<std::string> route = {"SC", "CN"}) {
  return ShippedNet("yield", std::move(route));
}
inline SumoBridge::Config StraightNet() { return ShippedNet("straight", {"s_east"}); }

}  // namespace teleopsim::sumo::testing

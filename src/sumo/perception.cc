#include "src/sumo/perception.h"

#include <algorithm>
#include <cmath>

#include "src/sumo/backend.h"

namespace teleopsim::sumo {
namespace {

// ":J2_11_0" (internal lane) -> "J2": the junction of an internal edge ":<junction>_<k>".
std::string JunctionOfInternalLane(const std::string& lane) {
  std::string s = lane.substr(lane[0] == ':' ? 1 : 0);
  for (int k = 0; k < 2; ++k) {
    const auto u = s.rfind('_');
    if (u == std::string::npos) break;
    s = s.substr(0, u);
  }
  return s;
}

}  // namespace

StreetPerception::StreetPerception(Config config, Backend& api, const RouteCentreLine& line,
                                   std::string ego_id)
    : config_(config), api_(api), ego_id_(std::move(ego_id)) {
  const auto& pieces = line.pieces;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (pieces[i].internal) continue;
    std::size_t j = i + 1;
    while (j < pieces.size() && pieces[j].internal) ++j;
    if (j >= pieces.size() || j == i + 1) continue;  // no junction between (or none after)
    Crossing c;
    c.from_lane = pieces[i].lane_id;
    c.via_lane = pieces[i + 1].lane_id;
    c.to_lane = pieces[j].lane_id;
    c.junction_id = JunctionOfInternalLane(c.via_lane);
    c.stop_s = pieces[i].s1;
    crossings_.push_back(std::move(c));
  }
}

teleop::StreetView StreetPerception::Perceive(const PlanarPose& ego, double ego_front_s,
                                              const std::vector<BackgroundVehicle>& vehicles) {
  teleop::StreetView view;
  const double r2 = config_.range_m * config_.range_m;
  for (const auto& v : vehicles) {
    const double dx = v.pose.x - ego.x, dy = v.pose.y - ego.y;
    if (dx * dx + dy * dy > r2) continue;
    view.users.push_back({v.id, teleop::RoadUserKind::kVehicle, v.pose.x, v.pose.y, v.pose.yaw, v.speed_mps,
                          v.length_m, v.width_m});
  }
  for (const std::string& id : api_.PersonIDs()) {
    const auto [px, py] = api_.PersonPosition(id);
    const double dx = px - ego.x, dy = py - ego.y;
    if (dx * dx + dy * dy > r2) continue;
    auto it = person_sizes_.find(id);
    if (it == person_sizes_.end())
      it = person_sizes_.emplace(id, std::make_pair(api_.PersonLength(id), api_.PersonWidth(id))).first;
    // SUMO's person position is its front; its angle navigational (0 north, clockwise).
    const double yaw = (90.0 - api_.PersonAngle(id)) * M_PI / 180.0;
    const double half = 0.5 * it->second.first;
    view.users.push_back({id, teleop::RoadUserKind::kPedestrian, px - half * std::cos(yaw),
                          py - half * std::sin(yaw), yaw, api_.PersonSpeed(id), it->second.first,
                          it->second.second});
  }
  for (const auto& tls : api_.VehicleNextTLS(ego_id_)) {
    if (tls.dist > config_.range_m) break;
    view.signal = teleop::SignalAhead{tls.id, tls.state, tls.dist};
    break;
  }
  for (const Crossing& c : crossings_) {
    const double d = c.stop_s - ego_front_s;
    if (d < -0.5) continue;  // front bumper past the stop line: in the junction, committed
    if (d > config_.range_m) break;
    bool prio = true;
    char state = 'M';
    for (const auto& link : api_.LaneLinks(c.from_lane)) {
      if (link.approachedLane != c.to_lane) continue;
      prio = link.hasPrio;
      state = link.state.empty() ? 'M' : link.state[0];
      break;
    }
    // Red and amber are the signal's business (view.signal); a priority link yields to no one.
    if (prio || state == 'r' || state == 'u' || state == 'y' || state == 'Y') break;
    teleop::YieldAhead y;
    y.junction_id = c.junction_id;
    y.distance_m = d;
    const std::string key = c.from_lane + "\n" + c.to_lane;
    auto foes = foe_lanes_.find(key);
    if (foes == foe_lanes_.end()) foes = foe_lanes_.emplace(key, api_.LaneFoes(c.from_lane, c.to_lane)).first;
    for (const std::string& lane : foes->second) {
      // A foe lane whose every link is red (or red-amber) is held by its signal: the
      // vehicles queued on it do not enter (those already inside are the internal foes).
      const auto links = api_.LaneLinks(lane);
      const bool held = !links.empty() && std::all_of(links.begin(), links.end(), [](const auto& l) {
        return !l.state.empty() && (l.state[0] == 'r' || l.state[0] == 'u');
      });
      if (held) continue;
      const double len = api_.LaneLength(lane);
      for (const std::string& id : api_.LaneVehicleIDs(lane)) {
        if (id == ego_id_) continue;
        const double dist = len - api_.VehicleLanePosition(id);
        if (dist > config_.foe_range_m) continue;
        y.foes.push_back({id, dist, api_.VehicleSpeed(id), false});
      }
    }
    auto internal = internal_foes_.find(c.via_lane);
    if (internal == internal_foes_.end())
      internal = internal_foes_.emplace(c.via_lane, api_.LaneInternalFoes(c.via_lane)).first;
    for (const std::string& lane : internal->second)
      for (const std::string& id : api_.LaneVehicleIDs(lane))
        if (id != ego_id_) y.foes.push_back({id, 0.0, api_.VehicleSpeed(id), true});
    view.yield = std::move(y);
    break;
  }
  return view;
}

}  // namespace teleopsim::sumo

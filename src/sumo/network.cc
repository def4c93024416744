#include "src/sumo/network.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "common/errors.h"
#include "src/sumo/backend.h"
#include "src/sumo/session.h"

namespace teleopsim::sumo {
namespace {

std::vector<Eigen::Vector2d> ToPoints(const std::vector<std::pair<double, double>>& v) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(v.size());
  for (const auto& [x, y] : v) out.emplace_back(x, y);
  return out;
}

int LaneIndexOf(const std::string& lane_id) {
  const std::size_t u = lane_id.rfind('_');
  return u == std::string::npos ? 0 : std::stoi(lane_id.substr(u + 1));
}

std::string EdgeOfLane(const std::string& lane_id) { return lane_id.substr(0, lane_id.rfind('_')); }

// Appends shape to the polyline, skipping points that duplicate the last one.
void Append(RouteCentreLine& line, const std::vector<Eigen::Vector2d>& shape) {
  constexpr double kDuplicate = 1e-6;  // [m] SUMO writes 2 decimals; anything closer is the same point
  for (const auto& p : shape) {
    if (!line.points.empty()) {
      const double d = (p - line.points.back()).norm();
      if (d < kDuplicate) continue;
      line.s.push_back(line.s.back() + d);
    } else {
      line.s.push_back(0.0);
    }
    line.points.push_back(p);
  }
}

void AddPiece(Backend& api, RouteCentreLine& line, const std::string& lane_id, int route_index,
              bool internal) {
  const double s0 = line.s.empty() ? 0.0 : line.s.back();
  Append(line, ToPoints(api.LaneShape(lane_id)));
  line.pieces.push_back({lane_id, route_index, internal, s0, line.s.back()});
}

}  // namespace

NetworkGeometry ReadNetworkGeometry() { return ReadNetworkGeometry(SumoSession::Current().Api()); }

NetworkGeometry ReadNetworkGeometry(Backend& api) {
  NetworkGeometry g;
  for (const std::string& id : api.LaneIDs()) {
    LaneInfo l;
    l.id = id;
    l.edge_id = api.LaneEdge(id);
    l.index = LaneIndexOf(id);
    l.shape = ToPoints(api.LaneShape(id));
    l.width_m = api.LaneWidth(id);
    l.internal = !l.edge_id.empty() && l.edge_id[0] == ':';
    g.lanes.push_back(std::move(l));
  }
  std::sort(g.lanes.begin(), g.lanes.end(), [](const LaneInfo& a, const LaneInfo& b) {
    return a.edge_id != b.edge_id ? a.edge_id < b.edge_id : a.index < b.index;
  });
  for (const std::string& id : api.JunctionIDs()) {
    if (!id.empty() && id[0] == ':') continue;  // internal junctions (waiting positions) have no outline
    g.junctions.push_back({id, ToPoints(api.JunctionShape(id))});
  }
  return g;
}

RouteCentreLine ReadRouteCentreLine(const std::vector<std::string>& edges, int lane,
                                    const std::string& error_file) {
  return ReadRouteCentreLine(SumoSession::Current().Api(), edges, lane, error_file);
}

RouteCentreLine ReadRouteCentreLine(Backend& api, const std::vector<std::string>& edges, int lane,
                                    const std::string& error_file) {
  if (edges.empty()) throw InputError(error_file, "route.edges", "the route has no edges");
  const std::vector<std::string> all = api.EdgeIDs();
  const std::set<std::string> known(all.begin(), all.end());
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const std::string field = "route.edges[" + std::to_string(i) + "]";
    if (!edges[i].empty() && edges[i][0] == ':') {
      throw InputError(error_file, field,
                       "'" + edges[i] + "' is a junction-internal edge; list normal edges only");
    }
    if (!known.count(edges[i]))
      throw InputError(error_file, field, "edge '" + edges[i] + "' is not in the network");
    const int n = api.EdgeLaneNumber(edges[i]);
    if (lane < 0 || lane >= n) {
      throw InputError(error_file, "route.lane",
                       "lane index " + std::to_string(lane) + " does not exist on edge '" + edges[i] + "' (" +
                           std::to_string(n) + " lane" + (n == 1 ? "" : "s") + ")");
    }
  }
  RouteCentreLine line;
  line.edges = edges;
  line.lane = lane;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const std::string lane_id = edges[i] + "_" + std::to_string(lane);
    AddPiece(api, line, lane_id, static_cast<int>(i), false);
    if (i + 1 == edges.size()) break;
    const std::string& next = edges[i + 1];
    std::string via;
    bool found = false;
    for (const auto& c : api.LaneLinks(lane_id)) {
      if (EdgeOfLane(c.approachedLane) == next && LaneIndexOf(c.approachedLane) == lane) {
        via = c.approachedInternal;
        found = true;
        break;
      }
    }
    if (!found) {
      std::set<int> from_lanes;
      const int n = api.EdgeLaneNumber(edges[i]);
      for (int k = 0; k < n; ++k) {
        for (const auto& c : api.LaneLinks(edges[i] + "_" + std::to_string(k))) {
          if (EdgeOfLane(c.approachedLane) == next) from_lanes.insert(k);
        }
      }
      std::ostringstream msg;
      msg << "edge '" << next << "' does not follow edge '" << edges[i] << "' from lane " << lane
          << " onto lane " << lane;
      if (from_lanes.empty()) {
        msg << " (no connection from '" << edges[i] << "' to '" << next << "' at all)";
      } else {
        msg << " (connected only from lane(s)";
        for (int k : from_lanes) msg << " " << k;
        msg << "; choose route.lane accordingly or another route)";
      }
      throw InputError(error_file, "route.edges[" + std::to_string(i + 1) + "]", msg.str());
    }
    // Follow chained internal lanes (a junction with internal waiting positions splits a via
    // lane in two) until the next normal lane.
    int guard = 0;
    while (!via.empty()) {
      TELEOPSIM_CHECK(++guard < 16, "internal lane chain does not end");
      AddPiece(api, line, via, static_cast<int>(i), true);
      std::string next_via;
      for (const auto& c : api.LaneLinks(via)) {
        if (!c.approachedLane.empty() && c.approachedLane[0] == ':') {
          next_via = c.approachedLane;
          break;
        }
        if (!c.approachedInternal.empty()) {
          next_via = c.approachedInternal;
          break;
        }
      }
      via = next_via;
    }
  }
  return line;
}

NetworkGeometry LoadNetworkGeometry(const std::string& net_file) {
  SumoSession session(net_file, {}, {});
  return ReadNetworkGeometry();
}

RouteCentreLine LoadRouteCentreLine(const std::string& net_file, const std::vector<std::string>& edges,
                                    int lane, const std::string& error_file) {
  SumoSession session(net_file, {}, {});
  return ReadRouteCentreLine(edges, lane, error_file);
}

PlanarPose PoseAt(const RouteCentreLine& line, double s) {
  const std::size_t n = line.points.size();
  TELEOPSIM_CHECK(n >= 2, "PoseAt on a centre line with fewer than two points");
  s = std::clamp(s, 0.0, line.Length());
  std::size_t i =
      static_cast<std::size_t>(std::upper_bound(line.s.begin(), line.s.end(), s) - line.s.begin());
  i = std::clamp<std::size_t>(i, 1, n - 1) - 1;  // segment [i, i + 1] with s[i] <= s < s[i + 1]
  const Eigen::Vector2d d = line.points[i + 1] - line.points[i];
  const double t = (s - line.s[i]) / (line.s[i + 1] - line.s[i]);
  const Eigen::Vector2d p = line.points[i] + t * d;
  return {p.x(), p.y(), std::atan2(d.y(), d.x())};
}

CentreLineProjection ProjectOnCentreLine(const RouteCentreLine& line, const Eigen::Vector2d& p, double s_min,
                                         double s_max) {
  CentreLineProjection best;
  best.distance = std::numeric_limits<double>::infinity();
  const std::size_t n = line.points.size();
  if (n == 0) return best;
  if (n == 1) return {0.0, (p - line.points[0]).norm(), line.pieces.empty() ? -1 : 0};
  // First segment that can reach s_min.
  std::size_t i0 =
      static_cast<std::size_t>(std::upper_bound(line.s.begin(), line.s.end(), s_min) - line.s.begin());
  i0 = i0 == 0 ? 0 : i0 - 1;
  for (std::size_t i = i0; i + 1 < n && line.s[i] <= s_max; ++i) {
    const Eigen::Vector2d a = line.points[i], ab = line.points[i + 1] - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (a + t * ab - p).norm();
    if (d < best.distance) {
      best.distance = d;
      best.s = line.s[i] + t * (line.s[i + 1] - line.s[i]);
    }
  }
  for (std::size_t k = 0; k < line.pieces.size(); ++k) {
    if (best.s >= line.pieces[k].s0 && best.s <= line.pieces[k].s1) {
      best.piece = static_cast<int>(k);
      if (best.s < line.pieces[k].s1) break;  // on a boundary prefer the later piece
    }
  }
  return best;
}

}  // namespace teleopsim::sumo

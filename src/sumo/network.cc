#include "src/sumo/network.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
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

int LanePlan::LaneChanges() const {
  int n = 0;
  for (std::size_t i = 0; i < entry.size(); ++i) n += std::abs(exit[i] - entry[i]);
  return n;
}

bool LaneAllows(Backend& api, const std::string& lane_id, const std::string& vclass) {
  const std::vector<std::string> allowed = api.LaneAllowed(lane_id);
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), vclass) == allowed.end()) return false;
  const std::vector<std::string> disallowed = api.LaneDisallowed(lane_id);
  return std::find(disallowed.begin(), disallowed.end(), vclass) == disallowed.end();
}

namespace {

std::string LaneId(const std::string& edge, int k) { return edge + "_" + std::to_string(k); }

// The connection from lane `from` onto lane (next, to): its first internal lane ("" if the
// junction has none), or nullopt if the lanes are not connected.
std::optional<std::string> Via(Backend& api, const std::string& from, const std::string& next, int to) {
  for (const auto& c : api.LaneLinks(from))
    if (EdgeOfLane(c.approachedLane) == next && LaneIndexOf(c.approachedLane) == to)
      return c.approachedInternal;
  return std::nullopt;
}

void CheckKnownEdges(Backend& api, const std::vector<std::string>& edges, const std::string& error_file) {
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
  }
}

// Fixed lanes (kIndex, kPerEdge): every lane exists, consecutive lanes connect.
LanePlan FixedPlan(Backend& api, const std::vector<std::string>& edges, const std::vector<int>& lanes,
                   const std::string& error_file) {
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const int n = api.EdgeLaneNumber(edges[i]);
    if (lanes[i] < 0 || lanes[i] >= n) {
      throw InputError(error_file, "route.lane",
                       "lane index " + std::to_string(lanes[i]) + " does not exist on edge '" + edges[i] +
                           "' (" + std::to_string(n) + " lane" + (n == 1 ? "" : "s") + ")");
    }
  }
  // Never a lane closed to the ego (a sidewalk, a bike or bus lane): SUMO would not map the
  // ego onto it. The ego is a passenger car (its vType copies DEFAULT_VEHTYPE).
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const std::string id = LaneId(edges[i], lanes[i]);
    if (LaneAllows(api, id, "passenger")) continue;
    std::string allowed;
    for (const auto& c : api.LaneAllowed(id)) allowed += (allowed.empty() ? "" : ", ") + c;
    throw InputError(error_file, "route.lane",
                     "lane " + std::to_string(lanes[i]) + " of edge '" + edges[i] +
                         "' is closed to passenger cars" +
                         (allowed.empty() ? std::string() : " (it allows " + allowed + ")") +
                         "; `lane: passenger` takes the rightmost lane that allows them on every edge");
  }
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    const std::string& next = edges[i + 1];
    if (Via(api, LaneId(edges[i], lanes[i]), next, lanes[i + 1])) continue;
    std::set<int> from_lanes;
    const int n = api.EdgeLaneNumber(edges[i]);
    for (int k = 0; k < n; ++k)
      for (const auto& c : api.LaneLinks(LaneId(edges[i], k)))
        if (EdgeOfLane(c.approachedLane) == next) from_lanes.insert(k);
    std::ostringstream msg;
    msg << "edge '" << next << "' does not follow edge '" << edges[i] << "' from lane " << lanes[i]
        << " onto lane " << lanes[i + 1];
    if (from_lanes.empty()) {
      msg << " (no connection from '" << edges[i] << "' to '" << next << "' at all)";
    } else {
      msg << " (connected only from lane(s)";
      for (int k : from_lanes) msg << " " << k;
      msg << "; choose route.lane accordingly, `lane: passenger` to let teleopsim choose, or another route)";
    }
    throw InputError(error_file, "route.edges[" + std::to_string(i + 1) + "]", msg.str());
  }
  return {lanes, lanes};
}

// kClass: dynamic programming over the entry lane of each edge. Cost, lexicographic: lanes
// crossed in lane changes, then the sum of the lane indices (rightmost first). A change along
// edge i crosses only lanes that allow the class and needs kMinLaneChangeEdgeM per lane.
LanePlan ClassPlan(Backend& api, const std::vector<std::string>& edges, const std::string& vclass,
                   const std::string& error_file) {
  const std::size_t n = edges.size();
  std::vector<std::vector<bool>> ok(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int lanes = api.EdgeLaneNumber(edges[i]);
    bool any = false;
    for (int k = 0; k < lanes; ++k) {
      ok[i].push_back(LaneAllows(api, LaneId(edges[i], k), vclass));
      any |= ok[i].back();
    }
    if (!any)
      throw InputError(error_file, "route.edges[" + std::to_string(i) + "]",
                       "edge '" + edges[i] + "' has no lane that allows vehicle class '" + vclass + "'");
  }
  constexpr long kChange = 100000;  // one lane crossed outweighs any sum of indices
  constexpr long kNone = -1;
  struct Cell {
    long cost = kNone;
    int prev_entry = -1, prev_exit = -1;
  };
  std::vector<std::vector<Cell>> best(n);  // best[i][k]: cheapest way to enter edge i on lane k
  for (std::size_t i = 0; i < n; ++i) best[i].resize(ok[i].size());
  for (std::size_t k = 0; k < ok[0].size(); ++k)
    if (ok[0][k]) best[0][k].cost = static_cast<long>(k);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double length = api.LaneLength(LaneId(edges[i], 0));
    const int lanes = static_cast<int>(ok[i].size());
    for (int e = 0; e < lanes; ++e) {
      if (best[i][e].cost == kNone) continue;
      for (int x = 0; x < lanes; ++x) {
        const int lo = std::min(e, x), hi = std::max(e, x);
        bool path = true;
        for (int k = lo; k <= hi; ++k) path = path && ok[i][k];
        if (!path || (hi > lo && length < kMinLaneChangeEdgeM * (hi - lo))) continue;
        for (const auto& c : api.LaneLinks(LaneId(edges[i], x))) {
          if (EdgeOfLane(c.approachedLane) != edges[i + 1]) continue;
          const int b = LaneIndexOf(c.approachedLane);
          if (b < 0 || b >= static_cast<int>(ok[i + 1].size()) || !ok[i + 1][b]) continue;
          const long cost = best[i][e].cost + kChange * (hi - lo) + x + b;
          Cell& cell = best[i + 1][b];
          if (cell.cost == kNone || cost < cell.cost) cell = {cost, e, x};
        }
      }
    }
    if (std::none_of(best[i + 1].begin(), best[i + 1].end(), [](const Cell& c) { return c.cost != kNone; })) {
      throw InputError(error_file, "route.edges[" + std::to_string(i + 1) + "]",
                       "no lane of edge '" + edges[i] + "' that allows '" + vclass +
                           "' connects to a lane of edge '" + edges[i + 1] + "' that allows it");
    }
  }
  LanePlan plan;
  plan.entry.resize(n);
  plan.exit.resize(n);
  int k = -1;
  for (int b = 0; b < static_cast<int>(best[n - 1].size()); ++b)
    if (best[n - 1][b].cost != kNone && (k < 0 || best[n - 1][b].cost < best[n - 1][k].cost)) k = b;
  plan.entry[n - 1] = plan.exit[n - 1] = k;
  for (std::size_t i = n - 1; i > 0; --i) {
    const Cell& c = best[i][plan.entry[i]];
    plan.entry[i - 1] = c.prev_entry;
    plan.exit[i - 1] = c.prev_exit;
  }
  return plan;
}

// Point at arc length u along a polyline (clamped).
Eigen::Vector2d PointAt(const std::vector<Eigen::Vector2d>& pts, const std::vector<double>& s, double u) {
  if (u <= 0) return pts.front();
  if (u >= s.back()) return pts.back();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), u) - s.begin()) - 1;
  const double t = (u - s[i]) / (s[i + 1] - s[i]);
  return pts[i] + t * (pts[i + 1] - pts[i]);
}

std::vector<double> Chords(const std::vector<Eigen::Vector2d>& pts) {
  std::vector<double> s(pts.size(), 0.0);
  for (std::size_t i = 1; i < pts.size(); ++i) s[i] = s[i - 1] + (pts[i] - pts[i - 1]).norm();
  return s;
}

// Edge i driven from lane `from` to lane `to`: the first lane's centre, a cosine blend onto
// the second's over the change window (centred on the edge), then the second lane's centre.
// Two pieces: `from` up to the middle of the window, `to` after it.
void AddLaneChange(Backend& api, RouteCentreLine& line, const std::string& edge, int from, int to,
                   int route_index) {
  const std::string a_id = LaneId(edge, from), b_id = LaneId(edge, to);
  const std::vector<Eigen::Vector2d> a = ToPoints(api.LaneShape(a_id)), b = ToPoints(api.LaneShape(b_id));
  const std::vector<double> sa = Chords(a), sb = Chords(b);
  const double la = sa.back(), lb = sb.back(), len = 0.5 * (la + lb);
  const double window =
      std::min(kLaneChangeLengthM * std::abs(to - from), std::max(1.0, len - kLaneChangeEndsM));
  const double u0 = 0.5 * (len - window);
  constexpr double kStep = 0.5;  // [m] sampling of the blended stretch
  const int steps = std::max(2, static_cast<int>(std::ceil(len / kStep)));
  const double s_begin = line.s.empty() ? 0.0 : line.s.back();
  double s_mid = s_begin;
  for (int k = 0; k <= steps; ++k) {
    const double u = len * k / steps;
    double w = std::clamp((u - u0) / window, 0.0, 1.0);
    w = 0.5 * (1.0 - std::cos(M_PI * w));
    const Eigen::Vector2d p = (1 - w) * PointAt(a, sa, u * la / len) + w * PointAt(b, sb, u * lb / len);
    Append(line, {p});
    if (u <= u0 + 0.5 * window) s_mid = line.s.back();
  }
  line.pieces.push_back({a_id, route_index, false, s_begin, s_mid});
  line.pieces.push_back({b_id, route_index, false, s_mid, line.s.back()});
}

}  // namespace

LanePlan PlanLanes(Backend& api, const std::vector<std::string>& edges, const LaneChoice& lane,
                   const std::string& error_file) {
  CheckKnownEdges(api, edges, error_file);
  switch (lane.kind) {
    case LaneChoice::Kind::kIndex:
      if (lane.index < 0) throw InputError(error_file, "route.lane", "lane index must be >= 0");
      return FixedPlan(api, edges, std::vector<int>(edges.size(), lane.index), error_file);
    case LaneChoice::Kind::kPerEdge:
      if (lane.per_edge.size() != edges.size())
        throw InputError(error_file, "route.lane",
                         "gives " + std::to_string(lane.per_edge.size()) + " lane indices for " +
                             std::to_string(edges.size()) + " route edges (one per edge)");
      return FixedPlan(api, edges, lane.per_edge, error_file);
    case LaneChoice::Kind::kClass:
      return ClassPlan(api, edges, lane.vclass, error_file);
  }
  return {};
}

RouteCentreLine ReadRouteCentreLine(const std::vector<std::string>& edges, const LaneChoice& lane,
                                    const std::string& error_file) {
  return ReadRouteCentreLine(SumoSession::Current().Api(), edges, lane, error_file);
}

RouteCentreLine ReadRouteCentreLine(Backend& api, const std::vector<std::string>& edges,
                                    const LaneChoice& lane, const std::string& error_file) {
  RouteCentreLine line;
  line.edges = edges;
  line.lanes = PlanLanes(api, edges, lane, error_file);
  const LanePlan& plan = line.lanes;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const int route_index = static_cast<int>(i);
    if (plan.entry[i] == plan.exit[i]) {
      AddPiece(api, line, LaneId(edges[i], plan.entry[i]), route_index, false);
    } else {
      AddLaneChange(api, line, edges[i], plan.entry[i], plan.exit[i], route_index);
    }
    if (i + 1 == edges.size()) break;
    std::string via = Via(api, LaneId(edges[i], plan.exit[i]), edges[i + 1], plan.entry[i + 1]).value_or("");
    // Follow chained internal lanes (a junction with internal waiting positions splits a via
    // lane in two) until the next normal lane.
    int guard = 0;
    while (!via.empty()) {
      TELEOPSIM_CHECK(++guard < 16, "internal lane chain does not end");
      AddPiece(api, line, via, route_index, true);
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
                                    const LaneChoice& lane, const std::string& error_file) {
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

#pragma once
// Reading a SUMO network: lane geometry for rendering, and the centre line of an ego route.
//
// Both read the network through libsumo from the simulation currently loaded (a SumoSession
// or a running SumoBridge); the Load* convenience functions open their own short SumoSession
// on the net file alone and close it again (so they must not be called while a bridge runs).
//
// Route centre line (docs/networks.md): for route edges e_0..e_{n-1} and a lane plan (the
// lane k_i at the start of each edge and x_i at its end), the shape of lane e_i_k_i, then the
// shape of the junction internal lane(s) ("via" lanes of the connection e_i_x_i ->
// e_{i+1}_k_{i+1}, following chained via lanes), then lane e_{i+1}_k_{i+1}, and so on. Where
// k_i != x_i the ego changes lanes along e_i: the line blends from one lane's centre to the
// other's with a cosine ramp (LanePlan below). Consecutive duplicate points are dropped. Arc
// length s is the cumulative polyline length from the first point.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "src/sumo/frames.h"

namespace teleopsim::sumo {

struct LaneInfo {
  std::string id;                      // SUMO lane id, e.g. "t_C_0" or ":J2_11_0"
  std::string edge_id;                 // the lane's edge ("t_C", ":J2_11")
  int index = 0;                       // lane index within the edge, 0 = rightmost
  std::vector<Eigen::Vector2d> shape;  // centre line [m], world frame
  double width_m = 0;
  bool internal = false;  // junction-internal lane (edge id starts with ':')
};

struct JunctionInfo {
  std::string id;
  std::vector<Eigen::Vector2d> polygon;  // outline [m]; empty for junctions without one
};

struct NetworkGeometry {
  std::vector<LaneInfo> lanes;  // every lane, sorted by edge id then lane index
  std::vector<JunctionInfo> junctions;
};

// One piece of the route centre line: a normal lane of route edge route_index, or an internal
// lane of the junction after that edge.
struct RoutePiece {
  std::string lane_id;
  int route_index = 0;
  bool internal = false;
  double s0 = 0, s1 = 0;  // arc-length range on the centre line [m]
};

// ego.route.lane: how the ego's lane on each route edge is chosen.
//  - kIndex: one lane index on every edge (the shipped hand-built scenarios: `lane: 0`);
//  - kPerEdge: one index per route edge (`lane: [1, 1, 2]`); consecutive lanes must connect;
//  - kClass: the rightmost lane that allows a vehicle class (`lane: passenger`), never a
//    sidewalk, bike or bus lane; where no lane sequence connects without one, the plan
//    changes lanes along an edge (fewest changes first, then the rightmost lanes).
struct LaneChoice {
  enum class Kind { kIndex, kPerEdge, kClass };
  Kind kind = Kind::kIndex;
  int index = 0;
  std::vector<int> per_edge;
  std::string vclass = "passenger";
  LaneChoice() = default;
  LaneChoice(int k) : index(k) {}  // NOLINT(google-explicit-constructor): `lane: 0` stays an int
  static LaneChoice Class(std::string vclass) {
    LaneChoice c;
    c.kind = Kind::kClass;
    c.vclass = std::move(vclass);
    return c;
  }
  static LaneChoice PerEdge(std::vector<int> lanes) {
    LaneChoice c;
    c.kind = Kind::kPerEdge;
    c.per_edge = std::move(lanes);
    return c;
  }
};

// The lanes the ego drives: per route edge the lane index at the edge's start (entry) and at
// its end (exit); they differ where the ego changes lanes along the edge.
struct LanePlan {
  std::vector<int> entry, exit;
  int LaneChanges() const;  // total number of lanes crossed
};

// A lane change along an edge is spread over kLaneChangeLengthM per lane crossed (at most the
// edge's length minus kLaneChangeEndsM), centred on the edge; an edge shorter than
// kMinLaneChangeEdgeM per lane crossed cannot hold one.
inline constexpr double kLaneChangeLengthM = 30.0;
inline constexpr double kLaneChangeEndsM = 10.0;
inline constexpr double kMinLaneChangeEdgeM = 25.0;

struct RouteCentreLine {
  std::vector<std::string> edges;
  LanePlan lanes;
  std::vector<Eigen::Vector2d> points;  // polyline [m]
  std::vector<double> s;                // arc length at each point [m], s[0] = 0
  std::vector<RoutePiece> pieces;       // in route order, contiguous in s
  double Length() const { return s.empty() ? 0.0 : s.back(); }
};

class Backend;

// Lane and junction geometry of the loaded network (the current SumoSession, or `api`).
NetworkGeometry ReadNetworkGeometry();
NetworkGeometry ReadNetworkGeometry(Backend& api);

// Centre line of the route on the loaded network. Validation, all as
// InputError(error_file, field, ...): edges empty ("route.edges"), an edge not in the
// network or internal ("route.edges[i]"), lane index missing on some edge ("route.lane"), an
// edge pair not connected from lane `lane` ("route.edges[i+1]", naming both edges and the
// lanes from which they are connected, if any).
// Validation of kIndex and kPerEdge as above ("route.lane": per-edge list of the wrong length,
// a negative index); kClass: an edge with no lane that allows the class ("route.edges[i]"),
// no lane sequence that connects two edges ("route.edges[i+1]").
LanePlan PlanLanes(Backend& api, const std::vector<std::string>& edges, const LaneChoice& lane,
                   const std::string& error_file);
RouteCentreLine ReadRouteCentreLine(const std::vector<std::string>& edges, const LaneChoice& lane,
                                    const std::string& error_file);
RouteCentreLine ReadRouteCentreLine(Backend& api, const std::vector<std::string>& edges,
                                    const LaneChoice& lane, const std::string& error_file);
// Whether a lane allows a vehicle class (SUMO's allow/disallow lists of the lane).
bool LaneAllows(Backend& api, const std::string& lane_id, const std::string& vclass);

// Convenience: open the net alone, read, close.
NetworkGeometry LoadNetworkGeometry(const std::string& net_file);
RouteCentreLine LoadRouteCentreLine(const std::string& net_file, const std::vector<std::string>& edges,
                                    const LaneChoice& lane, const std::string& error_file);

// Pose on the centre line at arc length s (clamped to [0, Length()]): position interpolated
// linearly on the polyline, yaw = direction of the segment containing s (the later segment
// at a vertex).
PlanarPose PoseAt(const RouteCentreLine& line, double s);

// Closest point of the centre line to p, searched over points with s in [s_min, s_max].
struct CentreLineProjection {
  double s = 0;         // arc length of the closest point [m]
  double distance = 0;  // distance from p to it [m]
  int piece = -1;       // index into pieces
};
CentreLineProjection ProjectOnCentreLine(const RouteCentreLine& line, const Eigen::Vector2d& p, double s_min,
                                         double s_max);

}  // namespace teleopsim::sumo

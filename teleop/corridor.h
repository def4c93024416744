#pragma once
// The leader in the ego's path corridor: of the road users a frame shows, the nearest one
// ahead whose footprint reaches into the band of half-width `half_width_m` around the
// reference path (the path the operator steers the car along, not its SUMO lane). A parked
// car the reference swerves around is therefore no leader; a car crossing the path is one.
//
//   For each user within range and not behind the front bumper along the path's heading at
//   the ego: its four footprint corners are projected onto the path (a windowed search around
//   the ego's arc length plus the user's distance ahead along that heading). It is in
//   the corridor if the interval [min, max] of the corners' lateral offsets meets
//   [-half_width, half_width], and ahead if its rearmost corner's arc length is beyond the
//   ego's front bumper (a user beside the front bumper is beside the ego, or a collision, not
//   a leader: a car waiting at a side road's stop line with its nose in the corridor stopped
//   the ego for good when it counted). gap = s_rear - s_front_ego; speed along the path = v cos(yaw -
//   heading(s_rear)).
//
//   The room it drives off into: a car standing across or against the path (waiting inside a
//   junction to turn, facing the ego) first moves along its own heading. clearance_gap is the gap
//   to the nearest point, inside the corridor, of its footprint swept drive_off_m ahead along its
//   heading (front corners moved in 0.5 m steps), never more than gap: for a car ahead in the
//   ego's direction it equals gap, for one that faces the ego it is about drive_off_m shorter. The
//   operator keeps its standstill distance to that (teleop/traffic_operator.h); the loop's safety
//   record keeps gap. Measured: on adlershof_b (smith, seed 3) the ego stood 3.8 m from a car that
//   faced it inside junction J4, and that car's turn swept the ego's front (its lane passes
//   1.0 m from the ego's bumper); 4 m further back the turn clears the ego by 0.36 m, 5 m by 0.76 m.
#include <optional>
#include <string>
#include <vector>

#include "teleop/path.h"
#include "teleop/street.h"

namespace teleopsim::teleop {

struct PathLeader {
  std::string id;
  double gap_m = 0;                     // bumper-to-bumper along the path [m]
  double speed_mps = 0;                 // its speed along the path (negative: oncoming) [m/s]
  double s_rear_m = 0;                  // arc length of its rearmost corner [m]
  double clearance_gap_m = 0;           // to the room it drives off into (see above), <= gap_m [m]
  double lat_min_m = 0, lat_max_m = 0;  // lateral extent of its footprint (left +) [m]
  double s_far_m = 0;                   // arc length of its farthest corner [m]
};

struct CorridorConfig {
  double half_width_m = 1.15;  // ego half width + margin [m]
  double range_m = 80.0;       // ahead of the front bumper [m]
  // How far ahead along its heading a leader's footprint is swept for clearance_gap: about a
  // car length, the room a car standing across the path needs before it has turned away [m].
  double drive_off_m = 5.0;
  // The band's centre, left of the path (the operator's lateral nudge, traffic_operator.h) [m].
  double centre_offset_m = 0.0;
};

// ego_cg_s: the arc length of the ego's CG on `path`; cg_to_front_m: CG to front bumper.
std::optional<PathLeader> LeaderInCorridor(const ReferencePath& path, double ego_cg_s, double cg_to_front_m,
                                           const std::vector<RoadUser>& users, const CorridorConfig& config);

}  // namespace teleopsim::teleop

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
#include <optional>
#include <string>
#include <vector>

#include "teleop/path.h"
#include "teleop/street.h"

namespace teleopsim::teleop {

struct PathLeader {
  std::string id;
  double gap_m = 0;      // bumper-to-bumper along the path [m]
  double speed_mps = 0;  // its speed along the path (negative: oncoming) [m/s]
  double s_rear_m = 0;   // arc length of its rearmost corner [m]
};

struct CorridorConfig {
  double half_width_m = 1.15;  // ego half width + margin [m]
  double range_m = 80.0;       // ahead of the front bumper [m]
};

// ego_cg_s: the arc length of the ego's CG on `path`; cg_to_front_m: CG to front bumper.
std::optional<PathLeader> LeaderInCorridor(const ReferencePath& path, double ego_cg_s, double cg_to_front_m,
                                           const std::vector<RoadUser>& users, const CorridorConfig& config);

}  // namespace teleopsim::teleop

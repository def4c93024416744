#include "teleop/corridor.h"

#include <algorithm>
#include <cmath>

namespace teleopsim::teleop {

std::optional<PathLeader> LeaderInCorridor(const ReferencePath& path, double ego_cg_s, double cg_to_front_m,
                                           const std::vector<RoadUser>& users, const CorridorConfig& config) {
  std::optional<PathLeader> best;
  const PathSample ego = path.At(ego_cg_s);
  const double front_s = ego_cg_s + cg_to_front_m;
  for (const RoadUser& u : users) {
    const double d = std::hypot(u.x - ego.x, u.y - ego.y);
    if (d > config.range_m + cg_to_front_m + u.length_m) continue;
    const double reach = 0.5 * std::hypot(u.length_m, u.width_m);
    // Behind the front bumper along the path's heading at the ego: not ahead (and a windowed
    // projection searched ahead of the ego would put it there).
    const double ahead = (u.x - ego.x) * std::cos(ego.heading) + (u.y - ego.y) * std::sin(ego.heading);
    if (ahead + reach < cg_to_front_m) continue;
    const double hint = ego_cg_s + std::max(0.0, ahead);
    const double window = std::max(15.0, 0.5 * d + u.length_m);
    const PathProjection c = path.Project(Eigen::Vector2d(u.x, u.y), hint, window);
    const double lo = config.centre_offset_m - config.half_width_m,
                 hi = config.centre_offset_m + config.half_width_m;
    if (c.lateral + reach < lo || c.lateral - reach > hi) continue;
    if (c.s + reach < front_s) continue;  // wholly behind the front bumper
    const double ch = std::cos(u.yaw), sh = std::sin(u.yaw);
    double lat_min = 1e300, lat_max = -1e300, s_min = 1e300, s_max = -1e300;
    for (int i = 0; i < 4; ++i) {
      const double fx = (i & 1 ? 0.5 : -0.5) * u.length_m, fy = (i & 2 ? 0.5 : -0.5) * u.width_m;
      const Eigen::Vector2d p(u.x + ch * fx - sh * fy, u.y + sh * fx + ch * fy);
      const PathProjection q = path.Project(p, c.s, u.length_m + 5.0);
      lat_min = std::min(lat_min, q.lateral);
      lat_max = std::max(lat_max, q.lateral);
      s_min = std::min(s_min, q.s);
      s_max = std::max(s_max, q.s);
    }
    if (lat_max < lo || lat_min > hi) continue;
    if (s_min < front_s) continue;  // beside the ego (or a collision), not ahead
    const double gap = s_min - front_s;
    if (gap > config.range_m) continue;
    if (best && best->gap_m <= gap) continue;
    // The room it drives off into: its front corners moved ahead along its heading.
    double s_clear = s_min;
    const int steps = static_cast<int>(std::ceil(config.drive_off_m / 0.5));
    for (int k = 1; k <= steps; ++k) {
      const double ahead_m = std::min(config.drive_off_m, 0.5 * k) + 0.5 * u.length_m;
      for (const double fy : {-0.5 * u.width_m, 0.5 * u.width_m}) {
        const Eigen::Vector2d p(u.x + ch * ahead_m - sh * fy, u.y + sh * ahead_m + ch * fy);
        const PathProjection q = path.Project(p, c.s, u.length_m + config.drive_off_m + 5.0);
        if (q.lateral >= lo && q.lateral <= hi) s_clear = std::min(s_clear, q.s);
      }
    }
    const double heading = path.At(s_min).heading;
    best = PathLeader{u.id,
                      gap,
                      u.speed_mps * std::cos(u.yaw - heading),
                      s_min,
                      std::max(0.0, s_clear - front_s),
                      lat_min,
                      lat_max,
                      s_max};
  }
  return best;
}

}  // namespace teleopsim::teleop

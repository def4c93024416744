#include "src/sumo/footprint.h"

#include <algorithm>
#include <cmath>

namespace teleopsim::sumo {

std::array<Eigen::Vector2d, 4> OrientedBox::Corners() const {
  const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw));  // along the length
  const Eigen::Vector2d v(-u.y(), u.x());                 // to the left
  const Eigen::Vector2d hl = 0.5 * length_m * u, hw = 0.5 * width_m * v;
  return {centre + hl + hw, centre - hl + hw, centre - hl - hw, centre + hl - hw};
}

OrientedBox FootprintFromPose(const PlanarPose& pose, double length_m, double width_m,
                              double ref_to_front_m) {
  // centre = front - L/2 along heading = ref + (ref_to_front - L/2) along heading.
  const double ahead = ref_to_front_m - 0.5 * length_m;
  OrientedBox b;
  b.centre = Eigen::Vector2d(pose.x + ahead * std::cos(pose.yaw), pose.y + ahead * std::sin(pose.yaw));
  b.yaw = pose.yaw;
  b.length_m = length_m;
  b.width_m = width_m;
  return b;
}

namespace {
// Half-extent of box b projected onto unit axis n.
double Radius(const OrientedBox& b, const Eigen::Vector2d& n) {
  const Eigen::Vector2d u(std::cos(b.yaw), std::sin(b.yaw));
  const Eigen::Vector2d v(-u.y(), u.x());
  return 0.5 * b.length_m * std::abs(u.dot(n)) + 0.5 * b.width_m * std::abs(v.dot(n));
}
}  // namespace

bool Overlap(const OrientedBox& a, const OrientedBox& b) {
  const Eigen::Vector2d d = b.centre - a.centre;
  for (const OrientedBox* box : {&a, &b}) {
    const Eigen::Vector2d u(std::cos(box->yaw), std::sin(box->yaw));
    for (const Eigen::Vector2d& n : {u, Eigen::Vector2d(-u.y(), u.x())}) {
      if (std::abs(d.dot(n)) > Radius(a, n) + Radius(b, n)) return false;  // separating axis
    }
  }
  return true;
}

}  // namespace teleopsim::sumo

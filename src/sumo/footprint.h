#pragma once
// Vehicle footprints as oriented rectangles in the world frame, and the overlap test used for
// ego-to-traffic collision detection. SUMO misses collisions with remote-controlled vehicles
// (docs/networks.md, #6327, #10952), so teleopsim checks footprints itself.
//
//           width
//        +---------+  <- front (along heading)
//        |    ^    |
//        |    | yaw|  centre (x, y) = geometric centre of the rectangle
//        |    c    |
//        +---------+
//           length along the heading
//
// Overlap: separating-axis theorem for two convex polygons; for rectangles the candidate
// axes are the two edge normals of each box (4 axes). Two boxes overlap iff their
// projections overlap on every axis. Touching (zero-gap) boxes count as overlapping.
#include <Eigen/Core>
#include <array>

#include "src/sumo/frames.h"

namespace teleopsim::sumo {

struct OrientedBox {
  Eigen::Vector2d centre{0, 0};  // geometric centre [m], world frame
  double yaw = 0;                // heading of the length axis [rad], CCW from east
  double length_m = 0, width_m = 0;

  // Corners counter-clockwise: front-left, rear-left, rear-right, front-right.
  std::array<Eigen::Vector2d, 4> Corners() const;
};

// Footprint of a vehicle from its reference-point pose: the reference point lies
// ref_to_front_m behind the front bumper on the centre line (the CG for the ego,
// length/2 for a box centred on its reference).
OrientedBox FootprintFromPose(const PlanarPose& pose, double length_m, double width_m, double ref_to_front_m);

// True iff the two rectangles intersect or touch (separating-axis theorem).
bool Overlap(const OrientedBox& a, const OrientedBox& b);

}  // namespace teleopsim::sumo

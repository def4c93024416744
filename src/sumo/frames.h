#pragma once
// The one conversion between the plant's pose and SUMO's view of a vehicle.
//
//   plant (world frame W, docs/architecture.md "Frames and units"):
//     (x, y) = centre of gravity [m], x east, y north; yaw [rad] counter-clockwise from east.
//   SUMO (Vehicle::moveToXY / getPosition / getAngle):
//     (x, y) = centre of the FRONT BUMPER [m], same axes; angle [deg] navigational:
//     0 = north, clockwise, in [0, 360).
//
//   Equations (d = cg_to_front_bumper_m, distance from the CG to the front bumper along the
//   heading; docs/networks.md, "SUMO facts the bridge relies on"):
//     angle_deg = 90 - yaw * 180/pi            (wrapped into [0, 360))
//     x_bumper  = x_cg + d cos(yaw),  y_bumper = y_cg + d sin(yaw)
//   and back:
//     yaw  = (90 - angle_deg) * pi/180        (wrapped into (-pi, pi])
//     x_cg = x_bumper - d cos(yaw),   y_cg = y_bumper - d sin(yaw)
//
// For background vehicles, whose CG SUMO does not know, pass d = length / 2 to get the
// geometric centre of the footprint rectangle.

namespace teleopsim::sumo {

// A planar pose in the world frame: reference point (CG) and yaw CCW from east [rad].
struct PlanarPose {
  double x = 0, y = 0, yaw = 0;
};

// A pose as SUMO sees it: front-bumper centre and navigational angle [deg].
struct SumoPose {
  double x = 0, y = 0, angle_deg = 0;
};

// Yaw CCW from east [rad] -> SUMO angle clockwise from north [deg], in [0, 360).
double YawToSumoAngleDeg(double yaw_rad);
// SUMO angle [deg] -> yaw CCW from east [rad], in (-pi, pi].
double SumoAngleDegToYaw(double angle_deg);

// Plant CG pose -> SUMO front-bumper pose.
SumoPose CgToSumo(const PlanarPose& cg, double cg_to_front_bumper_m);
// SUMO front-bumper pose -> CG pose (the inverse of CgToSumo).
PlanarPose SumoToCg(const SumoPose& bumper, double cg_to_front_bumper_m);

}  // namespace teleopsim::sumo

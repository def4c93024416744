#include "src/sumo/frames.h"

#include <cmath>

#include "common/units.h"

namespace teleopsim::sumo {

double YawToSumoAngleDeg(double yaw_rad) {
  double a = std::fmod(90.0 - RadToDeg(yaw_rad), 360.0);
  if (a < 0) a += 360.0;
  if (a >= 360.0) a -= 360.0;  // fmod of a tiny negative number can round up to 360
  return a;
}

double SumoAngleDegToYaw(double angle_deg) { return WrapAngle(DegToRad(90.0 - angle_deg)); }

SumoPose CgToSumo(const PlanarPose& cg, double cg_to_front_bumper_m) {
  return {cg.x + cg_to_front_bumper_m * std::cos(cg.yaw), cg.y + cg_to_front_bumper_m * std::sin(cg.yaw),
          YawToSumoAngleDeg(cg.yaw)};
}

PlanarPose SumoToCg(const SumoPose& bumper, double cg_to_front_bumper_m) {
  const double yaw = SumoAngleDegToYaw(bumper.angle_deg);
  return {bumper.x - cg_to_front_bumper_m * std::cos(yaw), bumper.y - cg_to_front_bumper_m * std::sin(yaw),
          yaw};
}

}  // namespace teleopsim::sumo

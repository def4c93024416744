#include "src/sumo/frames.h"

#include <cmath>
#include <numbers>

namespace teleopsim::sumo {
namespace {
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kDegToRad = std::numbers::pi / 180.0;
}  // namespace

double YawToSumoAngleDeg(double yaw_rad) {
  double a = std::fmod(90.0 - yaw_rad * kRadToDeg, 360.0);
  if (a < 0) a += 360.0;
  if (a >= 360.0) a -= 360.0;  // fmod of a tiny negative number can round up to 360
  return a;
}

double SumoAngleDegToYaw(double angle_deg) {
  double yaw = std::remainder((90.0 - angle_deg) * kDegToRad, 2.0 * std::numbers::pi);
  if (yaw <= -std::numbers::pi) yaw += 2.0 * std::numbers::pi;
  return yaw;
}

SumoPose CgToSumo(const PlanarPose& cg, double cg_to_front_bumper_m) {
  return {cg.x + cg_to_front_bumper_m * std::cos(cg.yaw), cg.y + cg_to_front_bumper_m * std::sin(cg.yaw),
          YawToSumoAngleDeg(cg.yaw)};
}

PlanarPose SumoToCg(const SumoPose& bumper, double cg_to_front_bumper_m) {
  const double yaw = SumoAngleDegToYaw(bumper.angle_deg);
  return {bumper.x - cg_to_front_bumper_m * std::cos(yaw), bumper.y - cg_to_front_bumper_m * std::sin(yaw), yaw};
}

}  // namespace teleopsim::sumo

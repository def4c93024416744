#include "teleop/stanley.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/errors.h"
#include "common/units.h"

namespace teleopsim::teleop {
void StanleyParams::Check() const {
  TELEOPSIM_CHECK(k > 0 && std::isfinite(k), "StanleyParams.k must be > 0");
  TELEOPSIM_CHECK(steer_max_rad > 0 && steer_max_rad < std::numbers::pi / 2,
                  "StanleyParams.steer_max_rad in (0, pi/2)");
  TELEOPSIM_CHECK(lf_m >= 0, "StanleyParams.lf_m must be >= 0");
  TELEOPSIM_CHECK(speed_floor_mps > 0, "StanleyParams.speed_floor_mps must be > 0");
  TELEOPSIM_CHECK(search_window_m > 0, "StanleyParams.search_window_m must be > 0");
}

StanleyOperator::StanleyOperator(const ReferencePath* path, StanleyParams params)
    : path_(path), params_(params) {
  TELEOPSIM_CHECK(path_ != nullptr && path_->Samples().size() >= 2, "StanleyOperator needs a reference path");
  params_.Check();
}

double StanleyOperator::Steer(double x, double y, double yaw, double speed, double offset_m) {
  const Eigen::Vector2d front(x + params_.lf_m * std::cos(yaw), y + params_.lf_m * std::sin(yaw));
  last_ = path_->Project(front, s_hint_, params_.search_window_m);
  s_hint_ = last_.s;
  last_psi_e_ = WrapAngle(last_.heading - yaw);
  last_e_ = offset_m - last_.lateral;
  const double v = std::max(std::abs(speed), params_.speed_floor_mps);
  const double delta = last_psi_e_ + std::atan(params_.k * last_e_ / v);
  return std::clamp(delta, -params_.steer_max_rad, params_.steer_max_rad);
}

}  // namespace teleopsim::teleop

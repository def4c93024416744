#include "teleop/nmpc_problem.h"

#include <cmath>

#include "common/errors.h"
#include "common/units.h"

namespace teleopsim::teleop {

Pose2 ToVehicleFrame(const Pose2& vehicle_W, const Pose2& target_W) {
  const double c = std::cos(vehicle_W.yaw), s = std::sin(vehicle_W.yaw);
  const double dx = target_W.x - vehicle_W.x, dy = target_W.y - vehicle_W.y;
  return Pose2{c * dx + s * dy, -s * dx + c * dy, WrapAngle(target_W.yaw - vehicle_W.yaw)};
}

Pose2 ToWorldFrame(const Pose2& vehicle_W, const Pose2& pose_V) {
  const double c = std::cos(vehicle_W.yaw), s = std::sin(vehicle_W.yaw);
  return Pose2{vehicle_W.x + c * pose_V.x - s * pose_V.y, vehicle_W.y + s * pose_V.x + c * pose_V.y,
               WrapAngle(vehicle_W.yaw + pose_V.yaw)};
}

const char* ToString(SolveStatus s) {
  switch (s) {
    case SolveStatus::kConverged:
      return "converged";
    case SolveStatus::kAcceptable:
      return "acceptable";
    case SolveStatus::kIterationLimit:
      return "iteration_limit";
    case SolveStatus::kTimeLimit:
      return "time_limit";
    case SolveStatus::kInfeasible:
      return "infeasible";
    case SolveStatus::kNumericalFailure:
      return "numerical_failure";
  }
  return "unknown";
}

void NmpcConfig::Validate() const {
  const auto require = [](bool ok, const char* field, const char* msg) {
    if (!ok) throw InputError("nmpc", field, msg);
  };
  require(num_intervals >= 2 && num_intervals <= 1000, "num_intervals", "must be in [2, 1000]");
  require(horizon_s > 0 && horizon_s <= 10, "horizon_s", "must be in (0, 10] s");
  require(rk4_substeps >= 1 && rk4_substeps <= 20, "rk4_substeps", "must be in [1, 20]");
  require(steer_rate_max_deg_s > 0, "steer_rate_max_deg_s", "must be > 0");
  require(steer_max_deg > 0 && steer_max_deg < 90, "steer_max_deg", "must be in (0, 90)");
  require(accel_max_per_mu > 0, "accel_max_per_mu", "must be > 0");
  require(decel_max_per_mu > 0, "decel_max_per_mu", "must be > 0");
  require(r_steer_rate > 0 && r_accel > 0, "r_steer_rate", "input weights must be > 0");
  require(q_speed >= 0 && p_lateral >= 0 && p_heading >= 0, "q_speed", "weights must be >= 0");
  require(ellipse_penalty > 0, "ellipse_penalty", "must be > 0");
  require(max_iter >= 1, "max_iter", "must be >= 1");
  require(tol > 0, "tol", "must be > 0");
  require(mu_init_warm > 0 && mu_init_cold > 0, "mu_init_warm", "must be > 0");
  require(deadline_ms >= 0, "deadline_ms", "must be >= 0 (0 = no deadline)");
  require(rti_warm_iterations >= 1, "rti_warm_iterations", "must be >= 1");
  require(rti_cold_max_iterations >= 1, "rti_cold_max_iterations", "must be >= 1");
  require(rti_step_tol > 0, "rti_step_tol", "must be > 0");
  require(rti_acceptable_step_tol >= rti_step_tol, "rti_acceptable_step_tol", "must be >= rti_step_tol");
  require(rti_acceptable_violation > 0, "rti_acceptable_violation", "must be > 0");
  require(min_target_ahead_m > 0, "min_target_ahead_m", "must be > 0");
  require(max_target_heading_deg > 0 && max_target_heading_deg < 90, "max_target_heading_deg",
          "must be in (0, 90)");
}

}  // namespace teleopsim::teleop

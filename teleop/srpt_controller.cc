#include "teleop/srpt_controller.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/errors.h"
#include "common/units.h"
#include "teleop/nmpc_io.h"

namespace teleopsim::teleop {

namespace vs = vehicle;

void SrptConfig::Validate() const {
  if (!(update_period_s > 0 && update_period_s <= 1.0))
    throw InputError("srpt", "update_period_s", "must be in (0, 1] s");
  if (!(time_budget_ms >= 0)) throw InputError("srpt", "time_budget_ms", "must be >= 0");
  if (max_consecutive_failures < 1) throw InputError("srpt", "max_consecutive_failures", "must be >= 1");
  if (!(pose_timeout_s > 0)) throw InputError("srpt", "pose_timeout_s", "must be > 0");
}

double NmpcStats::MeanMs() const {
  if (solve_ms.empty()) return 0.0;
  return std::accumulate(solve_ms.begin(), solve_ms.end(), 0.0) / solve_ms.size();
}

double NmpcStats::PercentileMs(double q) const {
  if (solve_ms.empty()) return 0.0;
  std::vector<double> v = solve_ms;
  std::sort(v.begin(), v.end());
  // Nearest rank: the smallest value with at least q % of the samples at or below it.
  const double rank = std::ceil(std::clamp(q, 0.0, 100.0) / 100.0 * v.size());
  const std::size_t idx = rank < 1 ? 0 : static_cast<std::size_t>(rank) - 1;
  return v[std::min(idx, v.size() - 1)];
}

double NmpcStats::MaxMs() const {
  return solve_ms.empty() ? 0.0 : *std::max_element(solve_ms.begin(), solve_ms.end());
}

double NmpcStats::MeanIterations() const {
  return solves == 0 ? 0.0 : static_cast<double>(total_iterations) / solves;
}

SrptController::SrptController(const vs::SingleTrackParams& params, const NmpcConfig& nmpc_config,
                               const SrptConfig& config)
    : params_(params),
      config_(config),
      nmpc_(params, nmpc_config),
      steer_max_rad_(DegToRad(nmpc_config.steer_max_deg)),
      steer_rate_max_radps_(DegToRad(nmpc_config.steer_rate_max_deg_s)) {
  config_.Validate();
  if (std::abs(config_.update_period_s - nmpc_config.dt()) > 1e-9)
    throw InputError("srpt", "update_period_s",
                     "must equal the NMPC interval horizon_s / num_intervals (the warm start "
                     "shifts by one interval per update)");
  if (!config_.record_path.empty()) {
    recorder_ = std::make_unique<std::ofstream>(config_.record_path);
    if (!*recorder_) throw InputError(config_.record_path, "record_path", "cannot open for writing");
  }
}

SrptController::~SrptController() = default;

void SrptController::OnPose(SimTime now, const PoseCommand& pose) {
  pose_ = pose;
  pose_time_ = now;
  pose_fresh_ = true;
}

NmpcProblem SrptController::MakeProblem(const vs::CarState& s, double yaw_accel) const {
  NmpcProblem p;
  // The prediction model drives forwards only (V >= 0) and its sideslip is a tyre-slip
  // state. Near standstill the measured velocity direction means nothing for it: after a
  // safe stop the body's pitch rebound rolls the car back at a few cm/s (atan2 gives
  // beta = pi) and at 1 mm/s the direction is whatever the suspension makes it (measured
  // |beta| up to 2 rad on the connection-loss scenario). Below kKinematicSpeedMps the car is
  // given the no-slip kinematic sideslip atan(lr tan(delta) / L), and rolling backwards
  // (vx <= 0) is standstill. On the connection-loss scenario this cut the failed solves from
  // 53 to 38 of ~6 600 (docs/nmpc.md, "SrptController").
  constexpr double kKinematicSpeedMps = 0.5;
  const double V = s.vx > 0.0 ? std::hypot(s.vx, s.vy) : 0.0;
  p.x0.fill(0.0);
  p.x0[vs::kBeta] = V >= kKinematicSpeedMps ? std::atan2(s.vy, s.vx)
                                            : std::atan(params_.lr * std::tan(s.steer) / params_.L());
  p.x0[vs::kYawRate] = s.yaw_rate;
  p.x0[vs::kDelta] = s.steer;
  p.x0[vs::kSpeed] = V;
  // Axle lateral forces from the measured a_y and yaw acceleration (class comment).
  const double L = params_.L();
  const double mu = pose_ ? pose_->mu_cons : kDefaultMuCons;
  const vs::SingleTrackTyreTerms<double> t =
      vs::SingleTrackTyres<double>(params_, mu, p.x0[vs::kBeta], s.yaw_rate, s.steer, V, 0.0);
  const double front_lat = (params_.m * s.ay * params_.lr + params_.Iz * yaw_accel) / L;
  p.x0[vs::kFyR] = (params_.m * s.ay * params_.lf - params_.Iz * yaw_accel) / L;
  p.x0[vs::kFyF] = (front_lat - t.Fx_F * std::sin(s.steer)) / std::cos(s.steer);
  if (pose_) {
    p.target_V = ToVehicleFrame(Pose2{s.x, s.y, s.yaw}, Pose2{pose_->x, pose_->y, pose_->yaw});
    p.v_ref_mps = pose_->speed_ref_mps;
    p.mu_cons = pose_->mu_cons;
  }
  return p;
}

vs::CarCommand SrptController::SafeStop() {
  if (!stopping_) ++stats_.safe_stops;
  stopping_ = true;
  pose_fresh_ = false;
  vs::CarCommand c;
  c.steer_mode = vs::CarCommand::SteerMode::kRate;
  c.steer_rate_radps = 0.0;
  c.speed_ref_mps = 0.0;
  c.brake_to_stop = true;
  return c;
}

// The previous usable plan, shifted by the time elapsed since it was computed.
vs::CarCommand SrptController::FromPlan(SimTime now) {
  const int N = static_cast<int>(plan_.inputs.size());
  const int idx = static_cast<int>(std::llround(ToSeconds(now - plan_time_) / config_.update_period_s));
  if (!have_plan_ || idx < 0 || idx >= N) return SafeStop();
  vs::CarCommand c;
  c.steer_mode = vs::CarCommand::SteerMode::kRate;
  c.steer_rate_radps = plan_.inputs[idx][vs::kSteerRate];
  c.accel_ff_mps2 = plan_.inputs[idx][vs::kAccel];
  c.speed_ref_mps = std::max(0.0, plan_.states[idx + 1][vs::kSpeed]);
  return c;
}

vs::CarCommand SrptController::Update(SimTime now, const vs::CarState& s) {
  if (!first_update_) first_update_ = now;
  double yaw_accel = 0.0;
  if (prev_yaw_rate_ && now > prev_update_)
    yaw_accel = (s.yaw_rate - *prev_yaw_rate_) / ToSeconds(now - prev_update_);
  prev_yaw_rate_ = s.yaw_rate;
  prev_update_ = now;

  if (!pose_) {
    // Nothing to track yet: keep the wheel still and the speed, until the timeout.
    if (ToSeconds(now - *first_update_) > config_.pose_timeout_s) return SafeStop();
    vs::CarCommand c;
    c.steer_mode = vs::CarCommand::SteerMode::kRate;
    c.speed_ref_mps = std::hypot(s.vx, s.vy);
    return c;
  }
  if (ToSeconds(now - pose_time_) > config_.pose_timeout_s) return SafeStop();

  if (const double v = std::hypot(s.vx, s.vy); v < config_.low_speed_mps) {
    ++stats_.low_speed_updates;
    if (stopping_ && !pose_fresh_) return SafeStop();  // resume only on a fresh pose
    stopping_ = false;
    have_plan_ = false;
    consecutive_failures_ = 0;
    nmpc_.ResetWarmStart();
    reset_since_record_ = true;
    const Pose2 t = ToVehicleFrame({s.x, s.y, s.yaw}, {pose_->x, pose_->y, pose_->yaw});
    const double d2 = std::max(t.x * t.x + t.y * t.y, 1.0);
    const double pp = std::clamp(std::atan(2.0 * params_.L() * t.y / d2), -steer_max_rad_, steer_max_rad_);
    const double rate_max = steer_rate_max_radps_;
    vs::CarCommand c;
    c.steer_mode = vs::CarCommand::SteerMode::kRate;
    c.steer_rate_radps = std::clamp(config_.low_speed_steer_gain * (pp - s.steer), -rate_max, rate_max);
    c.speed_ref_mps = pose_->speed_ref_mps;
    return c;
  }

  const NmpcProblem problem = MakeProblem(s, yaw_accel);
  if (recorder_) {
    *recorder_ << ToJsonLine(problem, reset_since_record_) << '\n';
    reset_since_record_ = false;
  }
  last_result_ = nmpc_.Solve(problem);
  const NmpcResult& r = last_result_;
  ++stats_.solves;
  stats_.total_iterations += r.iterations;
  ++stats_.status_counts[static_cast<int>(r.status)];
  stats_.solve_ms.push_back(r.wall_ms);
  const bool usable = IsUsable(r.status) && r.inputs.size() > 0;
  const bool in_budget = config_.time_budget_ms <= 0 || r.wall_ms <= config_.time_budget_ms;
  if (!usable) ++stats_.failures;
  if (usable && !in_budget) ++stats_.over_budget;
  if (usable && in_budget) {
    consecutive_failures_ = 0;
    if (stopping_ && !pose_fresh_) return SafeStop();  // resume only on a fresh pose
    stopping_ = false;
    plan_ = r;
    plan_time_ = now;
    have_plan_ = true;
    return FromPlan(now);
  }
  ++consecutive_failures_;
  if (stopping_ || consecutive_failures_ >= config_.max_consecutive_failures) return SafeStop();
  ++stats_.fallbacks;
  return FromPlan(now);
}

}  // namespace teleopsim::teleop

#include "teleop/pose_selector.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"

namespace teleopsim::teleop {

void PoseSelectorConfig::Check() const {
  TELEOPSIM_CHECK(tau1 >= 0, "PoseSelectorConfig.tau1 must be >= 0");
  TELEOPSIM_CHECK(horizon_s > 0, "PoseSelectorConfig.horizon_s must be > 0");
  TELEOPSIM_CHECK(min_lookahead_m > 0, "PoseSelectorConfig.min_lookahead_m must be > 0");
  TELEOPSIM_CHECK(search_window_m > 0, "PoseSelectorConfig.search_window_m must be > 0");
}

LookAheadPoseSelector::LookAheadPoseSelector(const ReferencePath* path, PoseSelectorConfig config)
    : path_(path), config_(config) {
  TELEOPSIM_CHECK(path_ != nullptr && path_->Samples().size() >= 2,
                  "LookAheadPoseSelector needs a reference path");
  config_.Check();
}

PathProjection LookAheadPoseSelector::Locate(const StateFrame& delayed) {
  const PathProjection proj =
      path_->Project(Eigen::Vector2d(delayed.x, delayed.y), s_hint_, config_.search_window_m);
  s_hint_ = proj.s;
  return proj;
}

PoseCommand LookAheadPoseSelector::SelectFrom(const PathProjection& proj, const StateFrame& delayed,
                                              SimTime now, double v_ref_mps, double mu_cons) {
  const double tau2 = std::max(0.0, ToSeconds(now - delayed.capture_time));
  const double v = config_.speed_source == PoseSelectorConfig::SpeedSource::kReceived
                       ? std::abs(delayed.speed)
                       : v_ref_mps;
  last_lookahead_ =
      std::max(v * (tau2 + ToSeconds(config_.tau1) + config_.horizon_s), config_.min_lookahead_m);
  const double target = proj.s + last_lookahead_;
  at_end_ = target >= path_->Length();
  last_target_s_ = std::min(target, path_->Length());
  const PathSample ps = path_->At(last_target_s_);
  PoseCommand cmd;
  cmd.send_time = now;
  cmd.x = ps.x;
  cmd.y = ps.y;
  cmd.yaw = ps.heading;
  cmd.speed_ref_mps = v_ref_mps;
  cmd.mu_cons = mu_cons;
  return cmd;
}

}  // namespace teleopsim::teleop

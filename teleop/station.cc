#include "teleop/station.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/errors.h"

namespace teleopsim::teleop {

StreetView PredictStreet(const StreetView& captured, double dt, double ds) {
  StreetView v = captured;
  for (RoadUser& u : v.users) {
    u.x += u.speed_mps * std::cos(u.yaw) * dt;
    u.y += u.speed_mps * std::sin(u.yaw) * dt;
  }
  if (v.signal) v.signal->distance_m -= ds;
  if (v.yield) {
    v.yield->distance_m -= ds;
    for (auto& f : v.yield->foes)
      if (!f.in_junction) f.distance_m = std::max(0.0, f.distance_m - f.speed_mps * dt);
  }
  return v;
}

bool HoldsWheel(double seen_speed_mps, double v_cmd_mps) {
  return std::abs(seen_speed_mps) < kWheelHoldSpeedMps && v_cmd_mps < kWheelHoldSpeedMps;
}

StanleyStation::StanleyStation(const ReferencePath* reference, const StanleyParams& stanley,
                               LongitudinalOperator longitudinal)
    : stanley_(reference, stanley), longitudinal_(std::move(longitudinal)) {}

void StanleyStation::OnFrame(SimTime, const StateFrame& frame) { latest_ = frame; }

std::optional<UplinkMessage> StanleyStation::Command(SimTime now) {
  if (!latest_) return std::nullopt;
  const StateFrame& f = *latest_;
  const double v_cmd = longitudinal_.Command(now, f.x, f.y, f.speed, f.street, f.steer);
  if (!HoldsWheel(f.speed, v_cmd) || !last_steer_)
    last_steer_ = stanley_.Steer(f, longitudinal_.SteerOffset(stanley_.params().lf_m));
  return SteerCommand{now, *last_steer_, v_cmd, longitudinal_.accel_cmd()};
}

SmithStation::SmithStation(const ReferencePath* reference, const StanleyParams& stanley,
                           SmithPredictor predictor, LongitudinalOperator longitudinal)
    : reference_(reference),
      stanley_(reference, stanley),
      smith_(std::move(predictor)),
      longitudinal_(std::move(longitudinal)) {}

void SmithStation::OnFrame(SimTime, const StateFrame& frame) {
  latest_ = frame;
  smith_.OnFrame(frame);
}

std::optional<UplinkMessage> SmithStation::Command(SimTime now) {
  if (!latest_) return std::nullopt;
  smith_.Advance(now);
  const auto p = smith_.Predict(now);
  const StateFrame& shown = p ? *p : *latest_;
  double v_cmd = 0;
  if (p) {
    // The predicted street: others moved to the prediction's instant, stop lines closer by
    // the predicted ego's advance along the route.
    const auto pf = reference_->Project(Eigen::Vector2d(latest_->x, latest_->y), s_frame_hint_, 30.0);
    const auto pp = reference_->Project(Eigen::Vector2d(p->x, p->y), s_pred_hint_, 30.0);
    s_frame_hint_ = pf.s, s_pred_hint_ = pp.s;
    const StreetView street =
        PredictStreet(latest_->street, ToSeconds(p->capture_time - latest_->capture_time), pp.s - pf.s);
    v_cmd = longitudinal_.Command(now, p->x, p->y, p->speed, street, p->steer);
  } else {
    v_cmd = longitudinal_.Command(now, shown.x, shown.y, shown.speed, shown.street, shown.steer);
  }
  if (!HoldsWheel(shown.speed, v_cmd) || !last_steer_)
    last_steer_ = stanley_.Steer(shown, longitudinal_.SteerOffset(stanley_.params().lf_m));
  smith_.OnCommand(now, *last_steer_);
  return SteerCommand{now, *last_steer_, v_cmd, longitudinal_.accel_cmd()};
}

double MuConsTable::At(double s) const {
  for (const auto& r : ranges)
    if (s >= r.start_s && s < r.end_s) return r.mu_cons;
  return default_mu_cons;
}

PoseSelectorStation::PoseSelectorStation(const ReferencePath* reference, const PoseSelectorConfig& selector,
                                         MuConsTable mu_cons, LongitudinalOperator longitudinal)
    : selector_(reference, selector), mu_cons_(std::move(mu_cons)), longitudinal_(std::move(longitudinal)) {}

void PoseSelectorStation::OnFrame(SimTime, const StateFrame& frame) { latest_ = frame; }

std::optional<UplinkMessage> PoseSelectorStation::Command(SimTime now) {
  if (!latest_) return std::nullopt;
  const StateFrame& f = *latest_;
  const PathProjection delayed = selector_.Locate(f);
  const double v_cmd = longitudinal_.Command(now, f.x, f.y, f.speed, f.street, f.steer);
  PoseCommand cmd = selector_.SelectFrom(delayed, f, now, v_cmd, mu_cons_.At(delayed.s));
  // The operator's lateral nudge at the target (teleop/traffic_operator.h): the pose moves
  // sideways by it, left of the path's heading there.
  const double o = longitudinal_.LateralOffsetAt(selector_.last_target_s());
  if (o != 0.0) {
    cmd.x -= o * std::sin(cmd.yaw);
    cmd.y += o * std::cos(cmd.yaw);
  }
  return cmd;
}

}  // namespace teleopsim::teleop

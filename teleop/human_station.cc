#include "teleop/human_station.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"

namespace teleopsim::teleop {

void HumanInputParams::Validate() const {
  const auto require = [](bool ok, const char* field, const char* why) {
    if (!ok) throw InputError("", field, why);
  };
  require(steer_dead_zone >= 0 && steer_dead_zone < 0.5, "steer_dead_zone", "must be in [0, 0.5)");
  require(steer_gain > 0 && steer_gain <= 1.0, "steer_gain", "must be in (0, 1]");
  require(steer_max_rad > 0 && steer_max_rad < 1.2, "steer_max_rad", "must be in (0, 1.2)");
  require(steer_rate_max_rad_s > 0, "steer_rate_max_rad_s", "must be > 0");
  require(full_pedal_speed_mps > 0 && full_pedal_speed_mps <= 60, "full_pedal_speed_mps",
          "must be in (0, 60]");
  require(command_rate_hz > 0, "command_rate_hz", "must be > 0");
  require(brake_decel_mps2 >= 0 && brake_decel_mps2 <= 12, "brake_decel_mps2", "must be in [0, 12]");
}

HumanStation::HumanStation(Kind kind, const ReferencePath* reference, OperatorInputSource* input,
                           HumanInputParams params, std::optional<SmithPredictor> predictor,
                           MuConsTable mu_cons, SimTime tau1, double horizon_s, double wheelbase_m)
    : kind_(kind),
      reference_(reference),
      input_(input),
      params_(params),
      smith_(std::move(predictor)),
      mu_cons_(std::move(mu_cons)),
      tau1_(tau1),
      horizon_s_(horizon_s),
      wheelbase_m_(wheelbase_m) {
  TELEOPSIM_CHECK(input_ != nullptr && reference_ != nullptr, "HumanStation: an input and a reference");
  TELEOPSIM_CHECK(kind_ != Kind::kSmith || smith_.has_value(), "HumanStation: smith needs its predictor");
  params_.Validate();
  display_.uplink_nominal_ms = ToSeconds(tau1_) * 1e3;
  display_.steer_max_rad = params_.steer_max_rad;
}

double HumanStation::DeadZone(double u, double d) {
  u = std::clamp(u, -1.0, 1.0);
  const double m = std::max(0.0, std::abs(u) - d) / (1.0 - d);
  return u < 0 ? -m : m;
}

PoseCommand HumanStation::ArcPose(const StateFrame& from, double steer_rad, double wheelbase_m,
                                  double arc_m) {
  const double kappa = std::tan(steer_rad) / wheelbase_m;
  PoseCommand p;
  const double th = kappa * arc_m;
  if (std::abs(th) < 1e-9) {
    p.x = from.x + arc_m * std::cos(from.yaw);
    p.y = from.y + arc_m * std::sin(from.yaw);
  } else {
    p.x = from.x + (std::sin(from.yaw + th) - std::sin(from.yaw)) / kappa;
    p.y = from.y - (std::cos(from.yaw + th) - std::cos(from.yaw)) / kappa;
  }
  p.yaw = from.yaw + th;
  return p;
}

void HumanStation::OnFrame(SimTime now, const StateFrame& frame) {
  latest_ = frame;
  display_.latest = frame;
  display_.latest_received = now;
  if (smith_) smith_->OnFrame(frame);
}

std::optional<UplinkMessage> HumanStation::Command(SimTime now) {
  OperatorInput in = input_->Sample(now);
  if (in.end && !end_) end_ = in.end_reason.empty() ? std::string("ended at the station") : in.end_reason;
  if (in.connected != connected_) {
    events_.emplace_back(in.connected ? "device_replugged" : "device_unplugged", in.device);
    connected_ = in.connected;
  }
  display_.input = in;
  InputRecordRow row{now, in, std::nullopt};
  // The predictive display (smith): P' advanced to now, the prediction X_p(now) (the car at
  // now + tau1) and the street moved to its instant; before the command, as SmithStation does,
  // and also while unplugged (the predictor holds the last command, as the car does).
  if (smith_ && latest_) {
    smith_->Advance(now);
    if (auto p = smith_->Predict(now)) {
      const auto pf = reference_->Project(Eigen::Vector2d(latest_->x, latest_->y), s_frame_hint_, 30.0);
      const auto pp = reference_->Project(Eigen::Vector2d(p->x, p->y), s_pred_hint_, 30.0);
      s_frame_hint_ = pf.s, s_pred_hint_ = pp.s;
      p->street =
          PredictStreet(latest_->street, ToSeconds(p->capture_time - latest_->capture_time), pp.s - pf.s);
      display_.predicted = std::move(p);
    }
  }
  std::optional<UplinkMessage> out;
  // Unplugged, or before the first frame (nothing to drive from): the station sends nothing.
  if (connected_ && latest_) {
    // Steer: dead zone, gain, then the rate limit towards the target.
    const double target =
        params_.steer_gain * params_.steer_max_rad * DeadZone(in.steer, params_.steer_dead_zone);
    const double step = params_.steer_rate_max_rad_s / params_.command_rate_hz;
    steer_cmd_ += std::clamp(target - steer_cmd_, -step, step);
    // Speed: the pedals.
    const double throttle = std::clamp(in.throttle, 0.0, 1.0), brake = std::clamp(in.brake, 0.0, 1.0);
    const double v_cmd = params_.full_pedal_speed_mps * throttle * (1.0 - brake);
    const double accel = -brake * params_.brake_decel_mps2;
    display_.steer_cmd_rad = steer_cmd_;
    display_.speed_cmd_mps = v_cmd;
    switch (kind_) {
      case Kind::kSteer:
        out = SteerCommand{now, steer_cmd_, v_cmd, accel};
        break;
      case Kind::kSmith:
        smith_->OnCommand(now, steer_cmd_);
        out = SteerCommand{now, steer_cmd_, v_cmd, accel};
        break;
      case Kind::kPose: {
        const StateFrame& f = *latest_;
        const double tau2_s = ToSeconds(now - f.capture_time);
        const double arc = v_cmd * (tau2_s + ToSeconds(tau1_) + horizon_s_);
        PoseCommand p = ArcPose(f, steer_cmd_, wheelbase_m_, arc);
        p.send_time = now;
        p.speed_ref_mps = v_cmd;
        s_hint_ = reference_->Project(Eigen::Vector2d(f.x, f.y), s_hint_, 30.0).s;
        p.mu_cons = mu_cons_.At(s_hint_);
        display_.target = p;
        out = p;
        break;
      }
    }
  }
  row.sent = out;
  record_.push_back(std::move(row));
  return out;
}

std::vector<std::pair<std::string, std::string>> HumanStation::DrainEvents() {
  std::vector<std::pair<std::string, std::string>> e;
  e.swap(events_);
  return e;
}

std::optional<std::string> HumanStation::EndRequested() const { return end_; }

}  // namespace teleopsim::teleop

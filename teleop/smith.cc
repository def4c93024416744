#include "teleop/smith.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"

namespace teleopsim::teleop {

using vehicle::kBeta;
using vehicle::kPosX;
using vehicle::kPosY;
using vehicle::kSt7Size;
using vehicle::kYaw;
using vehicle::kYawRate;

void SmithConfig::Check() const {
  TELEOPSIM_CHECK(tau1 >= 0, "SmithConfig.tau1 must be >= 0");
  TELEOPSIM_CHECK(step > 0, "SmithConfig.step must be > 0");
  TELEOPSIM_CHECK(history_s * 1e6 > static_cast<double>(tau1 + step),
                  "SmithConfig.history_s must exceed tau1");
  TELEOPSIM_CHECK(mu > 0, "SmithConfig.mu must be > 0");
  TELEOPSIM_CHECK(initial_speed_mps >= 0, "SmithConfig.initial_speed_mps must be >= 0");
}

StateFrame ComposeSmithPrediction(const StateFrame& delayed, const SmithModelSample& then,
                                  const SmithModelSample& now, SmithForm form, double theta0_rad) {
  const double dxw = now.x[kPosX] - then.x[kPosX], dyw = now.x[kPosY] - then.x[kPosY];
  StateFrame p = delayed;
  if (form == SmithForm::kPaper) {
    // The change of P' in the world frame P' was aligned to.
    const double c = std::cos(theta0_rad), s = std::sin(theta0_rad);
    p.x = delayed.x + c * dxw - s * dyw;
    p.y = delayed.y + s * dxw + c * dyw;
  } else {
    // Displacement of P' from t_d to now, in P'(t_d)'s body frame, applied in the delayed
    // pose's body frame.
    const double c0 = std::cos(then.x[kYaw]), s0 = std::sin(then.x[kYaw]);
    const double dx_body = c0 * dxw + s0 * dyw, dy_body = -s0 * dxw + c0 * dyw;
    const double c = std::cos(delayed.yaw), s = std::sin(delayed.yaw);
    p.x = delayed.x + c * dx_body - s * dy_body;
    p.y = delayed.y + s * dx_body + c * dy_body;
  }
  p.yaw = delayed.yaw + (now.x[kYaw] - then.x[kYaw]);
  p.beta = delayed.beta + (now.x[kBeta] - then.x[kBeta]);
  p.yaw_rate = delayed.yaw_rate + (now.x[kYawRate] - then.x[kYawRate]);
  p.steer = delayed.steer + (now.steer - then.steer);
  return p;
}

SmithPredictor::SmithPredictor(const vehicle::SingleTrackParams& model, const vehicle::VehicleParams& vehicle,
                               SmithConfig config, SimTime t0)
    : model_(model), config_(config), servo_(vehicle), h_(ToSeconds(config.step)) {
  model_.Validate();
  config_.Check();
  const auto n =
      static_cast<std::size_t>(std::ceil(config_.history_s * 1e6 / static_cast<double>(config_.step))) + 1;
  history_.resize(n);
  history_[0].t = t0;
  count_ = 1;
}

void SmithPredictor::OnFrame(const StateFrame& frame) {
  if (!frame_ || frame.capture_time >= frame_->capture_time) frame_ = frame;
}

void SmithPredictor::OnCommand(SimTime t, double steer_cmd_rad) {
  TELEOPSIM_CHECK(t >= model_time(), "SmithPredictor::OnCommand before P' time");
  Advance(t);
  target_ = steer_cmd_rad;
}

void SmithPredictor::Step() {
  const SmithModelSample& cur = history_[Index(count_ - 1)];
  SmithModelSample next;
  next.t = cur.t + config_.step;
  const double delta0 = servo_.angle();
  servo_.StepAngle(h_, target_);
  next.steer = servo_.angle();
  const double delta_mid = 0.5 * (delta0 + next.steer);
  const double v = frame_ ? frame_->speed : config_.initial_speed_mps;
  vehicle::SingleTrack7Rk4Step<double>(model_, config_.mu, cur.x, delta_mid, v, h_, next.x);
  if (count_ < history_.size()) {
    history_[Index(count_)] = next;
    ++count_;
  } else {  // full: overwrite the oldest
    history_[head_] = next;
    head_ = (head_ + 1) % history_.size();
  }
}

void SmithPredictor::Advance(SimTime now) {
  while (model_time() + config_.step <= now) Step();
}

SmithModelSample SmithPredictor::ModelAt(SimTime t) {
  const SmithModelSample& oldest = history_[Index(0)];
  const SmithModelSample& newest = history_[Index(count_ - 1)];
  if (t >= newest.t) return newest;
  if (t < oldest.t) {
    ++clamps_;
    return oldest;
  }
  const SimTime rel = t - oldest.t;
  const auto k = static_cast<std::size_t>(rel / config_.step);
  const SmithModelSample& a = history_[Index(k)];
  const SimTime rem = rel - static_cast<SimTime>(k) * config_.step;
  if (rem == 0) return a;  // on the grid: exact
  const SmithModelSample& b = history_[Index(k + 1)];
  const double w = static_cast<double>(rem) / static_cast<double>(config_.step);
  SmithModelSample out;
  out.t = t;
  for (int i = 0; i < kSt7Size; ++i) out.x[i] = a.x[i] + w * (b.x[i] - a.x[i]);
  out.steer = a.steer + w * (b.steer - a.steer);
  return out;
}

std::optional<StateFrame> SmithPredictor::Predict(SimTime now) {
  if (!frame_) return std::nullopt;
  Advance(now);
  const SmithModelSample then = ModelAt(frame_->capture_time - config_.tau1);
  const SmithModelSample cur = ModelAt(now);
  if (!theta0_) theta0_ = frame_->yaw - then.x[kYaw];
  StateFrame p = ComposeSmithPrediction(*frame_, then, cur, config_.form, *theta0_);
  p.capture_time = now + config_.tau1;
  return p;
}

}  // namespace teleopsim::teleop

#include "teleop/station.h"

#include <utility>

#include "common/errors.h"

namespace teleopsim::teleop {

StanleyStation::StanleyStation(const ReferencePath* reference, const StanleyParams& stanley, double v_ref_mps)
    : stanley_(reference, stanley), v_ref_mps_(v_ref_mps) {}

void StanleyStation::OnFrame(SimTime, const StateFrame& frame) { latest_ = frame; }

std::optional<UplinkMessage> StanleyStation::Command(SimTime now) {
  if (!latest_) return std::nullopt;
  return SteerCommand{now, stanley_.Steer(*latest_), v_ref_mps_};
}

SmithStation::SmithStation(const ReferencePath* reference, const StanleyParams& stanley,
                           SmithPredictor predictor, double v_ref_mps)
    : stanley_(reference, stanley), smith_(std::move(predictor)), v_ref_mps_(v_ref_mps) {}

void SmithStation::OnFrame(SimTime, const StateFrame& frame) {
  latest_ = frame;
  smith_.OnFrame(frame);
}

std::optional<UplinkMessage> SmithStation::Command(SimTime now) {
  if (!latest_) return std::nullopt;
  smith_.Advance(now);
  const auto p = smith_.Predict(now);
  const double steer = p ? stanley_.Steer(*p) : stanley_.Steer(*latest_);
  smith_.OnCommand(now, steer);
  return SteerCommand{now, steer, v_ref_mps_};
}

double MuConsTable::At(double s) const {
  for (const auto& r : ranges)
    if (s >= r.start_s && s < r.end_s) return r.mu_cons;
  return default_mu_cons;
}

PoseSelectorStation::PoseSelectorStation(const ReferencePath* reference, const PoseSelectorConfig& selector,
                                         MuConsTable mu_cons, double v_ref_mps)
    : selector_(reference, selector), mu_cons_(std::move(mu_cons)), v_ref_mps_(v_ref_mps) {}

void PoseSelectorStation::OnFrame(SimTime, const StateFrame& frame) { latest_ = frame; }

std::optional<UplinkMessage> PoseSelectorStation::Command(SimTime now) {
  if (!latest_) return std::nullopt;
  const PathProjection delayed = selector_.Locate(*latest_);
  return selector_.SelectFrom(delayed, *latest_, now, v_ref_mps_, mu_cons_.At(delayed.s));
}

}  // namespace teleopsim::teleop

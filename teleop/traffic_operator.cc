#include "teleop/traffic_operator.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"

namespace teleopsim::teleop {

void TrafficOperatorParams::Validate() const {
  auto require = [](bool ok, const char* field, const char* msg) {
    if (!ok) throw InputError("operator", field, msg);
  };
  require(time_headway_s >= 0, "time_headway_s", "must be >= 0");
  require(jam_distance_m >= 0 && stop_line_jam_m >= 0, "jam_distance_m", "must be >= 0");
  require(max_accel_mps2 > 0 && comfort_decel_mps2 > 0, "max_accel_mps2", "accelerations must be > 0");
  require(max_decel_mps2 >= comfort_decel_mps2, "max_decel_mps2", "must be >= comfort_decel_mps2");
  require(delta > 0, "delta", "must be > 0");
  require(reaction_s >= 0 && reaction_s <= 3.0, "reaction_s", "must be in [0, 3] s");
  require(critical_gap_s >= 0, "critical_gap_s", "must be >= 0");
  require(corridor.half_width_m > 0 && corridor.range_m > 0, "corridor", "half width and range must be > 0");
}

const char* ReasonName(LongitudinalReason r) {
  switch (r) {
    case LongitudinalReason::kCruise:
      return "cruise";
    case LongitudinalReason::kFree:
      return "free";
    case LongitudinalReason::kLeader:
      return "leader";
    case LongitudinalReason::kRed:
      return "red";
    case LongitudinalReason::kAmber:
      return "amber";
    case LongitudinalReason::kYield:
      return "yield";
  }
  return "?";
}

LongitudinalOperator::LongitudinalOperator(const ReferencePath* path, TrafficOperatorParams params,
                                           double v0_mps, double cg_to_front_m, double command_period_s)
    : path_(path),
      p_(params),
      v0_(v0_mps),
      cg_to_front_(cg_to_front_m),
      dt_(command_period_s),
      v_cmd_(v0_mps) {}

double LongitudinalOperator::IdmAccel(double v, double s, double v_l, double s0) const {
  const double a = p_.max_accel_mps2, b = p_.comfort_decel_mps2;
  const double free = 1.0 - std::pow(std::max(0.0, v) / v0_, p_.delta);
  const double s_star = s0 + std::max(0.0, v * p_.time_headway_s + v * (v - v_l) / (2.0 * std::sqrt(a * b)));
  const double gap = std::max(s, 0.1);  // at or past the obstacle: as close as it gets
  return a * (free - (s_star / gap) * (s_star / gap));
}

double LongitudinalOperator::Command(SimTime now, double x, double y, double v, const StreetView& street) {
  if (p_.law == Longitudinal::kCruise) {
    reason_ = LongitudinalReason::kCruise;
    return v_cmd_ = v0_;
  }
  const PathProjection pr = path_->Project(Eigen::Vector2d(x, y), s_hint_, 30.0);
  s_hint_ = pr.s;

  double a = p_.max_accel_mps2 * (1.0 - std::pow(std::max(0.0, v) / v0_, p_.delta));
  LongitudinalReason why = LongitudinalReason::kFree;
  const auto consider = [&](double accel, LongitudinalReason r) {
    if (accel < a) a = accel, why = r;
  };
  // At rest close behind a standing obstacle: hold (the IDM alone would creep up to it, and
  // with the reaction time overshoot its jam distance).
  const auto obstacle = [&](double gap, double v_l, double s0, LongitudinalReason r) {
    if (v < p_.hold_speed_mps && v_l < p_.hold_speed_mps && gap < s0 + p_.hold_gap_m)
      consider(-p_.comfort_decel_mps2, r);
    else
      consider(IdmAccel(v, gap, v_l, s0), r);
  };
  leader_ = LeaderInCorridor(*path_, pr.s, cg_to_front_, street.users, p_.corridor);
  if (leader_) obstacle(leader_->gap_m, leader_->speed_mps, p_.jam_distance_m, LongitudinalReason::kLeader);

  if (street.signal && street.signal->distance_m >= 0) {
    const SignalAhead& sig = *street.signal;
    if (sig.IsAmber()) {
      if (amber_tls_ != sig.tls_id) {  // the amber just showed: decide once
        amber_tls_ = sig.tls_id;
        amber_stop_ = v * v / (2.0 * p_.comfort_decel_mps2) <= sig.distance_m;
      }
      if (amber_stop_) obstacle(sig.distance_m, 0.0, p_.stop_line_jam_m, LongitudinalReason::kAmber);
    } else {
      amber_tls_.clear();
      if (sig.IsRed()) obstacle(sig.distance_m, 0.0, p_.stop_line_jam_m, LongitudinalReason::kRed);
    }
  } else {
    amber_tls_.clear();
  }

  if (street.yield) {
    bool conflict = false;
    for (const auto& f : street.yield->foes) {
      if (f.in_junction || f.distance_m < p_.foe_near_m ||
          f.distance_m < p_.critical_gap_s * std::max(f.speed_mps, 0.0)) {
        conflict = true;
        break;
      }
    }
    if (conflict) obstacle(street.yield->distance_m, 0.0, p_.stop_line_jam_m, LongitudinalReason::kYield);
  }

  a = std::clamp(a, -p_.max_decel_mps2, p_.max_accel_mps2);
  decisions_.push_back({now, a, why});
  // Apply the newest decision taken at least T_r ago (none yet: keep the last applied).
  const SimTime due = now - FromSeconds(p_.reaction_s);
  while (!decisions_.empty() && decisions_.front().t <= due) {
    applied_accel_ = decisions_.front().accel;
    reason_ = decisions_.front().reason;
    decisions_.pop_front();
  }
  v_cmd_ = std::clamp(v_cmd_ + applied_accel_ * dt_, 0.0, std::min(v0_, v + p_.command_band_mps));
  return v_cmd_;
}

}  // namespace teleopsim::teleop

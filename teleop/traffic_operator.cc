#include "teleop/traffic_operator.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
  require(curve_lateral_accel_mps2 >= 0, "curve_lateral_accel_mps2", "must be >= 0 (0: no curve limit)");
  require(wheelbase_m >= 0 && steer_rate_max_rad_s >= 0 && steer_rate_share > 0 && steer_rate_share <= 1,
          "steer_rate_share", "must be in (0, 1]");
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
    case LongitudinalReason::kCurve:
      return "curve";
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
      v_cmd_(v0_mps) {
  if (p_.law == Longitudinal::kTraffic && p_.curve_lateral_accel_mps2 > 0 && path_ != nullptr) {
    const auto& q = path_->Samples();
    curve_speed_.reserve(q.size());
    const double rate = p_.steer_rate_share * p_.steer_rate_max_rad_s;
    for (std::size_t k = 0; k < q.size(); ++k) {
      double v = std::sqrt(p_.curve_lateral_accel_mps2 / std::max(std::abs(q[k].curvature), 1e-6));
      if (rate > 0 && p_.wheelbase_m > 0 && q.size() > 2) {
        const std::size_t a = k == 0 ? 0 : k - 1, b = std::min(k + 1, q.size() - 1);
        const double dkds = std::abs(q[b].curvature - q[a].curvature) / std::max(q[b].s - q[a].s, 1e-9);
        v = std::min(v, rate / (p_.wheelbase_m * std::max(dkds, 1e-9)));
      }
      curve_speed_.push_back(v);
    }
  }
}

double LongitudinalOperator::CurveBraking(double s, double v) const {
  if (curve_speed_.empty()) return std::numeric_limits<double>::infinity();
  const auto& q = path_->Samples();
  const double preview = v0_ * v0_ / (2.0 * p_.comfort_decel_mps2) + 20.0;
  auto k = static_cast<std::size_t>(
      std::lower_bound(q.begin(), q.end(), s, [](const PathSample& a, double x) { return a.s < x; }) -
      q.begin());
  double a = std::numeric_limits<double>::infinity();
  for (; k < q.size() && q[k].s <= s + preview; ++k) {
    const double vc = curve_speed_[k];
    if (v <= vc) continue;
    a = std::min(a, (vc * vc - v * v) / (2.0 * std::max(q[k].s - s, 1.0)));
  }
  return a;
}

double LongitudinalOperator::DesiredSpeed(double s) const {
  if (curve_speed_.empty()) return v0_;
  const auto& q = path_->Samples();
  const double preview = v0_ * v0_ / (2.0 * p_.comfort_decel_mps2) + 20.0;
  auto k = static_cast<std::size_t>(
      std::lower_bound(q.begin(), q.end(), s, [](const PathSample& a, double v) { return a.s < v; }) -
      q.begin());
  double v = v0_;
  for (; k < q.size() && q[k].s <= s + preview; ++k) {
    const double d = std::max(0.0, q[k].s - s);
    v = std::min(v, std::sqrt(curve_speed_[k] * curve_speed_[k] + 2.0 * p_.comfort_decel_mps2 * d));
  }
  return v;
}

double LongitudinalOperator::LateralOffsetAt(double s) const {
  if (!nudge_) return 0.0;
  const Nudge& n = *nudge_;
  double r = 1.0;
  if (s < n.s_in) r = n.s_in > n.s_from ? std::clamp((s - n.s_from) / (n.s_in - n.s_from), 0.0, 1.0) : 1.0;
  if (s > n.s_out) r = std::clamp(1.0 - (s - n.s_out) / p_.nudge_ramp_m, 0.0, 1.0);
  return n.offset_m * r;
}

double LongitudinalOperator::IdmAccel(double v, double s, double v_l, double s0) const {
  const double a = p_.max_accel_mps2, b = p_.comfort_decel_mps2;
  const double free = 1.0 - std::pow(std::max(0.0, v) / v0_, p_.delta);
  const double s_star = s0 + std::max(0.0, v * p_.time_headway_s + v * (v - v_l) / (2.0 * std::sqrt(a * b)));
  const double gap = std::max(s, 0.1);  // at or past the obstacle: as close as it gets
  return a * (free - (s_star / gap) * (s_star / gap));
}

double LongitudinalOperator::Command(SimTime now, double x, double y, double v, const StreetView& street,
                                     double steer_rad) {
  if (p_.law == Longitudinal::kCruise) {
    reason_ = LongitudinalReason::kCruise;
    return v_cmd_ = v0_;
  }
  const PathProjection pr = path_->Project(Eigen::Vector2d(x, y), s_hint_, 30.0);
  s_hint_ = pr.s;

  double v_desired = DesiredSpeed(pr.s);
  if (!curve_speed_.empty() && p_.wheelbase_m > 0 && p_.steer_rate_max_rad_s > 0) {
    // The steer to give back: the wheel against the reference's steady-state angle here.
    const double e = std::abs(steer_rad - std::atan(p_.wheelbase_m * pr.curvature));
    if (e > p_.unwind_tolerance_rad)
      v_desired =
          std::min(v_desired, std::max(p_.unwind_min_mps, p_.steer_rate_share * p_.steer_rate_max_rad_s *
                                                              p_.unwind_distance_m / e));
  }
  double a = p_.max_accel_mps2 * (1.0 - std::pow(std::max(0.0, v) / v_desired, p_.delta));
  LongitudinalReason why = v_desired < v0_ ? LongitudinalReason::kCurve : LongitudinalReason::kFree;
  const auto consider = [&](double accel, LongitudinalReason r) {
    if (accel < a) a = accel, why = r;
  };
  consider(CurveBraking(pr.s, v), LongitudinalReason::kCurve);
  // At rest close behind a standing obstacle: hold (the IDM alone would creep up to it, and
  // with the reaction time overshoot its jam distance).
  const auto obstacle = [&](double gap, double v_l, double s0, LongitudinalReason r) {
    if (v < p_.hold_speed_mps && v_l < p_.hold_speed_mps && gap < s0 + p_.hold_gap_m)
      consider(-p_.comfort_decel_mps2, r);
    else
      consider(IdmAccel(v, gap, v_l, s0), r);
  };
  const double front_s = pr.s + cg_to_front_;
  if (nudge_ && front_s > nudge_->s_out + p_.nudge_ramp_m) nudge_.reset();
  CorridorConfig band = p_.corridor;
  // While a nudge holds, the corridor is where the ego is steering to: the shifted band (then
  // ramped back with the steered line).
  band.centre_offset_m = !nudge_                   ? 0.0
                         : front_s < nudge_->s_out ? nudge_->offset_m
                                                   : LateralOffsetAt(front_s);
  leader_ = LeaderInCorridor(*path_, pr.s, cg_to_front_, street.users, band);
  if (leader_ && p_.max_nudge_m > 0 && std::abs(leader_->speed_mps) < p_.hold_speed_mps &&
      leader_->gap_m < p_.nudge_range_m && !(nudge_ && nudge_->id == leader_->id)) {
    // Pass a standing car that reaches into the corridor from one side (see the header).
    const double w = p_.corridor.half_width_m, centre = band.centre_offset_m;
    std::optional<double> o;
    constexpr double kSpare = 0.05;  // [m] beyond the corridor's edge, so it is outside the shifted band
    if (leader_->lat_min_m > centre) o = leader_->lat_min_m - w - kSpare;
    if (leader_->lat_max_m < centre) o = leader_->lat_max_m + w + kSpare;
    if (o && std::abs(*o) <= p_.max_nudge_m) {
      CorridorConfig shifted = p_.corridor;
      shifted.centre_offset_m = *o;
      const auto other = LeaderInCorridor(*path_, pr.s, cg_to_front_, street.users, shifted);
      if (!other || (other->id != leader_->id && other->gap_m > leader_->gap_m)) {
        const double s_in = leader_->s_rear_m - 0.5;
        nudge_ = Nudge{leader_->id, *o, std::min(front_s, s_in - p_.nudge_ramp_m), s_in,
                       leader_->s_far_m + p_.ego_length_m};
        leader_ = other;
      }
    }
  }
  // The standstill distance is kept to the room the leader drives off into (teleop/corridor.h):
  // the same as its rear for a car ahead in the ego's direction, a car length more for one
  // standing across the path and facing the ego.
  if (leader_)
    obstacle(leader_->clearance_gap_m, leader_->speed_mps, p_.jam_distance_m, LongitudinalReason::kLeader);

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

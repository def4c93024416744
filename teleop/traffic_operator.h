#pragma once
// LongitudinalOperator: the speed the operator commands, from what the station shows it
// (docs/operators.md, "Driving in traffic"). Two laws, chosen by the scenario
// (operator.longitudinal):
//
//   cruise   v_cmd = V_ref, always (the paper's operator; the paper track keeps it).
//   traffic  the Intelligent Driver Model (Treiber, Hennecke & Helbing, Phys. Rev. E 62, 1805,
//            2000) against the nearest of these obstacles, each a gap s ahead of the front
//            bumper with a speed v_l along the path:
//              - the leader in the path corridor (teleop/corridor.h), jam distance s0;
//              - the stop line of a red signal (state r or u) at distance d >= 0, v_l = 0,
//                jam distance s0_stop;
//              - the stop line of an amber signal if the car can stop comfortably,
//                v^2 / (2 b) <= d; the decision is taken when the amber first shows and
//                kept while it lasts;
//              - the stop line of a minor link (no priority: YieldAhead) while a foe
//                conflicts: it is in the junction, within foe_near_m of it, or reaches it
//                within the critical gap t_c (distance / speed < t_c).
//            - a curve ahead (curve_lateral_accel_mps2 > 0): the desired speed is
//              v0' = min(v0, min_k sqrt(v_c,k^2 + 2 b d_k)) over the path samples k within
//              v0^2 / (2 b) + 20 m ahead of the CG, v_c,k = min(sqrt(a_lat / |kappa_k|),
//              share * steer_rate_max / (L |kappa'_k|)) the speed at which the reference's
//              curvature gives the lateral acceleration a_lat and its curvature rate a share
//              of the steer-rate limit, d_k the distance to that sample: the operator brakes comfortably into
//              a turn it sees and takes it at a_lat at most (a person reads the bend from the view); with the
//              IDM's soft free term alone the car would still enter a bend ~1.35 v_c fast, so the curve is
//              also an obstacle: the constant deceleration (v_c,k^2 - v^2) / (2 d_k) that reaches v_c,k at
//              sample k (CurveBraking);
//              with the curve speed on, also the steer the car has to give back: when the
//              road-wheel angle in the frame differs from the reference's steady-state
//              angle atan(L kappa(s)) by e > unwind_tolerance_rad (after a corner taken
//              wide, at full lock), v0' <= max(unwind_min_mps, share * steer_rate_max *
//              unwind_distance_m / e): the wheel is unwound within unwind_distance_m instead
//              of the car accelerating out of the corner still turning (measured: overshoot
//              of 1.7 m and a weave off the road after 7 m corners, docs/operators.md);
//            a_free = a [1 - (v / v0')^delta],
//            a_k    = a [1 - (v / v0)^delta - (s*_k / s_k)^2],
//            s*_k   = s0_k + max(0, v T + v (v - v_l) / (2 sqrt(a b))),
//            a_IDM  = min(a_free, min_k a_k), clamped to [-max_decel, a];
//            hold: seen at rest (v < hold_speed) within s0_k + hold_gap of an obstacle that
//            stands (v_l < hold_speed), a_k = -b (the IDM alone creeps up to it);
//            v the ego speed as the station sees it (the frame's, or the Smith prediction's).
//            Reaction time T_r: the acceleration decided at t is applied from t + T_r on
//            (a FIFO of decisions); v_cmd integrates it over the command period,
//            v_cmd <- clamp(v_cmd + a_IDM(t - T_r) dt, 0, min(v0, v + dv)),
//            v_cmd(0) = the start speed, sent with a_IDM(t - T_r) as the acceleration
//            feed-forward of the car's cruise PI (the pedal; SteerCommand::accel_mps2). The
//            command stays at most dv (command_band_mps) above the speed the operator sees
//            instead of winding up while the car lags (without the band, slow approaches to a
//            red light crept over the stop line).
//            Lateral nudge (max_nudge_m > 0): a leader that stands (|v_l| < hold_speed) within
//            nudge_range_m and lies wholly on one side of the corridor's centre is passed the
//            way a person squeezes past a car whose nose pokes into their lane: the steered
//            line shifts away from it by the missing clearance, o = lat_min - w (it is on the
//            left) or lat_max + w (on the right), w the corridor half width, if |o| <=
//            max_nudge_m and the corridor shifted by o holds no leader nearer than it; the
//            shift ramps in over nudge_ramp_m before the car's rearmost corner, holds until the
//            ego's rear has passed its farthest corner and ramps out (LateralOffsetAt). While it
//            holds, the corridor is tested on the shifted band.
// Parameters (TrafficOperatorParams) and their sources are in docs/operators.md.
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "common/choices.h"
#include "common/sim_time.h"
#include "teleop/corridor.h"
#include "teleop/path.h"
#include "teleop/street.h"

namespace teleopsim::teleop {

struct TrafficOperatorParams {
  Longitudinal law = Longitudinal::kCruise;
  // IDM, Treiber, Hennecke & Helbing 2000, Table 1 (v0 is the scenario's V_ref).
  double time_headway_s = 1.6;       // T
  double jam_distance_m = 2.0;       // s0 (to a leader)
  double max_accel_mps2 = 0.73;      // a
  double comfort_decel_mps2 = 1.67;  // b
  double delta = 4.0;
  double stop_line_jam_m = 1.0;  // s0 to a stop line: the car stops about 1 m before it
  double max_decel_mps2 = 8.0;   // the operator's emergency braking (full pedal)
  // Hold at rest: seen at rest (v < hold_speed) within s0 + hold_gap of a standing obstacle
  // (a stopped leader, a stop line it stops for), the operator commands -b (it brakes
  // gently to rest and stays there).
  double hold_speed_mps = 0.3, hold_gap_m = 5.0;
  double reaction_s = 0.7;
  double command_band_mps =
      1.0;  // dv: |v_cmd - v_seen| <= dv       // T_r (Green 2000: expected-event brake reaction)
  // Gap acceptance at minor links: HCM 2010 base critical headway, minor-street through
  // movement across a two-lane major street.
  double critical_gap_s = 6.5;
  // Curve speed: the lateral acceleration the operator accepts in turns; 0 (the default,
  // so the hand-built scenarios keep their measured results) turns it off. `scenario init`
  // writes 2.5 m/s^2 (~0.25 g): drivers' comfortable lateral acceleration at urban speeds is
  // about 0.2-0.35 g (Xu et al., "Establishing style-oriented driver models", 2015).
  double curve_lateral_accel_mps2 = 0.0;
  // ... and the steer rate a bend asks for: following curvature kappa(s) at speed v turns the
  // road wheels at L kappa' v, so v_c,k <= steer_rate_share * steer_rate_max / (L |kappa'_k|)
  // (a tight turn without a transition curve is taken slowly enough to build up the steer).
  // Set by the mode factory from the vehicle (0: no limit); the share leaves the rest of the
  // rate to the feedback.
  double wheelbase_m = 0, steer_rate_max_rad_s = 0;
  double steer_rate_share = 0.7;
  // The steer to give back (see the class comment): tolerance, distance, lowest speed.
  double unwind_tolerance_rad = 0.05, unwind_distance_m = 5.0, unwind_min_mps = 1.0;
  double foe_near_m = 10.0;
  double corridor_margin_m = 0.3;  // corridor half width = ego half width + this
  // Lateral nudge past a standing car that reaches into the corridor from one side (see the
  // class comment): at most this far [m] (0: off), decided when it stands within nudge_range_m
  // of the front bumper; ramped in and out over nudge_ramp_m of path.
  double max_nudge_m = 0.5, nudge_range_m = 10.0, nudge_ramp_m = 3.0;
  double ego_length_m = 3.9;  // the nudge is held until the ego's rear has passed [m]
  CorridorConfig corridor;    // half_width_m set by the mode factory from the ego's width
  void Validate() const;      // throws InputError("operator", field, ...)
};

// Why the operator commands what it commands (diagnostics and tests).
enum class LongitudinalReason { kCruise, kFree, kLeader, kRed, kAmber, kYield, kCurve };
const char* ReasonName(LongitudinalReason r);

class LongitudinalOperator {
 public:
  LongitudinalOperator(const ReferencePath* path, TrafficOperatorParams params, double v0_mps,
                       double cg_to_front_m, double command_period_s);

  // The commanded speed at a command instant, from the station's estimate of the ego (CG
  // position, speed) and the street in the same instant.
  // steer_rad: the road-wheel angle in the frame (the steer to give back; 0 if unknown).
  double Command(SimTime now, double x, double y, double speed_mps, const StreetView& street,
                 double steer_rad = 0.0);

  double v_cmd() const { return v_cmd_; }
  // The acceleration applied with v_cmd (the pedal, a_IDM(t - T_r)); 0 with cruise.
  double accel_cmd() const { return applied_accel_; }
  LongitudinalReason reason() const { return reason_; }
  const std::optional<PathLeader>& leader() const { return leader_; }
  // The lateral nudge at path arc length s (left +; 0 without one), and at the front axle of the
  // last Command's ego (lf_m ahead of its CG): the stations steer along the reference shifted
  // by it (teleop/station.h).
  double LateralOffsetAt(double s) const;
  double SteerOffset(double lf_m) const { return LateralOffsetAt(s_hint_ + lf_m); }
  // IDM acceleration for gap s to an obstacle at speed v_l, jam distance s0 (exposed for tests).
  double IdmAccel(double v, double s, double v_l, double s0) const;
  // The desired speed v0' at arc length s with the curves ahead (= v0 without a curve limit).
  double DesiredSpeed(double s) const;
  // The constant deceleration that brings speed v down to v_c,k at every sample k ahead,
  // min over k of (v_c,k^2 - v^2) / (2 max(d_k, 1 m)) where v > v_c,k; +inf if none.
  double CurveBraking(double s, double v) const;

 private:
  const ReferencePath* path_;
  TrafficOperatorParams p_;
  double v0_, cg_to_front_, dt_;
  double v_cmd_;
  std::vector<double> curve_speed_;  // v_c at each path sample [m/s] (empty: no curve limit)
  double s_hint_ = std::numeric_limits<double>::quiet_NaN();
  struct Decision {
    SimTime t;
    double accel;
    LongitudinalReason reason;
  };
  std::deque<Decision> decisions_;
  double applied_accel_ = 0;
  LongitudinalReason reason_ = LongitudinalReason::kCruise;
  std::optional<PathLeader> leader_;
  struct Nudge {
    std::string id;                          // the standing car it passes
    double offset_m = 0;                     // left +
    double s_from = 0, s_in = 0, s_out = 0;  // ramp in from s_from to s_in, hold to s_out, ramp out
  };
  std::optional<Nudge> nudge_;
  std::string amber_tls_;  // the amber being decided on
  bool amber_stop_ = false;
};

}  // namespace teleopsim::teleop

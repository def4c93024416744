#pragma once
// SmithPredictor: the control-station state predictor of the smith mode (paper Section II-B,
// eqs. smith1-smith4; O. J. Smith 1957), for a variable, time-stamped downlink delay tau2
// and a known constant uplink delay tau1. docs/operators.md derives it.
//
// Inputs:
//   OnFrame(frame)        the latest downlink frame X(t_c), captured at t_c (its stamp);
//   OnCommand(t, delta)   the steer command the operator sends at t (the same value goes up
//                         the uplink);
//   Advance(now)          integrates P' up to `now`.
// Output:
//   Predict(now) -> X_p   the predicted vehicle state; with P' = P it is the state the car
//                         will have at now + tau1, when the command sent now is applied.
// State:
//   P': the 7-state single-track model [beta, yaw_rate, yaw, Fy_F, Fy_R, x, y] (paper eq.
//   statesDot, first seven rows, a = 0) in its own world frame, started at rest at the
//   origin; its steer angle delta' from a copy of the vehicle's steer servo
//   (vehicle::SteerActuator: |delta| <= 25 deg, |delta_dot| <= 10 deg/s, servo gain) driven
//   by the operator's commands, so P' sees the steer the car will see; its speed V' = the
//   speed of the latest frame (a = 0 between frames; initial_speed_mps before the first
//   one). A ring buffer of P' samples every
//   `step` over the last `history_s`; the latest frame.
// Equations:
//   P' step [t_k, t_k + h): delta' from the servo (target = last command sent at or before
//     t_k), then one RK4 step of P' with delta held at (delta'_k + delta'_{k+1}) / 2 and V'.
//   tau2 = now - t_c (known from the stamp), t_d = now - tau1 - tau2 = t_c - tau1.
//   eq. smith3  X_p = X_delayed + P'(now) - P'(t_d) (the paper's P' delta (1 - e^{-(tau1 +
//     tau2) s}) + X_delayed), in one of two forms (SmithConfig::form):
//     paper: the change of P' added to the delayed state as numbers, P' running in
//       the vehicle's world frame: P' is aligned once, at the first prediction, by the fixed
//       rotation theta0 = psi(t_c,0) - psi'(t_c,0 - tau1) of the frame then held (as if P'
//       had started at the car's pose), and
//       p_p = p(t_c) + R(theta0) (p'(now) - p'(t_d)),  psi_p = psi(t_c) + psi'(now) - psi'(t_d);
//     se2 (default): the pose part as SE(2) composition (the displacement in the frames it belongs to):
//       dp   = R(-psi'(t_d)) (p'(now) - p'(t_d))     displacement in P'(t_d)'s body frame
//       p_p  = p(t_c) + R(psi(t_c)) dp,  psi_p = psi(t_c) + psi'(now) - psi'(t_d).
//     The two differ when P' drifts in heading from the car (a model mismatch): the paper's
//     form then turns the predicted displacement by the drift psi(t_c) - psi'(t_d) - theta0,
//     the se2 form does not.
//     beta, yaw_rate and steer: X_delayed + [P'(now) - P'(t_d)] (the Smith correction; with
//     P' = P it equals P'(now)); speed: the received speed (a = 0 in P').
//   P'(t) between buffer samples is interpolated linearly; t_d older than the buffer is
//   clamped to the oldest sample and counted (history_clamps()).
//   eq. smith4: if P' = P (same model, same servo, same initial dynamic state), then
//   P(t + tau1) = G P'(t) for a fixed rigid motion G, hence X_p(now) = X(now + tau1) exactly:
//   the operator steers the undelayed loop, shifted by tau1 (eq. smith2).
// Call order per station tick: OnFrame for each received frame, Advance(now), Predict(now),
// operator, OnCommand(now, delta).
#include <optional>
#include <vector>

#include "common/sim_time.h"
#include "teleop/messages.h"
#include "vehicle/actuators.h"
#include "vehicle/params.h"
#include "vehicle/single_track.h"

namespace teleopsim::teleop {

enum class SmithForm { kPaper, kSe2 };

struct SmithConfig {
  SmithForm form = SmithForm::kSe2;  // eq. smith3's pose part (see the class comment)
  SimTime tau1 = 60'000;             // known constant uplink delay [us] (paper: 60 ms)
  SimTime step = kPlantTick;         // P' integration step [us] (RK4); divides the caller's ticks
  double history_s = 5.0;            // ring buffer length [s]; must exceed tau1 + max tau2
  double mu = 1.0;                   // friction P' assumes (enters only zeta, ~1 at a = 0)
  // V' before the first frame arrives [m/s]: the car's known start speed (e.g. when a run
  // starts at V_ref), so that P' does not stand still while the car moves.
  double initial_speed_mps = 0.0;
  void Check() const;  // programmer check (aborts)
};

// One sample of P' (world frame of P').
struct SmithModelSample {
  SimTime t = 0;
  double x[vehicle::kSt7Size] = {0, 0, 0, 0, 0, 0, 0};  // indexed by vehicle::St9 (first 7)
  double steer = 0;                                     // delta' [rad]
};

// Eq. smith3 (see the class comment): the prediction from the delayed frame and P' at t_d
// (`then`) and at now (`now`); theta0_rad, P's alignment with the world, matters for kPaper.
StateFrame ComposeSmithPrediction(const StateFrame& delayed, const SmithModelSample& then,
                                  const SmithModelSample& now, SmithForm form = SmithForm::kSe2,
                                  double theta0_rad = 0.0);

class SmithPredictor {
 public:
  // `model` is P' (paper Table I by default); `vehicle` gives the steer servo of the car.
  SmithPredictor(const vehicle::SingleTrackParams& model, const vehicle::VehicleParams& vehicle,
                 SmithConfig config, SimTime t0 = 0);

  // Keeps the frame if it is not older than the one held (the FIFO channel delivers in order).
  void OnFrame(const StateFrame& frame);
  // Integrates P' to t first; t must not be before P's time.
  void OnCommand(SimTime t, double steer_cmd_rad);
  // Integrates P' in whole steps up to the last step time <= now.
  void Advance(SimTime now);
  // X_p(now); nullopt before the first frame. capture_time of the result is now + tau1.
  std::optional<StateFrame> Predict(SimTime now);

  SimTime model_time() const { return history_[Index(count_ - 1)].t; }
  const SmithModelSample& model_now() const { return history_[Index(count_ - 1)]; }
  // P' at time t (interpolated, clamped to the buffer).
  SmithModelSample ModelAt(SimTime t);
  std::uint64_t history_clamps() const { return clamps_; }
  const std::optional<StateFrame>& last_frame() const { return frame_; }

 private:
  std::size_t Index(std::size_t i) const { return (head_ + i) % history_.size(); }
  void Step();

  vehicle::SingleTrackParams model_;
  SmithConfig config_;
  vehicle::SteerActuator servo_;
  double h_;           // step [s]
  double target_ = 0;  // last steer command [rad]
  std::optional<StateFrame> frame_;
  std::vector<SmithModelSample> history_;  // ring buffer, oldest at head_
  std::size_t head_ = 0, count_ = 0;
  std::uint64_t clamps_ = 0;
  std::optional<double> theta0_;  // kPaper: P's alignment, fixed at the first prediction
};

}  // namespace teleopsim::teleop

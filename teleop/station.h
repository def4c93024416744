#pragma once
// Station: the control station of one mode, a block of the loop's diagram
// (docs/architecture.md, "The loop as a diagram"). It has two ports and nothing else:
//
//   Input  (downlink): every StateFrame the downlink delivers, oldest first: OnFrame(now, f).
//   Output (uplink):   on the command schedule, Command(now) -> the message to send, or
//                      nothing while no frame has arrived.
//
// A station works only from what arrived on the downlink and from what it was built with
// (the reference path of the route, the section table, its own vehicle model and the
// uplink's nominal delay). It never sees the vehicle's true state: in nodelay the downlink
// has zero delay, so the frames it receives are the true state at capture time.
//
// Implementations, one per way of driving (made by the mode factory, src/sim/modes.h):
//   StanleyStation       nodelay, delayed: Stanley on the latest frame (paper eq. stanley).
//   SmithStation         smith: Stanley on the Smith-predicted state (eqs. smith1-smith4).
//   PoseSelectorStation  srpt: the look-ahead reference pose with V_ref and mu_cons.
// Each also commands a speed through its LongitudinalOperator (teleop/traffic_operator.h):
// V_ref with operator.longitudinal = cruise, the IDM in traffic on the street it sees with
// traffic: the latest frame's (nodelay, delayed, srpt) or the Smith-predicted street (smith,
// PredictStreet below).
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/sim_time.h"
#include "teleop/messages.h"
#include "teleop/path.h"
#include "teleop/pose_selector.h"
#include "teleop/smith.h"
#include "teleop/stanley.h"
#include "teleop/traffic_operator.h"

namespace teleopsim::teleop {

// The street of a frame moved to the instant of a prediction (smith mode's predictive
// display): every road user advanced at its own speed and heading over dt = predicted time -
// capture time (constant velocity), and the stop-line distances of the signal and the yield
// junction reduced by ds, the predicted ego's advance along the route since the frame; the
// yield foes' distances to the junction reduced by their speed times dt. Signal states are
// shown as captured (the station cannot know the next phase).
StreetView PredictStreet(const StreetView& captured, double dt_s, double ds_m);

// The Stanley operators hold the wheel while the car stands: when the speed they see and the
// speed they command are both below kWheelHoldSpeedMps, the last steer command is sent again
// (Stanley's atan(k e / V_floor) would otherwise swing the wheel from lock to lock at rest on a
// small error, and the car would start off with the wheel at a lock). Never at the paper's
// constant V_ref.
inline constexpr double kWheelHoldSpeedMps = 0.5;
bool HoldsWheel(double seen_speed_mps, double v_cmd_mps);

class Station {
 public:
  virtual ~Station() = default;
  virtual const char* Name() const = 0;  // the implementation, for the printed diagram
  // One frame delivered by the downlink (capture time stamp inside).
  virtual void OnFrame(SimTime now, const StateFrame& frame) = 0;
  // The message to send at a command instant; nullopt sends nothing.
  virtual std::optional<UplinkMessage> Command(SimTime now) = 0;
  // What happened at the station since the last call, as (kind, detail) events (a person's
  // input device unplugged or replugged); the loop drains it after each command instant and
  // records each at that instant. The model operators report nothing.
  virtual std::vector<std::pair<std::string, std::string>> DrainEvents() { return {}; }
  // Set when the station ends the session (a person closed the window): the reason. The loop
  // checks it after each command instant and ends the run as `interrupted`.
  virtual std::optional<std::string> EndRequested() const { return std::nullopt; }
};

// Stanley on the latest received frame: the paper's operator model in nodelay (behind a
// zero-delay link) and delayed (behind the 4G link, no compensation).
//   Input: frames; state: the latest frame, Stanley's projection hint.
//   Output: SteerCommand{now, delta = Stanley(x, y, yaw, V of the frame), v_cmd of the frame}.
class StanleyStation final : public Station {
 public:
  StanleyStation(const ReferencePath* reference, const StanleyParams& stanley,
                 LongitudinalOperator longitudinal);
  const char* Name() const override { return "StanleyStation"; }
  void OnFrame(SimTime now, const StateFrame& frame) override;
  std::optional<UplinkMessage> Command(SimTime now) override;
  const LongitudinalOperator& longitudinal() const { return longitudinal_; }

 private:
  StanleyOperator stanley_;
  LongitudinalOperator longitudinal_;
  std::optional<StateFrame> latest_;
  std::optional<double> last_steer_;
};

// Stanley on the Smith-predicted state (smith mode, paper Section II-B).
//   Input: frames (each goes to the predictor); state: the predictor (P' and its history),
//   the latest frame, Stanley's hint.
//   Output, per command instant: P' advanced to now, X_p = Predict(now) (the latest frame
//   while the predictor has none), delta = Stanley(X_p); delta is fed back to P' as the
//   command the car will apply after tau1, and sent as SteerCommand{now, delta, v_cmd},
//   v_cmd from the longitudinal operator on X_p and PredictStreet(frame street, X_p).
class SmithStation final : public Station {
 public:
  SmithStation(const ReferencePath* reference, const StanleyParams& stanley, SmithPredictor predictor,
               LongitudinalOperator longitudinal);
  const char* Name() const override { return "SmithStation"; }
  void OnFrame(SimTime now, const StateFrame& frame) override;
  std::optional<UplinkMessage> Command(SimTime now) override;
  const SmithPredictor& predictor() const { return smith_; }
  const LongitudinalOperator& longitudinal() const { return longitudinal_; }

 private:
  const ReferencePath* reference_;
  StanleyOperator stanley_;
  SmithPredictor smith_;
  LongitudinalOperator longitudinal_;
  std::optional<StateFrame> latest_;
  std::optional<double> last_steer_;
  double s_frame_hint_ = std::numeric_limits<double>::quiet_NaN();
  double s_pred_hint_ = std::numeric_limits<double>::quiet_NaN();
};

// The conservative friction mu_cons the srpt operator assigns along the route (paper
// Section II-C): one value per section of the reference, default_mu_cons elsewhere.
struct MuConsTable {
  struct Range {
    double start_s = 0, end_s = 0;  // along the reference [m], half-open
    double mu_cons = kDefaultMuCons;
  };
  std::vector<Range> ranges;
  double default_mu_cons = kDefaultMuCons;
  double At(double s) const;
};

// The look-ahead pose selector (srpt mode, paper Section III).
//   Input: frames; state: the latest frame and the selector (its arc-length estimate of the
//   delayed car comes from projecting the received frames, each searched around the
//   previous one: the station knows the route and what it has received, nothing else).
//   Output: PoseCommand{now, pose tau2 + tau1 + T_horizon ahead of the delayed pose, v_cmd
//   (the longitudinal operator on the delayed frame and its street),
//   mu_cons of the section the delayed car is in (at s_d, the delayed CG's projection)}.
class PoseSelectorStation final : public Station {
 public:
  PoseSelectorStation(const ReferencePath* reference, const PoseSelectorConfig& selector, MuConsTable mu_cons,
                      LongitudinalOperator longitudinal);
  const char* Name() const override { return "PoseSelectorStation"; }
  void OnFrame(SimTime now, const StateFrame& frame) override;
  std::optional<UplinkMessage> Command(SimTime now) override;
  // The station's estimate of the delayed car's arc length (from received frames only).
  double estimated_s() const { return selector_.last_projection_s(); }
  const LongitudinalOperator& longitudinal() const { return longitudinal_; }

 private:
  LookAheadPoseSelector selector_;
  MuConsTable mu_cons_;
  LongitudinalOperator longitudinal_;
  std::optional<StateFrame> latest_;
};

}  // namespace teleopsim::teleop

#pragma once
// HumanStation: a person at the control station (`teleopsim drive`, and `run --replay-inputs`),
// a Station block of the loop's diagram (teleop/station.h) whose operator is an input device
// instead of a model. Ports as every station's:
//
//   Input  (downlink):  every StateFrame delivered: OnFrame. The latest is what the window
//                       shows (Display()); in smith mode it also goes to the Smith predictor,
//                       whose prediction the window shows as a ghost (a predictive display).
//   Input  (operator):  at each command instant, one OperatorInput sampled from an
//                       OperatorInputSource: a live device (src/drive/), or the rows of a
//                       recorded inputs.csv (a replay). Nothing else of the person enters.
//   Output (uplink):    Command(now): the mode's message from the shaped input, or nothing
//                       while the device is unplugged (or before the first frame).
//   Events:             device_unplugged / device_replugged at the instant the input source
//                       reports it (DrainEvents); the end of the session (EndRequested).
//
// Shaping (HumanInputParams; docs/operators.md, "A person at the station"):
//   steer   u in [-1, 1] (+1 full left) -> dead zone d: u' = sign(u) max(0, |u| - d) / (1 - d)
//           -> road-wheel angle target gain x steer_max x u', moved towards it at most
//           steer_rate_max x (1 / command rate) per command (the rate limit).
//   speed   pedal (throttle p, brake b in [0, 1]) -> speed reference v_full x p x (1 - b)
//           and the brake as the cruise PI's feed-forward -b x brake_decel (SteerCommand::accel).
// Per mode (the same vehicle side and link as the model operator's mode):
//   nodelay, delayed, smith: SteerCommand{now, steer target, speed reference, -b x decel}.
//   srpt: the person's input generates the successive reference poses, as in the paper's
//           follow-up with a joystick: the steer target delta places the target pose on the
//           circular arc of curvature kappa = tan(delta) / wheelbase that leaves the latest
//           frame's pose (the delayed car) along its heading, at the look-ahead arc length
//           L = v_ref x (tau2 + tau1 + T_horizon) (tau2 the latest frame's age at now, tau1
//           the uplink's nominal delay, T_horizon the NMPC's horizon: the pose selector's
//           look-ahead time), heading tangent to the arc; the pose's speed reference v_ref the
//           pedal's, mu_cons the section's at the delayed car's arc length.
// With the device unplugged the station sends nothing: srpt's vehicle side stops safely on its
// pose timeout, the steer vehicle side holds the last command (as with a lost connection).
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/sim_time.h"
#include "teleop/messages.h"
#include "teleop/path.h"
#include "teleop/smith.h"
#include "teleop/station.h"

namespace teleopsim::teleop {

// What the person does at one command instant, device-independent. src/drive/ fills it from a
// game controller, joystick or the keyboard through the device's axis map; a replay reads it
// from inputs.csv (the shaped commands depend on these fields only).
struct OperatorInput {
  double steer = 0;        // [-1, 1], +1 full left (counter-clockwise)
  double throttle = 0;     // [0, 1]
  double brake = 0;        // [0, 1]
  bool connected = true;   // false: the device is unplugged (the station sends nothing)
  bool end = false;        // the person ended the session (window closed, Ctrl-C)
  std::string end_reason;  // with end: "window closed", "interrupt (Ctrl-C)", ...
  // For the record only (inputs.csv), never used by the station: the wall time since the drive
  // started [s], the device's name ("keyboard", an SDL joystick name, "replay"), its raw axes
  // (SDL's int16 values) and buttons (bit i = button i).
  double wall_s = 0;
  std::string device;
  std::vector<int> raw_axes;
  std::uint32_t buttons = 0;
};

class OperatorInputSource {
 public:
  virtual ~OperatorInputSource() = default;
  // The person's input at the command instant `now` (called once per command instant, in order).
  virtual OperatorInput Sample(SimTime now) = 0;
};

struct HumanInputParams {
  double steer_dead_zone = 0.05;  // of the stick's / wheel's travel
  double steer_gain = 1.0;        // full travel = gain x the car's steer_max
  // 0: filled by the mode factory (src/sim/modes.cc) from the car and the scenario.
  double steer_max_rad = 0;         // the car's VehicleParams::steer_max_deg
  double steer_rate_max_rad_s = 0;  // the command's rate limit: the car's steer rate
  double full_pedal_speed_mps = 0;  // the speed reference at full throttle: the mode's V_ref
  double command_rate_hz = 0;       // the scenario's link.command_rate_hz
  double brake_decel_mps2 = 6.0;    // feed-forward at full brake
  void Validate() const;            // InputError(field) on a value out of range
};

// What the station's window shows (src/render/station_view.h draws it), at the last command.
struct StationDisplay {
  std::optional<StateFrame> latest;  // the latest frame delivered
  SimTime latest_received = 0;       // when it was delivered [us]
  // In smith mode: the Smith prediction of the ego at now + tau1 and the street moved to it
  // (PredictStreet), as a frame; nullopt in the other modes and before the first frame.
  std::optional<StateFrame> predicted;
  std::optional<PoseCommand> target;  // srpt: the last reference pose sent
  double steer_cmd_rad = 0, speed_cmd_mps = 0;
  OperatorInput input;  // the last input sampled
  double uplink_nominal_ms = 0;
  double steer_max_rad = 0;  // the car's steer limit (the steer gauge's span)
};

// One command instant: what was sampled and what was sent (inputs.csv).
struct InputRecordRow {
  SimTime t = 0;
  OperatorInput input;
  std::optional<UplinkMessage> sent;
};

class HumanStation final : public Station {
 public:
  enum class Kind { kSteer, kSmith, kPose };
  // reference: the route (for mu_cons along it); predictor: smith only; mu_cons: srpt only;
  // tau1: the uplink's nominal delay; horizon_s, wheelbase_m: srpt's look-ahead and arc.
  HumanStation(Kind kind, const ReferencePath* reference, OperatorInputSource* input, HumanInputParams params,
               std::optional<SmithPredictor> predictor, MuConsTable mu_cons, SimTime tau1, double horizon_s,
               double wheelbase_m);
  const char* Name() const override { return "HumanStation"; }
  void OnFrame(SimTime now, const StateFrame& frame) override;
  std::optional<UplinkMessage> Command(SimTime now) override;
  std::vector<std::pair<std::string, std::string>> DrainEvents() override;
  std::optional<std::string> EndRequested() const override;

  const StationDisplay& Display() const { return display_; }
  const std::vector<InputRecordRow>& Record() const { return record_; }
  const HumanInputParams& params() const { return params_; }

  // The shaping, exposed for tests: dead zone of a stick value; the arc pose.
  static double DeadZone(double u, double d);
  static PoseCommand ArcPose(const StateFrame& from, double steer_rad, double wheelbase_m, double arc_m);

 private:
  Kind kind_;
  const ReferencePath* reference_;
  OperatorInputSource* input_;
  HumanInputParams params_;
  std::optional<SmithPredictor> smith_;
  MuConsTable mu_cons_;
  SimTime tau1_;
  double horizon_s_, wheelbase_m_;
  std::optional<StateFrame> latest_;
  double steer_cmd_ = 0;
  bool connected_ = true;
  std::optional<std::string> end_;
  std::vector<std::pair<std::string, std::string>> events_;
  StationDisplay display_;
  std::vector<InputRecordRow> record_;
  static constexpr double kNoHint = std::numeric_limits<double>::quiet_NaN();
  double s_hint_ = kNoHint, s_frame_hint_ = kNoHint, s_pred_hint_ = kNoHint;
};

}  // namespace teleopsim::teleop

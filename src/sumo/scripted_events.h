#pragma once
// Scripted traffic events: actions applied to named SUMO background vehicles at stated times,
// e.g. the lead vehicle of scenarios/lead_brake.yaml braking hard (Euro NCAP CCRb-style).
// Scenario key `sumo.scripted_events` (scenarios/README.md), loaded by src/sim/scenario.cc.
//
// Inputs per SUMO step: the SUMO time after the step. State: which events have fired, each
// braked vehicle's own decel / emergencyDecel (restored on release). Outputs: libsumo calls
// on the named vehicles (sumo/backend.h, "Scripted events"), one stderr warning per event
// that could not be applied.
//
// Clock: at_s is on the run's clock t (trajectory.csv). SumoBridge calls Update once per
// Step(): the first call is the step inside Start() that inserts the ego (SUMO time = end of
// the warm-up + step_s), the second is the traffic step of the run's t = 0. So
// t = SUMO time - (time of the first call + step_s), and an event fires right after the
// first SUMO step with t >= at_s; SUMO shows its effect from the next step on.
//
// Actions (what SUMO does, measured in tests/regression/scripted_brake_test.cc):
//  - brake: Vehicle::setDecel(decel_mps2) (and setEmergencyDecel(decel_mps2) if that is
//    higher than the vehicle's emergency decel), then Vehicle::setSpeed(to_speed_mps). Under
//    SUMO's default speed mode (which respects the maximum deceleration) the speed then falls
//    by decel_mps2 * step_s every step until it reaches to_speed_mps, and stays there (also
//    at 0: the vehicle stands) until a `release`.
//  - release: Vehicle::setSpeed(-1): SUMO's car following drives the vehicle again (it
//    accelerates with its vType's accel); its decel / emergencyDecel are set back to the
//    values before its first brake.
// A vehicle that is not in the SUMO network when its event is due (not departed yet, or
// already arrived) is not waited for: the event is skipped with one warning line on stderr
// naming the scenario file and the field. That the id exists at all is checked at load
// (DemandDefinesVehicle): a misspelt id is an InputError, not a warning.
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace teleopsim::sumo {

class Backend;

struct ScriptedEvent {
  enum class Action { kBrake, kRelease };
  std::string vehicle;  // SUMO vehicle id, e.g. "lead" or "major_eb.3" (flow id "." index)
  double at_s = 0;      // run time t [s] at which it fires (see above)
  Action action = Action::kBrake;
  double decel_mps2 = 0;    // brake: deceleration [m/s^2], > 0
  double to_speed_mps = 0;  // brake: target speed [m/s], >= 0
};

const char* ScriptedActionName(ScriptedEvent::Action a);

// True if one of the SUMO demand files defines a vehicle with this id: a <vehicle> or <trip>
// element with id="ID", or a <flow> whose id is the part of ID before its last '.' followed
// by a whole number (SUMO names flow vehicles FLOW.0, FLOW.1, ...). Reads the files as text
// (attributes in any order; XML comments skipped). Unreadable files count as not defining it.
bool DemandDefinesVehicle(const std::vector<std::string>& demand_files, const std::string& id);

class ScriptedEvents {
 public:
  // source_file names the scenario in warnings; step_s is the SUMO step length.
  ScriptedEvents(std::vector<ScriptedEvent> events, std::string source_file, double step_s);

  // Once per SUMO step, after Simulation::step(), with the SUMO time after it. Applies every
  // event that is due and has not fired yet, in list order. Never throws on a SUMO error: the
  // event is skipped with a warning (a background vehicle must not end the run).
  void Update(Backend& api, double sumo_time_s);

  bool Empty() const { return events_.empty(); }
  int Applied() const { return applied_; }  // events applied so far
  int Skipped() const { return skipped_; }  // events skipped with a warning

 private:
  void Apply(Backend& api, std::size_t i);
  void Warn(std::size_t i, double t_rel, const std::string& why);

  std::vector<ScriptedEvent> events_;
  std::vector<bool> done_;
  std::string source_file_;
  double step_s_;
  bool started_ = false;
  double t0_ = 0;  // SUMO time of the run's t = 0
  // Per braked vehicle: decel and emergencyDecel before its first brake.
  std::map<std::string, std::pair<double, double>> original_decel_;
  int applied_ = 0, skipped_ = 0;
};

}  // namespace teleopsim::sumo

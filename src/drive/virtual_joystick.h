#pragma once
// ScriptedVirtualJoystick: a scripted person for tests and demos without a device. It drives an
// SDL virtual joystick (SDL_JoystickAttachVirtualEx: 3 axes, no buttons, named
// kVirtualJoystickName) from a CSV script, so that what SdlInput reads goes through the real
// device path: SDL's joystick events, hotplug, the axis map (its built-in entry,
// BuiltinVirtualJoystick in axis_map.h: axis 0 steer + left, axes 1 and 2 throttle and brake
// over the full int16 range; the sample equals the script within half an int16 step).
//
// Script (docs/drive.md, "Scripted virtual joystick"):
//   t_s,steer,throttle,brake,plugged
//   0,0,0.3,0,1
//   2.5,0.2,0.3,0,1      # steer in [-1, 1] (+ left), pedals in [0, 1], plugged 0 or 1
//   4,0,0,0,0            # unplugged from t = 4 s
// Rows by strictly increasing t_s (the first at t_s >= 0). Apply(t) puts the row in force at t
// (the last with t_s <= t; a step, no interpolation) on the joystick: attached while plugged
// is 1, detached at a row with plugged 0 and attached again at the next with 1. Before the
// first row nothing is attached. Blank lines and lines starting with '#' are skipped.
// Bad script: InputError(file, "line N: field", why).
// Needs SDL's joystick subsystem (the constructor initialises it, the destructor detaches and
// releases it); call Apply and SdlInput::Pump on the same thread.
#include <SDL.h>

#include <string>
#include <vector>

namespace teleopsim::drive {

inline constexpr const char* kVirtualJoystickName = "teleopsim virtual joystick";

struct ScriptRow {
  double t_s = 0, steer = 0, throttle = 0, brake = 0;
  bool plugged = true;
};

// The script's rows (exposed for tests and for `drive`'s end time).
std::vector<ScriptRow> LoadJoystickScript(const std::string& path);

class ScriptedVirtualJoystick {
 public:
  explicit ScriptedVirtualJoystick(const std::string& script_path);
  explicit ScriptedVirtualJoystick(std::vector<ScriptRow> rows, std::string name = "script");
  ~ScriptedVirtualJoystick();
  ScriptedVirtualJoystick(const ScriptedVirtualJoystick&) = delete;
  ScriptedVirtualJoystick& operator=(const ScriptedVirtualJoystick&) = delete;

  void Apply(double t_s);
  bool Attached() const { return joystick_ != nullptr; }
  const std::vector<ScriptRow>& rows() const { return rows_; }
  double EndTime() const { return rows_.empty() ? 0 : rows_.back().t_s; }

 private:
  void Attach();
  void Detach();

  std::vector<ScriptRow> rows_;
  std::string name_;
  SDL_Joystick* joystick_ = nullptr;  // our handle on the attached virtual device
  SDL_JoystickID instance_ = -1;
};

}  // namespace teleopsim::drive

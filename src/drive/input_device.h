#pragma once
// SdlInput: the person's input device at the station, for `teleopsim drive` (docs/drive.md):
// an SDL game controller, a joystick (a steering wheel with pedals is one to SDL), or the
// keyboard, read through the device's axis map (src/drive/axis_map.h) into the station's
// teleop::OperatorInput (teleop/human_station.h).
//
// Who handles what (all on the main thread, the one that created the window):
//   Pump()    is the only reader of SDL's event queue: joystick hotplug, keys, and the end of
//             the session (SDL_QUIT, or SDL_WINDOWEVENT_CLOSE of the station window -> "window
//             closed"). StationWindow never reads events. Call it once per loop tick (or at
//             least before every Sample): it also updates the joystick's axes.
//   Sample()  returns the state as of the last Pump (no SDL events are read in it).
//   SIGINT    SdlInput installs its own handler (and restores the previous one when destroyed;
//             SDL's own signal handlers are off, src/drive/sdl_init.h): Ctrl-C ends with
//             "interrupt (Ctrl-C)". One SdlInput at a time.
//
// Device choice (the selector, `drive --device`): "" = the first joystick present at start, or
// the keyboard when there is none; "keyboard"; a number = that SDL device index; anything else =
// the first joystick whose name contains it (case-insensitive). A selector that matches nothing
// at start: InputError("drive", "--device", ...). Hotplug: when the chosen device is unplugged,
// connected = false (the station sends nothing) until a device of the same name and GUID is
// plugged in again, which is then opened and connected = true; each change is a message
// (TakeMessages). A device plugged in while on the keyboard is not taken over (the input would
// jump); a message says so.
//
// Keyboard: arrows or WASD. Steer moves towards +1 (left) / -1 (right) at kKeySteerRate while
// held and back to 0 at kKeySteerReturnRate when released (or when both are held, or through
// centre when reversing); up holds throttle towards 1 at kKeyThrottleRate (released: back to 0
// at kKeyThrottleReleaseRate), down the brake likewise. Integrated over the sample times `now`
// (sim time: at drive's pace 1 it is wall time). Buttons bitmask: bit 0 left, 1 right, 2 up,
// 3 down held.
#include <SDL.h>
#include <signal.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "common/sim_time.h"
#include "src/drive/axis_map.h"
#include "teleop/human_station.h"

namespace teleopsim::drive {

inline constexpr double kKeySteerRate = 1.5;            // [1/s]: full lock in 0.67 s
inline constexpr double kKeySteerReturnRate = 3.0;      // [1/s]: back from full lock in 0.33 s
inline constexpr double kKeyThrottleRate = 1.0;         // [1/s]
inline constexpr double kKeyThrottleReleaseRate = 2.0;  // [1/s]
inline constexpr double kKeyBrakeRate = 2.0;            // [1/s]
inline constexpr double kKeyBrakeReleaseRate = 4.0;     // [1/s]
inline constexpr const char* kKeyboardDevice = "keyboard";
inline constexpr const char* kEndWindowClosed = "window closed";
inline constexpr const char* kEndInterrupt = "interrupt (Ctrl-C)";

class SdlInput final : public teleop::OperatorInputSource {
 public:
  // Starts SDL's joystick, game controller and event subsystems (their hints: sdl_init.h).
  SdlInput(const AxisMaps& maps, std::string device_selector);
  ~SdlInput() override;
  SdlInput(const SdlInput&) = delete;
  SdlInput& operator=(const SdlInput&) = delete;

  void Pump();
  teleop::OperatorInput Sample(SimTime now) override;

  std::string DeviceName() const { return keyboard_ ? kKeyboardDevice : device_name_; }
  bool Connected() const { return keyboard_ || open_.has_value(); }
  bool UsingKeyboard() const { return keyboard_; }
  // The axis map entry of the device (nullptr on the keyboard).
  const AxisMapEntry* Map() const { return entry_; }
  // What the window should tell the person since the last call ("G29 connected", ...).
  std::vector<std::string> TakeMessages();
  // Set once the session ended (window closed, Ctrl-C); stays set.
  const std::optional<std::string>& EndReason() const { return end_; }

 private:
  struct Open {
    SDL_Joystick* joystick = nullptr;          // always set (the controller's joystick too)
    SDL_GameController* controller = nullptr;  // set when read through the controller mapping
    SDL_JoystickID instance = -1;
  };
  void ChooseDevice();
  bool OpenDevice(int device_index, bool first_time);
  void CloseDevice();
  void OnKey(SDL_Keycode key, bool down);
  void CheckInterrupt();
  std::string DescribePresent() const;

  const AxisMaps& maps_;
  std::string selector_;
  bool keyboard_ = false;
  std::optional<Open> open_;
  const AxisMapEntry* entry_ = nullptr;
  std::string device_name_, device_guid_;
  std::optional<std::string> end_;
  std::vector<std::string> messages_;
  // Keyboard state.
  bool left_ = false, right_ = false, up_ = false, down_ = false;
  double key_steer_ = 0, key_throttle_ = 0, key_brake_ = 0;
  std::optional<SimTime> last_sample_;
  std::chrono::steady_clock::time_point start_;
  struct sigaction old_sigint_ {};
};

}  // namespace teleopsim::drive

#include "src/drive/input_device.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "common/errors.h"
#include "src/drive/sdl_init.h"

namespace teleopsim::drive {
namespace {

constexpr Uint32 kSubsystems = SDL_INIT_JOYSTICK | SDL_INIT_GAMECONTROLLER | SDL_INIT_EVENTS;

volatile sig_atomic_t g_interrupted = 0;
bool g_instance_alive = false;

extern "C" void OnSigint(int) { g_interrupted = 1; }

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string GuidString(SDL_JoystickGUID guid) {
  char buf[33];
  SDL_JoystickGetGUIDString(guid, buf, sizeof buf);
  return buf;
}

std::string DeviceNameAt(int index) {
  const char* n = SDL_JoystickNameForIndex(index);
  return n ? n : "unnamed joystick";
}

bool AllDigits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

// value moved towards target by at most step.
double Towards(double value, double target, double step) {
  if (value < target) return std::min(target, value + step);
  return std::max(target, value - step);
}

}  // namespace

SdlInput::SdlInput(const AxisMaps& maps, std::string device_selector)
    : maps_(maps), selector_(std::move(device_selector)), start_(std::chrono::steady_clock::now()) {
  TELEOPSIM_CHECK(!g_instance_alive, "one SdlInput at a time (it owns SIGINT)");
  InitSdlSubsystems(kSubsystems);
  try {
    ChooseDevice();
  } catch (...) {
    CloseDevice();
    SDL_QuitSubSystem(kSubsystems);
    throw;
  }
  g_instance_alive = true;
  g_interrupted = 0;
  struct sigaction sa {};
  sa.sa_handler = OnSigint;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &old_sigint_);
}

void SdlInput::ChooseDevice() {
  // SDL reports the devices present at start as SDL_JOYDEVICEADDED events too; OpenDevice's
  // instance check makes Pump ignore the one opened here.
  const int n = SDL_NumJoysticks();
  int chosen = -1;
  if (Lower(selector_) == kKeyboardDevice) {
    keyboard_ = true;
  } else if (selector_.empty()) {
    if (n > 0)
      chosen = 0;
    else
      keyboard_ = true;
  } else if (AllDigits(selector_) && selector_.size() <= 4) {
    const int i = std::stoi(selector_);
    if (i >= n) {
      throw InputError("drive", "--device",
                       "no joystick with index " + selector_ + " (present: " + DescribePresent() + ")");
    }
    chosen = i;
  } else {
    for (int i = 0; i < n && chosen < 0; ++i) {
      if (Lower(DeviceNameAt(i)).find(Lower(selector_)) != std::string::npos) chosen = i;
    }
    if (chosen < 0) {
      throw InputError(
          "drive", "--device",
          "no joystick's name contains '" + selector_ + "' (present: " + DescribePresent() + ")");
    }
  }
  if (keyboard_) {
    messages_.push_back(n == 0 && selector_.empty()
                            ? "no joystick: driving with the keyboard (arrows or WASD)"
                            : "driving with the keyboard (arrows or WASD)");
  } else if (!OpenDevice(chosen, true)) {
    throw InputError("drive", "--device", "cannot open " + DeviceNameAt(chosen) + ": " + SDL_GetError());
  }
}

SdlInput::~SdlInput() {
  CloseDevice();
  sigaction(SIGINT, &old_sigint_, nullptr);
  g_instance_alive = false;
  SDL_QuitSubSystem(kSubsystems);
}

std::string SdlInput::DescribePresent() const {
  std::string s;
  for (int i = 0; i < SDL_NumJoysticks(); ++i)
    s += (s.empty() ? "" : ", ") + std::to_string(i) + " " + DeviceNameAt(i);
  return s.empty() ? "none" : s;
}

bool SdlInput::OpenDevice(int index, bool first_time) {
  const std::string name = DeviceNameAt(index);
  const std::string guid = GuidString(SDL_JoystickGetDeviceGUID(index));
  const bool is_controller = SDL_IsGameController(index) == SDL_TRUE;
  const AxisMapEntry& e = maps_.Resolve(name, guid, is_controller);
  Open o;
  if (e.controller && is_controller) {
    o.controller = SDL_GameControllerOpen(index);
    if (!o.controller) return false;
    o.joystick = SDL_GameControllerGetJoystick(o.controller);
  } else {
    o.joystick = SDL_JoystickOpen(index);
    if (!o.joystick) return false;
  }
  o.instance = SDL_JoystickInstanceID(o.joystick);
  open_ = o;
  entry_ = &e;
  device_name_ = name;
  device_guid_ = guid;
  std::string msg = name + (first_time ? " connected (" + e.origin + ")" : " connected again");
  if (e.controller && !is_controller)
    msg += "; SDL has no controller mapping for it: its map's axes read as joystick axes";
  const int axes = o.controller ? SDL_CONTROLLER_AXIS_MAX : SDL_JoystickNumAxes(o.joystick);
  if (MaxAxis(e) >= axes) {
    msg += "; it has " + std::to_string(axes) + " axes, the map reads axis " + std::to_string(MaxAxis(e)) +
           " (read as 0)";
  }
  messages_.push_back(msg);
  return true;
}

void SdlInput::CloseDevice() {
  if (!open_) return;
  if (open_->controller)
    SDL_GameControllerClose(open_->controller);
  else
    SDL_JoystickClose(open_->joystick);
  open_.reset();
}

void SdlInput::OnKey(SDL_Keycode key, bool down) {
  switch (key) {
    case SDLK_LEFT:
    case SDLK_a:
      left_ = down;
      break;
    case SDLK_RIGHT:
    case SDLK_d:
      right_ = down;
      break;
    case SDLK_UP:
    case SDLK_w:
      up_ = down;
      break;
    case SDLK_DOWN:
    case SDLK_s:
      down_ = down;
      break;
    default:
      break;
  }
}

void SdlInput::CheckInterrupt() {
  if (g_interrupted && !end_) end_ = kEndInterrupt;
}

void SdlInput::Pump() {
  SDL_JoystickUpdate();  // the axes, also with joystick events off; virtual joysticks' values
  SDL_Event ev;
  while (SDL_PollEvent(&ev)) {
    switch (ev.type) {
      case SDL_QUIT:
        if (!end_) end_ = kEndWindowClosed;
        break;
      case SDL_WINDOWEVENT:
        if (ev.window.event == SDL_WINDOWEVENT_CLOSE && !end_) end_ = kEndWindowClosed;
        break;
      case SDL_KEYDOWN:
      case SDL_KEYUP:
        if (!ev.key.repeat) OnKey(ev.key.keysym.sym, ev.type == SDL_KEYDOWN);
        break;
      case SDL_JOYDEVICEADDED: {
        const int index = ev.jdevice.which;
        if (index < 0 || index >= SDL_NumJoysticks()) break;
        if (open_ && SDL_JoystickGetDeviceInstanceID(index) == open_->instance) break;  // ours, at start
        const std::string name = DeviceNameAt(index);
        if (keyboard_) {
          messages_.push_back(name + " plugged in (driving with the keyboard: restart drive to use it)");
        } else if (!open_ && name == device_name_ &&
                   GuidString(SDL_JoystickGetDeviceGUID(index)) == device_guid_) {
          if (!OpenDevice(index, false)) messages_.push_back("cannot open " + name + ": " + SDL_GetError());
        } else if (!open_) {
          messages_.push_back(name + " plugged in (not " + device_name_ + ", waiting for it)");
        }
        break;
      }
      case SDL_JOYDEVICEREMOVED:
        if (open_ && ev.jdevice.which == open_->instance) {
          CloseDevice();
          messages_.push_back(device_name_ + " unplugged");
        }
        break;
      default:
        break;
    }
  }
  CheckInterrupt();
}

teleop::OperatorInput SdlInput::Sample(SimTime now) {
  CheckInterrupt();
  teleop::OperatorInput in;
  in.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  in.device = DeviceName();
  in.end = end_.has_value();
  if (end_) in.end_reason = *end_;
  const double dt = last_sample_ ? std::max(0.0, ToSeconds(now - *last_sample_)) : 0.0;
  last_sample_ = now;
  if (keyboard_) {
    const double target = (left_ ? 1.0 : 0.0) - (right_ ? 1.0 : 0.0);
    const bool returning = target == 0 || key_steer_ * target < 0;
    key_steer_ = Towards(key_steer_, target, (returning ? kKeySteerReturnRate : kKeySteerRate) * dt);
    key_throttle_ =
        Towards(key_throttle_, up_ ? 1.0 : 0.0, (up_ ? kKeyThrottleRate : kKeyThrottleReleaseRate) * dt);
    key_brake_ = Towards(key_brake_, down_ ? 1.0 : 0.0, (down_ ? kKeyBrakeRate : kKeyBrakeReleaseRate) * dt);
    in.steer = key_steer_;
    in.throttle = key_throttle_;
    in.brake = key_brake_;
    in.buttons = (left_ ? 1u : 0u) | (right_ ? 2u : 0u) | (up_ ? 4u : 0u) | (down_ ? 8u : 0u);
    in.connected = true;
    return in;
  }
  in.connected = open_.has_value();
  if (!open_) return in;
  if (open_->controller) {
    for (int a = 0; a < SDL_CONTROLLER_AXIS_MAX; ++a) {
      in.raw_axes.push_back(
          SDL_GameControllerGetAxis(open_->controller, static_cast<SDL_GameControllerAxis>(a)));
    }
    for (int b = 0; b < SDL_CONTROLLER_BUTTON_MAX && b < 32; ++b) {
      if (SDL_GameControllerGetButton(open_->controller, static_cast<SDL_GameControllerButton>(b))) {
        in.buttons |= 1u << b;
      }
    }
  } else {
    for (int a = 0; a < SDL_JoystickNumAxes(open_->joystick); ++a)
      in.raw_axes.push_back(SDL_JoystickGetAxis(open_->joystick, a));
    const int nb = std::min(32, SDL_JoystickNumButtons(open_->joystick));
    for (int b = 0; b < nb; ++b) {
      if (SDL_JoystickGetButton(open_->joystick, b)) in.buttons |= 1u << b;
    }
  }
  ApplyAxisMap(*entry_, in.raw_axes, &in);
  return in;
}

std::vector<std::string> SdlInput::TakeMessages() {
  std::vector<std::string> out;
  out.swap(messages_);
  return out;
}

}  // namespace teleopsim::drive

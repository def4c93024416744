#pragma once
// Axis maps: how one input device's raw axes (SDL's int16 values, -32768..32767) become the
// person's steer / throttle / brake (teleop::OperatorInput), per device, from a small YAML file
// (docs/drive.md, "Axis maps"; example: scenarios/devices.yaml):
//
//   devices:
//     - match: "G29"      # case-insensitive substring of SDL's joystick name, or its GUID
//       axes: joystick    # optional: joystick (SDL joystick axis numbers, the default) or
//                         # controller (SDL_GameControllerAxis numbers of SDL's standard mapping)
//       steer:    {axis: 0, invert: true}
//       throttle: {axis: 2, released: 32767, pressed: -32768}
//       brake:    {axis: 3, released: 32767, pressed: -32768}
//
// The first entry that matches wins. Without a file or a match, the built-in entries apply:
// the scripted virtual joystick (matched by its name, src/drive/virtual_joystick.h), then SDL
// game controllers (standard mapping: left stick X steers, right trigger throttle, left
// trigger brake), then any joystick (axis 0 steers, axis 1 up = throttle, down = brake).
//
// Steer: raw r -> r / 32767 for r >= 0, r / 32768 for r < 0 (so -32768 -> -1, 0 -> 0,
// 32767 -> +1), negated when invert; + is left (teleop::OperatorInput). SDL reports stick and
// wheel X positive to the right, so a real device's steer has invert: true.
// Pedal: raw r -> (r - released) / (pressed - released), clamped to [0, 1]; released and
// pressed may be any two different values, so a stick half (released 0, pressed -32768) is a
// pedal too.
#include <cstdint>
#include <string>
#include <vector>

#include "teleop/human_station.h"

namespace teleopsim::drive {

inline constexpr int kAxisMin = -32768, kAxisMax = 32767;

struct SteerAxis {
  int axis = 0;
  bool invert = false;
};

struct PedalAxis {
  int axis = 0;
  int released = 0;
  int pressed = kAxisMax;
};

struct AxisMapEntry {
  std::string match;        // name substring (case-insensitive) or GUID
  bool controller = false;  // axes are SDL_GameControllerAxis numbers (open as a game controller)
  SteerAxis steer;
  PedalAxis throttle, brake;
  std::string origin;  // "FILE: devices[i]" or "built-in ..." (for the window's message)
};

// The raw -> [-1, 1] / [0, 1] mappings of the header comment.
double MapSteer(const SteerAxis& a, int raw);
double MapPedal(const PedalAxis& a, int raw);
// Their inverses (the virtual joystick writes the raw value that maps back to u): the nearest
// int16 value, so MapSteer(a, SteerToRaw(a, u)) is within 0.5 / 32767 of u in [-1, 1].
int SteerToRaw(const SteerAxis& a, double u);
int PedalToRaw(const PedalAxis& a, double p);
// Fills input->steer / throttle / brake from the device's raw axes through `e`; a quantity whose
// axis the device does not have is 0 (centred, released).
void ApplyAxisMap(const AxisMapEntry& e, const std::vector<int>& raw, teleop::OperatorInput* input);
// The largest axis number `e` reads (a device must have more axes than this to be used).
int MaxAxis(const AxisMapEntry& e);

struct AxisMaps {
  std::string file;                   // "" without a file
  std::vector<AxisMapEntry> devices;  // the file's entries, in order

  // The file's first entry matching (name substring, case-insensitive, or GUID equal), else the
  // built-in virtual joystick's entry if `name` is its name, else nullptr.
  const AxisMapEntry* Match(const std::string& name, const std::string& guid) const;
  // Match, else the built-in game controller or joystick entry.
  const AxisMapEntry& Resolve(const std::string& name, const std::string& guid,
                              bool is_game_controller) const;
};
using AxisMap = AxisMaps;

// Reads the YAML file at `path` ("" = no file: the built-in entries only). Bad YAML, a missing
// or unknown field, an axis out of range: InputError(path, "devices[i].field", why).
AxisMaps LoadAxisMaps(const std::string& path);

// The built-in entries.
const AxisMapEntry& BuiltinGameController();
const AxisMapEntry& BuiltinJoystick();
const AxisMapEntry& BuiltinVirtualJoystick();

}  // namespace teleopsim::drive

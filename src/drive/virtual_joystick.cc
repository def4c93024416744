#include "src/drive/virtual_joystick.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/errors.h"
#include "src/drive/axis_map.h"
#include "src/drive/sdl_init.h"

namespace teleopsim::drive {
namespace {

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> SplitCommas(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(Trim(cell));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

}  // namespace

std::vector<ScriptRow> LoadJoystickScript(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the joystick script");
  static const char* const kHeader[] = {"t_s", "steer", "throttle", "brake", "plugged"};
  std::vector<ScriptRow> rows;
  std::string line;
  int n = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++n;
    const std::string at = "line " + std::to_string(n);
    const std::string t = Trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto cells = SplitCommas(t);
    if (!header) {
      bool ok = cells.size() == 5;
      for (std::size_t i = 0; ok && i < 5; ++i) ok = cells[i] == kHeader[i];
      if (!ok) throw InputError(path, at, "the header must be t_s,steer,throttle,brake,plugged");
      header = true;
      continue;
    }
    if (cells.size() != 5) {
      throw InputError(
          path, at,
          "expected 5 fields (t_s,steer,throttle,brake,plugged), found " + std::to_string(cells.size()));
    }
    double v[5];
    for (int i = 0; i < 5; ++i) {
      const char* s = cells[i].c_str();
      char* end = nullptr;
      errno = 0;
      v[i] = std::strtod(s, &end);
      if (cells[i].empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v[i])) {
        throw InputError(path, at + ": " + kHeader[i], "'" + cells[i] + "' is not a number");
      }
    }
    ScriptRow r{v[0], v[1], v[2], v[3], v[4] != 0};
    auto range = [&](int i, double lo, double hi) {
      if (v[i] < lo || v[i] > hi) {
        std::ostringstream os;
        os << cells[i] << " is out of range [" << lo << ", " << hi << "]";
        throw InputError(path, at + ": " + kHeader[i], os.str());
      }
    };
    range(1, -1, 1);
    range(2, 0, 1);
    range(3, 0, 1);
    if (v[4] != 0 && v[4] != 1) throw InputError(path, at + ": plugged", "must be 0 or 1, not " + cells[4]);
    if (r.t_s < 0) throw InputError(path, at + ": t_s", "must be >= 0");
    if (!rows.empty() && r.t_s <= rows.back().t_s) {
      throw InputError(path, at + ": t_s",
                       "rows must be in strictly increasing t_s (" + cells[0] + " follows " +
                           std::to_string(rows.back().t_s) + ")");
    }
    rows.push_back(r);
  }
  if (!header) throw InputError(path, "", "empty script: no header t_s,steer,throttle,brake,plugged");
  if (rows.empty()) throw InputError(path, "", "the script has no rows");
  return rows;
}

ScriptedVirtualJoystick::ScriptedVirtualJoystick(const std::string& script_path)
    : ScriptedVirtualJoystick(LoadJoystickScript(script_path), script_path) {}

ScriptedVirtualJoystick::ScriptedVirtualJoystick(std::vector<ScriptRow> rows, std::string name)
    : rows_(std::move(rows)), name_(std::move(name)) {
  InitSdlSubsystems(SDL_INIT_JOYSTICK);
}

ScriptedVirtualJoystick::~ScriptedVirtualJoystick() {
  Detach();
  SDL_QuitSubSystem(SDL_INIT_JOYSTICK);
}

void ScriptedVirtualJoystick::Attach() {
  if (joystick_) return;
  SDL_VirtualJoystickDesc desc;
  SDL_zero(desc);
  desc.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
  desc.type = SDL_JOYSTICK_TYPE_WHEEL;
  desc.naxes = 3;
  desc.name = kVirtualJoystickName;
  const int index = SDL_JoystickAttachVirtualEx(&desc);
  if (index < 0) throw std::runtime_error(name_ + ": SDL_JoystickAttachVirtualEx: " + SDL_GetError());
  joystick_ = SDL_JoystickOpen(index);
  if (!joystick_) throw std::runtime_error(name_ + ": SDL_JoystickOpen (virtual): " + SDL_GetError());
  instance_ = SDL_JoystickInstanceID(joystick_);
}

void ScriptedVirtualJoystick::Detach() {
  if (!joystick_) return;
  SDL_JoystickClose(joystick_);
  joystick_ = nullptr;
  for (int i = 0; i < SDL_NumJoysticks(); ++i) {
    if (SDL_JoystickGetDeviceInstanceID(i) == instance_) {
      SDL_JoystickDetachVirtual(i);
      break;
    }
  }
  instance_ = -1;
}

void ScriptedVirtualJoystick::Apply(double t_s) {
  const ScriptRow* row = nullptr;
  for (const auto& r : rows_) {
    if (r.t_s > t_s) break;
    row = &r;
  }
  if (!row || !row->plugged) {
    Detach();
    return;
  }
  Attach();
  const AxisMapEntry& e = BuiltinVirtualJoystick();
  SDL_JoystickSetVirtualAxis(joystick_, e.steer.axis, static_cast<Sint16>(SteerToRaw(e.steer, row->steer)));
  SDL_JoystickSetVirtualAxis(joystick_, e.throttle.axis,
                             static_cast<Sint16>(PedalToRaw(e.throttle, row->throttle)));
  SDL_JoystickSetVirtualAxis(joystick_, e.brake.axis, static_cast<Sint16>(PedalToRaw(e.brake, row->brake)));
}

}  // namespace teleopsim::drive

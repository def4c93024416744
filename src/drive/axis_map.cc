#include "src/drive/axis_map.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <set>

#include "common/errors.h"
#include "src/drive/virtual_joystick.h"

namespace teleopsim::drive {
namespace {

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// One device entry's fields, with the file and the dotted path for every error.
class Fields {
 public:
  Fields(const std::string& file, const YAML::Node& node, std::string path)
      : file_(file), node_(node), path_(std::move(path)) {}

  std::string Where(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void Fail(const std::string& key, const std::string& why, const YAML::Node& at) const {
    std::string line =
        at.IsDefined() && at.Mark().line >= 0 ? " (line " + std::to_string(at.Mark().line + 1) + ")" : "";
    throw InputError(file_, Where(key), why + line);
  }
  [[noreturn]] void Fail(const std::string& key, const std::string& why) const { Fail(key, why, node_); }

  void RequireMap() const {
    if (!node_.IsMap()) Fail("", "expected a mapping");
  }
  void OnlyKeys(const std::set<std::string>& allowed) const {
    for (const auto& kv : node_) {
      const auto k = kv.first.as<std::string>();
      if (!allowed.count(k)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        Fail(k, "unknown field (expected one of: " + list + ")", kv.first);
      }
    }
  }
  YAML::Node Get(const std::string& key) const {
    YAML::Node n = node_[key];
    if (!n.IsDefined() || n.IsNull()) Fail(key, "missing");
    return n;
  }
  Fields Child(const std::string& key) const {
    Fields f(file_, Get(key), Where(key));
    f.RequireMap();
    return f;
  }
  bool Has(const std::string& key) const { return node_[key].IsDefined() && !node_[key].IsNull(); }
  std::string String(const std::string& key) const {
    YAML::Node n = Get(key);
    if (!n.IsScalar()) Fail(key, "expected a string", n);
    return n.as<std::string>();
  }
  long Int(const std::string& key, long lo, long hi) const {
    YAML::Node n = Get(key);
    long v = 0;
    if (!n.IsScalar() || !YAML::convert<long>::decode(n, v)) Fail(key, "expected an integer", n);
    if (v < lo || v > hi) {
      Fail(key,
           std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]",
           n);
    }
    return v;
  }
  bool Bool(const std::string& key) const {
    YAML::Node n = Get(key);
    bool v = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) Fail(key, "expected true or false", n);
    return v;
  }

 private:
  const std::string& file_;
  YAML::Node node_;
  std::string path_;
};

constexpr long kMaxAxisNumber = 63;  // more than any device has; a typo like 300 is caught

PedalAxis ReadPedal(const Fields& f) {
  f.RequireMap();
  f.OnlyKeys({"axis", "released", "pressed"});
  PedalAxis p;
  p.axis = static_cast<int>(f.Int("axis", 0, kMaxAxisNumber));
  p.released = static_cast<int>(f.Int("released", kAxisMin, kAxisMax));
  p.pressed = static_cast<int>(f.Int("pressed", kAxisMin, kAxisMax));
  if (p.pressed == p.released) f.Fail("pressed", "must differ from released");
  return p;
}

AxisMapEntry MakeBuiltin(const char* match, bool controller, SteerAxis steer, PedalAxis throttle,
                         PedalAxis brake, const char* origin) {
  AxisMapEntry e;
  e.match = match;
  e.controller = controller;
  e.steer = steer;
  e.throttle = throttle;
  e.brake = brake;
  e.origin = origin;
  return e;
}

}  // namespace

double MapSteer(const SteerAxis& a, int raw) {
  const double r = std::clamp(raw, kAxisMin, kAxisMax);
  const double u = r >= 0 ? r / kAxisMax : r / -static_cast<double>(kAxisMin);
  return a.invert ? -u : u;
}

double MapPedal(const PedalAxis& a, int raw) {
  const double p = (static_cast<double>(raw) - a.released) / (static_cast<double>(a.pressed) - a.released);
  return std::clamp(p, 0.0, 1.0);
}

int SteerToRaw(const SteerAxis& a, double u) {
  u = std::clamp(a.invert ? -u : u, -1.0, 1.0);
  const double r = u >= 0 ? u * kAxisMax : u * -static_cast<double>(kAxisMin);
  return std::clamp(static_cast<int>(std::lround(r)), kAxisMin, kAxisMax);
}

int PedalToRaw(const PedalAxis& a, double p) {
  p = std::clamp(p, 0.0, 1.0);
  const double r = a.released + p * (static_cast<double>(a.pressed) - a.released);
  return std::clamp(static_cast<int>(std::lround(r)), kAxisMin, kAxisMax);
}

void ApplyAxisMap(const AxisMapEntry& e, const std::vector<int>& raw, teleop::OperatorInput* input) {
  auto has = [&](int axis) { return axis >= 0 && axis < static_cast<int>(raw.size()); };
  input->steer = has(e.steer.axis) ? MapSteer(e.steer, raw[e.steer.axis]) : 0.0;
  input->throttle = has(e.throttle.axis) ? MapPedal(e.throttle, raw[e.throttle.axis]) : 0.0;
  input->brake = has(e.brake.axis) ? MapPedal(e.brake, raw[e.brake.axis]) : 0.0;
}

int MaxAxis(const AxisMapEntry& e) { return std::max({e.steer.axis, e.throttle.axis, e.brake.axis}); }

const AxisMapEntry& BuiltinGameController() {
  // SDL_GameControllerAxis: LEFTX 0 (+ right), TRIGGERLEFT 4, TRIGGERRIGHT 5 (0 released ..
  // 32767 fully pressed).
  static const AxisMapEntry e =
      MakeBuiltin("", true, {0, true}, {5, 0, kAxisMax}, {4, 0, kAxisMax}, "built-in game controller map");
  return e;
}

const AxisMapEntry& BuiltinJoystick() {
  // Axis 1 is the stick's Y, negative up: up half = throttle, down half = brake.
  static const AxisMapEntry e =
      MakeBuiltin("", false, {0, true}, {1, 0, kAxisMin}, {1, 0, kAxisMax}, "built-in joystick map");
  return e;
}

const AxisMapEntry& BuiltinVirtualJoystick() {
  // The scripted virtual joystick writes + left directly and its pedals from released -32768 to
  // pressed 32767, the whole int16 range (the finest quantisation).
  static const AxisMapEntry e = MakeBuiltin(kVirtualJoystickName, false, {0, false}, {1, kAxisMin, kAxisMax},
                                            {2, kAxisMin, kAxisMax}, "built-in virtual joystick map");
  return e;
}

const AxisMapEntry* AxisMaps::Match(const std::string& name, const std::string& guid) const {
  const std::string lname = Lower(name), lguid = Lower(guid);
  for (const auto& e : devices) {
    const std::string m = Lower(e.match);
    if (lname.find(m) != std::string::npos || (!lguid.empty() && m == lguid)) return &e;
  }
  if (name == kVirtualJoystickName) return &BuiltinVirtualJoystick();
  return nullptr;
}

const AxisMapEntry& AxisMaps::Resolve(const std::string& name, const std::string& guid,
                                      bool is_game_controller) const {
  if (const AxisMapEntry* e = Match(name, guid)) return *e;
  return is_game_controller ? BuiltinGameController() : BuiltinJoystick();
}

AxisMaps LoadAxisMaps(const std::string& path) {
  AxisMaps maps;
  if (path.empty()) return maps;
  maps.file = path;
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the device axis map file");
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::Exception& ex) {
    const std::string where = ex.mark.is_null() ? ""
                                                : "line " + std::to_string(ex.mark.line + 1) + ", column " +
                                                      std::to_string(ex.mark.column + 1);
    throw InputError(path, where, ex.msg);
  }
  Fields top(path, root, "");
  if (!root.IsMap()) throw InputError(path, "", "expected a mapping with a `devices` list");
  top.OnlyKeys({"devices"});
  YAML::Node list = top.Get("devices");
  if (!list.IsSequence()) top.Fail("devices", "expected a list of device entries", list);
  for (std::size_t i = 0; i < list.size(); ++i) {
    Fields f(path, list[i], "devices[" + std::to_string(i) + "]");
    f.RequireMap();
    f.OnlyKeys({"match", "axes", "steer", "throttle", "brake"});
    AxisMapEntry e;
    e.match = f.String("match");
    if (e.match.empty()) f.Fail("match", "must not be empty (it would match every device)");
    if (f.Has("axes")) {
      const std::string axes = f.String("axes");
      if (axes == "controller") {
        e.controller = true;
      } else if (axes != "joystick") {
        f.Fail("axes", "'" + axes + "' is neither joystick nor controller");
      }
    }
    const Fields steer = f.Child("steer");
    steer.OnlyKeys({"axis", "invert"});
    e.steer.axis = static_cast<int>(steer.Int("axis", 0, kMaxAxisNumber));
    e.steer.invert = steer.Has("invert") ? steer.Bool("invert") : false;
    e.throttle = ReadPedal(f.Child("throttle"));
    e.brake = ReadPedal(f.Child("brake"));
    constexpr int kControllerAxes = 6;  // SDL_CONTROLLER_AXIS_MAX
    if (e.controller && MaxAxis(e) >= kControllerAxes) {
      f.Fail("axes", "controller axes are 0..5 (SDL_GameControllerAxis), an axis here is " +
                         std::to_string(MaxAxis(e)));
    }
    e.origin = path + ": devices[" + std::to_string(i) + "]";
    maps.devices.push_back(std::move(e));
  }
  return maps;
}

}  // namespace teleopsim::drive

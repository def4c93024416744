#include "src/sim/input_record.h"

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "common/errors.h"

namespace teleopsim::sim {
namespace {

constexpr const char* kMagic = "# teleopsim inputs 1:";
constexpr const char* kColumns =
    "t_us,t_s,wall_s,device,connected,end,end_reason,steer,throttle,brake,raw_axes,buttons,sent,steer_cmd_"
    "rad,"
    "speed_cmd_mps,accel_cmd_mps2,pose_x_m,pose_y_m,pose_yaw_rad,mu_cons";

// A free-text cell: no separators or quotes (device names are the driver's strings).
std::string Cell(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '"' || c == '\n' || c == '\r') c = ' ';
  return s;
}

std::string G17(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

struct ParamField {
  const char* name;
  double teleop::HumanInputParams::*field;
};
constexpr ParamField kParamFields[] = {
    {"steer_dead_zone", &teleop::HumanInputParams::steer_dead_zone},
    {"steer_gain", &teleop::HumanInputParams::steer_gain},
    {"steer_max_rad", &teleop::HumanInputParams::steer_max_rad},
    {"steer_rate_max_rad_s", &teleop::HumanInputParams::steer_rate_max_rad_s},
    {"full_pedal_speed_mps", &teleop::HumanInputParams::full_pedal_speed_mps},
    {"command_rate_hz", &teleop::HumanInputParams::command_rate_hz},
    {"brake_decel_mps2", &teleop::HumanInputParams::brake_decel_mps2},
};

std::vector<std::string> Split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

}  // namespace

std::string ScenarioToken(const std::string& name) {
  std::string t = name.empty() ? std::string("unnamed") : name;
  for (char& c : t)
    if (c == ' ' || c == '\t' || c == '=' || c == '\n' || c == '\r') c = '_';
  return t;
}

void WriteInputsCsv(const teleop::HumanStation& station, const std::string& scenario, Mode mode,
                    std::uint64_t seed, double max_time_s, const std::string& path) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw InputError(path, "--out", "cannot write the inputs record");
  f << kMagic << " scenario=" << ScenarioToken(scenario) << " mode=" << ChoiceName(kModeNames, mode)
    << " seed=" << seed << " max_time_s=" << G17(max_time_s);
  for (const auto& p : kParamFields) f << ' ' << p.name << '=' << G17(station.params().*p.field);
  f << '\n' << kColumns << '\n';
  char buf[512];
  for (const auto& r : station.Record()) {
    const teleop::OperatorInput& in = r.input;
    std::string axes;
    for (std::size_t i = 0; i < in.raw_axes.size(); ++i) {
      if (i > 0) axes += ' ';
      axes += std::to_string(in.raw_axes[i]);
    }
    f << r.t << ',' << G17(ToSeconds(r.t)) << ',';
    std::snprintf(buf, sizeof buf, "%.6f", in.wall_s);
    f << buf << ',' << Cell(in.device) << ',' << (in.connected ? 1 : 0) << ',' << (in.end ? 1 : 0) << ','
      << Cell(in.end_reason) << ',' << G17(in.steer) << ',' << G17(in.throttle) << ',' << G17(in.brake) << ','
      << axes << ',' << in.buttons << ',' << (r.sent ? 1 : 0);
    if (!r.sent) {
      f << ",,,,,,,\n";
      continue;
    }
    if (const auto* s = std::get_if<teleop::SteerCommand>(&*r.sent)) {
      std::snprintf(buf, sizeof buf, ",%.9g,%.9g,%.9g,,,,\n", s->steer_rad, s->speed_ref_mps, s->accel_mps2);
    } else {
      const auto& p = std::get<teleop::PoseCommand>(*r.sent);
      std::snprintf(buf, sizeof buf, ",,%.9g,,%.9g,%.9g,%.9g,%.9g\n", p.speed_ref_mps, p.x, p.y, p.yaw,
                    p.mu_cons);
    }
    f << buf;
  }
  if (!f) throw InputError(path, "--out", "cannot write the inputs record");
}

ReplayInput::ReplayInput(const std::string& path) : path_(path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, "--replay-inputs", "cannot open the file");
  std::string line;
  if (!std::getline(f, line) || line.rfind(kMagic, 0) != 0)
    throw InputError(
        path, "line 1",
        std::string("not an inputs record of `teleopsim drive` (expected '") + kMagic + " ...')");
  std::map<std::string, std::string> kv;
  for (const auto& tok : Split(line.substr(std::string(kMagic).size()), ' ')) {
    const auto eq = tok.find('=');
    if (eq != std::string::npos) kv[tok.substr(0, eq)] = tok.substr(eq + 1);
  }
  const auto need = [&](const char* key) -> const std::string& {
    const auto it = kv.find(key);
    if (it == kv.end()) throw InputError(path, std::string("line 1: ") + key, "missing");
    return it->second;
  };
  header_.scenario = need("scenario");
  const auto mode = ParseChoice(kModeNames, need("mode"));
  if (!mode) throw InputError(path, "line 1: mode", "unknown mode '" + kv["mode"] + "'");
  header_.mode = *mode;
  try {
    header_.seed = std::stoull(need("seed"));
    header_.max_time_s = std::stod(need("max_time_s"));
    for (const auto& p : kParamFields) header_.params.*p.field = std::stod(need(p.name));
  } catch (const std::logic_error&) {
    throw InputError(path, "line 1", "a header value is not a number");
  }
  try {
    header_.params.Validate();
  } catch (const InputError& e) {  // "<input>: FIELD: why" -> "PATH: line 1: FIELD: why"
    const std::string what = e.what(), prefix = "<input>: ";
    throw InputError(path, "line 1", what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what);
  }
  if (!std::getline(f, line) || line != kColumns)
    throw InputError(path, "line 2", "the column header is not inputs.csv's");
  int n = 2;
  SimTime last = -1;
  while (std::getline(f, line)) {
    ++n;
    if (line.empty()) continue;
    const auto c = Split(line, ',');
    const std::string where = "line " + std::to_string(n);
    if (c.size() != 20)
      throw InputError(path, where, "expected 20 columns, found " + std::to_string(c.size()));
    teleop::OperatorInput in;
    SimTime t = 0;
    try {
      std::size_t used = 0;
      t = std::stoll(c[0], &used);
      if (used != c[0].size()) throw std::invalid_argument("t_us");
      in.wall_s = std::stod(c[2]);
      in.steer = std::stod(c[7]);
      in.throttle = std::stod(c[8]);
      in.brake = std::stod(c[9]);
      in.buttons = static_cast<std::uint32_t>(std::stoul(c[11]));
      for (const auto& a : Split(c[10], ' '))
        if (!a.empty()) in.raw_axes.push_back(std::stoi(a));
    } catch (const std::logic_error&) {
      throw InputError(path, where, "a number column does not parse");
    }
    if (t <= last) throw InputError(path, where + ": t_us", "command instants must increase");
    if (c[4] != "0" && c[4] != "1") throw InputError(path, where + ": connected", "must be 0 or 1");
    if (c[5] != "0" && c[5] != "1") throw InputError(path, where + ": end", "must be 0 or 1");
    if (!(in.steer >= -1 && in.steer <= 1 && in.throttle >= 0 && in.throttle <= 1 && in.brake >= 0 &&
          in.brake <= 1))
      throw InputError(path, where, "steer must be in [-1, 1], throttle and brake in [0, 1]");
    in.device = c[3];
    in.connected = c[4] == "1";
    in.end = c[5] == "1";
    in.end_reason = c[6];
    last = t;
    rows_.emplace_back(t, std::move(in));
  }
  if (rows_.empty()) throw InputError(path, "line 3", "no input rows");
}

teleop::OperatorInput ReplayInput::Sample(SimTime now) {
  if (next_ >= rows_.size()) {
    teleop::OperatorInput end;
    end.end = true;
    end.end_reason = "end of the recorded inputs";
    end.device = "replay";
    return end;
  }
  const auto& [t, in] = rows_[next_];
  if (t != now) {
    char buf[200];
    std::snprintf(
        buf, sizeof buf,
        "no row at the command instant t = %.6f s (next recorded: %.6f s): the scenario, its command "
        "rate or the run differ from the drive's",
        ToSeconds(now), ToSeconds(t));
    throw InputError(path_, "t_us", buf);
  }
  ++next_;
  return in;
}

}  // namespace teleopsim::sim

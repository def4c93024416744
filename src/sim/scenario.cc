#include "src/sim/scenario.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "common/units.h"
#include "src/sim/scenario_override.h"
#include "src/sim/yaml_reader.h"
#include "src/sumo/sumo_inputs.h"

#ifndef TELEOPSIM_SUMO_HOME
#define TELEOPSIM_SUMO_HOME "/usr/share/sumo"
#endif

namespace teleopsim::sim {
namespace fs = std::filesystem;

namespace {

// Smooth 0 -> 1 ramp over [0, 1] with zero slope at both ends: continuous heading.
double CosRamp(double u) {
  if (u <= 0) return 0.0;
  if (u >= 1) return 1.0;
  return 0.5 * (1.0 - std::cos(M_PI * u));
}

// $NAME and ${NAME} (NAME: letters, digits, '_', not starting with a digit) replaced by the
// environment variable's value; any other '$' stays as it is. An unset variable, or a '${'
// without its '}', is an InputError naming the field.
std::string ExpandEnvironment(const std::string& file, const std::string& field, const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '$' || i + 1 >= text.size()) {
      out += text[i];
      continue;
    }
    const bool braced = text[i + 1] == '{';
    const std::size_t b = i + (braced ? 2 : 1);
    std::size_t e = b;
    while (e < text.size() && (std::isalnum(static_cast<unsigned char>(text[e])) || text[e] == '_')) ++e;
    const std::string name = text.substr(b, e - b);
    if (braced && (e >= text.size() || text[e] != '}'))
      throw InputError(file, field, "'${' without a closing '}' (or not a variable name) in '" + text + "'");
    if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) {
      out += text[i];
      continue;
    }
    const char* value = std::getenv(name.c_str());
    // SUMO_HOME unset: the SUMO this build links (Debian's /usr/share/sumo), so the shipped
    // scenarios on SUMO's own networks run without it.
    if (!value && name == "SUMO_HOME") value = TELEOPSIM_SUMO_HOME;
    if (!value)
      throw InputError(file, field, "environment variable " + name + " is not set (in '" + text + "')");
    out += value;
    i = braced ? e : e - 1;
  }
  return out;
}

// Environment variables expanded, then relative to the scenario file.
std::string Resolve(const std::string& scenario_file, const std::string& field, const std::string& rel) {
  const fs::path p(ExpandEnvironment(scenario_file, field, rel));
  if (p.is_absolute()) return p.string();
  return (fs::path(scenario_file).parent_path() / p).lexically_normal().string();
}

std::string RequireFile(const YamlReader& r, const std::string& key) {
  const std::string path = Resolve(r.file(), r.Field(key), r.String(key));
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) r.Fail(key, "file not found: " + path);
  return path;
}

// A list of files (sumo.demand, sumo.additional), each resolved and required to exist.
std::vector<sumo::InputFile> RequireFiles(const YamlReader& r, const std::string& key) {
  std::vector<sumo::InputFile> out;
  if (!r.Has(key)) return out;
  const auto files = r.Strings(key);
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string field = r.Field(key) + "[" + std::to_string(i) + "]";
    const std::string p = Resolve(r.file(), field, files[i]);
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) throw InputError(r.file(), field, "file not found: " + p);
    out.push_back({p, field});
  }
  return out;
}

// The sumo block's files and options: sumo.net or sumo.config (a .sumocfg), plus sumo.demand
// and sumo.additional, all checked (sumo/sumo_inputs.h) before SUMO ever starts.
void ParseSumoInputs(const YamlReader& sumo, Scenario& sc) {
  // Options teleopsim sets itself: SUMO rejects an option given twice, and these would send
  // SUMO's messages elsewhere than OUT/sumo.log (sumo/session.h).
  for (std::size_t i = 0; i < sc.sumo_options.size(); ++i) {
    const std::string name = sumo::SumoOptionName(sc.sumo_options[i]);
    if (name == "log" || name == "l" || name == "message-log" || name == "error-log")
      throw InputError(sumo.file(), sumo.Field("options") + "[" + std::to_string(i) + "]",
                       "teleopsim sets SUMO's log files itself (" + sc.sumo_options[i] +
                           "): SUMO's messages go to OUT/sumo.log (docs/networks.md, \"SUMO's messages\")");
  }
  std::vector<sumo::InputFile> demand, additional;
  if (sumo.Has("config")) {
    if (sumo.Has("net"))
      sumo.Fail("net", "give either sumo.net or sumo.config (whose <input> names the network), not both");
    sc.sumo_config_file = RequireFile(sumo, "config");
    const sumo::SumoConfigFile cfg = sumo::ReadSumoConfig(sc.sumo_config_file);
    const std::string name = fs::path(cfg.file).filename().string();
    sc.net_file = cfg.net_file;
    for (const auto& f : cfg.route_files) demand.push_back({f, name + ": input.route-files"});
    for (const auto& f : cfg.additional_files) additional.push_back({f, name + ": input.additional-files"});
    // The .sumocfg's options, less those sumo.options gives too (SUMO takes each once).
    std::set<std::string> user;
    for (const auto& o : sc.sumo_options)
      if (const std::string n = sumo::SumoOptionName(o); !n.empty()) user.insert(n);
    std::vector<std::string> overridden;
    for (std::size_t i = 0; i + 1 < cfg.options.size(); i += 2) {
      const std::string n = sumo::SumoOptionName(cfg.options[i]);
      if (user.count(n)) {
        overridden.push_back(n);
        continue;
      }
      sc.sumo_config_options.push_back(cfg.options[i]);
      sc.sumo_config_options.push_back(cfg.options[i + 1]);
    }
    sc.sumo_notes = cfg.notes;
    if (!overridden.empty()) {
      std::string list;
      for (const auto& n : overridden) list += (list.empty() ? "" : ", ") + n;
      sc.sumo_notes.push_back(name + ": options overridden by sumo.options: " + list);
    }
  } else {
    if (!sumo.Has("net")) sumo.Fail("net", "missing required field (or give sumo.config, a .sumocfg)");
    sc.net_file = RequireFile(sumo, "net");
  }
  for (auto& f : RequireFiles(sumo, "demand")) demand.push_back(std::move(f));
  for (auto& f : RequireFiles(sumo, "additional")) additional.push_back(std::move(f));
  const sumo::SumoInputCheck check = sumo::CheckSumoInputs(sc.net_file, demand, additional);
  for (const auto& f : demand) sc.demand_files.push_back(f.path);
  sc.additional_files = check.additional_files;
  sc.sumo_notes.insert(sc.sumo_notes.end(), check.notes.begin(), check.notes.end());
}

// network.<direction>.loss: {model: bernoulli, rate} or {model: gilbert_elliott, rate,
// burst_packets, loss_good (0), loss_bad (1)}.
teleop::LossSpec ParseLoss(const YamlReader& r) {
  teleop::LossSpec l;
  const std::string model = r.Enum("model", {"bernoulli", "gilbert_elliott"}, "bernoulli");
  if (model == "bernoulli") {
    r.AllowOnly({"model", "rate"});
    l.kind = teleop::LossSpec::Kind::kBernoulli;
    l.rate = r.InRange("rate", 0.0, 0.999);
  } else {
    r.AllowOnly({"model", "rate", "burst_packets", "loss_good", "loss_bad"});
    l.kind = teleop::LossSpec::Kind::kGilbertElliott;
    l.rate = r.InRange("rate", 0.0, 0.999);
    l.burst_packets = r.InRange("burst_packets", 1.0, 1e6, 5.0);
    l.loss_good = r.InRange("loss_good", 0.0, 0.999, 0.0);
    l.loss_bad = r.InRange("loss_bad", 0.001, 1.0, 1.0);
  }
  l.Validate(r.file(), r.path());
  return l;
}

// network.<direction>.jitter: {model: ar1, sigma_ms, correlation (0)}.
teleop::JitterSpec ParseJitter(const YamlReader& r) {
  r.AllowOnly({"model", "sigma_ms", "correlation"});
  (void)r.Enum("model", {"ar1"}, "ar1");
  teleop::JitterSpec j;
  j.kind = teleop::JitterSpec::Kind::kAr1;
  j.sigma_ms = r.InRange("sigma_ms", 0.0, 10'000.0);
  j.correlation = r.InRange("correlation", 0.0, 0.999, 0.0);
  j.Validate(r.file(), r.path());
  return j;
}

teleop::DelaySpec ParseDelay(const YamlReader& r) {
  r.AllowOnly({"model", "ms", "xi", "mu_ms", "sigma_ms", "file", "at_end", "loss", "jitter"});
  teleop::DelaySpec d;
  const std::string model = r.Enum("model", {"constant", "gev", "trace"}, "constant");
  if (model == "constant") {
    d.kind = teleop::DelaySpec::Kind::kConstant;
    d.constant_ms = r.InRange("ms", 0.0, 60'000.0);
  } else if (model == "gev") {
    d.kind = teleop::DelaySpec::Kind::kGev;
    d.xi = r.InRange("xi", -1.0, 0.99, 0.29);
    d.mu_ms = r.InRange("mu_ms", 0.0, 60'000.0, 200.0);
    d.sigma_ms = r.Positive("sigma_ms", 9.0);
    if (d.xi > 0 && d.mu_ms - d.sigma_ms / d.xi < 0)
      r.Fail("mu_ms", "GEV lower bound mu - sigma/xi is negative: delays cannot be negative");
  } else {
    d.kind = teleop::DelaySpec::Kind::kTrace;
    d.trace_path = RequireFile(r, "file");
    // Read and validate the trace now (errors name the trace file, line and column): a bad
    // trace must fail while loading, not after SUMO has started in the first mode's run.
    (void)teleop::LoadDelayTrace(d.trace_path);
    d.trace_loop = r.Enum("at_end", {"loop", "stop"}, "loop") == "loop";
  }
  return d;
}

Maneuver ParseManeuver(const YamlReader& r) {
  Maneuver m;
  const std::string type = r.Enum("type", {"double_lane_change", "slalom"}, "");
  if (type == "double_lane_change") {
    r.AllowOnly({"type", "begin_m", "offset_m", "ramp_m", "hold_m"});
    m.type = Maneuver::Type::kDoubleLaneChange;
    m.offset_m = r.InRange("offset_m", -10.0, 10.0, 3.5);
    m.ramp_m = r.Positive("ramp_m", 15.0);
    m.hold_m = r.InRange("hold_m", 0.0, 1000.0, 15.0);
  } else {
    r.AllowOnly({"type", "begin_m", "amplitude_m", "wavelength_m", "cycles"});
    m.type = Maneuver::Type::kSlalom;
    m.amplitude_m = r.InRange("amplitude_m", -5.0, 5.0, 1.2);
    m.wavelength_m = r.Positive("wavelength_m", 24.0);
    m.cycles = r.Int("cycles", 3);
    if (m.cycles < 1 || m.cycles > 100) r.Fail("cycles", "must be in [1, 100]");
  }
  m.begin_m = r.InRange("begin_m", 0.0, 1e5, 0.0);
  return m;
}

// sumo.scripted_events: in at_s order; a vehicle id that no demand file defines is an error
// here (a misspelt id would otherwise only warn when the event is due); a release needs an
// earlier brake of the same vehicle.
std::vector<sumo::ScriptedEvent> ParseScriptedEvents(const YamlReader& sumo_node,
                                                     const std::vector<std::string>& demand_files) {
  std::vector<sumo::ScriptedEvent> out;
  for (const auto& r : sumo_node.List("scripted_events")) {
    sumo::ScriptedEvent e;
    e.vehicle = r.String("vehicle");
    if (e.vehicle.empty()) r.Fail("vehicle", "must not be empty");
    if (!sumo::DemandDefinesVehicle(demand_files, e.vehicle))
      r.Fail("vehicle", "no <vehicle>, <trip> or <flow> in sumo.demand defines a vehicle '" + e.vehicle +
                            "' (flow vehicles are FLOW.0, FLOW.1, ...)");
    e.at_s = r.InRange("at_s", 0.0, 1e6);
    if (!out.empty() && e.at_s < out.back().at_s)
      r.Fail("at_s", "events must be in at_s order (the previous one is at " +
                         std::to_string(out.back().at_s) + " s)");
    if (!r.Has("action")) r.Fail("action", "missing required field");
    const std::string action = r.Enum("action", {"brake", "release"}, "");
    if (action == "brake") {
      r.AllowOnly({"vehicle", "at_s", "action", "decel_mps2", "to_speed_mps"});
      e.action = sumo::ScriptedEvent::Action::kBrake;
      // Up to 12 m/s^2 (1.2 g): beyond what tyres on a dry road give, so any real brake fits.
      e.decel_mps2 = r.InRange("decel_mps2", 0.0, 12.0, std::nullopt, /*lo_open=*/true);
      e.to_speed_mps = r.InRange("to_speed_mps", 0.0, 70.0, 0.0);
    } else {
      r.AllowOnly({"vehicle", "at_s", "action"});
      e.action = sumo::ScriptedEvent::Action::kRelease;
      const bool braked = std::any_of(out.begin(), out.end(), [&](const sumo::ScriptedEvent& b) {
        return b.vehicle == e.vehicle && b.action == sumo::ScriptedEvent::Action::kBrake;
      });
      if (!braked) r.Fail("action", "release of '" + e.vehicle + "' needs an earlier brake of that vehicle");
    }
    out.push_back(e);
  }
  return out;
}

std::vector<Eigen::Vector2d> ParsePolygon(const YamlReader& r, const std::string& key) {
  std::vector<Eigen::Vector2d> poly;
  for (const auto& p : r.List(key)) {
    if (!p.node().IsSequence() || p.node().size() != 2) p.Fail("", "polygon vertex must be [x, y]");
    double x = 0, y = 0;
    if (!YAML::convert<double>::decode(p.node()[0], x) || !YAML::convert<double>::decode(p.node()[1], y))
      p.Fail("", "polygon vertex must be two numbers");
    poly.emplace_back(x, y);
  }
  if (poly.size() < 3) r.Fail(key, "a polygon needs at least 3 vertices");
  return poly;
}

// Band (start_m..end_m) or polygon; shared by friction patches and wind zones.
template <class Zone>
void ParseExtent(const YamlReader& r, Zone& z) {
  if (r.Has("polygon")) {
    if (r.Has("start_m") || r.Has("end_m"))
      r.Fail("polygon", "give either polygon or start_m/end_m, not both");
    z.polygon = ParsePolygon(r, "polygon");
  } else {
    z.start_m = r.InRange("start_m", 0.0, 1e6);
    z.end_m = r.Number("end_m");
    if (!(z.end_m > z.start_m)) r.Fail("end_m", "must be greater than start_m");
    z.half_width_m = r.Positive("half_width_m", z.half_width_m);
  }
  z.blend_m = r.InRange("blend_m", 0.0, 100.0, z.blend_m);
}

}  // namespace

double Maneuver::Length() const {
  switch (type) {
    case Type::kDoubleLaneChange:
      return 2 * ramp_m + hold_m;
    case Type::kSlalom:
      return cycles * wavelength_m;
    case Type::kNone:
      return 0.0;
  }
  return 0.0;
}

double Maneuver::Offset(double u) const {
  switch (type) {
    case Type::kDoubleLaneChange:
      // Up over ramp_m, hold, back down over ramp_m (cosine ramps: continuous heading).
      return offset_m * (CosRamp(u / ramp_m) - CosRamp((u - ramp_m - hold_m) / ramp_m));
    case Type::kSlalom:
      // One-sided slalom A (1 - cos(2 pi u / lambda)): swings between 0 and 2A to the left,
      // zero slope at both ends (continuous heading), stays inside the two ego lanes.
      if (u <= 0 || u >= Length()) return 0.0;
      return amplitude_m * (1.0 - std::cos(2 * M_PI * u / wavelength_m));
    case Type::kNone:
      return 0.0;
  }
  return 0.0;
}

Eigen::Vector2d WindZone::Velocity() const {
  // Blowing FROM compass bearing b (clockwise from north): the air moves towards b + 180.
  const double v = KmhToMps(speed_kmh);
  const double b = DegToRad(from_deg);
  return Eigen::Vector2d(-v * std::sin(b), -v * std::cos(b));
}

double Scenario::SpeedKmh(Mode mode) const {
  auto it = mode_speed_kmh.find(mode);
  return it == mode_speed_kmh.end() ? speed_kmh : it->second;
}

std::string SrptHorizonProblem(double horizon_s) {
  if (!(horizon_s >= 0.1 && horizon_s <= 5.0)) return "must be in [0.1, 5] s";
  const double intervals = horizon_s / teleop::kNmpcPeriodS;
  if (std::abs(intervals - std::round(intervals)) > 1e-6)
    return "must be a whole multiple of the 0.02 s NMPC period (e.g. 0.5, 1.0, 1.5)";
  return "";
}

namespace {

Scenario ParseScenario(const YamlReader& root, const std::string& path) {
  root.AllowOnly({"name", "description", "seed", "sumo", "ego", "speed_kmh", "mode_speed_kmh", "sections",
                  "road", "friction", "wind", "network", "operator", "vehicle_side", "srpt", "smith", "end"});
  Scenario sc;
  sc.file = path;
  sc.name = root.String("name");
  sc.seed = root.UInt64("seed", 1);

  const YamlReader sumo = root.Child("sumo");
  sumo.AllowOnly({"net", "config", "demand", "additional", "step_s", "warmup_s", "options", "signal_priority",
                  "scripted_events"});
  if (sumo.Has("options")) sc.sumo_options = sumo.Strings("options");
  ParseSumoInputs(sumo, sc);
  sc.sumo_step_s = sumo.InRange("step_s", 0.001, 1.0, 0.02);
  // The plant ticks at 1 ms: the SUMO step must be a whole number of ticks.
  const double ticks = sc.sumo_step_s * 1000.0;
  if (std::abs(ticks - std::round(ticks)) > 1e-9) sumo.Fail("step_s", "must be a multiple of 0.001 s");
  sc.sumo_warmup_s = sumo.InRange("warmup_s", 0.0, 3600.0, 0.0);
  sc.signal_priority = sumo.Bool("signal_priority", false);
  if (sumo.Has("scripted_events")) sc.scripted_events = ParseScriptedEvents(sumo, sc.demand_files);

  const YamlReader ego = root.Child("ego");
  ego.AllowOnly({"vehicle", "controller_model", "route", "start_m", "end_m", "reference",
                 "plant_cornering_stiffness_scale"});
  sc.plant_cornering_stiffness_scale = ego.InRange("plant_cornering_stiffness_scale", 0.1, 5.0, 1.0);
  sc.vehicle_file = RequireFile(ego, "vehicle");
  if (ego.Has("controller_model")) sc.controller_model_file = RequireFile(ego, "controller_model");
  const YamlReader route = ego.Child("route");
  route.AllowOnly({"edges", "lane"});
  sc.route_edges = route.Strings("edges");
  if (sc.route_edges.empty()) route.Fail("edges", "the ego route needs at least one edge");
  // lane: an index on every edge (0 = rightmost), a list of one index per edge, or a vehicle
  // class whose rightmost allowed lane is taken on each edge (sumo::LaneChoice).
  if (route.Has("lane")) {
    route.MarkRead("lane");
    const YAML::Node lane = route.node()["lane"];
    if (lane.IsSequence()) {
      std::vector<int> per_edge;
      for (const double v : route.Numbers("lane")) {
        if (v < 0 || v != std::floor(v) || v > 64)
          route.Fail("lane", "lane indices must be whole numbers >= 0");
        per_edge.push_back(static_cast<int>(v));
      }
      if (per_edge.size() != sc.route_edges.size())
        route.Fail("lane", "gives " + std::to_string(per_edge.size()) + " lane indices for " +
                               std::to_string(sc.route_edges.size()) + " route edges (one per edge)");
      sc.route_lane = sumo::LaneChoice::PerEdge(per_edge);
    } else if (int k = 0; YAML::convert<int>::decode(lane, k)) {
      if (k < 0) route.Fail("lane", "must be >= 0");
      sc.route_lane = sumo::LaneChoice(k);
    } else {
      // The ego is a passenger car in SUMO (its vType copies DEFAULT_VEHTYPE), so it can be
      // mapped only onto lanes that allow passenger cars.
      sc.route_lane = sumo::LaneChoice::Class(route.Enum("lane", {"passenger"}, "passenger"));
    }
  }
  sc.start_m = ego.InRange("start_m", 0.0, 1e6, 5.0);
  if (ego.Has("end_m")) {
    sc.end_m = ego.Number("end_m");
    if (!(*sc.end_m > sc.start_m)) ego.Fail("end_m", "must be greater than start_m");
  }
  if (ego.Has("reference")) {
    const YamlReader ref = ego.Child("reference");
    ref.AllowOnly({"spacing_m", "smoothing_m", "method", "tube_m"});
    sc.reference_spacing_m = ref.InRange("spacing_m", 0.05, 0.5, 0.25);
    sc.reference_method = ref.Choose("method", kReferenceMethodNames, ReferenceMethod::kMovingAverage);
    if (sc.reference_method == ReferenceMethod::kTube && ref.Has("smoothing_m"))
      ref.Fail("smoothing_m", "is the moving_average window; the tube method takes tube_m");
    if (sc.reference_method == ReferenceMethod::kMovingAverage && ref.Has("tube_m"))
      ref.Fail("tube_m", "belongs to method: tube");
    sc.reference_smoothing_m = ref.InRange("smoothing_m", 0.0, 50.0, 4.0);
    sc.reference_tube_m = ref.InRange("tube_m", 0.05, 2.0, 0.5);
  }

  sc.speed_kmh = root.InRange("speed_kmh", 0.0, 150.0, 20.0, /*lo_open=*/true);
  if (root.Has("mode_speed_kmh")) {
    const YamlReader ms = root.Child("mode_speed_kmh");
    std::set<std::string> names;
    for (const auto& c : kModeNames) names.insert(c.name);
    ms.AllowOnly(names);
    for (const auto& c : kModeNames)
      if (ms.Has(c.name)) sc.mode_speed_kmh[c.value] = ms.InRange(c.name, 0.0, 150.0, std::nullopt, true);
  }

  if (root.Has("sections")) {
    double prev_end = -1;
    for (const auto& s : root.List("sections")) {
      s.AllowOnly({"id", "name", "kind", "start_m", "end_m", "mu_cons", "maneuver"});
      Section sec;
      sec.id = s.String("id");
      sec.name = s.String("name", sec.id);
      sec.kind = s.Enum(
          "kind",
          {"straight", "cornering", "double_lane_change", "low_adhesion", "crosswind", "slalom", "urban"},
          "cornering");
      sec.start_m = s.InRange("start_m", 0.0, 1e6);
      sec.end_m = s.Number("end_m");
      if (!(sec.end_m > sec.start_m)) s.Fail("end_m", "must be greater than start_m");
      if (sec.start_m < prev_end)
        s.Fail("start_m", "sections must be in order and must not overlap (previous ends at " +
                              std::to_string(prev_end) + ")");
      prev_end = sec.end_m;
      sec.mu_cons = s.InRange("mu_cons", 0.0, 1.5, teleop::kDefaultMuCons, true);
      if (s.Has("maneuver")) {
        sec.maneuver = ParseManeuver(s.Child("maneuver"));
        if (sec.start_m + sec.maneuver.begin_m + sec.maneuver.Length() > sec.end_m + 1e-9)
          s.Fail("maneuver", "the manoeuvre (begin_m + length) extends beyond the section's end_m");
      }
      for (const auto& other : sc.sections)
        if (other.id == sec.id) s.Fail("id", "duplicate section id '" + sec.id + "'");
      sc.sections.push_back(sec);
    }
  }

  if (root.Has("road")) {
    const YamlReader road = root.Child("road");
    road.AllowOnly({"mu"});
    sc.base_mu = road.InRange("mu", 0.0, 1.5, 1.0, true);
  }
  if (root.Has("friction")) {
    for (const auto& f : root.List("friction")) {
      f.AllowOnly({"mu", "start_m", "end_m", "half_width_m", "polygon", "blend_m"});
      FrictionPatch p;
      p.mu = f.InRange("mu", 0.0, 1.5, std::nullopt, true);
      ParseExtent(f, p);
      sc.friction.push_back(p);
    }
  }
  if (root.Has("wind")) {
    for (const auto& w : root.List("wind")) {
      w.AllowOnly({"speed_kmh", "from_deg", "start_m", "end_m", "half_width_m", "polygon", "blend_m"});
      WindZone z;
      z.speed_kmh = w.InRange("speed_kmh", 0.0, 300.0);
      z.from_deg = w.InRange("from_deg", 0.0, 360.0, 315.0);
      ParseExtent(w, z);
      sc.wind.push_back(z);
    }
  }

  // Network: paper defaults (uplink 60 ms constant, downlink GEV(0.29, 200 ms, 9 ms)).
  sc.link.uplink.kind = teleop::DelaySpec::Kind::kConstant;
  sc.link.uplink.constant_ms = 60.0;
  sc.link.downlink.kind = teleop::DelaySpec::Kind::kGev;
  if (root.Has("network")) {
    const YamlReader net = root.Child("network");
    net.AllowOnly({"uplink", "downlink", "frame_rate_hz", "command_rate_hz", "outages"});
    for (const char* dir : {"uplink", "downlink"}) {
      if (!net.Has(dir)) continue;
      const YamlReader d = net.Child(dir);
      const bool up = std::string(dir) == "uplink";
      (up ? sc.link.uplink : sc.link.downlink) = ParseDelay(d);
      if (d.Has("loss")) (up ? sc.link.uplink_loss : sc.link.downlink_loss) = ParseLoss(d.Child("loss"));
      if (d.Has("jitter"))
        (up ? sc.link.uplink_jitter : sc.link.downlink_jitter) = ParseJitter(d.Child("jitter"));
    }
    sc.link.frame_rate_hz = net.InRange("frame_rate_hz", 1.0, 1000.0, 30.0);
    sc.link.command_rate_hz = net.InRange("command_rate_hz", 1.0, 1000.0, 30.0);
    if (net.Has("outages")) {
      for (const auto& o : net.List("outages")) {
        o.AllowOnly({"direction", "from_s", "to_s"});
        LinkConfig::Outage out;
        out.direction = o.Choose("direction", kLinkDirectionNames, LinkDirection::kBoth);
        out.from_s = o.InRange("from_s", 0.0, 1e6);
        out.to_s = o.Number("to_s");
        if (!(out.to_s > out.from_s)) o.Fail("to_s", "must be greater than from_s");
        sc.link.outages.push_back(out);
      }
    }
  }
  if (root.Has("operator")) {
    const YamlReader op = root.Child("operator");
    op.AllowOnly({"stanley_k", "longitudinal", "reaction_s", "time_headway_s", "jam_distance_m",
                  "max_accel_mps2", "comfort_decel_mps2", "max_decel_mps2", "stop_line_jam_m",
                  "critical_gap_s", "corridor_margin_m", "perception_range_m", "curve_lateral_accel_mps2",
                  "drive_off_m", "max_nudge_m"});
    sc.stanley_k = op.Positive("stanley_k", 0.7);
    auto& lp = sc.longitudinal;
    lp.law = op.Choose("longitudinal", kLongitudinalNames, Longitudinal::kTraffic);
    lp.reaction_s = op.InRange("reaction_s", 0.0, 3.0, lp.reaction_s);
    lp.time_headway_s = op.InRange("time_headway_s", 0.0, 10.0, lp.time_headway_s);
    lp.jam_distance_m = op.InRange("jam_distance_m", 0.0, 20.0, lp.jam_distance_m);
    lp.max_accel_mps2 = op.InRange("max_accel_mps2", 0.05, 10.0, lp.max_accel_mps2);
    lp.comfort_decel_mps2 = op.InRange("comfort_decel_mps2", 0.05, 10.0, lp.comfort_decel_mps2);
    lp.max_decel_mps2 = op.InRange("max_decel_mps2", lp.comfort_decel_mps2, 15.0, lp.max_decel_mps2);
    lp.stop_line_jam_m = op.InRange("stop_line_jam_m", 0.0, 20.0, lp.stop_line_jam_m);
    lp.critical_gap_s = op.InRange("critical_gap_s", 0.0, 20.0, lp.critical_gap_s);
    lp.curve_lateral_accel_mps2 =
        op.InRange("curve_lateral_accel_mps2", 0.0, 10.0, lp.curve_lateral_accel_mps2);
    const double margin = op.InRange("corridor_margin_m", 0.0, 3.0, 0.3);
    sc.perception_range_m = op.InRange("perception_range_m", 10.0, 500.0, 80.0);
    sc.longitudinal.corridor.range_m = sc.perception_range_m;
    sc.longitudinal.corridor_margin_m = margin;
    sc.longitudinal.max_nudge_m = op.InRange("max_nudge_m", 0.0, 1.5, sc.longitudinal.max_nudge_m);
    sc.longitudinal.corridor.drive_off_m =
        op.InRange("drive_off_m", 0.0, 20.0, sc.longitudinal.corridor.drive_off_m);
  }
  if (root.Has("vehicle_side")) {
    const YamlReader vs = root.Child("vehicle_side");
    vs.AllowOnly({"aeb", "aeb_ttc_s"});
    sc.aeb = vs.Bool("aeb", false);
    sc.aeb_ttc_s = vs.InRange("aeb_ttc_s", 0.1, 5.0, 1.0);
  }
  if (root.Has("srpt")) {
    const YamlReader sr = root.Child("srpt");
    sr.AllowOnly({"horizon_s", "pose_timeout_s", "cost_scaling", "kkt_solver", "decel_max_per_mu", "solver"});
    sc.srpt_horizon_s = sr.Number("horizon_s", 1.0);
    if (const std::string why = SrptHorizonProblem(sc.srpt_horizon_s); !why.empty())
      sr.Fail("horizon_s", why);
    sc.srpt_pose_timeout_s = sr.Positive("pose_timeout_s", 1.0);
    sc.srpt_cost_scaling = sr.Choose("cost_scaling", kCostScalingNames, CostScaling::kAcados);
    sc.srpt_kkt_solver = sr.Choose("kkt_solver", kKktSolverNames, KktSolver::kRiccati);
    sc.srpt_solver = sr.Choose("solver", kNmpcSolverNames, NmpcSolverKind::kIpopt);
    sc.srpt_decel_max_per_mu = sr.InRange("decel_max_per_mu", 0.5, 12.0, 4.0);
  }
  if (root.Has("smith")) {
    const YamlReader sm = root.Child("smith");
    sm.AllowOnly({"form"});
    sc.smith_form = sm.Choose("form", kSmithFormNames, SmithFormChoice::kSe2);
  }
  if (root.Has("end")) {
    const YamlReader end = root.Child("end");
    end.AllowOnly({"left_road_m", "stop_on_collision", "max_time_s"});
    sc.left_road_m = end.Positive("left_road_m", 4.0);
    sc.stop_on_collision = end.Bool("stop_on_collision", true);
    sc.max_time_s = end.InRange("max_time_s", 0.0, 1e6, 0.0);
  }
  return sc;
}

}  // namespace

Scenario LoadScenario(const std::string& path, const std::vector<ScenarioOverride>& overrides) {
  const YamlReader root = YamlReader::FromFile(path);
  std::vector<std::string> fields;
  for (const auto& o : overrides) {
    fields.push_back(ApplyOverride(root.node(), path, o));
    root.MarkSetBy(fields.back(), "--set " + o.key + "=" + o.value);
  }
  Scenario sc = ParseScenario(root, path);
  for (std::size_t i = 0; i < overrides.size(); ++i)
    if (!root.log().read.count(fields[i]))
      throw InputError(path, "--set " + overrides[i].key,
                       "the scenario does not read " + fields[i] +
                           " (not a field of the schema here, scenarios/README.md; e.g. a parameter of "
                           "another delay model or manoeuvre type)");
  sc.overrides = overrides;
  return sc;
}

}  // namespace teleopsim::sim

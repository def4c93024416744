#include "src/sim/results.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "common/errors.h"
#include "common/units.h"

namespace teleopsim::sim {
namespace fs = std::filesystem;
using nlohmann::ordered_json;

double Round(double v, int decimals) {
  if (!std::isfinite(v)) return v;
  const double f = std::pow(10.0, decimals);
  const double r = std::round(v * f) / f;
  return r == 0.0 ? 0.0 : r;  // no "-0.0"
}

namespace {

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path, "", "cannot write file");
  out << text;
  if (!out) throw InputError(path, "", "write failed");
}

std::string SectionId(const World& w, int idx) {
  return idx >= 0 ? w.sections[static_cast<std::size_t>(idx)].id : "";
}

ordered_json SectionJson(const SectionResult& s) {
  ordered_json j;
  j["id"] = s.range.id;
  j["name"] = s.range.name;
  j["kind"] = s.range.kind;
  j["start_m"] = Round(s.range.start_m, 2);
  j["end_m"] = Round(s.range.end_m, 2);
  j["rms_lateral_m"] = Round(s.metrics.rms_lateral_m, 4);
  j["max_abs_lateral_m"] = Round(s.metrics.max_abs_lateral_m, 4);
  j["covered_m"] = Round(s.metrics.covered_m, 2);
  j["complete"] = s.metrics.complete;
  return j;
}

// A number rounded for the JSON text, or null when it has no value (NaN: kNoValue).
ordered_json OptionalNumber(double v, int decimals) {
  return std::isfinite(v) ? ordered_json(Round(v, decimals)) : ordered_json(nullptr);
}

double NumberOrNoValue(const ordered_json& j) { return j.is_null() ? kNoValue : j.get<double>(); }

ordered_json SafetyJson(const SafetyMetrics& m) {
  ordered_json j;
  j["min_ttc_s"] = OptionalNumber(m.min_ttc_s, 3);
  j["time_ttc_below_1_5_s"] = Round(m.time_ttc_below_s, 3);
  j["min_time_headway_s"] = OptionalNumber(m.min_time_headway_s, 3);
  j["red_light_violations"] = m.red_light_violations;
  j["stops"] = m.stops;
  j["hard_brakes"] = m.hard_brakes;
  j["aeb_activations"] = m.aeb_activations;
  ordered_json c = ordered_json::array();
  for (const auto& k : m.collisions)
    c.push_back({{"t_s", Round(k.t_s, 3)}, {"other_id", k.other_id}, {"role", k.role}});
  j["collisions"] = c;
  j["trip_time_s"] = Round(m.trip_time_s, 3);
  j["mean_speed_mps"] = Round(m.mean_speed_mps, 3);
  return j;
}

SafetyMetrics ParseSafety(const ordered_json& j) {
  SafetyMetrics m;
  m.min_ttc_s = NumberOrNoValue(j.at("min_ttc_s"));
  m.time_ttc_below_s = j.at("time_ttc_below_1_5_s").get<double>();
  m.min_time_headway_s = NumberOrNoValue(j.at("min_time_headway_s"));
  m.red_light_violations = j.at("red_light_violations").get<int>();
  m.stops = j.at("stops").get<int>();
  m.hard_brakes = j.at("hard_brakes").get<int>();
  m.aeb_activations = j.at("aeb_activations").get<int>();
  for (const auto& c : j.at("collisions"))
    m.collisions.push_back(
        {c.at("t_s").get<double>(), c.at("other_id").get<std::string>(), c.at("role").get<std::string>()});
  m.trip_time_s = j.at("trip_time_s").get<double>();
  m.mean_speed_mps = j.at("mean_speed_mps").get<double>();
  return m;
}

// "1.234" or "" for no value (NaN), for the CSV.
std::string CsvNumber(double v, const char* format) {
  if (!std::isfinite(v)) return "";
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v == 0.0 ? 0.0 : v);  // no "-0.0000"
  return buf;
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// A CSV number field: "" is no value; false when the field is not a number.
bool ParseCsvNumber(const std::string& f, double* v) {
  if (f.empty()) {
    *v = kNoValue;
    return true;
  }
  char* end = nullptr;
  *v = std::strtod(f.c_str(), &end);
  return end != f.c_str() && *end == '\0';
}

// "-" for no value, else the number with `decimals`.
std::string MdNumber(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// The safety table (src/sim/safety.h definitions, docs/results.md "Safety").
std::string SafetyMarkdown(const std::vector<RunResult>& runs) {
  std::ostringstream md;
  md << "\n## Safety\n\nLongitudinal record of the true street (src/sim/safety.h): TTC only while "
        "closing on the leader, `-` never.\n\n"
        "| mode | trip s | mean speed km/h | min TTC s | TTC < 1.5 s [s] | min headway s | stops | hard "
        "brakes "
        "| AEB | red lights | collisions |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : runs) {
    const SafetyMetrics& m = r.safety;
    std::map<std::string, int> roles;
    for (const auto& c : m.collisions) ++roles[c.role.empty() ? "unknown" : c.role];
    std::string coll = std::to_string(m.collisions.size());
    if (!roles.empty()) {
      std::string list;
      for (const auto& [role, n] : roles) list += (list.empty() ? "" : ", ") + std::to_string(n) + " " + role;
      coll += " (" + list + ")";
    }
    md << "| " << ModeName(r.mode) << " | " << MdNumber(m.trip_time_s, 1) << " | "
       << MdNumber(MpsToKmh(m.mean_speed_mps), 1) << " | " << MdNumber(m.min_ttc_s, 2) << " | "
       << MdNumber(m.time_ttc_below_s, 2) << " | " << MdNumber(m.min_time_headway_s, 2) << " | " << m.stops
       << " | " << m.hard_brakes << " | " << m.aeb_activations << " | " << m.red_light_violations << " | "
       << coll << " |\n";
  }
  return md.str();
}

}  // namespace

ordered_json ModeMetricsJson(const World& world, const RunResult& r) {
  ordered_json j;
  j["mode"] = ModeName(r.mode);
  j["completed"] = r.completed;
  j["outcome"] = OutcomeName(r.outcome);
  j["speed_kmh"] = Round(r.speed_kmh, 3);
  j["sim_s"] = Round(r.sim_s, 3);
  j["wall_s"] = Round(r.wall_s, 3);
  j["real_time_factor"] = Round(r.wall_s > 0 ? r.sim_s / r.wall_s : 0.0, 1);
  j["collisions"] = r.collisions;
  j["sumo_warnings"] = r.sumo_warnings;
  j["overall_rms_lateral_m"] = Round(r.overall.rms_lateral_m, 4);
  j["overall_max_abs_lateral_m"] = Round(r.overall.max_abs_lateral_m, 4);
  j["distance_m"] = Round(r.overall.covered_m, 2);
  ordered_json secs = ordered_json::array();
  for (const auto& s : r.sections) secs.push_back(SectionJson(s));
  j["sections"] = secs;
  ordered_json ev = ordered_json::array();
  for (const auto& e : r.events) {
    ev.push_back({{"t_s", Round(e.t_s, 3)},
                  {"kind", e.kind},
                  {"s_m", Round(e.s_m, 2)},
                  {"x_m", Round(e.x_m, 2)},
                  {"y_m", Round(e.y_m, 2)},
                  {"detail", e.detail}});
    if (!e.other_id.empty()) ev.back()["other_id"] = e.other_id;
    if (!e.role.empty()) ev.back()["role"] = e.role;
  }
  j["events"] = ev;
  j["safety"] = SafetyJson(r.safety);
  j["link"] = {{"frames_sent", r.frames_sent},     {"frames_received", r.frames_received},
               {"commands_sent", r.commands_sent}, {"commands_received", r.commands_received},
               {"frames_lost", r.frames_lost},     {"commands_lost", r.commands_lost}};
  if (r.nmpc) {
    const auto& n = *r.nmpc;
    j["nmpc"] = {{"solver", ChoiceName(kNmpcSolverNames, r.nmpc_solver)},
                 {"cost_scaling", ChoiceName(kCostScalingNames, r.nmpc_cost_scaling)},
                 {"kkt_solver", r.nmpc_kkt_solver},
                 {"solves", n.solves},
                 {"mean_ms", Round(n.MeanMs(), 3)},
                 {"p50_ms", Round(n.PercentileMs(50), 3)},
                 {"p99_ms", Round(n.PercentileMs(99), 3)},
                 {"max_ms", Round(n.MaxMs(), 3)},
                 {"mean_iterations", Round(n.MeanIterations(), 3)},
                 {"failures", n.failures},
                 {"fallbacks", n.fallbacks},
                 {"safe_stops", n.safe_stops},
                 {"low_speed_updates", n.low_speed_updates}};
  }
  if (r.realtime) {  // drive: the pacing against the wall clock
    const RealtimeStats& q = *r.realtime;
    j["realtime"] = {{"deadlines", q.deadlines},
                     {"missed_over_1ms", q.missed},
                     {"late_p50_ms", Round(q.late_p50_ms, 3)},
                     {"late_p99_ms", Round(q.late_p99_ms, 3)},
                     {"late_max_ms", Round(q.late_max_ms, 3)},
                     {"frames_shown", q.frames_shown},
                     {"display_fps", Round(q.display_fps, 2)},
                     {"wall_s", Round(q.wall_s, 3)}};
  }
  j["time_breakdown_s"] = {{"plant", Round(r.time.plant_s, 3)},
                           {"sumo", Round(r.time.sumo_s, 3)},
                           {"control", Round(r.time.control_s, 3)},
                           {"nmpc", Round(r.time.nmpc_s, 3)},
                           {"other", Round(r.time.other_s, 3)}};
  (void)world;
  return j;
}

ordered_json SummaryJson(const World& world, const std::vector<RunResult>& runs) {
  ordered_json j;
  j["scenario"] = world.scenario.name;
  j["seed"] = world.scenario.seed;
  // The settings whose defaults changed deliberately (docs/results.md): recorded so that a
  // result says which convention produced it.
  j["settings"] = {{"srpt.cost_scaling", ChoiceName(kCostScalingNames, world.scenario.srpt_cost_scaling)},
                   {"smith.form", ChoiceName(kSmithFormNames, world.scenario.smith_form)},
                   {"ego.plant_cornering_stiffness_scale", world.scenario.plant_cornering_stiffness_scale}};
  if (!world.scenario.overrides.empty()) {  // run --set, in the order given
    ordered_json o = ordered_json::object();
    for (const auto& [key, value] : world.scenario.overrides) o[key] = value;
    j["overrides"] = o;
  }
  j["reference_length_m"] = Round(world.reference.Length(), 2);
  ordered_json modes = ordered_json::object();
  for (const auto& r : runs) modes[ModeName(r.mode)] = ModeMetricsJson(world, r);
  j["modes"] = modes;
  return j;
}

std::string SummaryMarkdown(const World& world, const std::vector<RunResult>& runs) {
  std::ostringstream md;
  md << "# " << world.scenario.name << " (seed " << world.scenario.seed << ")\n\n";
  md << "RMS lateral deviation of the CG from the reference [m], paper eq. 34 (integrated over "
        "distance).\n\n";
  md << "| mode | speed km/h | outcome |";
  for (const auto& s : world.sections) md << " " << s.id << " |";
  md << " overall | collisions |\n|---|---|---|";
  for (std::size_t i = 0; i < world.sections.size(); ++i) md << "---|";
  md << "---|---|\n";
  char buf[64];
  for (const auto& r : runs) {
    std::snprintf(buf, sizeof buf, "%.1f", r.speed_kmh);
    md << "| " << ModeName(r.mode) << " | " << buf << " | " << OutcomeName(r.outcome) << " |";
    for (const auto& s : r.sections) {
      if (s.metrics.covered_m <= 0) {
        md << " - |";
        continue;
      }
      std::snprintf(buf, sizeof buf, "%.3f%s", s.metrics.rms_lateral_m, s.metrics.complete ? "" : "*");
      md << " " << buf << " |";
    }
    std::snprintf(buf, sizeof buf, "%.3f", r.overall.rms_lateral_m);
    md << " " << buf << " | " << r.collisions << " |\n";
  }
  md << "\n`*` section not completed (RMS over the part driven).\n";
  md << SafetyMarkdown(runs);
  const RunResult* smith = nullptr;
  const RunResult* srpt = nullptr;
  for (const auto& r : runs) {
    if (r.mode == Mode::kSmith) smith = &r;
    if (r.mode == Mode::kSrpt) srpt = &r;
  }
  if (smith && srpt) {
    md << "\n## SRPT against Smith\n\n| section | smith RMS m | srpt RMS m | change |\n|---|---|---|---|\n";
    for (std::size_t i = 0; i < world.sections.size(); ++i) {
      const double a = smith->sections[i].metrics.rms_lateral_m, b = srpt->sections[i].metrics.rms_lateral_m;
      if (smith->sections[i].metrics.covered_m <= 0 || srpt->sections[i].metrics.covered_m <= 0) continue;
      std::snprintf(buf, sizeof buf, "| %s | %.3f | %.3f | %+.0f %% |\n", world.sections[i].id.c_str(), a, b,
                    a > 0 ? 100.0 * (b - a) / a : 0.0);
      md << buf;
    }
  }
  for (const auto& r : runs) {
    if (!r.nmpc) continue;
    const auto& n = *r.nmpc;
    std::snprintf(buf, sizeof buf, "%.2f / %.2f / %.2f / %.2f", n.MeanMs(), n.PercentileMs(50),
                  n.PercentileMs(99), n.MaxMs());
    md << "\nNMPC (" << ModeName(r.mode) << ", " << ChoiceName(kNmpcSolverNames, r.nmpc_solver) << ", cost "
       << ChoiceName(kCostScalingNames, r.nmpc_cost_scaling) << "): " << n.solves
       << " solves, mean/p50/p99/max " << buf << " ms, failures " << n.failures << ", fallbacks "
       << n.fallbacks << "\n";
  }
  return md.str();
}

void WriteReferenceCsv(const World& world, const std::string& path) {
  std::ostringstream os;
  os << "s_m,x_m,y_m,heading_rad,curvature_1pm,section\n";
  char buf[160];
  for (const auto& q : world.reference.Samples()) {
    std::snprintf(buf, sizeof buf, "%.3f,%.3f,%.3f,%.5f,%.5f,", q.s, q.x, q.y, q.heading, q.curvature);
    os << buf << SectionId(world, world.SectionAt(q.s)) << "\n";
  }
  WriteText(path, os.str());
}

void WriteTrajectoryCsv(const World& world, const RunResult& r, const std::string& path) {
  std::ostringstream os;
  // The first eleven columns as before the safety record; its columns follow (no value: "").
  os << "t_s,s_m,x_m,y_m,yaw_rad,speed_mps,lateral_m,steer_rad,steer_rate_radps,ay_mps2,section,"
        "ax_mps2,cmd_speed_mps,gap_m,leader_speed_mps,ttc_s,headway_s,signal_state,signal_distance_m\n";
  char buf[256];
  for (const auto& q : r.trajectory) {
    std::snprintf(buf, sizeof buf, "%.3f,%.3f,%.3f,%.3f,%.5f,%.4f,%.4f,%.5f,%.5f,%.4f,", q.t_s, q.s_m, q.x_m,
                  q.y_m, q.yaw_rad, q.speed_mps, q.lateral_m, q.steer_rad, q.steer_rate_radps, q.ay_mps2);
    os << buf << SectionId(world, q.section) << ',' << CsvNumber(q.ax_mps2, "%.4f") << ','
       << CsvNumber(q.cmd_speed_mps, "%.4f") << ',' << CsvNumber(q.gap_m, "%.3f") << ','
       << CsvNumber(q.leader_speed_mps, "%.4f") << ',' << CsvNumber(q.ttc_s, "%.3f") << ','
       << CsvNumber(q.headway_s, "%.3f") << ','
       << (q.signal_state == '-' ? std::string() : std::string(1, q.signal_state)) << ','
       << CsvNumber(q.signal_distance_m, "%.3f") << "\n";
  }
  WriteText(path, os.str());
}

std::optional<RunResult> ParseModeMetrics(const ordered_json& j, Mode mode) {
  RunResult r;
  try {
    r.mode = mode;
    r.completed = j.at("completed").get<bool>();
    const auto outcome = ParseOutcome(j.at("outcome").get<std::string>());
    if (!outcome) return std::nullopt;
    r.outcome = *outcome;
    r.speed_kmh = j.at("speed_kmh").get<double>();
    r.sim_s = j.at("sim_s").get<double>();
    r.wall_s = j.at("wall_s").get<double>();
    r.collisions = j.at("collisions").get<int>();
    r.sumo_warnings = j.value("sumo_warnings", 0);  // absent in files written before it
    for (const auto& sj : j.at("sections")) {
      SectionResult sr;
      sr.range.id = sj.at("id").get<std::string>();
      sr.range.name = sj.value("name", "");
      sr.range.kind = sj.value("kind", "");
      sr.range.start_m = sj.value("start_m", 0.0);
      sr.range.end_m = sj.value("end_m", 0.0);
      sr.metrics.rms_lateral_m = sj.at("rms_lateral_m").get<double>();
      sr.metrics.max_abs_lateral_m = sj.at("max_abs_lateral_m").get<double>();
      sr.metrics.covered_m = sj.at("covered_m").get<double>();
      sr.metrics.complete = sj.at("complete").get<bool>();
      r.sections.push_back(sr);
    }
    r.overall.rms_lateral_m = j.at("overall_rms_lateral_m").get<double>();
    r.overall.max_abs_lateral_m = j.at("overall_max_abs_lateral_m").get<double>();
    r.overall.covered_m = j.at("distance_m").get<double>();
    for (const auto& e : j.at("events"))
      r.events.push_back(Event{e.at("t_s").get<double>(), e.at("s_m").get<double>(),
                               e.at("x_m").get<double>(), e.at("y_m").get<double>(),
                               e.at("kind").get<std::string>(), e.at("detail").get<std::string>(),
                               e.value("other_id", ""), e.value("role", "")});
    // Written by an older teleopsim without safety metrics: none (defaults).
    if (j.contains("safety")) r.safety = ParseSafety(j.at("safety"));
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
  return r;
}

std::optional<std::vector<RunResult>> LoadSummary(const std::string& dir) {
  std::ifstream in(fs::path(dir) / "summary.json");
  if (!in) return std::nullopt;
  const ordered_json j = ordered_json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.contains("modes") || !j["modes"].is_object()) return std::nullopt;
  std::vector<RunResult> runs;
  for (const auto& [name, m] : j["modes"].items()) {
    const std::optional<Mode> mode = ParseMode(name);
    if (!mode) return std::nullopt;
    std::optional<RunResult> r = ParseModeMetrics(m, *mode);
    if (!r) return std::nullopt;
    runs.push_back(std::move(*r));
  }
  return runs;
}

std::optional<RunResult> LoadRunResult(const World& world, const std::string& dir, Mode mode) {
  const fs::path md = fs::path(dir) / ModeName(mode);
  std::ifstream mj(md / "metrics.json");
  std::ifstream tj(md / "trajectory.csv");
  if (!mj || !tj) return std::nullopt;
  const ordered_json j = ordered_json::parse(mj, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return std::nullopt;
  std::optional<RunResult> parsed = ParseModeMetrics(j, mode);
  if (!parsed || parsed->sections.size() != world.sections.size()) return std::nullopt;
  RunResult& r = *parsed;
  for (std::size_t i = 0; i < world.sections.size(); ++i) {
    if (r.sections[i].range.id != world.sections[i].id) return std::nullopt;
    r.sections[i].range = world.sections[i];
  }
  std::string line;
  std::getline(tj, line);  // header
  while (std::getline(tj, line)) {
    // Ten numbers and the section; the safety columns after it when present (files written
    // before them have eleven columns: the safety record keeps its defaults).
    const std::vector<std::string> f = SplitCsv(line);
    if (f.size() < 10) return std::nullopt;
    TrajectorySample q;
    double* const head[] = {&q.t_s,       &q.s_m,       &q.x_m,
                            &q.y_m,       &q.yaw_rad,   &q.speed_mps,
                            &q.lateral_m, &q.steer_rad, &q.steer_rate_radps,
                            &q.ay_mps2};
    for (std::size_t i = 0; i < 10; ++i)
      if (f[i].empty() || !ParseCsvNumber(f[i], head[i])) return std::nullopt;
    if (f.size() >= 19) {
      double* const tail[] = {&q.ax_mps2,          &q.cmd_speed_mps, &q.gap_m,
                              &q.leader_speed_mps, &q.ttc_s,         &q.headway_s};
      for (std::size_t i = 0; i < 6; ++i)
        if (!ParseCsvNumber(f[11 + i], tail[i])) return std::nullopt;
      q.signal_state = f[17].empty() ? '-' : f[17][0];
      if (!ParseCsvNumber(f[18], &q.signal_distance_m)) return std::nullopt;
    }
    q.section = world.SectionAt(q.s_m);
    r.trajectory.push_back(q);
  }
  return parsed;
}

void WriteResults(const World& world, const std::vector<RunResult>& runs, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir, "--out", "cannot create directory: " + ec.message());
  WriteReferenceCsv(world, (fs::path(dir) / "reference.csv").string());
  for (const auto& r : runs) {
    const fs::path md = fs::path(dir) / ModeName(r.mode);
    fs::create_directories(md, ec);
    if (ec) throw InputError(md.string(), "--out", "cannot create directory: " + ec.message());
    WriteTrajectoryCsv(world, r, (md / "trajectory.csv").string());
    WriteText((md / "metrics.json").string(), ModeMetricsJson(world, r).dump(2) + "\n");
  }
  WriteText((fs::path(dir) / "summary.json").string(), SummaryJson(world, runs).dump(2) + "\n");
  WriteText((fs::path(dir) / "summary.md").string(), SummaryMarkdown(world, runs));
}

}  // namespace teleopsim::sim

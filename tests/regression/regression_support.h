#pragma once
// Shared machinery of the closed-loop regression suite (docs/regression.md).
//
// Bounds: tests/regression/bounds.yaml names every run the suite needs (scenario, mode,
// speed, seed) and, per section, the measured RMS lateral deviation and the bound the tests
// assert (measured x factor + offset, the margin stated in the file). tools/rebaseline
// re-measures and rewrites it; nothing else writes it.
//
// Run cache: gtest_discover_tests runs every TEST in its own process, so a static shared by
// the TESTs of one file would still re-run the 2-minute srpt run once per TEST. Each run is
// therefore reduced to a RunDigest (the numbers the tests check) and stored as JSON under
// TELEOPSIM_BINARY_DIR/regression_cache/, keyed by a hash of the test executable (size and
// modification time), the run specification and the contents of the scenario, vehicle,
// network and demand files. A per-key flock makes concurrent ctest processes (-j2) compute a
// run once. Deterministic runs (tests/regression/determinism_test.cc) make a cached digest
// equal to a fresh one; TELEOPSIM_REGRESSION_NO_CACHE=1 forces fresh runs.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "src/sim/scenario.h"
#include "src/sim/simulation.h"

namespace teleopsim::regression {

inline std::string SourcePath(const std::string& rel) {
  return std::string(TELEOPSIM_SOURCE_DIR) + "/" + rel;
}

// One closed-loop run the suite needs.
struct RunSpec {
  std::string key;       // e.g. paper_smith
  std::string scenario;  // relative to the source tree
  sim::Mode mode = sim::Mode::kNoDelay;
  std::optional<double> speed_kmh;  // overrides the scenario's per-mode speed
  std::uint64_t seed = 1;
  std::optional<std::string> srpt_cost_scaling;  // overrides the scenario's srpt.cost_scaling
  std::optional<double> srpt_horizon_s;          // overrides the scenario's srpt.horizon_s
  std::optional<std::string> longitudinal;       // overrides the scenario's operator.longitudinal
  std::optional<double> srpt_decel_max_per_mu;   // overrides the scenario's srpt.decel_max_per_mu
  std::optional<std::string> srpt_solver;        // overrides the scenario's srpt.solver
  std::optional<std::string> smith_form;         // overrides the scenario's smith.form
};

// The numbers a regression test checks, per section and overall.
struct SectionDigest {
  std::string id;
  double rms_m = 0, max_abs_m = 0;
  double min_speed_mps = 0, mean_speed_mps = 0;  // over the trajectory samples inside the section
  bool complete = false;
};

struct RunDigest {
  std::string outcome;
  bool completed = false;
  int collisions = 0;
  double speed_kmh = 0;  // V_ref of the run
  double sim_s = 0, wall_s = 0;
  double overall_rms_m = 0, overall_max_abs_m = 0;
  int max_vehicles_in_snapshot = 0;  // background traffic seen (TrafficSnapshot)
  int snapshots = 0;
  int nmpc_solves = 0, nmpc_failures = 0, nmpc_fallbacks = 0, nmpc_safe_stops = 0;
  int nmpc_low_speed_updates = 0;
  // Safety (src/sim/safety.h): NaN min_ttc_s when never closing on a leader.
  int red_light_violations = 0, stops = 0, hard_brakes = 0;
  int collisions_ego_ran_into_other = 0, collisions_other_ran_into_ego = 0, collisions_side = 0;
  double min_ttc_s = std::numeric_limits<double>::quiet_NaN();
  double min_time_headway_s = std::numeric_limits<double>::quiet_NaN();
  std::vector<SectionDigest> sections;

  const SectionDigest& Section(const std::string& id) const {
    for (const auto& s : sections)
      if (s.id == id) return s;
    throw std::out_of_range("no section " + id);
  }
};

inline RunDigest Digest(const sim::World& world, const sim::RunResult& r) {
  RunDigest d;
  d.outcome = sim::OutcomeName(r.outcome);
  d.completed = r.completed;
  d.collisions = r.collisions;
  d.speed_kmh = r.speed_kmh;
  d.sim_s = r.sim_s;
  d.wall_s = r.wall_s;
  d.overall_rms_m = r.overall.rms_lateral_m;
  d.overall_max_abs_m = r.overall.max_abs_lateral_m;
  d.snapshots = static_cast<int>(r.traffic.size());
  for (const auto& s : r.traffic)
    d.max_vehicles_in_snapshot = std::max<int>(d.max_vehicles_in_snapshot, s.vehicles.size());
  if (r.nmpc) {
    d.nmpc_solves = static_cast<int>(r.nmpc->solves);
    d.nmpc_failures = static_cast<int>(r.nmpc->failures);
    d.nmpc_fallbacks = static_cast<int>(r.nmpc->fallbacks);
    d.nmpc_safe_stops = static_cast<int>(r.nmpc->safe_stops);
    d.nmpc_low_speed_updates = r.nmpc->low_speed_updates;
  }
  d.red_light_violations = r.safety.red_light_violations;
  d.stops = r.safety.stops;
  d.hard_brakes = r.safety.hard_brakes;
  d.min_ttc_s = r.safety.min_ttc_s;
  d.min_time_headway_s = r.safety.min_time_headway_s;
  for (const auto& c : r.safety.collisions) {
    if (c.role == "ego_ran_into_other")
      ++d.collisions_ego_ran_into_other;
    else if (c.role == "other_ran_into_ego")
      ++d.collisions_other_ran_into_ego;
    else
      ++d.collisions_side;
  }
  for (std::size_t i = 0; i < r.sections.size(); ++i) {
    const auto& sr = r.sections[i];
    SectionDigest s;
    s.id = sr.range.id;
    s.rms_m = sr.metrics.rms_lateral_m;
    s.max_abs_m = sr.metrics.max_abs_lateral_m;
    s.complete = sr.metrics.complete;
    double vmin = std::numeric_limits<double>::infinity(), vsum = 0;
    int n = 0;
    for (const auto& p : r.trajectory) {
      if (p.s_m < sr.range.start_m || p.s_m > sr.range.end_m) continue;
      vmin = std::min(vmin, p.speed_mps);
      vsum += p.speed_mps;
      ++n;
    }
    s.min_speed_mps = n ? vmin : 0.0;
    s.mean_speed_mps = n ? vsum / n : 0.0;
    d.sections.push_back(s);
  }
  (void)world;
  return d;
}

inline nlohmann::json ToJson(const RunDigest& d) {
  nlohmann::json j = {
      {"outcome", d.outcome},
      {"completed", d.completed},
      {"collisions", d.collisions},
      {"speed_kmh", d.speed_kmh},
      {"sim_s", d.sim_s},
      {"wall_s", d.wall_s},
      {"overall_rms_m", d.overall_rms_m},
      {"overall_max_abs_m", d.overall_max_abs_m},
      {"max_vehicles_in_snapshot", d.max_vehicles_in_snapshot},
      {"snapshots", d.snapshots},
      {"nmpc_solves", d.nmpc_solves},
      {"nmpc_failures", d.nmpc_failures},
      {"nmpc_fallbacks", d.nmpc_fallbacks},
      {"nmpc_safe_stops", d.nmpc_safe_stops},
      {"nmpc_low_speed_updates", d.nmpc_low_speed_updates},
      {"red_light_violations", d.red_light_violations},
      {"stops", d.stops},
      {"hard_brakes", d.hard_brakes},
      {"collisions_ego_ran_into_other", d.collisions_ego_ran_into_other},
      {"collisions_other_ran_into_ego", d.collisions_other_ran_into_ego},
      {"collisions_side", d.collisions_side},
      {"min_ttc_s", std::isfinite(d.min_ttc_s) ? nlohmann::json(d.min_ttc_s) : nlohmann::json()},
      {"min_time_headway_s",
       std::isfinite(d.min_time_headway_s) ? nlohmann::json(d.min_time_headway_s) : nlohmann::json()}};
  j["sections"] = nlohmann::json::array();
  for (const auto& s : d.sections)
    j["sections"].push_back({{"id", s.id},
                             {"rms_m", s.rms_m},
                             {"max_abs_m", s.max_abs_m},
                             {"min_speed_mps", s.min_speed_mps},
                             {"mean_speed_mps", s.mean_speed_mps},
                             {"complete", s.complete}});
  return j;
}

inline RunDigest FromJson(const nlohmann::json& j) {
  RunDigest d;
  d.outcome = j.at("outcome");
  d.completed = j.at("completed");
  d.collisions = j.at("collisions");
  d.speed_kmh = j.at("speed_kmh");
  d.sim_s = j.at("sim_s");
  d.wall_s = j.at("wall_s");
  d.overall_rms_m = j.at("overall_rms_m");
  d.overall_max_abs_m = j.at("overall_max_abs_m");
  d.max_vehicles_in_snapshot = j.at("max_vehicles_in_snapshot");
  d.snapshots = j.at("snapshots");
  d.nmpc_solves = j.at("nmpc_solves");
  d.nmpc_failures = j.at("nmpc_failures");
  d.nmpc_fallbacks = j.at("nmpc_fallbacks");
  d.nmpc_safe_stops = j.at("nmpc_safe_stops");
  d.nmpc_low_speed_updates = j.at("nmpc_low_speed_updates");
  d.red_light_violations = j.at("red_light_violations");
  d.stops = j.at("stops");
  d.hard_brakes = j.at("hard_brakes");
  d.collisions_ego_ran_into_other = j.at("collisions_ego_ran_into_other");
  d.collisions_other_ran_into_ego = j.at("collisions_other_ran_into_ego");
  d.collisions_side = j.at("collisions_side");
  if (!j.at("min_ttc_s").is_null()) d.min_ttc_s = j.at("min_ttc_s");
  if (!j.at("min_time_headway_s").is_null()) d.min_time_headway_s = j.at("min_time_headway_s");
  for (const auto& s : j.at("sections"))
    d.sections.push_back({s.at("id"), s.at("rms_m"), s.at("max_abs_m"), s.at("min_speed_mps"),
                          s.at("mean_speed_mps"), s.at("complete")});
  return d;
}

// FNV-1a, 64 bit: a stable hash for cache keys (std::hash is not specified to be stable).
inline std::uint64_t Fnv1a(const std::string& s, std::uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

inline std::string FileContents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline sim::Scenario LoadSpecScenario(const RunSpec& spec) {
  sim::Scenario sc = sim::LoadScenario(SourcePath(spec.scenario));
  sc.seed = spec.seed;
  if (spec.srpt_cost_scaling) sc.srpt_cost_scaling = *ParseChoice(kCostScalingNames, *spec.srpt_cost_scaling);
  if (spec.srpt_horizon_s) sc.srpt_horizon_s = *spec.srpt_horizon_s;
  if (spec.longitudinal) sc.longitudinal.law = *ParseChoice(kLongitudinalNames, *spec.longitudinal);
  if (spec.srpt_decel_max_per_mu) sc.srpt_decel_max_per_mu = *spec.srpt_decel_max_per_mu;
  if (spec.srpt_solver) sc.srpt_solver = *ParseChoice(kNmpcSolverNames, *spec.srpt_solver);
  if (spec.smith_form) sc.smith_form = *ParseChoice(kSmithFormNames, *spec.smith_form);
  return sc;
}

inline std::string CacheKey(const RunSpec& spec, const sim::Scenario& sc) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  std::string material = exe.string();
  if (!ec) {
    material += std::to_string(std::filesystem::file_size(exe, ec));
    material += std::to_string(std::filesystem::last_write_time(exe, ec).time_since_epoch().count());
  }
  material += "|" + spec.key + "|" + spec.scenario + "|" + sim::ModeName(spec.mode) + "|" +
              (spec.speed_kmh ? std::to_string(*spec.speed_kmh) : "default") + "|" +
              std::to_string(spec.seed) + "|" + spec.srpt_cost_scaling.value_or("scenario") + "|" +
              (spec.srpt_horizon_s ? std::to_string(*spec.srpt_horizon_s) : "scenario") + "|" +
              spec.longitudinal.value_or("scenario") + "|" +
              (spec.srpt_decel_max_per_mu ? std::to_string(*spec.srpt_decel_max_per_mu) : "scenario") + "|" +
              spec.srpt_solver.value_or("scenario") + "|" + spec.smith_form.value_or("scenario");
  material += FileContents(sc.file) + FileContents(sc.vehicle_file) + FileContents(sc.net_file);
  for (const auto& f : sc.demand_files) material += FileContents(f);
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(Fnv1a(material)));
  return spec.key + "-" + buf;
}

// Runs spec (or reads its digest from the cache). Also returns, through `fresh`, whether it ran.
inline RunDigest ComputeRun(const RunSpec& spec, bool* fresh = nullptr) {
  const sim::Scenario sc = LoadSpecScenario(spec);
  const bool use_cache = std::getenv("TELEOPSIM_REGRESSION_NO_CACHE") == nullptr;
  const std::filesystem::path dir = std::filesystem::path(TELEOPSIM_BINARY_DIR) / "regression_cache";
  const std::string key = CacheKey(spec, sc);
  const std::filesystem::path file = dir / (key + ".json");
  int lock_fd = -1;
  if (use_cache) {
    std::filesystem::create_directories(dir);
    lock_fd = ::open((dir / (key + ".lock")).c_str(), O_CREAT | O_RDWR, 0644);
    if (lock_fd >= 0) ::flock(lock_fd, LOCK_EX);  // another process may be computing it
    if (std::filesystem::exists(file)) {
      std::ifstream in(file);
      const RunDigest d = FromJson(nlohmann::json::parse(in));
      if (lock_fd >= 0) ::close(lock_fd);
      if (fresh) *fresh = false;
      return d;
    }
  }
  const sim::World world = sim::BuildWorld(sc);
  sim::RunOptions opt;
  opt.quiet = true;
  opt.speed_kmh = spec.speed_kmh;
  const sim::RunResult r = sim::RunMode(world, spec.mode, opt);
  const RunDigest d = Digest(world, r);
  if (use_cache) {
    const std::filesystem::path tmp = dir / (key + ".json.tmp");
    std::ofstream(tmp) << ToJson(d).dump(1) << "\n";
    std::filesystem::rename(tmp, file);
    if (lock_fd >= 0) ::close(lock_fd);
  }
  if (fresh) *fresh = true;
  return d;
}

// bounds.yaml, as loaded by the tests.
struct RunBounds {
  RunSpec spec;
  std::string reason;
  std::map<std::string, double> measured_rms_m;   // section id or "overall" -> measured at baseline
  std::map<std::string, double> max_rms_m;        // the bound asserted (check_rms runs)
  std::map<std::string, double> min_speed_ratio;  // measured min speed / V_ref per section
  bool check_rms = true;
  std::string outcome;  // measured at baseline
};

struct Bounds {
  double factor = 0, offset_m = 0;
  std::map<std::string, RunBounds> runs;
  const RunBounds& Run(const std::string& key) const {
    const auto it = runs.find(key);
    if (it == runs.end()) throw std::out_of_range("bounds.yaml has no run '" + key + "'");
    return it->second;
  }
};

inline Bounds LoadBounds() {
  const YAML::Node root = YAML::LoadFile(SourcePath("tests/regression/bounds.yaml"));
  Bounds b;
  b.factor = root["margin"]["factor"].as<double>();
  b.offset_m = root["margin"]["offset_m"].as<double>();
  for (const auto& n : root["runs"]) {
    RunBounds rb;
    rb.spec.key = n["key"].as<std::string>();
    rb.spec.scenario = n["scenario"].as<std::string>();
    const auto mode = sim::ParseMode(n["mode"].as<std::string>());
    if (!mode) throw std::runtime_error("bounds.yaml: unknown mode " + n["mode"].as<std::string>());
    rb.spec.mode = *mode;
    if (n["speed_kmh"] && !n["speed_kmh"].IsNull()) rb.spec.speed_kmh = n["speed_kmh"].as<double>();
    rb.spec.seed = n["seed"].as<std::uint64_t>();
    if (n["srpt_cost_scaling"]) rb.spec.srpt_cost_scaling = n["srpt_cost_scaling"].as<std::string>();
    if (n["srpt_horizon_s"]) rb.spec.srpt_horizon_s = n["srpt_horizon_s"].as<double>();
    if (n["longitudinal"]) rb.spec.longitudinal = n["longitudinal"].as<std::string>();
    if (n["srpt_decel_max_per_mu"]) rb.spec.srpt_decel_max_per_mu = n["srpt_decel_max_per_mu"].as<double>();
    if (n["srpt_solver"]) rb.spec.srpt_solver = n["srpt_solver"].as<std::string>();
    if (n["smith_form"]) rb.spec.smith_form = n["smith_form"].as<std::string>();
    rb.reason = n["reason"].as<std::string>("");
    rb.check_rms = n["check_rms"].as<bool>(true);
    rb.outcome = n["outcome"].as<std::string>("");
    if (n["measured_rms_m"])
      for (const auto& kv : n["measured_rms_m"])
        rb.measured_rms_m[kv.first.as<std::string>()] = kv.second.as<double>();
    if (n["max_rms_m"])
      for (const auto& kv : n["max_rms_m"]) rb.max_rms_m[kv.first.as<std::string>()] = kv.second.as<double>();
    if (n["min_speed_ratio"])
      for (const auto& kv : n["min_speed_ratio"])
        rb.min_speed_ratio[kv.first.as<std::string>()] = kv.second.as<double>();
    b.runs[rb.spec.key] = rb;
  }
  return b;
}

// Digest of the run named `key` in bounds.yaml, computed at most once per process.
inline const RunDigest& GetRun(const Bounds& bounds, const std::string& key) {
  static std::map<std::string, RunDigest> runs;
  auto it = runs.find(key);
  if (it == runs.end()) it = runs.emplace(key, ComputeRun(bounds.Run(key).spec)).first;
  return it->second;
}

inline double KmhToMps(double v) { return v / 3.6; }

}  // namespace teleopsim::regression

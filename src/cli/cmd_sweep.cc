// teleopsim sweep: one scenario over many seeds (delay realisations) and an optional
// parameter grid. Every run is a separate `teleopsim run` process: deterministic per seed,
// isolated (libsumo is a process-wide singleton and MUMPS in Ipopt 3.11.9 is not thread-safe,
// docs/nmpc.md), and a finished run survives an interrupted sweep. A run
// writes into DIR/.../seed_N.tmp and is renamed to seed_N when complete; re-running the
// sweep skips every seed_N that has a summary.json.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "src/cli/commands.h"
#include "src/render/bars.h"
#include "src/sim/results.h"
#include "src/sim/sweep_stats.h"
#include "vehicle/errors.h"

extern char** environ;

namespace teleopsim::cli {
namespace {
namespace fs = std::filesystem;
using nlohmann::ordered_json;

struct SweepArgs {
  std::string scenario, seeds = "1-10", modes = "all", out = "out/sweep";
  int jobs = 2;
  std::string vary;
};

std::vector<long long> ParseSeeds(const std::string& spec) {
  std::vector<long long> seeds;
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      const auto dash = item.find('-');
      if (dash == std::string::npos) {
        seeds.push_back(std::stoll(item));
      } else {
        const long long a = std::stoll(item.substr(0, dash)), b = std::stoll(item.substr(dash + 1));
        if (b < a || b - a > 100000) throw std::invalid_argument("range");
        for (long long s = a; s <= b; ++s) seeds.push_back(s);
      }
    } catch (const std::exception&) {
      throw InputError("", "--seeds", "expected a list like 1-20 or 1,4,7; got '" + item + "'");
    }
  }
  for (long long s : seeds)
    if (s < 0) throw InputError("", "--seeds", "seeds must be >= 0");
  if (seeds.empty()) throw InputError("", "--seeds", "no seeds given");
  return seeds;
}

// --vary speed_kmh=12,20,30 -> {"speed_kmh=12", ...} with the values.
std::vector<std::pair<std::string, double>> ParseVary(const std::string& spec) {
  std::vector<std::pair<std::string, double>> grid;
  if (spec.empty()) return {{"", 0.0}};
  const auto eq = spec.find('=');
  if (eq == std::string::npos || spec.substr(0, eq) != "speed_kmh")
    throw InputError("", "--vary", "expected speed_kmh=V1,V2,... (the parameter that can be varied)");
  std::stringstream ss(spec.substr(eq + 1));
  std::string item;
  while (std::getline(ss, item, ',')) {
    double v = 0;
    try {
      v = std::stod(item);
    } catch (const std::exception&) {
      throw InputError("", "--vary", "not a number: '" + item + "'");
    }
    if (!(v > 0 && v <= 150)) throw InputError("", "--vary", "speed_kmh must be in (0, 150]");
    grid.emplace_back("speed_kmh=" + item, v);
  }
  if (grid.empty()) throw InputError("", "--vary", "no values given");
  return grid;
}

struct Job {
  std::vector<std::string> argv;
  fs::path tmp, final_dir;
  std::string label;
};

pid_t Spawn(const Job& j) {
  std::vector<char*> argv;
  for (const auto& a : j.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  return pid;
}

ordered_json Aggregate(const std::vector<std::pair<std::string, double>>& grid, const std::vector<long long>& seeds,
                       const fs::path& out, std::string& md, std::vector<render::BarGroup>& bars,
                       std::vector<std::string>& bar_modes) {
  ordered_json j;
  j["seeds"] = seeds;
  ordered_json groups = ordered_json::array();
  std::ostringstream os;
  for (const auto& [label, value] : grid) {
    // mode -> section id -> values; plus the section order and names.
    std::map<std::string, std::map<std::string, std::vector<double>>> rms;
    std::map<std::string, std::vector<double>> overall;
    std::map<std::string, int> completed;
    std::vector<std::string> section_ids, mode_order;
    std::map<std::string, int> srpt_beats_smith, compared;
    int runs = 0;
    for (long long seed : seeds) {
      const fs::path dir = (label.empty() ? out : out / label) / ("seed_" + std::to_string(seed));
      std::ifstream in(dir / "summary.json");
      if (!in) continue;
      ordered_json s = ordered_json::parse(in, nullptr, false);
      if (s.is_discarded()) continue;
      ++runs;
      for (auto& [mode, m] : s["modes"].items()) {
        if (std::find(mode_order.begin(), mode_order.end(), mode) == mode_order.end()) mode_order.push_back(mode);
        overall[mode].push_back(m["overall_rms_lateral_m"].get<double>());
        completed[mode] += m["completed"].get<bool>() ? 1 : 0;
        for (auto& sec : m["sections"]) {
          const std::string id = sec["id"];
          if (std::find(section_ids.begin(), section_ids.end(), id) == section_ids.end()) section_ids.push_back(id);
          if (sec["covered_m"].get<double>() > 0) rms[mode][id].push_back(sec["rms_lateral_m"].get<double>());
        }
      }
      if (s["modes"].contains("smith") && s["modes"].contains("srpt")) {
        auto& a = s["modes"]["smith"]["sections"];
        auto& b = s["modes"]["srpt"]["sections"];
        for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
          if (!a[i]["complete"].get<bool>() || !b[i]["complete"].get<bool>()) continue;
          const std::string id = a[i]["id"];
          ++compared[id];
          if (b[i]["rms_lateral_m"].get<double>() < a[i]["rms_lateral_m"].get<double>()) ++srpt_beats_smith[id];
        }
      }
    }
    ordered_json g;
    if (!label.empty()) g["vary"] = label;
    g["runs"] = runs;
    ordered_json modes = ordered_json::object();
    os << "\n## " << (label.empty() ? "all runs" : label) << " (" << runs << " seeds)\n\n";
    os << "RMS lateral deviation [m]: mean +- std [95 % CI]\n\n| mode | completed |";
    for (const auto& id : section_ids) os << " " << id << " |";
    os << " overall |\n|---|---|";
    for (std::size_t i = 0; i <= section_ids.size(); ++i) os << "---|";
    os << "\n";
    char buf[128];
    for (const auto& mode : mode_order) {
      ordered_json mj;
      mj["completed"] = completed[mode];
      ordered_json secs = ordered_json::array();
      os << "| " << mode << " | " << completed[mode] << "/" << runs << " |";
      for (const auto& id : section_ids) {
        const auto st = sim::ComputeStats(rms[mode][id]);
        secs.push_back({{"id", id}, {"n", st.n}, {"mean_rms_lateral_m", sim::Round(st.mean, 4)},
                        {"std_rms_lateral_m", sim::Round(st.stddev, 4)},
                        {"ci95_low_m", sim::Round(st.ci95_low, 4)}, {"ci95_high_m", sim::Round(st.ci95_high, 4)}});
        std::snprintf(buf, sizeof buf, " %.3f +- %.3f [%.3f, %.3f] |", st.mean, st.stddev, st.ci95_low, st.ci95_high);
        os << (st.n ? buf : " - |");
      }
      const auto ov = sim::ComputeStats(overall[mode]);
      mj["overall"] = {{"n", ov.n}, {"mean_rms_lateral_m", sim::Round(ov.mean, 4)},
                       {"std_rms_lateral_m", sim::Round(ov.stddev, 4)}, {"ci95_low_m", sim::Round(ov.ci95_low, 4)},
                       {"ci95_high_m", sim::Round(ov.ci95_high, 4)}};
      std::snprintf(buf, sizeof buf, " %.3f +- %.3f |\n", ov.mean, ov.stddev);
      os << buf;
      mj["sections"] = secs;
      modes[mode] = mj;
    }
    g["modes"] = modes;
    if (!compared.empty()) {
      ordered_json beat = ordered_json::object();
      os << "\nSRPT below Smith (runs where both completed the section):";
      for (const auto& id : section_ids) {
        if (!compared.count(id)) continue;
        beat[id] = {{"srpt_better", srpt_beats_smith[id]}, {"compared", compared[id]}};
        os << " " << id << " " << srpt_beats_smith[id] << "/" << compared[id] << ";";
      }
      os << "\n";
      g["srpt_beats_smith"] = beat;
    }
    groups.push_back(g);
    if (&label == &grid.front().first) {  // bar chart of the first grid point
      bar_modes = mode_order;
      for (const auto& id : section_ids) {
        render::BarGroup bg;
        bg.section = id;
        for (const auto& mode : mode_order) {
          const auto st = sim::ComputeStats(rms[mode][id]);
          bg.values.push_back(st.n ? st.mean : std::nan(""));
          bg.errors.push_back(st.n > 1 ? st.ci95_high - st.mean : std::nan(""));
        }
        bars.push_back(bg);
      }
    }
  }
  j["groups"] = groups;
  md = os.str();
  return j;
}

void Sweep(const SweepArgs& a) {
  const auto seeds = ParseSeeds(a.seeds);
  const auto grid = ParseVary(a.vary);
  if (a.jobs < 1 || a.jobs > 64) throw InputError("", "--jobs", "must be in [1, 64]");
  { std::ifstream probe(a.scenario); if (!probe) throw InputError(a.scenario, "--scenario", "cannot open file"); }
  const fs::path out(a.out);
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::vector<Job> todo;
  int skipped = 0;
  for (const auto& [label, value] : grid) {
    for (long long seed : seeds) {
      const fs::path dir = (label.empty() ? out : out / label) / ("seed_" + std::to_string(seed));
      if (fs::exists(dir / "summary.json")) {
        ++skipped;
        continue;
      }
      Job j;
      j.final_dir = dir;
      j.tmp = dir.string() + ".tmp";
      fs::remove_all(j.tmp);
      fs::create_directories(j.tmp.parent_path());
      j.argv = {self, "run", "--scenario", a.scenario, "--mode", a.modes, "--seed", std::to_string(seed),
                "--out", j.tmp.string(), "--quiet", "--no-images"};
      if (!label.empty()) j.argv.insert(j.argv.end(), {"--speed-kmh", std::to_string(value)});
      j.label = (label.empty() ? "" : label + " ") + "seed " + std::to_string(seed);
      todo.push_back(std::move(j));
    }
  }
  std::fprintf(stderr, "teleopsim sweep: %zu runs to do, %d already done, %d at a time\n", todo.size(), skipped, a.jobs);
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0, done = 0;
  int failed = 0;
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < a.jobs) {
      const pid_t pid = Spawn(todo[next]);
      if (pid < 0) throw std::runtime_error("cannot start " + self);
      running[pid] = next++;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) break;
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const Job& j = todo[it->second];
    running.erase(it);
    ++done;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
      fs::remove_all(j.final_dir);
      fs::rename(j.tmp, j.final_dir);
      std::fprintf(stderr, "  [%zu/%zu] %s done\n", done, todo.size(), j.label.c_str());
    } else {
      ++failed;
      std::fprintf(stderr, "  [%zu/%zu] %s FAILED (exit %d)\n", done, todo.size(), j.label.c_str(),
                   WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
      if (WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) break;
    }
  }
  std::string md;
  std::vector<render::BarGroup> bars;
  std::vector<std::string> bar_modes;
  ordered_json j = Aggregate(grid, seeds, out, md, bars, bar_modes);
  j["scenario"] = a.scenario;
  fs::create_directories(out);
  std::ofstream(out / "sweep.json") << j.dump(2) << "\n";
  std::ofstream(out / "sweep.md") << "# Sweep of " << a.scenario << "\n" << md;
  if (!bars.empty())
    render::RenderRmsBars(bar_modes, bars, (out / "rms_by_section.png").string(),
                          "RMS lateral deviation by section, mean and 95 % CI over seeds");
  std::cout << md << "\nresults in " << out.string() << "/ (sweep.json, sweep.md, rms_by_section.png)\n";
  if (failed) throw std::runtime_error(std::to_string(failed) + " run(s) failed; re-run the sweep to retry them");
}

}  // namespace

void AddSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* sw = app.add_subcommand(
      "sweep", "Run a scenario over many seeds (and an optional parameter grid), each run a separate process.\n"
               "Writes OUT/[vary/]seed_N/ per run and OUT/sweep.json, OUT/sweep.md, OUT/rms_by_section.png.\n"
               "Interrupting keeps the finished runs; running the same command again skips them.");
  sw->add_option("--scenario,-s", args->scenario, "scenario YAML file")->required();
  sw->add_option("--seeds", args->seeds, "seeds: a range 1-20 and/or a list 1,4,7 (default: 1-10)");
  sw->add_option("--mode,-m", args->modes, "comma-separated modes or all (default: all)");
  sw->add_option("--jobs,-j", args->jobs, "runs at a time (default: 2)");
  sw->add_option("--out,-o", args->out, "output directory (default: out/sweep)");
  sw->add_option("--vary", args->vary, "parameter grid: speed_kmh=V1,V2,... (overrides every mode's speed)");
  sw->callback([args] { Sweep(*args); });
}

}  // namespace teleopsim::cli

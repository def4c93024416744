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

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "common/errors.h"
#include "src/cli/commands.h"
#include "src/sim/sweep.h"

extern char** environ;

namespace teleopsim::cli {
namespace {
namespace fs = std::filesystem;

struct SweepArgs {
  std::string scenario, seeds = "1-10", modes = "all", out = "out/sweep";
  int jobs = 2;
  std::string vary;
  bool quiet = false;  // as for `run`: no progress lines and no summary (failures still reported)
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
std::vector<sim::SweepPoint> ParseVary(const std::string& spec) {
  std::vector<sim::SweepPoint> grid;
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
    grid.push_back({"speed_kmh=" + item, v});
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

void Sweep(const SweepArgs& a) {
  const auto seeds = ParseSeeds(a.seeds);
  const auto grid = ParseVary(a.vary);
  if (a.jobs < 1 || a.jobs > 64) throw InputError("", "--jobs", "must be in [1, 64]");
  {
    std::ifstream probe(a.scenario);
    if (!probe) throw InputError(a.scenario, "--scenario", "cannot open file");
  }
  const fs::path out(a.out);
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::vector<Job> todo;
  int skipped = 0;
  for (const auto& [label, value] : grid) {
    for (long long seed : seeds) {
      const fs::path dir = sim::SweepRunDir(out, label, seed);
      if (fs::exists(dir / "summary.json")) {
        ++skipped;
        continue;
      }
      Job j;
      j.final_dir = dir;
      j.tmp = dir.string() + ".tmp";
      fs::remove_all(j.tmp);
      fs::create_directories(j.tmp.parent_path());
      j.argv = {self,     "run",          "--scenario", a.scenario,
                "--mode", a.modes,        "--seed",     std::to_string(seed),
                "--out",  j.tmp.string(), "--quiet",    "--no-images"};
      if (!label.empty()) j.argv.insert(j.argv.end(), {"--speed-kmh", std::to_string(value)});
      j.label = (label.empty() ? "" : label + " ") + "seed " + std::to_string(seed);
      todo.push_back(std::move(j));
    }
  }
  if (!a.quiet)
    std::fprintf(stderr, "teleopsim sweep: %zu runs to do, %d already done, %d at a time\n", todo.size(),
                 skipped, a.jobs);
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
      if (!a.quiet) std::fprintf(stderr, "  [%zu/%zu] %s done\n", done, todo.size(), j.label.c_str());
    } else {
      ++failed;
      std::fprintf(stderr, "  [%zu/%zu] %s FAILED (exit %d)\n", done, todo.size(), j.label.c_str(),
                   WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
      if (WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) break;
    }
  }
  const sim::SweepAggregate agg = sim::AggregateSweep(grid, seeds, out);
  sim::WriteSweepResults(agg, a.scenario, out);
  if (!a.quiet)
    std::cout << agg.markdown << "\nresults in " << out.string()
              << "/ (sweep.json, sweep.md, rms_by_section.png)\n";
  if (failed)
    throw std::runtime_error(std::to_string(failed) + " run(s) failed; re-run the sweep to retry them");
}

}  // namespace

void AddSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* sw = app.add_subcommand(
      "sweep",
      "Run a scenario over many seeds (and an optional parameter grid), each run a separate process.\n"
      "Writes OUT/[vary/]seed_N/ per run and OUT/sweep.json, OUT/sweep.md, OUT/rms_by_section.png.\n"
      "Interrupting keeps the finished runs; running the same command again skips them.");
  sw->add_option("--scenario,-s", args->scenario, "scenario YAML file")->required();
  sw->add_option("--seeds", args->seeds, "seeds: a range 1-20 and/or a list 1,4,7 (default: 1-10)");
  sw->add_option("--mode,-m", args->modes, "comma-separated modes or all (default: all)");
  sw->add_option("--jobs,-j", args->jobs, "runs at a time (default: 2)");
  sw->add_option("--out,-o", args->out, "output directory (default: out/sweep)");
  sw->add_option("--vary", args->vary, "parameter grid: speed_kmh=V1,V2,... (overrides every mode's speed)");
  sw->add_flag("--quiet,-q", args->quiet, "no progress or summary output (failed runs are still reported)");
  sw->callback([args] { Sweep(*args); });
}

}  // namespace teleopsim::cli

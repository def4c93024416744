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
#include "src/sim/scenario_override.h"
#include "src/sim/sweep.h"
#include "src/sim/sweep_grid.h"
#include "src/sim/sweep_progress.h"

extern char** environ;

namespace teleopsim::cli {
namespace {
namespace fs = std::filesystem;

struct SweepArgs {
  std::string scenario, seeds = "1-10", modes = "all", out = "out/sweep";
  int jobs = 2;
  std::vector<std::string> vary;  // --vary KEY=VALUES, at most two (sim/sweep_grid.h)
  std::vector<std::string> sets;  // --set KEY=VALUE, for every run
  bool quiet = false;             // as for `run`: no progress lines and no summary (failures still reported)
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

using Job = sim::SweepTask;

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
  std::vector<sim::VaryAxis> axes;
  for (const auto& spec : a.vary) axes.push_back(sim::ParseVaryAxis(spec));
  const auto grid = sim::MakeGrid(axes);
  std::vector<sim::ScenarioOverride> sets;
  for (const auto& spec : a.sets) sets.push_back(sim::ParseOverride(spec));
  if (a.jobs < 1 || a.jobs > 64) throw InputError("", "--jobs", "must be in [1, 64]");
  {
    std::ifstream probe(a.scenario);
    if (!probe) throw InputError(a.scenario, "--scenario", "cannot open file");
  }
  // Every point's scenario loads before any run starts: a bad key or value fails now.
  for (const auto& point : grid) sim::CheckGridPoint(a.scenario, sets, point);
  const fs::path out(a.out);
  sim::SweepTaskRequest request;
  request.program = fs::read_symlink("/proc/self/exe").string();
  request.scenario = a.scenario;
  request.modes = a.modes;
  request.seeds = seeds;
  request.sets = sets;
  request.out = out;
  const std::string& self = request.program;
  const std::vector<sim::SweepTask> all = sim::MakeSweepTasks(request, grid);
  std::vector<Job> todo;
  int skipped = 0;
  for (const auto& task : all) {
    if (sim::SweepTaskDone(task)) {
      ++skipped;
      continue;
    }
    fs::remove_all(task.out_dir);
    fs::create_directories(task.out_dir.parent_path());
    todo.push_back(task);
  }
  if (!a.quiet)
    std::fprintf(stderr, "teleopsim sweep: %zu runs to do, %d already done, %d at a time\n", todo.size(),
                 skipped, a.jobs);
  sim::SweepProgress progress(static_cast<int>(all.size()), skipped, a.quiet, isatty(STDERR_FILENO) == 1);
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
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
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (ok) {
      fs::remove_all(j.dir);
      fs::rename(j.out_dir, j.dir);
    } else {
      ++failed;
    }
    progress.RunFinished(j.label, ok, WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) break;
  }
  progress.End();
  const sim::SweepAggregate agg = sim::AggregateSweep(grid, seeds, out);
  sim::WriteSweepResults(agg, a.scenario, out);
  if (!axes.empty()) sim::WriteGridResults(sim::AggregateGrid(axes, grid, seeds, out), out);
  if (!a.quiet)
    std::cout << agg.markdown << "\nresults in " << out.string()
              << "/ (sweep.json, sweep.md, rms_by_section.png"
              << (axes.empty() ? "" : ", grid.csv, map_*.png") << ")\n";
  if (failed)
    throw std::runtime_error(std::to_string(failed) + " run(s) failed; re-run the sweep to retry them");
}

}  // namespace

void AddSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* sw = app.add_subcommand(
      "sweep",
      "Run a scenario over many seeds (and an optional 1-D or 2-D parameter grid), each run a separate "
      "process.\n"
      "Writes OUT/[POINT/]seed_N/ per run and OUT/sweep.json, OUT/sweep.md, OUT/rms_by_section.png; with "
      "--vary\n"
      "also OUT/grid.csv, OUT/map_rms_<mode>.png, OUT/map_completed_<mode>.png and, with smith and srpt,\n"
      "OUT/grid_paired.csv and OUT/map_rms_srpt_minus_smith.png (docs/results.md, \"Sweeps\").\n"
      "Every grid point's scenario is checked before any run starts. Interrupting keeps the finished runs;\n"
      "running the same command again skips them.");
  sw->add_option("--scenario,-s", args->scenario, "scenario YAML file")->required();
  sw->add_option("--seeds", args->seeds, "seeds: a range 1-20 and/or a list 1,4,7 (default: 1-10)");
  sw->add_option("--mode,-m", args->modes, "comma-separated modes or all (default: all)");
  sw->add_option("--jobs,-j", args->jobs, "runs at a time (default: 2)");
  sw->add_option("--out,-o", args->out, "output directory (default: out/sweep)");
  sw->add_option(
      "--vary", args->vary,
      "KEY=a,b,c or KEY=start:stop:step (stop included), once or twice for a 2-D grid; KEY as for "
      "run --set (e.g. network.downlink.mu_ms, sections[F].maneuver.wavelength_m); speed_kmh is "
      "passed as run --speed-kmh (every mode's speed). Each point's runs go to OUT/KEY=V[,KEY2=V2]/");
  sw->add_option("--set", args->sets, "KEY=VALUE, repeatable: run --set for every run of the sweep");
  sw->add_flag("--quiet,-q", args->quiet,
               "no progress bar or lines and no summary output (failed runs are still reported)");
  sw->callback([args] { Sweep(*args); });
}

}  // namespace teleopsim::cli

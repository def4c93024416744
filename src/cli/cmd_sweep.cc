// teleopsim sweep: one scenario over many seeds (delay realisations) and an optional
// parameter grid. Every run is a separate `teleopsim run` process: deterministic per seed,
// isolated (libsumo is a process-wide singleton and MUMPS in Ipopt 3.11.9 is not thread-safe,
// docs/nmpc.md), and a finished run survives an interrupted sweep. A run
// writes into DIR/.../seed_N.tmp and is renamed to seed_N when complete; re-running the
// sweep skips every seed_N that has a summary.json. The list of runs is built in
// sim/sweep_grid.h; an engine (sim/sweep_engine.h: local processes or a Slurm job array)
// executes it. `teleopsim sweep collect DIR` aggregates DIR again from its sweep_spec.json.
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
#include "src/sim/sweep_engine.h"
#include "src/sim/sweep_grid.h"
#include "src/sim/sweep_progress.h"

namespace teleopsim::cli {
namespace {
namespace fs = std::filesystem;

struct SweepArgs {
  std::string scenario, seeds = "1-10", modes = "all", out = "out/sweep";
  int jobs = 2;
  std::vector<std::string> vary;  // --vary KEY=VALUES, at most two (sim/sweep_grid.h)
  std::vector<std::string> sets;  // --set KEY=VALUE, for every run
  bool quiet = false;             // as for `run`: no progress lines and no summary (failures still reported)
  std::string engine = "local";
  std::string slurm_partition, slurm_time;
  int slurm_array_max = 0;
  std::vector<std::string> slurm_extra;
  bool no_wait = false;
  std::string collect_dir;  // `sweep collect DIR`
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

std::unique_ptr<sim::SweepEngine> MakeEngine(const SweepArgs& a) {
  if (a.engine == "local") {
    if (a.no_wait) throw InputError("", "--no-wait", "only with --engine slurm");
    return sim::MakeLocalEngine(a.jobs);
  }
  if (a.engine != "slurm")
    throw InputError("", "--engine", "expected local or slurm; got '" + a.engine + "'");
  if (a.slurm_array_max < 0) throw InputError("", "--slurm-array-max", "must be >= 1 (0: no limit)");
  sim::SlurmOptions o;
  o.out = a.out;
  o.workdir = fs::current_path();
  o.partition = a.slurm_partition;
  o.time = a.slurm_time;
  o.array_max = a.slurm_array_max;
  o.extra = a.slurm_extra;
  o.wait = !a.no_wait;
  o.quiet = a.quiet;
  return sim::MakeSlurmEngine(o);
}

void Collect(const SweepArgs& a) {
  const fs::path out(a.collect_dir);
  const int missing = sim::CollectSweep(sim::ReadSweepSpec(out), out, a.quiet);
  if (missing)
    throw std::runtime_error(std::to_string(missing) +
                             " run(s) without a result; re-run the same sweep command to run them again");
}

void Sweep(const SweepArgs& a) {
  const auto seeds = ParseSeeds(a.seeds);
  std::vector<sim::VaryAxis> axes;
  for (const auto& spec : a.vary) axes.push_back(sim::ParseVaryAxis(spec));
  const auto grid = sim::MakeGrid(axes);
  std::vector<sim::ScenarioOverride> sets;
  for (const auto& spec : a.sets) sets.push_back(sim::ParseOverride(spec));
  if (a.jobs < 1 || a.jobs > 64) throw InputError("", "--jobs", "must be in [1, 64]");
  if (a.scenario.empty()) throw InputError("", "--scenario", "required (or: teleopsim sweep collect DIR)");
  const std::unique_ptr<sim::SweepEngine> engine = MakeEngine(a);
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
  const std::vector<sim::SweepTask> all = sim::MakeSweepTasks(request, grid);
  std::vector<sim::SweepTask> todo;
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
  const sim::SweepSpec spec{a.scenario, a.modes, seeds, axes, sets, a.engine};
  sim::WriteSweepSpec(spec, out);
  if (!a.quiet)
    std::fprintf(stderr, "teleopsim sweep: %zu runs to do, %d already done, %s\n", todo.size(), skipped,
                 engine->Describe().c_str());
  sim::SweepProgress progress(static_cast<int>(all.size()), skipped, a.quiet, isatty(STDERR_FILENO) == 1);
  const sim::EngineOutcome outcome = engine->Execute(todo, progress);
  progress.End();
  if (!outcome.waited) return;  // submitted; `sweep collect OUT` aggregates later
  const int missing = sim::CollectSweep(spec, out, a.quiet);
  if (missing)
    throw std::runtime_error(std::to_string(missing) + " run(s) failed; re-run the sweep to retry them");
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
  sw->add_option("--scenario,-s", args->scenario, "scenario YAML file (required)");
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
  sw->add_option("--engine", args->engine,
                 "how the runs are executed: local (--jobs processes here, the default) or slurm (one "
                 "job array through sbatch; docs/results.md)");
  sw->add_flag("--no-wait", args->no_wait,
               "slurm: submit, print the job id and return; aggregate later with `sweep collect OUT`");
  sw->add_option("--slurm-partition", args->slurm_partition, "slurm: the partition (default: the cluster's)");
  sw->add_option("--slurm-time", args->slurm_time,
                 "slurm: time limit per run, sbatch --time syntax, e.g. 0:20:00 (default: the partition's)");
  sw->add_option("--slurm-array-max", args->slurm_array_max,
                 "slurm: at most N runs at once (the array throttle %N; default: no limit)");
  sw->add_option("--slurm-extra", args->slurm_extra,
                 "slurm: one more sbatch option, e.g. --slurm-extra=--mem=2G (repeatable)")
      ->allow_extra_args(false);
  CLI::App* collect = sw->add_subcommand(
      "collect",
      "Aggregate a sweep directory again (after --no-wait, or with runs still missing): writes "
      "sweep.json, sweep.md, rms_by_section.png (and with --vary grid.csv and the maps) and reports "
      "every run without a result.");
  collect->add_option("dir", args->collect_dir, "the sweep's output directory (--out)")->required();
  collect->add_flag("--quiet,-q", args->quiet,
                    "no summary output (runs without a result are still reported)");
  collect->callback([args] { Collect(*args); });
  sw->callback([args, collect] {
    if (!collect->parsed()) Sweep(*args);
  });
}

}  // namespace teleopsim::cli

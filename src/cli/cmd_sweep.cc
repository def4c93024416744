// teleopsim sweep: one scenario over many seeds (delay realisations) and an optional
// parameter grid. Every run is a separate `teleopsim run` process: deterministic per seed,
// isolated (libsumo is a process-wide singleton and MUMPS in Ipopt 3.11.9 is not thread-safe,
// docs/nmpc.md), and a finished run survives an interrupted sweep. A run
// writes into DIR/.../seed_N.tmp and is renamed to seed_N when complete; re-running the
// sweep skips every seed_N that has a summary.json. This file builds the list of runs; an
// engine (sim/sweep_engine.h: local processes or a Slurm job array) executes it.
// `teleopsim sweep collect DIR` aggregates DIR again from its sweep_spec.json.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "common/errors.h"
#include "src/cli/commands.h"
#include "src/sim/sweep.h"
#include "src/sim/sweep_engine.h"

namespace teleopsim::cli {
namespace {
namespace fs = std::filesystem;

struct SweepArgs {
  std::string scenario, seeds = "1-10", modes = "all", out = "out/sweep";
  int jobs = 2;
  std::string vary;
  bool quiet = false;  // as for `run`: no progress lines and no summary (failures still reported)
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

std::unique_ptr<sim::SweepEngine> MakeEngine(const SweepArgs& a) {
  if (a.engine == "local") {
    if (a.no_wait) throw InputError("", "--no-wait", "only with --engine slurm");
    return sim::MakeLocalEngine(a.jobs, a.quiet);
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
  const sim::SweepSpec spec = sim::ReadSweepSpec(out);
  const int missing = sim::CollectSweep(spec, out, a.quiet);
  if (missing)
    throw std::runtime_error(std::to_string(missing) +
                             " run(s) without a result; re-run the same sweep command to run them again");
}

void Sweep(const SweepArgs& a) {
  const auto seeds = ParseSeeds(a.seeds);
  const auto grid = ParseVary(a.vary);
  if (a.jobs < 1 || a.jobs > 64) throw InputError("", "--jobs", "must be in [1, 64]");
  if (a.scenario.empty()) throw InputError("", "--scenario", "required (or: teleopsim sweep collect DIR)");
  const std::unique_ptr<sim::SweepEngine> engine = MakeEngine(a);
  {
    std::ifstream probe(a.scenario);
    if (!probe) throw InputError(a.scenario, "--scenario", "cannot open file");
  }
  const fs::path out(a.out);
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::vector<sim::SweepTask> todo;
  int skipped = 0;
  for (const auto& [label, value] : grid) {
    for (long long seed : seeds) {
      const fs::path dir = sim::SweepRunDir(out, label, seed);
      if (fs::exists(dir / "summary.json")) {
        ++skipped;
        continue;
      }
      sim::SweepTask j;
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
  sim::WriteSweepSpec({a.scenario, a.modes, seeds, grid, a.engine}, out);
  if (!a.quiet)
    std::fprintf(stderr, "teleopsim sweep: %zu runs to do, %d already done, %s\n", todo.size(), skipped,
                 engine->Describe().c_str());
  const sim::EngineOutcome outcome = engine->Execute(todo);
  if (!outcome.waited) return;  // submitted; `sweep collect OUT` aggregates later
  const int missing = sim::CollectSweep({a.scenario, a.modes, seeds, grid, a.engine}, out, a.quiet);
  if (missing)
    throw std::runtime_error(std::to_string(missing) + " run(s) failed; re-run the sweep to retry them");
}

}  // namespace

void AddSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* sw = app.add_subcommand(
      "sweep",
      "Run a scenario over many seeds (and an optional parameter grid), each run a separate process.\n"
      "Writes OUT/[vary/]seed_N/ per run and OUT/sweep.json, OUT/sweep.md, OUT/rms_by_section.png.\n"
      "Interrupting keeps the finished runs; running the same command again skips them.");
  sw->add_option("--scenario,-s", args->scenario, "scenario YAML file (required)");
  sw->add_option("--seeds", args->seeds, "seeds: a range 1-20 and/or a list 1,4,7 (default: 1-10)");
  sw->add_option("--mode,-m", args->modes, "comma-separated modes or all (default: all)");
  sw->add_option("--jobs,-j", args->jobs, "runs at a time (default: 2)");
  sw->add_option("--out,-o", args->out, "output directory (default: out/sweep)");
  sw->add_option("--vary", args->vary, "parameter grid: speed_kmh=V1,V2,... (overrides every mode's speed)");
  sw->add_flag("--quiet,-q", args->quiet, "no progress or summary output (failed runs are still reported)");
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
      "sweep.json, sweep.md, rms_by_section.png and reports every run without a result.");
  collect->add_option("dir", args->collect_dir, "the sweep's output directory (--out)")->required();
  collect->add_flag("--quiet,-q", args->quiet,
                    "no summary output (runs without a result are still reported)");
  collect->callback([args] { Collect(*args); });
  sw->callback([args, collect] {
    if (!collect->parsed()) Sweep(*args);
  });
}

}  // namespace teleopsim::cli

// `teleopsim map stability`: where each mode stops being drivable, as a function of speed
// and downlink delay (src/sim/stability_map.h has the method; docs/results.md "The
// stability map"). Every evaluation is `seeds` separate `teleopsim run` processes of one mode
// at one speed and one downlink GEV location, executed by a sweep engine (local processes or a
// Slurm job array) round by round: one round holds the next delay of every open search.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include "common/errors.h"
#include "src/cli/commands.h"
#include "src/render/canvas.h"
#include "src/render/stability_plot.h"
#include "src/sim/scenario.h"
#include "src/sim/scenario_override.h"
#include "src/sim/stability_map.h"
#include "src/sim/sweep_engine.h"
#include "src/sim/sweep_grid.h"
#include "src/sim/sweep_progress.h"
#include "teleop/gev.h"

namespace teleopsim::cli {
namespace {
namespace fs = std::filesystem;

struct MapArgs {
  std::string scenario, speeds = "10:40:5", modes = "delayed,smith,srpt", out = "out/stability";
  int seeds = 3;
  std::string mu_range = "auto";
  double tolerance_ms = 10.0, min_completion = 1.0;
  int jobs = 2;
  std::string engine = "local";
  std::string slurm_partition, slurm_time;
  int slurm_array_max = 0;
  std::vector<std::string> sets;  // --set KEY=VALUE for every run
  bool quiet = false;
};

std::vector<std::string> SplitComma(const std::string& s) {
  std::vector<std::string> out;
  std::size_t b = 0;
  while (b <= s.size()) {
    const std::size_t e = s.find(',', b);
    out.push_back(s.substr(b, e == std::string::npos ? std::string::npos : e - b));
    if (e == std::string::npos) break;
    b = e + 1;
  }
  return out;
}

render::StabilityChart Chart(const sim::StabilityConfig& c, const std::vector<sim::StabilitySearch>& searches,
                             const sim::Scenario& sc) {
  render::StabilityChart ch;
  ch.title = "Stability map: " + sc.name + " - the mean downlink delay each mode still completes";
  ch.range_lo_ms = sim::StabilityMeanDelayMs(c, c.mu_lo_ms);
  ch.range_hi_ms = sim::StabilityMeanDelayMs(c, c.mu_hi_ms);
  for (const auto& mode : c.modes) {
    render::StabilitySeries s;
    s.mode = mode;
    for (const auto& q : searches) {
      if (q.mode != mode) continue;
      render::StabilityPoint p;
      p.speed_kmh = std::stod(q.speed_kmh);
      if (q.below_range) {
        p.kind = render::StabilityPoint::Kind::kBelowRange;
      } else if (q.above_range) {
        p.kind = render::StabilityPoint::Kind::kAboveRange;
      } else if (q.Done(c)) {
        p.kind = render::StabilityPoint::Kind::kFound;
        p.lo_ms = sim::StabilityMeanDelayMs(c, *q.drivable_mu);
        p.hi_ms = sim::StabilityMeanDelayMs(c, *q.failed_mu);
        p.value_ms = 0.5 * (p.lo_ms + p.hi_ms);
      } else {
        p.kind = render::StabilityPoint::Kind::kIncomplete;
      }
      s.points.push_back(p);
    }
    ch.series.push_back(s);
  }
  const double mean =
      teleop::GevMean({sc.link.downlink.xi, sc.link.downlink.mu_ms, sc.link.downlink.sigma_ms});
  ch.operating_speed_kmh = sc.speed_kmh;
  ch.operating_delay_ms = mean;
  char label[160];
  std::snprintf(label, sizeof label, "scenario: %g km/h, mean %.1f ms (GEV %g, %g, %g ms)", sc.speed_kmh,
                mean, sc.link.downlink.xi, sc.link.downlink.mu_ms, sc.link.downlink.sigma_ms);
  ch.operating_label = label;
  char foot[300];
  std::snprintf(
      foot, sizeof foot,
      "Dot: bracket midpoint (bar: drivable .. not), bisection on mu to %g ms; drivable: >= %g of %zu "
      "seeds finish. Triangles: outside the range (dashed).",
      c.tolerance_ms, std::ceil(c.min_completion * static_cast<double>(c.seeds.size()) - 1e-9),
      c.seeds.size());
  ch.footnote = foot;
  return ch;
}

void WriteResults(const sim::StabilityConfig& c, const std::vector<sim::StabilitySearch>& searches,
                  const sim::Scenario& sc, const fs::path& out) {
  std::ofstream(out / "stability.json") << sim::StabilityJson(c, searches).dump(2) << "\n";
  std::ofstream(out / "stability.csv") << sim::StabilityCsv(c, searches);
  render::WritePng(render::DrawStabilityChart(Chart(c, searches, sc)), (out / "stability.png").string());
}

void MapStability(const MapArgs& a) {
  sim::StabilityConfig c;
  c.scenario = a.scenario;
  std::vector<sim::ScenarioOverride> sets;
  for (const auto& spec : a.sets) {
    sets.push_back(sim::ParseOverride(spec));
    if (sets.back().key == "network.downlink.mu_ms" || sets.back().key == "speed_kmh")
      throw InputError("", "--set", sets.back().key + " is what the map varies");
  }
  const sim::Scenario sc = sim::LoadScenario(a.scenario, sets);
  if (sc.link.downlink.kind != teleop::DelaySpec::Kind::kGev)
    throw InputError(a.scenario, "network.downlink.model",
                     "the stability map varies the downlink's GEV location: needs model: gev");
  c.xi = sc.link.downlink.xi;
  c.sigma_ms = sc.link.downlink.sigma_ms;
  for (const auto& v : sim::ParseVaryValues(a.speeds)) {
    double s = 0;
    try {
      s = std::stod(v);
    } catch (const std::exception&) {
      throw InputError("", "--speeds", "not a number: '" + v + "'");
    }
    if (!(s > 0 && s <= 150)) throw InputError("", "--speeds", "speeds must be in (0, 150] km/h");
    c.speeds_kmh.push_back(v);
  }
  std::set<std::string> seen;
  for (const auto& m : SplitComma(a.modes)) {
    if (m != "delayed" && m != "smith" && m != "srpt")
      throw InputError("", "--modes",
                       "'" + m + "' is not one of: delayed, smith, srpt (nodelay has no delay)");
    if (seen.insert(m).second) c.modes.push_back(m);
  }
  if (a.seeds < 1 || a.seeds > 1000) throw InputError("", "--seeds", "must be in [1, 1000]");
  for (int s = 1; s <= a.seeds; ++s) c.seeds.push_back(s);
  // The lowest location whose GEV lower bound mu - sigma/xi is not negative (the loader's rule).
  const double mu_floor = c.xi > 0 ? std::ceil(c.sigma_ms / c.xi) : 0.0;
  if (a.mu_range == "auto") {
    c.mu_lo_ms = mu_floor;
    c.mu_hi_ms = 1500.0;
  } else {
    const auto colon = a.mu_range.find(':');
    try {
      if (colon == std::string::npos) throw std::invalid_argument("");
      c.mu_lo_ms = std::stod(a.mu_range.substr(0, colon));
      c.mu_hi_ms = std::stod(a.mu_range.substr(colon + 1));
    } catch (const std::exception&) {
      throw InputError("", "--mu-range", "expected LO:HI in ms (or auto), got '" + a.mu_range + "'");
    }
    if (!(c.mu_lo_ms >= mu_floor))
      throw InputError("", "--mu-range",
                       "LO must be >= " + sim::StabilityMuLabel(mu_floor) +
                           " ms: below it the GEV's lower bound mu - sigma/xi is a negative delay");
    if (!(c.mu_hi_ms > c.mu_lo_ms && c.mu_hi_ms <= 60'000))
      throw InputError("", "--mu-range", "HI must be above LO and <= 60000 ms");
  }
  if (!(a.tolerance_ms >= 0.5)) throw InputError("", "--tolerance-ms", "must be >= 0.5 ms");
  if (!(a.min_completion > 0 && a.min_completion <= 1))
    throw InputError("", "--min-completion", "must be in (0, 1]");
  c.tolerance_ms = a.tolerance_ms;
  c.min_completion = a.min_completion;
  if (a.jobs < 1 || a.jobs > 64) throw InputError("", "--jobs", "must be in [1, 64]");
  // Both ends of the range load (a speed is passed as --speed-kmh, checked above).
  for (double mu : {c.mu_lo_ms, c.mu_hi_ms})
    sim::CheckGridPoint(a.scenario, sets, sim::StabilityPoint(c.speeds_kmh.front(), mu));

  const fs::path out(a.out);
  fs::create_directories(out);
  std::unique_ptr<sim::SweepEngine> engine;
  if (a.engine == "local") {
    engine = sim::MakeLocalEngine(a.jobs);
  } else {
    sim::SlurmOptions so;
    so.out = out;
    so.workdir = fs::current_path();
    so.partition = a.slurm_partition;
    so.time = a.slurm_time;
    so.array_max = a.slurm_array_max;
    so.quiet = a.quiet;
    engine = sim::MakeSlurmEngine(so);
  }
  std::vector<sim::StabilitySearch> searches;
  for (const auto& v : c.speeds_kmh)
    for (const auto& m : c.modes) searches.push_back({v, m, {}, {}, false, false, {}});

  const std::string self = fs::read_symlink("/proc/self/exe").string();
  int round = 0;
  for (;;) {
    // Record what is on disk, then collect the runs still missing.
    std::vector<sim::SweepTask> todo;
    struct Pending {
      std::size_t search;
      double mu;
    };
    std::vector<Pending> pending;
    int reused = 0;
    for (std::size_t i = 0; i < searches.size(); ++i) {
      for (bool progressed = true; progressed;) {
        progressed = false;
        for (double mu : searches[i].Next(c)) {
          const sim::SweepPoint point = sim::StabilityPoint(searches[i].speed_kmh, mu);
          const fs::path mode_dir = out / searches[i].mode;
          if (const auto rate = sim::StabilityCompletion(mode_dir, point, c.seeds, searches[i].mode)) {
            searches[i].Record(c, mu, *rate);
            ++reused;
            progressed = true;
          }
        }
        if (progressed) continue;
        for (double mu : searches[i].Next(c)) {
          sim::SweepTaskRequest rq;
          rq.program = self;
          rq.scenario = a.scenario;
          rq.modes = searches[i].mode;
          rq.seeds = c.seeds;
          rq.sets = sets;
          rq.out = out / searches[i].mode;
          for (auto& t : sim::MakeSweepTasks(rq, {sim::StabilityPoint(searches[i].speed_kmh, mu)})) {
            if (sim::SweepTaskDone(t)) continue;
            fs::remove_all(t.out_dir);
            fs::create_directories(t.out_dir.parent_path());
            t.label = searches[i].mode + " " + t.label;
            todo.push_back(std::move(t));
          }
          pending.push_back({i, mu});
        }
      }
    }
    WriteResults(c, searches, sc, out);
    if (todo.empty()) break;
    ++round;
    if (!a.quiet)
      std::fprintf(stderr, "teleopsim map stability: round %d: %zu delays to try (%zu runs, %s)%s\n", round,
                   pending.size(), todo.size(), engine->Describe().c_str(),
                   round == 1 && reused > 0 ? (", " + std::to_string(reused) +
                                               " evaluations of an earlier map read from " + out.string())
                                                  .c_str()
                                            : "");
    sim::SweepProgress progress(static_cast<int>(todo.size()), 0, a.quiet, isatty(STDERR_FILENO) == 1);
    const sim::EngineOutcome outcome = engine->Execute(todo, progress);
    progress.End();
    if (!outcome.waited)
      throw std::runtime_error(
          "the map needs each round's results before the next: run it without --no-wait");
    if (outcome.failed > 0)
      throw std::runtime_error(
          std::to_string(outcome.failed) + " run(s) failed; what finished is kept in " + out.string() +
          " (stability.json: status incomplete); run the same command again to retry them");
  }
  if (!a.quiet) {
    std::printf("| speed [km/h] | mode | critical mean delay [ms] | bracket of mu [ms] | evaluations |\n");
    std::printf("|---|---|---|---|---|\n");
    for (const auto& s : searches) {
      std::string crit;
      char buf[96];
      if (s.below_range) {
        std::snprintf(buf, sizeof buf, "< %.1f (fails at the lowest)",
                      sim::StabilityMeanDelayMs(c, c.mu_lo_ms));
      } else if (s.above_range) {
        std::snprintf(buf, sizeof buf, "> %.1f (drives at the highest)",
                      sim::StabilityMeanDelayMs(c, c.mu_hi_ms));
      } else {
        std::snprintf(buf, sizeof buf, "%.1f",
                      sim::StabilityMeanDelayMs(c, 0.5 * (*s.drivable_mu + *s.failed_mu)));
      }
      crit = buf;
      std::string bracket = "-";
      if (s.drivable_mu && s.failed_mu)
        bracket =
            "(" + sim::StabilityMuLabel(*s.drivable_mu) + ", " + sim::StabilityMuLabel(*s.failed_mu) + "]";
      std::printf("| %s | %s | %s | %s | %zu |\n", s.speed_kmh.c_str(), s.mode.c_str(), crit.c_str(),
                  bracket.c_str(), s.evaluations.size());
    }
    std::printf("\nresults in %s/ (stability.json, stability.csv, stability.png; runs in <mode>/)\n",
                out.string().c_str());
  }
}

}  // namespace

void AddMapCommand(CLI::App& app) {
  CLI::App* map =
      app.add_subcommand("map", "Maps over delay and speed (docs/results.md, \"The stability map\")");
  map->require_subcommand(1);
  auto a = std::make_shared<MapArgs>();
  CLI::App* st = map->add_subcommand(
      "stability",
      "For each speed and mode, the mean downlink delay beyond which the mode no longer completes the "
      "scenario:\nbisection on the downlink GEV's location mu (its shape and scale as the scenario has "
      "them), "
      "the same seeds\nat every delay. Writes OUT/stability.json, OUT/stability.csv, OUT/stability.png and "
      "the "
      "runs in OUT/<mode>/;\nrunning the same command again reuses every finished run.");
  st->add_option("--scenario,-s", a->scenario, "scenario YAML file (its downlink must be model: gev)")
      ->required();
  st->add_option("--speeds", a->speeds, "speeds [km/h]: start:stop:step or a list (default 10:40:5)");
  st->add_option("--modes,-m", a->modes, "comma-separated, of delayed, smith, srpt (default: all three)");
  st->add_option("--seeds", a->seeds, "seeds 1..N at every delay (default 3)");
  st->add_option("--mu-range", a->mu_range,
                 "LO:HI, the GEV location range searched [ms]; auto (default): from the lowest with a "
                 "non-negative lower bound (ceil(sigma/xi), 32 ms for the paper's law) to 1500");
  st->add_option("--tolerance-ms", a->tolerance_ms,
                 "bisection stops when the bracket is this narrow (default 10)");
  st->add_option("--min-completion", a->min_completion,
                 "drivable when at least this share of the seeds finish (default 1: all)");
  st->add_option("--engine", a->engine, "local (default: --jobs processes) or slurm (a job array per round)")
      ->check(CLI::IsMember({"local", "slurm"}));
  st->add_option("--jobs,-j", a->jobs, "local engine: runs at a time (default 2)");
  st->add_option("--slurm-partition", a->slurm_partition, "slurm engine: sbatch --partition");
  st->add_option("--slurm-time", a->slurm_time, "slurm engine: sbatch --time per run");
  st->add_option("--slurm-array-max", a->slurm_array_max, "slurm engine: at most N array tasks at once");
  st->add_option("--set", a->sets, "KEY=VALUE, repeatable: run --set for every run (e.g. ego.end_m=300)");
  st->add_option("--out,-o", a->out, "output directory (default: out/stability)");
  st->add_flag("--quiet,-q", a->quiet, "no progress and no table (failures are still reported)");
  st->callback([a] { MapStability(*a); });
}

}  // namespace teleopsim::cli

// teleopsim run: closed-loop runs of one scenario in one or more modes; results in --out.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "common/errors.h"
#include "common/units.h"
#include "src/cli/commands.h"
#include "src/sim/input_record.h"
#include "src/sim/modes.h"
#include "src/sim/results.h"
#include "src/sim/scenario.h"
#include "src/sim/scenario_override.h"
#include "src/sim/simulation.h"
#include "src/sumo/session.h"

namespace teleopsim::cli {
namespace {

struct RunArgs {
  std::string scenario;
  std::string modes = "all";
  std::string out = "out";
  long long seed = -1;
  double speed_kmh = -1;
  std::vector<std::string> sets;  // --set KEY=VALUE, in order
  bool quiet = false;
  bool no_images = false;
  bool gui = false;
  std::string record_nmpc;
  std::string srpt_cost_scaling;  // empty: the scenario's
  std::string smith_form;         // empty: the scenario's
  std::string srpt_kkt_solver;    // empty: the scenario's
  std::string srpt_solver;        // empty: the scenario's
  std::string longitudinal;       // empty: the scenario's operator.longitudinal
  double srpt_horizon_s = -1;     // < 0: the scenario's
  double srpt_decel = -1;         // < 0: the scenario's srpt.decel_max_per_mu
  bool print_diagram = false;
  bool video = false;
  std::string replay_inputs;  // a drive's inputs.csv
};

std::vector<sim::Mode> ParseModes(const std::string& list) {
  std::vector<sim::Mode> modes;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item == "all") {
      for (sim::Mode m : sim::kAllModes) modes.push_back(m);
      continue;
    }
    auto m = sim::ParseMode(item);
    if (!m)
      throw InputError("", "--mode", "unknown mode '" + item + "' (nodelay, delayed, smith, srpt, all)");
    modes.push_back(*m);
  }
  if (modes.empty()) throw InputError("", "--mode", "no mode given");
  return modes;
}

// A scenario choice overridden from the command line: empty keeps the scenario's; anything
// else must be one of the names in `table` (common/choices.h).
template <class E, std::size_t N>
void OverrideEnum(const std::string& value, const std::array<Choice<E>, N>& table, const char* option,
                  E* setting) {
  if (value.empty()) return;
  const auto parsed = ParseChoice(table, value);
  if (!parsed) throw InputError("", option, "'" + value + "' is not one of: " + ChoiceList(table));
  *setting = *parsed;
}

void Run(const RunArgs& a) {
  const auto modes = ParseModes(a.modes);
  std::vector<sim::ScenarioOverride> overrides;
  for (const auto& spec : a.sets) overrides.push_back(sim::ParseOverride(spec));
  sim::Scenario sc = sim::LoadScenario(a.scenario, overrides);
  // A recorded drive replayed: its mode, its seed (unless --seed), its input shaping.
  std::unique_ptr<sim::ReplayInput> replay;
  if (!a.replay_inputs.empty()) {
    replay = std::make_unique<sim::ReplayInput>(a.replay_inputs);
    if (modes.size() != 1 || modes.front() != replay->header().mode)
      throw InputError(a.replay_inputs, "--mode",
                       std::string("the inputs were recorded in mode ") +
                           sim::ModeName(replay->header().mode) + ": replay them with --mode " +
                           sim::ModeName(replay->header().mode));
    if (replay->header().scenario != sim::ScenarioToken(sc.name))
      throw InputError(a.replay_inputs, "scenario",
                       "the inputs were recorded on scenario '" + replay->header().scenario + "', not '" +
                           sim::ScenarioToken(sc.name) + "' (" + sc.file + ")");
    sc.seed = replay->header().seed;
    if (replay->header().max_time_s > 0) sc.max_time_s = replay->header().max_time_s;
  }
  if (a.seed >= 0) sc.seed = static_cast<std::uint64_t>(a.seed);
  OverrideEnum(a.srpt_cost_scaling, kCostScalingNames, "--srpt-cost-scaling", &sc.srpt_cost_scaling);
  OverrideEnum(a.smith_form, kSmithFormNames, "--smith-form", &sc.smith_form);
  OverrideEnum(a.srpt_kkt_solver, kKktSolverNames, "--srpt-kkt-solver", &sc.srpt_kkt_solver);
  OverrideEnum(a.srpt_solver, kNmpcSolverNames, "--srpt-solver", &sc.srpt_solver);
  OverrideEnum(a.longitudinal, kLongitudinalNames, "--operator-longitudinal", &sc.longitudinal.law);
  if (a.srpt_decel != -1) {
    if (!(a.srpt_decel >= 0.5 && a.srpt_decel <= 12.0))
      throw InputError("", "--srpt-decel-max-per-mu", "must be in [0.5, 12]");
    sc.srpt_decel_max_per_mu = a.srpt_decel;
  }
  if (a.srpt_horizon_s != -1) {
    if (const std::string why = sim::SrptHorizonProblem(a.srpt_horizon_s); !why.empty())
      throw InputError("", "--srpt-horizon-s", why);
    sc.srpt_horizon_s = a.srpt_horizon_s;
  }
  if (a.speed_kmh != -1 && !(a.speed_kmh > 0 && a.speed_kmh <= 150))
    throw InputError("", "--speed-kmh", "must be in (0, 150]");
  // SUMO's messages (every session: the world's geometry loads, each mode's run) go to
  // OUT/sumo.log, appended, and never to the terminal (docs/networks.md, "SUMO's messages").
  // --print-diagram runs nothing and writes nothing: its geometry loads' messages are dropped.
  if (!a.print_diagram) {
    std::filesystem::create_directories(a.out);
    sumo::SetSumoLogFile((std::filesystem::path(a.out) / "sumo.log").string());
    std::string head =
        "== teleopsim run: scenario " + sc.file + " (" + sc.name + "), modes " + a.modes + " ==\n";
    for (const auto& note : sc.sumo_notes) head += "teleopsim: " + note + "\n";
    sumo::AppendToSumoLog(head);
  }
  if (!a.quiet)
    std::fprintf(stderr, "teleopsim: %s: building the world (network, reference, environment)\n",
                 sc.name.c_str());
  const sim::World world = sim::BuildWorld(sc);
  if (a.print_diagram) {
    for (sim::Mode m : modes) {
      const double v_ref = (a.speed_kmh > 0 ? a.speed_kmh : sc.SpeedKmh(m)) / kKmhPerMps;
      const sim::ModeDiagram d = sim::MakeModeDiagram(world, m, v_ref, sim::RunOptions{});
      std::printf("%s\n", sim::DescribeModeDiagram(world, m, v_ref, d).c_str());
    }
    return;
  }
  std::vector<sim::RunResult> runs;
  for (sim::Mode m : modes) {
    sim::RunOptions opt;
    if (a.speed_kmh > 0) opt.speed_kmh = a.speed_kmh;
    opt.quiet = a.quiet;
    opt.gui = a.gui;
    opt.record_views = a.video;
    if (m == sim::Mode::kSrpt) opt.nmpc_record_path = a.record_nmpc;
    if (replay) {
      opt.human_input = replay.get();
      opt.human_params = replay->header().params;
      opt.after_human_station = [&](const teleop::HumanStation& st) {
        const auto dir = std::filesystem::path(a.out) / sim::ModeName(m);
        std::filesystem::create_directories(dir);
        sim::WriteInputsCsv(st, sc.name, m, sc.seed, sc.max_time_s, (dir / "inputs.csv").string());
      };
    }
    if (!a.quiet)
      opt.progress = [](const std::string& line) { std::fprintf(stderr, "\r  %s", line.c_str()); };
    runs.push_back(sim::RunMode(world, m, opt));
    const auto& r = runs.back();
    if (!a.quiet)
      std::fprintf(stderr,
                   "\r  %-8s %-16s overall RMS %.3f m, %.1f s simulated in %.1f s (%.0fx real time)\n",
                   sim::ModeName(m), sim::OutcomeName(r.outcome), r.overall.rms_lateral_m, r.sim_s, r.wall_s,
                   r.wall_s > 0 ? r.sim_s / r.wall_s : 0.0);
    // A run SUMO ended (its error, or the ego removed): one line, also under --quiet, like
    // every teleopsim warning; the event is in metrics.json, SUMO's messages in sumo.log.
    for (const auto& e : r.events)
      if (e.detail.rfind("removed: ", 0) == 0)
        std::fprintf(stderr, "teleopsim: warning: %s: mode %s: the run ended at t = %.2f s (%s): %s\n",
                     sc.file.c_str(), sim::ModeName(m), e.t_s, e.kind.c_str(), e.detail.substr(9).c_str());
  }
  // Modes already in --out from earlier runs of the same scenario join the summary and the
  // images, so `run --mode smith --out DIR` after `run --mode nodelay --out DIR` compares both.
  for (sim::Mode m : sim::kAllModes) {
    bool present = false;
    for (const auto& r : runs) present |= r.mode == m;
    if (present) continue;
    if (auto earlier = sim::LoadRunResult(world, a.out, m)) runs.push_back(std::move(*earlier));
  }
  std::sort(runs.begin(), runs.end(),
            [](const sim::RunResult& x, const sim::RunResult& y) { return x.mode < y.mode; });
  sim::WriteResults(world, runs, a.out);
  if (!a.no_images) {
    const double t = sim::RenderResults(world, runs, a.out);
    if (!a.quiet) std::fprintf(stderr, "  images rendered in %.2f s\n", t);
  }
  if (a.video) {
    for (const auto& r : runs)
      if (r.views.empty() && std::find(modes.begin(), modes.end(), r.mode) != modes.end())
        std::fprintf(stderr, "teleopsim: %s: the loop recorded no view samples, no chase.mp4\n",
                     sim::ModeName(r.mode));
    const double t = sim::WriteChaseVideos(world, runs, a.out);
    if (!a.quiet) std::fprintf(stderr, "  videos written in %.2f s\n", t);
  }
  if (!a.quiet) {
    int warnings = 0;
    for (const auto& r : runs)
      if (std::find(modes.begin(), modes.end(), r.mode) != modes.end()) warnings += r.sumo_warnings;
    std::cout << sim::SummaryMarkdown(world, runs) << "\nresults in " << a.out
              << "/ (SUMO's messages: sumo.log, " << warnings << (warnings == 1 ? " warning" : " warnings")
              << " in this invocation's runs)\n";
  }
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand(
      "run",
      "Drive a scenario in closed loop in one or more modes and write trajectories, metrics and images.\n"
      "Writes OUT/summary.json, OUT/summary.md, OUT/reference.csv, OUT/sumo.log (SUMO's messages, appended), "
      "OUT/<mode>/{trajectory.csv,metrics.json},\n"
      "OUT/overlay_all.png, OUT/overlay_<section>.png, OUT/signals.png, OUT/safety.png, "
      "OUT/rms_by_section.png;\n"
      "with --video also OUT/<mode>/chase.mp4.");
  run->add_option("--scenario,-s", args->scenario, "scenario YAML file (see scenarios/README.md)")
      ->required();
  run->add_option("--mode,-m", args->modes,
                  "comma-separated modes: nodelay, delayed, smith, srpt, or all (default: all)");
  run->add_option("--out,-o", args->out, "output directory (default: out)");
  run->add_option("--seed", args->seed, "override the scenario's seed (delay draws, SUMO)");
  run->add_option("--speed-kmh", args->speed_kmh,
                  "override the reference speed of every mode [km/h] (also a mode_speed_kmh entry)");
  run->add_option("--set", args->sets,
                  "KEY=VALUE, repeatable: put VALUE into the scenario's YAML at KEY before it is read and "
                  "checked, e.g. network.downlink.mu_ms=150, sections[F].maneuver.wavelength_m=32 (a list "
                  "item by index or id), end.max_time_s=60; a KEY the scenario would not read is an error. "
                  "Recorded in summary.json \"overrides\" (docs/results.md)");
  run->add_flag("--quiet,-q", args->quiet, "no progress or summary output");
  run->add_flag("--no-images", args->no_images, "skip rendering the PNG images");
  run->add_flag("--print-diagram", args->print_diagram,
                "print each mode's blocks, link directions and schedule table, and run nothing");
  run->add_flag("--video", args->video,
                "also write OUT/<mode>/chase.mp4 for each mode run now: the true street (chase camera behind "
                "the ego) beside the operator's view from its latest frame, with the frame's age; 10 fps, "
                "real time");
  run->add_flag("--gui", args->gui, "show the run live in sumo-gui (needs a display; SUMO over libtraci)");
  run->add_option("--operator-longitudinal", args->longitudinal,
                  "how the operator chooses its speed: traffic (the IDM on the street it sees: leaders, red "
                  "lights, yielding) or cruise (constant V_ref, the paper's); overrides the scenario's "
                  "operator.longitudinal (docs/operators.md)");
  run->add_option("--srpt-cost-scaling", args->srpt_cost_scaling,
                  "srpt: NMPC cost convention, acados (stage costs times h, the default: how the paper's "
                  "acados solvers weight them) or sum (eq. cost0 as printed); overrides the scenario's "
                  "srpt.cost_scaling (docs/nmpc.md)");
  run->add_option("--smith-form", args->smith_form,
                  "smith: the prediction's pose part, se2 (composed as a rigid motion, default) or paper "
                  "(the change of P' added to the delayed state, as printed); overrides the scenario's "
                  "smith.form (docs/operators.md)");
  run->add_option("--srpt-kkt-solver", args->srpt_kkt_solver,
                  "srpt: who solves Ipopt's KKT systems, riccati (stage-wise, default) or mumps "
                  "(Ipopt's own sparse path, same iterations, ~2.4x slower); overrides the scenario's "
                  "srpt.kkt_solver (docs/nmpc.md)");
  run->add_option(
      "--srpt-solver", args->srpt_solver,
      "srpt: who solves the NMPC, ipopt (default) or rti (one Gauss-Newton SQP step per update "
      "on a stage-structured interior-point QP); overrides the scenario's srpt.solver (docs/nmpc.md)");
  run->add_option("--srpt-horizon-s", args->srpt_horizon_s,
                  "srpt: NMPC horizon [s], a multiple of 0.02 s; overrides the scenario's srpt.horizon_s "
                  "(the pose selector looks ahead by the same horizon)");
  run->add_option(
      "--srpt-decel-max-per-mu", args->srpt_decel,
      "srpt: the NMPC's deceleration bound a_min = -value x mu_cons [m/s^2] (paper: 4); overrides "
      "the scenario's srpt.decel_max_per_mu");
  run->add_option(
      "--replay-inputs", args->replay_inputs,
      "a drive's OUT/<mode>/inputs.csv: the station's operator is the recorded person, row by row at "
      "the same command instants (with the recorded seed unless --seed, and the recorded input "
      "shaping); same scenario and mode give the drive's trajectory and metrics; writes "
      "OUT/<mode>/inputs.csv again (docs/drive.md)");
  run->add_option("--record-nmpc", args->record_nmpc,
                  "srpt: write every NMPC problem as JSON lines to this file (input of `bench nmpc`)");
  run->callback([args] { Run(*args); });
}

}  // namespace teleopsim::cli

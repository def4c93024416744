// `teleopsim bench run`: run speed of whole closed-loop runs (issue 6, "Run speed").
//
// For each mode it builds nothing twice (one World per scenario), runs the mode through
// sim::RunMode exactly as `teleopsim run` does, and reports as JSON on stdout:
//   sim_s, wall_s, real_time_factor = sim_s / wall_s, and the target (srpt >= 10x, the
//   station-side modes >= 100x real time on this 2-core machine);
//   cpu_s (this thread's CPU time) and real_time_factor_cpu = sim_s / cpu_s: on a loaded
//   machine wall time includes waiting for a core, CPU time does not;
//   time_s: where the wall time goes (RunResult.time: plant, sumo, control, nmpc, other) and
//   the same as fractions of wall_s;
//   nmpc (srpt): solves, mean/p50/p99/max solve time [ms], failures;
//   traffic: SUMO's step and options as run, background vehicles after each traffic step
//   (mean, min, max; halting = standing below 0.1 m/s, so a gridlock shows), SUMO's step,
//   the vehicle read and the whole loop per traffic step [ms]; large_network_target: issue
//   13's >= 20x real time (the loop) with >= 1,000 vehicles at every step.
// Then it renders every image of the runs (sim::RenderResults) into --out (default: a
// temporary directory, removed afterwards) and reports render_s against the 2 s target.
// The machine's load average at start is printed too: figures taken under load are not
// the machine's speed. Run on an idle machine: taskset -c 1 teleopsim bench run.
#include <sys/resource.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/errors.h"
#include "src/cli/commands.h"
#include "src/sim/results.h"
#include "src/sim/scenario.h"
#include "src/sim/simulation.h"

namespace teleopsim::cli {
namespace {

constexpr const char* kCmdLine = "command line";
// Issue 13's speed target on large networks: at least this many background vehicles in the
// network at every traffic step, and the loop (SUMO's load and warm-up excluded) this fast.
constexpr long kLargeNetworkVehicles = 1000;
constexpr double kLargeNetworkRtf = 20.0;

struct BenchRunOptions {
  std::string scenario = "scenarios/paper_track.yaml";
  std::string modes = "all";
  long long seed = -1;
  double speed_kmh = -1;
  std::string out;  // where the images go; empty: a temporary directory
  bool no_render = false;
};

double ThreadCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

std::vector<sim::Mode> ParseModeList(const std::string& list) {
  std::vector<sim::Mode> modes;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item == "all") {
      for (sim::Mode m : sim::kAllModes) modes.push_back(m);
      continue;
    }
    const auto m = sim::ParseMode(item);
    if (!m)
      throw InputError(kCmdLine, "--mode",
                       "unknown mode '" + item + "' (nodelay, delayed, smith, srpt, all)");
    modes.push_back(*m);
  }
  if (modes.empty()) throw InputError(kCmdLine, "--mode", "no mode given");
  return modes;
}

double R3(double v) { return sim::Round(v, 3); }

void RunBenchRun(const BenchRunOptions& o) {
  const std::vector<sim::Mode> modes = ParseModeList(o.modes);
  if (o.speed_kmh != -1 && !(o.speed_kmh > 0 && o.speed_kmh <= 150))
    throw InputError(kCmdLine, "--speed-kmh", "must be in (0, 150]");
  sim::Scenario sc = sim::LoadScenario(o.scenario);
  if (o.seed >= 0) sc.seed = static_cast<std::uint64_t>(o.seed);
  double load[3] = {0, 0, 0};
  const int nload = getloadavg(load, 3);

  const auto w0 = std::chrono::steady_clock::now();
  const sim::World world = sim::BuildWorld(sc);
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();

  nlohmann::ordered_json out;
  out["scenario"] = sc.name;
  out["seed"] = sc.seed;
  out["hardware_threads"] = std::thread::hardware_concurrency();
  out["load_average_1min_at_start"] = nload > 0 ? sim::Round(load[0], 2) : -1.0;
  out["build_world_s"] = R3(build_s);
  out["modes"] = nlohmann::ordered_json::object();
  std::vector<sim::RunResult> runs;
  bool all_met = true;
  for (sim::Mode m : modes) {
    sim::RunOptions opt;
    opt.quiet = true;
    if (o.speed_kmh > 0) opt.speed_kmh = o.speed_kmh;
    const double cpu0 = ThreadCpuSeconds();
    runs.push_back(sim::RunMode(world, m, opt));
    const double cpu_s = ThreadCpuSeconds() - cpu0;
    const sim::RunResult& r = runs.back();
    const double target = m == sim::Mode::kSrpt ? 10.0 : 100.0;
    const double rtf = r.wall_s > 0 ? r.sim_s / r.wall_s : 0.0;
    const double rtf_cpu = cpu_s > 0 ? r.sim_s / cpu_s : 0.0;
    const auto& t = r.time;
    const auto frac = [&](double x) { return r.wall_s > 0 ? sim::Round(x / r.wall_s, 3) : 0.0; };
    nlohmann::ordered_json j;
    j["outcome"] = sim::OutcomeName(r.outcome);
    j["speed_kmh"] = r.speed_kmh;
    j["sim_s"] = R3(r.sim_s);
    j["wall_s"] = R3(r.wall_s);
    j["real_time_factor"] = sim::Round(rtf, 1);
    j["cpu_s"] = R3(cpu_s);
    j["real_time_factor_cpu"] = sim::Round(rtf_cpu, 1);
    j["target_real_time_factor"] = target;
    j["meets_target"] = rtf >= target;
    j["time_s"] = {{"plant", R3(t.plant_s)}, {"sumo", R3(t.sumo_s)},   {"control", R3(t.control_s)},
                   {"nmpc", R3(t.nmpc_s)},   {"other", R3(t.other_s)}, {"start", R3(t.start_s)}};
    // Inside sumo: SUMO's step, reading the vehicles, perception; inside other: collisions.
    j["sumo_parts_s"] = {{"sumo_step", R3(t.sumo_step_s)},
                         {"read_vehicles", R3(t.sumo_read_s)},
                         {"perception", R3(t.perception_s)},
                         {"collision_checks", R3(t.collision_s)}};
    j["mean_vehicles_in_network"] =
        t.traffic_steps > 0 ? sim::Round(static_cast<double>(t.vehicle_reads) / t.traffic_steps, 1) : 0.0;
    // The loop alone (SUMO's load and the warm-up left out): what a run costs per simulated second.
    const double loop_s = r.wall_s - t.start_s;
    const double rtf_loop = loop_s > 0 ? r.sim_s / loop_s : 0.0;
    j["real_time_factor_loop"] = sim::Round(rtf_loop, 1);
    // The background traffic the loop carried: how much of it there was and whether it moved
    // (a network full of standing vehicles is a gridlock, not traffic), and SUMO's step as run.
    const double steps = static_cast<double>(std::max(1L, t.traffic_steps));
    nlohmann::ordered_json options = nlohmann::ordered_json::array();
    for (const auto& v : sc.sumo_config_options) options.push_back(v);
    for (const auto& v : sc.sumo_options) options.push_back(v);
    j["traffic"] = {
        {"sumo_step_s", sc.sumo_step_s},
        {"sumo_options", options},
        {"traffic_steps", t.traffic_steps},
        {"vehicles_mean", sim::Round(static_cast<double>(t.vehicle_reads) / steps, 1)},
        {"vehicles_min", t.min_vehicles},
        {"vehicles_max", t.max_vehicles},
        {"halting_mean", sim::Round(static_cast<double>(t.halting_reads) / steps, 1)},
        {"halting_fraction",
         t.vehicle_reads > 0 ? sim::Round(static_cast<double>(t.halting_reads) / t.vehicle_reads, 3) : 0.0},
        {"sumo_step_ms_per_step", R3(1e3 * t.sumo_step_s / steps)},
        {"read_vehicles_ms_per_step", R3(1e3 * t.sumo_read_s / steps)},
        {"loop_ms_per_step", R3(1e3 * loop_s / steps)}};
    // Issue 13: with >= 1,000 vehicles in the network the loop runs >= 20x real time.
    j["large_network_target"] = {
        {"vehicles_min_at_least", kLargeNetworkVehicles},
        {"real_time_factor_loop_at_least", kLargeNetworkRtf},
        {"applies", t.min_vehicles >= kLargeNetworkVehicles},
        {"meets_target", t.min_vehicles >= kLargeNetworkVehicles && rtf_loop >= kLargeNetworkRtf}};
    j["time_fraction"] = {{"plant", frac(t.plant_s)},
                          {"sumo", frac(t.sumo_s)},
                          {"control", frac(t.control_s)},
                          {"nmpc", frac(t.nmpc_s)},
                          {"other", frac(t.other_s)}};
    if (r.nmpc) {
      const auto& n = *r.nmpc;
      j["nmpc"] = {{"solves", n.solves},
                   {"mean_ms", R3(n.MeanMs())},
                   {"p50_ms", R3(n.PercentileMs(50))},
                   {"p99_ms", R3(n.PercentileMs(99))},
                   {"max_ms", R3(n.MaxMs())},
                   {"mean_iterations", sim::Round(n.MeanIterations(), 2)},
                   {"failures", n.failures}};
    }
    all_met = all_met && rtf >= target;
    out["modes"][sim::ModeName(m)] = j;
  }
  if (!o.no_render) {
    namespace fs = std::filesystem;
    const bool temp = o.out.empty();
    fs::path dir = temp ? fs::temp_directory_path() / ("teleopsim-bench-run-" + std::to_string(getpid()))
                        : fs::path(o.out);
    fs::create_directories(dir);
    const double render_s = sim::RenderResults(world, runs, dir.string());
    std::size_t images = 0;
    for (const auto& e : fs::directory_iterator(dir)) images += e.path().extension() == ".png";
    if (temp) fs::remove_all(dir);
    out["render"] = {
        {"images", images}, {"render_s", R3(render_s)}, {"target_s", 2.0}, {"meets_target", render_s < 2.0}};
    all_met = all_met && render_s < 2.0;
  }
  out["all_targets_met"] = all_met;
  std::printf("%s\n", out.dump(2).c_str());
}

}  // namespace

void AddBenchRunSubcommand(CLI::App* bench) {
  auto o = std::make_shared<BenchRunOptions>();
  CLI::App* run = bench->add_subcommand(
      "run",
      "Time whole closed-loop runs per mode and the rendering of all images; print JSON with the\n"
      "real-time factor (simulated / wall seconds, and / CPU seconds), where the time goes (plant,\n"
      "SUMO, control, NMPC, other) and the render time, against the targets (srpt >= 10x,\n"
      "others >= 100x real time, images < 2 s). Measure on an idle machine.");
  run->add_option("--scenario,-s", o->scenario, "scenario YAML (default scenarios/paper_track.yaml)");
  run->add_option("--mode,-m", o->modes, "comma-separated modes or all (default all)");
  run->add_option("--seed", o->seed, "override the scenario's seed");
  run->add_option("--speed-kmh", o->speed_kmh, "override the reference speed of every mode [km/h]");
  run->add_option("--out,-o", o->out, "keep the rendered images in this directory (default: temporary)");
  run->add_flag("--no-render", o->no_render, "skip timing the rendering");
  run->callback([o] { RunBenchRun(*o); });
}

}  // namespace teleopsim::cli

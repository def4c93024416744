// `teleopsim scenario init`: a runnable, commented scenario from a SUMO network (or a
// .sumocfg) and two edges. Thin: the decisions live in src/sim/scenario_init.h.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string>

#include "common/errors.h"
#include "src/cli/commands.h"
#include "src/sim/scenario_init.h"

namespace teleopsim::cli {
namespace {

void PrintProgress(const std::string& line) { std::fprintf(stderr, "  %s\n", line.c_str()); }

void RunInit(const sim::InitRequest& rq, bool quiet) {
  const sim::InitResult r = sim::InitScenario(rq, quiet ? nullptr : PrintProgress);
  std::printf(
      "wrote %s: %zu edges, %.1f m, %d signalised junction%s, %zu section%s, %d lane change%s, "
      "warm-up %.0f s (peak %d vehicles)\n",
      rq.out_file.c_str(), r.edges.size(), r.length_m, r.signals, r.signals == 1 ? "" : "s",
      r.sections.size(), r.sections.size() == 1 ? "" : "s", r.lanes.LaneChanges(),
      r.lanes.LaneChanges() == 1 ? "" : "s", r.warmup_s, r.peak_vehicles);
  if (!r.random_trips_file.empty())
    std::printf("wrote %s (randomTrips.py demand)\n", r.random_trips_file.c_str());
  std::printf("run it: teleopsim run --scenario %s --out DIR\n", rq.out_file.c_str());
}

}  // namespace

void AddScenarioCommand(CLI::App& app) {
  CLI::App* scenario =
      app.add_subcommand("scenario", "Scenario tools (init: a scenario from your own SUMO network)");
  scenario->require_subcommand(1);
  auto rq = std::make_shared<sim::InitRequest>();
  auto quiet = std::make_shared<bool>(false);
  CLI::App* init = scenario->add_subcommand(
      "init",
      "Write a runnable, commented scenario for a SUMO network (e.g. imported from OpenStreetMap\n"
      "with netconvert) and two of its edges: the route from SUMO's own router, the rightmost lane\n"
      "that allows passenger cars on every edge (lane changes only where needed), sections at every\n"
      "junction where the route turns, meets a signal or yields, and a warm-up measured on the\n"
      "demand. The paper's link (60 ms up, GEV 200 ms down) and speed 30 km/h unless given.");
  auto* cfg = init->add_option("--sumocfg", rq->sumocfg,
                               "a SUMO configuration: its net, route and additional files are all loaded");
  auto* net = init->add_option("--net", rq->net_file, "a SUMO network (.net.xml)");
  cfg->excludes(net);
  init->add_option("--demand", rq->demand_files, "route/trip/flow files (background traffic), repeatable");
  init->add_option("--additional", rq->additional_files,
                   "additional files (vehicle types, signal programs, detectors, stops), repeatable");
  init->add_option("--from", rq->from, "the edge the ego starts on")->required();
  init->add_option("--to", rq->to, "the edge the ego drives to")->required();
  init->add_option("--via", rq->via, "edges the route must pass, in order, repeatable");
  init->add_option("--speed-kmh", rq->speed_kmh, "the operator's speed (default 30)");
  init->add_option("--vehicle", rq->vehicle_file,
                   "the ego's vehicle parameters (default: the shipped small car)");
  init->add_option("--out", rq->out_file, "the scenario file to write")->required();
  init->add_option("--random-trips", rq->random_trips_period_s,
                   "generate background demand: SUMO's randomTrips.py with this period [s] between\n"
                   "departures (e.g. 1.5), routed by duarouter; written next to --out");
  init->add_option("--random-seed", rq->random_trips_seed, "randomTrips.py --seed (default 42)");
  init->add_option("--random-end-s", rq->random_trips_end_s,
                   "last departure of the random trips [s] (default 3600)");
  init->add_flag("--quiet,-q", *quiet, "no progress lines");
  init->callback([rq, quiet] {
    if (rq->sumocfg.empty() && rq->net_file.empty())
      throw InputError("scenario init", "--net", "give --net NET or --sumocfg CFG");
    RunInit(*rq, *quiet);
  });
}

}  // namespace teleopsim::cli

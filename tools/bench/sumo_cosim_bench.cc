// SUMO co-simulation speed: SUMO steps per second with the ego moved every step
// (SumoBridge::MoveEgo + Step + reading the background vehicles), on the shipped networks.
// Results go into docs/networks.md ("Co-simulation speed").
//
// The ego follows its lane centre line at 20 km/h (one MoveEgo per 20 ms step). Before timing,
// SUMO runs `warmup_s` with the ego held at its start pose so the background traffic is in its
// steady state (the urban demand needs ~3 min to fill the grid).
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "src/sumo/bridge.h"

namespace {

using teleopsim::sumo::EgoStatus;
using teleopsim::sumo::PlanarPose;
using teleopsim::sumo::RouteCentreLine;
using teleopsim::sumo::SumoBridge;

PlanarPose OnLine(const RouteCentreLine& l, double s) { return teleopsim::sumo::PoseAt(l, s); }

// perception: 0 off, 1 the default view (80 m around the ego), 2 every vehicle in the net
// (range 100 km): the per-step cost of the street in the frames, and of not filtering it.
void RunCosim(benchmark::State& state, const std::string& net, const std::string& rou,
              const std::vector<std::string>& route, double warmup_s, int perception = 1) {
  const std::string dir = std::string(TELEOPSIM_SOURCE_DIR) + "/sumo_net/";
  SumoBridge::Config c;
  c.net_file = dir + net;
  c.demand_files = {dir + rou};
  c.route_edges = route;
  c.extra_options = {"--no-warnings", "true"};
  c.perception.enabled = perception > 0;
  if (perception == 2) c.perception.range_m = 1e5;
  const RouteCentreLine line = teleopsim::sumo::LoadRouteCentreLine(c.net_file, route, 0, c.net_file);
  const double s0 = 5.0, v = 20.0 / 3.6;
  SumoBridge bridge(c);
  bridge.Start(OnLine(line, s0));
  const PlanarPose start = OnLine(line, s0);
  for (int k = 0; k < static_cast<int>(warmup_s / c.step_s); ++k) {
    bridge.MoveEgo(start);
    bridge.Step();
  }
  const double perception0 = bridge.PerceptionSeconds();
  double s = s0;
  std::size_t vehicles = 0, users = 0;
  for (auto _ : state) {
    s = std::min(s + v * c.step_s, line.Length() - 20.0);  // hold before the end of the route
    if (bridge.MoveEgo(OnLine(line, s)) != EgoStatus::kOk || bridge.Step() != EgoStatus::kOk) {
      state.SkipWithError(bridge.LastError().c_str());
      break;
    }
    vehicles += bridge.Vehicles().size();
    users += bridge.Street().users.size();
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["vehicles"] =
      static_cast<double>(vehicles) / static_cast<double>(std::max<int64_t>(1, state.iterations()));
  state.counters["perception_us_per_step"] = 1e6 * (bridge.PerceptionSeconds() - perception0) /
                                             static_cast<double>(std::max<int64_t>(1, state.iterations()));
  state.counters["users_in_view"] =
      static_cast<double>(users) / static_cast<double>(std::max<int64_t>(1, state.iterations()));
}

void BM_PaperTrackCosim(benchmark::State& state) {
  RunCosim(state, "paper_track/paper_track.net.xml", "paper_track/paper_track.rou.xml",
           {"t_start", "t_AB", "t_C", "t_DE", "t_F"}, 60.0);
}
void BM_UrbanCosim(benchmark::State& state) {
  RunCosim(state, "urban/urban.net.xml", "urban/urban.rou.xml",
           {"left1A1", "A1B1", "B1C1", "C1C0", "C0B0", "B0B1", "B1B2", "B2C2", "C2D2", "D2E2", "E2right2"},
           300.0, static_cast<int>(state.range(0)));
}
// 5000 steps = 100 s of simulated time, 556 m of ego travel at 20 km/h.
BENCHMARK(BM_PaperTrackCosim)->Iterations(5000)->Unit(benchmark::kMicrosecond);
// Arg: perception off (0), the 80 m view (1), every vehicle (2), side by side in one run.
BENCHMARK(BM_UrbanCosim)->Arg(0)->Arg(1)->Arg(2)->Iterations(5000)->Unit(benchmark::kMicrosecond);

}  // namespace

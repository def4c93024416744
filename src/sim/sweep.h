#pragma once
// Sweep aggregation: the statistics over seeds of a `teleopsim sweep` (docs/results.md
// "Sweeps"). The runs themselves are separate `teleopsim run` processes (src/cli/cmd_sweep.cc);
// this reads what they wrote and summarises it.
//
// Inputs:  OUT/[label/]seed_N/summary.json for every grid point and seed (SweepRunDir), read
//          with LoadSummary (sim/results.h, the reader LoadRunResult shares). A seed without a
//          readable summary.json (not run yet, failed, malformed) is left out of the statistics.
// Outputs: per grid point and mode: completed runs; per section and overall the mean, sample
//          standard deviation and 95 % confidence interval of the mean (sim/sweep_stats.h) of
//          the RMS lateral deviation over the seeds in which the mode drove some of the section
//          (covered_m > 0); where both smith and srpt ran, per section the number of seeds in
//          which both completed it and the number in which srpt's RMS was lower.
//          As JSON (sweep.json), Markdown (sweep.md) and the bar chart data of the first grid
//          point (rms_by_section.png).
// Order:   modes and sections in the order they first appear over the seeds.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/render/bars.h"
#include "src/sim/scenario.h"

namespace teleopsim::sim {

// One point of the parameter grid (sim/sweep_grid.h MakeGrid). An empty label is the sweep
// without a grid.
struct SweepPoint {
  std::string label;                       // "speed_kmh=12": the subdirectory of its runs
  std::vector<ScenarioOverride> settings;  // the grid's KEY = VALUE at this point, one per --vary
};

// OUT/seed_N, or OUT/label/seed_N on a grid.
std::filesystem::path SweepRunDir(const std::filesystem::path& out, const std::string& label, long long seed);

struct SweepAggregate {
  nlohmann::ordered_json json;  // {"seeds", "groups": [{"vary"?, "runs", "modes", "srpt_beats_smith"?}]}
  std::string markdown;         // one table per grid point
  std::vector<std::string> bar_modes;  // the first grid point's modes
  std::vector<render::BarGroup> bars;  // its sections: mean RMS, error bar = CI half-width (n > 1)
};

SweepAggregate AggregateSweep(const std::vector<SweepPoint>& grid, const std::vector<long long>& seeds,
                              const std::filesystem::path& out);

// Writes OUT/sweep.json (the aggregate's JSON with "scenario" added), OUT/sweep.md and, when
// there are sections, OUT/rms_by_section.png.
void WriteSweepResults(const SweepAggregate& aggregate, const std::string& scenario,
                       const std::filesystem::path& out);

}  // namespace teleopsim::sim

#pragma once
// The parameter grid of `teleopsim sweep` (docs/results.md "Sweeps"): what --vary means, the
// run of every grid point and seed as a task (the argv of a `teleopsim run` and its
// directory, for whichever engine starts them), and the grid's statistics as OUT/grid.csv,
// OUT/grid_paired.csv and the map_*.png heatmaps.
//
// --vary KEY=VALUES, once or twice (a 1-D or 2-D grid). KEY is a `run --set` path
// (sim/scenario_override.h); VALUES a list `a,b,c` (any scalars, kept as typed) or a range
// `start:stop:step` (numbers; stop included when within 1e-9 of it, relative to step).
// A point's label, its runs' subdirectory, is "KEY=VALUE" joined by ',' in --vary order,
// with every character outside [A-Za-z0-9._+=,[]-] replaced by '_' ("speed_kmh=20",
// "speed_kmh=20,network.downlink.mu_ms=150").
// Its runs get `--set KEY=VALUE`; `speed_kmh` instead gets `--speed-kmh VALUE`, as before the
// general --vary: it sets the speed of every mode, a mode_speed_kmh entry too.
#include <filesystem>
#include <string>
#include <vector>

#include "src/sim/scenario.h"
#include "src/sim/sweep.h"
#include "src/sim/sweep_stats.h"

namespace teleopsim::sim {

struct VaryAxis {
  std::string key;
  std::vector<std::string> values;  // as passed to --set
};

// At most this many values on one axis.
inline constexpr int kMaxVaryValues = 10000;

// "a,b,c" or "start:stop:step"; InputError("", "--vary", ...) for an empty item, a range
// that is not three finite numbers, step <= 0, stop < start or more than kMaxVaryValues.
std::vector<std::string> ParseVaryValues(const std::string& text);
// "KEY=VALUES"; speed_kmh values must be numbers in (0, 150] (as `run --speed-kmh`).
VaryAxis ParseVaryAxis(const std::string& spec);
// A range value as text: %.12g (so 0.1:0.3:0.1 gives 0.1, 0.2, 0.3, not 0.30000000000000004).
std::string FormatVaryNumber(double v);
// The label of one point (see above).
std::string GridLabel(const std::vector<ScenarioOverride>& settings);

// Every point: axes[0] outermost. No axes: the one point without a label. Two axes with the
// same key, or two points whose labels coincide after the replacement, are InputErrors.
std::vector<SweepPoint> MakeGrid(const std::vector<VaryAxis>& axes);

// One `teleopsim run` of a sweep. It writes into out_dir (DIR.tmp), renamed to dir when it
// exits 0; dir/summary.json marks it done (a re-run sweep skips it).
struct SweepTask {
  std::vector<std::string> argv;  // argv[0] = the teleopsim binary
  std::filesystem::path dir, out_dir;
  std::string label;  // "speed_kmh=20 seed 3", for progress lines
};

struct SweepTaskRequest {
  std::string program;  // the teleopsim binary
  std::string scenario, modes;
  std::vector<long long> seeds;
  std::vector<ScenarioOverride> sets;  // sweep --set: given to every run, before the grid's
  std::filesystem::path out;
};
// Point by point, seed by seed.
std::vector<SweepTask> MakeSweepTasks(const SweepTaskRequest& request, const std::vector<SweepPoint>& grid);
bool SweepTaskDone(const SweepTask& task);

// The overrides a point's runs load the scenario with (request sets, then the point's, less
// speed_kmh), and throws the loader's InputError if that scenario does not load: the sweep's
// check of every point before it starts anything.
void CheckGridPoint(const std::string& scenario, const std::vector<ScenarioOverride>& sets,
                    const SweepPoint& point);

// --- the grid's statistics -------------------------------------------------------------
struct GridModeStats {
  std::string mode;
  int runs = 0, completed = 0;
  SampleStats overall;                // overall RMS lateral deviation [m] over the runs
  std::vector<SampleStats> sections;  // per GridTable::section_ids, over the seeds covering it
  // Safety, summed over the runs (min_ttc_s: the least over the runs, NaN if none had a TTC).
  int collisions = 0, runs_with_collisions = 0, red_light_violations = 0, hard_brakes = 0,
      aeb_activations = 0;
  double min_ttc_s = 0;
};

// srpt - smith, seed by seed, over the seeds in which both modes completed the run.
struct PairedDifference {
  SampleStats overall;
  bool ci_excludes_zero = false;
};

// True when n >= 2 and the 95 % CI of the mean lies wholly above or below 0.
bool CiExcludesZero(const SampleStats& s);

struct GridCell {
  SweepPoint point;
  std::vector<GridModeStats> modes;  // per GridTable::modes (runs = 0 where it did not run)
  bool has_pairs = false;            // both smith and srpt ran at this point
  PairedDifference srpt_minus_smith;
};

struct GridTable {
  std::vector<VaryAxis> axes;
  std::vector<std::string> modes, section_ids;  // in the order first seen
  std::vector<GridCell> cells;                  // in MakeGrid order
};

// Reads OUT/<label>/seed_N/summary.json (LoadSummary; unreadable seeds are left out).
GridTable AggregateGrid(const std::vector<VaryAxis>& axes, const std::vector<SweepPoint>& grid,
                        const std::vector<long long>& seeds, const std::filesystem::path& out);
// grid.csv: a header, then one row per point and mode (docs/results.md lists the columns).
std::string GridCsv(const GridTable& table);
// grid_paired.csv: one row per point where smith and srpt ran.
std::string GridPairedCsv(const GridTable& table);
// grid.csv, grid_paired.csv (with both modes), map_rms_<mode>.png, map_completed_<mode>.png,
// map_rms_srpt_minus_smith.png (with both modes).
void WriteGridResults(const GridTable& table, const std::filesystem::path& out);

}  // namespace teleopsim::sim

#pragma once
// Result writers: the files under --out, whose names and keys are a contract
// (docs/results.md):
//   DIR/reference.csv, DIR/<mode>/trajectory.csv, DIR/<mode>/metrics.json,
//   DIR/summary.json, DIR/summary.md, and the images (overlay_all.png,
//   overlay_<section>.png, signals.png, rms_by_section.png).
// JSON numbers are rounded to fixed decimals so that the same scenario and seed give
// byte-identical files (wall-time fields excepted).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "src/sim/simulation.h"

namespace teleopsim::sim {

nlohmann::ordered_json ModeMetricsJson(const World& world, const RunResult& r);
nlohmann::ordered_json SummaryJson(const World& world, const std::vector<RunResult>& runs);
std::string SummaryMarkdown(const World& world, const std::vector<RunResult>& runs);

void WriteReferenceCsv(const World& world, const std::string& path);
void WriteTrajectoryCsv(const World& world, const RunResult& r, const std::string& path);

// Writes every file above into dir (creating it and DIR/<mode>/).
void WriteResults(const World& world, const std::vector<RunResult>& runs, const std::string& dir);
// Renders the images for the runs; returns the wall time spent [s].
double RenderResults(const World& world, const std::vector<RunResult>& runs, const std::string& dir);
// DIR/<mode>/chase.mp4 for every run with view samples (run --video; render/chase_video.h);
// returns the wall time spent [s].
double WriteChaseVideos(const World& world, const std::vector<RunResult>& runs, const std::string& dir);

// The result readers. One parser, ParseModeMetrics, reads a mode's metrics object back,
// wherever it is stored: DIR/<mode>/metrics.json (LoadRunResult) or under "modes" in
// DIR/summary.json (LoadSummary, used by the sweep aggregation, sim/sweep.h).
//
// Parses a mode's metrics object as ModeMetricsJson writes it: outcome, completion, times,
// collisions, overall and per-section metrics, events (not the trajectory, the NMPC
// statistics, the link counters or the time breakdown). Sections carry the id, name, kind and
// range stored with them. nullopt when a metric field is missing or of the wrong type.
std::optional<RunResult> ParseModeMetrics(const nlohmann::ordered_json& j, Mode mode);
// Reads DIR/summary.json back: every mode in the order of the file. nullopt when the file is
// missing or not JSON, or when a mode is unknown or malformed.
std::optional<std::vector<RunResult>> LoadSummary(const std::string& dir);
// Reads back a mode written earlier into dir (DIR/<mode>/metrics.json and trajectory.csv),
// so that a later `run --mode X --out DIR` shows every mode present in DIR. Returns nullopt
// when the files are missing or belong to another scenario layout (different sections).
std::optional<RunResult> LoadRunResult(const World& world, const std::string& dir, Mode mode);

// Rounds to `decimals` places (for deterministic JSON text).
double Round(double v, int decimals);

}  // namespace teleopsim::sim

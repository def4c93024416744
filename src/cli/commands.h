#pragma once
// Each subcommand registers itself on the CLI11 app. A callback reports bad user input by
// throwing teleopsim::InputError; main() prints it on one line and exits 2. Each Add*
// function lives in its own cmd_*.cc so the subcommands can grow independently.
#include <CLI/CLI.hpp>

namespace teleopsim::cli {

void AddRunCommand(CLI::App& app);       // cmd_run.cc: closed-loop runs, results in --out
void AddManeuverCommand(CLI::App& app);  // cmd_maneuver.cc: open-loop plant validation
void AddDelayCommand(CLI::App& app);     // cmd_delay.cc: delay model statistics, GEV fit
void AddSweepCommand(CLI::App& app);     // cmd_sweep.cc: seeds x parameter grid
void AddBenchCommand(CLI::App& app);     // cmd_bench.cc: JSON benchmarks (nmpc, run)
void AddScenarioCommand(CLI::App& app);  // cmd_scenario.cc: scenario init from any SUMO net
void AddMapCommand(CLI::App& app);
void AddDriveCommand(CLI::App& app);  // cmd_drive.cc: a person at the station, in real time       //
                                      // cmd_map.cc: the stability map over speed and delay
// cmd_bench_run.cc: `bench run`, whole-run speed per mode; called by AddBenchCommand.
void AddBenchRunSubcommand(CLI::App* bench);

}  // namespace teleopsim::cli

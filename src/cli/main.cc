// teleopsim: the command-line entry point. Subcommands register in commands.h.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "common/errors.h"
#include "src/cli/commands.h"
#include "teleopsim/build_info.h"  // generated at configure time (cmake/build_info.h.in)

int main(int argc, char** argv) {
  CLI::App app{
      "teleopsim: remote driving under 4G network delay, embedded in SUMO traffic.\n"
      "Compares nodelay, delayed, smith (Smith predictor) and srpt (successive\n"
      "reference-pose tracking with an on-vehicle NMPC) on SUMO scenarios."};
  app.require_subcommand(1);
  // The version and the build configuration, including the NMPC's KKT path.
  app.set_version_flag("--version", "teleopsim " TELEOPSIM_VERSION "\n" TELEOPSIM_BUILD_LINE
                                    "\n" TELEOPSIM_KKT_LINE "\n" TELEOPSIM_PROBE_LINE);
  teleopsim::cli::AddRunCommand(app);
  teleopsim::cli::AddManeuverCommand(app);
  teleopsim::cli::AddDelayCommand(app);
  teleopsim::cli::AddSweepCommand(app);
  teleopsim::cli::AddBenchCommand(app);
  teleopsim::cli::AddScenarioCommand(app);
  teleopsim::cli::AddMapCommand(app);
  teleopsim::cli::AddDriveCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0: CLI11 prints them.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    // A bad argument: one line like every other input error (CLI11's own exit() would print
    // two lines without the "teleopsim: error:" prefix).
    std::string what = e.what();
    for (char& c : what)
      if (c == '\n') c = ' ';
    std::fprintf(stderr, "teleopsim: error: %s (see --help)\n", what.c_str());
    return 2;
  } catch (const teleopsim::InputError& e) {
    std::fprintf(stderr, "teleopsim: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "teleopsim: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

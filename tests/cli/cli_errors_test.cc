// Bad input gets a clear error (issue 7): every class of bad user input, run through the
// built `teleopsim` binary, must end with exit code 2 and exactly one stderr line
//   teleopsim: error: FILE: FIELD: what is wrong
// naming the file and the field (or line/column), never a stack trace, an abort or a hang.
//
// Each case writes a small variant of the shipped paper-track scenario (or of its vehicle
// parameter file, or a delay trace) to a fresh temporary directory and runs
//   timeout 60 teleopsim run --scenario FILE --mode nodelay --no-images -q --out DIR
// All of these errors happen while loading (LoadScenario, LoadVehicleParams, the SUMO
// network check, the route check in BuildWorld), before any simulated time passes, so every
// case takes well under a second. The timeout turns a missed validation (a run that starts)
// or a hang into a failure instead of a stuck suite.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/cli/cli_support.h"

namespace {

namespace fs = std::filesystem;

const std::string kSource = TELEOPSIM_SOURCE_DIR;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

// Replaces the one occurrence of `from` in `text`; fails the test if it is not there (so a
// change to the shipped scenario cannot turn a case into a silent no-op).
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "pattern not found: " << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

struct CliResult {
  int exit_code = -1;
  std::string err;  // stderr
};

CliResult RunCli(const std::string& args) {
  // stderr into the pipe, stdout discarded.
  const teleopsim::cli_test::CliRun r = teleopsim::cli_test::RunTeleopsim(args, "2>&1 >/dev/null");
  return CliResult{r.exit_code, r.text};
}

class CliErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = (fs::temp_directory_path() / ("teleopsim_cli_" + std::to_string(::getpid()) + "_" + info->name()))
               .string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // The shipped scenario with its relative paths made absolute, so the variant can live
    // in the temporary directory.
    base_ = ReadFile(kSource + "/scenarios/paper_track.yaml");
    base_ = Replace(base_, "../sumo_net/paper_track/paper_track.net.xml",
                    kSource + "/sumo_net/paper_track/paper_track.net.xml");
    base_ = Replace(base_, "../sumo_net/paper_track/paper_track.rou.xml",
                    kSource + "/sumo_net/paper_track/paper_track.rou.xml");
    base_ = Replace(base_, "../vehicle/params/small_fwd_car.yaml",
                    kSource + "/vehicle/params/small_fwd_car.yaml");
    params_ = ReadFile(kSource + "/vehicle/params/small_fwd_car.yaml");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Path(const std::string& name) const { return dir_ + "/" + name; }

  // Writes the scenario text and runs it.
  CliResult RunScenario(const std::string& text, const std::string& extra = "") {
    WriteFile(Path("s.yaml"), text);
    return RunCli("run --scenario " + Path("s.yaml") + " --mode nodelay --no-images -q --out " + Path("out") +
                  " " + extra);
  }

  // Exit code 2, exactly one line "teleopsim: error: ..." containing every `needle`.
  static void ExpectOneLineError(const CliResult& r, std::initializer_list<std::string> needles) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.rfind("teleopsim: error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "not one line:\n" << r.err;
    EXPECT_EQ(r.err.back(), '\n');
    for (const auto& n : needles)
      EXPECT_NE(r.err.find(n), std::string::npos) << "missing '" << n << "' in: " << r.err;
  }

  std::string dir_, base_, params_;
};

// --- scenario YAML -------------------------------------------------------------------------

TEST_F(CliErrors, YamlSyntaxErrorNamesLineAndColumn) {
  // An unclosed flow sequence; yaml-cpp reports where it gave up.
  const auto r = RunScenario(Replace(base_, "seed: 1", "seed: [1"));
  ExpectOneLineError(r, {Path("s.yaml"), "line ", ", column ", "YAML syntax error"});
}

TEST_F(CliErrors, UnknownKey) {
  const auto r = RunScenario(Replace(base_, "seed: 1", "seed: 1\nsped_kmh: 20"));
  ExpectOneLineError(r, {Path("s.yaml"), "sped_kmh", "unknown field"});
}

TEST_F(CliErrors, UnknownNestedKey) {
  const auto r = RunScenario(Replace(base_, "srpt: {horizon_s: 1.0, pose_timeout_s: 1.0}",
                                     "srpt: {horizon_s: 1.0, pose_timeout: 1.0}"));
  ExpectOneLineError(r, {"srpt.pose_timeout", "unknown field"});
}

TEST_F(CliErrors, DuplicateKey) {
  // yaml-cpp keeps both; a lookup would silently use one of them.
  const auto r = RunScenario(Replace(base_, "seed: 1", "seed: 1\nseed: 2"));
  ExpectOneLineError(r, {Path("s.yaml"), "seed", "given more than once"});
}

TEST_F(CliErrors, NonScalarKey) {
  // Used to escape as a yaml-cpp "bad conversion" error with exit code 1 and no field.
  const auto r = RunScenario(Replace(base_, "seed: 1", "seed: 1\n[a, b]: 2"));
  ExpectOneLineError(r, {Path("s.yaml"), "keys must be plain names"});
}

TEST_F(CliErrors, MissingField) {
  const auto r = RunScenario(Replace(base_, "name: paper_track\n", ""));
  ExpectOneLineError(r, {Path("s.yaml"), "name", "missing required field"});
}

TEST_F(CliErrors, MissingSectionField) {
  const auto r = RunScenario(Replace(base_, "start_m: 75.00, ", ""));
  ExpectOneLineError(r, {"sections[0].start_m", "missing required field"});
}

TEST_F(CliErrors, WrongType) {
  const auto r = RunScenario(Replace(base_, "speed_kmh: 20.0 ", "speed_kmh: fast "));
  ExpectOneLineError(r, {"speed_kmh", "expected a number", "fast"});
}

TEST_F(CliErrors, WrongTypeMappingExpected) {
  const auto r = RunScenario(Replace(base_, "road: {mu: 1.0}", "road: 1.0"));
  ExpectOneLineError(r, {"road", "expected a mapping"});
}

TEST_F(CliErrors, NegativeSpeed) {
  const auto r = RunScenario(Replace(base_, "speed_kmh: 20.0 ", "speed_kmh: -5 "));
  ExpectOneLineError(r, {"speed_kmh", "must be in (0, 150]", "-5"});
}

TEST_F(CliErrors, MuAboveRange) {
  const auto r = RunScenario(Replace(base_, "road: {mu: 1.0}", "road: {mu: 1.6}"));
  ExpectOneLineError(r, {"road.mu", "must be in (0, 1.5]", "1.6"});
}

TEST_F(CliErrors, MuZeroIsOutsideTheOpenInterval) {
  const auto r = RunScenario(Replace(base_, "{mu: 0.3, start_m: 387.54", "{mu: 0, start_m: 387.54"));
  ExpectOneLineError(r, {"friction[0].mu", "must be in (0, 1.5]"});
}

TEST_F(CliErrors, SectionsOutOfOrder) {
  // B starts inside A.
  const auto r = RunScenario(Replace(base_, "start_m: 154.27", "start_m: 100.0"));
  ExpectOneLineError(r, {"sections[1].start_m", "in order"});
}

TEST_F(CliErrors, SectionBeyondTheRoute) {
  // F ends past the route's end (728.9 m); only the network knows the length (BuildWorld).
  const auto r = RunScenario(Replace(base_, "end_m: 686.92", "end_m: 900.0"));
  ExpectOneLineError(r, {Path("s.yaml"), "sections[5].end_m", "beyond the end of the route"});
}

TEST_F(CliErrors, RouteEdgesNotConnected) {
  const auto r = RunScenario(
      Replace(base_, "edges: [t_start, t_AB, t_C, t_DE, t_F]", "edges: [t_start, t_C, t_DE, t_F]"));
  ExpectOneLineError(r, {Path("s.yaml"), "route.edges[1]", "'t_C' does not follow edge 't_start'"});
}

TEST_F(CliErrors, RouteEdgeNotInTheNetwork) {
  const auto r = RunScenario(Replace(base_, "edges: [t_start, t_AB,", "edges: [t_start, t_XY,"));
  ExpectOneLineError(r, {"route.edges[1]", "'t_XY' is not in the network"});
}

TEST_F(CliErrors, LaneIndexDoesNotExist) {
  const auto r = RunScenario(Replace(base_, "lane: 0 ", "lane: 5 "));
  ExpectOneLineError(r, {Path("s.yaml"), "route.lane", "lane index 5 does not exist"});
}

TEST_F(CliErrors, NegativeLaneIndex) {
  const auto r = RunScenario(Replace(base_, "lane: 0 ", "lane: -1 "));
  ExpectOneLineError(r, {"ego.route.lane", "must be >= 0"});
}

// --- SUMO network and demand files -----------------------------------------------------------

TEST_F(CliErrors, MissingNetworkFile) {
  const auto r = RunScenario(
      Replace(base_, kSource + "/sumo_net/paper_track/paper_track.net.xml", Path("nope.net.xml")));
  ExpectOneLineError(r, {"sumo.net", "file not found", Path("nope.net.xml")});
}

TEST_F(CliErrors, TextFileRenamedNetXml) {
  WriteFile(Path("fake.net.xml"), "this is a text file, not a SUMO network\n");
  const auto r = RunScenario(
      Replace(base_, kSource + "/sumo_net/paper_track/paper_track.net.xml", Path("fake.net.xml")));
  ExpectOneLineError(r, {Path("fake.net.xml"), "not a SUMO network"});
}

TEST_F(CliErrors, EmptyNetworkFile) {
  WriteFile(Path("empty.net.xml"), "");
  const auto r = RunScenario(
      Replace(base_, kSource + "/sumo_net/paper_track/paper_track.net.xml", Path("empty.net.xml")));
  ExpectOneLineError(r, {Path("empty.net.xml"), "not a SUMO network"});
}

TEST_F(CliErrors, TruncatedNetworkFile) {
  // A real <net> cut in the middle: passes the root-element check, SUMO's parser fails.
  WriteFile(Path("cut.net.xml"),
            ReadFile(kSource + "/sumo_net/paper_track/paper_track.net.xml").substr(0, 6000));
  const auto r =
      RunScenario(Replace(base_, kSource + "/sumo_net/paper_track/paper_track.net.xml", Path("cut.net.xml")));
  ExpectOneLineError(r, {Path("cut.net.xml"), "SUMO could not load"});
}

TEST_F(CliErrors, BadSumoOption) {
  // SUMO prints option errors on stderr itself; they must end up in the one line.
  const auto r =
      RunScenario(Replace(base_, "options: [\"--no-warnings\"]", "options: [\"--no-such-option\"]"));
  ExpectOneLineError(r, {"SUMO could not load", "no-such-option"});
}

TEST_F(CliErrors, DemandFileIsANetwork) {
  const auto r = RunScenario(Replace(base_, kSource + "/sumo_net/paper_track/paper_track.rou.xml",
                                     kSource + "/sumo_net/paper_track/paper_track.net.xml"));
  ExpectOneLineError(r, {"paper_track.net.xml", "not a SUMO route/demand file"});
}

// --- real SUMO scenarios: environment variables, .sumocfg, demand checks ---------------------

// SUMO's shipped scenarios ($SUMO_HOME/tools/game); the child inherits SUMO_HOME.
std::string Game() {
  ::setenv("SUMO_HOME", TELEOPSIM_SUMO_HOME, /*overwrite=*/0);
  return std::string(std::getenv("SUMO_HOME")) + "/tools/game/";
}

TEST_F(CliErrors, UnsetEnvironmentVariableInAPath) {
  ::unsetenv("TELEOPSIM_CLI_UNSET");
  const auto r = RunScenario(Replace(base_, kSource + "/sumo_net/paper_track/paper_track.net.xml",
                                     "$TELEOPSIM_CLI_UNSET/x.net.xml"));
  ExpectOneLineError(r, {Path("s.yaml"), "sumo.net", "environment variable TELEOPSIM_CLI_UNSET is not set"});
}

TEST_F(CliErrors, SumocfgNamesAMissingRouteFile) {
  // SUMO's bs3d.sumocfg beside its network and additional file, without bs3d/bs3d.rou.xml.
  const std::string game = Game();
  fs::copy_file(game + "bs3d.sumocfg", Path("bs3d.sumocfg"));
  fs::create_directories(Path("bs3d"));
  fs::create_symlink(game + "bs3d/bs.net.xml", Path("bs3d/bs.net.xml"));
  fs::create_symlink(game + "input_additional.add.xml", Path("input_additional.add.xml"));
  std::string text = Replace(base_, "net: " + kSource + "/sumo_net/paper_track/paper_track.net.xml",
                             "config: " + Path("bs3d.sumocfg"));
  text = Replace(text, "demand: [" + kSource + "/sumo_net/paper_track/paper_track.rou.xml]", "");
  const auto r = RunScenario(text);
  ExpectOneLineError(
      r, {Path("bs3d.sumocfg"), "input.route-files", "file not found: " + Path("bs3d/bs3d.rou.xml")});
}

TEST_F(CliErrors, SumocfgAndNetTogether) {
  const auto r = RunScenario(Replace(base_, "sumo:\n", "sumo:\n  config: " + Game() + "A10KW.sumocfg\n"));
  ExpectOneLineError(r, {Path("s.yaml"), "sumo.net", "give either sumo.net or sumo.config"});
}

TEST_F(CliErrors, DemandWithAnUndefinedVehicleType) {
  WriteFile(Path("d.rou.xml"),
            "<routes>\n  <vehicle id=\"v0\" type=\"van\" depart=\"0\">\n    <route edges=\"t_start t_AB\"/>\n"
            "  </vehicle>\n</routes>\n");
  const auto r =
      RunScenario(Replace(base_, kSource + "/sumo_net/paper_track/paper_track.rou.xml", Path("d.rou.xml")));
  ExpectOneLineError(r, {Path("d.rou.xml"), "line 2", "vehicle 'v0' has type 'van'", "no <vType>"});
}

TEST_F(CliErrors, DemandOfAnotherNetwork) {
  // A10KW's passenger routes on the paper track: none of their 71 edges is in it.
  const std::string demand = Game() + "A10KW/osm.passenger.rou.xml";
  const auto r = RunScenario(Replace(base_, kSource + "/sumo_net/paper_track/paper_track.rou.xml", demand));
  ExpectOneLineError(
      r, {demand, "line 36", "vehicle 'veh0': edge '290296351' is not in the network", "71 of the 71 edges"});
}

TEST_F(CliErrors, SumoLogOptionsAreTeleopsims) {
  const auto r =
      RunScenario(Replace(base_, "options: [\"--no-warnings\"]", "options: [\"--log\", \"x.log\"]"));
  ExpectOneLineError(r,
                     {Path("s.yaml"), "sumo.options[0]", "teleopsim sets SUMO's log files itself (--log)"});
}

// --- vehicle parameter file ------------------------------------------------------------------

TEST_F(CliErrors, VehicleNegativeMass) {
  WriteFile(Path("car.yaml"), Replace(params_, "mass_kg: 1180.0", "mass_kg: -1180.0"));
  const auto r =
      RunScenario(Replace(base_, kSource + "/vehicle/params/small_fwd_car.yaml", Path("car.yaml")));
  ExpectOneLineError(r, {Path("car.yaml"), "mass_kg"});
}

TEST_F(CliErrors, VehicleDuplicateField) {
  WriteFile(Path("car.yaml"), Replace(params_, "mass_kg: 1180.0", "mass_kg: 1180.0\nmass_kg: 11800.0"));
  const auto r =
      RunScenario(Replace(base_, kSource + "/vehicle/params/small_fwd_car.yaml", Path("car.yaml")));
  ExpectOneLineError(r, {Path("car.yaml"), "mass_kg", "given more than once"});
}

TEST_F(CliErrors, VehicleMissingField) {
  WriteFile(Path("car.yaml"), Replace(params_, "yaw_inertia_kgm2: 2066.0", ""));
  const auto r =
      RunScenario(Replace(base_, kSource + "/vehicle/params/small_fwd_car.yaml", Path("car.yaml")));
  ExpectOneLineError(r, {Path("car.yaml"), "yaw_inertia_kgm2", "missing"});
}

TEST_F(CliErrors, VehicleFileMissing) {
  const auto r =
      RunScenario(Replace(base_, kSource + "/vehicle/params/small_fwd_car.yaml", Path("nope.yaml")));
  ExpectOneLineError(r, {"ego.vehicle", "file not found"});
}

// --- delay traces ----------------------------------------------------------------------------

class CliTraceErrors : public CliErrors {
 protected:
  CliResult RunTrace(const std::string& csv) {
    WriteFile(Path("trace.csv"), csv);
    return RunScenario(Replace(base_, "uplink: {model: constant, ms: 60}",
                               "uplink: {model: trace, file: " + Path("trace.csv") + "}"));
  }
};

TEST_F(CliTraceErrors, NonNumericCell) {
  const auto r = RunTrace("send_time_s,delay_ms\n0.0,60\n0.1,sixty\n");
  ExpectOneLineError(r, {Path("trace.csv"), "line 3, column 2", "not a number"});
}

TEST_F(CliTraceErrors, NegativeDelay) {
  const auto r = RunTrace("send_time_s,delay_ms\n0.0,60\n0.1,-5\n");
  ExpectOneLineError(r, {Path("trace.csv"), "line 3, column 2", "must be >= 0"});
}

TEST_F(CliTraceErrors, UnsortedTime) {
  const auto r = RunTrace("send_time_s,delay_ms\n0.0,60\n0.2,61\n0.1,62\n");
  ExpectOneLineError(r, {Path("trace.csv"), "line 4, column 1", "sorted"});
}

TEST_F(CliTraceErrors, EmptyTrace) {
  const auto r = RunTrace("send_time_s,delay_ms\n");
  ExpectOneLineError(r, {Path("trace.csv"), "no data rows"});
}

TEST_F(CliTraceErrors, DelayImportWritesLostRecordsAndNamesTheLine) {
  // A measured send/receive log (ms, unsynchronised clocks, one lost packet) -> trace CSV;
  // read as seconds (the default unit) the same log's delays are 3000 s: one line, exit 2.
  std::string log = "tx_ms rx_ms\n";
  for (int k = 0; k < 5; ++k)
    log += std::to_string(1000 + 20 * k) + " " +
           (k == 2 ? std::string("-") : std::to_string(4000 + 20 * k + k)) + "\n";
  WriteFile(Path("log.txt"), log);
  const auto conv =
      RunCli("delay import " + Path("log.txt") + " --unit ms --min-delay-ms 60 --out " + Path("trace.csv"));
  EXPECT_EQ(conv.exit_code, 0) << conv.err;
  const std::string trace = ReadFile(Path("trace.csv"));
  EXPECT_NE(trace.find("0.040000,lost\n"), std::string::npos) << trace;
  EXPECT_NE(trace.find("0.080000,64.000\n"), std::string::npos) << trace;  // 3060 - 3000 + 4 ms
  const auto bad = RunCli("delay import " + Path("log.txt") + " --out " + Path("trace.csv"));
  ExpectOneLineError(bad, {Path("log.txt"), "line 2", "delay above 60000 ms"});  // seconds assumed
}

// --- command-line arguments ------------------------------------------------------------------

TEST_F(CliErrors, UnknownMode) {
  WriteFile(Path("s.yaml"), base_);
  const auto r =
      RunCli("run --scenario " + Path("s.yaml") + " --mode warp --no-images -q --out " + Path("out"));
  ExpectOneLineError(r, {"--mode", "unknown mode 'warp'"});
}

TEST_F(CliErrors, NegativeSpeedOption) {
  const auto r = RunScenario(base_, "--speed-kmh -5");
  ExpectOneLineError(r, {"--speed-kmh", "(0, 150]"});
}

TEST_F(CliErrors, UnknownSrptCostScaling) {
  const auto r = RunScenario(base_, "--srpt-cost-scaling scaled");
  ExpectOneLineError(r, {"--srpt-cost-scaling", "'scaled' is not one of: sum, acados"});
}

TEST_F(CliErrors, UnknownSrptKktSolver) {
  const auto r = RunScenario(base_, "--srpt-kkt-solver ma27");
  ExpectOneLineError(r, {"--srpt-kkt-solver", "'ma27' is not one of: riccati, mumps"});
}

TEST_F(CliErrors, UnknownSrptSolver) {
  const auto r = RunScenario(base_, "--srpt-solver acados");
  ExpectOneLineError(r, {"--srpt-solver", "'acados' is not one of: ipopt, rti"});
}

TEST_F(CliErrors, MissingScenarioOption) {
  const auto r = RunCli("run --mode nodelay --no-images -q");
  ExpectOneLineError(r, {"--scenario", "required"});
}

TEST_F(CliErrors, ScenarioFileMissing) {
  const auto r =
      RunCli("run --scenario " + Path("nope.yaml") + " --mode nodelay --no-images -q --out " + Path("out"));
  ExpectOneLineError(r, {Path("nope.yaml"), "cannot open"});
}

TEST_F(CliErrors, UnknownOption) {
  WriteFile(Path("s.yaml"), base_);
  const auto r = RunCli("run --scenario " + Path("s.yaml") + " --mdoe nodelay");
  ExpectOneLineError(r, {"--mdoe"});
}

}  // namespace

// --- scenario init (issue 13), on SUMO's own OSM imports and the shipped nets -------------

class InitErrors : public CliErrors {
 protected:
  static std::string Drt() { return std::string(TELEOPSIM_SUMO_HOME) + "/tools/game/DRT/osm.net.xml"; }
  CliResult Init(const std::string& args) {
    return RunCli("scenario init -q " + args + " --out " + Path("i.yaml"));
  }
};

TEST_F(InitErrors, EdgeNotInTheNet) {
  ExpectOneLineError(Init("--net " + Drt() + " --from nope --to 143308521#2"),
                     {"--from", "edge 'nope' is not in the network"});
}

TEST_F(InitErrors, DestinationTheRouterCannotReach) {
  // The paper track's side-road arm J1_inL ends at a dead end with no turnaround: nothing
  // leads from the track's end back to it.
  ExpectOneLineError(
      Init("--net " + kSource + "/sumo_net/paper_track/paper_track.net.xml --from t_F --to J1_inL"),
      {"--to", "finds no route for a passenger car from 't_F' to 'J1_inL'"});
}

TEST_F(InitErrors, ViaOnNoRoute) {
  ExpectOneLineError(Init("--net " + kSource +
                          "/sumo_net/paper_track/paper_track.net.xml --from t_start --via J1_inL "
                          "--to t_F"),
                     {"--via", "'J1_inL' is not on any route from 't_start' to 't_F'"});
}

TEST_F(InitErrors, UTurnIsRefused) {
  // Measured: SUMO's router turns around on the dual carriageway right after 318210378#4.
  ExpectOneLineError(Init("--net " + Drt() + " --from 318210378#4 --to 461514282#0"),
                     {"--via", "turns around at junction", "U-turn the car cannot drive"});
}

TEST_F(InitErrors, EdgeWithoutACarLane) {
  // A footway of the DRT import: every lane is closed to passenger cars.
  ExpectOneLineError(Init("--net " + Drt() + " --from -114024899 --to 143308521#2"),
                     {"--from", "has no lane that allows passenger cars"});
}

// SUMO's messages in a run (docs/networks.md, "SUMO's messages"). On SUMO's own Adlershof OSM
// network, loaded through its DRT.sumocfg (scenarios/drt_osm.yaml, cut to its first 200 m so
// the test takes seconds), `teleopsim run` prints nothing of SUMO's on the terminal, with or
// without --quiet, and OUT/sumo.log holds every session's messages under its header, with the
// warning count of the mode's session equal to metrics.json's sumo_warnings.
//
// Expected numbers: SUMO itself prints 74 warnings loading this net with tls.all-off (the
// .sumocfg's <processing> option; `sumo -n DRT/osm.net.xml --tls.all-off true --end 1 | grep -c
// ^Warning`), so the mode's session has at least 74 (driving adds SUMO's remarks on the
// remote-controlled ego); the geometry loads run on the net alone without the .sumocfg's
// options: 1 each (an actuated signal without detectors, as `sumo -n DRT/osm.net.xml` prints).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/cli/cli_support.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kSource = TELEOPSIM_SOURCE_DIR;

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string ReplaceOnce(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

int CountLinesStartingWith(const std::string& text, const std::string& prefix) {
  int n = 0;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) n += line.rfind(prefix, 0) == 0;
  return n;
}

class CliSumoLog : public ::testing::Test {
 protected:
  void SetUp() override {
    ::setenv("SUMO_HOME", TELEOPSIM_SUMO_HOME, /*overwrite=*/0);
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = (fs::temp_directory_path() /
            ("teleopsim_cli_sumolog_" + std::to_string(::getpid()) + "_" + info->name()))
               .string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::string s = Read(kSource + "/scenarios/drt_osm.yaml");
    s = ReplaceOnce(s, "../sumo_net/drt_osm/drt_osm.rou.xml", kSource + "/sumo_net/drt_osm/drt_osm.rou.xml");
    s = ReplaceOnce(s, "../vehicle/params/small_fwd_car.yaml",
                    kSource + "/vehicle/params/small_fwd_car.yaml");
    s = ReplaceOnce(s, "  start_m: 5.0\n", "  start_m: 5.0\n  end_m: 200.0\n");
    std::ofstream(dir_ + "/drt.yaml") << s;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir_;
};

TEST_F(CliSumoLog, DrtRunPrintsNothingFromSumoAndLogsEverySession) {
  const std::string out = dir_ + "/out";
  const auto r = teleopsim::cli_test::RunTeleopsim(
      "run --scenario " + dir_ + "/drt.yaml --mode nodelay --no-images --out " + out, "2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.text;
  // teleopsim's own progress and summary only: no line of SUMO's.
  for (const char* sumo : {"Warning", "Error", "Loading", "Simulation", "Reason:", "DijkstraRouter"})
    EXPECT_EQ(r.text.find(sumo), std::string::npos) << sumo << " in:\n" << r.text;
  EXPECT_THAT(r.text, HasSubstr("SUMO's messages: sumo.log"));

  const std::string log = Read(out + "/sumo.log");
  const auto head = log.find("== teleopsim run: scenario " + dir_ + "/drt.yaml (drt_osm), modes nodelay ==");
  const auto lanes = log.find("== teleopsim: world: lane geometry: SUMO on ");
  const auto route = log.find("== teleopsim: world: route centre line: SUMO on ");
  const auto mode = log.find("== teleopsim: mode nodelay: SUMO on ");
  ASSERT_NE(head, std::string::npos) << log;
  ASSERT_NE(lanes, std::string::npos) << log;
  ASSERT_NE(route, std::string::npos) << log;
  ASSERT_NE(mode, std::string::npos) << log;
  EXPECT_LT(head, lanes);
  EXPECT_LT(lanes, route);
  EXPECT_LT(route, mode);
  // What teleopsim did with DRT.sumocfg, at the top.
  EXPECT_THAT(log.substr(head, lanes - head), HasSubstr("teleopsim: DRT.sumocfg: <time> not carried over"));
  EXPECT_EQ(CountLinesStartingWith(log.substr(lanes, route - lanes), "Warning:"), 1);
  EXPECT_EQ(CountLinesStartingWith(log.substr(route, mode - route), "Warning:"), 1);
  const int mode_warnings = CountLinesStartingWith(log.substr(mode), "Warning:");
  EXPECT_GE(mode_warnings, 74);
  EXPECT_EQ(CountLinesStartingWith(log.substr(mode), "Warning: Invalid 'off'-state"), 73);  // tls.all-off
  const std::string metrics = Read(out + "/nodelay/metrics.json");
  EXPECT_THAT(metrics, HasSubstr("\"sumo_warnings\": " + std::to_string(mode_warnings) + ","));
  EXPECT_THAT(log.substr(mode), HasSubstr(", " + std::to_string(mode_warnings) + " warnings =="));

  // --quiet: nothing at all; the log is appended to.
  const auto q = teleopsim::cli_test::RunTeleopsim(
      "run --scenario " + dir_ + "/drt.yaml --mode nodelay --no-images --quiet --out " + out, "2>&1");
  ASSERT_EQ(q.exit_code, 0) << q.text;
  EXPECT_EQ(q.text, "");
  const std::string again = Read(out + "/sumo.log");
  EXPECT_EQ(again.rfind(log, 0), 0u);  // the first run's part unchanged
  EXPECT_EQ(CountLinesStartingWith(again, "== teleopsim run: "), 2);
  // Same scenario and seed: the same count (deterministic).
  EXPECT_THAT(Read(out + "/nodelay/metrics.json"),
              HasSubstr("\"sumo_warnings\": " + std::to_string(mode_warnings) + ","));
}

// A SUMO error during a run (a vehicle whose route is not connected, inserted at 3 s: the
// load-time checks see only unknown edges, and libsumo throws from the step that inserts it,
// without logging) ends the mode's run as end_of_route and reaches the user as one line,
// also under --quiet; the session's block in sumo.log records it.
TEST_F(CliSumoLog, SumoErrorDuringARunIsOneLine) {
  std::string s = Read(kSource + "/scenarios/paper_track.yaml");
  for (const char* rel : {"sumo_net/paper_track/paper_track.net.xml", "vehicle/params/small_fwd_car.yaml"})
    s = ReplaceOnce(s, std::string("../") + rel, kSource + "/" + rel);
  std::ofstream(dir_ + "/late.rou.xml")
      << "<routes>\n  <vehicle id=\"late\" depart=\"3\"><route edges=\"t_start "
         "t_DE\"/></vehicle>\n</routes>\n";
  s = ReplaceOnce(
      s, "demand: [../sumo_net/paper_track/paper_track.rou.xml]",
      "demand: [" + kSource + "/sumo_net/paper_track/paper_track.rou.xml, " + dir_ + "/late.rou.xml]");
  std::ofstream(dir_ + "/p.yaml") << s;
  const auto r = teleopsim::cli_test::RunTeleopsim(
      "run --scenario " + dir_ + "/p.yaml --mode nodelay --no-images --quiet --out " + dir_ + "/out", "2>&1");
  EXPECT_EQ(r.exit_code, 0) << r.text;  // the results are written; the run's outcome says what happened
  EXPECT_EQ(r.text,
            "teleopsim: warning: " + dir_ +
                "/p.yaml: mode nodelay: the run ended at t = 2.98 s (end_of_route): SUMO step failed: "
                "Vehicle 'late' has no valid route. No connection between edge 't_start' and edge 't_DE'.\n");
  EXPECT_THAT(Read(dir_ + "/out/sumo.log"),
              HasSubstr("teleopsim: SUMO step failed: Vehicle 'late' has no valid route."));
}

}  // namespace

// `teleopsim drive` end to end on a real X server (label drive: the private Xvfb of the ctest
// fixture xvfb_display, tools/xvfb-local), driven by SDL's virtual joystick moved by a script
// (drive --virtual-joystick): a 20 s drive in each mode writes every file, its replay
// (`run --replay-inputs`) reproduces it byte for byte, the unplug is handled, Ctrl-C ends the
// drive with every file written, and without a display drive is one line naming DISPLAY.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/cli/cli_support.h"

namespace teleopsim::cli_test {
namespace {

namespace fs = std::filesystem;

const std::string kScenario = std::string(TELEOPSIM_SOURCE_DIR) + "/scenarios/paper_track.yaml";

std::string ReadFile(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

nlohmann::json Metrics(const fs::path& p) { return nlohmann::json::parse(ReadFile(p)); }

// metrics.json without what measures the machine (wall times, the pacing, solve times).
nlohmann::json Deterministic(nlohmann::json j) {
  for (const char* k : {"wall_s", "real_time_factor", "time_breakdown_s", "realtime"}) j.erase(k);
  if (j.contains("nmpc"))
    for (const char* k : {"mean_ms", "p50_ms", "p99_ms", "max_ms"}) j["nmpc"].erase(k);
  return j;
}

class DriveCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* dir = std::getenv("TELEOPSIM_XVFB_DIR");
    ASSERT_NE(dir, nullptr) << "run through ctest -L drive (the xvfb_display fixture)";
    std::ifstream in(std::string(dir) + "/display");
    ASSERT_TRUE(std::getline(in, display_)) << "no display file in " << dir;
    setenv("DISPLAY", display_.c_str(), 1);
    setenv("SDL_VIDEODRIVER", "x11", 1);
    out_ = fs::temp_directory_path() /
           ("teleopsim_cli_drive_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(out_);
    fs::create_directories(out_);
    // Half pedal (10 km/h; delayed 6 km/h: the first 55 m of the straight start), a weave of
    // +-0.15 of the travel, the joystick out over [8, 11) s.
    std::ofstream s(out_ / "script.csv");
    s << "t_s,steer,throttle,brake,plugged\n";
    for (int k = 0; k <= 40; ++k) {
      const double t = 0.5 * k;
      const bool plugged = !(t >= 8.0 && t < 11.0);
      s << t << ','
        << (k % 4 == 1   ? 0.15
            : k % 4 == 3 ? -0.15
                         : 0.0)
        << ",0.5,0," << (plugged ? 1 : 0) << '\n';
    }
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(out_);
  }
  std::string display_;
  fs::path out_;
};

class DriveModes : public DriveCli, public ::testing::WithParamInterface<const char*> {};

TEST_P(DriveModes, TwentySecondsWriteEveryFileAndTheReplayReproducesThem) {
  const std::string mode = GetParam();
  const fs::path drive = out_ / "drive", replay = out_ / "replay";
  const CliRun r = RunTeleopsim("drive -s " + kScenario + " -m " + mode + " --virtual-joystick " +
                                    (out_ / "script.csv").string() +
                                    " --duration-s 20 --screenshot-at 5 -q -o " + drive.string(),
                                "2>&1", 150);
  ASSERT_EQ(r.exit_code, 0) << r.text;
  for (const char* f : {"summary.json", "summary.md", "reference.csv", "overlay_all.png", "sumo.log"})
    EXPECT_TRUE(fs::exists(drive / f)) << f;
  for (const char* f : {"trajectory.csv", "metrics.json", "inputs.csv", "screenshot.png"})
    EXPECT_TRUE(fs::exists(drive / mode / f)) << f;
  const nlohmann::json m = Metrics(drive / mode / "metrics.json");
  EXPECT_EQ(m["outcome"], "timeout");  // the 20 s limit, on the road
  EXPECT_NEAR(m["sim_s"].get<double>(), 20.0, 1e-9);
  // The pacing: one deadline per command instant (30 Hz over [0, 20) s), frames shown. How
  // late they were is measured, not asserted (a benchmark figure; docs/drive.md).
  ASSERT_TRUE(m.contains("realtime"));
  EXPECT_EQ(m["realtime"]["deadlines"], 600);
  EXPECT_GT(m["realtime"]["frames_shown"].get<int>(), 0);
  int unplugged = 0, replugged = 0;
  for (const auto& e : m["events"]) {
    unplugged += e["kind"] == "device_unplugged" && std::abs(e["t_s"].get<double>() - 8.0) < 0.05;
    replugged += e["kind"] == "device_replugged" && std::abs(e["t_s"].get<double>() - 11.0) < 0.05;
  }
  EXPECT_EQ(unplugged, 1) << m["events"].dump();
  EXPECT_EQ(replugged, 1) << m["events"].dump();
  // While unplugged the station sent nothing: no row of inputs.csv in [8, 11) s was sent.
  std::istringstream rows(ReadFile(drive / mode / "inputs.csv"));
  std::string line;
  int sent_unplugged = 0, rows_unplugged = 0;
  std::getline(rows, line);
  std::getline(rows, line);
  while (std::getline(rows, line)) {
    const double t = std::stod(line.substr(line.find(',') + 1));
    int col = 0;
    std::string cell, connected, sent;
    std::istringstream cells(line);
    while (std::getline(cells, cell, ',')) {
      if (col == 4) connected = cell;
      if (col == 12) sent = cell;
      ++col;
    }
    if (t >= 8.05 && t < 10.95) {
      ++rows_unplugged;
      sent_unplugged += sent == "1";
      EXPECT_EQ(connected, "0") << line;
    }
  }
  EXPECT_GT(rows_unplugged, 80);  // ~87 command instants in 2.9 s
  EXPECT_EQ(sent_unplugged, 0);

  const CliRun rr =
      RunTeleopsim("run -s " + kScenario + " -m " + mode + " --replay-inputs " +
                       (drive / mode / "inputs.csv").string() + " -q --no-images -o " + replay.string(),
                   "2>&1", 150);
  ASSERT_EQ(rr.exit_code, 0) << rr.text;
  EXPECT_EQ(ReadFile(replay / mode / "trajectory.csv"), ReadFile(drive / mode / "trajectory.csv"));
  EXPECT_EQ(ReadFile(replay / mode / "inputs.csv"), ReadFile(drive / mode / "inputs.csv"));
  const nlohmann::json mr = Metrics(replay / mode / "metrics.json");
  EXPECT_FALSE(mr.contains("realtime"));  // a replay is not paced
  EXPECT_EQ(Deterministic(mr), Deterministic(m));
}

INSTANTIATE_TEST_SUITE_P(AllModes, DriveModes, ::testing::Values("nodelay", "delayed", "smith", "srpt"),
                         [](const ::testing::TestParamInfo<const char*>& p) { return std::string(p.param); });

// Ctrl-C at ~6 s of wall time: the drive ends as `interrupted` at the next command instant,
// every file is written, and the replay ends the same way at the same instant.
TEST_F(DriveCli, CtrlCEndsTheDriveWithEveryFileWritten) {
  const fs::path drive = out_ / "drive", replay = out_ / "replay";
  const std::string cmd = "timeout --preserve-status -s INT 6 " + kTeleopsim + " drive -s " + kScenario +
                          " -m srpt --virtual-joystick " + (out_ / "script.csv").string() + " -q -o " +
                          drive.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  const nlohmann::json m = Metrics(drive / "srpt" / "metrics.json");
  EXPECT_EQ(m["outcome"], "interrupted");
  const double end_s = m["sim_s"].get<double>();
  EXPECT_GT(end_s, 1.0);  // the drive had started (world and SUMO load in ~1 s)
  EXPECT_LT(end_s, 6.0);  // and was paced: at most the 6 s of wall time
  bool found = false;
  for (const auto& e : m["events"])
    found |= e["kind"] == "interrupted" && e["detail"] == "interrupt (Ctrl-C)";
  EXPECT_TRUE(found) << m["events"].dump();
  for (const char* f : {"summary.json", "overlay_all.png"}) EXPECT_TRUE(fs::exists(drive / f)) << f;
  const CliRun rr =
      RunTeleopsim("run -s " + kScenario + " -m srpt --replay-inputs " +
                       (drive / "srpt" / "inputs.csv").string() + " -q --no-images -o " + replay.string(),
                   "2>&1", 120);
  ASSERT_EQ(rr.exit_code, 0) << rr.text;
  const nlohmann::json mr = Metrics(replay / "srpt" / "metrics.json");
  EXPECT_EQ(mr["outcome"], "interrupted");
  EXPECT_EQ(mr["sim_s"], m["sim_s"]);
  EXPECT_EQ(ReadFile(replay / "srpt" / "trajectory.csv"), ReadFile(drive / "srpt" / "trajectory.csv"));
  // The person reacted to this scenario: a replay on another one is refused in one line.
  const CliRun other = RunTeleopsim(
      "run -s " + std::string(TELEOPSIM_SOURCE_DIR) + "/scenarios/lead_brake.yaml -m srpt --replay-inputs " +
          (drive / "srpt" / "inputs.csv").string() + " -q -o " + (out_ / "o").string(),
      "2>&1", 60);
  EXPECT_EQ(other.exit_code, 2) << other.text;
  EXPECT_NE(other.text.find("recorded on scenario 'paper_track'"), std::string::npos) << other.text;
}

TEST_F(DriveCli, NoDisplayIsOneLineNamingDisplay) {
  // With DISPLAY unset (and SDL's driver left to choose) drive refuses before SUMO starts.
  const std::string cmd = "env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER " + kTeleopsim +
                          " drive -s " + kScenario + " -m nodelay -q -o " + (out_ / "x").string() +
                          " 2>&1 >/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string text;
  char buf[512];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) text.append(buf, n);
  const int status = pclose(p);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2) << text;
  EXPECT_NE(text.find("DISPLAY"), std::string::npos) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  EXPECT_FALSE(fs::exists(out_ / "x" / "sumo.log"));  // nothing started
}

}  // namespace
}  // namespace teleopsim::cli_test

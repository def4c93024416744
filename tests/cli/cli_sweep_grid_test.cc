// `teleopsim sweep --vary ... --vary ...`: a real 2 x 2 grid (speed x downlink delay) of smith
// and srpt on the paper track cut short at 120 m (sweep --set ego.end_m=120: the runs reach
// section A and stop), one seed: 4 runs of about 2 s each. Checks the grid.csv rows, the
// maps, the plain progress lines (stderr is a file here), the overrides in summary.json, the
// resume, and that a bad key fails before any run starts.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kSource = TELEOPSIM_SOURCE_DIR;
const std::string kBinary = std::string(TELEOPSIM_BINARY_DIR) + "/teleopsim";

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

class CliSweepGrid : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("teleopsim_cli_sweep_grid_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  int Teleopsim(const std::string& args) {
    const std::string cmd = "timeout 120 " + kBinary + " " + args + " >" + (dir_ / "stdout").string() +
                            " 2>" + (dir_ / "stderr").string();
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  std::string Sweep(const std::string& vary) {
    return "sweep --scenario " + kSource + "/scenarios/paper_track.yaml --seeds 1 --mode smith,srpt --out " +
           (dir_ / "out").string() + " --set ego.end_m=120 " + vary;
  }

  fs::path dir_;
};

TEST_F(CliSweepGrid, TwoByTwoGridWritesCsvMapsAndResumes) {
  const std::string grid = "--vary speed_kmh=15,20 --vary network.downlink.mu_ms=150:250:100";
  ASSERT_EQ(Teleopsim(Sweep(grid)), 0) << ReadFile(dir_ / "stderr");
  const fs::path out = dir_ / "out";

  const auto err = Lines(ReadFile(dir_ / "stderr"));
  ASSERT_EQ(err.size(), 5u) << ReadFile(dir_ / "stderr");
  EXPECT_EQ(err[0], "teleopsim sweep: 4 runs to do, 0 already done, 2 at a time");
  for (int k = 1; k <= 4; ++k)  // not a terminal: one plain line per finished run
    EXPECT_EQ(err[k].rfind("  [" + std::to_string(k) + "/4] speed_kmh=", 0), 0u) << err[k];
  EXPECT_NE(err[4].find(" done (elapsed "), std::string::npos) << err[4];

  const std::string csv = ReadFile(out / "grid.csv");
  const auto rows = Lines(csv);
  ASSERT_EQ(rows.size(), 9u) << csv;  // header + 4 points x 2 modes
  EXPECT_EQ(rows[0].rfind("speed_kmh,network.downlink.mu_ms,mode,runs,completed,completion_rate,", 0), 0u);
  const char* const keys[] = {"15,150,smith,1,1,1.0000,", "15,150,srpt,1,1,1.0000,",
                              "15,250,smith,1,1,1.0000,", "15,250,srpt,1,1,1.0000,",
                              "20,150,smith,1,1,1.0000,", "20,150,srpt,1,1,1.0000,",
                              "20,250,smith,1,1,1.0000,", "20,250,srpt,1,1,1.0000,"};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(rows[i + 1].rfind(keys[i], 0), 0u) << rows[i + 1];
  for (const char* png : {"map_rms_smith.png", "map_rms_srpt.png", "map_completed_smith.png",
                          "map_completed_srpt.png", "map_rms_srpt_minus_smith.png"})
    EXPECT_GT(fs::file_size(out / png), 1000u) << png;
  EXPECT_EQ(Lines(ReadFile(out / "grid_paired.csv")).size(), 5u);

  // Each run got its point's values: speed through --speed-kmh (every mode), the delay
  // through --set, recorded in summary.json.
  const std::string summary =
      ReadFile(out / "speed_kmh=20,network.downlink.mu_ms=250" / "seed_1" / "summary.json");
  EXPECT_NE(
      summary.find(
          "\"overrides\": {\n    \"ego.end_m\": \"120\",\n    \"network.downlink.mu_ms\": \"250\"\n  }"),
      std::string::npos)
      << summary;
  EXPECT_NE(summary.find("\"speed_kmh\": 20.0"), std::string::npos);

  // Again: every run is done, nothing starts, and the same bytes come out.
  const std::string png = ReadFile(out / "map_rms_srpt_minus_smith.png");
  ASSERT_EQ(Teleopsim(Sweep(grid)), 0) << ReadFile(dir_ / "stderr");
  EXPECT_EQ(ReadFile(dir_ / "stderr"), "teleopsim sweep: 0 runs to do, 4 already done, 2 at a time\n");
  EXPECT_EQ(ReadFile(out / "grid.csv"), csv);
  EXPECT_EQ(ReadFile(out / "map_rms_srpt_minus_smith.png"), png);
}

TEST_F(CliSweepGrid, BadKeyFailsBeforeAnyRun) {
  EXPECT_EQ(Teleopsim(Sweep("--vary speed_kmh=15,20 --vary sections[G].maneuver.wavelength_m=24,30")), 2);
  const std::string err = ReadFile(dir_ / "stderr");
  EXPECT_EQ(err,
            "teleopsim: error: " + kSource +
                "/scenarios/paper_track.yaml: --set sections[G].maneuver.wavelength_m: no section named 'G' "
                "(sections: A, B, C, D, E, F)\n");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  EXPECT_EQ(Teleopsim(Sweep("--vary sections[F].maneuver.wavelength_m=30,-1")), 2);
  EXPECT_NE(ReadFile(dir_ / "stderr").find("sections[5].maneuver.wavelength_m: must be positive"),
            std::string::npos);
  EXPECT_EQ(Teleopsim(Sweep("--vary a=1 --vary b=2 --vary c=3")), 2);
  EXPECT_EQ(ReadFile(dir_ / "stderr"),
            "teleopsim: error: <input>: --vary: at most two --vary options (a 2-D grid)\n");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(CliSweepGrid, RunSetUnknownPathIsOneLineExit2) {
  EXPECT_EQ(
      Teleopsim("run --scenario " + kSource +
                "/scenarios/paper_track.yaml --mode nodelay --print-diagram --set network.uplink.mu_ms=90"),
      2);
  const auto err = Lines(ReadFile(dir_ / "stderr"));
  ASSERT_EQ(err.size(), 1u) << ReadFile(dir_ / "stderr");
  EXPECT_NE(err[0].find("paper_track.yaml: --set network.uplink.mu_ms: the scenario does not read"),
            std::string::npos)
      << err[0];
}

}  // namespace

// `teleopsim sweep --quiet` (like `run --quiet`): no progress lines and no summary. Run on an
// output directory whose only seed is already done, so the sweep starts no run and takes
// well under a second; it still aggregates and writes sweep.json.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

const std::string kSource = TELEOPSIM_SOURCE_DIR;
const std::string kBinary = std::string(TELEOPSIM_BINARY_DIR) + "/teleopsim";

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// One finished nodelay run on one section, as `teleopsim run` writes summary.json.
const char* const kSummary = R"({
  "scenario": "paper_track",
  "modes": {
    "nodelay": {
      "mode": "nodelay", "completed": true, "outcome": "finished", "speed_kmh": 20.0,
      "sim_s": 130.0, "wall_s": 10.0, "collisions": 0,
      "overall_rms_lateral_m": 0.05, "overall_max_abs_lateral_m": 0.2, "distance_m": 700.0,
      "sections": [{"id": "A", "name": "A", "kind": "curve", "start_m": 0, "end_m": 100,
                    "rms_lateral_m": 0.04, "max_abs_lateral_m": 0.1, "covered_m": 100, "complete": true}],
      "events": []
    }
  }
}
)";

class CliSweep : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("teleopsim_cli_sweep_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "out" / "seed_1");
    std::ofstream(dir_ / "out" / "seed_1" / "summary.json") << kSummary;
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Exit code of `teleopsim sweep ... extra`, its stdout and stderr in files.
  int Sweep(const std::string& extra) {
    const std::string cmd = "timeout 60 " + kBinary + " sweep --scenario " + kSource +
                            "/scenarios/paper_track.yaml --seeds 1 --mode nodelay --out " +
                            (dir_ / "out").string() + " " + extra + " >" + (dir_ / "stdout").string() +
                            " 2>" + (dir_ / "stderr").string();
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

  fs::path dir_;
};

TEST_F(CliSweep, WithoutQuietReportsProgressAndSummary) {
  ASSERT_EQ(Sweep(""), 0) << ReadFile(dir_ / "stderr");
  EXPECT_EQ(ReadFile(dir_ / "stderr"), "teleopsim sweep: 0 runs to do, 1 already done, 2 at a time\n");
  const std::string out = ReadFile(dir_ / "stdout");
  EXPECT_NE(out.find("| nodelay | 1/1 | 0.040 +- 0.000 [0.040, 0.040] | 0.050 +- 0.000 |"), std::string::npos)
      << out;
  EXPECT_NE(out.find("results in " + (dir_ / "out").string() + "/"), std::string::npos) << out;
}

TEST_F(CliSweep, QuietPrintsNothingAndStillWritesTheResults) {
  for (const char* flag : {"--quiet", "-q"}) {
    fs::remove(dir_ / "out" / "sweep.json");
    ASSERT_EQ(Sweep(flag), 0) << flag << ": " << ReadFile(dir_ / "stderr");
    EXPECT_EQ(ReadFile(dir_ / "stderr"), "") << flag;
    EXPECT_EQ(ReadFile(dir_ / "stdout"), "") << flag;
    EXPECT_NE(ReadFile(dir_ / "out" / "sweep.json").find("\"runs\": 1"), std::string::npos) << flag;
  }
}

}  // namespace

// `teleopsim sweep --engine slurm` against a real (one-node) Slurm: label `slurm`, run with the
// ctest fixture slurm_cluster (tests/CMakeLists.txt: `tools/slurm-local up` before, `down`
// after; SLURM_CONF points at its slurm.conf). The sweep is 2 seeds x 2 modes (smith, srpt) x
// 2 speeds (--vary speed_kmh=15,20) on the paper track cut at ego.end_m = 120 m (--set; through
// section A, ~1 s per run, the cut the sanitizer run uses). Each run is deterministic per
// seed, and the aggregation reads only the runs' summary.json, so the Slurm sweep's sweep.json
// and grid.csv must equal the local ones byte for byte: any difference is a run that went
// wrong or an engine that changed what was run.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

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

class SlurmSweep : public ::testing::Test {
 protected:
  static fs::path dir_;

  // The reference: the same sweep with the local engine.
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("teleopsim_slurm_sweep_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ASSERT_EQ(Sweep("local", ""), 0) << ReadFile(dir_ / "stderr");
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  // `teleopsim sweep` of the grid into DIR/NAME with EXTRA options; exit code, output in files.
  static int Sweep(const std::string& name, const std::string& extra) {
    return Shell(kBinary + " sweep --scenario " + kSource +
                 "/scenarios/paper_track.yaml --seeds 1-2 --mode smith,srpt --vary speed_kmh=15,20 --set "
                 "ego.end_m=120 --quiet --out " +
                 (dir_ / name).string() + " " + extra);
  }
  static int Shell(const std::string& command) {
    const std::string cmd =
        "timeout 120 " + command + " >" + (dir_ / "stdout").string() + " 2>" + (dir_ / "stderr").string();
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  static std::string Json(const std::string& name) { return ReadFile(dir_ / name / "sweep.json"); }
  static std::string Csv(const std::string& name) { return ReadFile(dir_ / name / "grid.csv"); }
};
fs::path SlurmSweep::dir_;

TEST_F(SlurmSweep, JobArrayGivesTheLocalSweepJson) {
  ASSERT_NE(std::getenv("SLURM_CONF"), nullptr) << "run through ctest (fixture slurm_cluster)";
  ASSERT_EQ(Sweep("slurm", "--engine slurm"), 0) << ReadFile(dir_ / "stderr");
  const std::string local = Json("local");
  ASSERT_NE(local.find("\"runs\": 2"), std::string::npos) << local;
  ASSERT_NE(Csv("local").find("\n20,srpt,2,2,"), std::string::npos) << Csv("local");
  EXPECT_EQ(Json("slurm"), local);
  EXPECT_EQ(Csv("slurm"), Csv("local"));
  EXPECT_TRUE(fs::exists(dir_ / "slurm" / "slurm" / "logs" / "task_4.err"));

  // A failed run (as job.sh leaves it) is reported by collect and rerun, alone, by the same
  // sweep command.
  const fs::path run3 = dir_ / "slurm" / "speed_kmh=20" / "seed_1";
  fs::remove_all(run3);
  fs::create_directories(run3.string() + ".tmp");
  std::ofstream(run3.string() + ".tmp/exit_status") << "1\n";
  EXPECT_EQ(Shell(kBinary + " sweep collect -q " + (dir_ / "slurm").string()), 1);
  EXPECT_NE(ReadFile(dir_ / "stderr").find("run 3/4 (speed_kmh=20 seed 1): failed, exit 1; log "),
            std::string::npos)
      << ReadFile(dir_ / "stderr");
  ASSERT_EQ(Sweep("slurm", "--engine slurm"), 0) << ReadFile(dir_ / "stderr");
  const std::string tasks = ReadFile(dir_ / "slurm" / "slurm" / "tasks.txt");
  EXPECT_EQ(std::count(tasks.begin(), tasks.end(), '\n'), 1) << tasks;  // only that run submitted
  EXPECT_NE(tasks.find("speed_kmh=20/seed_1'"), std::string::npos) << tasks;
  EXPECT_EQ(Json("slurm"), local);
  EXPECT_EQ(Csv("slurm"), Csv("local"));
}

TEST_F(SlurmSweep, NoWaitSubmitsAndCollectAggregatesLater) {
  ASSERT_EQ(Sweep("nowait", "--engine slurm --no-wait --slurm-array-max 1"), 0) << ReadFile(dir_ / "stderr");
  const std::string out = ReadFile(dir_ / "stdout");
  EXPECT_EQ(out.rfind("Slurm job ", 0), 0u) << out;
  EXPECT_NE(out.find("teleopsim sweep collect " + (dir_ / "nowait").string()), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir_ / "nowait" / "sweep.json"));  // not aggregated: it did not wait
  // collect exits 1 while runs are missing, 0 once all four are done (within 90 s: four ~1 s
  // runs one after the other, plus Slurm's scheduling passes).
  int code = -1;
  for (int i = 0; i < 90 && code != 0; ++i) {
    code = Shell(kBinary + " sweep collect -q " + (dir_ / "nowait").string());
    if (code != 0) std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  ASSERT_EQ(code, 0) << ReadFile(dir_ / "stderr");
  EXPECT_EQ(Json("nowait"), Json("local"));
  EXPECT_EQ(Csv("nowait"), Csv("local"));
}

}  // namespace

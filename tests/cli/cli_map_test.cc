// `teleopsim map stability` end to end on the paper track cut at 250 m (--set ego.end_m=250):
// the delayed mode at 15 and 30 km/h, one seed, bisection on the downlink GEV location to
// 80 ms over [40, 1000] ms: 8 runs of about a second. Checks the verdicts against what was
// measured (docs/results.md, "The stability map"), the files, that a second invocation reuses
// every run, and one-line errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/cli/cli_support.h"

namespace {

namespace fs = std::filesystem;

const std::string kSource = TELEOPSIM_SOURCE_DIR;

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class CliMap : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("teleopsim_cli_map_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Runs teleopsim (cli_support.h) under `timeout 300`, keeping its stderr in err_: not the
  // default 60 s, as the map is 8 runs, 20 s under ASan alone and over 60 s beside the other
  // tests of the sanitizer step (measured: exit 124 there).
  int Teleopsim(const std::string& args) {
    const auto r = teleopsim::cli_test::RunTeleopsim(args, "2>&1 >/dev/null", 300);
    err_ = r.text;
    return r.exit_code;
  }
  std::string Map(const std::string& modes = "delayed", const std::string& mu_range = "40:1000") {
    return "map stability --scenario " + kSource + "/scenarios/paper_track.yaml --speeds 15,30 --modes " +
           modes + " --seeds 1 --set ego.end_m=250 --mu-range " + mu_range + " --tolerance-ms 80 --out " +
           (dir_ / "out").string();
  }
  fs::path dir_;
  std::string err_;
};

TEST_F(CliMap, DelayedEdgeFoundAtFifteenAndBelowTheRangeAtThirty) {
  ASSERT_EQ(Teleopsim(Map()), 0) << err_;
  const auto j = nlohmann::json::parse(ReadFile(dir_ / "out" / "stability.json"));
  ASSERT_EQ(j["results"].size(), 2u);
  const auto& slow = j["results"][0];
  EXPECT_EQ(slow["speed_kmh"], 15.0);
  EXPECT_EQ(slow["status"], "found");
  const double lo = slow["drivable_mu_ms"], hi = slow["failed_mu_ms"];
  EXPECT_LT(lo, hi);
  EXPECT_LE(hi - lo, 80.0);
  // Measured with a 30 ms bracket: drivable at 370 ms, not at 400 ms. A bracket of 80 ms must
  // hold that edge; 300-500 ms leaves room for the coarser search's own end points.
  EXPECT_GE(lo, 300.0);
  EXPECT_LE(hi, 500.0);
  EXPECT_NEAR(slow["critical_mean_delay_ms"].get<double>(), 0.5 * (lo + hi) + 8.767, 0.01);  // GEV mean
  // At 30 km/h the uncompensated loop leaves the road even at mu = 40 ms (mean 48.8 ms).
  EXPECT_EQ(j["results"][1]["status"], "below_range");
  EXPECT_TRUE(j["results"][1]["critical_mean_delay_ms"].is_null());
  EXPECT_GT(fs::file_size(dir_ / "out" / "stability.png"), 10'000u);
  const std::string csv = ReadFile(dir_ / "out" / "stability.csv");
  EXPECT_EQ(csv.rfind("speed_kmh,mode,status,", 0), 0u);
  EXPECT_NE(csv.find("\n30,delayed,below_range,"), std::string::npos) << csv;
  // The same command again runs nothing and gives the same bytes.
  const std::string before = ReadFile(dir_ / "out" / "stability.json");
  ASSERT_EQ(Teleopsim(Map()), 0);
  EXPECT_EQ(err_.find("round"), std::string::npos) << err_;
  EXPECT_EQ(ReadFile(dir_ / "out" / "stability.json"), before);
}

TEST_F(CliMap, BadInputIsOneLine) {
  EXPECT_EQ(Teleopsim(Map("nodelay")), 2);
  EXPECT_NE(err_.find("nodelay has no delay"), std::string::npos);
  EXPECT_EQ(Teleopsim(Map("delayed", "10:500")), 2);
  EXPECT_NE(err_.find("--mu-range: LO must be >= 32"), std::string::npos) << err_;
}

}  // namespace

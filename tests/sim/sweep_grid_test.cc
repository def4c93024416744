// The sweep's parameter grid (src/sim/sweep_grid.h): --vary values, labels, the run tasks,
// and grid.csv / grid_paired.csv from synthetic summary.json files whose statistics are
// worked out by hand below.
#include "src/sim/sweep_grid.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/errors.h"
#include "src/sim/results.h"
#include "src/sim/sweep_progress.h"

namespace teleopsim::sim {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(VaryValues, ListKeepsTheTextAsTyped) {
  EXPECT_THAT(ParseVaryValues("20,30.0,1e2"), ElementsAre("20", "30.0", "1e2"));
  EXPECT_THAT(ParseVaryValues("ipopt,rti"), ElementsAre("ipopt", "rti"));  // any scalar
  EXPECT_THAT(ParseVaryValues("7"), ElementsAre("7"));
}

TEST(VaryValues, RangeIncludesStopAndPrintsShortNumbers) {
  EXPECT_THAT(ParseVaryValues("10:30:5"), ElementsAre("10", "15", "20", "25", "30"));
  // 0.1 + 2 x 0.1 is 0.30000000000000004 in doubles: printed %.12g, and 0.3 is reached
  // although (0.3 - 0.1) / 0.1 = 1.9999999999999998.
  EXPECT_THAT(ParseVaryValues("0.1:0.3:0.1"), ElementsAre("0.1", "0.2", "0.3"));
  EXPECT_THAT(ParseVaryValues("0:1:0.3"), ElementsAre("0", "0.3", "0.6", "0.9"));  // stop not on the grid
  EXPECT_THAT(ParseVaryValues("-1:1:1"), ElementsAre("-1", "0", "1"));
  EXPECT_THAT(ParseVaryValues("5:5:1"), ElementsAre("5"));
  EXPECT_EQ(ParseVaryValues("1:10000:1").size(), 10000u);
}

TEST(VaryValues, BadInputIsAnInputErrorNamingVary) {
  for (const char* bad : {"1:2", "1:2:3:4", "a:2:1", "1:2:x", "1:2:0", "1:2:-1", "2:1:1", "1:10001:1", "1,,2",
                          ",", "0:1:nan", "1:inf:1"}) {
    EXPECT_THAT([&] { ParseVaryValues(bad); }, ThrowsMessage<InputError>(HasSubstr("--vary"))) << bad;
  }
}

TEST(VaryAxis, KeyAndSpeedRange) {
  const VaryAxis a = ParseVaryAxis("sections[F].maneuver.wavelength_m=24:32:4");
  EXPECT_EQ(a.key, "sections[F].maneuver.wavelength_m");
  EXPECT_THAT(a.values, ElementsAre("24", "28", "32"));
  EXPECT_THAT([] { ParseVaryAxis("speed_kmh=20,200"); },
              ThrowsMessage<InputError>(HasSubstr("speed_kmh must be in (0, 150]")));
  EXPECT_THAT([] { ParseVaryAxis("speed_kmh=fast"); }, ThrowsMessage<InputError>(HasSubstr("not a number")));
  EXPECT_THAT([] { ParseVaryAxis("20,30"); }, ThrowsMessage<InputError>(HasSubstr("expected KEY=")));
  EXPECT_THAT([] { ParseVaryAxis("=20"); }, ThrowsMessage<InputError>(HasSubstr("expected KEY=")));
}

TEST(Grid, LabelsOrderAndDuplicates) {
  // One key: the label of the sweeps before the general --vary, so their directories resume.
  const auto one = MakeGrid({ParseVaryAxis("speed_kmh=12,20")});
  ASSERT_EQ(one.size(), 2u);
  EXPECT_EQ(one[0].label, "speed_kmh=12");
  EXPECT_EQ(one[1].label, "speed_kmh=20");
  // Two keys: the first outermost; characters outside the safe set become '_'.
  const auto two = MakeGrid({ParseVaryAxis("speed_kmh=12,20"), ParseVaryAxis("sections[slalom F].x=1/2,3")});
  ASSERT_EQ(two.size(), 4u);
  EXPECT_EQ(two[0].label, "speed_kmh=12,sections[slalom_F].x=1_2");
  EXPECT_EQ(two[1].label, "speed_kmh=12,sections[slalom_F].x=3");
  EXPECT_EQ(two[2].label, "speed_kmh=20,sections[slalom_F].x=1_2");
  EXPECT_EQ(two[2].settings[1].key, "sections[slalom F].x");  // the key itself is kept
  EXPECT_EQ(two[2].settings[1].value, "1/2");
  EXPECT_EQ(MakeGrid({}).size(), 1u);
  EXPECT_EQ(MakeGrid({}).front().label, "");
  EXPECT_THAT([] { MakeGrid({ParseVaryAxis("a=1,1")}); },
              ThrowsMessage<InputError>(HasSubstr("same directory")));
  EXPECT_THAT([] { MakeGrid({ParseVaryAxis("a=x/y,x_y")}); },
              ThrowsMessage<InputError>(HasSubstr("same directory")));
  EXPECT_THAT(
      [] {
        MakeGrid({ParseVaryAxis("a=1"), ParseVaryAxis("a=2")});
      },
      ThrowsMessage<InputError>(HasSubstr("same key")));
}

TEST(Grid, TasksCarryTheRunArgv) {
  SweepTaskRequest rq;
  rq.program = "/bin/teleopsim";
  rq.scenario = "s.yaml";
  rq.modes = "smith";
  rq.seeds = {3, 4};
  rq.sets = {{"end.max_time_s", "60"}};
  rq.out = "OUT";
  const auto grid = MakeGrid({ParseVaryAxis("speed_kmh=20"), ParseVaryAxis("network.downlink.mu_ms=150")});
  const auto tasks = MakeSweepTasks(rq, grid);
  ASSERT_EQ(tasks.size(), 2u);
  EXPECT_EQ(tasks[1].dir, fs::path("OUT/speed_kmh=20,network.downlink.mu_ms=150/seed_4"));
  EXPECT_EQ(tasks[1].out_dir, fs::path("OUT/speed_kmh=20,network.downlink.mu_ms=150/seed_4.tmp"));
  EXPECT_EQ(tasks[1].label, "speed_kmh=20,network.downlink.mu_ms=150 seed 4");
  EXPECT_THAT(
      tasks[1].argv,
      ElementsAre("/bin/teleopsim", "run", "--scenario", "s.yaml", "--mode", "smith", "--seed", "4", "--out",
                  "OUT/speed_kmh=20,network.downlink.mu_ms=150/seed_4.tmp", "--quiet", "--no-images", "--set",
                  "end.max_time_s=60", "--speed-kmh", "20", "--set", "network.downlink.mu_ms=150"));
  const auto plain = MakeSweepTasks(rq, MakeGrid({}));
  EXPECT_EQ(plain[0].dir, fs::path("OUT/seed_3"));
}

TEST(Grid, CiExcludesZero) {
  SampleStats s;
  s.n = 3;
  s.ci95_low = 0.01;
  s.ci95_high = 0.2;
  EXPECT_TRUE(CiExcludesZero(s));
  s.ci95_low = -0.2;
  s.ci95_high = -0.01;
  EXPECT_TRUE(CiExcludesZero(s));
  s.ci95_high = 0.0;  // touching 0 does not exclude it
  EXPECT_FALSE(CiExcludesZero(s));
  s.ci95_low = -0.1;
  s.ci95_high = 0.1;
  EXPECT_FALSE(CiExcludesZero(s));
  s = ComputeStats({0.5});  // one sample: no interval at all
  EXPECT_FALSE(CiExcludesZero(s));
}

// One run of a mode: overall RMS and one section A at the same RMS (covered unless `reached`
// is false), plus safety counts.
RunResult ModeRun(Mode mode, bool completed, double rms, bool reached = true) {
  RunResult r;
  r.mode = mode;
  r.completed = completed;
  r.outcome = completed ? Outcome::kFinished : Outcome::kLeftRoad;
  r.speed_kmh = 20;
  r.overall.rms_lateral_m = rms;
  r.overall.covered_m = 100;
  SectionResult s;
  s.range.id = "A";
  s.metrics.rms_lateral_m = reached ? rms : 0.0;
  s.metrics.covered_m = reached ? 50 : 0;
  s.metrics.complete = reached;
  r.sections.push_back(s);
  return r;
}

void WriteSummary(const fs::path& dir, const std::vector<RunResult>& runs) {
  const World world;
  ordered_json j;
  ordered_json modes = ordered_json::object();
  for (const auto& r : runs) modes[ModeName(r.mode)] = ModeMetricsJson(world, r);
  j["modes"] = modes;
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json") << j.dump(2);
}

class GridTableTest : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = fs::temp_directory_path() / ("teleopsim_grid_test_" + std::to_string(::getpid()));
    fs::remove_all(out_);
  }
  void TearDown() override { fs::remove_all(out_); }
  fs::path out_;
};

TEST_F(GridTableTest, CsvRowsWorkedOutByHand) {
  const std::vector<VaryAxis> axes = {ParseVaryAxis("network.downlink.mu_ms=100,200")};
  const auto grid = MakeGrid(axes);
  const fs::path p100 = out_ / grid[0].label, p200 = out_ / grid[1].label;
  // mu 100: smith {0.2, 0.3, 0.4, 0.9} (seed 4 left the road before A, 2 collisions),
  // srpt {0.25, 0.2, 0.46, 0.1}, all completed.
  RunResult s1 = ModeRun(Mode::kSmith, true, 0.2), s2 = ModeRun(Mode::kSmith, true, 0.3);
  s1.safety.min_ttc_s = 2.5;
  s2.safety.min_ttc_s = 1.25;
  RunResult s4 = ModeRun(Mode::kSmith, false, 0.9, false);
  s4.collisions = 2;
  WriteSummary(p100 / "seed_1", {s1, ModeRun(Mode::kSrpt, true, 0.25)});
  WriteSummary(p100 / "seed_2", {s2, ModeRun(Mode::kSrpt, true, 0.2)});
  WriteSummary(p100 / "seed_3", {ModeRun(Mode::kSmith, true, 0.4), ModeRun(Mode::kSrpt, true, 0.46)});
  WriteSummary(p100 / "seed_4", {s4, ModeRun(Mode::kSrpt, true, 0.1)});
  // mu 200: seeds 1-3 (seed 4 not run), smith {0.2, 0.3, 0.4}, srpt {0.10, 0.22, 0.28}.
  RunResult r1 = ModeRun(Mode::kSrpt, true, 0.10);
  r1.safety.red_light_violations = 1;
  WriteSummary(p200 / "seed_1", {ModeRun(Mode::kSmith, true, 0.2), r1});
  WriteSummary(p200 / "seed_2", {ModeRun(Mode::kSmith, true, 0.3), ModeRun(Mode::kSrpt, true, 0.22)});
  WriteSummary(p200 / "seed_3", {ModeRun(Mode::kSmith, true, 0.4), ModeRun(Mode::kSrpt, true, 0.28)});

  const GridTable t = AggregateGrid(axes, grid, {1, 2, 3, 4}, out_);
  // Hand statistics (t_{0.975,2} = 4.303, t_{0.975,3} = 3.182, CI half-width t s / sqrt n):
  //  smith mu 100 {0.2, 0.3, 0.4, 0.9}: mean 0.45, s = sqrt(0.29 / 3) = 0.3109, h = 3.182 s / 2 = 0.4947;
  //    A over seeds 1-3 {0.2, 0.3, 0.4}: mean 0.3, s 0.1, h = 4.303 x 0.1 / sqrt 3 = 0.2484.
  //  srpt mu 100 {0.25, 0.2, 0.46, 0.1}: mean 0.2525, s 0.1517, h 0.2414.
  //  srpt mu 200 {0.10, 0.22, 0.28}: mean 0.2, s = sqrt(0.0168 / 2) = 0.0917, h 0.2277.
  // Printed to 4 decimals, so these strings are exact.
  const std::string csv = GridCsv(t);
  std::istringstream in(csv);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 5u) << csv;
  EXPECT_EQ(
      rows[0],
      "network.downlink.mu_ms,mode,runs,completed,completion_rate,rms_overall_mean_m,rms_overall_std_m,"
      "rms_overall_ci95_m,rms_A_n,rms_A_mean_m,rms_A_std_m,rms_A_ci95_m,collisions,runs_with_collisions,"
      "red_light_violations,hard_brakes,aeb_activations,min_ttc_s");
  EXPECT_EQ(rows[1], "100,smith,4,3,0.7500,0.4500,0.3109,0.4947,3,0.3000,0.1000,0.2484,2,1,0,0,0,1.250");
  EXPECT_EQ(rows[2], "100,srpt,4,4,1.0000,0.2525,0.1517,0.2414,4,0.2525,0.1517,0.2414,0,0,0,0,0,");
  EXPECT_EQ(rows[3], "200,smith,3,3,1.0000,0.3000,0.1000,0.2484,3,0.3000,0.1000,0.2484,0,0,0,0,0,");
  EXPECT_EQ(rows[4], "200,srpt,3,3,1.0000,0.2000,0.0917,0.2277,3,0.2000,0.0917,0.2277,0,0,1,0,0,");

  // Paired srpt - smith over the seeds where both completed:
  //  mu 100, seeds 1-3 (smith seed 4 did not complete): {+0.05, -0.10, +0.06}: mean 0.0033,
  //    s 0.0896, h 0.2227: the CI [-0.219, 0.226] holds 0, not marked.
  //  mu 200: {-0.10, -0.08, -0.12}: mean -0.1, s 0.02, h = 4.303 x 0.02 / sqrt 3 = 0.0497:
  //    the CI [-0.150, -0.050] excludes 0, marked.
  ASSERT_EQ(t.cells.size(), 2u);
  EXPECT_FALSE(t.cells[0].srpt_minus_smith.ci_excludes_zero);
  EXPECT_TRUE(t.cells[1].srpt_minus_smith.ci_excludes_zero);
  EXPECT_NEAR(t.cells[1].srpt_minus_smith.overall.ci95_high, -0.1 + 4.303 * 0.02 / std::sqrt(3.0), 1e-9);
  EXPECT_EQ(
      GridPairedCsv(t),
      "network.downlink.mu_ms,pairs,srpt_minus_smith_rms_overall_mean_m,srpt_minus_smith_rms_overall_std_m,"
      "srpt_minus_smith_rms_overall_ci95_m,ci95_excludes_0\n"
      "100,3,0.0033,0.0896,0.2227,0\n"
      "200,3,-0.1000,0.0200,0.0497,1\n");

  // The files, twice: the same bytes.
  WriteGridResults(t, out_);
  auto read = [](const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  };
  const std::vector<std::string> files = {"grid.csv",
                                          "grid_paired.csv",
                                          "map_rms_smith.png",
                                          "map_rms_srpt.png",
                                          "map_completed_smith.png",
                                          "map_completed_srpt.png",
                                          "map_rms_srpt_minus_smith.png"};
  std::vector<std::string> first;
  for (const auto& f : files) first.push_back(read(out_ / f));
  WriteGridResults(t, out_);
  for (std::size_t i = 0; i < files.size(); ++i) {
    EXPECT_FALSE(first[i].empty()) << files[i];
    EXPECT_EQ(read(out_ / files[i]), first[i]) << files[i];
  }
}

TEST(SweepProgress, DurationsEtaAndBar) {
  EXPECT_EQ(FormatDuration(9.4), "9s");
  EXPECT_EQ(FormatDuration(62), "1m02s");
  EXPECT_EQ(FormatDuration(7500), "2h05m");
  EXPECT_EQ(FormatDuration(std::nan("")), "?");
  EXPECT_TRUE(std::isnan(EtaSeconds(0, 10, 5.0)));
  EXPECT_DOUBLE_EQ(EtaSeconds(4, 6, 20.0), 30.0);  // 5 s per finished run, 6 to go
  EXPECT_EQ(ProgressBar(3, 12, 62, 145, 12), "[###---------] 3/12 runs  elapsed 1m02s  ETA 2m25s");
  EXPECT_EQ(ProgressBar(0, 4, 0, std::nan(""), 4), "[----] 0/4 runs  elapsed 0s  ETA ?");
}

}  // namespace
}  // namespace teleopsim::sim

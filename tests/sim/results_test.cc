// Result files (src/sim/results.h) with the safety record: metrics.json "safety", the new
// trajectory.csv columns (no value written as ""), the summary.md safety table, and the
// readers taking all of it back. A default World: no sections, no reference.
#include "src/sim/results.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace teleopsim::sim {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

std::string ReadText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

RunResult SafetyRun() {
  RunResult r;
  r.mode = Mode::kSrpt;
  r.outcome = Outcome::kFinished;
  r.completed = true;
  r.speed_kmh = 36;
  for (int i = 0; i < 4; ++i) {
    TrajectorySample q;
    q.t_s = 0.01 * (i + 1);
    q.s_m = 0.1 * (i + 1);
    q.speed_mps = 10;
    q.ax_mps2 = -1.25 * i;
    q.cmd_speed_mps = 10;
    if (i >= 2) {  // a leader from the third sample on, closing on the fourth
      q.gap_m = 12.5;
      q.leader_speed_mps = 8;
      q.headway_s = 1.25;
    }
    if (i == 3) q.ttc_s = 6.25;
    if (i == 1) {
      q.signal_state = 'r';
      q.signal_distance_m = 30.5;
    }
    r.trajectory.push_back(q);
  }
  r.events.push_back(Event{0.02, 0.2, 1, 2, "collision", "car.1 at (1, 2)", "car.1", "other_ran_into_ego"});
  r.events.push_back(Event{0.03, 0.3, 1, 2, "aeb", "", "", ""});
  r.safety = ComputeSafety(r.trajectory, r.events, 0.0);
  return r;
}

class ResultsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("teleopsim_results_test_" + std::string(info->name()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ResultsTest, SafetyIsWrittenPerModeAndReadBack) {
  const World world;
  const RunResult run = SafetyRun();
  WriteResults(world, {run}, dir_.string());
  const ordered_json j = ordered_json::parse(ReadText(dir_ / "srpt" / "metrics.json"));
  const auto& s = j.at("safety");
  EXPECT_EQ(s.at("min_ttc_s").get<double>(), 6.25);
  EXPECT_EQ(s.at("time_ttc_below_1_5_s").get<double>(), 0.0);
  EXPECT_EQ(s.at("min_time_headway_s").get<double>(), 1.25);
  EXPECT_EQ(s.at("aeb_activations").get<int>(), 1);
  ASSERT_EQ(s.at("collisions").size(), 1u);
  EXPECT_EQ(s.at("collisions")[0].at("role").get<std::string>(), "other_ran_into_ego");
  EXPECT_EQ(j.at("events")[0].at("other_id").get<std::string>(), "car.1");
  // trip 0.04 s, 0.4 m: 10 m/s.
  EXPECT_EQ(s.at("mean_speed_mps").get<double>(), 10.0);
  // The same object under summary.json's mode entry.
  const ordered_json sum = ordered_json::parse(ReadText(dir_ / "summary.json"));
  EXPECT_EQ(sum.at("modes").at("srpt").at("safety"), s);
  // The safety table in summary.md.
  const std::string md = ReadText(dir_ / "summary.md");
  EXPECT_NE(md.find("## Safety"), std::string::npos);
  EXPECT_NE(md.find("| srpt | 0.0 | 36.0 | 6.25 | 0.00 | 1.25 | 0 | 0 | 1 | 0 | 1 (1 other_ran_into_ego) |"),
            std::string::npos)
      << md;

  const auto back = LoadRunResult(world, dir_.string(), Mode::kSrpt);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->safety.min_ttc_s, 6.25);
  EXPECT_EQ(back->safety.aeb_activations, 1);
  ASSERT_EQ(back->safety.collisions.size(), 1u);
  EXPECT_EQ(back->safety.collisions[0].other_id, "car.1");
  EXPECT_EQ(back->events[0].role, "other_ran_into_ego");
  ASSERT_EQ(back->trajectory.size(), 4u);
  const TrajectorySample& q1 = back->trajectory[1];
  EXPECT_EQ(q1.signal_state, 'r');
  EXPECT_EQ(q1.signal_distance_m, 30.5);
  EXPECT_TRUE(std::isnan(q1.gap_m));
  EXPECT_TRUE(std::isnan(q1.ttc_s));
  const TrajectorySample& q3 = back->trajectory[3];
  EXPECT_EQ(q3.signal_state, '-');
  EXPECT_EQ(q3.gap_m, 12.5);
  EXPECT_EQ(q3.leader_speed_mps, 8.0);
  EXPECT_EQ(q3.ttc_s, 6.25);
  EXPECT_EQ(q3.ax_mps2, -3.75);
}

TEST_F(ResultsTest, TrajectoryCsvKeepsTheOldColumnsFirstAndWritesNoValueAsEmpty) {
  const World world;
  WriteResults(world, {SafetyRun()}, dir_.string());
  std::istringstream csv(ReadText(dir_ / "srpt" / "trajectory.csv"));
  std::string header, row0;
  std::getline(csv, header);
  std::getline(csv, row0);
  EXPECT_EQ(header.rfind(
                "t_s,s_m,x_m,y_m,yaw_rad,speed_mps,lateral_m,steer_rad,steer_rate_radps,ay_mps2,section,", 0),
            0u);
  EXPECT_NE(header.find(",ttc_s,headway_s,signal_state,signal_distance_m"), std::string::npos);
  // First sample: no leader, no signal: gap, leader speed, TTC, headway, signal empty.
  EXPECT_EQ(row0,
            "0.010,0.100,0.000,0.000,0.00000,10.0000,0.0000,0.00000,0.00000,0.0000,,0.0000,10.0000,,,,,,");
}

TEST_F(ResultsTest, MetricsWithoutSafetyStillParse) {
  // A metrics.json from before the safety record: parsed, safety at its defaults.
  ordered_json j = ModeMetricsJson(World{}, SafetyRun());
  j.erase("safety");
  const auto r = ParseModeMetrics(j, Mode::kSrpt);
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(std::isnan(r->safety.min_ttc_s));
  EXPECT_EQ(r->safety.aeb_activations, 0);
}

}  // namespace
}  // namespace teleopsim::sim

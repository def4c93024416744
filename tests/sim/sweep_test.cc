// Sweep aggregation (src/sim/sweep.h) on small synthetic result directories: summary.json
// files written with the run's own writer (ModeMetricsJson), read back with LoadSummary.
#include "src/sim/sweep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "src/sim/results.h"

namespace teleopsim::sim {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

// Per section: (rms, covered, complete).
struct Sec {
  std::string id;
  double rms, covered;
  bool complete;
};

RunResult MakeRun(Mode mode, bool completed, double overall_rms, const std::vector<Sec>& secs) {
  RunResult r;
  r.mode = mode;
  r.completed = completed;
  r.outcome = completed ? Outcome::kFinished : Outcome::kLeftRoad;
  r.speed_kmh = 20;
  r.sim_s = 60;
  r.wall_s = 3;
  r.overall.rms_lateral_m = overall_rms;
  r.overall.covered_m = 700;
  for (const auto& s : secs) {
    SectionResult sr;
    sr.range.id = s.id;
    sr.range.name = "section " + s.id;
    sr.metrics.rms_lateral_m = s.rms;
    sr.metrics.covered_m = s.covered;
    sr.metrics.complete = s.complete;
    r.sections.push_back(sr);
  }
  return r;
}

void WriteText(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

// DIR/summary.json as `teleopsim run` writes it (modes in the order given).
void WriteSummary(const fs::path& dir, const std::vector<RunResult>& runs) {
  const World world;  // ModeMetricsJson reads nothing from it
  ordered_json j;
  j["scenario"] = "synthetic";
  ordered_json modes = ordered_json::object();
  for (const auto& r : runs) modes[ModeName(r.mode)] = ModeMetricsJson(world, r);
  j["modes"] = modes;
  WriteText(dir / "summary.json", j.dump(2) + "\n");
}

class SweepTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    out_ = fs::temp_directory_path() / ("teleopsim_sweep_test_" + std::string(info->name()));
    fs::remove_all(out_);
  }
  void TearDown() override { fs::remove_all(out_); }

  // Seeds 1-3 of smith and srpt on sections A and B (the numbers the expectations work out),
  // under OUT/label/.
  void WriteThreeSeeds(const std::string& label) {
    WriteSummary(SweepRunDir(out_, label, 1),
                 {MakeRun(Mode::kSmith, true, 0.2, {{"A", 0.10, 50, true}, {"B", 0.40, 50, true}}),
                  MakeRun(Mode::kSrpt, true, 0.1, {{"A", 0.05, 50, true}, {"B", 0.30, 50, true}})});
    WriteSummary(SweepRunDir(out_, label, 2),
                 {MakeRun(Mode::kSmith, true, 0.3, {{"A", 0.20, 50, true}, {"B", 0.60, 50, true}}),
                  MakeRun(Mode::kSrpt, false, 0.2, {{"A", 0.25, 50, true}, {"B", 0.70, 50, true}})});
    // Seed 3: smith never reaches B (not in its statistics), srpt drives part of it.
    WriteSummary(SweepRunDir(out_, label, 3),
                 {MakeRun(Mode::kSmith, false, 0.4, {{"A", 0.30, 50, true}, {"B", 0.0, 0, false}}),
                  MakeRun(Mode::kSrpt, false, 0.3, {{"A", 0.15, 50, true}, {"B", 0.50, 20, false}})});
  }

  fs::path out_;
};

TEST_F(SweepTest, StatisticsOverSeedsSkippingUnreadableRuns) {
  WriteThreeSeeds("");
  // Seed 4 never ran; seed 5 is not JSON; seed 6 lacks a metric: none of them counts.
  WriteText(SweepRunDir(out_, "", 5) / "summary.json", "{\"modes\": {\"smith\": ");
  WriteSummary(SweepRunDir(out_, "", 6), {MakeRun(Mode::kSmith, true, 9.9, {{"A", 9.9, 50, true}})});
  {
    const fs::path p = SweepRunDir(out_, "", 6) / "summary.json";
    std::ifstream in(p);
    ordered_json j = ordered_json::parse(in);
    j["modes"]["smith"].erase("overall_rms_lateral_m");
    std::ofstream(p) << j.dump(2);
  }
  const SweepAggregate a = AggregateSweep({{"", {}}}, {1, 2, 3, 4, 5, 6}, out_);

  // smith A {0.10, 0.20, 0.30}: mean 0.2, std 0.1, CI 0.2 -+ t(2) 0.1 / sqrt 3 = 4.303 x 0.05774
  // = 0.2484 -> [-0.048, 0.448]. smith B {0.40, 0.60} (seed 3 did not cover it): mean 0.5,
  // std 0.1414, CI 0.5 -+ 12.706 x 0.1 -> [-0.771, 1.771]. srpt A {0.05, 0.25, 0.15} ->
  // 0.15 -+ 0.2484; srpt B {0.30, 0.70, 0.50} (partly covered counts) -> 0.5 -+ 4.303 x 0.2 /
  // sqrt 3 = 0.4969. Overall: smith {0.2, 0.3, 0.4}, srpt {0.1, 0.2, 0.3}.
  // SRPT below Smith where both completed: A in seeds 1 and 3 of 3; B in seed 1 of 1, 2.
  EXPECT_EQ(
      a.markdown,
      "\n## all runs (3 seeds)\n\n"
      "RMS lateral deviation [m]: mean +- std [95 % CI]\n\n"
      "| mode | completed | A | B | overall |\n"
      "|---|---|---|---|---|\n"
      "| smith | 2/3 | 0.200 +- 0.100 [-0.048, 0.448] | 0.500 +- 0.141 [-0.771, 1.771] | 0.300 +- 0.100 |\n"
      "| srpt | 1/3 | 0.150 +- 0.100 [-0.098, 0.398] | 0.500 +- 0.200 [0.003, 0.997] | 0.200 +- 0.100 |\n"
      "\nSRPT below Smith (runs where both completed the section): A 2/3; B 1/2;\n");

  const ordered_json& j = a.json;
  EXPECT_EQ(j["seeds"], ordered_json({1, 2, 3, 4, 5, 6}));
  ASSERT_EQ(j["groups"].size(), 1u);
  const ordered_json& g = j["groups"][0];
  EXPECT_FALSE(g.contains("vary"));
  EXPECT_EQ(g["runs"], 3);
  const ordered_json& b = g["modes"]["smith"]["sections"][1];
  EXPECT_EQ(b["id"], "B");
  EXPECT_EQ(b["n"], 2);
  EXPECT_DOUBLE_EQ(b["mean_rms_lateral_m"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(b["std_rms_lateral_m"].get<double>(), 0.1414);
  EXPECT_DOUBLE_EQ(b["ci95_low_m"].get<double>(), -0.7706);
  EXPECT_DOUBLE_EQ(b["ci95_high_m"].get<double>(), 1.7706);
  EXPECT_EQ(g["modes"]["srpt"]["completed"], 1);
  EXPECT_EQ(g["modes"]["srpt"]["overall"]["n"], 3);
  EXPECT_EQ(g["srpt_beats_smith"]["A"], ordered_json({{"srpt_better", 2}, {"compared", 3}}));
  EXPECT_EQ(g["srpt_beats_smith"]["B"], ordered_json({{"srpt_better", 1}, {"compared", 2}}));

  // Bars: one group per section, one bar per mode, error = CI half-width.
  EXPECT_EQ(a.bar_modes, (std::vector<std::string>{"smith", "srpt"}));
  ASSERT_EQ(a.bars.size(), 2u);
  EXPECT_EQ(a.bars[0].section, "A");
  EXPECT_NEAR(a.bars[0].values[0], 0.2, 1e-12);
  EXPECT_NEAR(a.bars[0].errors[0], 4.303 * 0.1 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(a.bars[1].errors[0], 12.706 * std::sqrt(0.02) / std::sqrt(2.0), 1e-12);
}

TEST_F(SweepTest, GridPointsAreSeparateGroupsAndTheBarsShowTheFirst) {
  WriteThreeSeeds("speed_kmh=12");
  // The second point: one seed, srpt written before nodelay (the file's order is kept).
  WriteSummary(SweepRunDir(out_, "speed_kmh=20", 1),
               {MakeRun(Mode::kSrpt, true, 0.5, {{"A", 0.5, 50, true}}),
                MakeRun(Mode::kNoDelay, true, 0.1, {{"A", 0.1, 50, true}})});
  const SweepAggregate a = AggregateSweep(
      {{"speed_kmh=12", {{"speed_kmh", "12"}}}, {"speed_kmh=20", {{"speed_kmh", "20"}}}}, {1, 2, 3}, out_);
  ASSERT_EQ(a.json["groups"].size(), 2u);
  EXPECT_EQ(a.json["groups"][0]["vary"], "speed_kmh=12");
  EXPECT_EQ(a.json["groups"][0]["runs"], 3);
  const ordered_json& g = a.json["groups"][1];
  EXPECT_EQ(g["vary"], "speed_kmh=20");
  EXPECT_EQ(g["runs"], 1);
  std::vector<std::string> order;
  for (const auto& [mode, m] : g["modes"].items()) order.push_back(mode);
  EXPECT_EQ(order, (std::vector<std::string>{"srpt", "nodelay"}));
  EXPECT_FALSE(g.contains("srpt_beats_smith"));  // no smith at this point
  // A single seed: the CI collapses to the mean, the bar gets no error bar (n = 1).
  EXPECT_EQ(g["modes"]["srpt"]["sections"][0]["ci95_low_m"], 0.5);
  EXPECT_NE(a.markdown.find("\n## speed_kmh=20 (1 seeds)\n"), std::string::npos);
  EXPECT_NE(a.markdown.find("| srpt | 1/1 | 0.500 +- 0.000 [0.500, 0.500] | 0.500 +- 0.000 |\n"),
            std::string::npos);
  EXPECT_EQ(a.bar_modes, (std::vector<std::string>{"smith", "srpt"}));  // the first point's
}

TEST_F(SweepTest, WritesJsonMarkdownAndChart) {
  WriteThreeSeeds("");
  const SweepAggregate a = AggregateSweep({{"", {}}}, {1, 2, 3}, out_);
  WriteSweepResults(a, "scenarios/x.yaml", out_);
  std::ifstream js(out_ / "sweep.json");
  const ordered_json j = ordered_json::parse(js);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"seeds", "groups", "scenario"}));
  EXPECT_EQ(j["scenario"], "scenarios/x.yaml");
  std::ifstream md(out_ / "sweep.md");
  std::stringstream ss;
  ss << md.rdbuf();
  EXPECT_EQ(ss.str(), "# Sweep of scenarios/x.yaml\n" + a.markdown);
  EXPECT_GT(fs::file_size(out_ / "rms_by_section.png"), 1000u);
}

TEST_F(SweepTest, LoadSummaryReadsWhatTheRunWrote) {
  const RunResult smith = MakeRun(Mode::kSmith, false, 0.25, {{"A", 0.125, 42.5, false}});
  WriteSummary(out_, {smith});
  const auto runs = LoadSummary(out_.string());
  ASSERT_TRUE(runs.has_value());
  ASSERT_EQ(runs->size(), 1u);
  const RunResult& r = (*runs)[0];
  EXPECT_EQ(r.mode, Mode::kSmith);
  EXPECT_FALSE(r.completed);
  EXPECT_EQ(r.outcome, Outcome::kLeftRoad);
  EXPECT_DOUBLE_EQ(r.overall.rms_lateral_m, 0.25);
  ASSERT_EQ(r.sections.size(), 1u);
  EXPECT_EQ(r.sections[0].range.id, "A");
  EXPECT_EQ(r.sections[0].range.name, "section A");
  EXPECT_DOUBLE_EQ(r.sections[0].metrics.rms_lateral_m, 0.125);
  EXPECT_DOUBLE_EQ(r.sections[0].metrics.covered_m, 42.5);
  EXPECT_FALSE(r.sections[0].metrics.complete);
  // An unknown mode makes the file unreadable rather than silently dropping the mode.
  WriteText(out_ / "summary.json", "{\"modes\": {\"warp\": {}}}");
  EXPECT_FALSE(LoadSummary(out_.string()).has_value());
  EXPECT_FALSE(LoadSummary((out_ / "missing").string()).has_value());
}

}  // namespace
}  // namespace teleopsim::sim

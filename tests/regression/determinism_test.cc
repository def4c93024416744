// Issue 6, "Determinism": the same scenario and seed give byte-identical summary.json apart
// from the wall-time fields (wall_s, real_time_factor, time_breakdown_s and the nmpc block's
// *_ms solve times), and identical trajectories; a different seed gives different delay
// draws and so different delayed/smith metrics.
//
// Shortened paper track (ego.end_m) so that the suite stays quick: nodelay, delayed and smith
// over A (5..160 m), srpt over the first half of the double lane change (250..290 m). Runs
// are made fresh, never from the regression run cache.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "src/sim/results.h"
#include "src/sim/scenario.h"
#include "src/sim/simulation.h"

namespace teleopsim::sim {
namespace {

std::string Scenario() { return std::string(TELEOPSIM_SOURCE_DIR) + "/scenarios/paper_track.yaml"; }

// Removes the fields that measure the machine, not the simulation.
void StripWallTime(nlohmann::ordered_json& j, bool in_nmpc = false) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end();) {
      const std::string& k = it.key();
      const bool ms = in_nmpc && k.size() > 3 && k.compare(k.size() - 3, 3, "_ms") == 0;
      if (k == "wall_s" || k == "real_time_factor" || k == "time_breakdown_s" || ms) {
        it = j.erase(it);
      } else {
        StripWallTime(it.value(), in_nmpc || k == "nmpc");
        ++it;
      }
    }
  } else if (j.is_array()) {
    for (auto& e : j) StripWallTime(e, in_nmpc);
  }
}

struct Batch {
  std::string summary;  // stripped summary.json text
  std::vector<RunResult> runs;
};

Batch RunBatch(double start_m, double end_m, std::uint64_t seed, const std::vector<Mode>& modes) {
  sim::Scenario sc = LoadScenario(Scenario());
  sc.start_m = start_m;
  sc.end_m = end_m;
  sc.seed = seed;
  const World world = BuildWorld(sc);
  Batch b;
  RunOptions opt;
  opt.quiet = true;
  for (Mode m : modes) b.runs.push_back(RunMode(world, m, opt));
  nlohmann::ordered_json j = SummaryJson(world, b.runs);
  StripWallTime(j);
  b.summary = j.dump(2);
  return b;
}

// Bitwise: every recorded sample of the plant state equal, not merely close.
void ExpectSameTrajectory(const RunResult& a, const RunResult& b) {
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size()) << ModeName(a.mode);
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    const auto& p = a.trajectory[i];
    const auto& q = b.trajectory[i];
    ASSERT_TRUE(p.t_s == q.t_s && p.x_m == q.x_m && p.y_m == q.y_m && p.yaw_rad == q.yaw_rad &&
                p.speed_mps == q.speed_mps && p.steer_rad == q.steer_rad && p.lateral_m == q.lateral_m)
        << ModeName(a.mode) << " sample " << i << " at t = " << p.t_s;
  }
}

const std::vector<Mode> kStationModes = {Mode::kNoDelay, Mode::kDelayed, Mode::kSmith};

TEST(Determinism, SameSeedGivesIdenticalSummaryAndTrajectories) {
  const Batch a = RunBatch(5.0, 160.0, 1, kStationModes);
  const Batch b = RunBatch(5.0, 160.0, 1, kStationModes);
  EXPECT_EQ(a.summary, b.summary);
  for (std::size_t i = 0; i < a.runs.size(); ++i) ExpectSameTrajectory(a.runs[i], b.runs[i]);
  // The stripped text still carries the metrics (guard against stripping everything).
  EXPECT_NE(a.summary.find("rms_lateral_m"), std::string::npos);
  EXPECT_NE(a.summary.find("\"seed\": 1"), std::string::npos);
}

TEST(Determinism, SrptSameSeedGivesIdenticalSummaryAndTrajectory) {
  const Batch a = RunBatch(250.0, 290.0, 1, {Mode::kSrpt});
  const Batch b = RunBatch(250.0, 290.0, 1, {Mode::kSrpt});
  EXPECT_EQ(a.summary, b.summary);
  ExpectSameTrajectory(a.runs[0], b.runs[0]);
  ASSERT_TRUE(a.runs[0].nmpc.has_value());
  EXPECT_GT(a.runs[0].nmpc->solves, 300);                           // 50 Hz over ~7 s: the NMPC really ran
  EXPECT_NE(a.summary.find("mean_iterations"), std::string::npos);  // nmpc counts kept
}

// A different seed draws different downlink delays (GEV), so the delayed and smith loops see
// different frames and steer differently: their overall RMS differs, and the recorded lateral
// deviation differs somewhere by more than 0.05 mm (far above floating-point noise; measured
// over A: delayed 3.2 mm, smith 0.21 mm; the smith RMS changes by only 0.04 mm, the predictor
// compensates most of the delay difference, so the RMS alone is a weak witness). nodelay's
// link has zero delay (no random draw) and must not change.
double MaxLateralDifference(const RunResult& a, const RunResult& b) {
  double d = 0;
  for (std::size_t i = 0; i < std::min(a.trajectory.size(), b.trajectory.size()); ++i)
    d = std::max(d, std::abs(a.trajectory[i].lateral_m - b.trajectory[i].lateral_m));
  return d;
}

TEST(Determinism, DifferentSeedGivesDifferentDelayedAndSmithMetrics) {
  const Batch s1 = RunBatch(5.0, 160.0, 1, kStationModes);
  const Batch s2 = RunBatch(5.0, 160.0, 2, kStationModes);
  EXPECT_NE(s1.summary, s2.summary);
  EXPECT_EQ(s1.runs[0].overall.rms_lateral_m, s2.runs[0].overall.rms_lateral_m);  // nodelay
  EXPECT_EQ(MaxLateralDifference(s1.runs[0], s2.runs[0]), 0.0);
  for (std::size_t i = 1; i < 3; ++i) {
    const char* m = ModeName(s1.runs[i].mode);
    EXPECT_NE(s1.runs[i].overall.rms_lateral_m, s2.runs[i].overall.rms_lateral_m) << m;
    const double d = MaxLateralDifference(s1.runs[i], s2.runs[i]);
    std::printf("%s: seed 1 vs 2 over A: RMS %.5f / %.5f m, max lateral difference %.5f m\n", m,
                s1.runs[i].overall.rms_lateral_m, s2.runs[i].overall.rms_lateral_m, d);
    EXPECT_GT(d, 5e-5) << m;
  }
}

}  // namespace
}  // namespace teleopsim::sim

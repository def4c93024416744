// The stability map's bisection (src/sim/stability_map.h) against drivability functions with a
// known edge, its outside-the-range verdicts, its reading of run directories, and the chart.
#include "src/sim/stability_map.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "src/render/stability_plot.h"

namespace teleopsim::sim {
namespace {
namespace fs = std::filesystem;

StabilityConfig Config() {
  StabilityConfig c;
  c.mu_lo_ms = 32;
  c.mu_hi_ms = 1500;
  c.tolerance_ms = 10;
  c.seeds = {1, 2, 3};
  return c;
}

// Drives the search to its end with `completion(mu)`; returns the number of evaluations.
int Search(const StabilityConfig& c, StabilitySearch& s, const std::function<double(double)>& completion) {
  int n = 0;
  for (auto next = s.Next(c); !next.empty(); next = s.Next(c))
    for (double mu : next) {
      s.Record(c, mu, completion(mu));
      ++n;
    }
  return n;
}

TEST(StabilitySearch, BracketsTheEdgeWithinTheTolerance) {
  const StabilityConfig c = Config();
  StabilitySearch s;
  // All seeds finish up to mu = 437 ms, two of three up to 600, none beyond.
  const int n = Search(c, s, [](double mu) { return mu <= 437 ? 1.0 : mu <= 600 ? 2.0 / 3 : 0.0; });
  ASSERT_TRUE(s.Done(c));
  EXPECT_FALSE(s.below_range);
  EXPECT_FALSE(s.above_range);
  ASSERT_TRUE(s.drivable_mu && s.failed_mu);
  EXPECT_LE(*s.drivable_mu, 437.0);
  EXPECT_GT(*s.failed_mu, 437.0);
  EXPECT_LE(*s.failed_mu - *s.drivable_mu, 10.0);
  // Both ends, then halving 1468 ms down to <= 10 ms: ceil(log2(146.8)) = 8 midpoints.
  EXPECT_EQ(n, 2 + 8);
}

TEST(StabilitySearch, MajorityCriterionMovesTheEdge) {
  StabilityConfig c = Config();
  c.min_completion = 0.5;
  StabilitySearch s;
  Search(c, s, [](double mu) { return mu <= 437 ? 1.0 : mu <= 600 ? 2.0 / 3 : 0.0; });
  EXPECT_GT(*s.failed_mu, 600.0);
  EXPECT_LE(*s.drivable_mu, 600.0);
}

TEST(StabilitySearch, OutsideTheRangeIsStatedNotGuessed) {
  const StabilityConfig c = Config();
  StabilitySearch never, always;
  never.speed_kmh = always.speed_kmh = "20";
  never.mode = always.mode = "delayed";
  EXPECT_EQ(Search(c, never, [](double) { return 0.0; }), 2);
  EXPECT_TRUE(never.below_range);
  EXPECT_EQ(Search(c, always, [](double) { return 1.0; }), 2);
  EXPECT_TRUE(always.above_range);
  const auto j = StabilityJson(c, {never, always});
  EXPECT_EQ(j["results"][0]["status"], "below_range");
  EXPECT_TRUE(j["results"][0]["critical_mean_delay_ms"].is_null());
  EXPECT_EQ(j["results"][1]["status"], "above_range");
}

TEST(StabilitySearch, MeanDelayIsTheGevMean) {
  // The paper's law: mean = mu + 9 (Gamma(0.71) - 1) / 0.29 = mu + 8.767 ms (docs/delay.md).
  EXPECT_NEAR(StabilityMeanDelayMs(Config(), 200.0), 208.767, 0.001);
  EXPECT_EQ(StabilityMuLabel(437.0), "437");
  EXPECT_EQ(StabilityMuLabel(437.25), "437.2");  // %.1f, round half to even of the binary value
}

TEST(StabilitySearch, CompletionFromRunDirectories) {
  const fs::path dir = fs::temp_directory_path() / ("teleopsim_stability_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const SweepPoint p = StabilityPoint("20", 250.0);
  EXPECT_EQ(p.label, "speed_kmh=20,network.downlink.mu_ms=250");
  const std::vector<long long> seeds = {1, 2};
  EXPECT_FALSE(StabilityCompletion(dir, p, seeds, "smith").has_value());  // nothing run yet
  const char* outcomes[] = {"finished", "left_road"};
  for (int k = 0; k < 2; ++k) {
    const fs::path run = SweepRunDir(dir, p.label, seeds[k]);
    fs::create_directories(run / "smith");
    std::ofstream(run / "summary.json") << "{}";
    std::ofstream(run / "smith" / "metrics.json") << "{\"outcome\": \"" << outcomes[k] << "\"}";
  }
  const auto rate = StabilityCompletion(dir, p, seeds, "smith");
  ASSERT_TRUE(rate.has_value());
  EXPECT_DOUBLE_EQ(*rate, 0.5);
  fs::remove_all(dir);
}

TEST(StabilityChart, DrawsEveryKindOfPoint) {
  render::StabilityChart ch;
  ch.title = "t";
  ch.range_lo_ms = 40;
  ch.range_hi_ms = 1500;
  render::StabilitySeries s;
  s.mode = "smith";
  s.points.push_back({10, render::StabilityPoint::Kind::kAboveRange, 0, 0, 0});
  s.points.push_back({20, render::StabilityPoint::Kind::kFound, 600, 595, 605});
  s.points.push_back({30, render::StabilityPoint::Kind::kBelowRange, 0, 0, 0});
  ch.series.push_back(s);
  ch.operating_speed_kmh = 20;
  ch.operating_delay_ms = 208.8;
  const cv::Mat a = render::DrawStabilityChart(ch), b = render::DrawStabilityChart(ch);
  EXPECT_EQ(a.cols, 1400);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);  // deterministic
  ch.series[0].points[1].value_ms = 900;         // the dot moves: the picture changes
  EXPECT_GT(cv::norm(a, render::DrawStabilityChart(ch), cv::NORM_L1), 0.0);
}

}  // namespace
}  // namespace teleopsim::sim

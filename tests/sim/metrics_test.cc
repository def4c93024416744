// Paper eq. 34 on hand-worked trajectories.
#include "src/sim/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace teleopsim::sim {
namespace {

std::vector<TrajectorySample> Line(const std::vector<std::pair<double, double>>& s_lat) {
  std::vector<TrajectorySample> v;
  for (const auto& [s, lat] : s_lat) {
    TrajectorySample q;
    q.s_m = s;
    q.lateral_m = lat;
    v.push_back(q);
  }
  return v;
}

TEST(Metrics, ConstantOffsetHasThatRms) {
  const auto m = ComputeRangeMetrics(Line({{0, 0.3}, {50, 0.3}, {100, 0.3}}), 10, 90);
  EXPECT_NEAR(m.rms_lateral_m, 0.3, 1e-12);
  EXPECT_NEAR(m.covered_m, 80.0, 1e-12);
  EXPECT_TRUE(m.complete);
}

TEST(Metrics, LinearRampIntegratesExactly) {
  // dY = D / 100 on [0, 100]: RMS = sqrt(1/100 * int_0^100 (D/100)^2 dD) = sqrt(1/3) = 0.57735.
  // Two samples only: the piecewise-linear integral is exact, no discretisation error.
  const auto m = ComputeRangeMetrics(Line({{0, 0}, {100, 1}}), 0, 100);
  EXPECT_NEAR(m.rms_lateral_m, std::sqrt(1.0 / 3.0), 1e-12);
  // Clipped to [50, 100]: int_50^100 (D/100)^2 dD / 50 = (1 - 0.125)/3 / 0.5 = 0.58333.
  const auto half = ComputeRangeMetrics(Line({{0, 0}, {100, 1}}), 50, 100);
  EXPECT_NEAR(half.rms_lateral_m, std::sqrt(0.875 / 1.5), 1e-12);
  EXPECT_NEAR(half.max_abs_lateral_m, 1.0, 1e-12);
}

TEST(Metrics, IntegratesOverDistanceNotTime) {
  // Standing still at D = 20 with a big deviation adds nothing: the integral is over D.
  auto v = Line({{0, 0.1}, {20, 0.1}, {20, 2.0}, {20, 0.1}, {40, 0.1}});
  const auto m = ComputeRangeMetrics(v, 0, 40);
  EXPECT_NEAR(m.rms_lateral_m, 0.1, 1e-12);
  EXPECT_NEAR(m.max_abs_lateral_m, 2.0, 1e-12);  // but the max sees it
}

TEST(Metrics, IncompleteSectionIsFlagged) {
  const auto m = ComputeRangeMetrics(Line({{0, 0.2}, {30, 0.2}}), 0, 100);
  EXPECT_FALSE(m.complete);
  EXPECT_NEAR(m.covered_m, 30.0, 1e-12);
  EXPECT_NEAR(m.rms_lateral_m, 0.2, 1e-12);
}

}  // namespace
}  // namespace teleopsim::sim

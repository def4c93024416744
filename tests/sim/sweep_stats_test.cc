#include "src/sim/sweep_stats.h"

#include <gtest/gtest.h>

#include <cmath>

namespace teleopsim::sim {
namespace {

TEST(SweepStats, HandWorkedSample) {
  // {1, 2, 3, 4, 5}: mean 3, sample std sqrt(2.5) = 1.5811; CI half-width
  // t_{0.975,4} * 1.5811 / sqrt(5) = 2.776 * 0.70711 = 1.9629.
  const auto s = ComputeStats({1, 2, 3, 4, 5});
  EXPECT_EQ(s.n, 5);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_NEAR(s.stddev, std::sqrt(2.5), 1e-12);
  EXPECT_NEAR(s.ci95_high - s.mean, 2.776 * std::sqrt(2.5) / std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(s.mean - s.ci95_low, s.ci95_high - s.mean, 1e-12);
}

TEST(SweepStats, TQuantileApproachesNormal) {
  EXPECT_NEAR(StudentT975(1), 12.706, 1e-9);
  EXPECT_NEAR(StudentT975(30), 2.042, 1e-9);
  // t_{0.975,60} = 2.000 (tables); t_{0.975,120} = 1.980: the approximation within 1e-3.
  EXPECT_NEAR(StudentT975(60), 2.000, 1e-3);
  EXPECT_NEAR(StudentT975(120), 1.980, 1e-3);
}

TEST(SweepStats, SingleValueHasZeroWidth) {
  const auto s = ComputeStats({0.42});
  EXPECT_DOUBLE_EQ(s.mean, 0.42);
  EXPECT_DOUBLE_EQ(s.ci95_low, 0.42);
}

}  // namespace
}  // namespace teleopsim::sim

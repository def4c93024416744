// GEV distribution: analytic statistics, the inverse-CDF sampler and the ML fit.
#include "teleop/gev.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace teleopsim::teleop {
namespace {

const GevParams kPaper{0.29, 200.0, 9.0};  // paper Section II-A, downlink delay [ms]

std::vector<double> Draw(const GevParams& p, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> v(n);
  for (double& x : v) x = SampleGev(p, rng);
  return v;
}

TEST(Gev, AnalyticValuesOfThePaperDistribution) {
  // Hand-worked: lower bound mu - sigma/xi = 200 - 9/0.29 = 168.9655 ms (paper: ~169 ms).
  EXPECT_NEAR(GevLowerBound(kPaper), 168.9655172, 1e-6);
  // Mean mu + sigma (Gamma(0.71) - 1)/xi; Gamma(0.71) = 1.2816...: 208.7671 ms.
  EXPECT_NEAR(GevMean(kPaper), 208.767096, 1e-5);
  // Median mu + sigma ((ln 2)^-0.29 - 1)/0.29 = 203.4803 ms.
  EXPECT_NEAR(GevMedian(kPaper), 203.480299, 1e-5);
  // p99: mu + sigma ((-ln 0.99)^-0.29 - 1)/0.29 = 286.7837 ms.
  EXPECT_NEAR(GevQuantile(kPaper, 0.99), 286.783653, 1e-5);
}

TEST(Gev, QuantileInvertsTheCdf) {
  constexpr double kTol = 1e-12;  // round-off in exp/log chains
  for (const GevParams& p : {kPaper, GevParams{-0.2, 10.0, 2.0}, GevParams{0.0, 5.0, 1.0}})
    for (double prob : {1e-6, 0.01, 0.3, 0.5, 0.9, 0.999999})
      EXPECT_NEAR(GevCdf(p, GevQuantile(p, prob)), prob, kTol);
}

TEST(Gev, GumbelLimitIsContinuous) {
  // xi = 1e-8 differs from Gumbel by ~xi (ln t)^2/2 relative: < 1e-6 ms at sigma = 9.
  const GevParams gumbel{0.0, 200.0, 9.0}, tiny{1e-8, 200.0, 9.0};
  for (double prob : {0.01, 0.5, 0.99}) EXPECT_NEAR(GevQuantile(tiny, prob), GevQuantile(gumbel, prob), 1e-6);
  // Gumbel median mu - sigma ln(ln 2) = 200 + 9 * 0.366513 = 203.29862 ms.
  EXPECT_NEAR(GevMedian(gumbel), 203.298617, 1e-5);
}

TEST(Gev, OpenUniformUsesTheStandardMt19937_64Stream) {
  // The standard fixes mt19937_64: its 10000th output from the default seed is
  // 9981545732273789042 ([rand.predef]); our uniforms are that stream's top 53 bits.
  std::mt19937_64 rng;
  rng.discard(9999);
  std::mt19937_64 copy = rng;
  EXPECT_EQ(copy(), 9981545732273789042ULL);
  const double u = OpenUniform(rng);
  EXPECT_DOUBLE_EQ(u, (static_cast<double>(9981545732273789042ULL >> 11) + 0.5) * 0x1.0p-53);
  EXPECT_GT(u, 0.0);
  EXPECT_LT(u, 1.0);
}

TEST(Gev, SampleMomentsAndQuantilesMatchTheAnalyticOnes) {
  constexpr std::size_t kN = 200'000;
  const std::vector<double> x = Draw(kPaper, kN, 7);
  // Mean: sd = sigma sqrt(Gamma(1-2xi) - Gamma(1-xi)^2)/xi = 21.18 ms, se = sd/sqrt(n) =
  // 0.047 ms; 6 se since the 4th moment is infinite for xi > 1/4 (slow CLT).
  double mean = 0;
  for (double v : x) mean += v / kN;
  EXPECT_NEAR(mean, GevMean(kPaper), 6 * 21.18 / std::sqrt(kN));
  // Quantiles checked in probability space: the fraction of draws <= Q(p) is binomial with
  // sd sqrt(p(1-p)/n); 5 sd.
  for (double p : {0.5, 0.99, 0.999}) {
    const double q = GevQuantile(kPaper, p);
    const double frac =
        static_cast<double>(std::count_if(x.begin(), x.end(), [&](double v) { return v <= q; })) / kN;
    EXPECT_NEAR(frac, p, 5 * std::sqrt(p * (1 - p) / kN)) << "p = " << p;
  }
  // Lower bound: no draw below mu - sigma/xi; the minimum of n draws lies in
  // [Q(0.01/n), Q(10/n)] = [182.66, 184.93] ms with probability 0.99 - e^-10.
  const double mn = *std::min_element(x.begin(), x.end());
  EXPECT_GT(mn, GevLowerBound(kPaper));
  EXPECT_GT(mn, GevQuantile(kPaper, 0.01 / kN));
  EXPECT_LT(mn, GevQuantile(kPaper, 10.0 / kN));
}

TEST(Gev, SameSeedSameDrawsDifferentSeedDifferentDraws) {
  EXPECT_EQ(Draw(kPaper, 1000, 3), Draw(kPaper, 1000, 3));
  EXPECT_NE(Draw(kPaper, 1000, 3), Draw(kPaper, 1000, 4));
}

TEST(Gev, LogPdfIsMinusInfinityOutsideTheSupport) {
  EXPECT_EQ(GevLogPdf(kPaper, 168.0), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(GevCdf(kPaper, 168.0), 0.0);
  // At the mode-free point x = mu: z = 0, t = 1, f = e^-1 / sigma.
  EXPECT_NEAR(GevLogPdf(kPaper, 200.0), -1.0 - std::log(9.0), 1e-12);
}

TEST(GevFit, RecoversThePaperParametersFrom20000Draws) {
  const std::vector<double> x = Draw(kPaper, 20'000, 2024);
  const GevFit fit = FitGev(x);
  // Asymptotic standard errors for this n are ~0.006 (xi), 0.07 ms (mu), 0.06 ms (sigma);
  // the estimate must lie within 4 of its own standard errors of the truth, and the
  // standard errors themselves must be that small.
  EXPECT_LT(fit.se_xi, 0.012);
  EXPECT_LT(fit.se_mu, 0.15);
  EXPECT_LT(fit.se_sigma, 0.15);
  EXPECT_NEAR(fit.params.xi, kPaper.xi, 4 * fit.se_xi);
  EXPECT_NEAR(fit.params.mu, kPaper.mu, 4 * fit.se_mu);
  EXPECT_NEAR(fit.params.sigma, kPaper.sigma, 4 * fit.se_sigma);
  // The MLE is at least as likely as the true parameters (which are feasible).
  EXPECT_LE(fit.neg_log_likelihood, GevNegLogLikelihood(kPaper, x));
  // The start (PWM) is a consistent estimator too: within 0.05 in xi.
  EXPECT_NEAR(fit.pwm_start.xi, kPaper.xi, 0.05);
  // Goodness of fit: sqrt(n) D below the 5 % critical value 1.36 of the Kolmogorov law.
  EXPECT_LT(fit.ks_sqrt_n, 1.36);
  EXPECT_LT(fit.anderson_darling, 2.5);  // 5 % point of A^2 is 2.49 for known parameters
}

TEST(GevFit, GoodnessOfFitRejectsTheWrongDistribution) {
  const std::vector<double> x = Draw(kPaper, 20'000, 5);
  const GevParams gumbel{0.0, 203.0, 12.0};
  // A Gumbel misses the heavy tail: sqrt(n) D far above 1.36, A^2 far above 2.5.
  EXPECT_GT(KolmogorovSmirnov(gumbel, x) * std::sqrt(20'000.0), 3.0);
  EXPECT_GT(AndersonDarling(gumbel, x), 25.0);
}

TEST(GevFit, FitsANegativeShape) {
  const GevParams bounded{-0.2, 50.0, 5.0};
  const GevFit fit = FitGev(Draw(bounded, 20'000, 11));
  EXPECT_NEAR(fit.params.xi, bounded.xi, 4 * fit.se_xi);
  EXPECT_NEAR(fit.params.mu, bounded.mu, 4 * fit.se_mu);
  EXPECT_NEAR(fit.params.sigma, bounded.sigma, 4 * fit.se_sigma);
}

}  // namespace
}  // namespace teleopsim::teleop

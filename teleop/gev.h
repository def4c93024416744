#pragma once
// The generalised extreme value (GEV) distribution of the 4G downlink delay (paper Section
// II-A: GEV(xi = 0.29, mu = 200 ms, sigma = 9 ms) fits the measured image-frame delays), its
// analytic statistics, a portable sampler and a maximum-likelihood fit. Units are whatever
// the caller uses (milliseconds throughout teleopsim). docs/delay.md explains the methods.
//
//   F(x) = exp(-t(x)),  t(x) = (1 + xi z)^(-1/xi),  z = (x - mu) / sigma,  1 + xi z > 0
//   (xi -> 0: the Gumbel limit t(x) = exp(-z)). xi > 0: lower bound mu - sigma/xi, heavy
//   right tail (Frechet type); xi < 0: upper bound mu - sigma/xi.
//   Quantile Q(p) = mu + sigma ((-ln p)^(-xi) - 1) / xi            (inverse CDF)
//   Mean = mu + sigma (Gamma(1 - xi) - 1) / xi   for xi < 1 (infinite for xi >= 1)
#include <cstdint>
#include <random>
#include <vector>

namespace teleopsim::teleop {

struct GevParams {
  double xi = 0.29;    // shape [-]
  double mu = 200.0;   // location
  double sigma = 9.0;  // scale, > 0
};

// |xi| below this is treated as the Gumbel limit: the closed forms divide by xi, and for
// |xi| < 1e-12 the first-order term xi (ln t)^2 / 2 of the series is below 1e-12 relative.
inline constexpr double kGumbelXi = 1e-12;

double GevCdf(const GevParams& p, double x);
double GevQuantile(const GevParams& p, double prob);  // prob in (0, 1)
// Log density; -infinity outside the support.
double GevLogPdf(const GevParams& p, double x);
// Analytic statistics; +-infinity where they do not exist (mean for xi >= 1; lower bound
// for xi <= 0 is -infinity).
double GevMean(const GevParams& p);
double GevLowerBound(const GevParams& p);
double GevMedian(const GevParams& p);

// U in the open interval (0, 1) from the 53 high bits of one mt19937_64 draw:
// U = (floor(bits / 2^11) + 0.5) 2^-53. std::uniform_real_distribution is not specified
// bit-for-bit across standard libraries and may return 0; this is, and cannot.
double OpenUniform(std::mt19937_64& rng);
// One GEV draw by the inverse CDF (std::extreme_value_distribution is Gumbel only).
double SampleGev(const GevParams& p, std::mt19937_64& rng);

// Negative log-likelihood of the data; +infinity if sigma <= 0 or any point lies outside
// the support (the support constraint of the fit).
double GevNegLogLikelihood(const GevParams& p, const std::vector<double>& data);

// Probability-weighted-moment estimate (Hosking, Wallis & Wood 1985, Technometrics 27(3)):
// the fit's starting point. Needs at least 3 points with some spread.
GevParams GevFitPwm(std::vector<double> data);

struct GevFit {
  GevParams params;
  GevParams pwm_start;  // where Nelder-Mead started
  double neg_log_likelihood = 0;
  // Asymptotic standard errors from the inverse of the numerical Hessian of the negative
  // log-likelihood at the optimum (NaN if it is not positive definite).
  double se_xi = 0, se_mu = 0, se_sigma = 0;
  double ks_statistic = 0;      // D = sup |F_n(x) - F(x)|
  double ks_sqrt_n = 0;         // sqrt(n) D (about 1.36 is the 5 % level for known parameters)
  double anderson_darling = 0;  // A^2
  int iterations = 0;           // Nelder-Mead iterations over all restarts
  std::size_t n = 0;
};

// Maximum-likelihood fit: Nelder-Mead on (xi, mu, ln sigma) started from the PWM estimate,
// restarted from the best vertex until the likelihood stops improving. Needs >= 10 points
// with spread (programmer check; the CLI validates user files before calling).
GevFit FitGev(const std::vector<double>& data);

// Goodness of fit of a given distribution to the data (sorted internally).
double KolmogorovSmirnov(const GevParams& p, std::vector<double> data);
double AndersonDarling(const GevParams& p, std::vector<double> data);

}  // namespace teleopsim::teleop

#include "teleop/gev.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "common/errors.h"

namespace teleopsim::teleop {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEulerGamma = 0.57721566490153286;

bool IsGumbel(double xi) { return std::abs(xi) < kGumbelXi; }

// ln t(x) with t = (1 + xi z)^(-1/xi); NaN outside the support.
double LogT(const GevParams& p, double x) {
  const double z = (x - p.mu) / p.sigma;
  if (IsGumbel(p.xi)) return -z;
  const double arg = p.xi * z;
  if (!(arg > -1.0)) return std::numeric_limits<double>::quiet_NaN();
  return -std::log1p(arg) / p.xi;
}

}  // namespace

double GevCdf(const GevParams& p, double x) {
  const double log_t = LogT(p, x);
  if (std::isnan(log_t)) return p.xi > 0 ? 0.0 : 1.0;  // below the lower / above the upper bound
  return std::exp(-std::exp(log_t));
}

double GevQuantile(const GevParams& p, double prob) {
  TELEOPSIM_CHECK(prob > 0.0 && prob < 1.0, "GevQuantile: probability outside (0, 1)");
  const double log_t = std::log(-std::log(prob));  // ln(-ln p)
  // ((-ln p)^(-xi) - 1) / xi = expm1(-xi ln(-ln p)) / xi, accurate for small xi.
  const double w = IsGumbel(p.xi) ? -log_t : std::expm1(-p.xi * log_t) / p.xi;
  return p.mu + p.sigma * w;
}

double GevLogPdf(const GevParams& p, double x) {
  const double log_t = LogT(p, x);
  if (std::isnan(log_t)) return -kInf;
  // f = t^(xi + 1) e^(-t) / sigma
  return -std::log(p.sigma) + (p.xi + 1.0) * log_t - std::exp(log_t);
}

double GevMean(const GevParams& p) {
  if (IsGumbel(p.xi)) return p.mu + p.sigma * kEulerGamma;
  if (p.xi >= 1.0) return kInf;
  return p.mu + p.sigma * (std::tgamma(1.0 - p.xi) - 1.0) / p.xi;
}

double GevLowerBound(const GevParams& p) {
  return p.xi > 0 && !IsGumbel(p.xi) ? p.mu - p.sigma / p.xi : -kInf;
}

double GevMedian(const GevParams& p) { return GevQuantile(p, 0.5); }

double OpenUniform(std::mt19937_64& rng) {
  const std::uint64_t bits = rng() >> 11;  // 53 bits
  return (static_cast<double>(bits) + 0.5) * 0x1.0p-53;
}

double SampleGev(const GevParams& p, std::mt19937_64& rng) { return GevQuantile(p, OpenUniform(rng)); }

double GevNegLogLikelihood(const GevParams& p, const std::vector<double>& data) {
  if (!(p.sigma > 0) || !std::isfinite(p.xi) || !std::isfinite(p.mu)) return kInf;
  double nll = 0;
  for (double x : data) {
    const double lp = GevLogPdf(p, x);
    if (!std::isfinite(lp)) return kInf;  // support constraint 1 + xi (x - mu) / sigma > 0
    nll -= lp;
  }
  return nll;
}

GevParams GevFitPwm(std::vector<double> data) {
  const std::size_t n = data.size();
  TELEOPSIM_CHECK(n >= 3, "GevFitPwm needs at least 3 points");
  std::sort(data.begin(), data.end());
  // Unbiased PWM estimators b_r = (1/n) sum_i [(i-1)...(i-r)] / [(n-1)...(n-r)] x_(i).
  double b0 = 0, b1 = 0, b2 = 0;
  const double nd = static_cast<double>(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double i = static_cast<double>(k);  // i - 1 in 1-based terms
    b0 += data[k];
    b1 += i / (nd - 1.0) * data[k];
    b2 += i * (i - 1.0) / ((nd - 1.0) * (nd - 2.0)) * data[k];
  }
  b0 /= nd;
  b1 /= nd;
  b2 /= nd;
  const double l2 = 2.0 * b1 - b0;
  TELEOPSIM_CHECK(l2 > 0, "GevFitPwm: data without spread");
  // Hosking's shape k = -xi from the L-skewness ratio.
  const double c = (2.0 * b1 - b0) / (3.0 * b2 - b0) - std::log(2.0) / std::log(3.0);
  const double k = 7.8590 * c + 2.9554 * c * c;
  GevParams out;
  if (std::abs(k) < 1e-6) {  // Gumbel: sigma = l2 / ln 2, mu = l1 - gamma_E sigma
    out.xi = 0;
    out.sigma = l2 / std::log(2.0);
    out.mu = b0 - kEulerGamma * out.sigma;
    return out;
  }
  const double g = std::tgamma(1.0 + k);
  out.xi = -k;
  out.sigma = l2 * k / (g * (1.0 - std::pow(2.0, -k)));
  out.mu = b0 + out.sigma * (g - 1.0) / k;
  return out;
}

namespace {

using Vec3 = std::array<double, 3>;  // (xi, mu, ln sigma)

GevParams FromVec(const Vec3& v) { return GevParams{v[0], v[1], std::exp(v[2])}; }

// Nelder-Mead (Lagarias et al. 1998 coefficients: reflection 1, expansion 2, contraction
// 0.5, shrink 0.5). Returns the best vertex; adds the iterations done.
Vec3 NelderMead(const std::vector<double>& data, Vec3 start, const Vec3& step, int max_iter,
                int* iterations) {
  auto f = [&](const Vec3& v) { return GevNegLogLikelihood(FromVec(v), data); };
  std::array<Vec3, 4> x;
  std::array<double, 4> fx;
  x[0] = start;
  for (int i = 0; i < 3; ++i) {
    x[i + 1] = start;
    x[i + 1][i] += step[i];
  }
  for (int i = 0; i < 4; ++i) fx[i] = f(x[i]);
  for (int it = 0; it < max_iter; ++it) {
    std::array<int, 4> order{0, 1, 2, 3};
    std::sort(order.begin(), order.end(), [&](int a, int b) { return fx[a] < fx[b]; });
    std::array<Vec3, 4> xs;
    std::array<double, 4> fs;
    for (int i = 0; i < 4; ++i) {
      xs[i] = x[order[i]];
      fs[i] = fx[order[i]];
    }
    x = xs;
    fx = fs;
    ++*iterations;
    // Converged when the simplex is tiny in every coordinate and the values agree.
    double size = 0;
    for (int i = 1; i < 4; ++i)
      for (int j = 0; j < 3; ++j) size = std::max(size, std::abs(x[i][j] - x[0][j]));
    if (std::isfinite(fx[3]) && fx[3] - fx[0] <= 1e-11 * (1.0 + std::abs(fx[0])) && size < 1e-9) break;
    Vec3 centroid{0, 0, 0};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) centroid[j] += x[i][j] / 3.0;
    auto along = [&](double t) {
      Vec3 v;
      for (int j = 0; j < 3; ++j) v[j] = centroid[j] + t * (x[3][j] - centroid[j]);
      return v;
    };
    const Vec3 xr = along(-1.0);
    const double fr = f(xr);
    if (fr < fx[0]) {
      const Vec3 xe = along(-2.0);
      const double fe = f(xe);
      if (fe < fr) {
        x[3] = xe;
        fx[3] = fe;
      } else {
        x[3] = xr;
        fx[3] = fr;
      }
      continue;
    }
    if (fr < fx[2]) {
      x[3] = xr;
      fx[3] = fr;
      continue;
    }
    const bool outside = fr < fx[3];
    const Vec3 xc = along(outside ? -0.5 : 0.5);
    const double fc = f(xc);
    if (fc < (outside ? fr : fx[3])) {
      x[3] = xc;
      fx[3] = fc;
      continue;
    }
    for (int i = 1; i < 4; ++i) {
      for (int j = 0; j < 3; ++j) x[i][j] = x[0][j] + 0.5 * (x[i][j] - x[0][j]);
      fx[i] = f(x[i]);
    }
  }
  int best = static_cast<int>(std::min_element(fx.begin(), fx.end()) - fx.begin());
  return x[best];
}

}  // namespace

double KolmogorovSmirnov(const GevParams& p, std::vector<double> data) {
  std::sort(data.begin(), data.end());
  const double n = static_cast<double>(data.size());
  double d = 0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const double fi = GevCdf(p, data[i]);
    d = std::max({d, (static_cast<double>(i) + 1.0) / n - fi, fi - static_cast<double>(i) / n});
  }
  return d;
}

double AndersonDarling(const GevParams& p, std::vector<double> data) {
  std::sort(data.begin(), data.end());
  const std::size_t n = data.size();
  // F clamped away from 0 and 1 so a point in the extreme tail gives a large, finite A^2.
  constexpr double kFloor = 1e-300;
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double lo = std::max(GevCdf(p, data[i]), kFloor);
    const double hi = std::max(1.0 - GevCdf(p, data[n - 1 - i]), kFloor);
    sum += (2.0 * static_cast<double>(i) + 1.0) * (std::log(lo) + std::log(hi));
  }
  return -static_cast<double>(n) - sum / static_cast<double>(n);
}

GevFit FitGev(const std::vector<double>& data) {
  TELEOPSIM_CHECK(data.size() >= 10, "FitGev needs at least 10 points");
  GevFit out;
  out.n = data.size();
  out.pwm_start = GevFitPwm(data);
  GevParams start = out.pwm_start;
  // The PWM estimate may put the smallest point outside the support (it does not impose
  // it); pull xi towards zero until the start is feasible.
  for (int i = 0; i < 60 && !std::isfinite(GevNegLogLikelihood(start, data)); ++i) start.xi *= 0.5;
  if (!std::isfinite(GevNegLogLikelihood(start, data))) start.xi = 0;
  Vec3 v{start.xi, start.mu, std::log(start.sigma)};
  double best = GevNegLogLikelihood(FromVec(v), data);
  Vec3 step{0.05, 0.2 * start.sigma, 0.1};
  for (int restart = 0; restart < 20; ++restart) {
    const Vec3 w = NelderMead(data, v, step, 4000, &out.iterations);
    const double fw = GevNegLogLikelihood(FromVec(w), data);
    const bool improved = fw < best - 1e-9 * (1.0 + std::abs(best));
    if (fw < best) {
      v = w;
      best = fw;
    }
    if (!improved && restart > 0) break;
    step = {0.01, 0.05 * std::exp(v[2]), 0.02};
  }
  out.params = FromVec(v);
  out.neg_log_likelihood = best;

  // Standard errors: central-difference Hessian in (xi, mu, sigma).
  const std::array<double, 3> theta{out.params.xi, out.params.mu, out.params.sigma};
  const std::array<double, 3> h{1e-3, 1e-3 * out.params.sigma, 1e-3 * out.params.sigma};
  auto nll = [&](std::array<double, 3> t) { return GevNegLogLikelihood(GevParams{t[0], t[1], t[2]}, data); };
  Eigen::Matrix3d hess;
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) {
      auto at = [&](double si, double sj) {
        std::array<double, 3> t = theta;
        t[i] += si * h[i];
        t[j] += sj * h[j];
        return nll(t);
      };
      hess(i, j) = hess(j, i) = (at(1, 1) - at(1, -1) - at(-1, 1) + at(-1, -1)) / (4.0 * h[i] * h[j]);
    }
  }
  Eigen::LLT<Eigen::Matrix3d> llt(hess);
  if (hess.allFinite() && llt.info() == Eigen::Success) {
    const Eigen::Matrix3d cov = llt.solve(Eigen::Matrix3d::Identity());
    out.se_xi = std::sqrt(cov(0, 0));
    out.se_mu = std::sqrt(cov(1, 1));
    out.se_sigma = std::sqrt(cov(2, 2));
  } else {
    out.se_xi = out.se_mu = out.se_sigma = std::numeric_limits<double>::quiet_NaN();
  }
  out.ks_statistic = KolmogorovSmirnov(out.params, data);
  out.ks_sqrt_n = out.ks_statistic * std::sqrt(static_cast<double>(data.size()));
  out.anderson_darling = AndersonDarling(out.params, data);
  return out;
}

}  // namespace teleopsim::teleop

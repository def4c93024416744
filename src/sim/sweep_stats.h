#pragma once
// Statistics for sweeps over seeds: mean, sample standard deviation and the 95 %
// confidence interval of the mean (Student t, n - 1 degrees of freedom).
#include <vector>

namespace teleopsim::sim {

struct SampleStats {
  int n = 0;
  double mean = 0, stddev = 0, ci95_low = 0, ci95_high = 0;
};

SampleStats ComputeStats(const std::vector<double>& values);
double StudentT975(int dof);  // two-sided 95 % quantile t_{0.975, dof}

}  // namespace teleopsim::sim

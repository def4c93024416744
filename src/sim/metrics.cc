#include "src/sim/metrics.h"

#include <algorithm>
#include <cmath>

namespace teleopsim::sim {

RangeMetrics ComputeRangeMetrics(const std::vector<TrajectorySample>& samples, double from_m, double to_m) {
  RangeMetrics m;
  double integral = 0.0;
  for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
    const TrajectorySample& a = samples[k];
    const TrajectorySample& b = samples[k + 1];
    const double ds = b.s_m - a.s_m;
    if (!(ds > 0)) continue;
    const double lo = std::max(a.s_m, from_m), hi = std::min(b.s_m, to_m);
    if (!(hi > lo)) continue;
    const double y0 = a.lateral_m + (lo - a.s_m) / ds * (b.lateral_m - a.lateral_m);
    const double y1 = a.lateral_m + (hi - a.s_m) / ds * (b.lateral_m - a.lateral_m);
    integral += (hi - lo) * (y0 * y0 + y0 * y1 + y1 * y1) / 3.0;
    m.covered_m += hi - lo;
  }
  for (const auto& q : samples)
    if (q.s_m >= from_m && q.s_m <= to_m)
      m.max_abs_lateral_m = std::max(m.max_abs_lateral_m, std::abs(q.lateral_m));
  m.rms_lateral_m = m.covered_m > 0 ? std::sqrt(integral / m.covered_m) : 0.0;
  m.complete = m.covered_m >= 0.99 * (to_m - from_m);
  return m;
}

}  // namespace teleopsim::sim

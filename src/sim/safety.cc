#include "src/sim/safety.h"

#include <algorithm>
#include <cmath>

namespace teleopsim::sim {

SafetyMetrics ComputeSafety(const std::vector<TrajectorySample>& samples, const std::vector<Event>& events,
                            double start_s, const SafetyOptions& o) {
  SafetyMetrics m;
  const auto take_min = [](double& acc, double v) {
    if (std::isfinite(v) && (!std::isfinite(acc) || v < acc)) acc = v;
  };
  double t_prev = 0;
  bool moving = false, braking = false;
  for (const TrajectorySample& q : samples) {
    const double dt = std::max(0.0, q.t_s - t_prev);
    t_prev = q.t_s;
    if (std::isfinite(q.ttc_s)) {
      take_min(m.min_ttc_s, q.ttc_s);
      if (q.ttc_s < o.ttc_threshold_s) m.time_ttc_below_s += dt;
    }
    take_min(m.min_time_headway_s, q.headway_s);
    if (q.speed_mps > o.moving_above_mps) {
      moving = true;
    } else if (moving && q.speed_mps < o.stop_below_mps) {
      ++m.stops;
      moving = false;
    }
    if (!braking && q.ax_mps2 < o.hard_brake_mps2) {
      ++m.hard_brakes;
      braking = true;
    } else if (braking && q.ax_mps2 > o.hard_brake_end_mps2) {
      braking = false;
    }
  }
  for (const Event& e : events) {
    if (e.kind == "red_light_violation") ++m.red_light_violations;
    if (e.kind == "aeb") ++m.aeb_activations;
    if (e.kind == "collision") m.collisions.push_back({e.t_s, e.other_id, e.role});
  }
  if (!samples.empty()) {
    m.trip_time_s = samples.back().t_s;
    if (m.trip_time_s > 0) m.mean_speed_mps = (samples.back().s_m - start_s) / m.trip_time_s;
  }
  return m;
}

}  // namespace teleopsim::sim

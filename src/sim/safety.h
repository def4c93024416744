#pragma once
// Longitudinal safety of one run, from its trajectory (src/sim/metrics.h TrajectorySample, the
// true street at 100 Hz) and its events (src/sim/loop.h Event). Definitions (docs/results.md,
// "Safety"):
//
//   Every sample i stands for the interval (t_{i-1}, t_i] before it, with t_{-1} = 0 (the loop
//   starts at t = 0 and records at the end of each record period), dt_i = t_i - t_{i-1}.
//
//   min_ttc_s              min of ttc_s over the samples where it is set (ttc_s is set only
//                          while closing on a leader); NaN when never closing.
//   time_ttc_below_s       sum of dt_i over the samples with ttc_s < ttc_threshold_s (1.5 s).
//   min_time_headway_s     min of headway_s where set; NaN when never following anyone.
//   red_light_violations   events of kind "red_light_violation".
//   aeb_activations        events of kind "aeb".
//   stops                  times the speed fell below stop_below_mps (0.1 m/s) after having
//                          been above moving_above_mps (1.0 m/s). Hysteresis: after a stop the
//                          car must exceed 1.0 m/s again before the next stop counts, so
//                          creeping at a queue's head (speed wobbling about 0.1 m/s) is one
//                          stop, and a run that starts at rest counts no stop until it moved.
//   hard_brakes            episodes of ax_mps2 < hard_brake_mps2 (-4 m/s^2): an episode starts
//                          at the first sample below -4 and ends at the first sample above
//                          hard_brake_end_mps2 (-3.5 m/s^2); the 0.5 m/s^2 hysteresis keeps
//                          the plant's ripple about -4 m/s^2 from counting one brake twice.
//   collisions             events of kind "collision": time, the other party's id and the
//                          role ("ego_ran_into_other", "other_ran_into_ego", "side").
//   trip_time_s            t of the last sample (the run's recorded duration).
//   mean_speed_mps         (s of the last sample - start_s) / trip_time_s: distance made good
//                          along the reference per time, stops included; 0 without samples.
#include <string>
#include <vector>

#include "src/sim/loop.h"
#include "src/sim/metrics.h"

namespace teleopsim::sim {

struct SafetyOptions {
  double ttc_threshold_s = 1.5;
  double stop_below_mps = 0.1;
  double moving_above_mps = 1.0;
  double hard_brake_mps2 = -4.0;
  double hard_brake_end_mps2 = -3.5;
};

struct CollisionRecord {
  double t_s = 0;
  std::string other_id, role;
};

struct SafetyMetrics {
  double min_ttc_s = kNoValue;
  double time_ttc_below_s = 0;  // below SafetyOptions::ttc_threshold_s (1.5 s)
  double min_time_headway_s = kNoValue;
  int red_light_violations = 0;
  int stops = 0;
  int hard_brakes = 0;
  int aeb_activations = 0;
  std::vector<CollisionRecord> collisions;
  double trip_time_s = 0;
  double mean_speed_mps = 0;
};

SafetyMetrics ComputeSafety(const std::vector<TrajectorySample>& samples, const std::vector<Event>& events,
                            double start_s, const SafetyOptions& options = {});

}  // namespace teleopsim::sim

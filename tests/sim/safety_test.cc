// Safety metrics (src/sim/safety.h) on hand-made trajectories whose answers are worked out in
// the comments. Exact arithmetic on a few samples: tolerances are rounding only (1e-12).
#include "src/sim/safety.h"

#include <gtest/gtest.h>

#include <cmath>

namespace teleopsim::sim {
namespace {

TrajectorySample At(double t, double s, double v) {
  TrajectorySample q;
  q.t_s = t;
  q.s_m = s;
  q.speed_mps = v;
  return q;
}

TEST(Safety, TtcAndHeadwayOverAFollowingEpisode) {
  // 0.1 s samples at 10 m/s. Closing from t = 0.3 to 0.6 s with TTC 3.0, 1.4, 1.0, 2.0;
  // following (headway set) from 0.2 to 0.7 s.
  std::vector<TrajectorySample> v;
  const double ttc[] = {kNoValue, kNoValue, kNoValue, 3.0, 1.4, 1.0, 2.0, kNoValue};
  const double hw[] = {kNoValue, kNoValue, 2.5, 2.0, 1.2, 0.8, 0.9, 1.1};
  for (int i = 0; i < 8; ++i) {
    TrajectorySample q = At(0.1 * (i + 1), 1.0 * (i + 1), 10.0);
    q.ttc_s = ttc[i];
    q.headway_s = hw[i];
    v.push_back(q);
  }
  const SafetyMetrics m = ComputeSafety(v, {}, 0.0);
  EXPECT_NEAR(m.min_ttc_s, 1.0, 1e-12);
  // Two samples (1.4 and 1.0) below 1.5 s, each holding for the 0.1 s before it.
  EXPECT_NEAR(m.time_ttc_below_s, 0.2, 1e-12);
  EXPECT_NEAR(m.min_time_headway_s, 0.8, 1e-12);
  // Trip: last sample at 0.8 s, s from 0 to 8 m: 10 m/s.
  EXPECT_NEAR(m.trip_time_s, 0.8, 1e-12);
  EXPECT_NEAR(m.mean_speed_mps, 10.0, 1e-12);
  EXPECT_EQ(m.stops, 0);
  EXPECT_EQ(m.hard_brakes, 0);
}

TEST(Safety, NoLeaderLeavesTtcAndHeadwayUnset) {
  const SafetyMetrics m = ComputeSafety({At(0.5, 5, 10), At(1.0, 10, 10)}, {}, 0.0);
  EXPECT_TRUE(std::isnan(m.min_ttc_s));
  EXPECT_TRUE(std::isnan(m.min_time_headway_s));
  EXPECT_EQ(m.time_ttc_below_s, 0.0);
}

TEST(Safety, StopsNeedTheCarToHaveMovedAboveOneMetrePerSecond) {
  // Speeds: starts at rest (no stop), moves (2.0), stops (0.05: stop 1), creeps 0.5 then
  // 0.08 (not above 1.0 in between: still the same stop), moves 3.0, stops 0.0 (stop 2),
  // 0.9 and 0.02 (never above 1.0 again: no third stop).
  const double speeds[] = {0.0, 2.0, 0.05, 0.5, 0.08, 3.0, 0.0, 0.9, 0.02};
  std::vector<TrajectorySample> v;
  for (int i = 0; i < 9; ++i) v.push_back(At(i + 1.0, 0, speeds[i]));
  EXPECT_EQ(ComputeSafety(v, {}, 0.0).stops, 2);
}

TEST(Safety, HardBrakesCountEpisodesWithHysteresis) {
  // ax: -5 (episode 1 starts), -3.8 (above -4 but not above -3.5: same episode), -4.5,
  // -3.0 (ends), -4.1 (episode 2), -1 (ends), -3.9 (never below -4), -6 (episode 3).
  const double ax[] = {0.0, -5.0, -3.8, -4.5, -3.0, -4.1, -1.0, -3.9, -6.0};
  std::vector<TrajectorySample> v;
  for (int i = 0; i < 9; ++i) {
    TrajectorySample q = At(0.01 * (i + 1), 0, 10);
    q.ax_mps2 = ax[i];
    v.push_back(q);
  }
  EXPECT_EQ(ComputeSafety(v, {}, 0.0).hard_brakes, 3);
}

TEST(Safety, EventsAreCountedAndCollisionsListed) {
  std::vector<Event> ev;
  ev.push_back(Event{1.0, 10, 0, 0, "red_light_violation", "tls J1", "", ""});
  ev.push_back(Event{2.0, 20, 0, 0, "aeb", "", "", ""});
  ev.push_back(Event{2.5, 22, 0, 0, "collision", "car.3 at ...", "car.3", "ego_ran_into_other"});
  ev.push_back(Event{3.0, 25, 0, 0, "aeb", "", "", ""});
  ev.push_back(Event{4.0, 30, 0, 0, "collision", "bus.1", "bus.1", "other_ran_into_ego"});
  ev.push_back(Event{9.0, 90, 0, 0, "finished", "", "", ""});
  // Mean speed: start_s 5 m, last sample at s 95 m, t 9 s: 90 m / 9 s = 10 m/s.
  const SafetyMetrics m = ComputeSafety({At(4.5, 50, 10), At(9.0, 95, 10)}, ev, 5.0);
  EXPECT_EQ(m.red_light_violations, 1);
  EXPECT_EQ(m.aeb_activations, 2);
  ASSERT_EQ(m.collisions.size(), 2u);
  EXPECT_EQ(m.collisions[0].t_s, 2.5);
  EXPECT_EQ(m.collisions[0].other_id, "car.3");
  EXPECT_EQ(m.collisions[0].role, "ego_ran_into_other");
  EXPECT_EQ(m.collisions[1].role, "other_ran_into_ego");
  EXPECT_NEAR(m.mean_speed_mps, 10.0, 1e-12);
  EXPECT_NEAR(m.trip_time_s, 9.0, 1e-12);
}

TEST(Safety, EmptyTrajectory) {
  const SafetyMetrics m = ComputeSafety({}, {}, 0.0);
  EXPECT_EQ(m.trip_time_s, 0.0);
  EXPECT_EQ(m.mean_speed_mps, 0.0);
  EXPECT_EQ(m.stops, 0);
}

}  // namespace
}  // namespace teleopsim::sim

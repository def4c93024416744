// Connection loss (issue 7): scenarios/connection_loss.yaml schedules two outages of the 4G
// link in both directions (t = 6-9 s in the first straight, t = 20-23.5 s in the left curve
// A). The route is cut at ego.end_m = 160 m (past A) so each run is short.
//
// srpt: the vehicle keeps tracking its last reference pose, then, when no pose has arrived
// for srpt.pose_timeout_s (1 s), brakes to a controlled stop (teleop/srpt_controller.h:
// brake_to_stop, vehicle safe_stop_decel_mps2), and drives on when poses return.
// smith / delayed: the vehicle holds the last steering command and speed reference that
// arrived; whatever follows is an outcome in the results, not a crash.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "src/sim/scenario.h"
#include "src/sim/simulation.h"
#include "teleop/nmpc.h"

namespace teleopsim::sim {
namespace {

constexpr double kEndM = 160.0;  // [m] finish just past section A (75-144 m)

struct Outage {
  double from_s, to_s;
};

World LoadWorld() {
  Scenario sc = LoadScenario(std::string(TELEOPSIM_SOURCE_DIR) + "/scenarios/connection_loss.yaml");
  sc.end_m = kEndM;
  return BuildWorld(sc);
}

std::vector<Outage> Outages(const World& w) {
  std::vector<Outage> out;
  for (const auto& o : w.scenario.link.outages) out.push_back({o.from_s, o.to_s});
  return out;
}

// The trajectory sample at or just after t (100 Hz samples).
const TrajectorySample& At(const RunResult& r, double t) {
  auto it = std::lower_bound(r.trajectory.begin(), r.trajectory.end(), t,
                             [](const TrajectorySample& q, double v) { return q.t_s < v - 1e-9; });
  if (it == r.trajectory.end()) --it;
  return *it;
}

double MaxAbsLateral(const RunResult& r, double t0, double t1) {
  double m = 0;
  for (const auto& q : r.trajectory)
    if (q.t_s >= t0 && q.t_s <= t1) m = std::max(m, std::abs(q.lateral_m));
  return m;
}

TEST(ConnectionLoss, SrptStopsOnTheRoadAndResumes) {
  const World w = LoadWorld();
  RunOptions opt;
  opt.quiet = true;
  const RunResult r = RunMode(w, Mode::kSrpt, opt);

  // The run completes after both outages.
  EXPECT_EQ(r.outcome, Outcome::kFinished);
  ASSERT_TRUE(r.nmpc.has_value());
  // One safe stop per outage: no pose for 1 s happens exactly twice.
  EXPECT_EQ(r.nmpc->safe_stops, 2);

  const double v_ref = r.speed_kmh / 3.6;
  const double timeout = w.scenario.srpt_pose_timeout_s;
  const double a = w.vehicle.safe_stop_decel_mps2;
  for (const Outage& o : Outages(w)) {
    SCOPED_TRACE("outage " + std::to_string(o.from_s) + "-" + std::to_string(o.to_s) + " s");
    // 1. After the last pose arrived the vehicle keeps driving on it: half-way to the
    //    timeout its speed is near V_ref (+-10 %: the cruise loop's ripple in a curve is
    //    < 2 %). Not at the timeout itself: in the curve the car is already slower there
    //    (measured 4.48 m/s at t = 21.0 s, before the safe stop): once the fixed last pose is
    //    less than a horizon ahead, the terminal node lies beyond x_ref, where the cubic
    //    spline (eq. spline1) extrapolates off the road, and the NMPC slows to stay near it.
    EXPECT_NEAR(At(r, o.from_s + 0.5 * timeout).speed_mps, v_ref, 0.1 * v_ref);
    const TrajectorySample& before = At(r, o.from_s + timeout);

    // 2. The safe stop. The last pose was sent before from_s and arrives 60 ms later (the
    //    uplink's constant delay), so the stop command comes in
    //    [from_s + timeout, from_s + timeout + 60 ms + one 20 ms NMPC period]. Measured from
    //    the earliest onset, the distance to standstill is at most
    //      v^2 / (2 a) + v * 0.1 s (onset window, rounded up) + 1 m (brake pressure build-up).
    const double v0 = before.speed_mps;
    const double s0 = before.s_m;
    const TrajectorySample* stop = nullptr;
    for (const auto& q : r.trajectory) {
      if (q.t_s > o.from_s + timeout && q.speed_mps < 0.05) {
        stop = &q;
        break;
      }
    }
    ASSERT_NE(stop, nullptr) << "the vehicle never came to a stop";
    const double d = stop->s_m - s0;
    const double d_ideal = v0 * v0 / (2 * a);
    const double bound = d_ideal + v0 * 0.1 + 1.0;
    std::printf(
        "srpt outage %.1f-%.1f s: v0 %.3f m/s, stop at t %.2f s after %.2f m (ideal %.2f m, bound %.2f m)\n",
        o.from_s, o.to_s, v0, stop->t_s, d, d_ideal, bound);
    EXPECT_LE(d, bound);
    // Not an emergency stop harder than the stated deceleration either: at most 3.0 m/s^2
    // means at least the ideal distance less the 0.05 m/s stop threshold's share (~0).
    EXPECT_GE(d, 0.9 * d_ideal);
    // Stopped before the link returned (the windows are chosen so: 1 s + v/a = 2.9 s).
    EXPECT_LT(stop->t_s, o.to_s);

    // 3. On the road throughout: inside the lane (half of 3.5 m) from the outage start
    //    until driving resumes.
    double t_resume = o.to_s + 60.0;  // not resumed
    for (const auto& q : r.trajectory) {
      if (q.t_s > stop->t_s && q.speed_mps > 0.9 * v_ref) {
        t_resume = q.t_s;
        break;
      }
    }
    const double lat = MaxAbsLateral(r, o.from_s, t_resume);
    std::printf("  max |lateral| %.3f m until back at 90 %% V_ref at t %.2f s\n", lat, t_resume);
    EXPECT_LT(lat, 1.75);

    // 4. Resumes when poses return: the first frame after to_s reaches the station ~0.2 s
    //    later (GEV downlink; 0.6 s covers its tail, the 60 ms uplink and one NMPC period),
    //    then the NMPC accelerates at most at a_max = accel_max_per_mu * mu_cons
    //    (0.9 m/s^2 off the snowy section), so 90 % V_ref takes 0.9 V_ref / a_max = 5.6 s;
    //    x 1.3: below 1 m/s the low-speed law starts the car (docs/nmpc.md, "Stopping and
    //    starting") and the NMPC, taking over cold at 1 m/s, accelerates at about 0.6 m/s^2 on
    //    the straight (its V_ref term against R_a; in the curve the friction ellipse shares the
    //    tyres with cornering). Measured: 7.06 s after the straight outage, 6.82 s after the one
    //    in curve A (5.91 s and 6.29 s when the NMPC restarted from standstill itself).
    const double a_max =
        teleop::NmpcConfig{}.accel_max_per_mu * Section{}.mu_cons;  // A and off-section: default
    EXPECT_GT(t_resume, o.to_s);
    EXPECT_LT(t_resume, o.to_s + 0.6 + 1.3 * 0.9 * v_ref / a_max);
  }
}

// smith and delayed hold the last command through an outage. Whatever the result, it is an
// outcome with an event, not an exception; and during the outage the steering angle is held.
void CheckHoldsLastCommand(Mode mode) {
  const World w = LoadWorld();
  RunOptions opt;
  opt.quiet = true;
  RunResult r;
  ASSERT_NO_THROW(r = RunMode(w, mode, opt));
  const std::vector<std::string> outcomes = {"finished", "left_road",    "collision",       "timeout",
                                             "stopped",  "end_of_route", "non_finite_state"};
  EXPECT_NE(std::find(outcomes.begin(), outcomes.end(), OutcomeName(r.outcome)), outcomes.end())
      << OutcomeName(r.outcome);
  if (r.outcome != Outcome::kFinished) {
    bool has_event = false;
    for (const auto& e : r.events) has_event |= e.kind == OutcomeName(r.outcome);
    EXPECT_TRUE(has_event) << "outcome " << OutcomeName(r.outcome) << " without an event";
  }
  std::printf("%s: outcome %s after %.2f s, overall RMS %.3f m, max |lateral| %.3f m\n", ModeName(mode),
              OutcomeName(r.outcome), r.sim_s, r.overall.rms_lateral_m, r.overall.max_abs_lateral_m);
  for (const auto& e : r.events)
    std::printf("  event %s at t %.2f s, s %.2f m: %s\n", e.kind.c_str(), e.t_s, e.s_m, e.detail.c_str());

  // The last command arrived at most 60 ms (uplink) after from_s; the servo (20 1/s) has
  // settled on it within 0.5 s, so over [from_s + 0.5 s, to_s] the road-wheel angle holds
  // still: it moves by less than 0.1 deg (a live command would sweep degrees in a curve).
  for (const Outage& o : Outages(w)) {
    if (r.sim_s < o.to_s) break;
    const double d0 = At(r, o.from_s + 0.5).steer_rad, d1 = At(r, o.to_s).steer_rad;
    std::printf("  outage %.1f-%.1f s: steer %.3f -> %.3f deg\n", o.from_s, o.to_s, d0 * 180 / M_PI,
                d1 * 180 / M_PI);
    EXPECT_NEAR(d1, d0, 0.1 * M_PI / 180);
  }
}

TEST(ConnectionLoss, SmithHoldsLastCommand) { CheckHoldsLastCommand(Mode::kSmith); }
TEST(ConnectionLoss, DelayedHoldsLastCommand) { CheckHoldsLastCommand(Mode::kDelayed); }

}  // namespace
}  // namespace teleopsim::sim

// Issue 12: a scripted brake (sumo.scripted_events, src/sumo/scripted_events.h) decelerates
// the SUMO vehicle at the stated rate, to the stated speed, at the stated time. Measured on
// the shipped straight road (sumo_net/straight) through SumoBridge, with the lead of
// scenarios/lead_brake.yaml: what SUMO actually does with setDecel + setSpeed, not what we
// ask of it. The ego stands at its start (the lead's SUMO car following does not see it: it
// is behind).
#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "src/sumo/bridge.h"
#include "src/sumo/network.h"
#include "tests/sumo/shipped_nets.h"

namespace teleopsim::sumo {
namespace {

constexpr double kStep = 0.02;        // [s]
constexpr double kLeadV = 8.333;      // the lead's vType maxSpeed, 30 km/h [m/s]
constexpr double kLeadDecel = 4.5;    // its vType decel [m/s^2]
constexpr double kLeadEmergency = 9;  // its vType emergencyDecel [m/s^2]

struct Sample {
  double t = 0, v = 0, x = 0;  // run time, lead speed, lead centre x
};

// Runs the straight road with `events` for `duration_s` of run time; the lead's speed and
// position after every step, on the run clock (t = SUMO time - 0.04 s: the first step is
// Start's, the run's t = 0 is the next one; scripted_events.h).
std::vector<Sample> RunLead(const std::vector<ScriptedEvent>& events, double duration_s,
                            double* decel_after = nullptr, double* emergency_after = nullptr) {
  SumoBridge::Config c = testing::StraightNet();
  c.scripted_events = events;
  const PlanarPose ego = PoseAt(LoadRouteCentreLine(c.net_file, c.route_edges, 0, c.source_file), 5.0);
  SumoBridge bridge(c);
  bridge.Start(ego);
  const double t0 = bridge.Time() + kStep;
  std::vector<Sample> out;
  const int steps = static_cast<int>(std::lround(duration_s / kStep));
  for (int k = 0; k <= steps; ++k) {
    EXPECT_EQ(bridge.MoveEgo(ego), EgoStatus::kOk);
    EXPECT_EQ(bridge.Step(), EgoStatus::kOk);
    for (const BackgroundVehicle& v : bridge.Vehicles())
      if (v.id == "lead") out.push_back({bridge.Time() - t0, v.speed_mps, v.pose.x});
  }
  if (decel_after) *decel_after = libsumo::Vehicle::getDecel("lead");
  if (emergency_after) *emergency_after = libsumo::Vehicle::getEmergencyDecel("lead");
  return out;
}

const Sample& At(const std::vector<Sample>& s, double t) {
  for (const Sample& x : s)
    if (std::abs(x.t - t) < 0.25 * kStep) return x;
  ADD_FAILURE() << "no sample at t = " << t;
  return s.front();
}

ScriptedEvent Brake(double at_s, double decel, double to_speed) {
  ScriptedEvent e;
  e.vehicle = "lead";
  e.at_s = at_s;
  e.action = ScriptedEvent::Action::kBrake;
  e.decel_mps2 = decel;
  e.to_speed_mps = to_speed;
  return e;
}

ScriptedEvent Release(double at_s) {
  ScriptedEvent e;
  e.vehicle = "lead";
  e.at_s = at_s;
  e.action = ScriptedEvent::Action::kRelease;
  return e;
}

// CCRb's harder case, as scenarios/lead_brake.yaml scripts it: 6 m/s^2 to a standstill at
// t = 20 s, stand, release at t = 25 s.
TEST(ScriptedBrake, SixMetresPerSecondSquaredToAStandstillThenDrivesOn) {
  double decel_after = 0, emergency_after = 0;
  const std::vector<Sample> s =
      RunLead({Brake(20.0, 6.0, 0.0), Release(25.0)}, 40.0, &decel_after, &emergency_after);
  // Cruising at the vType's maxSpeed until the event's step (sigma 0, speedDev 0).
  EXPECT_NEAR(At(s, 19.0).v, kLeadV, 1e-9);
  EXPECT_NEAR(At(s, 20.0).v, kLeadV, 1e-9);  // the event fires after this step
  // From the next step on the speed falls by decel * step = 0.12 m/s per step. SUMO's
  // update is v(k+1) = max(v(k) - decel dt, target), so the only error is floating point:
  // per-step decelerations within 1e-6 m/s^2 of 6 (tolerance for rounding of ~1e-12 m/s
  // per step divided by 0.02 s, with room).
  int braking_steps = 0;
  double t_stop = -1;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (s[i].t < 20.0 + 0.5 * kStep || s[i].t > 25.0) continue;
    const double a = (s[i - 1].v - s[i].v) / kStep;
    if (s[i].v > 0) {
      EXPECT_NEAR(a, 6.0, 1e-6) << "t = " << s[i].t;
      ++braking_steps;
    } else if (t_stop < 0) {
      t_stop = s[i].t;
      // The last step reaches 0 with what is left (< 0.12 m/s): never more than 6 m/s^2.
      EXPECT_LE(a, 6.0 + 1e-6);
    }
  }
  // 8.333 / 0.12 = 69.4: 69 full steps, the 70th to 0 -> standstill 1.40 s after the event
  // (the continuous 8.333 / 6 = 1.389 s, rounded up to whole steps).
  EXPECT_EQ(braking_steps, 69);
  EXPECT_NEAR(t_stop, 20.0 + 70 * kStep, 1e-6);
  // Mean deceleration over the whole brake, the number the scenario states: 6 m/s^2 within
  // the one-step quantisation of the stop (8.333 / 1.40 = 5.95).
  EXPECT_NEAR(kLeadV / (t_stop - 20.0), 6.0, 6.0 * kStep / 1.39);
  // Distance: SUMO's default (Euler) update moves each step with the new speed, so the brake
  // covers 0.02 * sum_{k=1..69} (8.333 - 0.12 k) = 5.704 m (the 70th step is at 0), less than
  // the continuous v^2 / (2 a) = 5.787 m by about half a step at the start speed
  // (0.5 * 0.02 * 8.333 = 0.083 m).
  const double dist = At(s, 24.0).x - At(s, 20.0).x;
  EXPECT_NEAR(dist, kStep * (69 * kLeadV - 0.12 * 69 * 70 / 2), 1e-6);
  EXPECT_NEAR(dist, kLeadV * kLeadV / 12.0, 0.1);
  // Stands until the release, and holds 0 exactly.
  EXPECT_EQ(At(s, 22.0).v, 0.0);
  EXPECT_EQ(At(s, 25.0).v, 0.0);
  // After the release SUMO's car following drives it again, accelerating with the vType's
  // 2.6 m/s^2 back to 30 km/h (8.333 / 2.6 = 3.2 s).
  // Measured: exactly 2.6 m/s^2 from the step after the release's (2.6 m/s at t = 26 s,
  // 7.8 m/s at t = 28 s).
  EXPECT_NEAR(At(s, 25.0 + kStep).v, 2.6 * kStep, 1e-9);  // the event's next step
  EXPECT_NEAR(At(s, 26.0).v, 2.6, 1e-6);
  EXPECT_NEAR(At(s, 28.0).v, 7.8, 1e-6);
  EXPECT_NEAR(At(s, 35.0).v, kLeadV, 1e-6);
  // Its own decelerations are back.
  EXPECT_DOUBLE_EQ(decel_after, kLeadDecel);
  EXPECT_DOUBLE_EQ(emergency_after, kLeadEmergency);
}

// CCRb's milder deceleration, to a speed instead of a standstill: 2 m/s^2 from 8.333 to
// 3 m/s, then held there (no release).
TEST(ScriptedBrake, TwoMetresPerSecondSquaredToASpeedIsHeld) {
  const std::vector<Sample> s = RunLead({Brake(10.0, 2.0, 3.0)}, 20.0);
  EXPECT_NEAR(At(s, 10.0).v, kLeadV, 1e-9);
  // (8.333 - 3) / 2 = 2.67 s: at t = 12 s it is 2 s (100 steps of 0.04 m/s) into the brake.
  EXPECT_NEAR(At(s, 12.0).v, kLeadV - 2.0 * 2.0, 1e-6);
  EXPECT_NEAR((At(s, 11.0).v - At(s, 12.0).v) / 1.0, 2.0, 1e-6);
  EXPECT_NEAR(At(s, 13.0).v, 3.0, 1e-9);
  EXPECT_NEAR(At(s, 20.0).v, 3.0, 1e-9);
}

}  // namespace
}  // namespace teleopsim::sumo

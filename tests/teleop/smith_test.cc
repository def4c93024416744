// Smith predictor (paper Section II-B): SE(2) composition by hand, and the closed loop
// Stanley-on-prediction against a plant that IS P' (eq. smith4: the undelayed trajectory,
// shifted by tau1), under the paper's variable downlink delay.
#include "teleop/smith.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "teleop/channel.h"
#include "teleop/delay.h"
#include "teleop/stanley.h"

namespace teleopsim::teleop {
namespace {

using vehicle::kPosX;
using vehicle::kPosY;
using vehicle::kYaw;
constexpr double kPi = std::numbers::pi;

TEST(SmithCompose, DisplacementIsCarriedFromTheModelFrameToTheDelayedFrame) {
  // P' moved 1 m forward and 0.5 m left in its own frame at t_d (yaw' = pi/2 there, so the
  // world displacement is (-0.5, 1)), and turned by 0.1 rad. Delayed pose (10, 5, yaw 0):
  // prediction (11, 5.5, 0.1).
  SmithModelSample then, now;
  then.x[kPosX] = 3;
  then.x[kPosY] = 4;
  then.x[kYaw] = kPi / 2;
  now.x[kPosX] = 3 - 0.5;
  now.x[kPosY] = 4 + 1;
  now.x[kYaw] = kPi / 2 + 0.1;
  then.x[vehicle::kYawRate] = 0.2;
  now.x[vehicle::kYawRate] = 0.25;
  StateFrame delayed;
  delayed.x = 10;
  delayed.y = 5;
  delayed.yaw = 0;
  delayed.yaw_rate = 0.3;
  delayed.speed = 5;
  const StateFrame p = ComposeSmithPrediction(delayed, then, now);
  constexpr double kTol = 1e-12;  // a few roundings of cos/sin
  EXPECT_NEAR(p.x, 11, kTol);
  EXPECT_NEAR(p.y, 5.5, kTol);
  EXPECT_NEAR(p.yaw, 0.1, kTol);
  EXPECT_NEAR(p.yaw_rate, 0.35, kTol);  // 0.3 + (0.25 - 0.2)
  EXPECT_EQ(p.speed, 5);
  // Delayed yaw pi: forward 1 m in P' becomes -x in the world: (9, 4.5).
  delayed.yaw = kPi;
  const StateFrame q = ComposeSmithPrediction(delayed, then, now);
  EXPECT_NEAR(q.x, 9, kTol);
  EXPECT_NEAR(q.y, 4.5, kTol);
}

// A test plant that is exactly P': the 7-state single-track model at constant speed with
// the vehicle's steer servo, stepped like SmithPredictor steps P'.
struct MatchedPlant {
  MatchedPlant(double x0, double y0, double yaw0, double speed) : servo(vehicle::VehicleParams{}), v(speed) {
    x[kPosX] = x0;
    x[kPosY] = y0;
    x[kYaw] = yaw0;
  }
  void Step(double h, double target) {
    const double d0 = servo.angle();
    servo.StepAngle(h, target);
    double next[vehicle::kSt7Size];
    vehicle::SingleTrack7Rk4Step<double>(params, 1.0, x, 0.5 * (d0 + servo.angle()), v, h, next);
    std::copy(next, next + vehicle::kSt7Size, x);
  }
  StateFrame Frame(SimTime t) const {
    StateFrame f;
    f.capture_time = t;
    f.x = x[kPosX];
    f.y = x[kPosY];
    f.yaw = x[kYaw];
    f.speed = v;
    f.beta = x[vehicle::kBeta];
    f.yaw_rate = x[vehicle::kYawRate];
    f.steer = servo.angle();
    return f;
  }
  vehicle::SingleTrackParams params = vehicle::SingleTrackParams::Paper();
  vehicle::SteerActuator servo;
  double v;
  double x[vehicle::kSt7Size] = {0, 0, 0, 0, 0, 0, 0};
};

// Straight 20 m, a 3.5 m lane change over 30 m (1 - cos profile), straight 20 m, a left arc
// of R = 25 m over 90 deg, straight north: demanding enough at 20 km/h that the loop works.
ReferencePath TestTrack() {
  std::vector<Eigen::Vector2d> p;
  for (double x = -50; x < 20; x += 1) p.emplace_back(x, 0);
  for (double x = 20; x < 50; x += 0.5) p.emplace_back(x, 1.75 * (1 - std::cos(kPi * (x - 20) / 30)));
  for (double x = 50; x < 70; x += 1) p.emplace_back(x, 3.5);
  for (int i = 0; i < 90; ++i) {
    const double a = -kPi / 2 + kPi / 2 * i / 90.0;
    p.emplace_back(70 + 25 * std::cos(a), 28.5 + 25 * std::sin(a));
  }
  for (double y = 28.5; y <= 80; y += 1) p.emplace_back(95, y);
  return ReferencePath::FromPolyline(p);
}

constexpr double kSpeed = 20.0 / 3.6;   // 20 km/h, the paper's V_ref
constexpr SimTime kEngage = 1'000'000;  // the operator steers from 1 s on (see below)
constexpr SimTime kEnd = 20'000'000;    // 20 s, ~111 m: the whole test track
constexpr double kH = 1e-3;             // plant and P' step [s]

// 30 Hz on the 1 ms tick: tick k starts a period when floor(30 k / 1000) increments.
bool Every30Hz(SimTime t) {
  const SimTime k = t / kPlantTick;
  return k == 0 || (30 * k) / 1000 != (30 * (k - 1)) / 1000;
}

struct LoopRun {
  std::vector<StateFrame> states;  // plant at every tick
  std::vector<std::pair<SimTime, double>> commands;
  std::vector<std::pair<SimTime, StateFrame>> predictions;
  double max_abs_lateral = 0;
  double max_prediction_error = 0;  // |X_p(t) - X(t + tau1)| over the run [m]
};

// nodelay: Stanley on the true state, applied at once. Before kEngage the operator holds
// the wheel straight (so that every frame the smith station uses is captured after P' and
// the plant both run at V; see RunSmith).
LoopRun RunNoDelay(const ReferencePath& path) {
  MatchedPlant plant(0, 0, 0, kSpeed);
  StanleyOperator op(&path);
  StanleyOperator meter(&path, StanleyParams{.lf_m = 0});
  LoopRun r;
  double target = 0;
  for (SimTime t = 0; t <= kEnd; t += kPlantTick) {
    r.states.push_back(plant.Frame(t));
    if (Every30Hz(t)) {
      target = t >= kEngage ? op.Steer(plant.Frame(t)) : 0.0;
      r.commands.emplace_back(t, target);
    }
    meter.Steer(plant.Frame(t));
    r.max_abs_lateral = std::max(r.max_abs_lateral, std::abs(meter.last_projection().lateral));
    plant.Step(kH, target);
  }
  return r;
}

// smith (or, with compensate = false, delayed): frames down a FIFO channel with `down`
// delays, commands up a FIFO channel with `tau1`. The plant starts V tau1 behind the
// nodelay start so that at t = tau1, when the first command reaches it, it stands where the
// nodelay plant stood at t = 0 (both drive straight before that).
LoopRun RunSmith(const ReferencePath& path, std::unique_ptr<DelayModel> down, SimTime tau1,
                 bool compensate = true,
                 const vehicle::SingleTrackParams& plant_params = vehicle::SingleTrackParams::Paper(),
                 SmithForm form = SmithForm::kSe2) {
  MatchedPlant plant(-kSpeed * ToSeconds(tau1), 0, 0, kSpeed);
  plant.params = plant_params;
  SmithConfig cfg;
  cfg.tau1 = tau1;
  cfg.form = form;
  SmithPredictor smith(vehicle::SingleTrackParams::Paper(), vehicle::VehicleParams{}, cfg);
  StanleyOperator op(&path);
  StanleyOperator meter(&path, StanleyParams{.lf_m = 0});
  FifoChannel<StateFrame> downlink(std::move(down));
  FifoChannel<SteerCommand> uplink(std::make_unique<ConstantDelay>(tau1));
  LoopRun r;
  double target = 0;
  for (SimTime t = 0; t <= kEnd + tau1; t += kPlantTick) {
    // Per tick: the vehicle captures, the station receives/predicts/sends, the vehicle
    // receives commands, the plant steps. With zero delay this is the nodelay order.
    r.states.push_back(plant.Frame(t));
    if (Every30Hz(t)) downlink.Send(t, plant.Frame(t));
    for (const StateFrame& f : downlink.Receive(t)) smith.OnFrame(f);
    smith.Advance(t);
    if (Every30Hz(t)) {
      double cmd = 0;
      if (t >= kEngage) {
        if (compensate) {
          const auto xp = smith.Predict(t);
          EXPECT_TRUE(xp.has_value()) << "no frame by t = " << t;
          r.predictions.emplace_back(t, *xp);
          cmd = op.Steer(*xp);
        } else {
          cmd = op.Steer(*smith.last_frame());
        }
      }
      smith.OnCommand(t, cmd);
      r.commands.emplace_back(t, cmd);
      SteerCommand c;
      c.send_time = t;
      c.steer_rad = cmd;
      uplink.Send(t, c);
    }
    for (const SteerCommand& c : uplink.Receive(t)) target = c.steer_rad;
    meter.Steer(plant.Frame(t));
    r.max_abs_lateral = std::max(r.max_abs_lateral, std::abs(meter.last_projection().lateral));
    plant.Step(kH, target);
  }
  EXPECT_EQ(smith.history_clamps(), 0u);
  for (const auto& [t, xp] : r.predictions) {
    const auto k = static_cast<std::size_t>((t + tau1) / kPlantTick);
    if (k < r.states.size())
      r.max_prediction_error =
          std::max(r.max_prediction_error, std::hypot(xp.x - r.states[k].x, xp.y - r.states[k].y));
  }
  return r;
}

TEST(SmithPredictor, MatchedPlantGivesTheUndelayedTrajectoryShiftedByTau1) {
  const ReferencePath path = TestTrack();
  const LoopRun nd = RunNoDelay(path);
  // Sanity: the undelayed loop tracks the track (the lane change and the arc excite it).
  EXPECT_LT(nd.max_abs_lateral, 0.5);
  const SimTime tau1 = 60'000;
  const LoopRun sm = RunSmith(path, MakeDelayModel(PaperDownlinkSpec(), 42), tau1);
  // Eq. smith4: X_smith(t + tau1) = X_nodelay(t). The two loops compute the same numbers
  // except for the round-off of the SE(2) composition (~1e-15 m per prediction; 2e-15 m
  // measured over the run), which the closed loop carries along: 1e-9 m leaves room for that
  // and is far below any effect of a wrong prediction (a 1 ms error in the delay
  // bookkeeping moves the car by 5.6 mm).
  constexpr double kTol = 1e-9;
  const std::size_t shift = static_cast<std::size_t>(tau1 / kPlantTick);
  double max_err = 0;
  for (std::size_t k = 0; k < nd.states.size(); ++k) {
    const StateFrame& a = nd.states[k];
    const StateFrame& b = sm.states[k + shift];
    max_err = std::max({max_err, std::hypot(a.x - b.x, a.y - b.y), std::abs(a.yaw - b.yaw)});
  }
  EXPECT_LT(max_err, kTol);
  // The prediction made at t is the plant's state at t + tau1.
  ASSERT_FALSE(sm.predictions.empty());
  for (const auto& [t, xp] : sm.predictions) {
    if (static_cast<std::size_t>((t + tau1) / kPlantTick) >= sm.states.size()) break;  // beyond the run
    const StateFrame& truth = sm.states[static_cast<std::size_t>((t + tau1) / kPlantTick)];
    ASSERT_LT(std::hypot(xp.x - truth.x, xp.y - truth.y), kTol) << "t = " << t;
    ASSERT_NEAR(xp.yaw, truth.yaw, kTol);
    ASSERT_NEAR(xp.yaw_rate, truth.yaw_rate, kTol);
  }
  // The same commands, sent tau1 earlier relative to the plant: equal values.
  ASSERT_EQ(sm.commands.size() >= nd.commands.size(), true);
  for (std::size_t i = 0; i < nd.commands.size(); ++i)
    ASSERT_NEAR(sm.commands[i].second, nd.commands[i].second, kTol);
}

TEST(SmithPredictor, WithoutCompensationTheSameDelaysDegradeTracking) {
  // The delayed mode (Stanley on the last frame) under the same link: at 20 km/h its
  // deviation is many times the smith mode's (the paper runs it only at 12 km/h).
  const ReferencePath path = TestTrack();
  const LoopRun sm = RunSmith(path, MakeDelayModel(PaperDownlinkSpec(), 42), 60'000);
  const LoopRun dl = RunSmith(path, MakeDelayModel(PaperDownlinkSpec(), 42), 60'000, /*compensate=*/false);
  EXPECT_GT(dl.max_abs_lateral, 3 * sm.max_abs_lateral);
}

TEST(SmithPredictor, ModelMismatchDegradesThePredictionButItStillCompensates) {
  // Plant tyres 30 % stiffer and 10 % heavier than P' (the kind of mismatch the 14-dof
  // plant brings): the prediction is no longer exact, but stays far better than no
  // compensation.
  const ReferencePath path = TestTrack();
  vehicle::SingleTrackParams other = vehicle::SingleTrackParams::Paper();
  other.C_alpha_f *= 1.3;
  other.C_alpha_r *= 1.3;
  other.m *= 1.1;
  other.Iz *= 1.1;
  const LoopRun matched = RunSmith(path, MakeDelayModel(PaperDownlinkSpec(), 42), 60'000);
  const LoopRun mismatched = RunSmith(path, MakeDelayModel(PaperDownlinkSpec(), 42), 60'000, true, other);
  const LoopRun delayed = RunSmith(path, MakeDelayModel(PaperDownlinkSpec(), 42), 60'000, false, other);
  EXPECT_LT(matched.max_prediction_error, 1e-9);
  // Measured 5.2e-3 m: the mismatch shows (> 1 mm) ...
  EXPECT_GT(mismatched.max_prediction_error, 1e-3);
  // ... and tracking stays within 2x the matched case (measured 0.027 vs 0.022 m) and well
  // below the uncompensated one (0.26 m).
  EXPECT_LT(mismatched.max_abs_lateral, 2 * matched.max_abs_lateral);
  EXPECT_LT(3 * mismatched.max_abs_lateral, delayed.max_abs_lateral);
}

TEST(SmithPredictor, PaperFormIsExactForAMatchedPlantAndDriftsWithAMismatch) {
  // smith.form: paper (the change of P' added in the world frame P' was aligned to at the
  // first prediction): with P' = P the alignment is the fixed rigid motion between them, so
  // the prediction is exact as in the se2 form.
  const ReferencePath path = TestTrack();
  const auto paper = RunSmith(path, MakeDelayModel(PaperDownlinkSpec(), 42), 60'000, true,
                              vehicle::SingleTrackParams::Paper(), SmithForm::kPaper);
  EXPECT_LT(paper.max_prediction_error, 1e-9);
  // With the 30 % / 10 % mismatch of the test above, P's heading leaves the car's over the
  // lane change and the arc, and the paper's form turns the predicted displacement with that
  // drift while the se2 form does not: measured maximum prediction error 8.7 mm against 5.2 mm.
  vehicle::SingleTrackParams other = vehicle::SingleTrackParams::Paper();
  other.C_alpha_f *= 1.3;
  other.C_alpha_r *= 1.3;
  other.m *= 1.1;
  other.Iz *= 1.1;
  const auto se2_mis = RunSmith(path, MakeDelayModel(PaperDownlinkSpec(), 42), 60'000, true, other);
  const auto paper_mis =
      RunSmith(path, MakeDelayModel(PaperDownlinkSpec(), 42), 60'000, true, other, SmithForm::kPaper);
  std::printf("prediction error with mismatch: se2 %.4f m, paper %.4f m\n", se2_mis.max_prediction_error,
              paper_mis.max_prediction_error);
  EXPECT_GT(paper_mis.max_prediction_error, se2_mis.max_prediction_error);
}

TEST(SmithPredictor, ZeroDelayGivesExactlyTheStanleyCommands) {
  const ReferencePath path = TestTrack();
  const LoopRun nd = RunNoDelay(path);
  const LoopRun sm = RunSmith(path, std::make_unique<ConstantDelay>(0), 0);
  // tau1 = tau2 = 0: X_p = X(now) composed with the identity, so every command and every
  // state is bit-identical.
  ASSERT_EQ(sm.commands.size(), nd.commands.size());
  for (std::size_t i = 0; i < nd.commands.size(); ++i)
    ASSERT_EQ(sm.commands[i].second, nd.commands[i].second) << i;
  for (std::size_t k = 0; k < nd.states.size(); ++k) {
    ASSERT_EQ(sm.states[k].x, nd.states[k].x);
    ASSERT_EQ(sm.states[k].y, nd.states[k].y);
  }
}

TEST(SmithPredictor, InterpolatesBetweenStepsAndClampsToTheBuffer) {
  SmithConfig cfg;
  cfg.history_s = 0.1;  // 100 samples of 1 ms
  SmithPredictor s(vehicle::SingleTrackParams::Paper(), vehicle::VehicleParams{}, cfg);
  StateFrame f;
  f.speed = 5;
  s.OnFrame(f);
  s.Advance(300'000);
  EXPECT_EQ(s.model_time(), 300'000);
  // Straight at 5 m/s from the origin: x' = 5 t exactly on and between the samples.
  EXPECT_NEAR(s.ModelAt(250'000).x[kPosX], 1.25, 1e-12);
  EXPECT_NEAR(s.ModelAt(250'500).x[kPosX], 1.2525, 1e-12);
  EXPECT_EQ(s.history_clamps(), 0u);
  // 0.15 s is before the 0.1 s buffer: clamped to the oldest sample (t = 0.2 s) and counted.
  EXPECT_NEAR(s.ModelAt(150'000).x[kPosX], 1.0, 1e-12);
  EXPECT_EQ(s.history_clamps(), 1u);
}

TEST(SmithPredictor, InitialSpeedDrivesTheModelBeforeTheFirstFrame) {
  SmithConfig cfg;
  cfg.initial_speed_mps = 5.0;
  SmithPredictor s(vehicle::SingleTrackParams::Paper(), vehicle::VehicleParams{}, cfg);
  s.Advance(1'000'000);
  EXPECT_NEAR(s.model_now().x[kPosX], 5.0, 1e-12);  // 5 m/s for 1 s, straight
  EXPECT_FALSE(s.Predict(1'000'000).has_value());   // nothing to predict from yet
  StateFrame f;
  f.speed = 2.0;
  s.OnFrame(f);
  s.Advance(2'000'000);
  EXPECT_NEAR(s.model_now().x[kPosX], 7.0, 1e-12);  // then the received 2 m/s
}

TEST(SmithPredictor, ModelSteerFollowsTheServoRateLimit) {
  SmithPredictor s(vehicle::SingleTrackParams::Paper(), vehicle::VehicleParams{}, SmithConfig{});
  s.OnCommand(0, 0.3);  // 17 deg step
  s.Advance(500'000);
  // 10 deg/s for 0.5 s: 5 deg = 0.0872665 rad (the servo gain is far from limiting here).
  EXPECT_NEAR(s.model_now().steer, 5.0 * kPi / 180.0, 1e-9);
}

}  // namespace
}  // namespace teleopsim::teleop

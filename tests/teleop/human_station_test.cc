// HumanStation (a person at the station, teleop/human_station.h): the input shaping (dead zone,
// gain, rate limit, pedals), srpt's arc pose, and the faults (unplugged device, end of the
// session) on a scripted input source.
#include "teleop/human_station.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "vehicle/params.h"
#include "vehicle/single_track.h"

namespace teleopsim::teleop {
namespace {

constexpr double kPi = std::numbers::pi;

class Script final : public OperatorInputSource {
 public:
  OperatorInput next;
  int samples = 0;
  OperatorInput Sample(SimTime) override {
    ++samples;
    return next;
  }
};

ReferencePath Straight() { return ReferencePath::FromPolyline({{0, 0}, {500, 0}}); }

HumanInputParams Params() {
  HumanInputParams p;
  p.steer_dead_zone = 0.1;
  p.steer_gain = 0.5;
  p.steer_max_rad = 0.6;
  p.steer_rate_max_rad_s = 0.3;  // 0.01 rad per command at 30 Hz
  p.full_pedal_speed_mps = 20;
  p.brake_decel_mps2 = 6;
  p.command_rate_hz = 30;
  return p;
}

StateFrame FrameAt(SimTime t, double x, double y, double yaw, double v) {
  StateFrame f;
  f.capture_time = t;
  f.x = x, f.y = y, f.yaw = yaw, f.speed = v;
  return f;
}

TEST(HumanStationShaping, DeadZoneRescalesTheRestOfTheTravel) {
  EXPECT_EQ(HumanStation::DeadZone(0.05, 0.1), 0.0);
  EXPECT_EQ(HumanStation::DeadZone(-0.1, 0.1), 0.0);
  EXPECT_NEAR(HumanStation::DeadZone(0.55, 0.1), 0.5, 1e-15);  // (0.55 - 0.1) / 0.9
  EXPECT_NEAR(HumanStation::DeadZone(-1.0, 0.1), -1.0, 1e-15);
  EXPECT_NEAR(HumanStation::DeadZone(3.0, 0.1), 1.0, 1e-15);  // clamped to the travel
}

TEST(HumanStationShaping, SteerIsRateLimitedTowardsGainTimesSteerMax) {
  const ReferencePath ref = Straight();
  Script in;
  HumanStation st(HumanStation::Kind::kSteer, &ref, &in, Params(), std::nullopt, MuConsTable{}, 0, 1.0, 2.6);
  // Before the first frame: nothing is sent, but the instant is recorded.
  EXPECT_FALSE(st.Command(0).has_value());
  ASSERT_EQ(st.Record().size(), 1u);
  st.OnFrame(10'000, FrameAt(0, 0, 0, 0, 10));
  in.next.steer = 1.0;  // full left: target 0.5 x 0.6 = 0.3 rad, reached after 30 commands
  in.next.throttle = 0.5;
  in.next.brake = 0.2;
  double steer = 0;
  for (int k = 1; k <= 40; ++k) {
    const auto m = st.Command(k * 33'333);
    ASSERT_TRUE(m.has_value());
    const auto& c = std::get<SteerCommand>(*m);
    steer = c.steer_rad;
    if (k == 1) {
      EXPECT_NEAR(c.steer_rad, 0.01, 1e-12);
    }
    if (k == 10) {
      EXPECT_NEAR(c.steer_rad, 0.10, 1e-12);
    }
    EXPECT_NEAR(c.speed_ref_mps, 20 * 0.5 * 0.8, 1e-12);  // full-pedal speed x throttle x (1 - brake)
    EXPECT_NEAR(c.accel_mps2, -0.2 * 6, 1e-12);
  }
  EXPECT_NEAR(steer, 0.3, 1e-12);
  EXPECT_EQ(st.Record().size(), 41u);
}

TEST(HumanStationFaults, UnpluggedSendsNothingAndReportsBothEdges) {
  const ReferencePath ref = Straight();
  Script in;
  in.next.device = "pad";
  HumanStation st(HumanStation::Kind::kSteer, &ref, &in, Params(), std::nullopt, MuConsTable{}, 0, 1.0, 2.6);
  st.OnFrame(0, FrameAt(0, 0, 0, 0, 10));
  EXPECT_TRUE(st.Command(33'333).has_value());
  in.next.connected = false;
  EXPECT_FALSE(st.Command(66'666).has_value());
  EXPECT_FALSE(st.Command(100'000).has_value());
  auto ev = st.DrainEvents();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].first, "device_unplugged");
  EXPECT_EQ(ev[0].second, "pad");
  EXPECT_TRUE(st.DrainEvents().empty());  // drained
  in.next.connected = true;
  EXPECT_TRUE(st.Command(133'333).has_value());
  ev = st.DrainEvents();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].first, "device_replugged");
  EXPECT_FALSE(st.EndRequested().has_value());
  in.next.end = true;
  in.next.end_reason = "window closed";
  st.Command(166'666);
  ASSERT_TRUE(st.EndRequested().has_value());
  EXPECT_EQ(*st.EndRequested(), "window closed");
}

TEST(HumanStationPose, ArcPoseLiesOnTheCircleOfTheSteerCurvature) {
  // tan(delta) / L = 0.1 1/m: R = 10 m. A quarter circle (arc 5 pi) from the origin heading
  // east ends at (10, 10) heading north.
  const double wheelbase = 2.5;
  const double delta = std::atan(0.1 * wheelbase);
  const PoseCommand p = HumanStation::ArcPose(FrameAt(0, 0, 0, 0, 0), delta, wheelbase, 5 * kPi);
  EXPECT_NEAR(p.x, 10, 1e-9);
  EXPECT_NEAR(p.y, 10, 1e-9);
  EXPECT_NEAR(p.yaw, kPi / 2, 1e-12);
  // Straight: along the heading.
  const PoseCommand q = HumanStation::ArcPose(FrameAt(0, 1, 2, kPi / 2, 0), 0.0, wheelbase, 7);
  EXPECT_NEAR(q.x, 1, 1e-12);
  EXPECT_NEAR(q.y, 9, 1e-12);
}

TEST(HumanStationPose, LookAheadIsSpeedTimesDelaysAndHorizon) {
  const ReferencePath ref = Straight();
  Script in;
  in.next.throttle = 1.0;  // v_cmd = 20 m/s
  MuConsTable mu;
  mu.ranges.push_back({100, 200, 0.5});
  HumanStation st(HumanStation::Kind::kPose, &ref, &in, Params(), std::nullopt, mu, 150'000, 1.0, 2.6);
  st.OnFrame(300'000, FrameAt(100'000, 150, 0, 0, 20));
  const auto m = st.Command(300'000);
  ASSERT_TRUE(m.has_value());
  const auto& p = std::get<PoseCommand>(*m);
  // tau2 = 0.2 s (frame age), tau1 = 0.15 s, horizon 1 s: L = 20 x 1.35 = 27 m, straight ahead.
  EXPECT_NEAR(p.x, 150 + 27, 1e-9);
  EXPECT_NEAR(p.y, 0, 1e-12);
  EXPECT_NEAR(p.speed_ref_mps, 20, 1e-12);
  EXPECT_EQ(p.mu_cons, 0.5);  // the section of the delayed car (s = 150)
  ASSERT_TRUE(st.Display().target.has_value());
}

TEST(HumanStationSmith, ThePredictiveDisplayLeadsTheFrameByTau1) {
  const ReferencePath ref = Straight();
  Script in;
  in.next.throttle = 0.5;  // 10 m/s
  SmithConfig cfg;
  cfg.tau1 = 100'000;
  cfg.initial_speed_mps = 10;
  HumanStation st(HumanStation::Kind::kSmith, &ref, &in, Params(),
                  SmithPredictor(vehicle::SingleTrackParams::Paper(), vehicle::VehicleParams{}, cfg),
                  MuConsTable{}, 100'000, 1.0, 2.6);
  // A frame captured at 0.8 s arrives at 1.0 s: t_d = 0.8 - tau1 = 0.7 s, and the prediction
  // is the car at 1.1 s, P'(1.0) - P'(0.7) = 3 m ahead of the frame at 10 m/s on a straight.
  st.OnFrame(1'000'000, FrameAt(800'000, 50, 0, 0, 10));
  st.Command(1'000'000);
  ASSERT_TRUE(st.Display().predicted.has_value());
  EXPECT_NEAR(st.Display().predicted->x, 53, 0.05);  // P' integration at its own step
  EXPECT_NEAR(st.Display().predicted->y, 0, 1e-6);
}

}  // namespace
}  // namespace teleopsim::teleop

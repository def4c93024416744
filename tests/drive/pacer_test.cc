#include "src/drive/pacer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace teleopsim::drive {
namespace {

// A scripted clock: Now() returns the set time plus `tick` per call (the cost of reading a
// clock), SleepFor advances by the duration plus `overshoot` (the OS's wake-up latency).
class FakeClock final : public PacerClock {
 public:
  FakeClock(double* t, double tick, double overshoot, int* sleeps, int* yields)
      : t_(t), tick_(tick), overshoot_(overshoot), sleeps_(sleeps), yields_(yields) {}
  double Now() override { return *t_ += tick_; }
  void SleepFor(double s) override {
    *t_ += s + overshoot_;
    ++*sleeps_;
  }
  void Yield() override { ++*yields_; }

 private:
  double* t_;
  double tick_, overshoot_;
  int *sleeps_, *yields_;
};

TEST(Pacer, QuantileInterpolates) {
  EXPECT_EQ(Quantile({}, 0.5), 0.0);
  EXPECT_EQ(Quantile({3}, 0.99), 3.0);
  EXPECT_DOUBLE_EQ(Quantile({4, 1, 3, 2}, 0.5), 2.5);  // between the 2nd and 3rd of 1 2 3 4
  EXPECT_DOUBLE_EQ(Quantile({0, 10}, 0.99), 9.9);
}

TEST(Pacer, StatsOnInjectedTimes) {
  double t = 100.0;  // wall clock [s]
  int sleeps = 0, yields = 0;
  WallClockPacer p(2.0, std::make_unique<FakeClock>(&t, 0.0, 0.0, &sleeps, &yields));
  p.Start();
  // speed 2: sim t is due at 100 + t / 2. Five deadlines, reached late by 0, 0, 0.5, 3 and
  // 10 ms (wall time set directly; tick 0 so reading the clock costs nothing).
  const double late_ms[] = {0, 0, 0.5, 3, 10};
  for (int i = 0; i < 5; ++i) {
    const SimTime sim = FromMillis(20.0 * (i + 1));
    t = 100.0 + ToSeconds(sim) / 2 + late_ms[i] * 1e-3;
    if (i == 1) t -= 2e-3;  // early (the loop ran ahead): lateness 0, not negative
    p.MarkDeadline(sim);
  }
  p.MarkFrameShown();
  p.MarkFrameShown();
  t = 100.25;
  p.MarkFrameShown();
  const PacerStats s = p.Stats();
  EXPECT_EQ(s.deadlines, 5);
  EXPECT_EQ(s.missed, 2);  // 3 and 10 ms are over 1 ms; 0.5 is not
  // Sorted 0 0 0.5 3 10: p50 the middle one, p99 at position 3.96 = 3 + 0.96 x 7, max 10.
  // (1e-9 ms: the injected times pass through doubles of ~100 s, resolution ~1e-11 ms.)
  EXPECT_NEAR(s.late_p50_ms, 0.5, 1e-9);
  EXPECT_NEAR(s.late_p99_ms, 3 + 0.96 * 7, 1e-9);
  EXPECT_NEAR(s.late_max_ms, 10, 1e-9);
  EXPECT_EQ(s.frames_shown, 3);
  EXPECT_NEAR(s.wall_s, 0.25, 1e-9);
  EXPECT_NEAR(s.display_fps, 12.0, 1e-6);
}

TEST(Pacer, WaitUntilSleepsThenSpinsOnlyTheLastStretch) {
  double t = 5.0;
  int sleeps = 0, yields = 0;
  // Reading the clock costs 10 us; every sleep wakes 50 us late.
  WallClockPacer p(1.0, std::make_unique<FakeClock>(&t, 10e-6, 50e-6, &sleeps, &yields));
  p.Start();  // start = 5.00001
  p.WaitUntil(FromMillis(20));
  const double due = 5.00001 + 0.020;
  EXPECT_GE(t, due);          // never early
  EXPECT_LT(t, due + 20e-6);  // and out within two clock reads of it
  EXPECT_EQ(sleeps, 1);       // one sleep to 0.2 ms before; the 50 us overshoot leaves 0.15 ms
  EXPECT_LE(yields, 16);      // 0.15 ms / 10 us of spinning at most
  p.MarkDeadline(FromMillis(20));
  EXPECT_LT(p.Stats().late_max_ms, 0.03);
  // Already past: returns without sleeping.
  const int before = sleeps;
  p.WaitUntil(FromMillis(10));
  EXPECT_EQ(sleeps, before);
}

TEST(Pacer, RealClockDeliberateLateness) {
  WallClockPacer p(1.0);
  p.Start();
  p.WaitUntil(FromMillis(10));
  EXPECT_GE(p.Elapsed(), 0.010);  // WaitUntil never returns early
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  p.MarkDeadline(FromMillis(10));
  // sleep_for sleeps at least 5 ms after WaitUntil returned at or after the due time, so the
  // lateness is >= 5 ms exactly; no upper bound (a loaded machine may sleep much longer).
  const PacerStats s = p.Stats();
  EXPECT_EQ(s.deadlines, 1);
  EXPECT_GE(s.late_max_ms, 5.0);
  EXPECT_EQ(s.missed, 1);
  EXPECT_GE(s.wall_s, 0.015);
}

}  // namespace
}  // namespace teleopsim::drive

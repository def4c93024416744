#pragma once
// WallClockPacer: paces `drive`'s loop to the wall clock and measures how well it kept up
// (docs/drive.md, "Pacing"). Sim time t is due at wall time start + t / speed.
//   WaitUntil(t)      sleeps until t is due: std::this_thread::sleep_for until 0.2 ms before, then
//                     re-reads the clock (yielding) for that last stretch at most (the OS's sleep
//                     overshoots by ~0.05-0.1 ms; no busy-wait over the whole period). Returns at
//                     once when t is already past.
//   MarkDeadline(t)   at a command instant t: lateness = max(0, wall elapsed - t / speed).
//   MarkFrameShown()  one window frame drawn.
//   Stats()           deadlines, missed (late > kMissedMs), lateness p50 / p99 / max [ms] (linear
//                     interpolation between order statistics), frames shown, display fps =
//                     frames / wall_s, wall_s = wall time from Start to the last Mark or
//                     WaitUntil.
// The clock is a seam (PacerClock) so that the statistics are tested on injected times.
#include <memory>
#include <vector>

#include "common/sim_time.h"

namespace teleopsim::drive {

inline constexpr double kMissedMs = 1.0;        // a deadline reached later than this is missed
inline constexpr double kSpinWindowS = 0.2e-3;  // WaitUntil's last stretch, re-reading the clock

// The same fields as sim::RealtimeStats (src/sim/simulation.h): teleopsim_drive does not depend
// on teleopsim_sim (it would link SUMO); `drive` copies these fields over.
struct PacerStats {
  long deadlines = 0;
  long missed = 0;
  double late_p50_ms = 0, late_p99_ms = 0, late_max_ms = 0;
  long frames_shown = 0;
  double display_fps = 0;
  double wall_s = 0;
};

class PacerClock {
 public:
  virtual ~PacerClock() = default;
  virtual double Now() = 0;  // [s], monotonic
  virtual void SleepFor(double seconds) = 0;
  virtual void Yield() {}
};

// std::chrono::steady_clock and std::this_thread.
std::unique_ptr<PacerClock> MakeSteadyClock();

class WallClockPacer {
 public:
  explicit WallClockPacer(double speed = 1.0);
  WallClockPacer(double speed, std::unique_ptr<PacerClock> clock);

  void Start();
  void WaitUntil(SimTime t);
  void MarkDeadline(SimTime t);
  void MarkFrameShown();
  PacerStats Stats() const;

  double speed() const { return speed_; }
  double Elapsed() const;  // wall time since Start [s]
  const std::vector<double>& LatenessMs() const { return late_ms_; }

 private:
  double Due(SimTime t) const { return start_ + ToSeconds(t) / speed_; }
  void Touch();

  double speed_;
  std::unique_ptr<PacerClock> clock_;
  double start_ = 0, last_ = 0;
  bool started_ = false;
  std::vector<double> late_ms_;
  long frames_ = 0;
};

// The q-quantile (q in [0, 1]) of `v` by linear interpolation between order statistics (0 when
// empty); exposed for tests.
double Quantile(std::vector<double> v, double q);

}  // namespace teleopsim::drive

#pragma once
// Schedules on the integer microsecond clock (common/sim_time.h), and the loop's one table
// of them (docs/architecture.md, "Schedule table").
//
// A Schedule is a sequence of event instants e_0 < e_1 < ...; Due(t), called once per tick
// with non-decreasing t, is true at the first tick at or after each instant:
//   FromPeriod(p, o): e_k = o + k p                           (p, o whole microseconds)
//   FromRate(f):      e_k = floor(k 10^6 / f + 10^-6)           (30 Hz: 0, 33333, 66666, 100000:
//                                                               no drift against the tick)
// The 10^-6 guards k 10^6 / f landing a rounding error below an integer (f = 50: 20000).
#include <cmath>
#include <cstdint>
#include <string>

#include "common/errors.h"
#include "common/sim_time.h"

namespace teleopsim::sim {

class Schedule {
 public:
  static Schedule FromRate(double rate_hz) {
    TELEOPSIM_CHECK(rate_hz > 0 && std::isfinite(rate_hz), "Schedule rate must be > 0");
    Schedule s;
    s.rate_hz_ = rate_hz;
    return s;
  }
  static Schedule FromPeriod(SimTime period, SimTime offset = 0) {
    TELEOPSIM_CHECK(period > 0 && offset >= 0, "Schedule period must be > 0, offset >= 0");
    Schedule s;
    s.period_ = period;
    s.offset_ = offset;
    s.next_ = offset;
    return s;
  }
  // A schedule that is never due (a block without periodic events).
  static Schedule Never() {
    Schedule s;
    s.never_ = true;
    return s;
  }

  bool Due(SimTime t) {
    if (never_ || t < next_) return false;
    ++k_;
    next_ = period_ > 0 ? offset_ + k_ * period_
                        : static_cast<SimTime>(std::floor(static_cast<double>(k_) * 1e6 / rate_hz_ + 1e-6));
    return true;
  }
  // The instant of event k (for tests and the printed table).
  SimTime Instant(std::int64_t k) const {
    return period_ > 0 ? offset_ + k * period_
                       : static_cast<SimTime>(std::floor(static_cast<double>(k) * 1e6 / rate_hz_ + 1e-6));
  }
  bool never() const { return never_; }

 private:
  Schedule() = default;
  double rate_hz_ = 0;
  SimTime period_ = 0, offset_ = 0;
  bool never_ = false;
  std::int64_t k_ = 0;
  SimTime next_ = 0;
};

// Every rate of the loop, in one place. The loop builds one Schedule per row and fires the
// rows in the phase order of src/sim/loop.h; nothing else in the loop keeps time.
struct ScheduleTable {
  SimTime plant_tick = kPlantTick;    // 1 kHz plant integration (RK4)
  SimTime traffic_period = 20'000;    // SUMO step (scenario sumo.step_s)
  double frame_rate_hz = 30.0;        // downlink frames (camera), paper: 30 fps
  double command_rate_hz = 30.0;      // station commands on the uplink, paper: 30 Hz
  SimTime vehicle_update_period = 0;  // vehicle side's periodic update (SRPT NMPC 20 ms), 0 = none
  SimTime record_period = 10'000;     // trajectory samples and end conditions, 100 Hz
  // Traffic footprints kept for the overlays, which draw the street as it was when the ego
  // passed (nearest snapshot to an instant): 0.5 s puts a car at 50 km/h within 3.5 m of
  // where it was at that instant. Only vehicles near the ego are kept (loop.h kSnapshotRadiusM).
  SimTime snapshot_period = 500'000;

  // Programmer check (aborts): every period a whole number of plant ticks.
  void Check() const;
  // The table as text, one row per schedule (`teleopsim run --print-diagram`).
  std::string Describe() const;
};

}  // namespace teleopsim::sim

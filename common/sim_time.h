#pragma once
// Simulation time: an integer count of microseconds. Seconds as double only at the edges.
// Every rate in the loop (plant 1 kHz, SUMO 50 Hz, NMPC 50 Hz, frames 30 fps) is a schedule
// on this integer clock, so no rate drifts against another (docs/architecture.md, "Time").
#include <cmath>
#include <cstdint>

namespace teleopsim {

using SimTime = std::int64_t;  // [us]

inline constexpr SimTime kMicrosPerSecond = 1'000'000;
inline constexpr SimTime kPlantTick = 1'000;  // 1 kHz plant step [us]

constexpr double ToSeconds(SimTime t) { return static_cast<double>(t) * 1e-6; }
inline SimTime FromSeconds(double s) { return static_cast<SimTime>(std::llround(s * 1e6)); }
inline SimTime FromMillis(double ms) { return static_cast<SimTime>(std::llround(ms * 1e3)); }

}  // namespace teleopsim

#pragma once
// Unit conversions and the angle wrap, defined once for the whole tree (module common/,
// below vehicle/). SI inside the code; degrees and km/h only where a person reads or writes
// a number (parameter files, scenario files, plots, log lines).
//
// Bit-exactness: every conversion multiplies by a constant (x * kRadPerDeg), the form the
// simulator has always used for the limits the plant and the NMPC see. Callers that divide
// instead (x / kRadPerDeg) keep that form themselves; the two can differ in the last bit.
#include <cmath>
#include <numbers>

namespace teleopsim {

inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;  // 0.017453292519943295
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;  // 57.295779513082323
inline constexpr double kKmhPerMps = 3.6;                       // exact: 3600 s/h / 1000 m/km

constexpr double DegToRad(double deg) { return deg * kRadPerDeg; }
constexpr double RadToDeg(double rad) { return rad * kDegPerRad; }

// km/h <-> m/s. KmhToMps divides by 3.6 (the form the scenario loader always used; it is
// not always bit-equal to v * (1 / 3.6)).
constexpr double KmhToMps(double kmh) { return kmh / kKmhPerMps; }
constexpr double MpsToKmh(double mps) { return mps * kKmhPerMps; }

// The angle a, wrapped to (-pi, pi]: a - 2 pi k with k the nearest integer (std::remainder,
// exact for every finite a), and -pi mapped to +pi so the interval is half-open. Used for
// heading errors (Stanley, NMPC frames), SUMO angles and unwrapping path headings.
inline double WrapAngle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

}  // namespace teleopsim

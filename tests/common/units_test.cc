// common/units.h: the angle wrap at and around its +-pi boundary, and the unit conversions'
// round trips and exact values.
#include "common/units.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace teleopsim {
namespace {

constexpr double kPi = std::numbers::pi;
// One ulp at pi: the spacing of doubles in [2, 4).
constexpr double kUlpPi = 2.0 * std::numeric_limits<double>::epsilon();

TEST(WrapAngle, HalfOpenIntervalAtPlusMinusPi) {
  EXPECT_EQ(WrapAngle(kPi), kPi);        // +pi stays
  EXPECT_EQ(WrapAngle(-kPi), kPi);       // -pi is mapped to +pi: (-pi, pi]
  EXPECT_EQ(WrapAngle(2.0 * kPi), 0.0);  // 2 pi is exact in double: a whole turn
  EXPECT_EQ(WrapAngle(-2.0 * kPi), 0.0);
  // Just inside the boundaries nothing moves.
  EXPECT_EQ(WrapAngle(kPi - kUlpPi), kPi - kUlpPi);
  EXPECT_EQ(WrapAngle(-kPi + kUlpPi), -kPi + kUlpPi);
  // Just past +pi the angle comes back one ulp inside -pi: (pi + u) - 2 pi, which
  // std::remainder computes exactly.
  EXPECT_EQ(WrapAngle(kPi + kUlpPi), -kPi + kUlpPi);
  EXPECT_EQ(WrapAngle(-kPi - kUlpPi), kPi - kUlpPi);
}

TEST(WrapAngle, ReducesByWholeTurns) {
  EXPECT_EQ(WrapAngle(0.0), 0.0);
  EXPECT_EQ(WrapAngle(1.0), 1.0);
  EXPECT_EQ(WrapAngle(-1.0), -1.0);
  // 350 deg -> -10 deg; 7 pi / 2 -> -pi / 2; -5 pi / 2 -> -pi / 2. Round-off of 2 pi k only.
  constexpr double kTol = 16 * std::numeric_limits<double>::epsilon();
  EXPECT_NEAR(WrapAngle(DegToRad(350.0)), DegToRad(-10.0), kTol);
  EXPECT_NEAR(WrapAngle(3.5 * kPi), -0.5 * kPi, kTol);
  EXPECT_NEAR(WrapAngle(-2.5 * kPi), -0.5 * kPi, kTol);
  for (int k = -20; k <= 20; ++k) {
    const double a = 0.3 + 2.0 * kPi * k;
    const double w = WrapAngle(a);
    EXPECT_GT(w, -kPi) << k;
    EXPECT_LE(w, kPi) << k;
    EXPECT_NEAR(w, 0.3, 64 * std::numeric_limits<double>::epsilon() * (1 + std::abs(k))) << k;
  }
}

TEST(Units, DegreeConstantsAreTheFormsTheCodeAlwaysUsed) {
  // Bit-equal to the expressions they replace (M_PI / 180.0, 0.017453292519943295, ...).
  EXPECT_EQ(kRadPerDeg, 0.017453292519943295);
  EXPECT_EQ(kDegPerRad, 57.295779513082323);
  EXPECT_EQ(DegToRad(25.0), 25.0 * (std::numbers::pi / 180.0));
  // The shipped steering limits (25 deg, 10 deg/s) convert to the same double whether
  // written x * pi / 180 (multiply first) or x * (pi / 180) (src/sim before common/).
  EXPECT_EQ(DegToRad(25.0), 25.0 * std::numbers::pi / 180.0);
  EXPECT_EQ(DegToRad(10.0), 10.0 * std::numbers::pi / 180.0);
  EXPECT_EQ(DegToRad(180.0), kPi);
  EXPECT_EQ(RadToDeg(kPi), 180.0);
}

TEST(Units, RoundTrips) {
  // deg -> rad -> deg and km/h -> m/s -> km/h: two roundings, so within 2 ulp.
  for (double deg = -720.0; deg <= 720.0; deg += 7.25) {
    EXPECT_NEAR(RadToDeg(DegToRad(deg)), deg, 4 * std::numeric_limits<double>::epsilon() * std::abs(deg))
        << deg;
  }
  for (double kmh = 0.0; kmh <= 250.0; kmh += 2.5) {
    EXPECT_NEAR(MpsToKmh(KmhToMps(kmh)), kmh, 4 * std::numeric_limits<double>::epsilon() * kmh) << kmh;
  }
  EXPECT_EQ(KmhToMps(36.0), 10.0);  // 36 / 3.6 rounds to exactly 10
  EXPECT_EQ(KmhToMps(20.0), 20.0 / 3.6);
  EXPECT_NEAR(KmhToMps(20.0), 5.5555555555555556, 1e-15);  // the paper's V_ref
  EXPECT_EQ(MpsToKmh(10.0), 36.0);
}

}  // namespace
}  // namespace teleopsim

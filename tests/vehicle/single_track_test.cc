// Tests of the paper's single-track models (vehicle/single_track.h), eq. (statesDot).
#include "vehicle/single_track.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <tuple>

#include "common/errors.h"

namespace teleopsim::vehicle {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kDeg = M_PI / 180.0;

// Integrates the 9-state model with u = 0 (constant speed, steer held) from straight driving
// at speed V with steer delta, for duration T at step h; returns the final state.
void Simulate9(const SingleTrackParams& p, double mu, double V, double delta, double T, double h, double* x) {
  for (int i = 0; i < kSt9Size; ++i) x[i] = 0.0;
  x[kSpeed] = V;
  x[kDelta] = delta;
  const double u[kStInputSize] = {0.0, 0.0};
  const int n = static_cast<int>(std::lround(T / h));
  double xn[kSt9Size];
  for (int k = 0; k < n; ++k) {
    SingleTrack9Rk4Step(p, mu, x, u, h, xn);
    for (int i = 0; i < kSt9Size; ++i) x[i] = xn[i];
  }
}

// Paper Table I: K = (m/L)(lr/Cf - lf/Cr) = (1180/3.019)(1.504 - 1.515)/46000 = -9.35e-5.
TEST(SingleTrackParams, PaperUndersteerGradientAndAxleMasses) {
  const SingleTrackParams p = SingleTrackParams::Paper();
  const double K = p.m / p.L() * (p.lr / p.C_alpha_f - p.lf / p.C_alpha_r);
  EXPECT_NEAR(K, -9.35e-5, 0.005e-5);  // rounding of the note's 3 digits
  // m_F g = 1180 * 1.504 / 3.019 * 9.81 = 5767 N (note vehicle-model.md, static axle loads).
  EXPECT_NEAR(p.mF() * p.g, 5767.0, 0.5);
  EXPECT_NEAR(p.mR() * p.g, 5809.0, 0.5);
}

// Steady-state yaw-rate gain r/delta vs the linear bicycle V/(L + K V^2)
// (docs/vehicle.md, reference values: 1.842, 4.628, 7.475 1/s at 20, 50, 80 km/h).
// delta = 0.5 deg keeps a_y <= 1.5 m/s^2 (linear range). The model differs from the linear
// bicycle only by the Fx_F sin(delta) term (Fx_F = f_V m_R g + C_aero V^2 = 157..342 N at a = 0,
// i.e. +0.34 % .. +0.74 % front steer force relative to C_alpha_F) and by zeta < 1 (< 0.05 %),
// so the paper formula must hold within 1 %; with both corrections folded into the linear
// formula it must hold within 2e-4 (small-angle terms O(delta^2) = 8e-5, and settling).
TEST(SingleTrack9, SteadyStateYawRateGainMatchesLinearBicycle) {
  const SingleTrackParams p = SingleTrackParams::Paper();
  const double mu = 0.9;
  const double delta = 0.5 * kDeg;
  const double K = p.m / p.L() * (p.lr / p.C_alpha_f - p.lf / p.C_alpha_r);
  struct Case {
    double kmh, note_gain;
  };
  for (const Case c : {Case{20, 1.842}, Case{50, 4.628}, Case{80, 7.475}}) {
    const double V = c.kmh / 3.6;
    double x[kSt9Size];
    Simulate9(p, mu, V, delta, 8.0, 1e-3, x);
    const double gain = x[kYawRate] / delta;
    SCOPED_TRACE(c.kmh);
    EXPECT_NEAR(V / (p.L() + K * V * V), c.note_gain, 0.0005);  // the note's rounding
    EXPECT_NEAR(gain, c.note_gain, 0.01 * c.note_gain);
    // Corrected linear prediction: stiffnesses zeta_A C_alpha_A, steer force (zeta_F Cf + Fx_F).
    const SingleTrackTyreTerms<double> t =
        SingleTrackTyres<double>(p, mu, x[kBeta], x[kYawRate], delta, V, 0.0);
    const double cf = t.zeta_F * p.C_alpha_f, cr = t.zeta_R * p.C_alpha_r;
    const double Kc = p.m / p.L() * (p.lr / cf - p.lf / cr);
    const double steer_factor = (cf + t.Fx_F) / cf;
    EXPECT_NEAR(gain, steer_factor * V / (p.L() + Kc * V * V), 2e-4 * c.note_gain);
  }
}

// Relaxation, eq. (statesDot) rows 4-5: Fy_A' = V/lambda (zeta C alpha - Fy_A). From straight
// driving with a steer step, in the first 5 ms beta and yaw rate have barely moved, so Fy_F
// follows the first-order lag target (1 - exp(-V t / lambda)), V t / lambda = 0.093 at 20 km/h.
TEST(SingleTrack9, FrontForceFollowsRelaxationLag) {
  const SingleTrackParams p = SingleTrackParams::Paper();
  const double mu = 0.9, V = 20.0 / 3.6, delta = 1.0 * kDeg, T = 0.005;
  double x[kSt9Size];
  Simulate9(p, mu, V, delta, T, 1e-4, x);
  const SingleTrackTyreTerms<double> t0 = SingleTrackTyres<double>(p, mu, 0.0, 0.0, delta, V, 0.0);
  const double target = t0.zeta_F * p.C_alpha_f * t0.alpha_F;  // ~ 802 N
  const double expected = target * (1.0 - std::exp(-V * T / p.relaxation_m));
  // beta and yaw rate grow from zero and reduce alpha_F by ~0.1 % over 5 ms (measured 0.14 %).
  EXPECT_NEAR(x[kFyF], expected, 0.005 * expected);
  EXPECT_LT(x[kFyF], expected);  // the slip angle only decreases as the car responds
  // Without relaxation the force would be the full target: the lag is real (~9 % reached).
  EXPECT_LT(x[kFyF], 0.12 * target);
  EXPECT_NEAR(x[kFyR], 0.0, 0.05 * expected);  // rear responds only via beta and yaw rate
}

// Standstill: max(0.01, V) keeps every derivative finite; the smooth floor is within
// v_floor_smooth/2 of 0.01 at V = 0 (0.5 (0.01 + sqrt(0.01^2 + 1e-3^2)) = 0.0100249).
TEST(SingleTrack9, StandstillGivesFiniteDerivatives) {
  const SingleTrackParams p = SingleTrackParams::Paper();
  double x[kSt9Size] = {0.02, 0.1, 0.3, 500.0, -200.0, 1.0, 2.0, 0.2, 0.0};
  for (double a : {-1.0, -0.05, 0.0, 0.5}) {
    const double u[kStInputSize] = {0.1, a};
    double f[kSt9Size];
    SingleTrack9Derivative(p, 0.9, x, u, f);
    for (int i = 0; i < kSt9Size; ++i) EXPECT_TRUE(std::isfinite(f[i])) << i << " a=" << a;
    // At V = 0 the relaxation rows vanish exactly (V / lambda factor) and so do x_dot, y_dot.
    EXPECT_EQ(f[kFyF], 0.0);
    EXPECT_EQ(f[kPosX], 0.0);
  }
  const SingleTrackTyreTerms<double> t = SingleTrackTyres<double>(p, 0.9, 0.0, 0.0, 0.0, 0.0, 0.0);
  EXPECT_NEAR(t.v_den, 0.0100249, 1e-7);
}

// Eq. (Fxf) branches: a >= 0 exact, a <= -eps exact, and continuity across the blend.
TEST(SingleTrack9, LongitudinalForcesFollowEqFxf) {
  const SingleTrackParams p = SingleTrackParams::Paper();
  const double V = 5.0, aero = 0.4 * 25.0;
  const auto fx = [&](double a) { return SingleTrackTyres<double>(p, 0.9, 0.0, 0.0, 0.0, V, a); };
  // a = 1: Fx_F = 1180 + 0.025 m_R g + 10 = 1180 + 145.2 + 10.
  EXPECT_NEAR(fx(1.0).Fx_F, 1180.0 + 0.025 * p.mR() * 9.81 + aero, 1e-9);
  EXPECT_NEAR(fx(1.0).Fx_R, -0.025 * p.mR() * 9.81, 1e-9);
  // a = -2: total = -2360 + 289.4 + 10, split 0.6 / 0.4.
  const double total = -2360.0 + 0.025 * 1180.0 * 9.81 + aero;
  EXPECT_NEAR(fx(-2.0).Fx_F, 0.6 * total, 1e-9);
  EXPECT_NEAR(fx(-2.0).Fx_R, 0.4 * total, 1e-9);
  // Continuity at both blend ends (round-off only).
  EXPECT_NEAR(fx(-1e-12).Fx_R, fx(0.0).Fx_R, 1e-6);
  EXPECT_NEAR(fx(-p.accel_blend_mps2 + 1e-12).Fx_R, fx(-p.accel_blend_mps2 - 1e-12).Fx_R, 1e-6);
}

// P' (7 states) is the first seven rows of eq. (statesDot) with a = 0.
TEST(SingleTrack7, EqualsFirstSevenRowsOfNineStateWithZeroAccel) {
  const SingleTrackParams p = SingleTrackParams::Paper();
  const double x9[kSt9Size] = {0.01, 0.2, 0.4, 900.0, 600.0, 3.0, -1.0, 0.05, 7.0};
  const double u[kStInputSize] = {0.1, 0.0};
  double f9[kSt9Size], f7[kSt7Size];
  SingleTrack9Derivative(p, 0.9, x9, u, f9);
  SingleTrack7Derivative(p, 0.9, x9, x9[kDelta], x9[kSpeed], f7);
  for (int i = 0; i < kSt7Size; ++i) EXPECT_DOUBLE_EQ(f7[i], f9[i]) << i;
  // RK4 steps agree too when the 9-state has zero steer rate (delta, V constant).
  const double u0[kStInputSize] = {0.0, 0.0};
  double n9[kSt9Size], n7[kSt7Size];
  SingleTrack9Rk4Step(p, 0.9, x9, u0, 0.02, n9);
  SingleTrack7Rk4Step(p, 0.9, x9, x9[kDelta], x9[kSpeed], 0.02, n7);
  for (int i = 0; i < kSt7Size; ++i) EXPECT_NEAR(n7[i], n9[i], 1e-12 * (1 + std::abs(n9[i]))) << i;
}

// RK4 is fourth order: halving h cuts the one-step error by ~2^5 = 32 (local error O(h^5)).
TEST(SingleTrack9, Rk4StepIsFourthOrder) {
  const SingleTrackParams p = SingleTrackParams::Paper();
  const double x0[kSt9Size] = {0.02, 0.3, 0.0, 1500.0, 1200.0, 0.0, 0.0, 0.08, 6.0};
  const double u[kStInputSize] = {0.1, -1.0};
  const auto integrate = [&](double h, int n, double* out) {
    double x[kSt9Size], xn[kSt9Size];
    for (int i = 0; i < kSt9Size; ++i) x[i] = x0[i];
    for (int k = 0; k < n; ++k) {
      SingleTrack9Rk4Step(p, 0.9, x, u, h, xn);
      for (int i = 0; i < kSt9Size; ++i) x[i] = xn[i];
    }
    for (int i = 0; i < kSt9Size; ++i) out[i] = x[i];
  };
  double ref[kSt9Size], a[kSt9Size], b[kSt9Size];
  integrate(0.02 / 256, 256, ref);
  integrate(0.02, 1, a);
  integrate(0.01, 2, b);
  const double ea = std::abs(a[kFyF] - ref[kFyF]), eb = std::abs(b[kFyF] - ref[kFyF]);
  // 2 half steps: 2 * (1/32) = 1/16 of the error; accept 10..24 (higher-order terms).
  EXPECT_GT(ea / eb, 10.0);
  EXPECT_LT(ea / eb, 24.0);
}

// ---- LoadSingleTrackParams (vehicle/params/paper_table1_single_track.yaml) ----

const std::string kShippedSingleTrack =
    std::string(TELEOPSIM_SOURCE_DIR) + "/vehicle/params/paper_table1_single_track.yaml";

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The shipped file with the line of `key` replaced (or removed if replacement is empty),
// written into the build tree; returns its path.
std::string ShippedWithLine(const std::string& name, const std::string& key, const std::string& replacement) {
  const std::regex line("(^|\n)" + key + ":[^\n]*");
  const std::string text = std::regex_replace(ReadFile(kShippedSingleTrack), line,
                                              replacement.empty() ? "$1" : "$1" + replacement);
  const std::string path = std::string(TELEOPSIM_BINARY_DIR) + "/single_track_test_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

// Loading the shipped file gives exactly SingleTrackParams::Paper(), field by field, and the
// Table I fields are the numbers of vehicle/paper_table1.h (exact: same decimal literals).
TEST(LoadSingleTrackParams, ShippedFileIsPaperTableI) {
  const SingleTrackParams p = LoadSingleTrackParams(kShippedSingleTrack);
  const SingleTrackParams q = SingleTrackParams::Paper();
  EXPECT_EQ(p.m, paper_table1::kMassKg);
  EXPECT_EQ(p.Iz, paper_table1::kYawInertiaKgm2);
  EXPECT_EQ(p.lf, paper_table1::kLfM);
  EXPECT_EQ(p.lr, paper_table1::kLrM);
  EXPECT_EQ(p.C_alpha_f, paper_table1::kCorneringStiffnessFrontNPerRad);
  EXPECT_EQ(p.C_alpha_r, paper_table1::kCorneringStiffnessRearNPerRad);
  EXPECT_EQ(p.relaxation_m, paper_table1::kRelaxationLengthM);
  EXPECT_EQ(p.brake_bias, paper_table1::kBrakeBiasFront);
  EXPECT_EQ(p.c_aero, paper_table1::kAeroDragNPerMps2);
  EXPECT_EQ(p.f_roll, paper_table1::kRollingResistance);
  EXPECT_EQ(p.m, 1180.0);  // and Table I itself, so an edit of paper_table1.h is seen too
  EXPECT_EQ(p.C_alpha_f, 46000.0);
  for (const auto& [name, a, b] : {std::tuple{"m", p.m, q.m},
                                   {"Iz", p.Iz, q.Iz},
                                   {"lf", p.lf, q.lf},
                                   {"lr", p.lr, q.lr},
                                   {"C_alpha_f", p.C_alpha_f, q.C_alpha_f},
                                   {"C_alpha_r", p.C_alpha_r, q.C_alpha_r},
                                   {"relaxation_m", p.relaxation_m, q.relaxation_m},
                                   {"brake_bias", p.brake_bias, q.brake_bias},
                                   {"c_aero", p.c_aero, q.c_aero},
                                   {"f_roll", p.f_roll, q.f_roll},
                                   {"g", p.g, q.g},
                                   {"v_floor_mps", p.v_floor_mps, q.v_floor_mps},
                                   {"v_floor_smooth_mps", p.v_floor_smooth_mps, q.v_floor_smooth_mps},
                                   {"accel_blend_mps2", p.accel_blend_mps2, q.accel_blend_mps2},
                                   {"zeta_min", p.zeta_min, q.zeta_min}}) {
    EXPECT_EQ(a, b) << name;
  }
}

TEST(LoadSingleTrackParams, MissingKeyNamed) {
  const std::string path = ShippedWithLine("missing", "Iz", "");
  EXPECT_THAT([&] { LoadSingleTrackParams(path); },
              ThrowsMessage<InputError>(HasSubstr(path + ": Iz: missing")));
}

TEST(LoadSingleTrackParams, NegativeMassRejected) {
  const std::string path = ShippedWithLine("negmass", "m", "m: -1180");
  EXPECT_THAT([&] { LoadSingleTrackParams(path); },
              ThrowsMessage<InputError>(HasSubstr(path + ": m: must be > 0 (got -1180)")));
}

TEST(LoadSingleTrackParams, UnknownKeyAndBadGuardRejected) {
  std::string path = ShippedWithLine("unknown", "g", "g: 9.81\nC_alpha: 46000");
  EXPECT_THAT([&] { LoadSingleTrackParams(path); },
              ThrowsMessage<InputError>(HasSubstr(path + ": C_alpha: unknown parameter")));
  path = ShippedWithLine("zeta", "g", "g: 9.81\nzeta_min: 1.0");
  EXPECT_THAT([&] { LoadSingleTrackParams(path); },
              ThrowsMessage<InputError>(HasSubstr(path + ": zeta_min: must be < 1")));
  path = ShippedWithLine("type", "lf", "lf: long");
  EXPECT_THAT([&] { LoadSingleTrackParams(path); },
              ThrowsMessage<InputError>(HasSubstr(path + ": lf: must be a number (got 'long')")));
}

// An optional guard given in the file replaces the default; the others keep theirs.
TEST(LoadSingleTrackParams, OptionalGuardOverrides) {
  const std::string path = ShippedWithLine("guard", "g", "g: 9.81\naccel_blend_mps2: 0.25");
  const SingleTrackParams p = LoadSingleTrackParams(path);
  EXPECT_EQ(p.accel_blend_mps2, 0.25);
  EXPECT_EQ(p.zeta_min, SingleTrackParams{}.zeta_min);
}

}  // namespace
}  // namespace teleopsim::vehicle

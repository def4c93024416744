// Plant14 internals: fixed-step RK4 stability from the linearised dynamics, equilibrium,
// load transfer arising from the suspension, tyre curve properties.
#include "vehicle/plant14.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <complex>
#include <cstdio>

namespace teleopsim::vehicle {
namespace {

using Jacobian = Eigen::Matrix<double, kP14Size, kP14Size>;

Jacobian NumericalJacobian(const Plant14& plant, const P14Vector& x0, const PlantInput& u) {
  Jacobian J;
  for (int j = 0; j < kP14Size; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(x0[j]));
    P14Vector xp = x0, xm = x0, fp, fm;
    xp[j] += h;
    xm[j] -= h;
    plant.Derivative(xp, u, 0.0, &fp);
    plant.Derivative(xm, u, 0.0, &fm);
    for (int i = 0; i < kP14Size; ++i) J(i, j) = (fp[i] - fm[i]) / (2 * h);
  }
  return J;
}

// Classical RK4 amplification factor R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24.
double Rk4Amplification(std::complex<double> z) {
  return std::abs(1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0);
}

// The stability argument of docs/vehicle.md: at every speed the car is driven at, every
// eigenvalue lambda of the linearised plant gives |R(lambda h)| <= 1 at h = 1 ms, with a
// margin (the stiffest mode's |lambda| h is far below RK4's real-axis limit 2.785).
TEST(Plant14Test, Rk4StableAtOneMillisecondAtAllSpeeds) {
  const VehicleParams p;
  const Plant14 plant(p);
  const PlantInput u;
  constexpr double kH = 1e-3;
  for (const double v : {0.0, 0.3, 1.0, 2.0, 5.56, 13.9, 27.8, 41.7}) {
    const P14Vector x = plant.Equilibrium(0, 0, 0, v);
    Eigen::EigenSolver<Jacobian> es(NumericalJacobian(plant, x, u));
    double max_abs = 0.0, max_amp = 0.0, max_re = -1e9;
    for (int i = 0; i < kP14Size; ++i) {
      const std::complex<double> lam = es.eigenvalues()[i];
      max_abs = std::max(max_abs, std::abs(lam));
      max_re = std::max(max_re, lam.real());
      max_amp = std::max(max_amp, Rk4Amplification(lam * kH));
    }
    std::printf(
        "v = %5.2f m/s: max |lambda| = %6.1f 1/s (|lambda| h = %.3f), max Re = %.2e, "
        "max |R| = %.6f\n",
        v, max_abs, max_abs * kH, max_re, max_amp);
    // 1e-6 above 1: zero eigenvalues (x, y, yaw, wheel angle-free modes) give |R| = 1 up to
    // the finite-difference noise of the Jacobian.
    EXPECT_LE(max_amp, 1.0 + 1e-6) << v;
    EXPECT_LT(max_abs * kH, 0.5) << v;  // 5x margin to the RK4 limit
  }
}

TEST(Plant14Test, EquilibriumHasZeroDerivative) {
  const VehicleParams p;
  const Plant14 plant(p);
  const P14Vector x = plant.Equilibrium(1.0, 2.0, 0.3, 0.0);
  P14Vector xd;
  plant.Derivative(x, PlantInput{}, 0.0, &xd);
  // Round-off of forces ~1e4 N divided by masses ~30 kg: 1e-10 m/s^2.
  for (int i = 0; i < kP14Size; ++i) EXPECT_NEAR(xd[i], 0.0, 1e-10) << "state " << i;
}

TEST(Plant14Test, LateralLoadTransferMatchesStaticMomentBalance) {
  // Steady turn: the left-right wheel-load differences times the half-tracks must balance
  // the roll moment of the tyre forces acting h below the CG (whole-car moment balance);
  // the springs, bars and tyres only distribute it between the axles. No formula for the
  // load transfer is in the plant, so this checks that the dynamics produce it.
  const VehicleParams p;
  const Plant14 plant(p);
  P14Vector x = plant.Equilibrium(0, 0, 0, 15.0);
  PlantInput u;
  u.steer = 0.02;
  const double re = p.tyre_rolling_radius_m;
  for (int k = 0; k < 6000; ++k) {
    // Drive torque ~ resistances so the speed stays near 15 m/s.
    for (int i = 0; i < 2; ++i) u.drive_torque[i] = 0.5 * re * (0.025 * p.mass_kg * 9.81 + 0.4 * 225.0);
    plant.Step(1e-3, u, &x);
  }
  P14Vector xd;
  PlantOutputs out;
  plant.Derivative(x, u, 0.0, &xd, &out);
  double sum_fy = 0.0, roll_moment = 0.0;
  for (int i = 0; i < kNumWheels; ++i) {
    sum_fy += i < 2 ? std::sin(u.steer) * out.fx[i] + std::cos(u.steer) * out.fy[i] : out.fy[i];
    roll_moment += plant.corner_y(i) * out.fz[i];
  }
  ASSERT_GT(sum_fy, 1500.0);  // a real turn (a_y ~ 1.5 m/s^2)
  // Moment about the CG's ground projection: sum y_i Fz_i = -h sum Fy + roll/heave inertia
  // terms, which vanish in the steady turn. 0.2 %: what is left of the roll transient
  // after 6 s (measured: < 0.01 %).
  EXPECT_NEAR(roll_moment, -p.cg_height_m * sum_fy, 0.002 * p.cg_height_m * sum_fy);
}

TEST(Plant14Test, TyreCurveStiffnessAndPeak) {
  const VehicleParams p;
  const MagicFormulaTyre tyre(p);
  const double fz = 3000.0;
  // Small-slip slope equals the cornering stiffness (C = B C D by construction); 1e-5 slip
  // keeps the cubic term below 1e-8 relative.
  EXPECT_NEAR(tyre.Forces(fz, 1.0, 0.0, 1e-5).fy / 1e-5, tyre.CorneringStiffness(fz),
              1e-4 * tyre.CorneringStiffness(fz));
  // The same stiffness on ice: friction scales only the peak.
  EXPECT_NEAR(tyre.Forces(fz, 0.3, 0.0, 1e-5).fy / 1e-5, tyre.CorneringStiffness(fz),
              1e-3 * tyre.CorneringStiffness(fz));
  // Peak = mu Fz (sin reaches 1 at some slip): scan.
  double peak = 0.0;
  for (double s = 0.0; s < 1.5; s += 1e-3) peak = std::max(peak, tyre.Forces(fz, 0.3, 0.0, s).fy);
  EXPECT_NEAR(peak, 0.3 * fz, 1e-3 * fz);
  // Combined slip: braking at kappa = -0.1 cuts the side force at 3 deg of slip.
  const double fy_pure = tyre.Forces(fz, 1.0, 0.0, 0.05).fy;
  const double fy_comb = tyre.Forces(fz, 1.0, -0.1, 0.05).fy;
  EXPECT_NEAR(fy_comb / fy_pure, 1.0 / std::sqrt(1.0 + 0.64), 1e-12);  // B_yk kappa = 0.8
}

}  // namespace
}  // namespace teleopsim::vehicle

// Speed of the plant and of the NMPC's model (issue 2, "Speed"): one 1 ms step of the 14-dof
// Car (target < 5 us, i.e. >= 200x real time on one core), one Plant14 derivative, and one
// 9-state single-track derivative with its full Jacobian (forward-mode AutoDiff over the
// 9 states + 2 inputs) and without.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <unsupported/Eigen/AutoDiff>

#include "common/units.h"
#include "vehicle/autodiff_atan.h"  // before the model is instantiated on AutoDiffScalar
#include "vehicle/car.h"
#include "vehicle/single_track.h"

namespace teleopsim::vehicle {
namespace {

// Cornering at 50 km/h on a friction field and in wind: every code path of a normal tick.
void BM_CarStep1ms(benchmark::State& state) {
  const VehicleParams p;
  const UniformEnvironment env(0.8, Eigen::Vector2d(3.0, -5.0));
  Car car(p, 0, 0, 0, 50.0 / 3.6);
  CarCommand cmd;
  cmd.speed_ref_mps = 50.0 / 3.6;
  cmd.steer_angle_rad = DegToRad(2.0);
  for (int k = 0; k < 2000; ++k) car.Step(1e-3, cmd, env);  // settle into the turn
  for (auto _ : state) {
    benchmark::DoNotOptimize(car.Step(1e-3, cmd, env));
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(1e-3 * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CarStep1ms);

void BM_Plant14Derivative(benchmark::State& state) {
  const VehicleParams p;
  const Plant14 plant(p);
  P14Vector x = plant.Equilibrium(0, 0, 0, 50.0 / 3.6), xd{};
  x[kVy] = 0.1;
  x[kR] = 0.1;
  for (int i = 0; i < kNumWheels; ++i) x[kSlipLat0 + i] = 0.01;
  PlantInput u;
  u.steer = 0.02;
  for (auto _ : state) {
    plant.Derivative(x, u, 0.0, &xd);
    benchmark::DoNotOptimize(xd);
  }
}
BENCHMARK(BM_Plant14Derivative);

void SingleTrackState(double* x, double* u) {
  const double v[kSt9Size] = {0.01, 0.2, 0.3, 900.0, 850.0, 10.0, 5.0, 0.05, 20.0 / 3.6};
  for (int i = 0; i < kSt9Size; ++i) x[i] = v[i];
  u[kSteerRate] = 0.05;
  u[kAccel] = 0.3;
}

void BM_SingleTrack9Derivative(benchmark::State& state) {
  const SingleTrackParams p = SingleTrackParams::Paper();
  double x[kSt9Size], u[kStInputSize], xd[kSt9Size];
  SingleTrackState(x, u);
  for (auto _ : state) {
    SingleTrack9Derivative<double>(p, 0.8, x, u, xd);
    benchmark::DoNotOptimize(xd);
  }
}
BENCHMARK(BM_SingleTrack9Derivative);

void BM_SingleTrack9DerivativeJacobian(benchmark::State& state) {
  constexpr int kNz = kSt9Size + int{kStInputSize};  // (x, u): 11 derivative directions
  using Deriv = Eigen::Matrix<double, kNz, 1>;
  using AD = Eigen::AutoDiffScalar<Deriv>;
  const SingleTrackParams p = SingleTrackParams::Paper();
  double x0[kSt9Size], u0[kStInputSize];
  SingleTrackState(x0, u0);
  Eigen::Matrix<double, kSt9Size, kNz> jac;
  for (auto _ : state) {
    AD x[kSt9Size], u[kStInputSize], xd[kSt9Size];
    for (int i = 0; i < kSt9Size; ++i) x[i] = AD(x0[i], kNz, i);
    for (int i = 0; i < kStInputSize; ++i) u[i] = AD(u0[i], kNz, kSt9Size + i);
    SingleTrack9Derivative<AD>(p, 0.8, x, u, xd);
    for (int i = 0; i < kSt9Size; ++i) jac.row(i) = xd[i].derivatives().transpose();
    benchmark::DoNotOptimize(jac.data());
  }
}
BENCHMARK(BM_SingleTrack9DerivativeJacobian);

}  // namespace
}  // namespace teleopsim::vehicle

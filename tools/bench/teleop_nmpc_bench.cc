// Benchmark of the SRPT NMPC (teleop/nmpc.h) on closed-loop sequences that need no SUMO:
// the 9-state single-track model (with stiffer tyres than the NMPC's model, a deliberate
// mismatch) as the plant, driven by SrptController at 50 Hz along a double lane change and a
// slalom, with the paper's delays as constants (downlink 230 ms, uplink 60 ms) between the
// plant and the look-ahead pose selector.
//
// Reported per sequence (Google Benchmark counters): solves, mean/p50/p99/max solve ms,
// mean and max iterations, failures, fallbacks, the shares of the solve time spent in our
// function evaluations and in Ipopt's KKT solves (MUMPS), and the RMS lateral deviation.
// BM_Replay re-solves the recorded double-lane-change problems with each Hessian mode and
// with the real-time iteration (arg 4, teleop/nmpc_rti.h), so they are compared on identical
// problems; BM_ClosedLoop/Rti_* drives the sequences with the RTI solver.
//
// Run one core: taskset -c 1 build/bench/teleop_nmpc_bench
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "teleop/nmpc.h"
#include "teleop/nmpc_hessian.h"
#include "teleop/nmpc_io.h"
#include "teleop/nmpc_ocp.h"
#include "teleop/path.h"
#include "teleop/pose_selector.h"
#include "teleop/srpt_controller.h"
#include "vehicle/single_track.h"

namespace {

using namespace teleopsim;
using namespace teleopsim::teleop;
namespace vs = teleopsim::vehicle;

constexpr double kPi = M_PI;

// Smooth 0 -> 1 ramp over [s0, s0 + len] (half cosine).
double Ramp(double s, double s0, double len) {
  if (s <= s0) return 0.0;
  if (s >= s0 + len) return 1.0;
  return 0.5 - 0.5 * std::cos(kPi * (s - s0) / len);
}

struct Scenario {
  std::string name;
  double length_m;
  double v_ref_mps;
  double mu_cons;
  std::function<double(double)> offset;  // lateral offset of the reference [m] vs arc length
};

// Double lane change: 3.5 m to the left over 25 m, hold 20 m, back over 25 m (ISO 3888-1
// proportions stretched for 20 km/h). Slalom: 1.5 m amplitude, 36 m wavelength, 4 periods.
Scenario DoubleLaneChange(double v_kmh) {
  return {"dlc_" + std::to_string(static_cast<int>(v_kmh)) + "kmh", 150.0, v_kmh / 3.6, 0.9,
          [](double s) { return 3.5 * (Ramp(s, 30.0, 25.0) - Ramp(s, 75.0, 25.0)); }};
}
Scenario Slalom() {
  return {"slalom_20kmh", 190.0, 20.0 / 3.6, 0.9, [](double s) {
            if (s < 30.0 || s > 30.0 + 4 * 36.0) return 0.0;
            const double env = Ramp(s, 30.0, 9.0) * (1.0 - Ramp(s, 30.0 + 4 * 36.0 - 9.0, 9.0));
            return 1.5 * env * std::sin(2 * kPi * (s - 30.0) / 36.0);
          }};
}

ReferencePath MakePath(const Scenario& sc) {
  std::vector<Eigen::Vector2d> pts;
  for (double x = 0.0; x <= sc.length_m + 40.0; x += 1.0) pts.emplace_back(x, 0.0);
  return ReferencePath::FromPolyline(pts, 0.25).WithLateralOffset(sc.offset);
}

struct LoopResult {
  NmpcStats stats;
  double rms_lateral_m = 0, max_lateral_m = 0, min_speed_mps = 1e9;
  double eval_ms = 0, linear_ms = 0, wall_ms = 0;
  int max_iterations = 0;
  std::vector<double> cpu_ms;
};

// The closed loop: plant at 1 kHz (RK4), controller at 50 Hz, frames at 30 fps.
LoopResult RunClosedLoop(const Scenario& sc, const NmpcConfig& nmpc_cfg,
                         const std::string& record_path = "") {
  const ReferencePath path = MakePath(sc);
  vs::SingleTrackParams model = vs::SingleTrackParams::Paper();
  vs::SingleTrackParams plant = model;
  plant.C_alpha_f *= 1.2;  // plant/model mismatch (vehicle-model note: 46 kN/rad is low)
  plant.C_alpha_r *= 1.2;
  SrptConfig srpt_cfg;
  srpt_cfg.time_budget_ms = 0;  // the benchmark reports times; it does not act on them
  srpt_cfg.record_path = record_path;
  SrptController ctl(model, nmpc_cfg, srpt_cfg);
  LookAheadPoseSelector selector(&path);

  double x[vs::kSt9Size] = {};
  x[vs::kSpeed] = sc.v_ref_mps;
  const SimTime dt = kPlantTick, t_end = FromSeconds(sc.length_m / sc.v_ref_mps);
  const SimTime tau2 = FromMillis(230), tau1 = FromMillis(60);
  std::deque<StateFrame> downlink;
  std::deque<std::pair<SimTime, PoseCommand>> uplink;
  vs::CarCommand cmd;
  LoopResult out;
  double sum_sq = 0.0, dist = 0.0;
  int frame = 0;
  for (SimTime t = 0; t < t_end; t += dt) {
    const double V = x[vs::kSpeed];
    // 30 fps frames, arriving tau2 later at the station.
    if (t >= FromSeconds(frame / 30.0)) {
      StateFrame f;
      f.capture_time = t;
      f.x = x[vs::kPosX], f.y = x[vs::kPosY], f.yaw = x[vs::kYaw], f.speed = V;
      downlink.push_back(f);
      ++frame;
    }
    while (!downlink.empty() && downlink.front().capture_time + tau2 <= t) {
      const PoseCommand p = selector.Select(downlink.front(), t, sc.v_ref_mps, sc.mu_cons);
      uplink.emplace_back(t + tau1, p);
      downlink.pop_front();
    }
    while (!uplink.empty() && uplink.front().first <= t) {
      ctl.OnPose(t, uplink.front().second);
      uplink.pop_front();
    }
    double u[vs::kStInputSize];
    if (t % FromSeconds(0.02) == 0) {
      double f[vs::kSt9Size];
      const double u_now[vs::kStInputSize] = {0.0, 0.0};
      vs::SingleTrack9Derivative(plant, 1.0, x, u_now, f);
      vs::CarState s;
      s.x = x[vs::kPosX], s.y = x[vs::kPosY], s.yaw = x[vs::kYaw];
      s.vx = V * std::cos(x[vs::kBeta]), s.vy = V * std::sin(x[vs::kBeta]);
      s.yaw_rate = x[vs::kYawRate];
      s.ay = V * (f[vs::kBeta] + x[vs::kYawRate]);
      s.steer = x[vs::kDelta];
      cmd = ctl.Update(t, s);
      const NmpcResult& r = ctl.LastResult();
      out.eval_ms += r.eval_ms;
      out.linear_ms += r.linear_solver_ms;
      out.max_iterations = std::max(out.max_iterations, r.iterations);
      if (ctl.Stats().solves > static_cast<int>(out.cpu_ms.size())) out.cpu_ms.push_back(r.cpu_ms);
    }
    // Actuators: steer rate limited to 10 deg/s, angle to 25 deg; longitudinal a = a_ff +
    // k_p (v_ref - V) (the cruise PI's proportional part, k_p = 1 1/s), brake_to_stop 3 m/s^2.
    const double rate_max = 10.0 * kPi / 180.0, steer_max = 25.0 * kPi / 180.0;
    u[vs::kSteerRate] = std::clamp(cmd.steer_rate_radps, -rate_max, rate_max);
    if ((x[vs::kDelta] >= steer_max && u[vs::kSteerRate] > 0) ||
        (x[vs::kDelta] <= -steer_max && u[vs::kSteerRate] < 0))
      u[vs::kSteerRate] = 0.0;
    u[vs::kAccel] =
        cmd.brake_to_stop ? (V > 0.05 ? -3.0 : 0.0) : cmd.accel_ff_mps2 + 1.0 * (cmd.speed_ref_mps - V);
    double xn[vs::kSt9Size];
    vs::SingleTrack9Rk4Step(plant, 1.0, x, u, ToSeconds(dt), xn);
    std::copy(xn, xn + vs::kSt9Size, x);
    const PathProjection pr = path.Project(Eigen::Vector2d(x[vs::kPosX], x[vs::kPosY]));
    const double ds = x[vs::kSpeed] * ToSeconds(dt);
    sum_sq += pr.lateral * pr.lateral * ds;
    dist += ds;
    out.max_lateral_m = std::max(out.max_lateral_m, std::abs(pr.lateral));
    out.min_speed_mps = std::min(out.min_speed_mps, x[vs::kSpeed]);
  }
  out.stats = ctl.Stats();
  out.rms_lateral_m = std::sqrt(sum_sq / std::max(dist, 1e-9));
  for (double ms : out.stats.solve_ms) out.wall_ms += ms;
  return out;
}

NmpcConfig BenchConfig(NmpcHessian h) {
  NmpcConfig c;
  c.hessian = h;
  c.deadline_ms = 0;  // measure the natural solve time
  return c;
}

void Report(benchmark::State& state, const NmpcStats& st, const std::vector<double>& cpu_ms, double eval_ms,
            double linear_ms, double wall_ms, int max_it) {
  NmpcStats cpu;  // the same distribution over thread CPU time (robust to other load)
  cpu.solve_ms = cpu_ms;
  state.counters["cpu_mean_ms"] = cpu.MeanMs();
  state.counters["cpu_p99_ms"] = cpu.PercentileMs(99);
  state.counters["cpu_max_warm_ms"] =
      cpu_ms.size() > 1 ? *std::max_element(cpu_ms.begin() + 1, cpu_ms.end()) : 0.0;
  state.counters["cpu_argmax_warm"] =
      cpu_ms.size() > 1 ? std::max_element(cpu_ms.begin() + 1, cpu_ms.end()) - cpu_ms.begin() : 0;
  state.counters["solves"] = st.solves;
  state.counters["mean_ms"] = st.MeanMs();
  state.counters["p50_ms"] = st.PercentileMs(50);
  state.counters["p99_ms"] = st.PercentileMs(99);
  state.counters["max_ms"] = st.MaxMs();
  // The first solve starts cold (initialisation, no deadline in real use): max of the rest.
  state.counters["max_warm_ms"] =
      st.solve_ms.size() > 1 ? *std::max_element(st.solve_ms.begin() + 1, st.solve_ms.end()) : 0.0;
  state.counters["first_ms"] = st.solve_ms.empty() ? 0.0 : st.solve_ms.front();
  state.counters["mean_it"] = st.MeanIterations();
  state.counters["max_it"] = max_it;
  state.counters["failures"] = st.failures;
  state.counters["fallbacks"] = st.fallbacks;
  state.counters["eval_share"] = wall_ms > 0 ? eval_ms / wall_ms : 0;
  state.counters["kkt_share"] = wall_ms > 0 ? linear_ms / wall_ms : 0;
}

void BM_ClosedLoop(benchmark::State& state, Scenario sc, NmpcSolver solver) {
  NmpcConfig cfg = BenchConfig(NmpcHessian::kEulerExact);
  cfg.solver = solver;
  LoopResult r;
  for (auto _ : state) r = RunClosedLoop(sc, cfg);
  Report(state, r.stats, r.cpu_ms, r.eval_ms, r.linear_ms, r.wall_ms, r.max_iterations);
  state.counters["rms_lat_m"] = r.rms_lateral_m;
  state.counters["max_lat_m"] = r.max_lateral_m;
  state.counters["min_v_mps"] = r.min_speed_mps;
}
BENCHMARK_CAPTURE(BM_ClosedLoop, dlc_20kmh, DoubleLaneChange(20), NmpcSolver::kIpopt)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoop, slalom_20kmh, Slalom(), NmpcSolver::kIpopt)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoop, dlc_30kmh, DoubleLaneChange(30), NmpcSolver::kIpopt)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
// The same closed loops with the real-time-iteration solver (BM_ClosedLoop/Rti_...).
BENCHMARK_CAPTURE(BM_ClosedLoop, Rti_dlc_20kmh, DoubleLaneChange(20), NmpcSolver::kRti)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ClosedLoop, Rti_slalom_20kmh, Slalom(), NmpcSolver::kRti)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// Replays the problems a closed-loop run recorded (as `teleopsim bench nmpc` does from a file)
// with each Hessian mode: 0 Gauss-Newton, 1 + kinematic, 2 Euler-exact, 3 limited-memory,
// and 4: the real-time iteration (its own Gauss-Newton QP; no Ipopt).
const std::vector<NmpcProblem>& RecordedDlc() {
  static const std::vector<NmpcProblem> problems = [] {
    const std::string file = "/tmp/teleopsim_nmpc_bench_dlc20.jsonl";
    RunClosedLoop(DoubleLaneChange(20), BenchConfig(NmpcHessian::kEulerExact), file);
    return ReadNmpcProblems(file);
  }();
  return problems;
}

void BM_Replay(benchmark::State& state) {
  const std::vector<NmpcProblem>& problems = RecordedDlc();
  const bool rti = state.range(0) == 4;
  NmpcConfig cfg = BenchConfig(rti ? NmpcHessian::kGaussNewton : static_cast<NmpcHessian>(state.range(0)));
  if (rti) cfg.solver = NmpcSolver::kRti;
  NmpcStats st;
  std::vector<double> cpu;
  double eval = 0, lin = 0, wall = 0;
  int max_it = 0;
  for (auto _ : state) {
    Nmpc nmpc(vs::SingleTrackParams::Paper(), cfg);
    for (const NmpcProblem& p : problems) {
      const NmpcResult r = nmpc.Solve(p);
      ++st.solves;
      st.total_iterations += r.iterations;
      st.solve_ms.push_back(r.wall_ms);
      cpu.push_back(r.cpu_ms);
      if (!IsUsable(r.status)) ++st.failures;
      eval += r.eval_ms, lin += r.linear_solver_ms, wall += r.wall_ms;
      max_it = std::max(max_it, r.iterations);
    }
  }
  Report(state, st, cpu, eval, lin, wall, max_it);
}
BENCHMARK(BM_Replay)->DenseRange(0, 4)->Iterations(1)->Unit(benchmark::kMillisecond);

// One evaluation of the Euler-exact Hessian of the Lagrangian (all N = 50 stages) at a
// rolled-out point with unit multipliers: arg 0 = the split tyre evaluation (used), 1 = the
// nested AutoDiff over all 9 curved variables (the reference it is tested against).
void BM_HessianEuler(benchmark::State& state) {
  NmpcProblem p;
  p.x0[vs::kSpeed] = 20.0 / 3.6;
  p.target_V = {5.6, 0.4, 0.1};
  p.v_ref_mps = 20.0 / 3.6;
  NmpcOcp ocp(vs::SingleTrackParams::Paper(), NmpcConfig{});
  ocp.SetProblem(p);
  NmpcLagrangianHessian hessian(&ocp);
  hessian.set_reference_curvature(state.range(0) == 1);
  std::vector<double> w(ocp.layout().n());
  ocp.Rollout(0.05, 0.2, 0.1, w.data());
  const std::vector<double> lambda(ocp.layout().m(), 1.0);
  std::vector<double> v(hessian.num_entries());
  for (auto _ : state) {
    hessian.Values(w.data(), 1.0, lambda.data(), v.data());
    benchmark::DoNotOptimize(v.data());
  }
}
BENCHMARK(BM_HessianEuler)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

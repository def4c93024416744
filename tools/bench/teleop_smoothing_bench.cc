// Benchmark of SmoothInTube (teleop/reference_smoothing.h) on 2 km centre lines that need no
// SUMO:
//  - BM_SmoothOsmLike: 600 segments of 2-5 m, each turning 3-10 deg left or right (2.1 km of
//    OSM-like kinks, a fixed pseudo-random sequence);
//  - BM_SmoothJunctions: straights of 60-100 m with lane-join kinks of 2 deg between right
//    angle junction turns, the two real turns of tests/teleop/reference_smoothing_test.cc
//    (lane shapes of SUMO's tools/game/DRT/osm.net.xml, internal-lane radius 4.5 and 6.7 m)
//    placed one after the other, left and right, 20 turns in 2.1 km: the worst case for the
//    method, whose cost grows with the number of places near a bound.
// Arg: tube half-width in cm (50, 100). Counters: length [m], max curvature [1/m], max offset
// [m], max curvature jump between samples [1/m], max curvature rate [1/m^2]; bound
// 1 / (6.5 m * 1.08).
//
// Run one core: taskset -c 1 build/release/bench/teleop_smoothing_bench
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <vector>

#include "teleop/reference_smoothing.h"
#include "tests/teleop/osm_like.h"

namespace {

using teleopsim::teleop::MeasureReference;
using teleopsim::teleop::ReferencePath;
using teleopsim::teleop::ReferenceQuality;
using teleopsim::teleop::SmoothInTube;
using teleopsim::teleop::TubeSmoothing;
using Points = std::vector<Eigen::Vector2d>;

using teleopsim::teleop::testing::OsmLike;

// Junction turns from the last point of the incoming lane: the internal lane and the first
// 20 m of the outgoing lane (tests/teleop/reference_smoothing_test.cc, kRightTurnA/B).
const Points kTurnA = {{2296.50, 1105.93}, {2297.41, 1104.40}, {2297.57, 1103.01},
                       {2296.97, 1101.73}, {2295.61, 1100.59}, {2278.61, 1090.03}};
const Points kTurnB = {{2130.16, 1168.91}, {2128.71, 1171.16}, {2128.41, 1173.24},
                       {2129.28, 1175.15}, {2131.30, 1176.90}, {2148.15, 1187.67}};

// Appends turn to p, rigidly moved so that it starts at p's end along heading (its incoming
// lane ran along in_dir), mirrored for a left turn; heading becomes its outgoing one.
void AppendTurn(Points& p, double& heading, const Points& turn, const Eigen::Vector2d& in_dir, bool left) {
  const Eigen::Rotation2Dd to_lane(-std::atan2(in_dir.y(), in_dir.x())), to_route(heading);
  const Eigen::Vector2d start = p.back();
  for (std::size_t i = 1; i < turn.size(); ++i) {
    Eigen::Vector2d d = to_lane * (turn[i] - turn[0]);
    if (left) d.y() = -d.y();
    p.push_back(start + to_route * d);
  }
  const Eigen::Vector2d out = p.back() - p[p.size() - 2];
  heading = std::atan2(out.y(), out.x());
}

Points Junctions(int turns) {
  Points p{{0, 0}};
  double heading = 0.0;
  for (int t = 0; t < turns; ++t) {
    // A straight of 60-100 m in 3 lanes' shapes, joined with 2 deg kinks.
    const double len = 60.0 + 40.0 * ((t * 7) % 5) / 4.0;
    for (int piece = 0; piece < 3; ++piece) {
      heading += (piece == 1 ? 2.0 : -1.0) * M_PI / 180.0;
      p.push_back(p.back() + len / 3.0 * Eigen::Vector2d(std::cos(heading), std::sin(heading)));
    }
    const bool use_a = t % 2 == 0;
    const Points& turn = use_a ? kTurnA : kTurnB;
    const Eigen::Vector2d in_dir = use_a ? Eigen::Vector2d(2296.50 - 2284.61, 1105.93 - 1120.47)
                                         : Eigen::Vector2d(2130.16 - 2171.92, 1168.91 - 1121.03);
    AppendTurn(p, heading, turn, in_dir, (t / 2) % 2 == 1);
  }
  return p;
}

void Report(benchmark::State& state, const ReferencePath& ref, const Points& c) {
  const ReferenceQuality q = MeasureReference(ref, c);
  state.counters["length_m"] = q.length_m;
  state.counters["max_curvature"] = q.max_curvature;
  state.counters["max_offset_m"] = q.max_offset_m;
  state.counters["max_jump"] = q.max_curvature_jump;
  state.counters["max_rate"] = q.max_curvature_rate;
}

void Run(benchmark::State& state, const Points& c) {
  TubeSmoothing p;
  p.tube_m = static_cast<double>(state.range(0)) / 100.0;
  p.max_curvature = 1.0 / (6.5 * 1.08);
  ReferencePath ref;
  for (auto _ : state) {
    ref = SmoothInTube(c, p);
    benchmark::DoNotOptimize(ref);
  }
  Report(state, ref, c);
}

void BM_SmoothOsmLike(benchmark::State& state) { Run(state, OsmLike(600, 3)); }
BENCHMARK(BM_SmoothOsmLike)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond);

void BM_SmoothJunctions(benchmark::State& state) { Run(state, Junctions(20)); }
BENCHMARK(BM_SmoothJunctions)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace

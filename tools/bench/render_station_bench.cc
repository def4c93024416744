// The station's window (src/render/station_view.h) per frame, both cameras at 960 x 600 on a
// street grid of 40 lanes with 20 road users in the frame and 20 predicted (smith's ghost and
// outlines): `teleopsim drive` draws one per displayed frame beside the simulation, so 30 fps
// needs it well under 10 ms (issue 15).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "src/render/station_view.h"

namespace teleopsim::render {
namespace {

// Five streets each way, 80 m apart and 400 m long; each street two edges (one per direction)
// of two 3.2 m lanes, a point every 10 m: 40 lanes.
std::vector<LaneShape> Grid() {
  std::vector<LaneShape> lanes;
  for (int dir = 0; dir < 2; ++dir) {
    for (int k = 0; k < 5; ++k) {
      for (int way = 0; way < 2; ++way) {
        for (int i = 0; i < 2; ++i) {
          LaneShape l;
          l.edge_id = {'e', static_cast<char>('0' + dir), static_cast<char>('0' + k),
                       static_cast<char>('0' + way)};
          l.index = i;
          l.width_m = 3.2;
          const double off = (way == 0 ? -1 : 1) * (1.6 + 3.2 * i);  // right of the centre line
          for (int s = 0; s <= 40; ++s) {
            const double along = way == 0 ? -200 + 10 * s : 200 - 10 * s;
            const double across = 80.0 * (k - 2) + off;
            l.shape.push_back(dir == 0 ? Eigen::Vector2d(along, across) : Eigen::Vector2d(across, along));
          }
          lanes.push_back(l);
        }
      }
    }
  }
  return lanes;
}

teleop::StationDisplay Display() {
  teleop::StationDisplay d;
  teleop::StateFrame f;
  f.capture_time = 10'000'000;
  f.x = 5;
  f.y = -1.6;
  f.speed = 12;
  for (int i = 0; i < 20; ++i) {
    const double s = -40 + 6.0 * i;
    f.street.users.push_back({std::to_string(i), teleop::RoadUserKind::kVehicle, s, i % 2 ? 1.6 : -4.8,
                              i % 2 ? std::numbers::pi : 0.0, 10, 4.5, 1.8});
  }
  f.street.signal = teleop::SignalAhead{"J", 'r', 55};
  d.latest = f;
  d.latest_received = f.capture_time + 120'000;
  teleop::StateFrame p = f;
  p.x += 3;
  for (auto& u : p.street.users) u.x += (u.yaw == 0 ? 2.0 : -2.0);
  d.predicted = p;
  d.input.device = "bench";
  d.input.steer = 0.2;
  d.input.throttle = 0.5;
  d.uplink_nominal_ms = 80;
  return d;
}

void BM_StationView(benchmark::State& state, StationCamera camera) {
  const auto lanes = Grid();
  const auto d = Display();
  StationViewOptions o;
  o.camera = camera;
  o.mode = "smith";
  o.display_fps = 30;
  for (auto _ : state) benchmark::DoNotOptimize(DrawStationView(lanes, d, 10'200'000, o));
  state.counters["lanes"] = static_cast<double>(lanes.size());
}
BENCHMARK_CAPTURE(BM_StationView, chase, StationCamera::kChase)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StationView, birdseye, StationCamera::kBirdsEye)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace teleopsim::render

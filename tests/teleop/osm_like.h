#pragma once
// An OSM-like centre line for the smoothing tests and benchmark: n segments of 2-5 m, each
// turning 3-10 deg left or right (a fixed linear congruential sequence, so the input is the
// same on every platform).
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

namespace teleopsim::teleop::testing {

inline std::vector<Eigen::Vector2d> OsmLike(int n, std::uint32_t seed) {
  std::vector<Eigen::Vector2d> p{{0, 0}};
  double heading = 0.0;
  auto next = [&]() {
    seed = seed * 1103515245u + 12345u;
    return static_cast<double>((seed >> 16) & 0x7fff) / 32767.0;
  };
  for (int i = 0; i < n; ++i) {
    const double len = 2.0 + 3.0 * next();
    const double turn = (3.0 + 7.0 * next()) * M_PI / 180.0 * (next() < 0.5 ? -1.0 : 1.0);
    heading += turn;
    p.emplace_back(p.back() + len * Eigen::Vector2d(std::cos(heading), std::sin(heading)));
  }
  return p;
}

}  // namespace teleopsim::teleop::testing

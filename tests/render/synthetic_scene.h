#pragma once
// A deterministic synthetic scene for the render tests, the example images and the render
// benchmark: a ~0.8 km two-lane road (plus one oncoming lane) with the paper's section
// sequence (A, B cornering; C double lane change; D corner on mu = 0.3; E corner in a
// 100 km/h diagonal wind; F slalom), a crossing road with junction-internal lanes, parked
// and moving traffic, and up to four fake modes whose deviations grow with the curvature
// demand and a mode-specific lag (nodelay < srpt < smith < delayed), so the pictures look
// like real runs. Not a model of anything: only something plausible to draw.
//
//   start --80 m-->(A: left R40, 90 deg) --60 m north--> (B: right R35, 90 deg)
//         --150 m east (C: lane change +3.5 m)--> (D: left R45, 120 deg, ice)
//         --60 m--> (E: right R50, 90 deg, wind) --150 m (F: slalom +-1.5 m)--> --30 m--> end
#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "src/render/scene.h"
#include "teleop/path.h"

namespace teleopsim::render::testing {

struct PolylineBuilder {
  std::vector<Eigen::Vector2d> pts{Eigen::Vector2d(0, 0)};
  double heading = 0;
  double s = 0;
  void Straight(double len) {
    const int n = static_cast<int>(std::ceil(len));
    const Eigen::Vector2d p0 = pts.back();
    for (int i = 1; i <= n; ++i) {
      pts.push_back(p0 + (len * i / n) * Eigen::Vector2d(std::cos(heading), std::sin(heading)));
    }
    s += len;
  }
  // angle > 0 turns left.
  void Arc(double radius, double angle) {
    const double len = radius * std::abs(angle);
    const int n = static_cast<int>(std::ceil(len));
    const double sign = angle > 0 ? 1 : -1;
    const Eigen::Vector2d p0 = pts.back();
    const Eigen::Vector2d c = p0 + sign * radius * Eigen::Vector2d(-std::sin(heading), std::cos(heading));
    const double h0 = heading;
    for (int i = 1; i <= n; ++i) {
      const double h = h0 + angle * i / n;
      pts.push_back(c + sign * radius * Eigen::Vector2d(std::sin(h), -std::cos(h)));
    }
    heading = h0 + angle;
    s += len;
  }
};

// The path between s0 and s1 (both ends exact, so consecutive pieces meet) shifted d left.
inline std::vector<Eigen::Vector2d> Offset(const teleop::ReferencePath& p, double d, double s0, double s1) {
  std::vector<Eigen::Vector2d> out;
  auto add = [&](const teleop::PathSample& q) {
    out.emplace_back(q.x - d * std::sin(q.heading), q.y + d * std::cos(q.heading));
  };
  add(p.At(s0));
  for (const auto& q : p.Samples()) {
    if (q.s > s0 && q.s < s1) add(q);
  }
  add(p.At(s1));
  return out;
}

inline double SmoothStep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

inline Scene MakeSyntheticScene(std::size_t samples_per_mode = 2000, int num_modes = 4) {
  using std::numbers::pi;
  PolylineBuilder b;
  Scene scene;
  auto section = [&](std::string id, std::string name, std::string kind, auto&& draw) {
    const double s0 = b.s;
    draw();
    scene.sections.push_back({std::move(id), std::move(name), std::move(kind), s0, b.s});
  };
  b.Straight(80);
  section("A", "cornering", "cornering", [&] { b.Arc(40, pi / 2); });
  b.Straight(60);
  section("B", "cornering", "cornering", [&] { b.Arc(35, -pi / 2); });
  section("C", "double lane change", "double_lane_change", [&] { b.Straight(150); });
  section("D", "cornering on snow", "low_friction", [&] { b.Arc(45, 2 * pi / 3); });
  b.Straight(60);
  section("E", "cornering in cross wind", "wind", [&] { b.Arc(50, -pi / 2); });
  section("F", "slalom", "slalom", [&] { b.Straight(150); });
  b.Straight(30);

  const teleop::ReferencePath base = teleop::ReferencePath::FromPolyline(b.pts, 0.5, 0.0);
  const SectionMark& C = scene.sections[2];
  const SectionMark& F = scene.sections[5];
  auto offset = [&](double s) {
    double d = 0;
    if (s > C.start_m && s < C.end_m) {  // 25 m out, 40 m held, 25 m back, centred in C
      const double u = s - C.start_m - 30;
      d = 3.5 * (SmoothStep(u / 25.0) - SmoothStep((u - 65) / 25.0));
    }
    const double f0 = F.start_m + 5, f1 = F.end_m - 5;  // slalom, faded in and out over 20 m
    if (s > f0 && s < f1) {
      d = 1.5 * std::sin(2 * pi * (s - f0) / 40.0) * SmoothStep((s - f0) / 20.0) *
          SmoothStep((f1 - s) / 20.0);
    }
    return d;
  };
  // Curvature of the offset reference without resampling noise: base curvature plus the
  // second derivative of the offset (small-offset approximation), 1.5 m central differences.
  auto demand = [&](double s) {
    constexpr double h = 1.5;
    return base.At(s).curvature + (offset(s + h) - 2 * offset(s) + offset(s - h)) / (h * h);
  };
  scene.reference = base.WithLateralOffset(offset);
  const double L = base.Length();

  // Lanes: base = centre of lane 0; lane 1 at +3.5 m; one oncoming lane at +7 m. Edges split
  // at 120 m steps; a crossing road at s = 40 m with junction-internal lanes.
  const double kW = 3.5;
  int edge = 0;
  const double junction_s = 40;
  for (double s0 = 0; s0 < L; s0 += 120, ++edge) {
    const double s1 = std::min(L, s0 + 120);
    for (int i = 0; i < 2; ++i) {
      scene.lanes.push_back({Offset(base, i * kW, s0, s1), kW, false, "e" + std::to_string(edge), i});
    }
    auto back = Offset(base, 2 * kW, s0, s1);
    std::reverse(back.begin(), back.end());
    scene.lanes.push_back({back, kW, false, "-e" + std::to_string(edge), 0});
  }
  const teleop::PathSample js = base.At(junction_s);
  const Eigen::Vector2d jc(js.x - kW * std::sin(js.heading),
                           js.y + kW * std::cos(js.heading));  // road centre
  const double half_road = 1.5 * kW + 4.0;                     // crossing edges stop short of the main road
  for (int dir : {1, -1}) {
    // North-bound lane east of the crossing's centre line, south-bound lane west of it.
    const double x = jc.x() + dir * 0.5 * kW;
    std::vector<Eigen::Vector2d> far, near;
    for (double t = half_road; t <= half_road + 70; t += 5) {
      far.emplace_back(x, jc.y() + dir * t);
      near.emplace_back(x, jc.y() - dir * (half_road + 70 - (t - half_road)));
    }
    scene.lanes.push_back({near, kW, false, dir > 0 ? "n_in" : "s_in", 0});
    scene.lanes.push_back({far, kW, false, dir > 0 ? "n_out" : "s_out", 0});
    scene.lanes.push_back(
        {{Eigen::Vector2d(x, jc.y() - dir * half_road), Eigen::Vector2d(x, jc.y() + dir * half_road)},
         kW,
         true,
         ":j0_" + std::to_string(dir),
         0});
  }

  // Friction patch over D, wind zone over E (road width + margins).
  const SectionMark& D = scene.sections[3];
  const SectionMark& E = scene.sections[4];
  auto band = [&](double s0, double s1, double right, double left) {
    auto poly = Offset(base, left, s0, s1);
    auto r = Offset(base, -right, s0, s1);
    poly.insert(poly.end(), r.rbegin(), r.rend());
    return poly;
  };
  scene.friction.push_back({band(D.start_m, D.end_m, 2.5, 6.0), 0.3});
  scene.wind.push_back({band(E.start_m - 10, E.end_m + 10, 15, 22),
                        Eigen::Vector2d(100 / 3.6 / std::sqrt(2.0), 100 / 3.6 / std::sqrt(2.0))});

  // Traffic: a parked obstacle in lane 0 in the middle of C, oncoming cars, crossing cars.
  auto on_lane = [&](double s, double d, bool reverse, double t) {
    const teleop::PathSample q = base.At(s);
    return Footprint{q.x - d * std::sin(q.heading),
                     q.y + d * std::cos(q.heading),
                     q.heading + (reverse ? pi : 0.0),
                     4.6,
                     1.9,
                     t,
                     false,
                     ""};
  };
  scene.traffic.push_back(on_lane(C.start_m + 60, 0, false, 0));
  for (double s : {130.0, 260.0, 420.0, 600.0}) scene.traffic.push_back(on_lane(s, 2 * kW, true, s / 5.0));
  scene.traffic.push_back({jc.x() + 0.5 * kW, jc.y() + half_road + 12, pi / 2, 4.4, 1.8, 6, false, ""});
  scene.traffic.push_back({jc.x() - 0.5 * kW, jc.y() + half_road + 20, -pi / 2, 4.4, 1.8, 6, false, ""});

  // Modes.
  struct Fake {
    const char* mode;
    double gain, lag_m, noise, speed_kmh, dip_kmh;
  };
  const Fake kFakes[] = {{"nodelay", 0.15, 2.0, 0.00, 20, 0},
                         {"delayed", 1.40, 7.0, 0.02, 12, 0},
                         {"smith", 0.45, 3.5, 0.25, 20, 0},
                         {"srpt", 0.40, 1.5, 0.00, 20, 3.5}};
  std::mt19937 rng(7);  // seeded: the same pictures every time
  std::normal_distribution<double> normal(0.0, 1.0);
  const double kWheelbase = 2.7;
  const double Lref = scene.reference.Length();
  for (int k = 0; k < num_modes && k < 4; ++k) {
    const Fake& f = kFakes[k];
    ModeTrace m;
    m.mode = f.mode;
    const std::size_t n = samples_per_mode;
    double t = 0, prev_steer = 0, noisy = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double s = Lref * static_cast<double>(i) / static_cast<double>(n - 1);
      const teleop::PathSample q = scene.reference.At(s);
      const double k_now = demand(s), k_lag = demand(s - f.lag_m);
      const bool dip =
          (s > C.start_m && s < C.end_m) || (s > F.start_m && s < F.end_m) || (s > D.start_m && s < D.end_m);
      const double v = (f.speed_kmh - (dip ? f.dip_kmh : 0.0)) / 3.6;
      const bool disturbed = (s > D.start_m && s < D.end_m) || (s > E.start_m && s < E.end_m);
      noisy = 0.97 * noisy + (disturbed ? f.noise : 0.2 * f.noise) * 0.25 * normal(rng);
      // Deviation: curvature error from lagging the reference, with a delayed-mode
      // oscillation that grows along the track.
      double e = f.gain * 4.0 * (k_lag - k_now) * f.lag_m + noisy;
      if (std::string(f.mode) == "delayed") e += 0.35 * (s / Lref) * std::sin(2 * pi * s / 23.0);
      const double x = q.x - e * std::sin(q.heading), y = q.y + e * std::cos(q.heading);
      const double steer = std::atan(kWheelbase * k_lag) + 0.02 * noisy / std::max(f.noise, 0.05);
      const double ds = i == 0 ? 0 : Lref / static_cast<double>(n - 1);
      const double dt = ds / v;
      t += dt;
      m.t_s.push_back(t);
      m.s_m.push_back(s);
      m.x_m.push_back(x);
      m.y_m.push_back(y);
      m.lateral_m.push_back(e);
      m.steer_rad.push_back(steer);
      m.steer_rate_radps.push_back(i == 0 ? 0.0 : (steer - prev_steer) / dt);
      m.speed_mps.push_back(v);
      m.ay_mps2.push_back(v * v * k_lag);
      prev_steer = steer;
    }
    scene.modes.push_back(std::move(m));
  }
  if (num_modes >= 4) {  // ego snapshots of srpt in C and an event for delayed
    const ModeTrace& srpt = scene.modes[3];
    for (double frac : {0.3, 0.5, 0.7}) {
      const double s = C.start_m + frac * (C.end_m - C.start_m);
      const auto i = static_cast<std::size_t>(s / Lref * (samples_per_mode - 1));
      const teleop::PathSample q = scene.reference.At(s);
      scene.traffic.push_back({srpt.x_m[i], srpt.y_m[i], q.heading, 4.5, 1.8, srpt.t_s[i], true, "srpt"});
    }
    const ModeTrace& delayed = scene.modes[1];
    std::size_t worst = 0;
    for (std::size_t i = 0; i < delayed.lateral_m.size(); ++i) {
      if (std::abs(delayed.lateral_m[i]) > std::abs(delayed.lateral_m[worst])) worst = i;
    }
    char label[96];
    std::snprintf(label, sizeof label, "delayed: max deviation %.2f m", std::abs(delayed.lateral_m[worst]));
    scene.events.push_back({delayed.x_m[worst], delayed.y_m[worst], label, "", ""});
  }
  scene.steer_rate_limit_radps = 10.0 * pi / 180.0;
  scene.title = "synthetic track";
  return scene;
}

}  // namespace teleopsim::render::testing

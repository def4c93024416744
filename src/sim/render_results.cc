// RenderResults: fills a render::Scene from the world and the runs, writes the images.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "common/units.h"
#include "src/render/bars.h"
#include "src/render/chase_video.h"
#include "src/render/overlay.h"
#include "src/render/safety_plot.h"
#include "src/render/signals.h"
#include "src/sim/results.h"

namespace teleopsim::sim {
namespace fs = std::filesystem;

namespace {

render::Scene MakeScene(const World& world, const std::vector<RunResult>& runs) {
  render::Scene scene;
  for (const auto& l : world.lanes) {
    render::LaneShape ls;
    ls.shape = l.shape;
    ls.width_m = l.width_m;
    ls.internal = l.internal;
    ls.edge_id = l.edge_id;
    ls.index = l.index;
    scene.lanes.push_back(std::move(ls));
  }
  scene.reference = world.reference;
  for (const auto& s : world.sections) scene.sections.push_back({s.id, s.name, s.kind, s.start_m, s.end_m});
  for (const auto& f : world.environment->FrictionOutlines()) scene.friction.push_back({f.polygon, f.mu});
  for (const auto& z : world.environment->WindOutlines()) scene.wind.push_back({z.polygon, z.wind});
  // Background traffic from the first run that recorded it (runs read back from an earlier
  // invocation carry none), with that run's ego at each snapshot (its footprint centre from
  // the nearest sample's CG): each overlay draws the snapshots of when this ego passed through
  // its view (render/overlay.h, "Traffic"). The traffic reacts to the ego, so it is one mode's.
  const auto with_traffic =
      std::find_if(runs.begin(), runs.end(), [](const RunResult& r) { return !r.traffic.empty(); });
  if (with_traffic != runs.end()) {
    scene.traffic_mode = ModeName(with_traffic->mode);
    const auto& traj = with_traffic->trajectory;
    const double cg_to_centre = world.vehicle.cg_to_front_bumper_m - 0.5 * world.vehicle.length_m;
    for (const auto& snap : with_traffic->traffic) {
      for (const auto& v : snap.vehicles)
        scene.traffic.push_back(render::Footprint{v.x, v.y, v.yaw, v.length, v.width, snap.t_s, false, ""});
      const auto q = std::lower_bound(traj.begin(), traj.end(), snap.t_s,
                                      [](const TrajectorySample& a, double t) { return a.t_s < t; });
      if (q == traj.end() || std::abs(q->t_s - snap.t_s) > 0.05) continue;  // 100 Hz samples
      scene.traffic.push_back(render::Footprint{
          q->x_m + cg_to_centre * std::cos(q->yaw_rad), q->y_m + cg_to_centre * std::sin(q->yaw_rad),
          q->yaw_rad, world.vehicle.length_m, world.vehicle.width_m, snap.t_s, true, scene.traffic_mode});
    }
  }
  for (const auto& r : runs) {
    render::ModeTrace m;
    m.mode = ModeName(r.mode);
    for (const auto& q : r.trajectory) {
      m.t_s.push_back(q.t_s), m.s_m.push_back(q.s_m), m.x_m.push_back(q.x_m), m.y_m.push_back(q.y_m);
      m.lateral_m.push_back(q.lateral_m), m.steer_rad.push_back(q.steer_rad);
      m.steer_rate_radps.push_back(q.steer_rate_radps), m.speed_mps.push_back(q.speed_mps);
      m.ay_mps2.push_back(q.ay_mps2);
      m.cmd_speed_mps.push_back(q.cmd_speed_mps), m.gap_m.push_back(q.gap_m), m.ttc_s.push_back(q.ttc_s);
    }
    scene.modes.push_back(std::move(m));
    for (const auto& e : r.events)
      if (e.kind != "finished")
        scene.events.push_back(
            {e.x_m, e.y_m, std::string(ModeName(r.mode)) + ": " + e.kind, ModeName(r.mode), e.kind});
  }
  scene.title = world.scenario.name + ", seed " + std::to_string(world.scenario.seed);
  scene.steer_rate_limit_radps = DegToRad(world.vehicle.steer_rate_max_deg_s);
  return scene;
}

}  // namespace

double RenderResults(const World& world, const std::vector<RunResult>& runs, const std::string& dir) {
  const auto t0 = std::chrono::steady_clock::now();
  const render::Scene scene = MakeScene(world, runs);
  const fs::path d(dir);
  render::RenderOverlayAll(scene, (d / "overlay_all.png").string());
  for (const auto& s : scene.sections)
    render::RenderOverlaySection(scene, s, (d / render::OverlayFileName(s)).string());
  render::RenderSignals(scene, (d / "signals.png").string());
  render::RenderSafetyPlot(scene, (d / "safety.png").string());
  std::vector<std::string> modes;
  for (const auto& r : runs) modes.push_back(ModeName(r.mode));
  std::vector<render::BarGroup> groups;
  for (std::size_t i = 0; i < world.sections.size(); ++i) {
    render::BarGroup g;
    g.section = world.sections[i].id;
    for (const auto& r : runs)
      g.values.push_back(r.sections[i].metrics.covered_m > 0 ? r.sections[i].metrics.rms_lateral_m
                                                             : std::nan(""));
    groups.push_back(std::move(g));
  }
  render::RenderRmsBars(modes, groups, (d / "rms_by_section.png").string(),
                        world.scenario.name + ": RMS lateral deviation by section (paper eq. 34)");
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double WriteChaseVideos(const World& world, const std::vector<RunResult>& runs, const std::string& dir) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<render::LaneShape> lanes;
  for (const auto& l : world.lanes) lanes.push_back({l.shape, l.width_m, l.internal, l.edge_id, l.index});
  for (const auto& r : runs) {
    if (r.views.empty()) continue;
    render::ChaseOptions o;
    o.fps = 1.0 / ToSeconds(kViewPeriod);
    o.mode = ModeName(r.mode);
    o.ego_length_m = world.vehicle.length_m;
    o.ego_width_m = world.vehicle.width_m;
    o.cg_to_centre_m = world.vehicle.cg_to_front_bumper_m - 0.5 * world.vehicle.length_m;
    std::vector<render::ViewFrame> frames;
    frames.reserve(r.views.size());
    for (const auto& v : r.views) frames.push_back({v.t_s, v.truth, v.station, v.cmd_speed_mps});
    const fs::path md = fs::path(dir) / ModeName(r.mode);
    fs::create_directories(md);
    render::WriteChaseVideo(lanes, frames, o, (md / "chase.mp4").string());
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace teleopsim::sim

#pragma once
// Plain data the renderer draws. The simulation layer fills these from SUMO (lanes, traffic),
// the scenario (sections, friction patches, wind zones) and the recorded trajectories (one
// ModeTrace per control mode); the render functions only read them. No SUMO, no YAML here.
//
// Frames and units: world frame W, x east, y north, metres, yaw counter-clockwise from east
// in radians (docs/architecture.md, "Frames and units"). Every series in a ModeTrace is
// sampled at the same instants; series of unequal length are drawn up to the shortest one
// they are paired with, and an empty series is simply not drawn.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "teleop/path.h"

namespace teleopsim::render {

// One SUMO lane: centre-line shape and width. Lanes of the same edge (same edge_id) are
// ordered by SUMO's lane index (0 = rightmost); that is what lets the overlay draw dashed
// markings between neighbours and solid road edges outside. Internal (junction) lanes are
// filled as asphalt but get no markings.
struct LaneShape {
  std::vector<Eigen::Vector2d> shape;  // centre line, world frame [m]
  double width_m = 3.2;                // SUMO's default lane width
  bool internal = false;               // junction-internal lane (id starts with ':')
  std::string edge_id;                 // empty: the lane is treated as its own edge
  int index = 0;                       // SUMO lane index within the edge, 0 = rightmost
};

// A scenario section (paper Fig. 8: A..F) by arc length along the reference.
struct SectionMark {
  std::string id;    // "C"
  std::string name;  // "double lane change"
  std::string kind;  // "double_lane_change"
  double start_m = 0, end_m = 0;
};

// A low-adhesion area, shaded with its friction coefficient.
struct FrictionPatch {
  std::vector<Eigen::Vector2d> polygon;  // world frame [m], closed implicitly
  double mu = 1.0;
};

// An area of constant wind, drawn as arrows pointing where the air moves to.
struct WindZone {
  std::vector<Eigen::Vector2d> polygon;  // world frame [m]
  Eigen::Vector2d wind_mps{0, 0};        // air velocity, world frame [m/s]
};

// A vehicle outline at one instant: background traffic (ego = false) or the ego of a mode.
struct Footprint {
  double x = 0, y = 0;  // geometric centre of the rectangle (not SUMO's front bumper) [m]
  double yaw = 0;       // [rad], counter-clockwise from east
  double length_m = 4.5, width_m = 1.8;
  double t_s = 0;  // simulated time of the snapshot [s]
  bool ego = false;
  std::string mode;  // for ego footprints: drawn in that mode's colour
};

// Something that happened at a place: collision, left road, stop, fallback... Events whose
// markers would overlap are drawn as one marker with one label (overlay.h, "Events"); with
// mode and kind set, the label counts them ("srpt: 17 collisions"), else it is `label`.
struct Event {
  double x = 0, y = 0;  // world frame [m]
  std::string label;
  std::string mode, kind;  // e.g. "srpt", "collision"; empty: label only
};

// One control mode's recorded run (the columns of DIR/<mode>/trajectory.csv).
struct ModeTrace {
  std::string mode;  // "nodelay", "delayed", "smith", "srpt" (colours in style.h)
  std::vector<double> t_s, s_m, x_m, y_m, lateral_m, steer_rad, steer_rate_radps, speed_mps, ay_mps2;
  // The longitudinal (safety) record, NaN where it has no value (no leader, not closing):
  // commanded speed [m/s], bumper gap to the leader [m], time to collision [s].
  std::vector<double> cmd_speed_mps, gap_m, ttc_s;
};

// Everything one set of images shows.
struct Scene {
  std::vector<LaneShape> lanes;
  teleop::ReferencePath reference;
  std::vector<SectionMark> sections;
  std::vector<FrictionPatch> friction;
  std::vector<WindZone> wind;
  std::vector<Footprint> traffic;  // background vehicles and ego snapshots
  // The mode whose passage selects which traffic instants an overlay draws (overlay.h,
  // "Traffic"): its trace's times inside the view. Empty: every footprint is drawn.
  std::string traffic_mode;
  std::vector<ModeTrace> modes;  // drawn in this order: the last one ends up on top
  std::vector<Event> events;
  std::string title;  // e.g. "paper_track, seed 1"
  // Steer-rate limit of the actuator; when > 0 RenderSignals draws it as dashed lines
  // (paper Section IV: |d delta/dt| <= 10 deg/s).
  double steer_rate_limit_radps = 0;
};

}  // namespace teleopsim::render

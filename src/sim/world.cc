// BuildWorld: the parts of a run that every mode shares.
#include <cmath>

#include "common/errors.h"
#include "common/units.h"
#include "src/sim/simulation.h"
#include "src/sumo/network.h"
#include "src/sumo/session.h"
#include "teleop/reference_smoothing.h"

namespace teleopsim::sim {
namespace {

constexpr double kDefaultEndMargin = 15.0;  // [m] finish this far before the route's end
constexpr double kTurningCircleMargin = 1.08;

}  // namespace

teleop::ReferencePath BuildReferenceLine(const sumo::RouteCentreLine& line, const Scenario& sc,
                                         const vehicle::VehicleParams& vehicle) {
  switch (sc.reference_method) {
    case ReferenceMethod::kMovingAverage:
      return teleop::ReferencePath::FromPolyline(line.points, sc.reference_spacing_m,
                                                 sc.reference_smoothing_m);
    case ReferenceMethod::kTube: {
      // Curvature bound: the car's turning circle, R_min = L / tan(steer_max) (6.5 m for the
      // small car), with 8 % to spare for the feedback. How fast a bend may be taken is the
      // operator's business (teleop/traffic_operator.h, curve speed).
      teleop::TubeSmoothing p;
      p.tube_m = sc.reference_tube_m;
      p.spacing_m = sc.reference_spacing_m;
      p.max_curvature = ReferenceCurvatureBound(vehicle);
      return teleop::SmoothInTube(line.points, p);
    }
  }
  return {};
}

double ReferenceCurvatureBound(const vehicle::VehicleParams& vehicle) {
  const double r_min = (vehicle.lf_m + vehicle.lr_m) / std::tan(DegToRad(vehicle.steer_max_deg));
  return 1.0 / (kTurningCircleMargin * r_min);
}

World BuildWorld(const Scenario& sc) {
  World w;
  w.scenario = sc;
  w.vehicle = vehicle::LoadVehicleParams(sc.vehicle_file);
  w.vehicle.tyre_cornering_stiffness_pky1 *= sc.plant_cornering_stiffness_scale;
  w.controller_model = sc.controller_model_file.empty()
                           ? vehicle::SingleTrackParams::Paper()
                           : vehicle::LoadSingleTrackParams(sc.controller_model_file);

  // Geometry from SUMO: every lane (rendering) and the route's lane centre line, junction
  // internal lanes included (the route is validated there: edges exist, are connected).
  const sumo::NetworkGeometry net = [&] {
    const sumo::SumoLogPurpose purpose("world: lane geometry");
    return sumo::LoadNetworkGeometry(sc.net_file);
  }();
  for (const auto& l : net.lanes)
    w.lanes.push_back({l.id, l.edge_id, l.index, l.shape, l.width_m, l.internal});
  const sumo::RouteCentreLine route = [&] {
    const sumo::SumoLogPurpose purpose("world: route centre line");
    return sumo::LoadRouteCentreLine(sc.net_file, sc.route_edges, sc.route_lane, sc.file);
  }();
  w.centre_line = BuildReferenceLine(route, sc, w.vehicle);
  const double length = w.centre_line.Length();
  if (length < 20.0)
    throw InputError(sc.file, "ego.route.edges",
                     "the route's centre line is only " + std::to_string(length) + " m long");

  for (std::size_t i = 0; i < sc.sections.size(); ++i)
    if (sc.sections[i].end_m > length)
      throw InputError(sc.file, "sections[" + std::to_string(i) + "].end_m",
                       "beyond the end of the route (" + std::to_string(length) + " m)");
  const double end_base = sc.end_m ? *sc.end_m : length - kDefaultEndMargin;
  if (end_base > length)
    throw InputError(sc.file, "ego.end_m", "beyond the end of the route (" + std::to_string(length) + " m)");
  if (sc.start_m >= end_base)
    throw InputError(sc.file, "ego.start_m",
                     "must be before the finish (" + std::to_string(end_base) + " m)");

  // The tracked reference: the centre line plus every section's manoeuvre offset.
  bool has_offset = false;
  for (const auto& s : sc.sections) has_offset |= s.maneuver.type != Maneuver::Type::kNone;
  const auto offset = [&sc](double s) {
    double d = 0;
    for (const auto& sec : sc.sections) d += sec.maneuver.Offset(s - sec.start_m - sec.maneuver.begin_m);
    return d;
  };
  w.reference = has_offset ? w.centre_line.WithLateralOffset(offset) : w.centre_line;

  // Arc lengths in the scenario are along the centre line; map them onto the reference (the
  // offset path is a little longer) through the point they mark.
  const auto to_ref = [&](double s_base) {
    const teleop::PathSample q = w.centre_line.At(s_base);
    const double d = offset(s_base);
    const Eigen::Vector2d p(q.x - d * std::sin(q.heading), q.y + d * std::cos(q.heading));
    return w.reference.Project(p, s_base, 30.0).s;
  };
  for (const auto& s : sc.sections)
    w.sections.push_back({s.id, s.name, s.kind, to_ref(s.start_m), to_ref(s.end_m)});
  w.start_s = to_ref(sc.start_m);
  w.end_s = to_ref(end_base);
  w.environment = std::make_unique<ScenarioEnvironment>(sc, w.centre_line);
  return w;
}

}  // namespace teleopsim::sim

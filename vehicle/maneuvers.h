#pragma once
// Open-loop validation manoeuvres of the plant (`teleopsim maneuver`, issue 2), run on the
// 14-dof Car or on the paper's 9-state single-track model (vehicle/single_track.h), each
// producing a time series and a summary of metrics. Every run is deterministic.
//
//   step-steer     ISO 7401 style: straight at V, steer step (rate-limited by the actuator)
//                  to the angle giving a_y ~ 4 m/s^2 (or --steer-deg), held 6 s. Metrics:
//                  yaw_rate_gain_per_s = r_ss / delta_ss (mean of the last 1 s),
//                  response_time_s = t(r = 0.9 r_ss) - t(delta = 0.5 delta_ss) (ISO 7401's
//                  response time is measured from the 50 % steer point), peak overshoot.
//   steady-circle  ISO 4138 constant radius (default 40 m): speed raised in steps, a closed-loop
//                  steer (integral action on path curvature r/V) holds the radius; each level
//                  held 12 s, the last 3 s averaged. understeer_gradient_rad_per_mps2 is the
//                  least-squares slope d delta / d a_y over the levels with a_y <= 4 m/s^2
//                  (delta = L/R + K a_y for the linear bicycle).
//   sine-dwell     FMVSS 126 / UN R140 shape: 0.7 Hz sine of amplitude --steer-deg (default
//                  2 deg at the road wheel, the largest the 10 deg/s actuator follows) with a
//                  500 ms dwell at the second peak. Metrics: peak yaw rate and the yaw-rate
//                  ratios 1.0 s and 1.75 s after the end of steer (stability criteria).
//   coast-down     from V with no drive and no brake to a stop: stop_time_s, stop_distance_m
//                  and the closed form for the modelled resistances (rolling f_r m g, aero
//                  C_Aero V^2, m_eff = m + 4 J / R_e^2 for the 14-dof model).
//   standstill     at rest for 10 s, no brake: max_drift_m of the CG.
//   crosswind      straight at V with the steering fixed (0) through a 20 m gust zone of
//                  100 km/h wind from the left (perpendicular, raised-cosine edges 2 m):
//                  max lateral drift in the 5 s after entering, peak aerodynamic side force.
//                  14-dof only: the single-track model has no wind input.
#include <map>
#include <string>
#include <vector>

#include "vehicle/params.h"

namespace teleopsim::vehicle {

enum class ManeuverType { kStepSteer, kSteadyCircle, kSineDwell, kCoastDown, kStandstill, kCrosswind };
enum class ManeuverModel { k14Dof, kSingleTrack };

// Parses the CLI names ("step-steer", ...; "14dof", "single-track"); throws
// InputError("", option, ...) listing the valid names.
ManeuverType ParseManeuverType(const std::string& name);
ManeuverModel ParseManeuverModel(const std::string& name);
std::string ManeuverTypeName(ManeuverType t);
std::string ManeuverModelName(ManeuverModel m);

struct ManeuverOptions {
  ManeuverType type = ManeuverType::kStepSteer;
  ManeuverModel model = ManeuverModel::k14Dof;
  double speed_kmh = -1.0;        // < 0: the manoeuvre's default (80 km/h step/sine, 20 coast/wind)
  double mu = 1.0;                // uniform road friction
  double steer_deg = -1.0;        // < 0: the manoeuvre's default road-wheel amplitude
  double circle_radius_m = 40.0;  // steady-circle radius
  VehicleParams params;           // the car (defaults = vehicle/params/small_fwd_car.yaml)
};

// One row of the time series (sampled every 10 ms).
struct ManeuverSample {
  double t_s, x_m, y_m, yaw_rad, vx_mps, vy_mps, yaw_rate_radps, ax_mps2, ay_mps2, steer_rad, speed_mps;
};

struct ManeuverResult {
  std::string type, model;
  double speed_kmh = 0.0, mu = 1.0;
  bool finite = true;                                 // no NaN/Inf seen in the state
  std::map<std::string, double> metrics;              // key names are a contract (DESIGN.md)
  std::map<std::string, std::vector<double>> tables;  // per-level values (steady-circle)
  std::vector<ManeuverSample> series;
};

// Runs one manoeuvre. Throws InputError for options out of range (e.g. mu <= 0, a speed the
// manoeuvre cannot use, crosswind on the single-track model).
ManeuverResult RunManeuver(const ManeuverOptions& options);

// Writes DIR/maneuver.csv (header t_s,x_m,y_m,yaw_rad,vx_mps,vy_mps,yaw_rate_radps,ax_mps2,
// ay_mps2,steer_rad,speed_mps) and DIR/maneuver.json ({type, model, speed_kmh, mu, finite,
// vehicle, <metrics>, <tables as arrays>}); creates DIR. Throws InputError(dir, "--out", ...) if it cannot.
void WriteManeuverResult(const ManeuverResult& result, const std::string& vehicle_name,
                         const std::string& dir);

}  // namespace teleopsim::vehicle

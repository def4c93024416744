// `teleopsim maneuver`: open-loop validation manoeuvres of the plant. Thin: the manoeuvres,
// metrics and writers live in vehicle/maneuvers.h (docs/vehicle.md).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string>

#include "common/errors.h"
#include "src/cli/commands.h"
#include "vehicle/maneuvers.h"
#include "vehicle/params.h"

namespace teleopsim::cli {
namespace {

struct ManeuverCliOptions {
  std::string type, model = "14dof", params_file, out = "maneuver_out";
  double speed_kmh = -1.0, mu = 1.0, steer_deg = -1.0, radius_m = 40.0;
};

void RunManeuverCommand(const ManeuverCliOptions& c) {
  vehicle::ManeuverOptions o;
  o.type = vehicle::ParseManeuverType(c.type);
  o.model = vehicle::ParseManeuverModel(c.model);
  o.speed_kmh = c.speed_kmh;
  o.mu = c.mu;
  o.steer_deg = c.steer_deg;
  o.circle_radius_m = c.radius_m;
  if (!c.params_file.empty()) o.params = vehicle::LoadVehicleParams(c.params_file);
  const vehicle::ManeuverResult r = vehicle::RunManeuver(o);
  vehicle::WriteManeuverResult(r, o.params.name, c.out);
  std::printf("%s (%s, %.1f km/h, mu %.2f): %s\n", r.type.c_str(), r.model.c_str(), r.speed_kmh, r.mu,
              r.finite ? "finite" : "NON-FINITE STATE");
  for (const auto& [key, value] : r.metrics) std::printf("  %-36s %.6g\n", key.c_str(), value);
  std::printf("wrote %s/maneuver.csv and %s/maneuver.json\n", c.out.c_str(), c.out.c_str());
}

}  // namespace

void AddManeuverCommand(CLI::App& app) {
  auto opts = std::make_shared<ManeuverCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "maneuver",
      "Open-loop plant validation: run a standard manoeuvre on the 14-dof car or the paper's\n"
      "single-track model and write DIR/maneuver.csv (time series) and DIR/maneuver.json.");
  sub->add_option("--type", opts->type,
                  "step-steer (ISO 7401: yaw_rate_gain_per_s, response_time_s), steady-circle\n"
                  "(ISO 4138, --radius-m: understeer_gradient_rad_per_mps2), sine-dwell, coast-down\n"
                  "(stop_time_s, stop_distance_m), standstill (max_drift_m), crosswind")
      ->required();
  sub->add_option("--model", opts->model, "14dof (default) or single-track (paper eq. statesDot)");
  sub->add_option("--speed-kmh", opts->speed_kmh,
                  "speed [km/h]; default 80 (step-steer, sine-dwell, steady-circle: the sweep's\n"
                  "top speed), 20 (coast-down, crosswind)");
  sub->add_option("--mu", opts->mu, "uniform road friction (default 1.0)");
  sub->add_option("--steer-deg", opts->steer_deg,
                  "road-wheel steer amplitude [deg] (step-steer default: a_y ~ 4 m/s^2;\n"
                  "sine-dwell default: 2)");
  sub->add_option("--radius-m", opts->radius_m, "steady-circle radius [m] (default 40, ISO 4138)");
  sub->add_option("--params", opts->params_file,
                  "vehicle parameter YAML (default: the built-in small_fwd_car, equal to\n"
                  "vehicle/params/small_fwd_car.yaml)");
  sub->add_option("--out", opts->out, "output directory (default maneuver_out)");
  sub->callback([opts] { RunManeuverCommand(*opts); });
}

}  // namespace teleopsim::cli
